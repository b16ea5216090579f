//! φ: 768 → 512 (ReLU, BatchNorm, Dropout 0.2) → 384 (ReLU, BatchNorm) → 256 (Tanh),
//! as the paper's Appendix table gives it, on candle.
//!
//! Initialisation is seeded and follows PyTorch's `nn.Linear` (weights and
//! biases uniform in ±1/√fan_in); BatchNorm starts at γ = 1, β = 0, running
//! mean 0 and variance 1. Dropout draws its masks from the same seeded RNG,
//! so training is reproducible. Training mode refuses a batch of one
//! (candle's BatchNorm would silently turn its running variance into NaN).
//!
//! BatchNorm is implemented here rather than taken from candle-nn so that a
//! training step's batch statistics are only *proposed* by the forward pass
//! and folded into the running statistics (momentum 0.1, unbiased variance,
//! as PyTorch) when the trainer commits the step — a skipped step (a
//! non-finite loss) leaves them untouched — and so that checkpoints can save
//! and restore them.

use crate::{Error, Result};
use candle_core::{DType, Device, Module, Tensor, Var};
use candle_nn::Linear;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::sync::Mutex;

/// Input width: an all-mpnet-base-v2 embedding (pooled by AttnPool).
pub const INPUT_DIM: usize = 768;
/// First hidden width.
pub const HIDDEN_1: usize = 512;
/// Second hidden width.
pub const HIDDEN_2: usize = 384;
/// Width of the shared latent space 𝒵.
pub const LATENT_DIM: usize = 256;
const DROPOUT: f32 = 0.2;
pub(crate) const BN_EPS: f64 = 1e-5;

const BN_MOMENTUM: f32 = 0.1;

/// Running statistics of one BatchNorm layer and the batch statistics a
/// training forward pass proposed.
#[derive(Debug)]
struct BnStats {
    mean: Vec<f32>,
    var: Vec<f32>,
    pending: Option<(Vec<f32>, Vec<f32>)>,
}

/// The encoder φ.
pub struct Phi {
    /// Trainable parameters, by name (`l1.weight`, …, `bn2.bias`).
    params: Vec<(String, Var)>,
    bn: [Mutex<BnStats>; 2],
    rng: Mutex<StdRng>,
    device: Device,
}

impl std::fmt::Debug for Phi {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.params.iter().map(|(n, _)| n.as_str()).collect();
        f.debug_struct("Phi")
            .field("params", &names)
            .finish_non_exhaustive()
    }
}

fn uniform(rng: &mut StdRng, n: usize, bound: f32) -> Vec<f32> {
    (0..n).map(|_| rng.random_range(-bound..bound)).collect()
}

impl Phi {
    /// A freshly initialised encoder; the same seed gives the same encoder.
    pub fn new(seed: u64) -> Result<Self> {
        let device = Device::Cpu;
        let mut rng = StdRng::seed_from_u64(seed);
        let mut params = Vec::new();
        for (name, fan_in, fan_out) in [
            ("l1", INPUT_DIM, HIDDEN_1),
            ("l2", HIDDEN_1, HIDDEN_2),
            ("l3", HIDDEN_2, LATENT_DIM),
        ] {
            let bound = 1.0 / (fan_in as f32).sqrt();
            let w = Tensor::from_vec(
                uniform(&mut rng, fan_in * fan_out, bound),
                (fan_out, fan_in),
                &device,
            )?;
            let b = Tensor::from_vec(uniform(&mut rng, fan_out, bound), fan_out, &device)?;
            params.push((format!("{name}.weight"), Var::from_tensor(&w)?));
            params.push((format!("{name}.bias"), Var::from_tensor(&b)?));
        }
        for (name, n) in [("bn1", HIDDEN_1), ("bn2", HIDDEN_2)] {
            let gamma = Var::from_tensor(&Tensor::ones(n, DType::F32, &device)?)?;
            let beta = Var::from_tensor(&Tensor::zeros(n, DType::F32, &device)?)?;
            params.push((format!("{name}.weight"), gamma));
            params.push((format!("{name}.bias"), beta));
        }
        let stats = |n: usize| {
            Mutex::new(BnStats {
                mean: vec![0.0; n],
                var: vec![1.0; n],
                pending: None,
            })
        };
        Ok(Self {
            params,
            bn: [stats(HIDDEN_1), stats(HIDDEN_2)],
            rng: Mutex::new(rng),
            device,
        })
    }

    /// The trainable parameters by name (BatchNorm's running statistics are not among them).
    pub fn params(&self) -> &[(String, Var)] {
        &self.params
    }

    fn param(&self, name: &str) -> Result<&Tensor> {
        self.params
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_tensor())
            .ok_or_else(|| Error::Invalid(format!("φ has no parameter {name}")))
    }

    fn linear(&self, name: &str) -> Result<Linear> {
        Ok(Linear::new(
            self.param(&format!("{name}.weight"))?.clone(),
            Some(self.param(&format!("{name}.bias"))?.clone()),
        ))
    }

    /// The running (mean, variance) of both BatchNorm layers.
    pub fn batch_norm_stats(&self) -> [(Vec<f32>, Vec<f32>); 2] {
        self.bn.each_ref().map(|m| {
            let s = m.lock().unwrap_or_else(|p| p.into_inner());
            (s.mean.clone(), s.var.clone())
        })
    }

    /// Replaces the running statistics (checkpoint restore); lengths must match.
    pub fn set_batch_norm_stats(&self, stats: [(Vec<f32>, Vec<f32>); 2]) -> Result<()> {
        for (m, (mean, var)) in self.bn.iter().zip(stats) {
            let mut s = m.lock().unwrap_or_else(|p| p.into_inner());
            if mean.len() != s.mean.len() || var.len() != s.var.len() {
                return Err(Error::Invalid(
                    "BatchNorm statistics of the wrong size".into(),
                ));
            }
            s.mean = mean;
            s.var = var;
            s.pending = None;
        }
        Ok(())
    }

    /// Folds the batch statistics of the last training forward pass into the running ones.
    pub fn commit_batch_stats(&self) {
        for m in &self.bn {
            let mut s = m.lock().unwrap_or_else(|p| p.into_inner());
            if let Some((mean, var)) = s.pending.take() {
                for i in 0..s.mean.len() {
                    s.mean[i] = (1.0 - BN_MOMENTUM) * s.mean[i] + BN_MOMENTUM * mean[i];
                    s.var[i] = (1.0 - BN_MOMENTUM) * s.var[i] + BN_MOMENTUM * var[i];
                }
            }
        }
    }

    /// Drops the batch statistics of the last training forward pass.
    pub fn discard_batch_stats(&self) {
        for m in &self.bn {
            m.lock().unwrap_or_else(|p| p.into_inner()).pending = None;
        }
    }

    /// BatchNorm layer `layer` (0 or 1) over `x` `(rows, n)`.
    fn batch_norm(&self, layer: usize, x: &Tensor, train: bool) -> Result<Tensor> {
        let name = ["bn1", "bn2"][layer];
        let (gamma, beta) = (
            self.param(&format!("{name}.weight"))?,
            self.param(&format!("{name}.bias"))?,
        );
        let (rows, n) = x.dims2()?;
        let normalised = if train {
            let mean = x.mean_keepdim(0)?;
            let centred = x.broadcast_sub(&mean)?;
            let var = centred.sqr()?.mean_keepdim(0)?;
            let out = centred.broadcast_div(&(var.clone() + BN_EPS)?.sqrt()?)?;
            // Running variance is unbiased, as in PyTorch.
            let mean_v = mean.flatten_all()?.to_vec1::<f32>()?;
            let var_v = var.flatten_all()?.to_vec1::<f32>()?;
            self.propose_batch_stats(layer, mean_v, &var_v, rows);
            out
        } else {
            let (mean, var) = {
                let s = self.bn[layer].lock().unwrap_or_else(|p| p.into_inner());
                (s.mean.clone(), s.var.clone())
            };
            let mean = Tensor::from_vec(mean, (1, n), &self.device)?;
            let std: Vec<f32> = var.iter().map(|v| (v + BN_EPS as f32).sqrt()).collect();
            let std = Tensor::from_vec(std, (1, n), &self.device)?;
            x.broadcast_sub(&mean)?.broadcast_div(&std)?
        };
        Ok(normalised.broadcast_mul(gamma)?.broadcast_add(beta)?)
    }

    /// Fills `mask` with the next dropout mask (0 or 1/(1 − p) per entry) from the seeded RNG.
    pub(crate) fn fill_dropout_mask(&self, mask: &mut [f32]) {
        let keep = 1.0 - DROPOUT;
        let mut rng = self.rng.lock().unwrap_or_else(|p| p.into_inner());
        for m in mask {
            *m = if rng.random::<f32>() < keep {
                1.0 / keep
            } else {
                0.0
            };
        }
    }

    fn dropout(&self, x: &Tensor) -> Result<Tensor> {
        let mut mask = vec![0.0; x.elem_count()];
        self.fill_dropout_mask(&mut mask);
        Ok(x.mul(&Tensor::from_vec(mask, x.shape(), &self.device)?)?)
    }

    /// Records the batch statistics (mean, biased variance over `rows`) a
    /// training pass computed for BatchNorm `layer`, to be committed or
    /// discarded with the step; the running variance gets the unbiased one.
    pub(crate) fn propose_batch_stats(
        &self,
        layer: usize,
        mean: Vec<f32>,
        biased_var: &[f32],
        rows: usize,
    ) {
        let unbias = rows as f32 / (rows as f32 - 1.0).max(1.0);
        let var = biased_var.iter().map(|v| v * unbias).collect();
        self.bn[layer]
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .pending = Some((mean, var));
    }

    /// φ over a batch `(rows, 768)` → `(rows, 256)`. In training mode
    /// BatchNorm uses (and updates) batch statistics and dropout is on; a
    /// batch of one is refused there.
    pub fn forward_t(&self, x: &Tensor, train: bool) -> Result<Tensor> {
        let (rows, cols) = x.dims2()?;
        if cols != INPUT_DIM {
            return Err(Error::Invalid(format!(
                "φ takes {INPUT_DIM}-d inputs, got {cols}"
            )));
        }
        if train && rows < 2 {
            return Err(Error::Invalid(
                "φ cannot train on a batch of one (BatchNorm needs batch statistics)".into(),
            ));
        }
        let h = self.linear("l1")?.forward(x)?.relu()?;
        let h = self.batch_norm(0, &h, train)?;
        let h = if train { self.dropout(&h)? } else { h };
        let h = self.linear("l2")?.forward(&h)?.relu()?;
        let h = self.batch_norm(1, &h, train)?;
        Ok(self.linear("l3")?.forward(&h)?.tanh()?)
    }

    /// φ(h) for one pooled utterance embedding, in inference mode.
    pub fn encode(&self, h: &[f32]) -> Result<Vec<f32>> {
        if h.len() != INPUT_DIM {
            return Err(Error::Invalid(format!(
                "φ takes {INPUT_DIM}-d inputs, got {}",
                h.len()
            )));
        }
        if h.iter().any(|v| !v.is_finite()) {
            return Err(Error::Invalid("φ input holds NaN or infinity".into()));
        }
        let x = Tensor::from_slice(h, (1, INPUT_DIM), &self.device)?;
        Ok(self.forward_t(&x, false)?.flatten_all()?.to_vec1::<f32>()?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(seed: u64) -> Vec<f32> {
        let mut rng = StdRng::seed_from_u64(seed);
        (0..INPUT_DIM)
            .map(|_| rng.random_range(-0.1f32..0.1))
            .collect()
    }

    #[test]
    fn same_seed_same_encoder_exactly_and_outputs_are_bounded() {
        let (a, b, c) = (
            Phi::new(7).unwrap(),
            Phi::new(7).unwrap(),
            Phi::new(8).unwrap(),
        );
        let x = input(1);
        let (za, zb, zc) = (
            a.encode(&x).unwrap(),
            b.encode(&x).unwrap(),
            c.encode(&x).unwrap(),
        );
        assert_eq!(za.len(), LATENT_DIM);
        assert_eq!(za, zb);
        assert_ne!(za, zc);
        assert!(za.iter().all(|v| v.abs() < 1.0));
        assert_eq!(a.params().len(), 10);
    }

    #[test]
    fn training_mode_uses_batch_statistics_and_refuses_a_batch_of_one() {
        let phi = Phi::new(3).unwrap();
        let one = Tensor::from_vec(input(2), (1, INPUT_DIM), &Device::Cpu).unwrap();
        assert!(phi.forward_t(&one, true).is_err());
        let rows: Vec<f32> = (0..4).flat_map(input).collect();
        let batch = Tensor::from_vec(rows, (4, INPUT_DIM), &Device::Cpu).unwrap();
        let before = phi.batch_norm_stats()[0].0.clone();
        phi.forward_t(&batch, false).unwrap();
        assert_eq!(phi.batch_norm_stats()[0].0, before);
        let out = phi.forward_t(&batch, true).unwrap();
        assert_eq!(out.dims(), &[4, LATENT_DIM]);
        // Proposed, not yet applied; a discarded step leaves the statistics alone.
        assert_eq!(phi.batch_norm_stats()[0].0, before);
        phi.discard_batch_stats();
        phi.commit_batch_stats();
        assert_eq!(phi.batch_norm_stats()[0].0, before);
        phi.forward_t(&batch, true).unwrap();
        phi.commit_batch_stats();
        let [(mean, var), _] = phi.batch_norm_stats();
        assert_ne!(mean, before);
        assert!(mean.iter().chain(&var).all(|v| v.is_finite()));
    }

    #[test]
    fn wrong_inputs_are_typed_errors() {
        let phi = Phi::new(1).unwrap();
        assert!(phi.encode(&[0.0; 10]).is_err());
        let mut x = input(0);
        x[5] = f32::NAN;
        assert!(phi.encode(&x).is_err());
    }
}
