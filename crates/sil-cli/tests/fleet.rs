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
