//! One writer per person, across processes: a second `sil chat` (or a
//! `sil memory forget`) for a person another process serves is refused
//! with a message naming it; two people are served side by side, 100 turns
//! each, with no failed turn and no lost episode; the lock of a process
//! killed with SIGKILL is released.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{home_with_models, run, spawn};
use std::io::Write;
use std::path::Path;
use std::process::{Child, Output};
use std::time::{Duration, Instant};

/// The state folder of `user` ("erin-6fcdfc59"), once it exists.
fn state_of(home: &Path, user: &str) -> Option<std::path::PathBuf> {
    std::fs::read_dir(home.join("state"))
        .ok()?
        .flatten()
        .find(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with(&format!("{user}-"))
        })
        .map(|e| e.path())
}

/// Waits until `child` holds the lock of `user` (its pid is in the lock file).
fn wait_for_lock(child: &Child, home: &Path, user: &str) {
    let t = Instant::now();
    let pid = child.id().to_string();
    while state_of(home, user)
        .and_then(|d| std::fs::read_to_string(d.join(".lock")).ok())
        .as_deref()
        != Some(pid.as_str())
    {
        assert!(t.elapsed() < Duration::from_secs(120), "no lock of {user}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The "done" events of a JSON chat: (success, outcome).
fn dones(out: &Output) -> Vec<(bool, String)> {
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|e| e["type"] == "done")
        .map(|e| {
            (
                e["success"].as_bool().unwrap(),
                e["outcome"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

fn episodes_of(home: &Path, user: &str) -> String {
    let out = run(&["memory", "show", "--user", user], b"", home);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).to_string()
}

fn turns(n: usize) -> Vec<u8> {
    let says = [
        "turn left 10 degrees",
        "go to the kitchen",
        "drive forward 1 meter",
        "go to the corridor",
    ];
    (0..n)
        .map(|i| format!("{}\n", says[i % says.len()]))
        .collect::<String>()
        .into_bytes()
}

#[test]
fn one_process_per_person_two_people_side_by_side_and_locks_survive_sigkill() {
    let home = home_with_models();
    let home = home.path();
    // Erin's first process holds her lock.
    let mut erin = spawn(&["chat", "--json", "--user", "erin"], home);
    wait_for_lock(&erin, home, "erin");
    // A second process for Erin, and forgetting her meanwhile, are refused.
    let second = run(&["chat", "--user", "erin"], b"turn left\n", home);
    assert!(!second.status.success());
    let err = String::from_utf8_lossy(&second.stderr);
    assert!(
        err.contains("is serving \"erin\"") && err.contains(&format!("pid {}", erin.id())),
        "{err}"
    );
    let forget = run(&["memory", "forget", "--user", "erin", "--all"], b"", home);
    assert!(!forget.status.success());
    assert!(String::from_utf8_lossy(&forget.stderr).contains("is serving"));
    let import = run(
        &["memory", "import", "-"],
        br#"{"format": 1, "user": "erin", "memory": {}}"#,
        home,
    );
    assert!(!import.status.success());
    assert!(String::from_utf8_lossy(&import.stderr).contains("is serving"));

    // Finn is served beside her: 100 turns each, at the same time.
    let mut finn = spawn(&["chat", "--json", "--user", "finn"], home);
    let mut erin_in = erin.stdin.take().unwrap();
    let mut finn_in = finn.stdin.take().unwrap();
    let feed_erin = std::thread::spawn(move || erin_in.write_all(&turns(100)).unwrap());
    let feed_finn = std::thread::spawn(move || finn_in.write_all(&turns(100)).unwrap());
    feed_erin.join().unwrap();
    feed_finn.join().unwrap();
    for (who, child) in [("erin", erin), ("finn", finn)] {
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{who}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let d = dones(&out);
        assert_eq!(d.len(), 100, "{who}: one done per turn");
        let failed: Vec<_> = d.iter().filter(|(ok, _)| !ok).collect();
        assert!(failed.is_empty(), "{who}: failed turns {failed:?}");
        let shown = episodes_of(home, who);
        assert!(shown.contains("100 episodes"), "{who}: {shown}");
    }

    // A process killed with SIGKILL leaves no lock behind.
    let mut killed = spawn(&["chat", "--json", "--user", "erin"], home);
    wait_for_lock(&killed, home, "erin");
    killed.kill().unwrap();
    killed.wait().unwrap();
    let after = run(
        &["chat", "--json", "--user", "erin"],
        b"turn left 10 degrees\n",
        home,
    );
    assert!(
        after.status.success(),
        "{}",
        String::from_utf8_lossy(&after.stderr)
    );
    assert_eq!(dones(&after), vec![(true, "succeeded".to_string())]);

    // Forgetting all of Erin forgets her state too; forgetting nobody is an error.
    let forget = run(&["memory", "forget", "--user", "erin", "--all"], b"", home);
    assert!(
        forget.status.success(),
        "{}",
        String::from_utf8_lossy(&forget.stderr)
    );
    let state = state_of(home, "erin").unwrap();
    let left: Vec<_> = std::fs::read_dir(&state)
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .filter(|n| n != ".lock")
        .collect();
    assert!(left.is_empty(), "{left:?}");
    let nobody = run(
        &["memory", "forget", "--user", "nobody", "--all"],
        b"",
        home,
    );
    assert!(!nobody.status.success());
    assert!(String::from_utf8_lossy(&nobody.stderr).contains("no memory of \"nobody\""));
}
