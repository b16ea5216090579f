//! Sentence embeddings and the [`Embedder`] seam.

use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// A dense sentence embedding: finite `f32` components.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Embedding(Vec<f32>);

impl Embedding {
    /// Wraps `values`, refusing NaN and infinities.
    pub fn new(values: Vec<f32>) -> Result<Self> {
        if let Some(index) = values.iter().position(|v| !v.is_finite()) {
            return Err(Error::NonFinite { index });
        }
        Ok(Self(values))
    }

    /// The number of components.
    pub fn dim(&self) -> usize {
        self.0.len()
    }

    /// The components.
    pub fn as_slice(&self) -> &[f32] {
        &self.0
    }

    /// Consumes the embedding, giving back its components.
    pub fn into_vec(self) -> Vec<f32> {
        self.0
    }

    /// The Euclidean norm.
    pub fn norm(&self) -> f32 {
        norm(&self.0)
    }

    /// Cosine similarity in `[-1, 1]`; an error for mismatched dimensions or a zero vector.
    pub fn cosine(&self, other: &Embedding) -> Result<f32> {
        cosine(&self.0, &other.0)
    }
}

/// The dot product of two slices (over the shorter length).
///
/// Eight independent partial sums let the compiler vectorise the loop (a
/// single running sum cannot be reordered under IEEE rules).
pub fn dot(a: &[f32], b: &[f32]) -> f32 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f32; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for i in 0..8 {
            acc[i] += x[i] * y[i];
        }
    }
    let tail: f32 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    acc.iter().sum::<f32>() + tail
}

fn norm(a: &[f32]) -> f32 {
    dot(a, a).sqrt()
}

/// Cosine similarity of two slices, clamped to `[-1, 1]`.
pub(crate) fn cosine(a: &[f32], b: &[f32]) -> Result<f32> {
    if a.len() != b.len() {
        return Err(Error::DimensionMismatch {
            expected: a.len(),
            got: b.len(),
        });
    }
    let (na, nb) = (norm(a), norm(b));
    if na == 0.0 || nb == 0.0 {
        return Err(Error::ZeroVector);
    }
    Ok((dot(a, b) / (na * nb)).clamp(-1.0, 1.0))
}

/// Turns sentences into fixed-size embeddings (DESIGN.md §4).
///
/// Implementations: `sil_models::Mpnet` (all-mpnet-base-v2, 768-d),
/// `sil_models::Bert` (all-MiniLM-L6-v2, 384-d), and, for unit tests of other
/// crates, `HashEmbedder` behind the `test-utils` feature.
pub trait Embedder: Send + Sync {
    /// Embeds every text, in order; one embedding per input.
    fn embed(&self, texts: &[&str]) -> Result<Vec<Embedding>>;

    /// The dimension of every embedding this embedder returns.
    fn dim(&self) -> usize;

    /// Embeds a single text.
    fn embed_one(&self, text: &str) -> Result<Embedding> {
        let mut out = self.embed(&[text])?;
        out.pop().ok_or_else(|| Error::Embedder {
            model: "unknown".into(),
            source: "embedder returned no embedding".into(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosine_of_orthogonal_parallel_and_opposite() {
        let a = Embedding::new(vec![3.0, 0.0]).unwrap();
        let b = Embedding::new(vec![0.0, 5.0]).unwrap();
        let c = Embedding::new(vec![-1.0, 0.0]).unwrap();
        assert_eq!(a.cosine(&b).unwrap(), 0.0);
        assert_eq!(a.cosine(&a).unwrap(), 1.0);
        assert_eq!(a.cosine(&c).unwrap(), -1.0);
    }

    #[test]
    fn non_finite_values_are_refused() {
        assert!(matches!(
            Embedding::new(vec![0.0, f32::NAN]),
            Err(Error::NonFinite { index: 1 })
        ));
        assert!(Embedding::new(vec![f32::INFINITY]).is_err());
    }

    #[test]
    fn mismatched_and_zero_vectors_are_errors() {
        let a = Embedding::new(vec![1.0, 0.0]).unwrap();
        let b = Embedding::new(vec![1.0, 0.0, 0.0]).unwrap();
        let z = Embedding::new(vec![0.0, 0.0]).unwrap();
        assert!(matches!(
            a.cosine(&b),
            Err(Error::DimensionMismatch {
                expected: 2,
                got: 3
            })
        ));
        assert!(matches!(a.cosine(&z), Err(Error::ZeroVector)));
    }
}
