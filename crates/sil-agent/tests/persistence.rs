//! A restart keeps what was learned: memory (SQLite), φ's checkpoint, the
//! beliefs with their influence matrices, taught aliases and preferences —
//! and users stay apart.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{open_in as open, said, say};
use sil_agent::{Agent, Variant};
use sil_memory::SqliteStore;

fn answer(a: &mut Agent, text: &str) -> sil_agent::TurnReport {
    let (r, _) = say(a, text);
    if r.asked {
        say(a, "1").0
    } else {
        r
    }
}

#[test]
fn a_restart_keeps_memory_phi_beliefs_aliases_and_preferences() {
    let dir = tempfile::tempdir().unwrap();
    let probe: Vec<f32> = (0..768)
        .map(|i| ((i * 37 % 101) as f32 - 50.0) / 50.0)
        .collect();
    let (episodes, k_h, k_a, z_a, w_ha, phi_out, seen) = {
        let mut a = open(dir.path(), "ana");
        answer(
            &mut a,
            "when I say patrol now, I mean go to the corridor and then the kitchen",
        );
        answer(
            &mut a,
            "from now on, when I say quick, I mean move at your fastest speed",
        );
        for t in [
            "go to the kitchen",
            "turn left",
            "go to the robotics lab",
            "go to the kitchen",
        ] {
            answer(&mut a, t);
        }
        assert!(a.learner().trainer().steps() > 0, "φ trained");
        a.save().unwrap();
        let b = a.beliefs().unwrap();
        (
            a.memory().len(),
            b.human.k(),
            b.agent.k(),
            b.agent.z().to_vec(),
            b.influence().0.entries().to_vec(),
            a.learner().encode(&probe).unwrap(),
            a.semantic_map().tracks().to_vec(),
        )
    };
    let mut a = open(dir.path(), "ana");
    assert_eq!(a.memory().len(), episodes);
    let b = a.beliefs().unwrap();
    assert_eq!((b.human.k(), b.agent.k()), (k_h, k_a));
    assert_eq!(b.agent.z(), &z_a[..]);
    assert_eq!(b.influence().0.entries(), &w_ha[..]);
    assert_eq!(a.learner().encode(&probe).unwrap(), phi_out, "φ resumed");
    assert!(!seen.is_empty());
    assert_eq!(
        a.semantic_map().tracks(),
        &seen[..],
        "the perception map is kept"
    );
    let r = answer(&mut a, "what did you see in the kitchen?");
    assert!(said(&r).starts_with("i saw"), "{:?}", r.said);
    let r = answer(&mut a, "patrol now");
    assert!(r.visits.contains(&"corridor".to_string()), "{:?}", r.said);
    let r = answer(&mut a, "go to the meeting room quick");
    let max = a.world().robot().max_linear_speed;
    assert!(r.max_speed_mps >= 0.95 * max, "{} m/s", r.max_speed_mps);
    let r = answer(&mut a, "what was the last task you performed?");
    assert!(said(&r).contains("meeting room"), "{:?}", r.said);

    // Another user shares the database but nothing else.
    let mut bob = open(dir.path(), "bob");
    assert_eq!(bob.memory().len(), 0);
    assert!(bob.beliefs().is_none());
    let r = answer(&mut bob, "patrol now");
    assert!(!r.visits.contains(&"corridor".to_string()), "{:?}", r.said);
}

#[test]
fn a_corrupt_session_state_is_a_clear_error_and_is_left_alone() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    std::fs::create_dir_all(&state).unwrap();
    let file = state.join(sil_agent::STATE_FILE);
    std::fs::write(&file, b"{ not json").unwrap();
    let err = common::try_agent_with(
        Variant::Full,
        Box::new(sil_memory::InMemoryStore::new()),
        Some(&state),
        "ana",
    )
    .err()
    .expect("a corrupt state must not start silently");
    let msg = err.to_string();
    assert!(
        msg.contains("not a session state") && msg.contains("session.json"),
        "{msg}"
    );
    assert_eq!(
        std::fs::read(&file).unwrap(),
        b"{ not json",
        "never overwritten"
    );
    // A bad user name is refused too.
    let err = common::try_agent_with(
        Variant::Full,
        Box::new(sil_memory::InMemoryStore::new()),
        None,
        "  ",
    )
    .err()
    .unwrap();
    assert!(err.to_string().contains("user name"));
}

/// A state file that cannot be written (here its path is taken by a
/// folder, as a full disk would refuse it): the turn, already stored, keeps
/// its outcome, and no temporary file is left behind.
#[test]
fn a_state_save_that_fails_keeps_the_stored_turn_and_leaves_no_temp_file() {
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state").join("dana");
    let mut agent = open(dir.path(), "dana");
    std::fs::create_dir_all(state.join("session.json").join("blocked")).unwrap();
    let (r, _) = say(&mut agent, "go to the kitchen");
    assert!(r.success(), "{}", said(&r));
    assert_eq!(agent.memory().len(), 1, "the turn is stored");
    let temps: Vec<_> = std::fs::read_dir(&state)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(temps.is_empty(), "{temps:?}");
    // A second process for Dana is refused while this one lives.
    let store = SqliteStore::open(&dir.path().join("memory.sqlite")).unwrap();
    let second = common::try_agent_with(Variant::Full, Box::new(store), Some(&state), "dana");
    let e = second.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(e.contains("is serving"), "{e}");
}
