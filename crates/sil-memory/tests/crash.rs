//! Crash safety (issue 6): a child process writes turns in a loop and is
//! killed with SIGKILL at random moments, many times; after each kill every
//! turn it reported as committed is in the database, and
//! `PRAGMA integrity_check` passes.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use rand::{Rng, SeedableRng};
use sil_memory::{Memory, MemoryConfig, MemoryStore, SqliteStore};
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::time::Duration;

const DB_VAR: &str = "SIL_CRASH_TEST_DB";
const USER: &str = "crash";

fn config() -> MemoryConfig {
    MemoryConfig {
        capacity: 1_000_000,
        ..MemoryConfig::default()
    }
}

/// The writer: run by `killed_writers_lose_no_committed_turn` in a child
/// process (ignored in normal runs, where it has no database to write).
#[test]
#[ignore = "the child process of killed_writers_lose_no_committed_turn"]
fn crash_writer_child() {
    let path = std::env::var(DB_VAR).expect("run by the crash test");
    let store = SqliteStore::open(std::path::Path::new(&path)).unwrap();
    let mut memory = Memory::open(store, USER, config()).unwrap();
    let stdout = std::io::stdout();
    for i in 0u64.. {
        let input = format!("turn {i} of pid {}", std::process::id());
        let e = common::episode(
            USER,
            &input,
            common::latent(i as usize, 0.5),
            0.8,
            i % 3 != 0,
        );
        let id = memory.record(e, &[]).unwrap();
        let mut out = stdout.lock();
        writeln!(out, "committed {id} {input}").unwrap();
        out.flush().unwrap();
    }
}

#[test]
fn killed_writers_lose_no_committed_turn() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("memory.sqlite");
    let mut rng = rand::rngs::StdRng::seed_from_u64(42);
    let mut committed: Vec<(i64, String)> = Vec::new();
    let rounds = 25;
    for round in 0..rounds {
        let mut child = Command::new(std::env::current_exe().unwrap())
            .args([
                "crash_writer_child",
                "--exact",
                "--ignored",
                "--nocapture",
                "--test-threads=1",
            ])
            .env(DB_VAR, &db)
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let stdout = child.stdout.take().unwrap();
        let reader = std::thread::spawn(move || {
            BufReader::new(stdout)
                .lines()
                .map_while(|l| l.ok())
                .filter_map(|l| {
                    let rest = l.strip_prefix("committed ")?;
                    let (id, input) = rest.split_once(' ')?;
                    Some((id.parse::<i64>().ok()?, input.to_string()))
                })
                .collect::<Vec<_>>()
        });
        // Kill at a random moment: sometimes while it opens the database,
        // mostly in the middle of its stream of commits.
        std::thread::sleep(Duration::from_millis(rng.random_range(5..250)));
        child.kill().unwrap(); // SIGKILL on Unix
        child.wait().unwrap();
        let reported = reader.join().unwrap();
        committed.extend(reported);

        let store = SqliteStore::open(&db).unwrap();
        assert_eq!(store.integrity_check().unwrap(), "ok", "round {round}");
        let data = store.load(USER).unwrap();
        let stored: std::collections::HashMap<i64, &str> = data
            .episodes
            .iter()
            .map(|(id, e)| (*id, e.input.as_str()))
            .collect();
        for (id, input) in &committed {
            assert_eq!(
                stored.get(id),
                Some(&input.as_str()),
                "round {round}: turn {id} lost"
            );
        }
        // Semantic memory was written in the same transactions.
        let attempts = data.semantic.get("navigate").map_or(0, |p| p.attempts);
        assert_eq!(attempts as usize, data.episodes.len(), "round {round}");
    }
    assert!(
        committed.len() > 100,
        "the writers committed {} turns",
        committed.len()
    );
}
