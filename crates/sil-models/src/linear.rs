//! A linear layer tuned for the short inputs of a robot dialogue, in f32 or
//! (on CPUs with AMX) in bf16.
//!
//! f32: `x · Wᵀ` with few rows (one short sentence is ~12 tokens) runs the
//! gemm microkernel on mostly padding and streams the weights badly;
//! computing `(W · xᵀ)ᵀ` instead, then one small transpose copy, measured
//! 1.5–2× faster for up to ~64 rows on this machine (`examples/mm.rs`-style
//! timing of 11×768×2304: 1.5 ms vs 0.77 ms). Larger inputs keep the usual
//! orientation.
//!
//! bf16: the weight is packed once into AMX tiles ([`crate::amx`]).

use crate::amx::{self, PackedWeight};
use crate::{Error, Result};
use candle_core::{Module, Tensor};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Rows up to which the transposed product is used.
const SMALL_ROWS: usize = 64;

/// Environment variable holding the default [`Precision`] (`auto`, `f32`, `bf16`).
pub const SIL_PRECISION: &str = "SIL_PRECISION";

static CONFIGURED: OnceLock<Precision> = OnceLock::new();

/// Sets the precision that [`default_precision`] gives (and so the default
/// of [`crate::EmbedOptions`]); the first call fixes it. Returns the one in force.
pub fn configure_precision(precision: Precision) -> Precision {
    *CONFIGURED.get_or_init(|| precision)
}

/// The configured precision, else `SIL_PRECISION`, else [`Precision::Auto`]
/// (an unreadable `SIL_PRECISION` is reported and ignored).
pub fn default_precision() -> Precision {
    if let Some(p) = CONFIGURED.get() {
        return *p;
    }
    match std::env::var(SIL_PRECISION) {
        Ok(s) => s.parse().unwrap_or_else(|e| {
            tracing::warn!("{SIL_PRECISION}: {e}; using auto");
            Precision::Auto
        }),
        Err(_) => Precision::Auto,
    }
}

/// The arithmetic of the encoders' linear layers.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    /// bf16 where the CPU has AMX, f32 elsewhere.
    #[default]
    Auto,
    /// f32 throughout: embeddings match sentence-transformers (cosine ≥ 0.9999).
    F32,
    /// bf16 inputs and weights with f32 accumulation on AMX tiles; an error
    /// where the CPU or the kernel does not offer AMX.
    Bf16,
}

impl Precision {
    /// `F32` or `Bf16`: what `Auto` means on this machine, or an error for
    /// `Bf16` without AMX.
    pub fn resolve(self) -> Result<Precision> {
        match self {
            Precision::Auto if amx::available() => Ok(Precision::Bf16),
            Precision::Auto | Precision::F32 => Ok(Precision::F32),
            Precision::Bf16 if amx::available() => Ok(Precision::Bf16),
            Precision::Bf16 => Err(Error::Invalid(
                "bf16 precision needs AMX tiles: this CPU lacks AMX-BF16 or the \
                 operating system refused the tile state (use f32 or auto)"
                    .into(),
            )),
        }
    }
}

impl std::fmt::Display for Precision {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Precision::Auto => "auto",
            Precision::F32 => "f32",
            Precision::Bf16 => "bf16",
        })
    }
}

impl std::str::FromStr for Precision {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "auto" => Ok(Precision::Auto),
            "f32" => Ok(Precision::F32),
            "bf16" => Ok(Precision::Bf16),
            other => Err(Error::Invalid(format!(
                "unknown precision `{other}` (expected auto, f32 or bf16)"
            ))),
        }
    }
}

#[derive(Debug, Clone)]
enum Weights {
    F32 {
        weight: Tensor,
        bias: Option<Tensor>,
    },
    Bf16 {
        weight: std::sync::Arc<PackedWeight>,
        bias: Option<Vec<f32>>,
    },
}

/// `y = x Wᵀ + b` for `x` of shape `(rows, in)`.
#[derive(Debug, Clone)]
pub struct Linear {
    weights: Weights,
}

impl Linear {
    /// An f32 layer from a weight `(out, in)` and an optional bias `(out,)`.
    pub fn new(weight: Tensor, bias: Option<Tensor>) -> Self {
        Self {
            weights: Weights::F32 { weight, bias },
        }
    }

    /// A layer in `precision`; bf16 falls back to f32 for shapes the tiles
    /// cannot take (dimensions not multiples of 32).
    pub fn with_precision(
        weight: Tensor,
        bias: Option<Tensor>,
        precision: Precision,
    ) -> Result<Self> {
        if precision.resolve()? == Precision::F32 {
            return Ok(Self::new(weight, bias));
        }
        let (out, inp) = weight.dims2()?;
        let values = weight.flatten_all()?.to_vec1::<f32>()?;
        let Some(packed) = PackedWeight::pack(&values, out, inp) else {
            return Ok(Self::new(weight, bias));
        };
        let bias = bias.map(|b| b.to_vec1::<f32>()).transpose()?;
        Ok(Self {
            weights: Weights::Bf16 {
                weight: std::sync::Arc::new(packed),
                bias,
            },
        })
    }
}

impl Module for Linear {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let (rows, cols) = x.dims2()?;
        match &self.weights {
            Weights::F32 { weight, bias } => {
                let y = if rows <= SMALL_ROWS {
                    weight.matmul(&x.t()?)?.t()?.contiguous()?
                } else {
                    x.matmul(&weight.t()?)?
                };
                match bias {
                    Some(b) => y.broadcast_add(b),
                    None => Ok(y),
                }
            }
            Weights::Bf16 { weight, bias } => {
                if cols != weight.in_dim() {
                    return Err(candle_core::Error::Msg(format!(
                        "linear layer takes {} inputs, got {cols}",
                        weight.in_dim()
                    )));
                }
                let values = x.flatten_all()?.to_vec1::<f32>()?;
                let y = amx::matmul(&values, rows, weight, bias.as_deref());
                Tensor::from_vec(y, (rows, weight.out_dim()), x.device())
            }
        }
    }
}

/// Loads `weight` `(out, in)` and `bias` from `vb`, in `precision`.
pub fn linear(
    in_dim: usize,
    out_dim: usize,
    vb: candle_nn::VarBuilder,
    precision: Precision,
) -> Result<Linear> {
    let weight = vb.get((out_dim, in_dim), "weight")?;
    let bias = vb.get(out_dim, "bias")?;
    Linear::with_precision(weight, Some(bias), precision)
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::Device;

    #[test]
    fn precision_parses_and_bf16_needs_amx() {
        assert_eq!("BF16".parse::<Precision>().unwrap(), Precision::Bf16);
        assert_eq!(" auto ".parse::<Precision>().unwrap(), Precision::Auto);
        assert!("fp8".parse::<Precision>().is_err());
        assert_eq!(Precision::F32.resolve().unwrap(), Precision::F32);
        let auto = Precision::Auto.resolve().unwrap();
        assert_eq!(auto == Precision::Bf16, amx::available());
        assert_eq!(Precision::Bf16.resolve().is_ok(), amx::available());
    }

    /// Both precisions compute the same product (within bf16 rounding), and
    /// shapes the tiles cannot take fall back to f32 exactly.
    #[test]
    fn bf16_layer_agrees_with_f32_layer() {
        let dev = Device::Cpu;
        let (out, inp, rows) = (64, 96, 5);
        let w: Vec<f32> = (0..out * inp)
            .map(|i| ((i % 17) as f32 - 8.0) / 8.0)
            .collect();
        let b: Vec<f32> = (0..out).map(|i| i as f32 / 10.0).collect();
        let x: Vec<f32> = (0..rows * inp)
            .map(|i| ((i % 13) as f32 - 6.0) / 6.0)
            .collect();
        let weight = Tensor::from_vec(w, (out, inp), &dev).unwrap();
        let bias = Tensor::from_vec(b, out, &dev).unwrap();
        let x = Tensor::from_vec(x, (rows, inp), &dev).unwrap();
        let exact = Linear::new(weight.clone(), Some(bias.clone()))
            .forward(&x)
            .unwrap()
            .to_vec2::<f32>()
            .unwrap();
        let auto =
            Linear::with_precision(weight.clone(), Some(bias.clone()), Precision::Auto).unwrap();
        let got = auto.forward(&x).unwrap().to_vec2::<f32>().unwrap();
        for (g, e) in got.iter().flatten().zip(exact.iter().flatten()) {
            assert!((g - e).abs() <= 0.02 * (1.0 + e.abs()), "{g} vs {e}");
        }
        let bad = Tensor::zeros((rows, inp + 1), candle_core::DType::F32, &dev).unwrap();
        assert!(auto.forward(&bad).is_err());
        // 40 outputs: not a multiple of 32, so the layer stays f32.
        let odd = weight.narrow(0, 0, 40).unwrap();
        let layer = Linear::with_precision(odd.clone(), None, Precision::Auto).unwrap();
        let want = Linear::new(odd, None).forward(&x).unwrap();
        let diff = (layer.forward(&x).unwrap() - want).unwrap().abs().unwrap();
        assert_eq!(diff.max_all().unwrap().to_scalar::<f32>().unwrap(), 0.0);
    }
}
