//! The episode record (paper §III-C, "episodic memory"): one completed
//! interaction with everything SIL learns from later.

use crate::belief::{BeliefState, UncertaintyMap};
use serde::{Deserialize, Serialize};

/// An episode's identifier, unique within one memory store.
pub type EpisodeId = i64;

/// A belief at the moment an episode was stored: B_i = (z, k, u).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BeliefSnapshot {
    /// The belief's direction in 𝒵.
    pub z: Vec<f32>,
    /// Its confidence k ∈ [0, 1].
    pub k: f32,
    /// Its uncertainty over the sources.
    pub u: UncertaintyMap,
}

impl BeliefSnapshot {
    /// The snapshot of `belief`.
    pub fn of(belief: &BeliefState) -> Self {
        Self {
            z: belief.z().to_vec(),
            k: belief.k(),
            u: belief.u,
        }
    }
}

/// How the interaction ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutcomeStatus {
    /// The plan ran to completion (or the question was answered).
    Succeeded,
    /// The plan failed (no path, unsafe, refused, …) or the user said it was wrong.
    Failed,
    /// The agent asked for clarification instead of acting.
    Clarified,
    /// The user interrupted it.
    Interrupted,
}

/// Where and how the interaction ran.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExecutionContext {
    /// Robot pose (x, y in metres, θ in radians) when the turn began.
    pub pose: [f64; 3],
    /// The named place the robot was in, if any.
    pub place: Option<String>,
    /// The executed plan as JSON (the plan schema's serialisation), if any.
    pub plan: Option<serde_json::Value>,
    /// How it ended.
    pub outcome: OutcomeStatus,
    /// The reason, for a failure (e.g. "no free path to the lab").
    pub detail: String,
    /// The places whose area the robot entered during the turn, in order
    /// (absent in records written before it existed).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub visits: Vec<String>,
}

/// One interaction e_i = (x_i, y_i, c_i, φ(x_i), B^H_i, B^A_i, ρ_i, s_i, t_i).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Episode {
    /// The user it belongs to; no query returns another user's episodes.
    pub user: String,
    /// Unix time in milliseconds.
    pub timestamp_ms: i64,
    /// The raw user input x_i.
    pub input: String,
    /// The agent's response y_i.
    pub response: String,
    /// The execution context c_i.
    pub context: ExecutionContext,
    /// The task type (e.g. "navigate", "question", "teach").
    pub task_type: String,
    /// Whether the agent asked for clarification in this interaction.
    pub clarification_asked: bool,
    /// φ(x_i), the latent of the input.
    pub latent: Vec<f32>,
    /// The human's belief B^H_i.
    pub human: BeliefSnapshot,
    /// The agent's belief B^A_i.
    pub agent: BeliefSnapshot,
    /// Belief alignment ρ_i.
    pub rho: f32,
    /// Success s_i.
    pub success: bool,
}
