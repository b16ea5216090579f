//! Fuzzing world folders with proptest, for a fixed budget
//! (`SIL_FUZZ_CASES` cases, default 300): one file of the office world —
//! places, objects, robot, map header or map image — cut, spliced, with a
//! value swapped or replaced by arbitrary bytes. Loading either succeeds
//! or names the file; it never panics.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use proptest::prelude::*;
use std::path::{Path, PathBuf};

const FILES: &[&str] = &[
    "places.yaml",
    "objects.yaml",
    "robot.yaml",
    "map.yaml",
    "map.pgm",
];

fn office() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/worlds/office")
}

/// How one file is damaged.
#[derive(Debug, Clone)]
enum Damage {
    Cut(usize, usize),
    Value(String),
    Bytes(Vec<u8>),
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Damage::Cut(a, b)),
        "(-?[0-9]{1,12}(\\.[0-9]{0,6})?|nan|inf|-inf|1e999|~|\\[\\]|\\{\\}|'')"
            .prop_map(Damage::Value),
        prop::collection::vec(any::<u8>(), 0..300).prop_map(Damage::Bytes),
    ]
}

fn damaged(bytes: &[u8], how: &Damage) -> Vec<u8> {
    match how {
        Damage::Cut(a, b) => {
            let n = bytes.len().max(1);
            let (a, b) = (a % n, b % n);
            let (a, b) = (a.min(b), a.max(b));
            [&bytes[..a], &bytes[b.min(bytes.len())..]].concat()
        }
        Damage::Value(v) => {
            // Swap the first number of the file for `v`.
            let text = String::from_utf8_lossy(bytes).to_string();
            match text.find(|c: char| c.is_ascii_digit()) {
                Some(i) => {
                    let end = text[i..]
                        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
                        .map_or(text.len(), |e| i + e);
                    format!("{}{v}{}", &text[..i], &text[end..]).into_bytes()
                }
                None => bytes.to_vec(),
            }
        }
        Damage::Bytes(b) => b.clone(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(sil_core::fuzz::cases()))]

    #[test]
    fn damaged_world_files_never_panic(file in prop::sample::select(FILES), how in damage()) {
        let dir = tempfile::tempdir().unwrap();
        for f in FILES {
            std::fs::copy(office().join(f), dir.path().join(f)).unwrap();
        }
        let original = std::fs::read(office().join(file)).unwrap();
        std::fs::write(dir.path().join(file), damaged(&original, &how)).unwrap();
        if let Err(e) = sil_world::World::load(dir.path()) {
            prop_assert!(!e.to_string().is_empty());
        }
    }
}
