//! A linear layer tuned for the short inputs of a robot dialogue.
//!
//! `x · Wᵀ` with few rows (one short sentence is ~12 tokens) runs the gemm
//! microkernel on mostly padding and streams the weights badly; computing
//! `(W · xᵀ)ᵀ` instead, then one small transpose copy, measured 1.5–2× faster
//! for up to ~64 rows on this machine (`examples/mm.rs`-style timing of
//! 11×768×2304: 1.5 ms vs 0.77 ms). Larger inputs keep the usual orientation.

use candle_core::{Module, Result, Tensor};

/// Rows up to which the transposed product is used.
const SMALL_ROWS: usize = 64;

/// `y = x Wᵀ + b` for `x` of shape `(rows, in)`.
#[derive(Debug, Clone)]
pub struct Linear {
    weight: Tensor,
    bias: Option<Tensor>,
}

impl Linear {
    /// A layer from a weight `(out, in)` and an optional bias `(out,)`.
    pub fn new(weight: Tensor, bias: Option<Tensor>) -> Self {
        Self { weight, bias }
    }
}

impl Module for Linear {
    fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let (rows, _) = x.dims2()?;
        let y = if rows <= SMALL_ROWS {
            self.weight.matmul(&x.t()?)?.t()?.contiguous()?
        } else {
            x.matmul(&self.weight.t()?)?
        };
        match &self.bias {
            Some(b) => y.broadcast_add(b),
            None => Ok(y),
        }
    }
}

/// Loads `weight` `(out, in)` and `bias` from `vb`.
pub fn linear(in_dim: usize, out_dim: usize, vb: candle_nn::VarBuilder) -> Result<Linear> {
    let weight = vb.get((out_dim, in_dim), "weight")?;
    let bias = vb.get(out_dim, "bias")?;
    Ok(Linear::new(weight, Some(bias)))
}
