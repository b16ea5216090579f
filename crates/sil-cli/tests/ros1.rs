//! `sil ros` against a real ROS 1 graph: a real roscore (one per test, on
//! its own port), the project's rospy base with a real actionlib move_base
//! server (`crates/sil-ros/tests/fixtures/ros1_base.py`), utterances
//! published with the real `rostopic` tool, and replies, poses and status
//! read back with it. Needs Debian's `ros-core`, `python3-rospy`,
//! `python3-actionlib` and the message packages (`.ci/run` installs them).
#![allow(clippy::unwrap_used, clippy::expect_used, missing_docs)]

mod common;

use common::Proc;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../sil-ros/tests/fixtures")
}

/// A roscore of its own.
struct Master {
    uri: String,
    proc: Proc,
    _home: tempfile::TempDir,
}

impl Drop for Master {
    /// roslaunch starts rosmaster and rosout in sessions of their own, so
    /// killing roscore's group would leave them running: an interrupt lets
    /// roslaunch stop them first (the group is killed after, as any `Proc`).
    fn drop(&mut self) {
        self.proc.signal("-INT");
        let _ = self.proc.wait_exit(15);
    }
}

impl Master {
    fn start() -> Master {
        let port = common::free_port();
        let home = tempfile::tempdir().unwrap();
        let uri = format!("http://localhost:{port}/");
        let proc = Proc::spawn(
            Command::new("roscore")
                .args(["-p", &port.to_string()])
                .env("ROS_MASTER_URI", &uri)
                .env("ROS_HOSTNAME", "localhost")
                .env("ROS_HOME", home.path()),
        );
        let m = Master {
            uri,
            proc,
            _home: home,
        };
        let end = Instant::now() + Duration::from_secs(30);
        while m.rostopic(&["list"]).is_err() {
            assert!(Instant::now() < end, "roscore did not come up");
            std::thread::sleep(Duration::from_millis(200));
        }
        m
    }

    fn env<'a>(&self, cmd: &'a mut Command) -> &'a mut Command {
        cmd.env("ROS_MASTER_URI", &self.uri)
            .env("ROS_HOSTNAME", "localhost")
            .env("ROS_HOME", self._home.path())
    }

    /// Runs the real `rostopic` tool.
    fn rostopic(&self, args: &[&str]) -> Result<String, String> {
        let out = self
            .env(&mut Command::new("rostopic"))
            .args(args)
            .output()
            .map_err(|e| format!("rostopic: {e}"))?;
        if out.status.success() {
            Ok(String::from_utf8_lossy(&out.stdout).into_owned())
        } else {
            Err(String::from_utf8_lossy(&out.stderr).into_owned())
        }
    }

    /// `rostopic pub -1 /llm_input std_msgs/String …`
    fn say(&self, topic: &str, text: &str) {
        let data = format!("data: {}", serde_json::to_string(text).unwrap());
        self.rostopic(&["pub", "-1", topic, "std_msgs/String", &data])
            .unwrap();
    }

    /// `rostopic echo -p TOPIC` running in the background, once subscribed.
    fn echo(&self, topic: &str) -> Proc {
        let p = Proc::spawn(
            self.env(&mut Command::new("rostopic"))
                .args(["echo", "-p", topic]),
        );
        let end = Instant::now() + Duration::from_secs(20);
        loop {
            let info = self.rostopic(&["info", topic]).unwrap_or_default();
            if info.contains("rostopic_") {
                return p;
            }
            assert!(
                Instant::now() < end,
                "rostopic echo {topic} never subscribed:\n{info}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    fn base(&self, extra: &[&str], log: &Path) -> Proc {
        let p = Proc::spawn(
            self.env(&mut Command::new("/usr/bin/python3"))
                .arg(fixtures().join("ros1_base.py"))
                .args(["--log", log.to_str().unwrap()])
                .args(extra),
        );
        let end = Instant::now() + Duration::from_secs(20);
        while !self
            .rostopic(&["list"])
            .unwrap_or_default()
            .contains("/odom")
        {
            assert!(
                Instant::now() < end,
                "the base did not come up:\n{}",
                p.output()
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        p
    }

    fn sil(&self, args: &[&str], home: &Path) -> Proc {
        self.sil_with(args, home, &[])
    }

    /// `sil ros args…` with the environment variables `vars` besides.
    fn sil_with(&self, args: &[&str], home: &Path, vars: &[(&str, &str)]) -> Proc {
        let mut c = Command::new(env!("CARGO_BIN_EXE_sil"));
        c.envs(vars.iter().copied());
        let p = Proc::spawn(
            self.env(&mut c)
                .env("SIL_HOME", home)
                .args(["--threads", "1", "ros"])
                .args(args),
        );
        p.wait_for("sil ros: node", 120);
        p
    }

    /// The base's pose from `rostopic echo -n 1 /odom`.
    fn odom(&self) -> (f64, f64) {
        let text = self.rostopic(&["echo", "-n", "1", "/odom"]).unwrap();
        let num = |key: &str, after: &str| -> f64 {
            let rest = &text[text.find(after).unwrap()..];
            let line = rest
                .lines()
                .find(|l| l.trim_start().starts_with(key))
                .unwrap();
            line.split(':').nth(1).unwrap().trim().parse().unwrap()
        };
        (num("x:", "position:"), num("y:", "position:"))
    }

    /// The node's latest `/sil_status` (latched).
    fn status(&self) -> serde_json::Value {
        let text = self
            .rostopic(&["echo", "-n", "1", "-p", "/sil_status"])
            .unwrap();
        let json = text
            .lines()
            .last()
            .and_then(|l| l.split_once(','))
            .unwrap()
            .1;
        serde_json::from_str(json).unwrap()
    }

    fn probe(&self, args: &[&str]) -> serde_json::Value {
        let out = self
            .env(&mut Command::new("/usr/bin/python3"))
            .arg(fixtures().join("ros1_probe.py"))
            .args(args)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        serde_json::from_str(text.trim().lines().last().unwrap_or("null")).unwrap_or_else(|e| {
            panic!(
                "probe said {text:?} ({e}); stderr {}",
                String::from_utf8_lossy(&out.stderr)
            )
        })
    }
}

/// The `data` column of `rostopic echo -p` output.
fn data(p: &Proc) -> Vec<String> {
    p.lines
        .lock()
        .unwrap()
        .iter()
        .filter_map(|l| l.split_once(',').map(|(_, d)| d.to_string()))
        .filter(|d| d != "field.data")
        .collect()
}

fn wait_reply(out: &Proc, needle: &str, secs: u64) -> String {
    let end = Instant::now() + Duration::from_secs(secs);
    while Instant::now() < end {
        if let Some(r) = data(out).into_iter().find(|d| d.contains(needle)) {
            return r;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    panic!("no reply containing {needle:?}; replies: {:?}", data(out));
}

/// A zero velocity as `rostopic echo -p` prints a Twist.
const ZERO: &str = "0.0,0.0,0.0,0.0,0.0,0.0";

/// Says `command` on /llm_input and waits until the base is driven (a
/// velocity that is not zero on /cmd_vel, echoed by `cmd`), confirming
/// with "yes" when the agent asks to be sure first (it may: the test's
/// earlier feedback rated a turn as failed).
fn start_drive(m: &Master, out: &Proc, cmd: &Proc, command: &str) {
    let (said, sent) = (data(out).len(), data(cmd).len());
    m.say("/llm_input", command);
    let mut confirmed = false;
    let driven = wait_until(30, || {
        if !confirmed
            && data(out)[said..]
                .iter()
                .any(|r| r.starts_with("Just to be sure"))
        {
            m.say("/llm_input", "yes");
            confirmed = true;
        }
        data(cmd)[sent..]
            .iter()
            .any(|l| l != ZERO && !l.starts_with("field."))
    });
    assert!(driven, "{command:?} did not drive; replies {:?}", data(out));
}

/// Polls `done` every 50 ms for up to `secs`: whether it came to hold.
fn wait_until(secs: u64, mut done: impl FnMut() -> bool) -> bool {
    let end = Instant::now() + Duration::from_secs(secs);
    while !done() {
        if Instant::now() >= end {
            return false;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    true
}

/// Every velocity the base received stayed within the office robot's limits.
fn within_limits(log: &Path) -> usize {
    let text = std::fs::read_to_string(log).unwrap();
    let mut n = 0;
    for l in text.lines() {
        let v: serde_json::Value = serde_json::from_str(l).unwrap();
        if v["kind"] == "cmd_vel" {
            n += 1;
            assert!(v["v"].as_f64().unwrap().abs() <= 1.0 + 1e-9, "{l}");
            assert!(v["w"].as_f64().unwrap().abs() <= 1.5 + 1e-9, "{l}");
        }
    }
    n
}

fn log_has(log: &Path, kind: &str) -> bool {
    std::fs::read_to_string(log)
        .unwrap_or_default()
        .contains(&format!("\"kind\": \"{kind}\""))
}

#[test]
fn through_move_base_utterances_drive_the_base_stops_cancel_and_memory_survives_a_restart() {
    let m = Master::start();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = m.base(&[], &log);
    // A home of its own: memory and state are kept there across the restart.
    let home = common::home_with_models();
    let args = ["--user", "ros-test"];
    let mut sil = m.sil(&args, home.path());
    sil.wait_for("navigation: the move_base action server", 5);
    sil.wait_for("odometry is taken as the map frame", 5);
    let out = m.echo("/llm_output");

    // A primitive skill runs closed-loop on odometry over /cmd_vel.
    m.say("/llm_input", "go forward 1 meter");
    wait_reply(&out, "Done: drive forward 1 m", 60);
    let (x, y) = m.odom();
    assert!((x - 1.0).abs() < 0.05 && y.abs() < 0.05, "at ({x}, {y})");
    assert!(within_limits(&log) > 5);

    // A place goes to move_base as an actionlib goal in the map frame.
    m.say("/llm_input", "go to the kitchen");
    wait_reply(&out, "Kitchen", 60);
    assert!(log_has(&log, "goal_reached"));
    let (x, y) = m.odom();
    assert!(
        ((x - 1.75).powi(2) + (y + 4.0).powi(2)).sqrt() < 0.2,
        "at ({x}, {y})"
    );
    let status = m.status();
    assert_eq!(status["active"], true, "{status}");
    assert_eq!(status["interactions"], 2, "{status}");
    assert_eq!(status["navigation"], "action server", "{status}");

    // An emergency stop during navigation cancels the goal at once.
    m.say("/llm_input", "go to the robotics lab");
    std::thread::sleep(Duration::from_millis(1500));
    let t = m.probe(&["stop", "--topic", "/emergency_stop", "--text", "stop"]);
    eprintln!("emergency stop during navigation: {t}");
    let cancel = t["cancel_ms"].as_f64().expect("no cancel within 2 s");
    let zero = t["zero_ms"].as_f64().expect("no zero velocity within 2 s");
    assert!(cancel < 100.0 && zero < 100.0, "{t}");
    wait_reply(&out, "Emergency stop", 10);
    std::thread::sleep(Duration::from_millis(500));
    assert!(log_has(&log, "goal_cancelled"));

    // SIGTERM: zero velocity, memory saved, a clean exit.
    sil.signal("-TERM");
    let status = sil.wait_exit(30).expect("sil ros did not exit on SIGTERM");
    assert!(status.success(), "{status:?}\n{}", sil.output());
    drop(sil);

    // The restarted bridge remembers where the robot went.
    let _sil = m.sil(&args, home.path());
    m.say("/llm_input", "what was the last location you visited?");
    wait_reply(&out, "Kitchen", 60);
}

#[test]
fn without_a_navigator_the_planner_drives_and_the_watchdog_stops_a_lost_robot() {
    let m = Master::start();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let base = m.base(
        &["--no-move-base", "--map-offset", "0.5", "0.0", "0.0"],
        &log,
    );
    let home = common::home_with_models();
    let sil = m.sil(&["--ephemeral"], home.path());
    sil.wait_for("this project's planner and path follower", 5);
    sil.wait_for("localised: map → odom", 5);
    let out = m.echo("/llm_output");
    let cmd = m.echo("/cmd_vel");

    // The pose is odometry composed with map → odom: the kitchen is reached
    // in the map frame although the base's odometry is offset.
    m.say("/llm_input", "go to the kitchen");
    wait_reply(&out, "Kitchen", 90);
    let (x, y) = m.odom();
    let (mx, my) = (x + 0.5, y);
    assert!(
        ((mx - 1.75).powi(2) + (my + 4.0).powi(2)).sqrt() < 0.3,
        "map ({mx}, {my})"
    );
    assert!(!log_has(&log, "goal"));
    within_limits(&log);

    let events = m.echo("/sil_events");
    // An external detector's object reaches the agent's semantic map.
    m.say(
        "/sil_detections",
        r#"{"label": "fire extinguisher", "x": 2.0, "y": -3.5, "z": 0.5, "frame": "map", "confidence": 0.9}"#,
    );
    m.say(
        "/sil_detections",
        r#"{"label": "cup", "x": 1.0, "y": 0.0, "frame": "moon"}"#,
    );
    wait_reply(&events, "unknown frame", 20);
    m.say("/llm_input", "what do you see?");
    wait_reply(&out, "fire extinguisher", 30);

    // Explicit feedback is learned from; commands answer on their topics.
    m.say(
        "/sil_feedback",
        r#"{"satisfaction": 0.2, "too_many_questions": true}"#,
    );
    wait_reply(&events, "remembered as failed", 20);
    m.say("/sil_feedback", r#"{"satisfation": 0.2}"#);
    wait_reply(&events, "unknown field", 20);
    let metrics = m.echo("/sil_metrics");
    m.say("/sil_command", "get_metrics");
    wait_reply(&metrics, "\"interactions\":2", 20);

    // A stop word on /llm_input stops the motion without waiting for the turn.
    start_drive(&m, &out, &cmd, "go forward 3 meters");
    let t = m.probe(&["stop", "--topic", "/llm_input", "--text", "stop"]);
    eprintln!("stop word during a drive: {t}");
    let zero = t["zero_ms"].as_f64().expect("no zero velocity within 2 s");
    assert!(zero < 100.0, "{t}");

    // The base dies mid-motion: zero velocity within the timeout, said so.
    // The two topics are echoed by separate processes, so the zero may be
    // printed a little after the words; both must come.
    start_drive(&m, &out, &cmd, "drive backward 2 meters");
    let before = data(&cmd).len();
    drop(base);
    wait_reply(&out, "I lost the robot", 10);
    let zeroed = wait_until(5, || data(&cmd)[before..].iter().any(|l| l == ZERO));
    assert!(zeroed, "no zero velocity after the base died");

    // It comes back: the bridge says so and drives again.
    let _base = m.base(
        &["--no-move-base", "--map-offset", "0.5", "0.0", "0.0"],
        &log,
    );
    wait_reply(&out, "The robot is back", 20);
    m.say("/llm_input", "turn left 90 degrees");
    wait_reply(&out, "Done", 60);
}

/// Says `command` and waits for a reply containing `done`, confirming with
/// "yes" if the agent makes sure first.
fn say_done(m: &Master, out: &Proc, command: &str, done: &str) {
    let said = data(out).len();
    m.say("/llm_input", command);
    let mut confirmed = false;
    let ok = wait_until(60, || {
        let new = &data(out)[said..];
        if !confirmed && new.iter().any(|r| r.starts_with("Just to be sure")) {
            m.say("/llm_input", "yes");
            confirmed = true;
        }
        new.iter().any(|r| r.contains(done))
    });
    assert!(ok, "{command:?}: no {done:?}; replies {:?}", data(out));
}

/// How far the base is from where it was.
fn moved_from(m: &Master, (x0, y0): (f64, f64)) -> f64 {
    let (x, y) = m.odom();
    (x - x0).hypot(y - y0)
}

/// `/emergency_stop` in the types robots use for it, each published by a
/// real rospy publisher or `rostopic pub`: a `std_msgs/Bool` `true` stops
/// the driving base within 100 ms and holds it — a new command is refused
/// and nothing moves — until a `false`; a `std_msgs/Empty` stops it; a
/// publisher of a type the node cannot read holds the base, said on
/// `/sil_status`, until it leaves.
#[test]
fn an_emergency_stop_of_each_type_stops_the_base_and_a_bool_holds_it_until_released() {
    let m = Master::start();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = m.base(&["--no-move-base"], &log);
    let home = common::home_with_models();
    let _sil = m.sil(&["--ephemeral"], home.path());
    let out = m.echo("/llm_output");
    let cmd = m.echo("/cmd_vel");

    // std_msgs/Bool true while driving: zero velocity at once, and held.
    start_drive(&m, &out, &cmd, "go forward 3 meters");
    let t = m.probe(&["stop", "--type", "bool", "--data", "true"]);
    eprintln!("Bool emergency stop during a drive: {t}");
    let zero = t["zero_ms"].as_f64().expect("no zero velocity within 2 s");
    assert!(zero < 100.0, "{t}");
    wait_reply(&out, "will not move until it is released", 10);
    assert_eq!(m.status()["emergency_stop"], "engaged");
    let here = m.odom();
    say_done(
        &m,
        &out,
        "go forward 1 meter",
        "the emergency stop is engaged",
    );
    std::thread::sleep(Duration::from_millis(500));
    assert!(moved_from(&m, here) < 0.02, "the base moved while held");

    // std_msgs/Bool false releases it; the next command drives.
    m.rostopic(&[
        "pub",
        "-1",
        "/emergency_stop",
        "std_msgs/Bool",
        "data: false",
    ])
    .unwrap();
    wait_reply(&out, "The emergency stop is released", 10);
    assert_eq!(m.status()["emergency_stop"], "clear");
    say_done(&m, &out, "turn left 30 degrees", "Done: turn left 30");

    // std_msgs/Empty stops a drive too (a wall is 2.65 m ahead now).
    start_drive(&m, &out, &cmd, "go forward 2 meters");
    let t = m.probe(&["stop", "--type", "empty"]);
    eprintln!("Empty emergency stop during a drive: {t}");
    let zero = t["zero_ms"].as_f64().expect("no zero velocity within 2 s");
    assert!(zero < 100.0, "{t}");

    // A publisher of a type the node cannot read holds the base while it is there.
    let int32 = Proc::spawn(m.env(&mut Command::new("rostopic")).args([
        "pub",
        "-r",
        "2",
        "/emergency_stop",
        "std_msgs/Int32",
        "data: 1",
    ]));
    let unreadable = || {
        m.status()["emergency_stop"]
            .as_str()
            .is_some_and(|s| s.contains("std_msgs/Int32"))
    };
    assert!(wait_until(20, unreadable), "status: {}", m.status());
    assert_eq!(m.status()["robot"], "held");
    let here = m.odom();
    say_done(
        &m,
        &out,
        "turn left 30 degrees",
        "cannot read as an emergency stop",
    );
    assert!(moved_from(&m, here) < 0.02, "the base moved while held");
    // Ctrl-C: rostopic unregisters (a killed node stays on the master
    // until `rosnode cleanup`, and the base stays held till then).
    let mut int32 = int32;
    int32.signal("-INT");
    int32.wait_exit(20).expect("rostopic pub ended");
    let clear = || m.status()["emergency_stop"] == "clear";
    assert!(wait_until(20, clear), "status: {}", m.status());
    say_done(&m, &out, "turn right 30 degrees", "Done: turn right 30");
}

/// A panic inside a turn while the robot drives (a fault the debug build
/// injects): the robot is stopped, the node says so and goes on.
#[test]
fn a_panic_in_a_turn_stops_the_moving_robot_and_the_node_goes_on() {
    let m = Master::start();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = m.base(&["--no-move-base"], &log);
    let home = common::home_with_models();
    let vars = [("SIL_TEST_PANIC_WHILE_DRIVING", "1")];
    let sil = m.sil_with(&["--ephemeral"], home.path(), &vars);
    let out = m.echo("/llm_output");
    let cmd = m.echo("/cmd_vel");
    start_drive(&m, &out, &cmd, "go forward 3 meters");
    wait_reply(&out, "Something broke on my side", 20);
    // The motion's last command is a zero (the panic comes half a second
    // in; the echo may show it together with the first moving ones).
    let zeroed = wait_until(5, || data(&cmd).last().is_some_and(|l| l == ZERO));
    assert!(zeroed, "no zero velocity after the panic: {:?}", data(&cmd));
    assert!(sil.output().contains("a turn panicked"), "{}", sil.output());
    std::thread::sleep(Duration::from_millis(500));
    let (x, _) = m.odom();
    assert!(x < 2.0, "the base drove on to x = {x} after the panic");
    // The node goes on.
    start_drive(&m, &out, &cmd, "turn left 30 degrees");
    wait_reply(&out, "Done: turn left 30", 60);
}

#[test]
fn a_map_from_the_map_topic_with_the_authors_destinations() {
    let m = Master::start();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("base.log");
    let _base = m.base(&["--no-move-base", "--room", "8", "6"], &log);
    let config = dir.path().join("sil_config.yaml");
    std::fs::write(
        &config,
        "destinations:\n  charging_dock:\n    display_name: \"Charging Dock\"\n    aliases: [\"dock\"]\n    coords: {x: 4.0, y: 2.0, z: 0.0}\n\
         topics:\n  llm_output: /robot_says\n",
    )
    .unwrap();
    let home = common::home_with_models();
    let cfg = config.to_str().unwrap();
    let sil = m.sil(
        &["--ephemeral", "--map-topic", "/map", "--config", cfg],
        home.path(),
    );
    sil.wait_for("world map", 1);
    // The authors' topic names are read from the same file.
    let out = m.echo("/robot_says");
    m.say("/llm_input", "go to the dock");
    wait_reply(&out, "Charging Dock", 90);
    let (x, y) = m.odom();
    assert!(
        ((x - 4.0).powi(2) + (y - 2.0).powi(2)).sqrt() < 0.3,
        "at ({x}, {y})"
    );
}

#[test]
fn the_bridge_refuses_to_start_without_a_master() {
    let port = common::free_port();
    let out = Command::new(env!("CARGO_BIN_EXE_sil"))
        .args(["ros", "--ephemeral"])
        .env("ROS_MASTER_URI", format!("http://localhost:{port}/"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("cannot reach the ROS master") && err.contains("roscore"),
        "{err}"
    );
}

/// `sil serve --robot ros1`: the web sessions share the real robot — one
/// drives, another's motion is refused by name and its STOP ends the
/// motion — and the ROS topics' person is served beside them.
#[test]
fn the_web_sessions_share_the_ros_robot() {
    let m = Master::start();
    let dir = tempfile::tempdir().unwrap();
    let _base = m.base(&["--no-move-base"], &dir.path().join("base.log"));
    let home = common::home_with_models();
    let port = common::free_port();
    let token = "ros-serve-test-token-0001";
    let server = Proc::spawn(
        m.env(&mut Command::new(env!("CARGO_BIN_EXE_sil")))
            .env("SIL_HOME", home.path())
            .args(["--threads", "1", "serve", "--robot", "ros1", "--ephemeral"])
            .args(["--port", &port.to_string(), "--token", token]),
    );
    server.wait_for("SIL is serving", 120);
    assert!(
        server.output().contains("served as person \"ros\""),
        "{}",
        server.output()
    );
    let api = |method: &str, path: &str, key: Option<&str>, body: Option<serde_json::Value>| {
        let url = format!("http://127.0.0.1:{port}{path}");
        let auth = format!("Bearer {token}");
        let key = key.unwrap_or("");
        let mut r = match (method, body) {
            ("GET", _) => ureq::get(&url)
                .header("Authorization", &auth)
                .header("X-Session-Key", key)
                .call(),
            (_, Some(b)) => ureq::post(&url)
                .header("Authorization", &auth)
                .header("X-Session-Key", key)
                .send_json(&b),
            (_, None) => ureq::post(&url)
                .header("Authorization", &auth)
                .header("X-Session-Key", key)
                .send_empty(),
        }
        .unwrap();
        r.body_mut().read_json::<serde_json::Value>().unwrap()
    };
    let open = |user: &str| {
        let info = api(
            "POST",
            "/api/sessions",
            None,
            Some(serde_json::json!({ "user": user })),
        );
        (
            info["id"].as_str().unwrap().to_string(),
            info["key"].as_str().unwrap().to_string(),
        )
    };
    let (a, a_key) = open("lena");
    let (b, b_key) = open("milo");
    let state =
        |id: &str, key: &str| api("GET", &format!("/api/sessions/{id}/state"), Some(key), None);
    let until = |what: &str, secs: u64, ok: &dyn Fn() -> bool| {
        let end = Instant::now() + Duration::from_secs(secs);
        while !ok() {
            assert!(Instant::now() < end, "{what}: not within {secs} s");
            std::thread::sleep(Duration::from_millis(100));
        }
    };
    api(
        "POST",
        &format!("/api/sessions/{a}/say"),
        Some(&a_key),
        Some(serde_json::json!({ "text": "drive forward 3 meters" })),
    );
    until("lena drives", 60, &|| state(&b, &b_key)["driver"] == "lena");
    api(
        "POST",
        &format!("/api/sessions/{b}/say"),
        Some(&b_key),
        Some(serde_json::json!({ "text": "turn left" })),
    );
    until("milo is told", 60, &|| {
        state(&b, &b_key)["transcript"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| {
                e["type"] == "reply" && e["text"].as_str().unwrap().contains("lena is driving")
            })
    });
    let cmd = m.echo("/cmd_vel");
    api(
        "POST",
        &format!("/api/sessions/{b}/stop"),
        Some(&b_key),
        None,
    );
    until("lena's turn ends", 30, &|| {
        !state(&a, &a_key)["turns"][0]["outcome"].is_null()
    });
    assert_eq!(state(&a, &a_key)["turns"][0]["outcome"], "interrupted");
    let (x, _) = m.odom();
    assert!(x < 2.5, "the base went on to x = {x} after milo's STOP");
    // The last velocity sent is zero.
    std::thread::sleep(Duration::from_millis(500));
    let last = data(&cmd);
    assert!(
        last.last()
            .is_some_and(|l| l.contains("0.0,0.0,0.0,0.0,0.0,0.0")),
        "{last:?}"
    );
    // The robot moves again for the next command, and the ROS topics'
    // person is served too.
    let out = m.echo("/llm_output");
    m.say("/llm_input", "where are you?");
    wait_reply(&out, "", 60);

    // Something else drives the base (a joystick: the real `rostopic pub`
    // at 10 Hz); the pages follow it while no session drives.
    let before = state(&a, &a_key)["pose"]["x"].as_f64().unwrap();
    let joystick = Proc::spawn(m.env(&mut Command::new("rostopic")).args([
        "pub",
        "-r",
        "10",
        "/cmd_vel",
        "geometry_msgs/Twist",
        "{linear: {x: -0.3}}",
    ]));
    std::thread::sleep(Duration::from_secs(3));
    drop(joystick);
    // The base stops 0.5 s after the last velocity it heard.
    std::thread::sleep(Duration::from_millis(800));
    let (x, _) = m.odom();
    assert!(
        (x - before).abs() > 0.1,
        "the joystick did not move the base: x {before} → {x}"
    );
    until("the page follows the base", 10, &|| {
        (state(&b, &b_key)["pose"]["x"].as_f64().unwrap() - x).abs() < 0.03
    });
}
