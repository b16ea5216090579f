//! Online training of φ with the triplet loss (Eq. contrastive) on a replay
//! mini-batch — the training pass written for φ (`fused.rs`), Adam fused over
//! φ's ten parameter tensors — and the elastic weight consolidation penalty
//! (Eq. Tlos).
//!
//! - Loss: L₃ = mean over the batch of max(‖φ(a) − φ(p)‖² − ‖φ(a) − φ(n)‖² + m, 0), m = 1.
//! - Batch: the most recent `replay_batch` triplets (at least one triplet is
//!   three rows, so BatchNorm never sees a batch of one).
//! - EWC: for each consolidated task k, θ*(k) and the diagonal Fisher F(k) =
//!   mean over the task's recent triplets of (∂L₃/∂θ)², per triplet in
//!   evaluation mode, scaled to mean 1 over all parameters; the penalty
//!   λ/2 Σ_k Σ_i F_i(θ_i − θ*_i)² (λ = 2000) is applied as an exact proximal
//!   step after Adam's (see `apply_adam`).
//!
//! Why the two departures from textbook EWC — both measured in
//! `bench/results/forgetting.md`: the raw Fisher of a hinge loss has a scale
//! set by the margin, the latent width and how many triplets are still
//! inside the margin (its mean was 4·10⁻⁵ here), so an absolute λ = 2000
//! protected nothing (A's accuracy after B 0.78 without EWC, 0.81 with);
//! normalising makes λ a statement about relative importance. And a penalty
//! gradient fed through Adam is divided by the running RMS of the new task's
//! gradients, weakening it exactly where the new task pushes hardest.
//! - A step whose loss or gradients are NaN or infinite is skipped and
//!   reported; the parameters and BatchNorm statistics stay as they were.

use super::adam::{adam_step, all_finite, AdamStep, Proximal};
use super::fused::{triplet_pass, Workspace};
use super::network::{Phi, INPUT_DIM};
use crate::{Error, Result};
use candle_core::{Device, Tensor, D};
use std::collections::VecDeque;

/// One training example: pooled 768-d inputs of an anchor command, a
/// successful similar command and a dissimilar or failed one.
#[derive(Debug, Clone, PartialEq)]
pub struct Triplet {
    /// The current command.
    pub anchor: Vec<f32>,
    /// A successful, semantically similar past command.
    pub positive: Vec<f32>,
    /// A dissimilar or failed past command.
    pub negative: Vec<f32>,
}

/// Training settings (defaults from the paper's Appendix table where it gives them).
#[derive(Debug, Clone, PartialEq)]
pub struct TrainConfig {
    /// Adam learning rate (1e-3).
    pub lr: f32,
    /// Adam β₁ (0.9).
    pub beta1: f32,
    /// Adam β₂ (0.999).
    pub beta2: f32,
    /// Adam ε (1e-8).
    pub eps: f32,
    /// Triplet margin m (1.0).
    pub margin: f32,
    /// Triplets per step, the most recent ones (16).
    pub replay_batch: usize,
    /// Triplets kept for replay (256).
    pub replay_capacity: usize,
    /// EWC λ (2000).
    pub ewc_lambda: f32,
    /// Whether the EWC penalty is applied (the `no-ewc` ablation turns it off).
    pub ewc: bool,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            lr: 1e-3,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
            margin: 1.0,
            replay_batch: 16,
            replay_capacity: 256,
            ewc_lambda: 2000.0,
            ewc: true,
        }
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// L₃ on the batch before the update.
    pub triplet_loss: f32,
    /// The EWC penalty before the update.
    pub ewc_penalty: f32,
    /// Triplets in the batch.
    pub batch: usize,
    /// False when the loss was not finite and nothing changed.
    pub applied: bool,
}

/// A view of the trainer's optimiser state, for checkpoints.
pub(crate) struct OptimizerState<'a> {
    /// Adam first moments, per parameter tensor.
    pub m: &'a [Vec<f32>],
    /// Adam second moments.
    pub v: &'a [Vec<f32>],
    /// Adam steps taken.
    pub t: u64,
    /// The consolidated EWC tasks.
    pub ewc: &'a EwcSums,
}

/// φ with its optimiser state, replay buffer and consolidated tasks.
#[derive(Debug)]
pub struct Trainer {
    phi: Phi,
    config: TrainConfig,
    /// φ's parameters as the trainer's own arrays (φ's order), written back
    /// into φ's tensors after every step.
    theta: Vec<Vec<f32>>,
    /// ∂L₃/∂θ of the last pass, same shapes.
    grads: Vec<Vec<f32>>,
    work: Workspace,
    m: Vec<Vec<f32>>,
    v: Vec<Vec<f32>>,
    t: u64,
    replay: VecDeque<Triplet>,
    ewc: EwcSums,
}

/// The consolidated EWC tasks, folded into per-coordinate sums: S = Σ_k F_k,
/// T = Σ_k F_k θ*_k and the scalar C = Σ_k Σ_i F_k θ*_k², so that
/// Σ_k F_k(θ − θ*_k)² = Σ_i (S θ² − 2 T θ) + C exactly. The penalty and its
/// proximal step θ = (θ′ + p T)/(1 + p S), p = ηλ, then cost one pass, and
/// memory and checkpoints hold two arrays the size of φ however many tasks
/// were consolidated (each task's θ* and F are not kept).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EwcSums {
    tasks: usize,
    s: Vec<Vec<f32>>,
    t: Vec<Vec<f32>>,
    c: f64,
}

impl EwcSums {
    /// Folds in one task: its parameters θ* and their importance F, per
    /// parameter tensor (φ's order).
    pub(crate) fn add(&mut self, theta: &[Vec<f32>], fisher: &[Vec<f32>]) {
        if self.s.is_empty() {
            self.s = fisher.iter().map(|f| vec![0.0; f.len()]).collect();
            self.t = self.s.clone();
        }
        for (i, (f, star)) in fisher.iter().zip(theta).enumerate() {
            for j in 0..f.len() {
                self.s[i][j] += f[j];
                self.t[i][j] += f[j] * star[j];
                self.c += f64::from(f[j] * star[j] * star[j]);
            }
        }
        self.tasks += 1;
    }

    /// Sums restored from a checkpoint.
    pub(crate) fn from_parts(tasks: usize, s: Vec<Vec<f32>>, t: Vec<Vec<f32>>, c: f64) -> Self {
        Self { tasks, s, t, c }
    }

    /// How many tasks were consolidated.
    pub fn tasks(&self) -> usize {
        self.tasks
    }

    /// S = Σ_k F_k and T = Σ_k F_k θ*_k per parameter tensor (empty before
    /// the first task), and C.
    pub(crate) fn parts(&self) -> (&[Vec<f32>], &[Vec<f32>], f64) {
        (&self.s, &self.t, self.c)
    }

    fn is_empty(&self) -> bool {
        self.s.is_empty()
    }
}

fn flat(t: &Tensor) -> Result<Vec<f32>> {
    Ok(t.flatten_all()?.to_vec1::<f32>()?)
}

/// Writes rows `[anchors; positives; negatives]` of `triplets` into `out`
/// (reusing its capacity).
fn stack_rows(triplets: &[&Triplet], out: &mut Vec<f32>) {
    out.clear();
    for pick in [0, 1, 2] {
        for t in triplets {
            out.extend_from_slice(match pick {
                0 => &t.anchor,
                1 => &t.positive,
                _ => &t.negative,
            });
        }
    }
}

impl Trainer {
    /// A trainer for `phi`.
    pub fn new(phi: Phi, config: TrainConfig) -> Result<Self> {
        let zeros: Vec<Vec<f32>> = phi
            .params()
            .iter()
            .map(|(_, v)| vec![0.0; v.as_tensor().elem_count()])
            .collect();
        Self::from_state(phi, config, zeros.clone(), zeros, 0, EwcSums::default())
    }

    /// A trainer with restored optimiser state (checkpoint resume); sizes are checked.
    pub(crate) fn from_state(
        phi: Phi,
        config: TrainConfig,
        m: Vec<Vec<f32>>,
        v: Vec<Vec<f32>>,
        t: u64,
        ewc: EwcSums,
    ) -> Result<Self> {
        let sizes: Vec<usize> = phi
            .params()
            .iter()
            .map(|(_, p)| p.as_tensor().elem_count())
            .collect();
        let fits = |x: &[Vec<f32>]| {
            x.len() == sizes.len() && x.iter().zip(&sizes).all(|(a, n)| a.len() == *n)
        };
        let ewc_fits = ewc.is_empty()
            || (fits(&ewc.s)
                && fits(&ewc.t)
                && ewc.s.iter().chain(&ewc.t).flatten().all(|x| x.is_finite())
                && ewc.c.is_finite());
        if !fits(&m) || !fits(&v) || !ewc_fits {
            return Err(Error::Invalid(
                "checkpoint state does not fit φ's parameters".into(),
            ));
        }
        let theta: Vec<Vec<f32>> = phi
            .params()
            .iter()
            .map(|(_, v)| flat(v.as_tensor()))
            .collect::<Result<_>>()?;
        Ok(Self {
            grads: theta.iter().map(|t| vec![0.0; t.len()]).collect(),
            theta,
            work: Workspace::default(),
            phi,
            config,
            m,
            v,
            t,
            replay: VecDeque::new(),
            ewc,
        })
    }

    /// Adam moments, step count and EWC sums (for checkpoints).
    pub(crate) fn optimizer_state(&self) -> OptimizerState<'_> {
        OptimizerState {
            m: &self.m,
            v: &self.v,
            t: self.t,
            ewc: &self.ewc,
        }
    }

    /// The encoder.
    pub fn phi(&self) -> &Phi {
        &self.phi
    }

    /// The consolidated tasks, as EWC's sums.
    pub fn ewc(&self) -> &EwcSums {
        &self.ewc
    }

    /// Adam steps taken.
    pub fn steps(&self) -> u64 {
        self.t
    }

    /// The `n` most recent triplets of the replay buffer, oldest first.
    pub fn recent(&self, n: usize) -> Vec<Triplet> {
        let skip = self.replay.len().saturating_sub(n);
        self.replay.iter().skip(skip).cloned().collect()
    }

    /// Adds a triplet to the replay buffer (checked: three finite 768-d vectors).
    pub fn observe(&mut self, triplet: Triplet) -> Result<()> {
        for (what, v) in [
            ("anchor", &triplet.anchor),
            ("positive", &triplet.positive),
            ("negative", &triplet.negative),
        ] {
            if v.len() != INPUT_DIM {
                return Err(Error::Invalid(format!(
                    "triplet {what} has dimension {}, expected {INPUT_DIM}",
                    v.len()
                )));
            }
            if v.iter().any(|x| !x.is_finite()) {
                return Err(Error::Invalid(format!(
                    "triplet {what} holds NaN or infinity"
                )));
            }
        }
        if self.replay.len() == self.config.replay_capacity.max(1) {
            self.replay.pop_front();
        }
        self.replay.push_back(triplet);
        Ok(())
    }

    /// Rows `[anchors; positives; negatives]` of `triplets` as one `(3B, 768)` tensor.
    fn stack(triplets: &[&Triplet]) -> Result<Tensor> {
        let mut rows = Vec::new();
        stack_rows(triplets, &mut rows);
        Ok(Tensor::from_vec(
            rows,
            (3 * triplets.len(), INPUT_DIM),
            &Device::Cpu,
        )?)
    }

    /// L₃ as a graph node, and the per-triplet distances (d_ap, d_an).
    /// (Evaluation mode: BatchNorm's running statistics, no dropout. Training
    /// steps use the fused pass of `fused.rs`, checked against this graph.)
    fn loss(&self, triplets: &[&Triplet]) -> Result<(Tensor, Tensor, Tensor)> {
        let b = triplets.len();
        let z = self.phi.forward_t(&Self::stack(triplets)?, false)?;
        let (a, p, n) = (
            z.narrow(0, 0, b)?,
            z.narrow(0, b, b)?,
            z.narrow(0, 2 * b, b)?,
        );
        let d_ap = (&a - &p)?.sqr()?.sum(D::Minus1)?;
        let d_an = (&a - &n)?.sqr()?.sum(D::Minus1)?;
        let loss = ((&d_ap - &d_an)? + f64::from(self.config.margin))?
            .relu()?
            .mean_all()?;
        Ok((loss, d_ap, d_an))
    }

    /// Share of `triplets` with d(a, p) < d(a, n), in evaluation mode.
    pub fn accuracy(&self, triplets: &[Triplet]) -> Result<f32> {
        if triplets.is_empty() {
            return Ok(0.0);
        }
        let refs: Vec<&Triplet> = triplets.iter().collect();
        let (_, d_ap, d_an) = self.loss(&refs)?;
        let (ap, an) = (d_ap.to_vec1::<f32>()?, d_an.to_vec1::<f32>()?);
        Ok(ap.iter().zip(&an).filter(|(p, n)| p < n).count() as f32 / triplets.len() as f32)
    }

    /// L₃ over `triplets` in evaluation mode.
    pub fn eval_loss(&self, triplets: &[Triplet]) -> Result<f32> {
        let refs: Vec<&Triplet> = triplets.iter().collect();
        Ok(self.loss(&refs)?.0.to_scalar::<f32>()?)
    }

    /// One online update on the replay mini-batch.
    pub fn step(&mut self) -> Result<StepReport> {
        let start = self
            .replay
            .len()
            .saturating_sub(self.config.replay_batch.max(1));
        let batch: Vec<&Triplet> = self.replay.iter().skip(start).collect();
        if batch.is_empty() {
            return Err(Error::Invalid("no triplets to train on".into()));
        }
        let n = batch.len();
        stack_rows(&batch, &mut self.work.x);
        // On the caller's thread, not the compute pool: the pass's matmuls
        // are single-threaded (48-row matrices gain nothing from a split
        // across two shared cores) and its buffers are the trainer's own.
        let loss = triplet_pass(
            &self.phi,
            &self.theta,
            &mut self.work,
            n,
            self.config.margin,
            &mut self.grads,
        );
        let mut report = StepReport {
            triplet_loss: loss,
            ewc_penalty: 0.0,
            batch: n,
            applied: false,
        };
        let finite = loss.is_finite() && self.grads.iter().all(|g| all_finite(g));
        if finite {
            report.ewc_penalty = self.apply_adam()?;
            self.phi.commit_batch_stats();
            report.applied = true;
        } else {
            self.phi.discard_batch_stats();
        }
        Ok(report)
    }

    /// Adam on the triplet-loss gradient, then the exact proximal step of the
    /// EWC penalty, over every parameter tensor in one pass each; the new
    /// parameters are then written into φ's tensors.
    ///
    /// The penalty is not fed through Adam: Adam divides each coordinate's
    /// gradient by its running RMS, so a quadratic penalty added to the
    /// gradient is normalised away on exactly the coordinates the new task
    /// pushes hardest (the reason AdamW decouples weight decay). Instead,
    /// after the Adam step θ′, θ = argmin ½‖θ − θ′‖²/η + λ/2 Σ_k F_k(θ − θ*_k)²
    /// = (θ′ + ηλ Σ_k F_k θ*_k) / (1 + ηλ Σ_k F_k), stable for any λ.
    /// Returns the EWC penalty λ/2 Σ_k Σ_i F_k,i(θ_i − θ*_k,i)² at the
    /// parameters before the step (computed in the same pass).
    fn apply_adam(&mut self) -> Result<f32> {
        let ewc = self.config.ewc && !self.ewc.is_empty();
        let c = &self.config;
        self.t += 1;
        let t = self.t as i32;
        let (b1, b2) = (c.beta1, c.beta2);
        let (bc1, bc2) = (1.0 - b1.powi(t), 1.0 - b2.powi(t));
        let k = AdamStep {
            b1,
            b2,
            rate: c.lr / bc1,
            inv_sqrt_bc2: 1.0 / bc2.sqrt(),
            eps: c.eps,
        };
        let pull = c.lr * c.ewc_lambda;
        let mut penalty = 0.0f64;
        for (i, (th, g)) in self.theta.iter_mut().zip(&self.grads).enumerate() {
            let prox = ewc.then(|| Proximal {
                s: &self.ewc.s[i],
                t: &self.ewc.t[i],
                pull,
            });
            penalty += adam_step(th, &mut self.m[i], &mut self.v[i], g, k, prox);
        }
        for ((_, var), th) in self.phi.params().iter().zip(&self.theta) {
            let shape = var.as_tensor().shape().clone();
            var.set(&Tensor::from_slice(th, shape, &Device::Cpu)?)?;
        }
        Ok(if ewc {
            (0.5 * f64::from(c.ewc_lambda) * (penalty + self.ewc.c)).max(0.0) as f32
        } else {
            0.0
        })
    }

    /// Consolidates the current task: θ* = the current parameters, F = the
    /// mean squared per-triplet gradient of L₃ over `recent` (evaluation
    /// mode), scaled to mean 1. A task none of whose triplets has a non-zero
    /// loss gets a zero Fisher (it constrains nothing) and a warning.
    pub fn consolidate(&mut self, recent: &[Triplet]) -> Result<()> {
        if recent.is_empty() {
            return Err(Error::Invalid(
                "no triplets to estimate the Fisher information from".into(),
            ));
        }
        let theta = self.theta.clone();
        let mut fisher: Vec<Vec<f32>> = theta.iter().map(|t| vec![0.0; t.len()]).collect();
        for t in recent {
            let (loss, _, _) = self.loss(&[t])?;
            let grads = loss.backward()?;
            for ((_, var), f) in self.phi.params().iter().zip(fisher.iter_mut()) {
                if let Some(g) = grads.get(var.as_tensor()) {
                    for (fi, gi) in f.iter_mut().zip(flat(g)?) {
                        *fi += gi * gi;
                    }
                }
            }
        }
        let n = recent.len() as f32;
        fisher.iter_mut().flatten().for_each(|f| *f /= n);
        let mean = fisher.iter().flatten().sum::<f32>()
            / fisher.iter().map(Vec::len).sum::<usize>() as f32;
        if mean > 0.0 && mean.is_finite() {
            fisher.iter_mut().flatten().for_each(|f| *f /= mean);
        } else {
            tracing::warn!(
                "no triplet of the consolidated task had a non-zero loss: its Fisher is zero and it is not protected"
            );
            fisher.iter_mut().flatten().for_each(|f| *f = 0.0);
        }
        self.ewc.add(&theta, &fisher);
        Ok(())
    }
}
