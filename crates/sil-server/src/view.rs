//! What a session looks like from outside, kept up to date while it runs so
//! that `GET …/state` and `GET …/memory` answer at once, also in the middle
//! of a long motion: the pose, the paths, the open question, the turns'
//! metrics, what was seen, and the recent events (a reloaded page shows the
//! conversation again from these).

use serde::Serialize;
use sil_agent::{Agent, Event};
use std::collections::VecDeque;

/// Events kept for a page that reloads.
pub const TRANSCRIPT_LEN: usize = 400;
/// Turns kept for the chart.
pub const TURNS_LEN: usize = 500;
/// Points of the driven path kept (older ones are thinned out).
pub const DRIVEN_LEN: usize = 4000;

/// A pose in the map frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PoseView {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, degrees, counter-clockwise from +x.
    pub yaw_deg: f64,
}

impl From<sil_world::Pose> for PoseView {
    fn from(p: sil_world::Pose) -> Self {
        Self {
            x: p.x,
            y: p.y,
            yaw_deg: p.yaw.to_degrees(),
        }
    }
}

/// The question the agent is waiting on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Question {
    /// As asked.
    pub question: String,
    /// The options, in order (answer "1", "2", … or in words).
    pub options: Vec<String>,
}

/// One turn, for the chart and the table of uncertainty sources.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TurnView {
    /// 1, 2, … in this session.
    pub index: usize,
    /// What the person said.
    pub text: String,
    /// The turn's belief metrics, when it interpreted something.
    pub belief: Option<sil_agent::BeliefMetrics>,
    /// How it ended (succeeded, failed, clarified, interrupted), once it did.
    pub outcome: Option<String>,
}

/// An object the robot perceived (its own estimate, not the world file's).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeenObject {
    /// Class label.
    pub class: String,
    /// Estimated x, metres.
    pub x: f64,
    /// Estimated y, metres.
    pub y: f64,
    /// The place it is in.
    pub place: Option<String>,
    /// Detections fused.
    pub times_seen: usize,
}

/// The session's state as `GET …/state` returns it.
#[derive(Debug, Clone, Serialize)]
pub struct View {
    /// Whose session.
    pub user: String,
    /// The robot's pose now.
    pub pose: PoseView,
    /// Whether the robot is executing a motion.
    pub moving: bool,
    /// With a shared robot: the person whose turn drives it now.
    pub driver: Option<String>,
    /// Whether a turn is running.
    pub busy: bool,
    /// Turns waiting to run.
    pub queued: usize,
    /// WebSockets open on the session.
    pub sockets: usize,
    /// The open clarification question.
    pub question: Option<Question>,
    /// The turns so far (the newest last).
    pub turns: VecDeque<TurnView>,
    /// The path driven this session.
    pub driven: Vec<[f64; 2]>,
    /// The path of the motion running or last run.
    pub planned: Vec<[f64; 2]>,
    /// What the robot has seen.
    pub seen: Vec<SeenObject>,
    /// The recent events, as sent on the WebSocket.
    pub transcript: VecDeque<serde_json::Value>,
    /// The last failure of the agent itself (not of a command), if any.
    pub error: Option<String>,
}

impl View {
    /// The view of a new session of `user` with the robot at `pose`.
    pub fn new(user: &str, pose: sil_world::Pose) -> Self {
        Self {
            user: user.to_string(),
            pose: pose.into(),
            moving: false,
            driver: None,
            busy: false,
            queued: 0,
            sockets: 0,
            question: None,
            turns: VecDeque::new(),
            driven: vec![[pose.x, pose.y]],
            planned: Vec::new(),
            seen: Vec::new(),
            transcript: VecDeque::new(),
            error: None,
        }
    }

    /// Keeps `event` (already as JSON) in the transcript.
    pub fn remember(&mut self, event: serde_json::Value) {
        if self.transcript.len() == TRANSCRIPT_LEN {
            self.transcript.pop_front();
        }
        self.transcript.push_back(event);
    }

    /// A turn of `text` starts.
    pub fn start_turn(&mut self, text: &str) {
        let index = self.turns.back().map_or(1, |t| t.index + 1);
        if self.turns.len() == TURNS_LEN {
            self.turns.pop_front();
        }
        self.turns.push_back(TurnView {
            index,
            text: text.to_string(),
            belief: None,
            outcome: None,
        });
        self.busy = true;
    }

    /// What an agent event changes.
    pub fn apply(&mut self, event: &Event) {
        match event {
            Event::Belief(b) => {
                if let Some(t) = self.turns.back_mut() {
                    t.belief = Some(b.clone());
                }
            }
            Event::Clarification {
                question, options, ..
            } => {
                self.question = Some(Question {
                    question: question.clone(),
                    options: options.clone(),
                })
            }
            Event::Pose { x, y, yaw_deg } => {
                self.pose = PoseView {
                    x: *x,
                    y: *y,
                    yaw_deg: *yaw_deg,
                }
            }
            Event::Done { outcome, .. } => {
                if let Some(t) = self.turns.back_mut() {
                    t.outcome = Some(outcome.clone());
                }
            }
            Event::Reply { .. } | Event::Progress { .. } => {}
        }
    }

    /// After a turn: what only the agent knows (the open question, what was seen).
    pub fn end_turn(&mut self, agent: &Agent) {
        self.busy = false;
        if !agent.is_waiting() {
            self.question = None;
        }
        self.pose = agent.robot().pose().into();
        self.seen = seen_objects(agent);
    }

    /// Adds a point to the driven path, thinning the older half when full.
    pub fn drive_to(&mut self, x: f64, y: f64) {
        if let Some(last) = self.driven.last() {
            if (last[0] - x).hypot(last[1] - y) < 0.02 {
                return;
            }
        }
        if self.driven.len() >= DRIVEN_LEN {
            let half = self.driven.len() / 2;
            let thinned: Vec<[f64; 2]> = self.driven[..half].iter().step_by(2).copied().collect();
            self.driven.splice(..half, thinned);
        }
        self.driven.push([x, y]);
    }
}

/// What `agent` has perceived.
pub fn seen_objects(agent: &Agent) -> Vec<SeenObject> {
    agent
        .semantic_map()
        .tracks()
        .iter()
        .map(|t| SeenObject {
            class: t.class.clone(),
            x: t.position[0],
            y: t.position[1],
            place: t.place.clone(),
            times_seen: t.times_seen,
        })
        .collect()
}

/// One episode, as the memory view lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeView {
    /// Its id in the memory.
    pub id: i64,
    /// Unix time, milliseconds.
    pub timestamp_ms: i64,
    /// What the person said.
    pub input: String,
    /// What the robot answered.
    pub response: String,
    /// Whether it succeeded.
    pub success: bool,
}

/// One taught or learned entry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaughtView {
    /// The phrase (the key to forget it by).
    pub key: String,
    /// What it means.
    pub value: String,
}

/// A nickname learned from answers to questions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LearnedView {
    /// The phrase (the key to forget it by).
    pub key: String,
    /// The place it names.
    pub place: String,
    /// Times confirmed.
    pub confirmed: u32,
    /// Times contradicted.
    pub contradicted: u32,
    /// Whether it is used without asking.
    pub trusted: bool,
}

/// A person's memory as `GET …/memory` returns it.
#[derive(Debug, Clone, Default, Serialize)]
pub struct MemoryView {
    /// Episodes kept.
    pub episodes_total: usize,
    /// The most recent episodes, newest first.
    pub episodes: Vec<EpisodeView>,
    /// Taught aliases ("when I say … I mean …"), their steps in words; kind `alias`.
    pub aliases: Vec<TaughtView>,
    /// Preferences; kind `preference`.
    pub preferences: Vec<TaughtView>,
    /// Nicknames learned from answers; kind `learned`.
    pub learned: Vec<LearnedView>,
    /// How much more readily (> 0) or less readily (< 0) this person is
    /// asked, learned from the feedback checkboxes.
    pub ask_readiness: f32,
}

/// A taught procedure's steps as the agent says them ("go to the corridor,
/// then …"); the JSON itself if it is not a list of steps.
fn plan_in_words(value: &serde_json::Value) -> String {
    match serde_json::from_value::<Vec<sil_core::plan::Step>>(value.clone()) {
        Ok(steps) => sil_core::plan::Plan::new(steps).paraphrase(),
        Err(_) => value.to_string(),
    }
}

/// Recent episodes listed.
pub const RECENT_EPISODES: usize = 20;

impl MemoryView {
    /// The memory of `agent`'s person.
    pub fn of(agent: &Agent) -> Self {
        let memory = agent.memory();
        let taught = |t: &sil_memory::TaughtTable, words: fn(&serde_json::Value) -> String| {
            t.current
                .values()
                .map(|t| TaughtView {
                    key: t.key.clone(),
                    value: words(&t.value),
                })
                .collect()
        };
        let learned = sil_agent::nicknames(memory, agent.world())
            .into_iter()
            .map(|n| LearnedView {
                key: n.phrase.clone(),
                place: sil_agent::display_name(agent.world(), &n.target),
                confirmed: n.evidence.confirmed,
                contradicted: n.evidence.contradicted,
                trusted: n.standing == sil_agent::Standing::Trusted,
            })
            .collect();
        Self {
            episodes_total: memory.len(),
            episodes: memory
                .episodes()
                .rev()
                .take(RECENT_EPISODES)
                .map(|(id, e)| EpisodeView {
                    id,
                    timestamp_ms: e.timestamp_ms,
                    input: e.input.clone(),
                    response: e.response.clone(),
                    success: e.success,
                })
                .collect(),
            ask_readiness: agent.ask_readiness(),
            aliases: taught(memory.procedures(), plan_in_words),
            preferences: taught(memory.preferences(), |v| v.to_string()),
            learned,
        }
    }
}
