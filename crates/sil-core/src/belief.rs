//! Belief states (Eq. belief): B^i_t = (z, k, u, H, Ψ).

use crate::human::HumanModel;
use crate::vector::{check, check_direction, normalized};
use crate::Result;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Where uncertainty about an interpretation comes from, each in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct UncertaintyMap {
    /// What to do (navigate, answer, teach, …).
    pub intent: f32,
    /// Distances, angles, speeds, counts.
    pub parameters: f32,
    /// Which place or object.
    pub destination: f32,
}

/// A source of uncertainty.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UncertaintySource {
    /// What to do.
    Intent,
    /// Distances, angles, speeds.
    Parameters,
    /// Which place or object.
    Destination,
}

impl UncertaintyMap {
    /// A map with every source clamped into [0, 1] (NaN becomes 1: unknown is uncertain).
    pub fn new(intent: f32, parameters: f32, destination: f32) -> Self {
        let c = |v: f32| if v.is_nan() { 1.0 } else { v.clamp(0.0, 1.0) };
        Self {
            intent: c(intent),
            parameters: c(parameters),
            destination: c(destination),
        }
    }

    /// The largest source and its value (ties: intent, then destination, then parameters).
    pub fn dominant(&self) -> (UncertaintySource, f32) {
        let mut best = (UncertaintySource::Intent, self.intent);
        for (s, v) in [
            (UncertaintySource::Destination, self.destination),
            (UncertaintySource::Parameters, self.parameters),
        ] {
            if v > best.1 {
                best = (s, v);
            }
        }
        best
    }
}

/// A bounded history of interaction embeddings (oldest dropped first).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct History {
    capacity: usize,
    items: VecDeque<Vec<f32>>,
}

impl History {
    /// An empty history holding at most `capacity` embeddings.
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity: capacity.max(1),
            items: VecDeque::new(),
        }
    }

    /// Adds an embedding, dropping the oldest when full.
    pub fn push(&mut self, z: Vec<f32>) {
        if self.items.len() == self.capacity {
            self.items.pop_front();
        }
        self.items.push_back(z);
    }

    /// Oldest first.
    pub fn iter(&self) -> impl Iterator<Item = &[f32]> {
        self.items.iter().map(Vec::as_slice)
    }

    /// Number of embeddings held.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether it holds nothing.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
}

/// The agent's running estimate of the human's latent belief and confidence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HumanEstimate {
    /// Estimated z^H (unit vector).
    pub z: Vec<f32>,
    /// Estimated k^H.
    pub k: f32,
}

/// Ψ: the actor-specific part of a belief.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "actor", rename_all = "snake_case")]
pub enum ActorModel {
    /// For the human: a preference and style model.
    Human(HumanModel),
    /// For the agent: its estimate of the human.
    Agent(HumanEstimate),
}

/// One actor's belief state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BeliefState {
    z: Vec<f32>,
    k: f32,
    /// Uncertainty over its sources.
    pub u: UncertaintyMap,
    /// Recent interaction embeddings.
    pub history: History,
    /// Ψ.
    pub model: ActorModel,
}

impl BeliefState {
    /// A belief at direction `z` (normalised; must be finite, non-zero, of dimension `dim`).
    pub fn new(
        z: &[f32],
        dim: usize,
        k: f32,
        history_capacity: usize,
        model: ActorModel,
    ) -> Result<Self> {
        check_direction(z, dim)?;
        Ok(Self {
            z: normalized(z)?,
            k: clamp_unit(k),
            u: UncertaintyMap::default(),
            history: History::new(history_capacity),
            model,
        })
    }

    /// z, a unit vector.
    pub fn z(&self) -> &[f32] {
        &self.z
    }

    /// k ∈ [0, 1].
    pub fn k(&self) -> f32 {
        self.k
    }

    /// Sets k, clamped into [0, 1] (NaN leaves it unchanged).
    pub fn set_k(&mut self, k: f32) {
        if !k.is_nan() {
            self.k = clamp_unit(k);
        }
    }

    /// Replaces z by `z / ‖z‖`; on a bad vector the belief is unchanged and the error returned.
    pub fn set_z(&mut self, z: &[f32]) -> Result<()> {
        check_direction(z, self.z.len())?;
        self.z = normalized(z)?;
        Ok(())
    }

    /// Checks a vector against this belief's dimension.
    pub fn check(&self, v: &[f32]) -> Result<()> {
        check(v, self.z.len())
    }
}

/// Clamps into [0, 1].
pub fn clamp_unit(v: f32) -> f32 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}
