//! Hyper-parameters of SIL's core equations (DESIGN.md §6, the paper's
//! Appendix table) and the ablation switches of its Table II.

use serde::{Deserialize, Serialize};

/// Everything the belief, alignment and uncertainty math is tuned by.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CoreConfig {
    /// Dimension of the shared latent space (256).
    pub dim: usize,
    /// η₁…η₆ of (Eq. belief-change): 0.6, 0.3, 0.1, 0.7, 0.2, 0.1.
    pub eta: [f32; 6],
    /// α_A, the agent's adaptation rate (0.1).
    pub alpha_a: f32,
    /// α_H, the human's adaptation rate (0.05).
    pub alpha_h: f32,
    /// τ_mis, the misalignment threshold on ρ (0.6).
    pub tau_mis: f32,
    /// k^H₀, the human's initial confidence (0.8).
    pub k_h0: f32,
    /// k^A₀, the agent's initial confidence (0.5).
    pub k_a0: f32,
    /// σ_init: expected norm of the noise that makes B^A₀ a noisy copy of B^H₀ (0.1).
    pub sigma_init: f32,
    /// Standard deviation of the influence matrices' initial entries (0.01).
    pub influence_sigma: f32,
    /// Learning rate of the influence matrices' online update (0.05).
    pub influence_lr: f32,
    /// Capacity of each belief's interaction history H (16).
    pub history_capacity: usize,
    /// Confidence dynamics.
    pub confidence: ConfidenceConfig,
    /// Uncertainty quantification.
    pub uncertainty: UncertaintyConfig,
    /// Ablation switches.
    pub ablation: Ablation,
    /// Seed of every random draw (influence initialisation, initial noise).
    pub seed: u64,
}

impl Default for CoreConfig {
    fn default() -> Self {
        Self {
            dim: 256,
            eta: [0.6, 0.3, 0.1, 0.7, 0.2, 0.1],
            alpha_a: 0.1,
            alpha_h: 0.05,
            tau_mis: 0.6,
            k_h0: 0.8,
            k_a0: 0.5,
            sigma_init: 0.1,
            influence_sigma: 0.01,
            influence_lr: 0.05,
            history_capacity: 16,
            confidence: ConfidenceConfig::default(),
            uncertainty: UncertaintyConfig::default(),
            ablation: Ablation::default(),
            seed: 0x5117,
        }
    }
}

/// How confidences move (the paper gives only their initial values; see
/// [`crate::coadapt`] for the rule these parameterise).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ConfidenceConfig {
    /// Gain of k^A towards 1 on success (0.15).
    pub agent_up: f32,
    /// Loss of k^A towards 0 on failure (0.3).
    pub agent_down: f32,
    /// Loss of k^A per unit of interpretation uncertainty U (0.1).
    pub agent_uncertainty: f32,
    /// Gain of k^H towards 1 on success (0.1).
    pub human_up: f32,
    /// Loss of k^H towards 0 on failure (0.2).
    pub human_down: f32,
    /// Gain of both towards 1 when a clarification is resolved (0.2).
    pub clarification: f32,
    /// λ: weight of the current interpretation's certainty 1 − U in the
    /// agent's confidence for this turn (0.8); 1 − λ goes to the long-run k^A.
    pub turn_certainty_weight: f32,
}

impl Default for ConfidenceConfig {
    fn default() -> Self {
        Self {
            agent_up: 0.15,
            agent_down: 0.3,
            agent_uncertainty: 0.1,
            human_up: 0.1,
            human_down: 0.2,
            clarification: 0.2,
            turn_certainty_weight: 0.8,
        }
    }
}

/// Weights of U(x) and the consensus (Eq. llm-int).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UncertaintyConfig {
    /// α_u: weight of the dispersion D against 1 − C_ling (0.5).
    pub alpha_u: f32,
    /// β_u: weight of the context novelty C_ctx (0.1).
    pub beta_u: f32,
    /// Temperature scale of the members' weights w_k = softmax(−T_k / t_scale) (0.5):
    /// conservative (low-temperature) members count more.
    pub weight_temperature: f32,
    /// U above which the agent asks even when ρ is high enough (0.5).
    pub ask_above: f32,
}

impl Default for UncertaintyConfig {
    fn default() -> Self {
        Self {
            alpha_u: 0.5,
            beta_u: 0.1,
            weight_temperature: 0.5,
            ask_above: 0.5,
        }
    }
}

/// Switches for the ablations of the paper's Table II.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Ablation {
    /// Co-adaptation: the influence terms of (Eq. belief-change) and the learning of W.
    pub coadaptation: bool,
    /// Uncertainty quantification: with it off, U = 0 and one interpretation is used.
    pub uncertainty: bool,
    /// The human's preference model.
    pub preference_model: bool,
}

impl CoreConfig {
    /// How many interpretations to sample for an ensemble of `k`: one with
    /// uncertainty quantification ablated.
    pub fn ensemble_size(&self, k: usize) -> usize {
        if self.ablation.uncertainty {
            k.max(1)
        } else {
            1
        }
    }
}

impl Default for Ablation {
    fn default() -> Self {
        Self {
            coadaptation: true,
            uncertainty: true,
            preference_model: true,
        }
    }
}
