//! A fleet's robots on one PostgreSQL database (`SIL_TEST_PG`; `.ci/run`
//! starts one): what alice teaches robot 1 robot 2 uses at its next turn,
//! while both run; alice and bob at once on four robots lose no turn; and
//! with the memory server stopped under a running robot it says so and does
//! not move, then goes on when the server is back, nothing lost; another
//! robot resumes a person's beliefs, settings and φ from the database; and
//! two robots that learn one person at once lose none of each other's
//! learning; and a person forgotten on the database is forgotten by every
//! robot, a running one and one that still holds their folder.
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

/// Alice teaches "patrol now" (answering a question with its first option).
fn teach_patrol(a: &mut Agent) {
    let (r, _) = say(
        a,
        "when I say patrol now, I mean go to the corridor and then the kitchen",
    );
    if r.asked {
        say(a, "1");
    }
}

/// Two robots' folders and the database's URL.
fn fleet_of_two(b: &Backend) -> (String, tempfile::TempDir, tempfile::TempDir) {
    (
        pg(b),
        tempfile::tempdir().unwrap(),
        tempfile::tempdir().unwrap(),
    )
}

#[test]
fn what_alice_teaches_robot_1_robot_2_uses_at_its_next_turn() {
    let Some(b) = Backend::postgres() else { return };
    let (url, dir1, dir2) = fleet_of_two(&b);
    let mut one = robot(&url, "alice", dir1.path());
    let mut two = robot(&url, "alice", dir2.path());
    let (r, _) = say(&mut two, "patrol now");
    assert!(!r.success(), "nobody taught it yet: {:?}", r.said);
    teach_patrol(&mut one);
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

/// Turns that train φ (a success like an earlier one gives a triplet),
/// answering a question with its first option.
fn train(a: &mut Agent, commands: &[&str]) {
    for c in commands {
        let (r, _) = say(a, c);
        if r.asked {
            say(a, "1");
        }
    }
}

/// A rating that says the robot should have asked more.
fn more_clarification() -> sil_agent::Rating {
    sil_agent::Rating {
        satisfaction: 1.0,
        needed_more_clarification: true,
        too_many_questions: false,
    }
}

#[test]
fn another_robot_resumes_a_persons_beliefs_settings_and_phi() {
    let Some(b) = Backend::postgres() else { return };
    let (url, dir1, dir2) = fleet_of_two(&b);
    let probe: Vec<f32> = (0..768)
        .map(|i| ((i * 37 % 101) as f32 - 50.0) / 50.0)
        .collect();
    let (steps, k_h, phi_out) = {
        let mut one = robot(&url, "alice", dir1.path());
        train(
            &mut one,
            &[
                "go to the kitchen",
                "go to the robotics lab",
                "go to the kitchen",
                "go to the robotics lab",
            ],
        );
        assert!(one.learner().trainer().steps() > 0, "φ trained");
        // A rating saves.
        one.rate_previous(more_clarification()).unwrap();
        (
            one.learner().trainer().steps(),
            one.beliefs().unwrap().human.k(),
            one.learner().encode(&probe).unwrap(),
        )
    };
    // Robot 2 has never served alice: its folder is empty.
    let two = robot(&url, "alice", dir2.path());
    assert_eq!(two.learner().trainer().steps(), steps);
    assert_eq!(two.learner().encode(&probe).unwrap(), phi_out);
    assert_eq!(two.beliefs().unwrap().human.k(), k_h);
    assert!(two.ask_readiness() > 0.0, "the rating's lesson came along");
}

#[test]
fn two_robots_learning_one_person_at_once_lose_none_of_it() {
    let Some(b) = Backend::postgres() else { return };
    let (url, dir1, dir2) = fleet_of_two(&b);
    let mut one = robot(&url, "alice", dir1.path());
    let mut two = robot(&url, "alice", dir2.path());
    // Both learn before either saves.
    train(
        &mut one,
        &[
            "go to the kitchen",
            "go to the robotics lab",
            "go to the kitchen",
        ],
    );
    train(
        &mut two,
        &[
            "turn left",
            "go to the corridor",
            "turn left",
            "go to the corridor",
        ],
    );
    let (s1, s2) = (
        one.learner().trainer().steps(),
        two.learner().trainer().steps(),
    );
    assert!(s1 > 0 && s2 > 0, "both trained: {s1}, {s2}");
    // Robot 1 learns that alice wants more questions, and saves (a rating
    // saves); robot 2 had not seen that: its save meets robot 1's.
    one.rate_previous(more_clarification()).unwrap();
    two.save().unwrap();
    assert_eq!(
        two.learner().trainer().steps(),
        s1 + s2,
        "robot 2 took robot 1's φ and its own steps again"
    );
    assert!(
        two.ask_readiness() > 0.0,
        "robot 1's lesson survived robot 2's save"
    );
    // Robot 1 takes robot 2's save in at its next turn.
    say(&mut one, "where are you?");
    assert_eq!(one.learner().trainer().steps(), s1 + s2);
    assert_eq!(one.ask_readiness(), two.ask_readiness());
    drop((one, two));
    let home = tempfile::tempdir().unwrap();
    let three = robot(&url, "alice", home.path());
    assert_eq!(three.learner().trainer().steps(), s1 + s2);
    assert!(three.ask_readiness() > 0.0);
}

#[test]
fn a_person_forgotten_on_the_database_is_forgotten_by_every_robot() {
    let Some(b) = Backend::postgres() else { return };
    let (url, dir1, dir2) = fleet_of_two(&b);
    let mut one = robot(&url, "alice", dir1.path());
    teach_patrol(&mut one);
    train(
        &mut one,
        &[
            "go to the kitchen",
            "go to the robotics lab",
            "go to the kitchen",
        ],
    );
    one.rate_previous(more_clarification()).unwrap();
    assert!(one.learner().trainer().steps() > 0 && one.ask_readiness() > 0.0);
    // Robot 2 served alice too: its folder holds her state.
    drop(robot(&url, "alice", dir2.path()));
    // `sil memory forget --user alice --all --db …`, run on a third machine.
    sil_memory::MemoryStore::delete_user(&mut PgStore::open(&url).unwrap(), "alice").unwrap();
    // Robot 2 starting again does not bring her back from its folder.
    let two = robot(&url, "alice", dir2.path());
    assert_eq!(two.learner().trainer().steps(), 0);
    assert_eq!(two.ask_readiness(), 0.0);
    assert!(two.beliefs().is_none());
    drop(two);
    // Robot 1, still running, forgets her at its next turn, and its save
    // stores her afresh, not what it held.
    let (r, _) = say(&mut one, "patrol now");
    assert!(!r.success(), "the taught words are gone: {:?}", r.said);
    assert!(one.memory().procedures().get("patrol now").is_none());
    assert_eq!(one.ask_readiness(), 0.0);
    one.save().unwrap();
    let steps = one.learner().trainer().steps();
    assert_eq!(steps, 0, "φ started again");
    drop(one);
    let two = robot(&url, "alice", dir2.path());
    assert_eq!(two.learner().trainer().steps(), steps);
    assert_eq!(two.ask_readiness(), 0.0);
    assert!(two.memory().procedures().get("patrol now").is_none());
}
