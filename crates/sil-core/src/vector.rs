//! Checked operations on latent vectors (plain `f32` slices).

use crate::{Error, Result};

/// Checks that `v` has dimension `dim` and only finite values.
pub fn check(v: &[f32], dim: usize) -> Result<()> {
    if v.len() != dim {
        return Err(Error::DimensionMismatch {
            expected: dim,
            got: v.len(),
        });
    }
    if let Some(index) = v.iter().position(|x| !x.is_finite()) {
        return Err(Error::NonFinite { index });
    }
    Ok(())
}

/// Checks like [`check`] and also refuses the zero vector.
pub fn check_direction(v: &[f32], dim: usize) -> Result<()> {
    check(v, dim)?;
    if norm(v) == 0.0 {
        return Err(Error::ZeroVector);
    }
    Ok(())
}

pub use crate::embedding::dot;

/// Euclidean norm.
pub fn norm(a: &[f32]) -> f32 {
    dot(a, a).sqrt()
}

/// `v / ‖v‖`; an error for the zero vector.
pub fn normalized(v: &[f32]) -> Result<Vec<f32>> {
    let n = norm(v);
    if n.is_nan() || n <= 0.0 || !n.is_finite() {
        return Err(Error::ZeroVector);
    }
    Ok(v.iter().map(|x| x / n).collect())
}

/// Cosine similarity, clamped to [-1, 1]; errors for zero vectors or mismatched lengths.
pub fn cosine(a: &[f32], b: &[f32]) -> Result<f32> {
    crate::embedding::cosine(a, b)
}

/// softmax(logits): non-negative weights summing to 1 (max-shifted for stability).
pub fn softmax(logits: &[f32]) -> Vec<f32> {
    let max = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let exp: Vec<f32> = logits.iter().map(|l| (l - max).exp()).collect();
    let total: f32 = exp.iter().sum();
    exp.into_iter().map(|e| e / total).collect()
}
