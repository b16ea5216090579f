//! `sil ros --ros2` (RustDDS) against an independent DDS: Eclipse Cyclone
//! DDS's Python binding plays the base (`/cmd_vel` into `/odom` and `/tf`)
//! and the person (publishing on `/llm_input`, reading `/llm_output`), with
//! ROS 2's topic and type names (`crates/sil-ros/tests/fixtures/ros2_dds.py`).
//! Each test runs in a DDS domain of its own. The interpreter with
//! `cyclonedds` is `$SIL_CYCLONEDDS_PYTHON` (`.ci/run` sets it), else `python3`.
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

mod common;

use common::Proc;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../sil-ros/tests/fixtures/ros2_dds.py")
}

fn python() -> String {
    std::env::var("SIL_CYCLONEDDS_PYTHON").unwrap_or_else(|_| "python3".into())
}

/// A DDS domain of this test alone.
struct Domain(String);

impl Domain {
    fn new(n: u32) -> Domain {
        // Distinct per process and per test: tests run side by side.
        Domain((100 + (std::process::id() * 3 + n) % 120).to_string())
    }

    fn dds(&self, args: &[&str]) -> Command {
        let mut c = Command::new(python());
        c.arg(fixture()).args(args).env("ROS_DOMAIN_ID", &self.0);
        c
    }

    fn spawn(&self, args: &[&str]) -> Proc {
        Proc::spawn(&mut self.dds(args))
    }

    fn say(&self, topic: &str, text: &str) {
        let out = self.dds(&["say", topic, text]).output().unwrap();
        assert!(
            out.status.success(),
            "say {topic} {text:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }

    fn echo(&self, topic: &str) -> Proc {
        let p = self.spawn(&["echo", topic]);
        p.wait_for("echo: subscribed", 30);
        p
    }

    fn sil(&self, home: &Path) -> Proc {
        let p = Proc::spawn(
            Command::new(env!("CARGO_BIN_EXE_sil"))
                .args(["--threads", "1", "ros", "--ros2", "--ephemeral"])
                .env("SIL_HOME", home)
                .env("ROS_DOMAIN_ID", &self.0),
        );
        p.wait_for("sil ros: node", 120);
        p
    }
}

/// The base's last pose in its log.
fn last_pose(log: &Path) -> (f64, f64) {
    let text = std::fs::read_to_string(log).unwrap();
    let line = text
        .lines()
        .rev()
        .find(|l| l.contains("\"pose\""))
        .expect("the base logged no pose");
    let v: serde_json::Value = serde_json::from_str(line).unwrap();
    (v["x"].as_f64().unwrap(), v["y"].as_f64().unwrap())
}

fn within_limits(log: &Path) -> usize {
    let text = std::fs::read_to_string(log).unwrap();
    let mut n = 0;
    for l in text.lines().filter(|l| l.contains("\"cmd_vel\"")) {
        let v: serde_json::Value = serde_json::from_str(l).unwrap();
        n += 1;
        assert!(v["v"].as_f64().unwrap().abs() <= 1.0 + 1e-9, "{l}");
        assert!(v["w"].as_f64().unwrap().abs() <= 1.5 + 1e-9, "{l}");
    }
    n
}

/// Says `text` on /llm_input, confirms with "yes" when the agent makes
/// sure first, and waits for `done` on /llm_output.
fn say_confirmed(d: &Domain, out: &Proc, text: &str, done: &str) {
    let asked = |p: &Proc| p.output().matches("Just to be sure").count();
    let before = asked(out);
    d.say("/llm_input", text);
    let end = Instant::now() + Duration::from_secs(60);
    let mut confirmed = false;
    while !out.output().contains(done) {
        if !confirmed && asked(out) > before {
            d.say("/llm_input", "yes");
            confirmed = true;
        }
        assert!(Instant::now() < end, "no {done:?}:\n{}", out.output());
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn wait_line(p: &Proc, needle: &str, secs: u64) {
    let end = Instant::now() + Duration::from_secs(secs);
    while Instant::now() < end {
        if p.output().contains(needle) {
            return;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    panic!("no {needle:?} within {secs} s:\n{}", p.output());
}

/// The base's arguments: odometry 0.5 m behind the map's origin (a
/// localiser's map → odom), its log in `log`, and `more`.
fn offset_base<'a>(log: &'a Path, more: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["base", "--map-offset", "0.5", "0.0", "0.0"];
    args.extend(["--log", log.to_str().unwrap()]);
    args.extend(more);
    args
}

#[test]
fn cyclone_dds_peers_drive_the_node_and_the_node_drives_the_base() {
    let d = Domain::new(0);
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let base_args = offset_base(&log, &[]);
    let base = d.spawn(&base_args);
    let home = common::home_with_models();
    let _sil = d.sil(home.path());
    let out = d.echo("/llm_output");

    // A primitive skill, closed-loop on the base's odometry over DDS.
    d.say("/llm_input", "go forward 1 meter");
    wait_line(&out, "Done: drive forward 1 m", 60);
    let (x, y) = last_pose(&log);
    assert!((x - 1.0).abs() < 0.05 && y.abs() < 0.05, "at ({x}, {y})");
    assert!(within_limits(&log) > 5);

    // A place, planned on the map and driven in the map frame (odom + tf).
    d.say("/llm_input", "go to the kitchen");
    wait_line(&out, "Kitchen", 90);
    let (x, y) = last_pose(&log);
    let (mx, my) = (x + 0.5, y);
    assert!(
        ((mx - 1.75).powi(2) + (my + 4.0).powi(2)).sqrt() < 0.3,
        "map ({mx}, {my})"
    );
    within_limits(&log);

    // An emergency stop while the base drives: zero velocity within
    // 100 ms, and the drive ends short. The probe is matched before the
    // command and stops the robot at its first velocity that is not zero.
    let (x0, y0) = last_pose(&log);
    let zero = stop_while_driving(&d, &out, &[], "go forward 2 meters");
    assert!(zero < 100.0, "{zero} ms");
    wait_line(&out, "Emergency stop", 10);
    let (x1, y1) = last_pose(&log);
    let driven = (x1 - x0).hypot(y1 - y0);
    assert!(
        driven < 1.5,
        "the base drove {driven} m of 2 after the stop"
    );

    // The base goes away: said so; it comes back: said so, and it drives.
    // (After a stopped motion the agent makes sure of the next one.)
    say_confirmed(&d, &out, "turn left 30 degrees", "Done: turn left 30");
    drop(base);
    wait_line(&out, "I lost the robot", 15);
    let _base = d.spawn(&base_args);
    wait_line(&out, "The robot is back", 30);
    say_confirmed(&d, &out, "turn right 30 degrees", "Done: turn right 30");
}

/// The base's navigation events in its log: (kind, x, y).
fn nav_events(log: &Path) -> Vec<(String, f64, f64)> {
    std::fs::read_to_string(log)
        .unwrap()
        .lines()
        .filter(|l| l.contains("\"nav_"))
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            (
                v["kind"].as_str().unwrap().to_string(),
                v["x"].as_f64().unwrap_or(f64::NAN),
                v["y"].as_f64().unwrap_or(f64::NAN),
            )
        })
        .collect()
}

/// With Nav2's navigate_to_pose served, places go to the navigator as map
/// goals (the node drives no `/cmd_vel` for them), and a stop cancels the
/// goal.
#[test]
fn a_nav2_navigator_takes_the_places_and_a_stop_cancels_its_goal() {
    let d = Domain::new(3);
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = d.spawn(&offset_base(&log, &["--nav2"]));
    let home = common::home_with_models();
    let sil = d.sil(home.path());
    wait_line(&sil, "navigation: the navigate_to_pose action server", 90);
    let out = d.echo("/llm_output");

    d.say("/llm_input", "go to the kitchen");
    wait_line(&out, "Kitchen", 90);
    let goals = nav_events(&log);
    let (kind, gx, gy) = goals.first().cloned().unwrap_or_else(|| {
        panic!(
            "no goal reached the navigator:\n{}\n{}",
            out.output(),
            sil.output()
        )
    });
    assert_eq!(kind, "nav_goal");
    assert!(
        ((gx - 1.75).powi(2) + (gy + 4.0).powi(2)).sqrt() < 0.5,
        "goal ({gx}, {gy}) is not the kitchen"
    );
    assert!(
        goals.iter().any(|(k, ..)| k == "nav_end"),
        "the goal did not end: {goals:?}"
    );
    let (x, y) = last_pose(&log);
    assert!(
        ((x + 0.5 - 1.75).powi(2) + (y + 4.0).powi(2)).sqrt() < 0.3,
        "map ({}, {y})",
        x + 0.5
    );
    let text = std::fs::read_to_string(&log).unwrap();
    let driven = text
        .lines()
        .filter(|l| l.contains("\"cmd_vel\""))
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
        .filter(|v| v["v"] != 0.0 || v["w"] != 0.0)
        .count();
    assert_eq!(driven, 0, "the node drove /cmd_vel itself");

    // A stop while the navigator drives cancels the goal.
    d.say("/llm_input", "go to the meeting room");
    let end = Instant::now() + Duration::from_secs(60);
    let mut confirmed = false;
    while nav_events(&log).len() < goals.len() + 1 {
        if !confirmed && out.output().contains("Just to be sure") {
            d.say("/llm_input", "yes");
            confirmed = true;
        }
        assert!(Instant::now() < end, "no second goal: {}", out.output());
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(1000));
    d.say("/emergency_stop", "stop");
    wait_line(&out, "Emergency stop", 10);
    let end = Instant::now() + Duration::from_secs(10);
    while !nav_events(&log).iter().any(|(k, ..)| k == "nav_cancel") {
        assert!(
            Instant::now() < end,
            "the goal was not cancelled: {:?}",
            nav_events(&log)
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let (x, y) = last_pose(&log);
    assert!(
        ((x + 0.5 - 23.5).powi(2) + (y - 4.0).powi(2)).sqrt() > 5.0,
        "the base went on to the meeting room"
    );
}

#[test]
fn a_domain_that_is_not_one_is_refused_with_a_clear_message() {
    let out = Command::new(env!("CARGO_BIN_EXE_sil"))
        .args(["ros", "--ros2", "--ephemeral"])
        .env("ROS_DOMAIN_ID", "300")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("ROS_DOMAIN_ID") && err.contains("not a DDS domain"),
        "{err}"
    );
}

/// `sil serve --robot ros2`: a web session drives the Cyclone DDS base,
/// and `/llm_input` is served beside the page.
#[test]
fn a_web_session_drives_the_ros2_base() {
    let d = Domain::new(2);
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = d.spawn(&["base", "--log", log.to_str().unwrap()]);
    let home = common::home_with_models();
    let port = common::free_port();
    let token = "ros2-serve-test-token-001";
    let server = Proc::spawn(
        Command::new(env!("CARGO_BIN_EXE_sil"))
            .args(["--threads", "1", "serve", "--robot", "ros2", "--ephemeral"])
            .args(["--port", &port.to_string(), "--token", token])
            .env("SIL_HOME", home.path())
            .env("ROS_DOMAIN_ID", &d.0),
    );
    wait_line(&server, "SIL is serving", 120);
    // DDS discovery may take longer than the server's start report waits.
    wait_line(&server, "odometry on /odom (frame", 90);
    let auth = format!("Bearer {token}");
    let base_url = format!("http://127.0.0.1:{port}");
    let info: serde_json::Value = ureq::post(&format!("{base_url}/api/sessions"))
        .header("Authorization", &auth)
        .send_json(serde_json::json!({ "user": "nora" }))
        .unwrap()
        .body_mut()
        .read_json()
        .unwrap();
    let (id, key) = (info["id"].as_str().unwrap(), info["key"].as_str().unwrap());
    ureq::post(&format!("{base_url}/api/sessions/{id}/say"))
        .header("Authorization", &auth)
        .header("X-Session-Key", key)
        .send_json(serde_json::json!({ "text": "drive forward 1 meter" }))
        .unwrap();
    let end = Instant::now() + Duration::from_secs(90);
    let state = loop {
        let s: serde_json::Value = ureq::get(&format!("{base_url}/api/sessions/{id}/state"))
            .header("Authorization", &auth)
            .header("X-Session-Key", key)
            .call()
            .unwrap()
            .body_mut()
            .read_json()
            .unwrap();
        if !s["turns"][0]["outcome"].is_null() {
            break s;
        }
        assert!(Instant::now() < end, "the turn did not end: {s}");
        std::thread::sleep(Duration::from_millis(200));
    };
    assert_eq!(state["turns"][0]["outcome"], "succeeded", "{state}");
    let (x, y) = last_pose(&log);
    assert!(
        (x - 1.0).abs() < 0.05 && y.abs() < 0.05,
        "the base is at ({x}, {y})"
    );
    // The page's pose is the robot's.
    assert!(
        (state["pose"]["x"].as_f64().unwrap() - x).abs() < 0.1,
        "{state}"
    );
    let out = d.echo("/llm_output");
    d.say("/llm_input", "where are you?");
    wait_line(&out, "I'm at", 60);
}

/// Runs the stop probe with `args` until the base moves, says `command`
/// (confirming if the agent makes sure first), and returns the ms from the
/// probe's e-stop to the first zero velocity.
fn stop_while_driving(d: &Domain, out: &Proc, args: &[&str], command: &str) -> f64 {
    let mut all = vec!["stop", "--when-moving", "60"];
    all.extend(args);
    let mut probe = d.spawn(&all);
    probe.wait_for("stop: ready", 30);
    d.say("/llm_input", command);
    let end = Instant::now() + Duration::from_secs(60);
    let asked = out.output().matches("Just to be sure").count();
    let mut confirmed = false;
    while probe.child.try_wait().unwrap().is_none() && Instant::now() < end {
        if !confirmed && out.output().matches("Just to be sure").count() > asked {
            d.say("/llm_input", "yes");
            confirmed = true;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    probe.wait_exit(10).expect("the probe ended");
    let text = probe.output();
    let t: serde_json::Value = serde_json::from_str(text.trim().lines().last().unwrap_or("null"))
        .unwrap_or_else(|e| panic!("probe said {text:?}: {e}"));
    eprintln!("emergency stop {args:?} over DDS: {t}");
    assert_ne!(t["moving"], false, "the base never drove: {}", out.output());
    t["zero_ms"].as_f64().expect("no zero velocity within 2 s")
}

/// Says `command` while the base is held: the reply says `why`, and the
/// base (its log of poses) does not move.
fn refused_while_held(d: &Domain, out: &Proc, log: &Path, command: &str, why: &str) {
    let here = last_pose(log);
    say_confirmed(d, out, command, why);
    let (x, y) = last_pose(log);
    let moved = (x - here.0).hypot(y - here.1);
    assert!(moved < 0.02, "the base moved {moved} m while held");
}

/// `/emergency_stop` over DDS in the types robots use for it, from Cyclone
/// DDS writers: a `std_msgs/Bool` `true` stops the driving base within
/// 100 ms and holds it until a `false`; `std_msgs/Empty` stops it; a
/// writer of a type the node cannot read holds the base, said on
/// `/sil_status`, until it leaves.
#[test]
fn an_emergency_stop_of_each_type_over_dds_stops_the_base_and_a_bool_holds_it() {
    let d = Domain::new(4);
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = d.spawn(&["base", "--log", log.to_str().unwrap()]);
    let home = common::home_with_models();
    let _sil = d.sil(home.path());
    let out = d.echo("/llm_output");
    let status = d.echo("/sil_status");

    let zero = stop_while_driving(
        &d,
        &out,
        &["--type", "bool", "--data", "true"],
        "go forward 3 meters",
    );
    assert!(zero < 100.0, "Bool: {zero} ms");
    wait_line(&out, "will not move until it is released", 10);
    refused_while_held(
        &d,
        &out,
        &log,
        "go forward 1 meter",
        "the emergency stop is engaged",
    );

    let release = d
        .dds(&["stop", "--type", "bool", "--data", "false"])
        .output()
        .unwrap();
    assert!(
        release.status.success(),
        "{}",
        String::from_utf8_lossy(&release.stderr)
    );
    wait_line(&out, "The emergency stop is released", 10);
    say_confirmed(&d, &out, "turn left 30 degrees", "Done: turn left 30");

    let zero = stop_while_driving(&d, &out, &["--type", "empty"], "go forward 2 meters");
    assert!(zero < 100.0, "Empty: {zero} ms");

    // A writer of std_msgs/Int32 on the e-stop topic, there for 15 s.
    let mut int32 = d.spawn(&["stop", "--type", "int32", "--hold", "15"]);
    wait_line(&status, "std_msgs::msg::dds_::Int32_", 30);
    refused_while_held(
        &d,
        &out,
        &log,
        "turn left 30 degrees",
        "cannot read as an emergency stop",
    );
    int32.wait_exit(40).expect("the Int32 writer ended");
    let end = Instant::now() + Duration::from_secs(30);
    while !status
        .output()
        .lines()
        .last()
        .is_some_and(|l| l.contains("\"emergency_stop\":\"clear\""))
    {
        assert!(Instant::now() < end, "still held: {}", status.output());
        std::thread::sleep(Duration::from_millis(100));
    }
    say_confirmed(&d, &out, "turn right 30 degrees", "Done: turn right 30");
}
