//! φ: 768 → 512 (ReLU, BatchNorm, Dropout 0.2) → 384 (ReLU, BatchNorm) → 256 (Tanh),
//! as the paper's Appendix table gives it, on candle.
//!
//! Initialisation is seeded and follows PyTorch's `nn.Linear` (weights and
//! biases uniform in ±1/√fan_in); BatchNorm starts at γ = 1, β = 0, running
//! mean 0 and variance 1. Dropout draws its masks from the same seeded RNG,
//! so training is reproducible. Training mode refuses a batch of one:
//! candle's BatchNorm would silently turn its running variance into NaN.

use crate::{Error, Result};
use candle_core::{DType, Device, Module, ModuleT, Tensor, Var};
use candle_nn::{BatchNorm, Linear};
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
const BN_EPS: f64 = 1e-5;

/// The encoder φ.
pub struct Phi {
    /// Trainable parameters, by name (`l1.weight`, …, `bn2.bias`).
    params: Vec<(String, Var)>,
    bn1: BatchNorm,
    bn2: BatchNorm,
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
        let mut batch_norm = |name: &str, n: usize| -> Result<BatchNorm> {
            let gamma = Var::from_tensor(&Tensor::ones(n, DType::F32, &device)?)?;
            let beta = Var::from_tensor(&Tensor::zeros(n, DType::F32, &device)?)?;
            let bn = BatchNorm::new(
                n,
                Tensor::zeros(n, DType::F32, &device)?,
                Tensor::ones(n, DType::F32, &device)?,
                gamma.as_tensor().clone(),
                beta.as_tensor().clone(),
                BN_EPS,
            )?;
            params.push((format!("{name}.weight"), gamma));
            params.push((format!("{name}.bias"), beta));
            Ok(bn)
        };
        let bn1 = batch_norm("bn1", HIDDEN_1)?;
        let bn2 = batch_norm("bn2", HIDDEN_2)?;
        Ok(Self {
            params,
            bn1,
            bn2,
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
    pub fn batch_norm_stats(&self) -> [(&Tensor, &Tensor); 2] {
        [
            (self.bn1.running_mean(), self.bn1.running_var()),
            (self.bn2.running_mean(), self.bn2.running_var()),
        ]
    }

    fn dropout(&self, x: &Tensor) -> Result<Tensor> {
        let n = x.elem_count();
        let keep = 1.0 - DROPOUT;
        let mask: Vec<f32> = {
            let mut rng = self.rng.lock().unwrap_or_else(|p| p.into_inner());
            (0..n)
                .map(|_| {
                    if rng.random::<f32>() < keep {
                        1.0 / keep
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        Ok(x.mul(&Tensor::from_vec(mask, x.shape(), &self.device)?)?)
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
        let h = self.bn1.forward_t(&h, train)?;
        let h = if train { self.dropout(&h)? } else { h };
        let h = self.linear("l2")?.forward(&h)?.relu()?;
        let h = self.bn2.forward_t(&h, train)?;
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
        let before = phi.batch_norm_stats()[0].0.to_vec1::<f32>().unwrap();
        phi.forward_t(&batch, false).unwrap();
        assert_eq!(
            phi.batch_norm_stats()[0].0.to_vec1::<f32>().unwrap(),
            before
        );
        let out = phi.forward_t(&batch, true).unwrap();
        assert_eq!(out.dims(), &[4, LATENT_DIM]);
        let after = phi.batch_norm_stats()[0].0.to_vec1::<f32>().unwrap();
        assert_ne!(after, before);
        assert!(after.iter().all(|v| v.is_finite()));
        assert!(phi.batch_norm_stats()[0]
            .1
            .to_vec1::<f32>()
            .unwrap()
            .iter()
            .all(|v| v.is_finite()));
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
