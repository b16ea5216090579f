//! A fleet's memory on a real PostgreSQL server (`SIL_TEST_PG`; `.ci/run`
//! starts one): what a person taught one robot (one `sil chat`, its own
//! `SIL_HOME`) the next robot knows, and a robot's SQLite memory moves to
//! the server and back exactly with `sil memory migrate`.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::backend::{with_database, Backend, Db};
use std::path::Path;

/// `sil --threads 1 args…` in `home`, with `stdin`; its standard output.
fn sil(home: &Path, args: &[&str], stdin: &str) -> String {
    let mut all = vec!["--threads", "1"];
    all.extend_from_slice(args);
    let out = common::run(&all, stdin.as_bytes(), home);
    assert!(
        out.status.success(),
        "sil {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn what_alice_taught_one_robot_the_next_one_knows_and_memories_migrate_exactly() {
    let Some(b) = Backend::postgres() else { return };
    let (Db::Postgres(db), Db::Postgres(back)) = (b.db(), b.db()) else {
        unreachable!("PostgreSQL databases")
    };
    let (robot1, robot2) = (common::home_with_models(), common::home_with_models());
    let pg = db.as_str();
    let said = sil(
        robot1.path(),
        &["chat", "--db", pg, "--user", "alice"],
        "when I say patrol now, I mean go to the corridor and then the kitchen\n1\n",
    );
    assert!(said.to_lowercase().contains("patrol now"), "{said}");
    // Another robot (its own home, no files of the first) on the same server.
    let said = sil(
        robot2.path(),
        &["chat", "--db", pg, "--user", "alice"],
        "patrol now\n",
    );
    assert!(
        said.contains("Kitchen"),
        "robot 2 did not know alice's alias: {said}"
    );
    // Bob has taught nothing.
    let said = sil(
        robot2.path(),
        &["chat", "--db", pg, "--user", "bob"],
        "patrol now\n",
    );
    assert!(!said.contains("I'm at the Kitchen"), "{said}");
    let show = sil(robot2.path(), &["memory", "show", "--db", pg], "");
    assert!(
        show.contains("alice\t") && show.contains("1 procedures"),
        "{show}"
    );

    // The server's memory to a robot's file and back to a fresh database.
    let file = robot1.path().join("copy.sqlite");
    let file_arg = format!("sqlite:{}", file.display());
    let moved = sil(
        robot1.path(),
        &["memory", "migrate", "--from", pg, "--to", &file_arg],
        "",
    );
    assert!(moved.contains("moved 1 person and 2 episodes"), "{moved}");
    let moved = sil(
        robot1.path(),
        &["memory", "migrate", "--from", &file_arg, "--to", &back],
        "",
    );
    assert!(moved.contains("both export the same"), "{moved}");
    let export = |from: &str| sil(robot1.path(), &["memory", "export", "--db", from], "");
    assert_eq!(export(pg), export(&back), "exact, ids included");
    // Into a database that holds memory: refused, nothing written.
    let out = common::run(
        &["memory", "migrate", "--from", &file_arg, "--to", pg],
        b"",
        robot1.path(),
    );
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("holds memory already"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A database with no SIL memory is an error for the commands that read.
    let out = common::run(
        &[
            "memory",
            "show",
            "--db",
            &with_database(pg, "sil_no_such_db"),
        ],
        b"",
        robot1.path(),
    );
    assert!(!out.status.success());
}

#[test]
fn the_fleet_benchmark_runs_robots_at_once_and_finds_no_lost_write() {
    let Some(b) = Backend::postgres() else { return };
    let Db::Postgres(db) = b.db() else {
        unreachable!("a PostgreSQL database")
    };
    let home = common::home_with_models();
    let json = home.path().join("fleet.json");
    let json_arg = json.display().to_string();
    let args = [
        "bench",
        "fleet",
        "--db",
        &db,
        "--agents",
        "2",
        "--people",
        "2",
        "--turns",
        "4",
        "--think-ms",
        "20",
        "--json",
        &json_arg,
    ];
    let out = sil(home.path(), &args, "");
    assert!(out.contains("2 robot(s)"), "{out}");
    let phases: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let phases = phases.as_array().unwrap();
    let shape: Vec<(&str, u64)> = phases
        .iter()
        .map(|p| {
            (
                p["backend"].as_str().unwrap(),
                p["agents"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(shape, [("sqlite", 1), ("postgres", 1), ("postgres", 2)]);
    for p in phases {
        assert_eq!(p["turns"], 4 * 2 * p["agents"].as_u64().unwrap(), "{p}");
        for zero in ["errors", "lost_writes", "duplicated_writes"] {
            assert_eq!(p[zero], 0, "{p}");
        }
        assert!(p["store_calls_per_turn"].as_f64().unwrap() >= 1.0, "{p}");
        // Each person pauses between their four commands.
        assert_eq!(p["think_ms"], 20, "{p}");
        assert!(p["wall_s"].as_f64().unwrap() >= 2.0 * 3.0 * 0.020, "{p}");
    }
    // The two robots' people are in the database, with their state.
    let mut c = postgres::Client::connect(&db, postgres::NoTls).unwrap();
    let states: i64 = c
        .query_one("SELECT count(*) FROM person_state", &[])
        .unwrap()
        .get(0);
    assert_eq!(states, 4, "two people for each of the two robot counts");
    // Only a fleet's database is measured.
    let out = common::run(
        &["bench", "fleet", "--db", "/tmp/x.sqlite"],
        b"",
        home.path(),
    );
    assert!(!out.status.success());
}
