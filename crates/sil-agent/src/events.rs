//! What a turn emits, as typed events (`sil chat --json` prints one JSON
//! object per event, tagged by `type`).

use serde::Serialize;

/// Belief metrics of a turn.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BeliefMetrics {
    /// ρ for the turn (Eq. belief-align with the turn's agent confidence).
    pub rho: f32,
    /// k^H.
    pub k_h: f32,
    /// k^A.
    pub k_a: f32,
    /// U(x) of the interpretation.
    pub u: f32,
    /// D, C_ling and C_ctx behind U.
    pub d: f32,
    /// C_ling.
    pub c_ling: f32,
    /// C_ctx.
    pub c_ctx: f32,
    /// The dominant source of the agent's uncertainty (intent, parameters, destination).
    pub source: String,
}

/// One event of a turn.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Event {
    /// Something the agent says.
    Reply {
        /// The words.
        text: String,
        /// An adaptive suggestion from semantic memory (paper §III-E), which
        /// a GUI shows apart; only written when true.
        #[serde(skip_serializing_if = "std::ops::Not::not")]
        suggestion: bool,
    },
    /// A clarification question with concrete options.
    Clarification {
        /// The question as said (options included).
        question: String,
        /// The options, in the order offered.
        options: Vec<String>,
        /// The plan of each option (what answering with it would do).
        plans: Vec<sil_core::plan::Plan>,
    },
    /// Progress during a long motion.
    Progress {
        /// What is happening.
        text: String,
        /// Share of the motion done, in [0, 1], where known.
        fraction: Option<f64>,
    },
    /// The robot's pose after a motion.
    Pose {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
        /// Heading, degrees (counter-clockwise from +x).
        yaw_deg: f64,
    },
    /// The turn's belief metrics.
    Belief(BeliefMetrics),
    /// The turn ended.
    Done {
        /// Whether it achieved what was asked (false while a question is open).
        success: bool,
        /// How it ended: succeeded, failed, clarified or interrupted.
        outcome: String,
    },
}

impl Event {
    /// Something the agent says (not a suggestion).
    pub fn reply(text: impl Into<String>) -> Self {
        Self::Reply {
            text: text.into(),
            suggestion: false,
        }
    }
}

/// Where events go while a turn runs.
pub trait EventSink {
    /// Receives one event.
    fn emit(&mut self, event: Event);
}

impl<F: FnMut(Event)> EventSink for F {
    fn emit(&mut self, event: Event) {
        self(event)
    }
}
