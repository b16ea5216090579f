//! A linear layer tuned for the short inputs of a robot dialogue, in f32,
//! int8 or (on CPUs with AMX) bf16.
//!
//! f32: the weight is packed once into panels of 16 outputs and multiplied
//! by this crate's FMA kernel ([`crate::packed`]); on a CPU without AVX2 and
//! FMA, or for a weight whose outputs are not a multiple of 16, it keeps
//! candle's product, as `(W · xᵀ)ᵀ` for up to 64
//! rows (the gemm microkernel otherwise runs on mostly padding; 1.5–2×
//! faster for 11×768×2304 when it was measured).
//!
//! bf16: the weight is packed once into AMX tiles ([`crate::amx`]).
//!
//! int8: the weight is quantised once into int8 codes with group scales
//! ([`crate::packed`]), the inputs per row to int16.
//!
//! `auto` is bf16 with AMX, int8 with VNNI (AVX-512 or AVX), f32 elsewhere.
//!
//! The encoders call [`Linear::forward_rows`] on plain row-major values;
//! [`Module::forward`] wraps it for tensors.

use crate::amx::{self, PackedWeight};
use crate::packed::{self, Epilogue, Kernel, PanelWeight, QuantWeight};
use crate::{Error, Result};
use candle_core::{Module, Tensor};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Rows up to which the transposed product is used.
const SMALL_ROWS: usize = 64;

/// Environment variable holding the default [`Precision`] (`auto`, `f32`, `bf16`, `int8`).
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
    /// bf16 where the CPU has AMX; int8 where it has AVX-512 VNNI or
    /// AVX-VNNI (and `SIL_KERNEL` does not cap it): `vpdpwssd` sums twice
    /// the products of an f32 FMA a cycle and the weight is a quarter of the
    /// bytes, so the agent's turn is faster (AMD Zen 5, AVX-512: p50 14 vs 19
    /// ms, p99 65 vs 83 ms; AVX-VNNI: 19 vs 25 ms, 93 vs 129 ms) within
    /// int8's accuracy bound; f32 elsewhere: with AVX2 alone
    /// `vpmaddwd` + `vpaddd` sum no more products a cycle than f32 FMA, and
    /// the turn was slower in int8 at p99 on the AVX2 CPU measured (AMD EPYC
    /// without VNNI; `bench/results/embed-profile.md`).
    #[default]
    Auto,
    /// f32 throughout: embeddings match sentence-transformers (cosine ≥ 0.9999).
    F32,
    /// bf16 inputs and weights with f32 accumulation on AMX tiles; an error
    /// where the CPU or the kernel does not offer AMX.
    Bf16,
    /// int8 weights (a scale per output column and group of 32 inputs),
    /// int16 inputs (a scale per token), exact i32 sums: a quarter of the
    /// weight bytes, on any CPU (fast with AVX2).
    Int8,
}

impl Precision {
    /// `F32`, `Bf16` or `Int8`: what `Auto` means on this machine, or an
    /// error for `Bf16` without AMX.
    pub fn resolve(self) -> Result<Precision> {
        match self {
            Precision::Auto if amx::available() => Ok(Precision::Bf16),
            Precision::Auto if packed::kernel() >= Kernel::Avx2Vnni => Ok(Precision::Int8),
            Precision::Auto | Precision::F32 => Ok(Precision::F32),
            Precision::Int8 => Ok(Precision::Int8),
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
            Precision::Int8 => "int8",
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
            "int8" => Ok(Precision::Int8),
            other => Err(Error::Invalid(format!(
                "unknown precision `{other}` (expected auto, f32, bf16 or int8)"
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
    Panel {
        weight: std::sync::Arc<PanelWeight>,
        bias: Option<Vec<f32>>,
    },
    Int8 {
        weight: std::sync::Arc<QuantWeight>,
        bias: Option<Vec<f32>>,
    },
}

/// `y = x Wᵀ + b` for `x` of shape `(rows, in)`.
#[derive(Debug, Clone)]
pub struct Linear {
    weights: Weights,
}

impl Linear {
    /// A layer in `precision`, its weight packed for this module's kernels
    /// (f32: panels of 16 outputs); shapes a kernel cannot take keep candle's
    /// product in f32 (outputs not a multiple of 16; bf16: inputs not of 32;
    /// int8: inputs not of 32).
    pub fn with_precision(
        weight: Tensor,
        bias: Option<Tensor>,
        precision: Precision,
    ) -> Result<Self> {
        let (out, inp) = weight.dims2()?;
        let values = weight.flatten_all()?.to_vec1::<f32>()?;
        let bias_values = bias.as_ref().map(|b| b.to_vec1::<f32>()).transpose()?;
        let weights = match precision.resolve()? {
            Precision::Int8 => QuantWeight::quantize(&values, out, inp).map(|q| Weights::Int8 {
                weight: std::sync::Arc::new(q),
                bias: bias_values,
            }),
            Precision::Bf16 => PackedWeight::pack(&values, out, inp).map(|p| Weights::Bf16 {
                weight: std::sync::Arc::new(p),
                bias: bias_values,
            }),
            // Without AVX2 candle's product (SSE kernels) beats the portable one.
            _ if packed::kernel() == Kernel::Portable => None,
            _ => PanelWeight::pack(&values, out, inp).map(|p| Weights::Panel {
                weight: std::sync::Arc::new(p),
                bias: bias_values,
            }),
        };
        Ok(Self {
            weights: weights.unwrap_or(Weights::F32 { weight, bias }),
        })
    }
}

impl Linear {
    /// Output columns.
    pub fn out_dim(&self) -> usize {
        match &self.weights {
            Weights::F32 { weight, .. } => weight.dims()[0],
            Weights::Bf16 { weight, .. } => weight.out_dim(),
            Weights::Panel { weight, .. } => weight.out_dim(),
            Weights::Int8 { weight, .. } => weight.out_dim(),
        }
    }

    /// Input columns.
    pub fn in_dim(&self) -> usize {
        match &self.weights {
            Weights::F32 { weight, .. } => weight.dims()[1],
            Weights::Bf16 { weight, .. } => weight.in_dim(),
            Weights::Panel { weight, .. } => weight.in_dim(),
            Weights::Int8 { weight, .. } => weight.in_dim(),
        }
    }

    /// `x Wᵀ + b`, then exact GELU where `gelu` (fused into the product where
    /// the weight is packed by [`crate::packed`]), for `x` of `rows` rows of
    /// [`Self::in_dim`] values, row-major; `rows × out_dim` values back.
    pub fn forward_rows(&self, x: &[f32], rows: usize, gelu: bool) -> Result<Vec<f32>> {
        let inp = self.in_dim();
        if x.len() != rows * inp {
            return Err(Error::Invalid(format!(
                "linear layer takes rows of {inp} inputs, got {} values for {rows} rows",
                x.len()
            )));
        }
        let y = match &self.weights {
            Weights::Panel { weight, bias } => {
                return Ok(packed::matmul_f32(
                    x,
                    rows,
                    weight,
                    Epilogue {
                        bias: bias.as_deref(),
                        gelu,
                    },
                ))
            }
            Weights::Int8 { weight, bias } => {
                return Ok(packed::matmul(
                    x,
                    rows,
                    weight,
                    Epilogue {
                        bias: bias.as_deref(),
                        gelu,
                    },
                ))
            }
            Weights::Bf16 { weight, bias } => amx::matmul(x, rows, weight, bias.as_deref()),
            Weights::F32 { weight, bias } => {
                let x = Tensor::from_slice(x, (rows, inp), weight.device())?;
                let y = if rows <= SMALL_ROWS {
                    weight.matmul(&x.t()?)?.t()?.contiguous()?
                } else {
                    x.matmul(&weight.t()?)?
                };
                let y = match bias {
                    Some(b) => y.broadcast_add(b)?,
                    None => y,
                };
                y.flatten_all()?.to_vec1::<f32>()?
            }
        };
        Ok(if gelu {
            y.into_iter().map(packed::gelu).collect()
        } else {
            y
        })
    }
}

impl Module for Linear {
    fn forward(&self, x: &Tensor) -> candle_core::Result<Tensor> {
        let (rows, _) = x.dims2()?;
        let y = self
            .forward_rows(&x.flatten_all()?.to_vec1::<f32>()?, rows, false)
            .map_err(|e| candle_core::Error::Msg(e.to_string()))?;
        Tensor::from_vec(y, (rows, self.out_dim()), x.device())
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
    fn precision_parses_and_auto_follows_the_cpu() {
        assert_eq!("BF16".parse::<Precision>().unwrap(), Precision::Bf16);
        assert_eq!(" auto ".parse::<Precision>().unwrap(), Precision::Auto);
        assert!("fp8".parse::<Precision>().is_err());
        assert_eq!(Precision::F32.resolve().unwrap(), Precision::F32);
        let auto = Precision::Auto.resolve().unwrap();
        let expected = if amx::available() {
            Precision::Bf16
        } else if packed::kernel() >= Kernel::Avx2Vnni {
            Precision::Int8
        } else {
            Precision::F32
        };
        assert_eq!(auto, expected);
        assert_eq!(Precision::Int8.resolve().unwrap(), Precision::Int8);
        assert_eq!("int8".parse::<Precision>().unwrap(), Precision::Int8);
        assert_eq!(Precision::Bf16.resolve().is_ok(), amx::available());
    }

    /// Every precision computes the same product (within its rounding), with
    /// GELU fused where asked; a shape the kernels cannot take falls back to
    /// candle's f32 product.
    #[test]
    fn every_precision_agrees_with_the_plain_product() {
        let dev = Device::Cpu;
        let (out, inp, rows) = (64, 256, 5);
        let w: Vec<f32> = (0..out * inp)
            .map(|i| ((i % 17) as f32 - 8.0) / 64.0)
            .collect();
        let b: Vec<f32> = (0..out).map(|i| i as f32 / 10.0).collect();
        let x: Vec<f32> = (0..rows * inp)
            .map(|i| ((i % 13) as f32 - 6.0) / 6.0)
            .collect();
        let weight = Tensor::from_vec(w, (out, inp), &dev).unwrap();
        let bias = Tensor::from_vec(b, out, &dev).unwrap();
        let xt = Tensor::from_vec(x.clone(), (rows, inp), &dev).unwrap();
        let plain = |w: &Tensor, b: Option<&Tensor>| {
            let y = xt.matmul(&w.t().unwrap()).unwrap();
            let y = b.map_or(y.clone(), |b| y.broadcast_add(b).unwrap());
            y.flatten_all().unwrap().to_vec1::<f32>().unwrap()
        };
        let exact = plain(&weight, Some(&bias));
        let mut precisions = vec![(Precision::F32, 1e-5), (Precision::Int8, 0.02)];
        if amx::available() {
            precisions.push((Precision::Bf16, 0.02));
        }
        for (precision, tolerance) in precisions {
            let layer =
                Linear::with_precision(weight.clone(), Some(bias.clone()), precision).unwrap();
            let got = layer.forward_rows(&x, rows, false).unwrap();
            let gelu = layer.forward_rows(&x, rows, true).unwrap();
            for ((g, h), e) in got.iter().zip(&gelu).zip(&exact) {
                assert!(
                    (g - e).abs() <= tolerance * (1.0 + e.abs()),
                    "{precision}: {g} vs {e}"
                );
                assert!(
                    (h - packed::gelu(*g)).abs() <= 1e-6 * (1.0 + h.abs()),
                    "{precision}"
                );
            }
            assert!(layer.forward_rows(&x[1..], rows, false).is_err());
            let bad = Tensor::zeros((rows, inp + 1), candle_core::DType::F32, &dev).unwrap();
            assert!(layer.forward(&bad).is_err());
        }
        // 40 outputs: not a multiple of 16, so the layer keeps candle's product.
        let odd = weight.narrow(0, 0, 40).unwrap();
        let layer = Linear::with_precision(odd.clone(), None, Precision::Auto).unwrap();
        let got = layer.forward_rows(&x, rows, false).unwrap();
        for (g, e) in got.iter().zip(plain(&odd, None)) {
            assert!((g - e).abs() <= 1e-5 * (1.0 + e.abs()), "{g} vs {e}");
        }
    }
}
