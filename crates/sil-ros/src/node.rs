//! The node: the agent behind the authors' topic interface. Utterances
//! from `/llm_input` are turns, one at a time; every event of a turn is
//! published (replies on `/llm_output` and `/tts_text`, questions also on
//! `/sil_clarification`, metrics and beliefs, all events on `/sil_events`).
//! Emergency stops and stop words act on the callback thread that received
//! them, without waiting for the turn: zero velocity, the goal cancelled,
//! the turn interrupted. A watchdog sends zero velocity when odometry stops
//! and says so; `/sil_status` goes out every second.

use crate::base::{Base, Hold};
use crate::bus::{Inbound, TextTopic};
use crate::detections::Detections;
use crate::estop::Signal;
use crate::feedback::ExplicitFeedback;
use serde_json::json;
use sil_agent::{Agent, Event, StopHandle};
use sil_world::perception::Camera;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

/// How often `/sil_status` is published.
const STATUS_PERIOD: Duration = Duration::from_secs(1);
/// How often the watchdog looks at the odometry's age.
const WATCHDOG_PERIOD: Duration = Duration::from_millis(20);

/// What the callbacks hand to the turn loop.
enum Work {
    Utterance(String),
    Feedback(String),
    Command(String),
}

/// State shared by the callbacks, the watchdog, the status timer and the turn loop.
struct Shared {
    base: Arc<Base>,
    stop: OnceLock<StopHandle>,
    stop_words: Vec<String>,
    detections: Detections,
    camera: Camera,
    current_task: Mutex<Option<String>>,
    interactions: AtomicU64,
    sil_enabled: bool,
    shutting_down: AtomicBool,
    work: Mutex<Sender<Work>>,
}

impl Shared {
    fn publish(&self, topic: TextTopic, text: &str) {
        if let Err(e) = self.base.bus().publish_text(topic, text) {
            tracing::warn!("{e}");
        }
    }

    /// Says `text` as the robot (reply topics).
    fn say(&self, text: &str) {
        for t in [TextTopic::Output, TextTopic::Tts, TextTopic::Response] {
            self.publish(t, text);
        }
        let event = Event::reply(text);
        if let Ok(s) = serde_json::to_string(&event) {
            self.publish(TextTopic::Events, &s);
        }
    }

    /// Stops the robot now and interrupts the running turn.
    fn stop_now(&self, why: &str) {
        self.base.halt();
        if let Some(s) = self.stop.get() {
            s.stop();
        }
        tracing::info!("stopped: {why}");
    }

    fn forward(&self, w: Work) {
        // The turn loop is gone only while the node shuts down.
        let _ = self.work.lock().unwrap_or_else(|e| e.into_inner()).send(w);
    }

    /// The e-stop as `/sil_status` shows it: `clear`, `engaged`, or why it
    /// cannot be read.
    fn emergency_stop_state(&self) -> String {
        if self.base.is_held_by(Hold::UnreadableEmergencyStop) {
            self.base.held().unwrap_or_default()
        } else if self.base.is_held_by(Hold::EmergencyStop) {
            "engaged".into()
        } else {
            "clear".into()
        }
    }

    fn status(&self) -> String {
        let robot = if self.base.odometry_age().is_none() {
            "waiting for odometry"
        } else if !self.base.is_alive() {
            "lost (no odometry)"
        } else if self.base.held().is_some() {
            "held"
        } else if self.base.is_halted() {
            "halted"
        } else if self.base.is_moving() {
            "moving"
        } else {
            "idle"
        };
        let task = self
            .current_task
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone();
        json!({
            "active": !self.shutting_down.load(Ordering::SeqCst),
            "sil_enabled": self.sil_enabled,
            "interactions": self.interactions.load(Ordering::SeqCst),
            "current_task": task,
            "robot": robot,
            "emergency_stop": self.emergency_stop_state(),
            "localised": self.base.localised(),
            "navigation": if self.base.bus().navigation_available() { "action server" } else { "own planner" },
        })
        .to_string()
    }
}

/// The bridge between a middleware and the agent, before and while the
/// agent runs.
pub struct Bridge {
    shared: Arc<Shared>,
    work: Receiver<Work>,
}

/// Settings of a bridge.
#[derive(Debug, Clone)]
pub struct BridgeOptions {
    /// The agent's stop words (with the configured ones).
    pub stop_words: Vec<String>,
    /// The robot's camera, for pixel detections.
    pub camera: Camera,
    /// Whether SIL's mechanisms are on (not the static variant).
    pub sil_enabled: bool,
}

impl Bridge {
    /// A bridge over `base`.
    pub fn new(base: Arc<Base>, options: BridgeOptions) -> Self {
        let (tx, rx) = mpsc::channel();
        Self {
            shared: Arc::new(Shared {
                base,
                stop: OnceLock::new(),
                stop_words: options.stop_words,
                detections: Detections::default(),
                camera: options.camera,
                current_task: Mutex::new(None),
                interactions: AtomicU64::new(0),
                sil_enabled: options.sil_enabled,
                shutting_down: AtomicBool::new(false),
                work: Mutex::new(tx),
            }),
            work: rx,
        }
    }

    /// The base.
    pub fn base(&self) -> &Arc<Base> {
        &self.shared.base
    }

    /// The detections the robot hands to the agent.
    pub fn detections(&self) -> Detections {
        self.shared.detections.clone()
    }

    /// What the middleware calls with each message it receives.
    pub fn sink(&self) -> Arc<dyn Fn(Inbound) + Send + Sync> {
        let shared = self.shared.clone();
        Arc::new(move |m| dispatch(&shared, m))
    }

    /// Asks the node to end (a signal): the robot is stopped first.
    pub fn shutdown_handle(&self) -> ShutdownHandle {
        ShutdownHandle(self.shared.clone())
    }

    /// Runs the agent until shutdown: turns, feedback, commands, the
    /// watchdog and the status timer.
    pub fn run(self, mut agent: Agent) -> crate::Result<()> {
        let shared = self.shared;
        let _ = shared.stop.set(agent.stop_handle());
        let watchdog = spawn_watchdog(shared.clone());
        let status = spawn_status(shared.clone());
        let result = loop {
            if shared.shutting_down.load(Ordering::SeqCst) {
                break Ok(());
            }
            match self.work.recv_timeout(Duration::from_millis(100)) {
                Ok(Work::Utterance(text)) => turn(&shared, &mut agent, &text),
                Ok(Work::Feedback(json)) => feedback(&shared, &mut agent, &json),
                Ok(Work::Command(c)) => command(&shared, &mut agent, &c),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => break Ok(()),
            }
        };
        shared.shutting_down.store(true, Ordering::SeqCst);
        shared.base.halt();
        shared.publish(TextTopic::Status, &shared.status());
        let _ = watchdog.join();
        let _ = status.join();
        agent.save()?;
        result
    }
}

/// Ends the node from another thread (SIGINT, SIGTERM): zero velocity and
/// the goal cancelled at once, then the turn loop saves and returns.
#[derive(Clone)]
pub struct ShutdownHandle(Arc<Shared>);

impl ShutdownHandle {
    /// Stops the robot and asks the node to end.
    pub fn shutdown(&self) {
        self.0.shutting_down.store(true, Ordering::SeqCst);
        self.0.stop_now("the node is shutting down");
    }
}

fn dispatch(shared: &Shared, m: Inbound) {
    match m {
        Inbound::Odometry(o) => shared.base.on_odometry(o),
        Inbound::Transforms(ts) => shared.base.on_transforms(ts),
        Inbound::Goal { id, state, text } => shared.base.on_goal(id, state, text),
        Inbound::EmergencyStop(signal) => emergency_stop(shared, signal),
        Inbound::EmergencyStopUnreadable(why) => unreadable_emergency_stop(shared, why),
        Inbound::Utterance(text) => {
            if sil_agent::is_stop_with(text.trim(), &shared.stop_words) {
                // Now, not after the running turn.
                shared.stop_now(&format!("stop word {:?}", text.trim()));
            }
            shared.forward(Work::Utterance(text));
        }
        Inbound::Feedback(json) => shared.forward(Work::Feedback(json)),
        Inbound::Command(c) => shared.forward(Work::Command(c)),
        Inbound::Detections(json) => {
            if let Err(e) = shared
                .detections
                .receive(&json, &shared.base, &shared.camera)
            {
                tracing::warn!("{e}");
                let err =
                    json!({"type": "error", "topic": "sil_detections", "text": e.to_string()});
                shared.publish(TextTopic::Events, &err.to_string());
            }
        }
    }
}

/// Acts on an emergency-stop message: a stop halts at once; an engaged
/// stop (Bool `true`) holds the base until a release (Bool `false`), and
/// only a change is said, so a stop published at 10 Hz is said once.
fn emergency_stop(shared: &Shared, signal: Signal) {
    match signal {
        Signal::Stop(why) => {
            shared.stop_now(&format!("emergency stop ({})", why.trim()));
            shared.say("Emergency stop: I stopped.");
        }
        Signal::Engage => {
            let new = shared
                .base
                .hold(Hold::EmergencyStop, "the emergency stop is engaged");
            shared.stop_now("emergency stop engaged");
            if new {
                shared.say("Emergency stop: I stopped, and I will not move until it is released.");
                shared.publish(TextTopic::Status, &shared.status());
            }
        }
        Signal::Release => {
            if shared.base.unhold(Hold::EmergencyStop) {
                tracing::info!("emergency stop released");
                shared.say("The emergency stop is released. Tell me what to do next.");
                shared.publish(TextTopic::Status, &shared.status());
            }
        }
    }
}

/// A publisher of a type the node cannot read on the e-stop topic holds
/// the base, with an error on the log, `/sil_events` and `/sil_status`.
fn unreadable_emergency_stop(shared: &Shared, why: Option<String>) {
    match why {
        Some(why) => {
            let new = shared.base.hold(Hold::UnreadableEmergencyStop, &why);
            shared.stop_now("the emergency stop cannot be read");
            if new {
                tracing::error!(
                    "/emergency_stop: {why}; the robot will not move until it can be read"
                );
                let err = json!({"type": "error", "topic": "emergency_stop", "text": why});
                shared.publish(TextTopic::Events, &err.to_string());
                shared.publish(TextTopic::Status, &shared.status());
            }
        }
        None => {
            if shared.base.unhold(Hold::UnreadableEmergencyStop) {
                tracing::info!("/emergency_stop can be read again");
                shared.publish(TextTopic::Status, &shared.status());
            }
        }
    }
}

/// One turn, its events published as they come.
fn turn(shared: &Shared, agent: &mut Agent, text: &str) {
    if !sil_agent::is_stop_with(text.trim(), &shared.stop_words) {
        shared.base.release();
    }
    *shared
        .current_task
        .lock()
        .unwrap_or_else(|e| e.into_inner()) = Some(text.to_string());
    let mut sink = |e: Event| publish_event(shared, &e);
    let ran = agent.turn_catching_panics(text, &mut sink);
    shared.interactions.fetch_add(1, Ordering::SeqCst);
    *shared
        .current_task
        .lock()
        .unwrap_or_else(|e| e.into_inner()) = None;
    match ran {
        Ok(report) => {
            if report.rho.is_some() {
                if let Some(b) = agent.beliefs() {
                    let beliefs = json!({
                        "turn": shared.interactions.load(Ordering::SeqCst),
                        "rho": b.alignment(),
                        "k_h": b.human.k(),
                        "k_a": b.agent.k(),
                        "history": b.agent.history.len(),
                    });
                    shared.publish(TextTopic::Beliefs, &beliefs.to_string());
                }
            }
        }
        Err(what) => {
            // The robot stops before anything else is said.
            shared.base.halt();
            tracing::error!("a turn panicked: {what}");
            shared.say(&format!(
                "Something broke on my side ({what}). I stopped the robot; say the command again to go on."
            ));
        }
    }
}

fn publish_event(shared: &Shared, e: &Event) {
    if let Ok(s) = serde_json::to_string(e) {
        shared.publish(TextTopic::Events, &s);
    }
    match e {
        Event::Reply { text, .. } => {
            for t in [TextTopic::Output, TextTopic::Tts, TextTopic::Response] {
                shared.publish(t, text);
            }
        }
        Event::Clarification {
            question, options, ..
        } => {
            shared.publish(TextTopic::Output, question);
            shared.publish(TextTopic::Tts, question);
            let q = json!({"question": question, "options": options});
            shared.publish(TextTopic::Clarification, &q.to_string());
        }
        Event::Belief(m) => {
            let mut v = serde_json::to_value(m).unwrap_or_default();
            v["turn"] = json!(shared.interactions.load(Ordering::SeqCst) + 1);
            shared.publish(TextTopic::Metrics, &v.to_string());
        }
        Event::Progress { .. } | Event::Pose { .. } | Event::Done { .. } => {}
    }
}

fn feedback(shared: &Shared, agent: &mut Agent, json: &str) {
    let said = match ExplicitFeedback::parse(json) {
        Ok(f) => match f.apply(agent) {
            Ok(s) => s,
            Err(e) => format!("I could not learn from that feedback: {e}"),
        },
        Err(e) => format!("I could not read that feedback: {e}"),
    };
    let ev = json!({"type": "feedback", "text": said});
    shared.publish(TextTopic::Events, &ev.to_string());
}

fn command(shared: &Shared, agent: &mut Agent, c: &str) {
    let said = match c.trim() {
        "get_metrics" => {
            let m = agent.memory();
            let episodes: Vec<_> = m.episodes().map(|(_, e)| e).collect();
            let ok = episodes.iter().filter(|e| e.success).count();
            let metrics = json!({
                "interactions": shared.interactions.load(Ordering::SeqCst),
                "episodes": episodes.len(),
                "succeeded": ok,
                "success_rate": if episodes.is_empty() { 0.0 } else { ok as f64 / episodes.len() as f64 },
                "rho": agent.beliefs().map(|b| b.alignment()),
                "k_h": agent.beliefs().map(|b| b.human.k()),
                "k_a": agent.beliefs().map(|b| b.agent.k()),
            });
            shared.publish(TextTopic::Metrics, &metrics.to_string());
            "metrics published".to_string()
        }
        "save_memory" => match agent.save() {
            Ok(()) => "memory and session state saved".to_string(),
            Err(e) => format!("saving failed: {e}"),
        },
        "reset_adaptation" => match agent.reset_adaptation() {
            Ok(()) => "adaptation reset: beliefs start afresh (memory is kept)".to_string(),
            Err(e) => format!("resetting failed: {e}"),
        },
        other => format!("unknown command {other:?}: get_metrics, save_memory or reset_adaptation"),
    };
    let ev = json!({"type": "command", "command": c.trim(), "text": said});
    shared.publish(TextTopic::Events, &ev.to_string());
}

/// Zero velocity as soon as odometry is older than the timeout while the
/// robot was commanded to move; says when the robot is lost and back.
fn spawn_watchdog(shared: Arc<Shared>) -> std::thread::JoinHandle<()> {
    std::thread::spawn(move || {
        let mut lost = false;
        while !shared.shutting_down.load(Ordering::SeqCst) {
            std::thread::sleep(WATCHDOG_PERIOD);
            let alive = shared.base.is_alive();
            if !alive && shared.base.is_moving() {
                shared.base.zero();
            }
            if shared.base.odometry_age().is_none() {
                continue;
            }
            if !alive && !lost {
                lost = true;
                shared.base.zero();
                shared.say("I lost the robot: no odometry for half a second. It is stopped; I will go on when it is back.");
            } else if alive && lost {
                lost = false;
                shared.say("The robot is back: odometry is coming in again.");
            }
        }
    })
}

fn spawn_status(shared: Arc<Shared>) -> std::thread::JoinHandle<()> {
    std::thread::spawn(move || {
        let mut next = Instant::now();
        while !shared.shutting_down.load(Ordering::SeqCst) {
            if Instant::now() >= next {
                shared.publish(TextTopic::Status, &shared.status());
                next += STATUS_PERIOD;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    })
}
