//! The memory end to end, on SQLite and on PostgreSQL (one suite, two
//! backends; see `common/backend.rs`): storing, eviction, retrieval,
//! semantic consolidation, taught aliases and preferences across restarts,
//! users kept apart, export/import; and SQLite's own bad inputs and
//! migrations.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::backend::{Backend, Db};
use common::{episode, latent};
use sil_core::OutcomeStatus;
use sil_memory::{
    export, import, Error, ImportOptions, InMemoryStore, Memory, MemoryConfig, MemoryStore, Origin,
    Query, SqliteStore, TaughtKind, Teach, SCHEMA_VERSION,
};
use std::path::Path;

/// A store of one of the backends.
type Store = Box<dyn MemoryStore + Send>;

fn open(db: &Db, user: &str, capacity: usize) -> Memory<Store> {
    let config = MemoryConfig {
        capacity,
        ..MemoryConfig::default()
    };
    Memory::open(db.store(), user, config).unwrap()
}

/// A SQLite file's memory (the tests of SQLite's own errors and migrations).
fn open_file(path: &Path, user: &str, capacity: usize) -> Memory<SqliteStore> {
    let config = MemoryConfig {
        capacity,
        ..MemoryConfig::default()
    };
    Memory::open(SqliteStore::open(path).unwrap(), user, config).unwrap()
}

on_both_backends!(
    retrieval_ranks_by_similarity_and_belief_and_eviction_drops_the_oldest,
    taught_aliases_and_preferences_survive_restarts_redefinition_keeps_history,
    users_are_kept_apart_and_ids_with_sql_metacharacters_are_literal,
    export_and_import_round_trip_and_refuse_overwrites_and_bad_lines,
    a_turn_marked_wrong_stays_failed_after_a_restart_and_others_are_untouched,
    a_forgotten_episode_is_gone_from_retrieval_the_store_and_the_examples,
    imports_are_checked_like_the_database_and_all_or_nothing,
    learned_nicknames_are_their_own_table_with_evidence_across_restarts_and_exports
);

/// Backend-neutral: run by `on_both_backends!`.
fn retrieval_ranks_by_similarity_and_belief_and_eviction_drops_the_oldest(b: &Backend) {
    let db = b.db();
    let mut m = open(&db, "alice", 4);
    let kitchen = m
        .record(
            episode("alice", "go to the kitchen", latent(0, 0.1), 0.9, true),
            &[],
        )
        .unwrap();
    let lab = m
        .record(
            episode("alice", "go to the lab", latent(10, 0.0), 0.9, true),
            &[],
        )
        .unwrap();
    // Same direction as the kitchen episode, but a low ρ: the belief term ranks it lower.
    let doubtful = m
        .record(
            episode("alice", "kitchen?", latent(0, 0.1), 0.1, false),
            &[],
        )
        .unwrap();
    let q = latent(0, 0.0);
    let hits = m
        .retrieve(&Query {
            latent: &q,
            agent_z: &q,
            agent_k: 0.8,
        })
        .unwrap();
    let ids: Vec<i64> = hits.iter().map(|h| h.id).collect();
    assert_eq!(ids[..2], [kitchen, doubtful], "{hits:?}");
    assert_eq!(*ids.last().unwrap(), lab);
    assert!(hits.windows(2).all(|w| w[0].score >= w[1].score));
    let total: f32 = hits.iter().map(|h| h.probability).sum();
    assert!(
        (total - 1.0).abs() < 1e-5,
        "all 3 episodes returned: {total}"
    );
    assert!((m.max_similarity(&q).unwrap().unwrap() - 0.995).abs() < 0.01);

    // Capacity 4: two more episodes evict the oldest, in memory and on disk.
    m.record(
        episode("alice", "go to the office", latent(20, 0.0), 0.8, true),
        &[],
    )
    .unwrap();
    m.record(
        episode("alice", "go to the door", latent(30, 0.0), 0.8, true),
        &[],
    )
    .unwrap();
    assert_eq!(m.len(), 4);
    assert!(m.episode(kitchen).is_none());
    let reopened = open(&db, "alice", 4);
    let inputs: Vec<&str> = reopened.episodes().map(|(_, e)| e.input.as_str()).collect();
    assert_eq!(
        inputs,
        [
            "go to the lab",
            "kitchen?",
            "go to the office",
            "go to the door"
        ]
    );
    // A smaller capacity on reopening evicts down to it.
    let smaller = open(&db, "alice", 2);
    assert_eq!(smaller.len(), 2);
    assert_eq!(open(&db, "alice", 10).len(), 2);
}

/// Backend-neutral: run by `on_both_backends!`.
fn taught_aliases_and_preferences_survive_restarts_redefinition_keeps_history(b: &Backend) {
    let db = b.db();
    let patrol = serde_json::json!({"sequence": ["corridor", "kitchen"]});
    {
        let mut m = open(&db, "alice", 100);
        let id = m
            .record(
                episode(
                    "alice",
                    "patrol now means go between the corridor and the kitchen",
                    latent(1, 0.0),
                    0.9,
                    true,
                ),
                &[
                    Teach::Define {
                        kind: TaughtKind::Procedure,
                        phrase: "Patrol now".into(),
                        value: patrol.clone(),
                        origin: None,
                    },
                    Teach::Define {
                        kind: TaughtKind::Preference,
                        phrase: "quick".into(),
                        value: serde_json::json!({"speed": "max"}),
                        origin: None,
                    },
                ],
            )
            .unwrap();
        assert_eq!(
            m.procedures().get("patrol now").unwrap().source_episode,
            Some(id)
        );
        // Distractor turns.
        for i in 0..10 {
            m.record(
                episode(
                    "alice",
                    &format!("go to room {i}"),
                    latent(40 + i, 0.0),
                    0.7,
                    true,
                ),
                &[],
            )
            .unwrap();
        }
    }
    let mut m = open(&db, "alice", 100);
    assert_eq!(m.procedures().get("PATROL NOW!").unwrap().value, patrol);
    assert_eq!(m.preferences().get("quick").unwrap().value["speed"], "max");
    // Redefine: the new meaning replaces the old, which moves to the history.
    let lab_loop = serde_json::json!({"sequence": ["lab", "kitchen"]});
    m.record(
        episode(
            "alice",
            "no, patrol now means lab and kitchen",
            latent(2, 0.0),
            0.8,
            true,
        ),
        &[Teach::Define {
            kind: TaughtKind::Procedure,
            phrase: "patrol now".into(),
            value: lab_loop.clone(),
            origin: None,
        }],
    )
    .unwrap();
    m.teach(&[Teach::Forget {
        kind: TaughtKind::Preference,
        phrase: "Quick".into(),
    }])
    .unwrap();
    let m = open(&db, "alice", 100);
    assert_eq!(m.procedures().get("patrol now").unwrap().value, lab_loop);
    assert_eq!(m.procedures().history.len(), 1);
    assert_eq!(m.procedures().history[0].taught.value, patrol);
    assert!(m.preferences().get("quick").is_none());
    assert_eq!(m.preferences().history.len(), 1);
}

#[test]
fn semantic_memory_distils_successes_failures_triggers_and_convergence() {
    let mut m = Memory::open(InMemoryStore::new(), "u", MemoryConfig::default()).unwrap();
    for i in 0..4 {
        m.record(
            episode("u", "go to the kitchen", latent(i, 0.0), 0.9, true),
            &[],
        )
        .unwrap();
    }
    let mut asked = episode("u", "go there", latent(9, 0.0), 0.3, false);
    asked.clarification_asked = true;
    asked.context.outcome = sil_core::OutcomeStatus::Clarified;
    m.record(asked, &[]).unwrap();
    let last = m
        .record(
            episode("u", "go to the moon", latent(8, 0.0), 0.2, false),
            &[],
        )
        .unwrap();
    let p = m.semantic("navigate").unwrap();
    assert_eq!((p.attempts, p.successes, p.clarifications), (6, 4, 1));
    assert_eq!(p.success_patterns[0].count, 4);
    assert_eq!(p.failure_patterns[0].key, "no free path");
    assert_eq!(p.failure_patterns[0].last_episode, last);
    assert_eq!(p.clarification_triggers[0].key, "destination");
    assert_eq!(p.convergence.len(), 1);
    assert_eq!(
        p.convergence[0].episodes, 2,
        "episodes 3 and 4 of the run of four"
    );
    assert_eq!(p.run, 0);
}

/// Backend-neutral: run by `on_both_backends!`.
fn users_are_kept_apart_and_ids_with_sql_metacharacters_are_literal(b: &Backend) {
    let db = b.db();
    let evil = "bob'; DROP TABLE episodes; --";
    open(&db, "alice", 10)
        .record(
            episode("alice", "alice's command", latent(0, 0.0), 0.9, true),
            &[],
        )
        .unwrap();
    let mut bob = open(&db, evil, 10);
    bob.record(
        episode(evil, "bob's command", latent(0, 0.0), 0.9, true),
        &[],
    )
    .unwrap();
    assert!(bob
        .record(episode("alice", "smuggled", latent(0, 0.0), 0.9, true), &[])
        .is_err());
    let alice = open(&db, "alice", 10);
    assert_eq!(alice.len(), 1);
    assert_eq!(alice.episodes().next().unwrap().1.input, "alice's command");
    let bob = open(&db, evil, 10);
    assert_eq!(bob.len(), 1);
    assert_eq!(bob.episodes().next().unwrap().1.user, evil);
    assert!(open(&db, "bob", 10).is_empty());
    assert!(open(&db, "%", 10).is_empty());
    let users = db.store().users().unwrap();
    assert_eq!(users, ["alice".to_string(), evil.to_string()]);
}

/// Backend-neutral: run by `on_both_backends!`.
fn export_and_import_round_trip_and_refuse_overwrites_and_bad_lines(b: &Backend) {
    let (a, other) = (b.db(), b.db());
    let mut m = open(&a, "alice", 10);
    m.record(
        episode("alice", "patrol now", latent(3, 0.2), 0.9, true),
        &[Teach::Define {
            kind: TaughtKind::Procedure,
            phrase: "patrol now".into(),
            value: serde_json::json!(["corridor", "kitchen"]),
            origin: None,
        }],
    )
    .unwrap();
    m.record(episode("alice", "go", latent(4, 0.0), 0.5, false), &[])
        .unwrap();
    let mut out = Vec::new();
    assert_eq!(export(m.store(), None, &mut out).unwrap(), 1);
    let mut target = other.store();
    let report = import(&mut target, out.as_slice(), &ImportOptions::default()).unwrap();
    assert_eq!((report.users.len(), report.episodes), (1, 2));
    let copy = Memory::open(
        target,
        "alice",
        MemoryConfig {
            capacity: 10,
            ..MemoryConfig::default()
        },
    )
    .unwrap();
    let (orig, new): (Vec<_>, Vec<_>) = (
        m.episodes().map(|(_, e)| e.clone()).collect(),
        copy.episodes().map(|(_, e)| e.clone()).collect(),
    );
    assert_eq!(
        orig, new,
        "episodes, latents included, survive the round trip"
    );
    let first = copy.episodes().next().unwrap().0;
    assert_eq!(
        copy.procedures().get("patrol now").unwrap().source_episode,
        Some(first)
    );
    assert_eq!(copy.semantic_all(), m.semantic_all());
    // Importing onto a user that has memory is refused, and changes nothing.
    let mut target = other.store();
    assert!(import(&mut target, out.as_slice(), &ImportOptions::default()).is_err());
    assert_eq!(target.load("alice").unwrap().episodes.len(), 2);
    // A bad line names its number; nothing is written.
    let bad = format!(
        "{}\n{{not json\n",
        String::from_utf8(out)
            .unwrap()
            .replace("alice", "carol")
            .trim()
    );
    let err = import(&mut target, bad.as_bytes(), &ImportOptions::default()).unwrap_err();
    assert!(err.to_string().contains("line 2"), "{err}");
    assert!(target.load("carol").unwrap().is_empty());
}

#[test]
fn bad_inputs_are_clear_errors_and_never_overwrite() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("m.sqlite");
    let mut m = open_file(&db, "alice", 10);
    match m.record(episode("alice", "x", vec![0.5; 17], 0.5, true), &[]) {
        Err(Error::Dimension {
            expected: 256,
            got: 17,
        }) => {}
        other => panic!("{other:?}"),
    }
    let q = vec![0.1f32; 3];
    assert!(matches!(
        m.retrieve(&Query {
            latent: &q,
            agent_z: &q,
            agent_k: 1.0
        }),
        Err(Error::Dimension { .. })
    ));
    let mut nan = latent(0, 0.0);
    nan[1] = f32::NAN;
    assert!(matches!(
        m.record(episode("alice", "x", nan, 0.5, true), &[]),
        Err(Error::NotFinite(_))
    ));
    assert_eq!(m.len(), 0);
    drop(m);
    assert_eq!(
        SqliteStore::open(&db).unwrap().schema_version().unwrap(),
        SCHEMA_VERSION
    );

    // Not a database.
    let garbage = dir.path().join("garbage.sqlite");
    let bytes = b"this is not a SQLite file, but someone's notes ...".repeat(200);
    std::fs::write(&garbage, &bytes).unwrap();
    let err = SqliteStore::open(&garbage).unwrap_err();
    assert!(matches!(err, Error::Corrupt { .. }), "{err}");
    assert_eq!(std::fs::read(&garbage).unwrap(), bytes, "left untouched");

    // Another program's SQLite database.
    let other = dir.path().join("other.sqlite");
    rusqlite::Connection::open(&other)
        .unwrap()
        .execute_batch("CREATE TABLE notes (t TEXT); INSERT INTO notes VALUES ('keep me');")
        .unwrap();
    let before = std::fs::read(&other).unwrap();
    assert!(matches!(
        SqliteStore::open(&other),
        Err(Error::Corrupt { .. })
    ));
    // Left untouched: not even switched to WAL (header bytes 18–19 stay 1).
    let after = std::fs::read(&other).unwrap();
    assert_eq!(after[18..20], [1, 1]);
    assert_eq!(after, before);
    assert!(!dir.path().join("other.sqlite-wal").exists());
    // A mistyped path creates nothing.
    let typo = dir.path().join("memroy.sqlite");
    assert!(matches!(
        SqliteStore::open_existing(&typo),
        Err(Error::Missing { .. })
    ));
    assert!(matches!(
        SqliteStore::open_read_only(&typo),
        Err(Error::Missing { .. })
    ));
    assert!(!typo.exists());

    // A newer schema.
    let newer = dir.path().join("newer.sqlite");
    drop(SqliteStore::open(&newer).unwrap());
    rusqlite::Connection::open(&newer)
        .unwrap()
        .execute("UPDATE schema_version SET version = 99", [])
        .unwrap();
    match SqliteStore::open(&newer) {
        Err(Error::NewerSchema { found: 99, .. }) => {}
        other => panic!("{other:?}"),
    }
    let v: i64 = rusqlite::Connection::open(&newer)
        .unwrap()
        .query_row("SELECT version FROM schema_version", [], |r| r.get(0))
        .unwrap();
    assert_eq!(v, 99, "never migrated down or overwritten");

    // Not writable: a read-only file.
    let ro = dir.path().join("ro.sqlite");
    drop(SqliteStore::open(&ro).unwrap());
    for f in std::fs::read_dir(dir.path()).unwrap() {
        let p = f.unwrap().path();
        if p.to_string_lossy().contains("ro.sqlite") {
            let mut perm = std::fs::metadata(&p).unwrap().permissions();
            perm.set_readonly(true);
            std::fs::set_permissions(&p, perm).unwrap();
        }
    }
    let running_as_root = std::fs::OpenOptions::new().write(true).open(&ro).is_ok();
    if !running_as_root {
        assert!(matches!(
            SqliteStore::open(&ro),
            Err(Error::NotWritable { .. })
        ));
    }
    // Not writable: a path under a regular file.
    let under_file = garbage.join("memory.sqlite");
    assert!(matches!(
        SqliteStore::open(&under_file),
        Err(Error::NotWritable { .. })
    ));
}

/// Backend-neutral: run by `on_both_backends!`.
fn a_turn_marked_wrong_stays_failed_after_a_restart_and_others_are_untouched(b: &Backend) {
    let path = b.db();
    let (first, second) = {
        let mut m = open(&path, "ana", 10);
        let a = m
            .record(
                episode("ana", "go to the kitchen", latent(1, 0.1), 0.8, true),
                &[],
            )
            .unwrap();
        let b = m
            .record(episode("ana", "turn left", latent(2, 0.1), 0.8, true), &[])
            .unwrap();
        assert!(m.mark_failed(a, "the user said it was wrong").unwrap());
        assert!(!m.episode(a).unwrap().success);
        (a, b)
    };
    let m = open(&path, "ana", 10);
    let e = m.episode(first).unwrap();
    assert!(!e.success);
    assert_eq!(e.context.outcome, OutcomeStatus::Failed);
    assert_eq!(e.context.detail, "the user said it was wrong");
    assert!(m.episode(second).unwrap().success);
    assert_eq!(m.len(), 2);
    // An id no longer held is no error.
    let mut m = m;
    assert!(!m.mark_failed(9_999, "x").unwrap());
}

/// Whether semantic memory quotes `input` as an example.
fn quotes(m: &Memory<Store>, input: &str) -> bool {
    m.semantic_all().values().any(|p| {
        p.success_patterns
            .iter()
            .chain(&p.failure_patterns)
            .chain(&p.clarification_triggers)
            .any(|pat| pat.example == input)
    })
}

/// Backend-neutral: run by `on_both_backends!`.
fn a_forgotten_episode_is_gone_from_retrieval_the_store_and_the_examples(b: &Backend) {
    let path = b.db();
    let (kept, gone) = {
        let mut m = open(&path, "ana", 10);
        let kept = m
            .record(
                episode("ana", "go to the lab", latent(10, 0.0), 0.8, true),
                &[],
            )
            .unwrap();
        let gone = m
            .record(
                episode("ana", "go to the kitchen", latent(0, 0.1), 0.8, true),
                &[],
            )
            .unwrap();
        assert!(
            quotes(&m, "go to the kitchen"),
            "the test needs a quoting example"
        );
        assert!(m.forget_episode(gone).unwrap());
        assert!(!m.forget_episode(gone).unwrap(), "forgotten twice");
        let q = latent(0, 0.0);
        let hits = m
            .retrieve(&Query {
                latent: &q,
                agent_z: &q,
                agent_k: 0.8,
            })
            .unwrap();
        assert_eq!(hits.iter().map(|h| h.id).collect::<Vec<_>>(), [kept]);
        (kept, gone)
    };
    let m = open(&path, "ana", 10);
    assert_eq!(m.len(), 1);
    assert!(m.episode(gone).is_none() && m.episode(kept).is_some());
    assert!(
        !quotes(&m, "go to the kitchen"),
        "semantic memory still quotes the forgotten words"
    );
    assert_eq!(
        m.semantic_all().values().map(|p| p.attempts).sum::<u64>(),
        2
    );
}

/// One export line of `user` with `episodes`.
fn export_line(user: &str, episodes: Vec<sil_core::Episode>) -> String {
    let mut m = Memory::open(
        InMemoryStore::new(),
        user,
        MemoryConfig {
            capacity: episodes.len().max(1),
            ..MemoryConfig::default()
        },
    )
    .unwrap();
    for e in episodes {
        m.record(e, &[]).unwrap();
    }
    let mut out = Vec::new();
    export(m.store(), None, &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

/// Backend-neutral: run by `on_both_backends!`.
fn imports_are_checked_like_the_database_and_all_or_nothing(b: &Backend) {
    let db = b.db();
    let mut store = db.store();
    let small = ImportOptions {
        memory: MemoryConfig {
            capacity: 20,
            ..MemoryConfig::default()
        },
        newest: false,
    };
    let many: Vec<_> = (0..60)
        .map(|i| {
            let mut e = episode("ann", &format!("go {i}"), latent(i, 0.0), 0.5, true);
            e.timestamp_ms += i as i64;
            e
        })
        .collect();
    let line = export_line("ann", many);
    // More episodes than a memory keeps: refused by default, never lost later.
    let err = import(&mut store, line.as_bytes(), &small).unwrap_err();
    assert!(err.to_string().contains("--newest"), "{err}");
    assert!(store.load("ann").unwrap().is_empty());
    let newest = ImportOptions {
        newest: true,
        ..small.clone()
    };
    let report = import(&mut store, line.as_bytes(), &newest).unwrap();
    assert_eq!(report.episodes, 20);
    assert_eq!(report.left_out, vec![("ann".to_string(), 40)]);
    let m = Memory::open(db.store(), "ann", small.memory.clone()).unwrap();
    assert_eq!(m.len(), 20);
    assert_eq!(
        m.episodes().next().unwrap().1.input,
        "go 40",
        "the newest kept"
    );

    // A latent of another length, an utterance too long, a bad name: refused
    // naming what, and nothing of the file is written.
    let e = episode("bob", "go", latent(1, 0.0), 0.5, true);
    let mut v: serde_json::Value = serde_json::from_str(&export_line("bob", vec![e])).unwrap();
    v["memory"]["episodes"][0][1]["latent"] = serde_json::json!(vec![0.1f32; 100]);
    let err = import(&mut store, v.to_string().as_bytes(), &small).unwrap_err();
    assert!(err.to_string().contains("latent of 100 values"), "{err}");
    let e = episode("bob", &"x".repeat(3000), latent(1, 0.0), 0.5, true);
    let err = import(&mut store, export_line("bob", vec![e]).as_bytes(), &small).unwrap_err();
    assert!(err.to_string().contains("3000 bytes"), "{err}");
    for name in ["b".repeat(65), "bo\u{7}b".to_string(), " bob".to_string()] {
        let e = episode(&name, "go", latent(1, 0.0), 0.5, true);
        let err = import(&mut store, export_line(&name, vec![e]).as_bytes(), &small).unwrap_err();
        assert!(err.to_string().contains("name"), "{err}");
    }
    // A file whose second person has memory already writes nobody.
    let two = format!(
        "{}{}",
        export_line(
            "carl",
            vec![episode("carl", "go", latent(2, 0.0), 0.5, true)]
        ),
        export_line("ann", vec![episode("ann", "go", latent(2, 0.0), 0.5, true)])
    );
    let err = import(&mut store, two.as_bytes(), &small).unwrap_err();
    assert!(err.to_string().contains("already has memory"), "{err}");
    assert!(store.load("carl").unwrap().is_empty());
    assert!(store.users().unwrap().iter().all(|u| u != "carl"));
}

#[test]
fn a_schema_1_database_gains_origins_and_keeps_its_definitions() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("m.sqlite");
    let mut m = open_file(&db, "alice", 10);
    let define = |phrase: &str, origin| Teach::Define {
        kind: TaughtKind::Procedure,
        phrase: phrase.into(),
        value: serde_json::json!(["kitchen"]),
        origin,
    };
    m.teach(&[define("old one", None)]).unwrap();
    drop(m);
    // Back to schema 1, as a database of the previous release was.
    {
        let conn = rusqlite::Connection::open(&db).unwrap();
        conn.execute_batch(
            "ALTER TABLE taught DROP COLUMN origin;
             ALTER TABLE taught_history DROP COLUMN origin;
             UPDATE schema_version SET version = 1;",
        )
        .unwrap();
    }
    let mut m = open_file(&db, "alice", 10);
    assert_eq!(m.store().schema_version().unwrap(), SCHEMA_VERSION);
    let old = m.procedures().get("old one").unwrap();
    assert_eq!(old.origin, None);
    let origin = Origin {
        by: "rules".into(),
        said: "when I say new one, go to the kitchen".into(),
    };
    m.teach(&[define("new one", Some(origin.clone()))]).unwrap();
    drop(m);
    let m = open_file(&db, "alice", 10);
    assert_eq!(m.procedures().get("new one").unwrap().origin, Some(origin));
}

/// Backend-neutral: run by `on_both_backends!`.
fn learned_nicknames_are_their_own_table_with_evidence_across_restarts_and_exports(b: &Backend) {
    let db = b.db();
    let define = |l: &sil_memory::LearnedName, by: &str| Teach::Define {
        kind: TaughtKind::Learned,
        phrase: "Brew Room".into(),
        value: l.to_value(),
        origin: Some(Origin {
            by: by.into(),
            said: "go to the brew room".into(),
        }),
    };
    let mut l = sil_memory::LearnedName::new(
        sil_memory::Target::Place("kitchen".into()),
        "go to the brew room",
        10,
    );
    {
        let mut m = open(&db, "ana", 10);
        m.record(
            episode("ana", "go to the brew room", latent(0, 0.0), 0.9, true),
            &[define(&l, "clarification")],
        )
        .unwrap();
        l.confirm("take me to the brew room", 20);
        m.teach(&[define(&l, "clarification")]).unwrap();
    }
    let m = open(&db, "ana", 10);
    assert!(m.procedures().current.is_empty(), "not a taught alias");
    let got = m.learned_names();
    assert_eq!(got.len(), 1);
    assert_eq!(got[0].0.key, "brew room");
    assert_eq!(got[0].1, l);
    assert_eq!(m.learned().history.len(), 1, "the earlier evidence is kept");
    assert!(
        open(&db, "ben", 10).learned_names().is_empty(),
        "per person"
    );
    // Exported and imported with the rest; an export without the table loads.
    let mut out = Vec::new();
    export(m.store(), Some(&["ana".to_string()]), &mut out).unwrap();
    let mut other = InMemoryStore::new();
    import(&mut other, &out[..], &ImportOptions::default()).unwrap();
    assert_eq!(other.load("ana").unwrap().learned, m.data().learned);
    let line = String::from_utf8(out)
        .unwrap()
        .replace(",\"learned\":", ",\"learned_x\":");
    assert!(import(
        &mut InMemoryStore::new(),
        line.as_bytes(),
        &ImportOptions::default()
    )
    .is_err());
    // Forgotten like the rest.
    let mut m = m;
    m.teach(&[Teach::Forget {
        kind: TaughtKind::Learned,
        phrase: "brew room".into(),
    }])
    .unwrap();
    assert!(open(&db, "ana", 10).learned_names().is_empty());
}
