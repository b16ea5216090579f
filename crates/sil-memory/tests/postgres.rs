//! What only the PostgreSQL store does: a database that is not SIL's or is
//! newer is refused untouched, robots sharing one database see each other's
//! writes and lose none when they write at once, a memory moves from SQLite
//! to PostgreSQL and back exactly, and a server restart under a store is an
//! error, then the store goes on; a person's state is written only over the
//! version it follows, and goes with the person. Needs `SIL_TEST_PG` (see
//! `common/backend.rs`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::backend::{pg_url, with_database, Backend, Cluster, Db};
use common::{episode, latent};
use sil_memory::{
    export, migrate, Error, Memory, MemoryConfig, MemoryStore, PersonStateWrite, PgStore, PhiFiles,
    SqliteStore, StateSaved, TaughtKind, Teach, PG_SCHEMA_VERSION,
};

/// A fresh PostgreSQL database's URL, or `None` (skipped) without a server.
fn fresh(b: &Backend) -> String {
    match b.db() {
        Db::Postgres(url) => url,
        Db::Sqlite(_) => unreachable!("a PostgreSQL backend"),
    }
}

fn memory(url: &str, user: &str) -> Memory<PgStore> {
    Memory::open(PgStore::open(url).unwrap(), user, MemoryConfig::default()).unwrap()
}

fn alias(phrase: &str, to: &str) -> Teach {
    Teach::Define {
        kind: TaughtKind::Procedure,
        phrase: phrase.into(),
        value: serde_json::json!({ "sequence": [to] }),
        origin: None,
    }
}

#[test]
fn another_programs_database_and_a_newer_schema_are_refused_untouched() {
    let Some(b) = Backend::postgres() else { return };
    let url = fresh(&b);
    let mut c = postgres::Client::connect(&url, postgres::NoTls).unwrap();
    c.batch_execute("CREATE TABLE invoices (id INT)").unwrap();
    let e = PgStore::open(&url).unwrap_err();
    assert!(matches!(e, Error::NotSilDatabase { .. }), "{e}");
    let tables: i64 = c
        .query_one(
            "SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'",
            &[],
        )
        .unwrap()
        .get(0);
    assert_eq!(tables, 1, "nothing was created");

    let url = fresh(&b);
    drop(PgStore::open(&url).unwrap());
    let mut c = postgres::Client::connect(&url, postgres::NoTls).unwrap();
    c.execute(
        "UPDATE sil_schema SET version = $1",
        &[&(PG_SCHEMA_VERSION + 1)],
    )
    .unwrap();
    let e = PgStore::open(&url).unwrap_err();
    assert!(matches!(e, Error::NewerPgSchema { .. }), "{e}");
    // A database that does not exist, or holds no memory, is not created by
    // the commands that only read or change one.
    let e = PgStore::open_existing(&with_database(&url, "sil_no_such_db")).unwrap_err();
    assert!(e.to_string().contains("does not exist"), "{e}");
    let e = PgStore::open_existing(&fresh(&b)).unwrap_err();
    assert!(matches!(e, Error::NoPgMemory { .. }), "{e}");
    // The password stays out of messages.
    let secret = url.replacen("postgres@", "postgres:hunter2@", 1);
    if secret != url {
        let e = PgStore::open(&with_database(&secret, "sil_no_such_db")).unwrap_err();
        assert!(!e.to_string().contains("hunter2"), "{e}");
    }
}

#[test]
fn two_robots_see_each_others_writes_and_lose_none_writing_at_once() {
    let Some(b) = Backend::postgres() else { return };
    let url = fresh(&b);
    let mut robot1 = memory(&url, "alice");
    robot1
        .record(
            episode(
                "alice",
                "patrol means the kitchen",
                latent(1, 0.0),
                0.9,
                true,
            ),
            &[alias("patrol", "kitchen")],
        )
        .unwrap();
    // A second robot opening alice's memory knows the alias.
    let robot2 = memory(&url, "alice");
    assert!(robot2.procedures().get("patrol").is_some());

    // Four robots, two people, 25 turns each, all at once.
    let handles: Vec<_> = (0..4)
        .map(|r| {
            let url = url.clone();
            std::thread::spawn(move || {
                let user = if r % 2 == 0 { "alice" } else { "bob" };
                let mut m = memory(&url, user);
                for i in 0..25 {
                    m.record(
                        episode(
                            user,
                            &format!("robot {r} turn {i}"),
                            latent(i, 0.0),
                            0.8,
                            true,
                        ),
                        &[alias(&format!("name {r} {i}"), "lab")],
                    )
                    .unwrap();
                }
            })
        })
        .collect();
    for h in handles {
        h.join().unwrap();
    }
    let store = PgStore::open(&url).unwrap();
    let alice = store.load("alice").unwrap();
    let bob = store.load("bob").unwrap();
    assert_eq!(alice.episodes.len(), 1 + 50);
    assert_eq!(bob.episodes.len(), 50);
    assert_eq!(alice.procedures.current.len(), 1 + 50);
    assert_eq!(bob.procedures.current.len(), 50);
    // The semantic entry both robots of a person updated counts every turn.
    let attempts = |d: &sil_memory::UserData| d.semantic.values().map(|p| p.attempts).sum::<u64>();
    assert_eq!((attempts(&alice), attempts(&bob)), (51, 50));
    let mut ids: Vec<i64> = alice
        .episodes
        .iter()
        .chain(&bob.episodes)
        .map(|(id, _)| *id)
        .collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), 101, "no id given twice");
    let (counts, dangling) = store.census().unwrap();
    assert_eq!(counts[0], ("episodes".to_string(), 101));
    assert_eq!(dangling, 0);
}

/// Robot `m` after a refresh holds exactly what a robot opening the
/// memory afresh (reading every row) holds.
fn holds_what_is_stored(m: &mut Memory<PgStore>, url: &str, step: &str) {
    m.refresh().unwrap();
    let afresh = Memory::open(PgStore::open(url).unwrap(), m.user(), m.config().clone()).unwrap();
    assert_eq!(m.data(), afresh.data(), "{step}");
}

#[test]
fn a_robot_that_reads_only_what_changed_holds_what_a_full_read_holds() {
    let Some(b) = Backend::postgres() else { return };
    let url = fresh(&b);
    // A small capacity, so that turns evict too.
    let config = MemoryConfig {
        capacity: 6,
        ..MemoryConfig::default()
    };
    let open = || Memory::open(PgStore::open(&url).unwrap(), "alice", config.clone()).unwrap();
    let mut robots = [open(), open()];
    let mut seed = 7u64;
    let mut next = |n: u64| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) % n
    };
    for step in 0..60 {
        let r = next(2) as usize;
        let m = &mut robots[r];
        let what = match next(6) {
            0..=2 => {
                let teach = if next(2) == 0 {
                    vec![alias(&format!("name {}", next(4)), "lab")]
                } else {
                    Vec::new()
                };
                m.record(
                    episode(
                        "alice",
                        &format!("turn {step}"),
                        latent(step, 0.1),
                        0.8,
                        true,
                    ),
                    &teach,
                )
                .unwrap();
                "record"
            }
            3 => {
                let first = m.episodes().next().map(|(id, _)| id);
                if let Some(id) = first {
                    m.forget_episode(id).unwrap();
                }
                "forget an episode"
            }
            4 => {
                let last = m.episodes().last().map(|(id, _)| id);
                if let Some(id) = last {
                    m.mark_failed(id, "it went to the wrong room").unwrap();
                }
                "mark failed"
            }
            _ => {
                m.teach(&[Teach::Forget {
                    kind: TaughtKind::Procedure,
                    phrase: format!("name {}", next(4)),
                }])
                .unwrap();
                "forget a name"
            }
        };
        for m in &mut robots {
            holds_what_is_stored(m, &url, &format!("step {step} ({what} on robot {r})"));
        }
    }
    // The person forgotten and their memory imported again under them.
    let mut admin = PgStore::open(&url).unwrap();
    let kept = admin.load("alice").unwrap();
    admin.delete_user("alice").unwrap();
    holds_what_is_stored(&mut robots[0], &url, "after forgetting the person");
    admin.import_user("alice", &kept).unwrap();
    for m in &mut robots {
        holds_what_is_stored(m, &url, "after an import");
    }
    // Robots writing at once: each then holds what is stored.
    std::thread::scope(|scope| {
        for m in &mut robots {
            scope.spawn(move || {
                for i in 0..10 {
                    m.record(
                        episode("alice", &format!("at once {i}"), latent(i, 0.2), 0.7, true),
                        &[alias(&format!("at once {i}"), "kitchen")],
                    )
                    .unwrap();
                }
            });
        }
    });
    for m in &mut robots {
        holds_what_is_stored(m, &url, "after writing at once");
    }
}

#[test]
fn a_memory_moves_from_sqlite_to_postgres_and_back_exactly() {
    let Some(b) = Backend::postgres() else { return };
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("robot.sqlite");
    for user in ["ana", "ben"] {
        let mut m = Memory::open(
            SqliteStore::open(&file).unwrap(),
            user,
            MemoryConfig::default(),
        )
        .unwrap();
        for i in 0..5 {
            m.record(
                episode(
                    user,
                    &format!("{user} says {i}"),
                    latent(i, 0.1),
                    0.7,
                    i % 2 == 0,
                ),
                &[alias(&format!("{user} word"), &format!("room {i}"))],
            )
            .unwrap();
        }
        m.teach(&[Teach::Forget {
            kind: TaughtKind::Procedure,
            phrase: format!("{user} word"),
        }])
        .unwrap();
    }
    let sqlite = SqliteStore::open(&file).unwrap();
    let url = fresh(&b);
    let mut pg = PgStore::open(&url).unwrap();
    let r = migrate(&sqlite, &mut pg).unwrap();
    assert_eq!((r.users, r.episodes), (2, 10));
    let (mut a, mut c) = (Vec::new(), Vec::new());
    export(&sqlite, None, &mut a).unwrap();
    export(&pg, None, &mut c).unwrap();
    assert_eq!(a, c, "the same export, episode ids included");
    // Into a target that holds memory: refused.
    assert!(migrate(&sqlite, &mut pg).is_err());
    // New episodes on PostgreSQL get ids after the migrated ones.
    let mut m = Memory::open(pg, "ana", MemoryConfig::default()).unwrap();
    let top = a_max_id(&sqlite);
    let id = m
        .record(episode("ana", "after", latent(9, 0.0), 0.9, true), &[])
        .unwrap();
    assert!(id > top, "{id} after {top}");
    // And back to a new SQLite file.
    let back = dir.path().join("back.sqlite");
    let pg = PgStore::open(&url).unwrap();
    let mut file2 = SqliteStore::open(&back).unwrap();
    let r = migrate(&pg, &mut file2).unwrap();
    assert_eq!((r.users, r.episodes), (2, 11));
}

fn a_max_id(store: &SqliteStore) -> i64 {
    store
        .users()
        .unwrap()
        .iter()
        .flat_map(|u| store.load(u).unwrap().episodes)
        .map(|(id, _)| id)
        .max()
        .unwrap()
}

#[test]
fn a_server_restart_is_an_error_then_the_store_goes_on() {
    if let Err(why) = pg_url() {
        eprintln!("skipped: {why}");
        return;
    }
    let server = Cluster::start();
    let mut m = memory(&server.url, "alice");
    m.record(episode("alice", "before", latent(1, 0.0), 0.9, true), &[])
        .unwrap();
    server.stop();
    // Down: an error that says so, and nothing changes in the memory.
    let e = m
        .record(
            episode("alice", "while down", latent(2, 0.0), 0.9, true),
            &[],
        )
        .unwrap_err();
    server.resume();
    assert!(matches!(e, Error::Unavailable { .. }), "{e}");
    assert!(e.to_string().contains("unavailable"), "{e}");
    assert_eq!(m.len(), 1);
    // Up again: the connection is reopened at the next call.
    m.record(episode("alice", "after", latent(2, 0.0), 0.9, true), &[])
        .unwrap();
    let store = PgStore::open(&server.url).unwrap();
    let inputs: Vec<String> = store
        .load("alice")
        .unwrap()
        .episodes
        .into_iter()
        .map(|(_, e)| e.input)
        .collect();
    assert_eq!(inputs, ["before", "after"]);
}

#[test]
fn a_robot_sees_another_robots_write_at_its_next_refresh_and_not_its_own() {
    let Some(b) = Backend::postgres() else { return };
    let url = fresh(&b);
    let mut robot1 = memory(&url, "alice");
    let mut robot2 = memory(&url, "alice");
    assert!(!robot2.refresh().unwrap(), "nothing written yet");
    robot1
        .record(
            episode(
                "alice",
                "patrol means the kitchen",
                latent(1, 0.0),
                0.9,
                true,
            ),
            &[alias("patrol", "kitchen")],
        )
        .unwrap();
    assert!(!robot1.refresh().unwrap(), "its own write is not read back");
    assert!(robot2.procedures().get("patrol").is_none());
    assert!(robot2.refresh().unwrap());
    assert!(robot2.procedures().get("patrol").is_some());
    assert_eq!(robot2.len(), 1);
    assert!(!robot2.refresh().unwrap(), "read once");
    // Both write, one after the other: each sees the other's next.
    robot2
        .record(
            episode("alice", "from robot 2", latent(2, 0.0), 0.9, true),
            &[],
        )
        .unwrap();
    robot1
        .record(
            episode("alice", "from robot 1", latent(3, 0.0), 0.9, true),
            &[],
        )
        .unwrap();
    // Robot 1 had to read robot 2's write to compute its own (its
    // semantic entry counts both); robot 2 reads robot 1's at its refresh.
    assert!(!robot1.refresh().unwrap(), "read already");
    assert!(robot2.refresh().unwrap());
    assert_eq!((robot1.len(), robot2.len()), (3, 3));
    let attempts = |m: &Memory<PgStore>| m.semantic_all().values().map(|p| p.attempts).sum::<u64>();
    assert_eq!((attempts(&robot1), attempts(&robot2)), (3, 3));
    // Forgetting on one robot is seen on the other.
    robot1
        .teach(&[Teach::Forget {
            kind: TaughtKind::Procedure,
            phrase: "patrol".into(),
        }])
        .unwrap();
    assert!(robot2.refresh().unwrap());
    assert!(robot2.procedures().get("patrol").is_none());
}

#[test]
fn a_person_state_is_written_only_over_the_version_it_follows() {
    let Some(b) = Backend::postgres() else { return };
    let url = fresh(&b);
    let (mut one, mut two) = (PgStore::open(&url).unwrap(), PgStore::open(&url).unwrap());
    assert!(one.keeps_person_state());
    assert_eq!(one.person_state("alice", 0).unwrap(), None);
    let phi = PhiFiles {
        name: "phi-0000000003".into(),
        manifest: b"{}".to_vec(),
        tensors: vec![7; 300_000],
    };
    let write = |follows, session, phi| PersonStateWrite {
        follows,
        session,
        phi,
        by: "test",
    };
    // Two robots' first writes: one inserts, the other is told.
    assert_eq!(
        one.save_person_state("alice", &write(0, "{\"a\":1}", Some(&phi)))
            .unwrap(),
        StateSaved::Saved(1)
    );
    assert_eq!(
        two.save_person_state("alice", &write(0, "{\"b\":1}", None))
            .unwrap(),
        StateSaved::Conflict
    );
    let seen = two.person_state("alice", 0).unwrap().unwrap();
    assert_eq!((seen.version, seen.session.as_str()), (1, "{\"a\":1}"));
    assert_eq!(seen.phi.as_ref(), Some(&phi));
    // A write over the version read: the checkpoint is kept when none comes.
    assert_eq!(
        two.save_person_state("alice", &write(1, "{\"b\":2}", None))
            .unwrap(),
        StateSaved::Saved(2)
    );
    assert_eq!(
        one.save_person_state("alice", &write(1, "{\"a\":2}", None))
            .unwrap(),
        StateSaved::Conflict,
        "a stale version is refused"
    );
    assert_eq!(one.person_state("alice", 2).unwrap(), None, "nothing newer");
    let now = one.person_state("alice", 1).unwrap().unwrap();
    assert_eq!((now.version, now.session.as_str()), (2, "{\"b\":2}"));
    assert_eq!(now.phi, Some(phi.clone()));
    assert_eq!(one.person_state("bob", 0).unwrap(), None);
    // A migration between two fleet databases takes the state along.
    Memory::open(
        PgStore::open(&url).unwrap(),
        "alice",
        MemoryConfig::default(),
    )
    .unwrap()
    .record(episode("alice", "go", latent(1, 0.0), 0.9, true), &[])
    .unwrap();
    let mut other = PgStore::open(&fresh(&b)).unwrap();
    let r = migrate(&one, &mut other).unwrap();
    assert_eq!((r.users, r.states), (1, 1));
    let moved = other.person_state("alice", 0).unwrap().unwrap();
    assert_eq!((moved.session, moved.phi), (now.session, now.phi));
    // Forgetting the person leaves a tombstone under a newer version: a
    // robot's write over what it read before is refused, and the next
    // write over the tombstone starts the person afresh.
    one.delete_user("alice").unwrap();
    let gone = two.person_state("alice", 0).unwrap().unwrap();
    assert!(gone.forgotten && gone.session.is_empty() && gone.phi.is_none());
    assert_eq!(gone.version, 3);
    assert_eq!(
        two.save_person_state("alice", &write(2, "{\"b\":3}", Some(&phi)))
            .unwrap(),
        StateSaved::Conflict,
        "a state from before the forgetting is refused"
    );
    assert_eq!(one.users().unwrap(), Vec::<String>::new());
    let mut empty = PgStore::open(&fresh(&b)).unwrap();
    assert_eq!(migrate(&one, &mut empty).unwrap().states, 0);
    assert_eq!(
        two.save_person_state("alice", &write(3, "{\"c\":1}", None))
            .unwrap(),
        StateSaved::Saved(4)
    );
    let back = one.person_state("alice", 0).unwrap().unwrap();
    assert!(!back.forgotten && back.phi.is_none(), "nothing of before");
    assert_eq!(back.session, "{\"c\":1}");
    // A person never stored is forgotten under a tombstone too (a robot
    // may hold their folder from before it joined the fleet).
    one.delete_user("carol").unwrap();
    assert!(one.person_state("carol", 0).unwrap().unwrap().forgotten);
}
