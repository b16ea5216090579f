//! Co-evolving beliefs: initialisation, the co-adaptation update
//! (Eq. belief-change), alignment ρ (Eq. belief-align) and confidence dynamics.
//!
//! **Initialisation** (paper §III-B): B^H₀ is the projection of the first
//! utterance with k^H₀; B^A₀ is a noisy copy of it with k^A₀. The noise is
//! N(0, σ_init²/d) per component, i.e. of expected norm σ_init — with σ_init
//! per component a 256-d unit vector would be drowned (noise norm 1.6).
//!
//! **Confidence dynamics** (the paper gives only k^H₀, k^A₀). After an
//! interaction with success s ∈ [0, 1] and interpretation uncertainty U ∈ [0, 1]:
//!
//! k^A ← k^A + a_up·s·(1 − k^A) − a_down·(1 − s)·k^A − a_U·U·k^A
//! k^H ← k^H + h_up·s·(1 − k^H) − h_down·(1 − s)·k^H
//!
//! and a resolved clarification moves both towards 1 by `clarification`.
//! Every term is a convex step, so k stays in [0, 1]; the result is clamped anyway.
//!
//! **The first clear command.** With k^H₀ = 0.8 and k^A₀ = 0.5, ρ₀ ≤ 0.4 <
//! τ_mis = 0.6: every first command would be questioned. The agent's
//! confidence *for the current turn* therefore blends its long-run k^A with
//! the certainty of the interpretation at hand:
//! k^A_turn = λ·(1 − U) + (1 − λ)·k^A (λ = 0.8). "Move forward 1.5 m"
//! (U ≈ 0.1) gives ρ ≈ 0.65 and executes; "go there" without a referent
//! (U ≈ 0.45) gives ρ ≈ 0.43 and asks. As k^A grows with successes the agent
//! asks less for the same U.

use crate::belief::{clamp_unit, ActorModel, BeliefState, HumanEstimate};
use crate::config::CoreConfig;
use crate::human::HumanModel;
use crate::influence::InfluenceMatrix;
use crate::vector::{check_direction, cosine, normalized};
use crate::Result;
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

/// ρ = ((1 + cos(z^H, z^A)) / 2) · k^H · k^A (Eq. belief-align), in [0, 1].
pub fn alignment(z_h: &[f32], z_a: &[f32], k_h: f32, k_a: f32) -> Result<f32> {
    let c = cosine(z_h, z_a)?;
    Ok(clamp_unit(
        (1.0 + c) / 2.0 * clamp_unit(k_h) * clamp_unit(k_a),
    ))
}

/// What one co-adaptation update did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UpdateReport {
    /// ρ before the update.
    pub rho_before: f32,
    /// ρ after the update.
    pub rho_after: f32,
    /// Loss of the W_HA step (0 when co-adaptation is off).
    pub loss_agent_influence: f32,
    /// Loss of the W_AH step.
    pub loss_human_influence: f32,
}

/// Both actors' beliefs and the influence between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SharedBeliefs {
    /// B^H, the human's belief as the agent models it.
    pub human: BeliefState,
    /// B^A, the agent's belief.
    pub agent: BeliefState,
    w_ha: InfluenceMatrix,
    w_ah: InfluenceMatrix,
    config: CoreConfig,
}

impl SharedBeliefs {
    /// Initial beliefs from the first utterance's latent `z0` (paper §III-B).
    pub fn new(z0: &[f32], config: CoreConfig) -> Result<Self> {
        let d = config.dim;
        check_direction(z0, d)?;
        let mut rng = StdRng::seed_from_u64(config.seed);
        let w_ha = InfluenceMatrix::random(d, config.influence_sigma, &mut rng);
        let w_ah = InfluenceMatrix::random(d, config.influence_sigma, &mut rng);
        let z_h = normalized(z0)?;
        let sigma = config.sigma_init / (d as f32).sqrt();
        let noise = Normal::new(0.0f32, sigma.max(0.0)).ok();
        let noisy: Vec<f32> = z_h
            .iter()
            .map(|v| v + noise.map_or(0.0, |n| n.sample(&mut rng)))
            .collect();
        let cap = config.history_capacity;
        let human = BeliefState::new(
            &z_h,
            d,
            config.k_h0,
            cap,
            ActorModel::Human(HumanModel::default()),
        )?;
        let agent = BeliefState::new(
            &noisy,
            d,
            config.k_a0,
            cap,
            ActorModel::Agent(HumanEstimate {
                z: z_h.clone(),
                k: config.k_h0,
            }),
        )?;
        Ok(Self {
            human,
            agent,
            w_ha,
            w_ah,
            config,
        })
    }

    /// The same beliefs with given influence matrices (for experiments and tests).
    pub fn with_influence(mut self, w_ha: InfluenceMatrix, w_ah: InfluenceMatrix) -> Result<Self> {
        let d = self.config.dim;
        for m in [&w_ha, &w_ah] {
            if m.dim() != d {
                return Err(crate::Error::DimensionMismatch {
                    expected: d,
                    got: m.dim(),
                });
            }
        }
        self.w_ha = w_ha;
        self.w_ah = w_ah;
        Ok(self)
    }

    /// The configuration in force.
    pub fn config(&self) -> &CoreConfig {
        &self.config
    }

    /// The influence matrices (W_HA, W_AH).
    pub fn influence(&self) -> (&InfluenceMatrix, &InfluenceMatrix) {
        (&self.w_ha, &self.w_ah)
    }

    /// ρ with the stored confidences.
    pub fn alignment(&self) -> f32 {
        alignment(
            self.human.z(),
            self.agent.z(),
            self.human.k(),
            self.agent.k(),
        )
        .unwrap_or(0.0)
    }

    /// U as the configuration lets it count: 0 with uncertainty quantification ablated.
    pub fn effective_uncertainty(&self, u: f32) -> f32 {
        if self.config.ablation.uncertainty {
            clamp_unit(u)
        } else {
            0.0
        }
    }

    /// The agent's confidence for a turn whose interpretation has uncertainty `u`.
    pub fn turn_confidence(&self, u: f32) -> f32 {
        let lambda = clamp_unit(self.config.confidence.turn_certainty_weight);
        let u = self.effective_uncertainty(u);
        clamp_unit(lambda * (1.0 - u) + (1.0 - lambda) * self.agent.k())
    }

    /// A stated preference of the human, unless the preference model is ablated.
    pub fn preference(&self, key: &str) -> Option<&crate::human::Preference> {
        match (&self.human.model, self.config.ablation.preference_model) {
            (ActorModel::Human(m), true) => m.preference(key),
            _ => None,
        }
    }

    /// The human model (Ψ^H).
    pub fn human_model_mut(&mut self) -> Option<&mut HumanModel> {
        match &mut self.human.model {
            ActorModel::Human(m) => Some(m),
            ActorModel::Agent(_) => None,
        }
    }

    /// ρ for the current turn: beliefs as they are, agent confidence from [`turn_confidence`](Self::turn_confidence).
    pub fn turn_alignment(&self, u: f32) -> f32 {
        alignment(
            self.human.z(),
            self.agent.z(),
            self.human.k(),
            self.turn_confidence(u),
        )
        .unwrap_or(0.0)
    }

    /// Whether the turn must go to clarification: ρ_turn < τ_mis, or U
    /// above `ask_above`, both thresholds moved by the person's ask
    /// readiness `r` (0: as configured; > 0 asks more readily, < 0 less).
    pub fn is_misaligned(&self, u: f32, r: f32) -> bool {
        self.turn_alignment(u) < self.tau_mis(r) || clamp_unit(u) > self.ask_above(r)
    }

    /// The ρ below which a person with ask readiness `r` is asked.
    pub fn tau_mis(&self, r: f32) -> f32 {
        self.config.tau_mis + r
    }

    /// The U above which a person with ask readiness `r` is asked even
    /// when ρ is high enough.
    pub fn ask_above(&self, r: f32) -> f32 {
        self.config.uncertainty.ask_above - r
    }

    /// The co-adaptation update (Eq. belief-change) with the latest
    /// interaction's latents `z_h_new` (from the human's words) and `z_a_new`
    /// (from the agent's interpretation), and success `s` ∈ [0, 1]:
    ///
    /// z^A ← η₁ z^A + η₂ z^A_new + η₃ (α_A · s · δ^A),  δ^A = tanh(W_HA z^H)
    /// z^H ← η₄ z^H + η₅ z^H_new + η₆ (α_H · (2 − s) · δ^H),  δ^H = tanh(W_AH z^A)
    ///
    /// both ℓ2-normalised; then W learns (see [`crate::influence`]), the
    /// histories grow and the agent's estimate of the human follows. Bad input
    /// (wrong dimension, NaN, ∞, zero) is an error and leaves everything unchanged.
    pub fn update(&mut self, z_h_new: &[f32], z_a_new: &[f32], s: f32) -> Result<UpdateReport> {
        let d = self.config.dim;
        check_direction(z_h_new, d)?;
        check_direction(z_a_new, d)?;
        let s = if s.is_nan() { 0.0 } else { s.clamp(0.0, 1.0) };
        let rho_before = self.alignment();
        let [e1, e2, e3, e4, e5, e6] = self.config.eta;
        let coadapt = self.config.ablation.coadaptation;
        let (z_h, z_a) = (self.human.z().to_vec(), self.agent.z().to_vec());
        let (delta_a, delta_h) = if coadapt {
            (self.w_ha.influence(&z_h)?, self.w_ah.influence(&z_a)?)
        } else {
            (vec![0.0; d], vec![0.0; d])
        };
        let ga = e3 * self.config.alpha_a * s;
        let gh = e6 * self.config.alpha_h * (2.0 - s);
        let next_a: Vec<f32> = (0..d)
            .map(|i| e1 * z_a[i] + e2 * z_a_new[i] + ga * delta_a[i])
            .collect();
        let next_h: Vec<f32> = (0..d)
            .map(|i| e4 * z_h[i] + e5 * z_h_new[i] + gh * delta_h[i])
            .collect();
        // Normalise both before touching anything, so a degenerate result changes nothing.
        let next_a = normalized(&next_a)?;
        let next_h = normalized(&next_h)?;
        let (mut loss_a, mut loss_h) = (0.0, 0.0);
        if coadapt {
            let lr = self.config.influence_lr;
            loss_a = self.w_ha.learn_with(&z_h, &delta_a, &next_a, s, lr)?;
            loss_h = self
                .w_ah
                .learn_with(&z_a, &delta_h, &next_h, (2.0 - s) / 2.0, lr)?;
        }
        self.agent.set_z(&next_a)?;
        self.human.set_z(&next_h)?;
        self.agent.history.push(z_a_new.to_vec());
        self.human.history.push(z_h_new.to_vec());
        if let ActorModel::Agent(estimate) = &mut self.agent.model {
            // The agent's running estimate of the human: an EMA of z^H.
            let mixed: Vec<f32> = estimate
                .z
                .iter()
                .zip(self.human.z())
                .map(|(e, h)| 0.5 * e + 0.5 * h)
                .collect();
            if let Ok(z) = normalized(&mixed) {
                estimate.z = z;
            }
            estimate.k = self.human.k();
        }
        Ok(UpdateReport {
            rho_before,
            rho_after: self.alignment(),
            loss_agent_influence: loss_a,
            loss_human_influence: loss_h,
        })
    }

    /// Confidence dynamics after an interaction (module docs).
    pub fn record_outcome(&mut self, s: f32, u: f32) {
        let c = &self.config.confidence;
        let s = clamp_unit(s);
        let u = self.effective_uncertainty(u);
        let ka = self.agent.k();
        self.agent.set_k(
            ka + c.agent_up * s * (1.0 - ka)
                - c.agent_down * (1.0 - s) * ka
                - c.agent_uncertainty * u * ka,
        );
        let kh = self.human.k();
        self.human
            .set_k(kh + c.human_up * s * (1.0 - kh) - c.human_down * (1.0 - s) * kh);
    }

    /// A clarification was resolved: both confidences move towards 1.
    pub fn clarification_resolved(&mut self) {
        let g = clamp_unit(self.config.confidence.clarification);
        for b in [&mut self.human, &mut self.agent] {
            let k = b.k();
            b.set_k(k + g * (1.0 - k));
        }
    }
}
