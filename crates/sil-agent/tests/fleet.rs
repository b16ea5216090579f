//! A fleet's robots on one PostgreSQL database (`SIL_TEST_PG`; `.ci/run`
//! starts one): what alice teaches robot 1 robot 2 uses at its next turn,
//! while both run; alice and bob at once on four robots lose no turn; and
//! with the memory server stopped under a running robot it says so and does
//! not move, then goes on when the server is back, nothing lost.
#![allow(clippy::unwrap_used, clippy::expect_used)]

#[path = "../../sil-memory/tests/common/backend.rs"]
mod backend;
mod common;

use backend::{pg_url, Backend, Cluster, Db};
use common::{agent_with, distance_to, say};
use sil_agent::{Agent, Variant};
use sil_memory::PgStore;
use std::path::Path;

/// Robot `robot`'s agent of `user` on the database at `url`, its state in
/// a folder of that robot.
fn robot(url: &str, user: &str, robot: &Path) -> Agent {
    agent_with(
        Variant::Full,
        Box::new(PgStore::open(url).unwrap()),
        Some(&robot.join("state").join(user)),
        user,
    )
}

fn pg(b: &Backend) -> String {
    match b.db() {
        Db::Postgres(url) => url,
        Db::Sqlite(_) => unreachable!("a PostgreSQL backend"),
    }
}

#[test]
fn what_alice_teaches_robot_1_robot_2_uses_at_its_next_turn() {
    let Some(b) = Backend::postgres() else { return };
    let url = pg(&b);
    let (dir1, dir2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let mut one = robot(&url, "alice", dir1.path());
    let mut two = robot(&url, "alice", dir2.path());
    let (r, _) = say(&mut two, "patrol now");
    assert!(!r.success(), "nobody taught it yet: {:?}", r.said);
    let (r, _) = say(
        &mut one,
        "when I say patrol now, I mean go to the corridor and then the kitchen",
    );
    if r.asked {
        say(&mut one, "1");
    }
    assert!(one.memory().procedures().get("patrol now").is_some());
    // Robot 2, still running, knows it at its next turn.
    let (r, _) = say(&mut two, "patrol now");
    assert!(
        r.success() && r.said.join(" ").contains("Kitchen"),
        "{:?}",
        r.said
    );
    assert!(distance_to(&two, "kitchen") < 1.0);
    // Bob, on robot 2, does not.
    let bob = robot(&url, "bob", dir2.path());
    assert!(bob.memory().procedures().get("patrol now").is_none());
}

#[test]
fn alice_and_bob_at_once_on_four_robots_lose_no_turn() {
    let Some(b) = Backend::postgres() else { return };
    let url = pg(&b);
    let dirs: Vec<_> = (0..4).map(|_| tempfile::tempdir().unwrap()).collect();
    let handles: Vec<_> = dirs
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let (url, path) = (url.clone(), d.path().to_path_buf());
            std::thread::spawn(move || {
                let user = if i % 2 == 0 { "alice" } else { "bob" };
                let mut a = robot(&url, user, &path);
                let commands = ["go to the kitchen", "go to the corridor", "turn left"];
                for c in commands.iter().cycle().take(6) {
                    let (r, _) = say(&mut a, c);
                    assert!(r.success() || r.asked, "{c}: {:?}", r.said);
                    if r.asked {
                        say(&mut a, "1");
                    }
                }
            })
        })
        .collect();
    for h in handles {
        h.join().unwrap();
    }
    let store = PgStore::open(&url).unwrap();
    let (counts, dangling) = store.census().unwrap();
    let episodes = counts.iter().find(|(t, _)| t == "episodes").unwrap().1;
    assert_eq!(episodes, 4 * 6, "every turn stored once: {counts:?}");
    assert_eq!(dangling, 0);
    // Each robot sees all of its person's turns at its next one.
    let mut a = robot(&url, "alice", dirs[0].path());
    say(&mut a, "turn right");
    assert_eq!(a.memory().len(), 2 * 6 + 1);
}

#[test]
fn a_robot_whose_memory_server_stops_says_so_does_not_move_and_goes_on() {
    if let Err(why) = pg_url() {
        eprintln!("skipped: {why}");
        return;
    }
    // A server of its own, stopped and started under the running agent.
    let server = Cluster::start();
    let (url, dir) = (server.url.clone(), tempfile::tempdir().unwrap());
    let mut a = robot(&url, "alice", dir.path());
    let (r, _) = say(&mut a, "go to the kitchen");
    assert!(r.success(), "{:?}", r.said);
    let before = a.robot().pose();
    server.stop();
    let (r, _) = say(&mut a, "go to the corridor");
    let said = r.said.join(" ");
    server.resume();
    assert!(!r.success() && said.contains("memory"), "{said}");
    assert_eq!(a.robot().pose(), before, "it did not move");
    let (r, _) = say(&mut a, "go to the corridor");
    assert!(r.success(), "{:?}", r.said);
    assert!(distance_to(&a, "corridor") < 1.0);
    let inputs: Vec<String> = a
        .memory()
        .episodes()
        .map(|(_, e)| e.input.clone())
        .collect();
    assert_eq!(inputs, ["go to the kitchen", "go to the corridor"]);
}
