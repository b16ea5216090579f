//! Fuzzing the import with proptest, for a fixed budget (`SIL_FUZZ_CASES`
//! cases, default 300): export lines cut, spliced and with values swapped,
//! and lines of arbitrary text. An import either writes everything or
//! nothing, and never panics; what it accepts opens as a memory.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{episode, latent};
use proptest::prelude::*;
use sil_memory::{export, import, ImportOptions, InMemoryStore, Memory, MemoryConfig, MemoryStore};
use std::sync::OnceLock;

/// A real export line of two episodes and an alias.
fn valid_line() -> &'static str {
    static LINE: OnceLock<String> = OnceLock::new();
    LINE.get_or_init(|| {
        let mut m = Memory::open(InMemoryStore::new(), "ann", MemoryConfig::default()).unwrap();
        m.record(episode("ann", "go", latent(1, 0.2), 0.5, true), &[])
            .unwrap();
        m.record(episode("ann", "turn", latent(2, 0.0), 0.7, false), &[])
            .unwrap();
        let mut out = Vec::new();
        export(m.store(), None, &mut out).unwrap();
        String::from_utf8(out).unwrap()
    })
}

fn line() -> impl Strategy<Value = String> {
    prop_oneof![
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| {
            let v = valid_line();
            let (a, b) = (a % v.len(), b % v.len());
            let (a, b) = (a.min(b), a.max(b));
            let (a, b) = (
                (0..=a).rev().find(|i| v.is_char_boundary(*i)).unwrap_or(0),
                (b..=v.len())
                    .find(|i| v.is_char_boundary(*i))
                    .unwrap_or(v.len()),
            );
            format!("{}{}", &v[..a], &v[b..])
        }),
        "[0-9eE.+-]{1,40}".prop_map(|n| valid_line().replacen("0.5", &n, 1)),
        "\\PC{0,40}"
            .prop_map(|u| valid_line().replace("\"ann\"", &serde_json::json!(u).to_string())),
        "\\PC{0,400}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(sil_core::fuzz::cases()))]

    #[test]
    fn imports_never_panic_and_are_all_or_nothing(lines in prop::collection::vec(line(), 1..4)) {
        let mut store = InMemoryStore::new();
        let text = lines.join("\n");
        match import(&mut store, text.as_bytes(), &ImportOptions::default()) {
            Ok(report) => {
                for user in &report.users {
                    let m = Memory::open(store_ref(&store), user, MemoryConfig::default());
                    prop_assert!(m.is_ok(), "{user}: {:?}", m.err());
                }
            }
            Err(_) => prop_assert!(store.users().unwrap().is_empty(), "a failed import wrote"),
        }
    }
}

/// A copy of `store` to open a memory on (opening may evict, which must
/// not change what the test looks at).
fn store_ref(store: &InMemoryStore) -> InMemoryStore {
    let mut copy = InMemoryStore::new();
    for u in store.users().unwrap() {
        copy.import_user(&u, &store.load(&u).unwrap()).unwrap();
    }
    copy
}
