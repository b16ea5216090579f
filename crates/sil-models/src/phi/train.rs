//! Online training of φ with the triplet loss (Eq. contrastive) on a replay
//! mini-batch, Adam fused over φ's ten parameter tensors, and the elastic
//! weight consolidation penalty (Eq. Tlos).
//!
//! - Loss: L₃ = mean over the batch of max(‖φ(a) − φ(p)‖² − ‖φ(a) − φ(n)‖² + m, 0), m = 1.
//! - Batch: the most recent `replay_batch` triplets (at least one triplet is
//!   three rows, so BatchNorm never sees a batch of one).
//! - EWC: for each consolidated task k, θ*(k) and the diagonal Fisher F(k) =
//!   mean over the task's recent triplets of (∂L₃/∂θ)², per triplet in
//!   evaluation mode; the penalty λ/2 Σ_k Σ_i F_i(θ_i − θ*_i)² (λ = 2000) enters
//!   the step through its exact gradient λ Σ_k F(θ − θ*).
//! - A step whose loss or gradients are NaN or infinite is skipped and
//!   reported; the parameters and BatchNorm statistics stay as they were.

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

/// A consolidated task: the parameters it ended with and their importance.
#[derive(Debug, Clone, PartialEq)]
pub struct EwcTask {
    /// θ*(k), per parameter tensor (φ's parameter order).
    pub theta: Vec<Vec<f32>>,
    /// F(k), per parameter tensor.
    pub fisher: Vec<Vec<f32>>,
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
    /// Consolidated EWC tasks.
    pub tasks: &'a [EwcTask],
}

/// φ with its optimiser state, replay buffer and consolidated tasks.
#[derive(Debug)]
pub struct Trainer {
    phi: Phi,
    config: TrainConfig,
    m: Vec<Vec<f32>>,
    v: Vec<Vec<f32>>,
    t: u64,
    replay: VecDeque<Triplet>,
    tasks: Vec<EwcTask>,
}

fn flat(t: &Tensor) -> Result<Vec<f32>> {
    Ok(t.flatten_all()?.to_vec1::<f32>()?)
}

impl Trainer {
    /// A trainer for `phi`.
    pub fn new(phi: Phi, config: TrainConfig) -> Result<Self> {
        let zeros: Vec<Vec<f32>> = phi
            .params()
            .iter()
            .map(|(_, v)| vec![0.0; v.as_tensor().elem_count()])
            .collect();
        Self::from_state(phi, config, zeros.clone(), zeros, 0, Vec::new())
    }

    /// A trainer with restored optimiser state (checkpoint resume); sizes are checked.
    pub(crate) fn from_state(
        phi: Phi,
        config: TrainConfig,
        m: Vec<Vec<f32>>,
        v: Vec<Vec<f32>>,
        t: u64,
        tasks: Vec<EwcTask>,
    ) -> Result<Self> {
        let sizes: Vec<usize> = phi
            .params()
            .iter()
            .map(|(_, p)| p.as_tensor().elem_count())
            .collect();
        let fits = |x: &[Vec<f32>]| {
            x.len() == sizes.len() && x.iter().zip(&sizes).all(|(a, n)| a.len() == *n)
        };
        if !fits(&m) || !fits(&v) || tasks.iter().any(|k| !fits(&k.theta) || !fits(&k.fisher)) {
            return Err(Error::Invalid(
                "checkpoint state does not fit φ's parameters".into(),
            ));
        }
        Ok(Self {
            phi,
            config,
            m,
            v,
            t,
            replay: VecDeque::new(),
            tasks,
        })
    }

    /// Adam moments, step count and EWC tasks (for checkpoints).
    pub(crate) fn optimizer_state(&self) -> OptimizerState<'_> {
        OptimizerState {
            m: &self.m,
            v: &self.v,
            t: self.t,
            tasks: &self.tasks,
        }
    }

    /// The encoder.
    pub fn phi(&self) -> &Phi {
        &self.phi
    }

    /// The consolidated tasks.
    pub fn tasks(&self) -> &[EwcTask] {
        &self.tasks
    }

    /// Adam steps taken.
    pub fn steps(&self) -> u64 {
        self.t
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
        let mut rows = Vec::with_capacity(3 * triplets.len() * INPUT_DIM);
        for pick in [0, 1, 2] {
            for t in triplets {
                rows.extend_from_slice(match pick {
                    0 => &t.anchor,
                    1 => &t.positive,
                    _ => &t.negative,
                });
            }
        }
        Ok(Tensor::from_vec(
            rows,
            (3 * triplets.len(), INPUT_DIM),
            &Device::Cpu,
        )?)
    }

    /// L₃ as a graph node, and the per-triplet distances (d_ap, d_an).
    fn loss(&self, triplets: &[&Triplet], train: bool) -> Result<(Tensor, Tensor, Tensor)> {
        let b = triplets.len();
        let z = self.phi.forward_t(&Self::stack(triplets)?, train)?;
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
        let (_, d_ap, d_an) = self.loss(&refs, false)?;
        let (ap, an) = (d_ap.to_vec1::<f32>()?, d_an.to_vec1::<f32>()?);
        Ok(ap.iter().zip(&an).filter(|(p, n)| p < n).count() as f32 / triplets.len() as f32)
    }

    /// L₃ over `triplets` in evaluation mode.
    pub fn eval_loss(&self, triplets: &[Triplet]) -> Result<f32> {
        let refs: Vec<&Triplet> = triplets.iter().collect();
        Ok(self.loss(&refs, false)?.0.to_scalar::<f32>()?)
    }

    fn params_flat(&self) -> Result<Vec<Vec<f32>>> {
        self.phi
            .params()
            .iter()
            .map(|(_, v)| flat(v.as_tensor()))
            .collect()
    }

    /// λ/2 Σ_k Σ_i F_i(θ_i − θ*_i)² for the current parameters.
    fn ewc_penalty(&self, theta: &[Vec<f32>]) -> f32 {
        if !self.config.ewc {
            return 0.0;
        }
        let mut sum = 0.0f32;
        for task in &self.tasks {
            for ((th, star), f) in theta.iter().zip(&task.theta).zip(&task.fisher) {
                sum += th
                    .iter()
                    .zip(star)
                    .zip(f)
                    .map(|((a, b), f)| f * (a - b) * (a - b))
                    .sum::<f32>();
            }
        }
        0.5 * self.config.ewc_lambda * sum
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
        let (loss, _, _) = self.loss(&batch, true)?;
        let triplet_loss = loss.to_scalar::<f32>()?;
        let theta = self.params_flat()?;
        let ewc_penalty = self.ewc_penalty(&theta);
        let mut report = StepReport {
            triplet_loss,
            ewc_penalty,
            batch: n,
            applied: false,
        };
        let grads = if triplet_loss.is_finite() && ewc_penalty.is_finite() {
            self.gradients(&loss)?
        } else {
            None
        };
        match grads {
            Some(grads) => {
                self.apply_adam(theta, grads)?;
                self.phi.commit_batch_stats();
                report.applied = true;
            }
            None => self.phi.discard_batch_stats(),
        }
        Ok(report)
    }

    /// ∂loss/∂θ per parameter tensor, or `None` when any component is not finite.
    fn gradients(&self, loss: &Tensor) -> Result<Option<Vec<Vec<f32>>>> {
        let grads = loss.backward()?;
        let mut out = Vec::with_capacity(self.phi.params().len());
        for (_, var) in self.phi.params() {
            let g = match grads.get(var.as_tensor()) {
                Some(g) => flat(g)?,
                None => vec![0.0; var.as_tensor().elem_count()],
            };
            if g.iter().any(|x| !x.is_finite()) {
                return Ok(None);
            }
            out.push(g);
        }
        Ok(Some(out))
    }

    /// Adam over every parameter tensor in one pass each, EWC gradient included.
    fn apply_adam(&mut self, mut theta: Vec<Vec<f32>>, grads: Vec<Vec<f32>>) -> Result<()> {
        let c = &self.config;
        self.t += 1;
        let t = self.t as i32;
        let (b1, b2) = (c.beta1, c.beta2);
        let (bc1, bc2) = (1.0 - b1.powi(t), 1.0 - b2.powi(t));
        let lambda = if c.ewc { c.ewc_lambda } else { 0.0 };
        for (i, (th, g)) in theta.iter_mut().zip(grads).enumerate() {
            let (m, v) = (&mut self.m[i], &mut self.v[i]);
            for j in 0..th.len() {
                let mut gj = g[j];
                if lambda > 0.0 {
                    for task in &self.tasks {
                        gj += lambda * task.fisher[i][j] * (th[j] - task.theta[i][j]);
                    }
                }
                m[j] = b1 * m[j] + (1.0 - b1) * gj;
                v[j] = b2 * v[j] + (1.0 - b2) * gj * gj;
                th[j] -= c.lr * (m[j] / bc1) / ((v[j] / bc2).sqrt() + c.eps);
            }
        }
        for ((_, var), th) in self.phi.params().iter().zip(theta) {
            let shape = var.as_tensor().shape().clone();
            var.set(&Tensor::from_vec(th, shape, &Device::Cpu)?)?;
        }
        Ok(())
    }

    /// Consolidates the current task: θ* = the current parameters, F = the
    /// mean squared per-triplet gradient of L₃ over `recent` (evaluation mode).
    pub fn consolidate(&mut self, recent: &[Triplet]) -> Result<()> {
        if recent.is_empty() {
            return Err(Error::Invalid(
                "no triplets to estimate the Fisher information from".into(),
            ));
        }
        let theta = self.params_flat()?;
        let mut fisher: Vec<Vec<f32>> = theta.iter().map(|t| vec![0.0; t.len()]).collect();
        for t in recent {
            let (loss, _, _) = self.loss(&[t], false)?;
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
        self.tasks.push(EwcTask { theta, fisher });
        Ok(())
    }
}
