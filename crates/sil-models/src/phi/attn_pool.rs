//! AttnPool over the dialogue history {u_j} (paper §III-B), whose form the
//! paper leaves open. Here: the current utterance u_t is the query; each
//! earlier utterance gets the weight α_j = softmax_j(cos(u_t, u_j) / τ); the
//! encoder input is h_t = normalise(u_t + γ · Σ_j α_j u_j).
//!
//! Why: the robot must act on what was said *now*, so u_t stays the
//! dominant term (residual form, γ = 0.5 < 1); the history adds the context
//! that a deictic "go there" or "do it again" needs, weighted towards the
//! turns that resemble the current one (cosine, since the sentence embeddings
//! are unit vectors; τ = 0.1 sharpens the softmax, which would be nearly
//! uniform over cosines in [−1, 1]). No parameters: φ is what learns.

use crate::{Error, Result};

/// Settings of the pooling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttnPoolConfig {
    /// τ, softmax temperature over cosines (default 0.1).
    pub temperature: f32,
    /// γ, weight of the pooled history against the current utterance (default 0.5).
    pub history_weight: f32,
}

impl Default for AttnPoolConfig {
    fn default() -> Self {
        Self {
            temperature: 0.1,
            history_weight: 0.5,
        }
    }
}

/// Checks `v` (dimension, finite, non-zero) and returns its norm.
fn check(v: &[f32], dim: usize, what: &str) -> Result<f32> {
    sil_core::vector::check_direction(v, dim)
        .map_err(|e| Error::Invalid(format!("{what}: {e}")))?;
    Ok(sil_core::vector::norm(v))
}

/// h_t for the current utterance embedding `u` and the earlier ones `history`
/// (oldest first, any number); a unit vector of `u`'s dimension.
pub fn attn_pool(u: &[f32], history: &[&[f32]], cfg: &AttnPoolConfig) -> Result<Vec<f32>> {
    let dim = u.len();
    let nu = check(u, dim, "the utterance embedding")?;
    let mut norms = Vec::with_capacity(history.len());
    for (j, h) in history.iter().enumerate() {
        norms.push(check(h, dim, &format!("history item {j}"))?);
    }
    let mut out: Vec<f32> = u.iter().map(|x| x / nu).collect();
    if !history.is_empty() {
        let tau = if cfg.temperature > 0.0 {
            cfg.temperature
        } else {
            1.0
        };
        let logits: Vec<f32> = history
            .iter()
            .zip(&norms)
            .map(|(h, n)| sil_core::vector::dot(u, h) / (nu * n) / tau)
            .collect();
        let weights = sil_core::vector::softmax(&logits);
        for ((h, n), w) in history.iter().zip(&norms).zip(&weights) {
            let a = cfg.history_weight * w / n;
            for (o, x) in out.iter_mut().zip(h.iter()) {
                *o += a * x;
            }
        }
    }
    let n = sil_core::vector::norm(&out);
    if n == 0.0 || !n.is_finite() {
        return Err(Error::Invalid("pooled embedding vanished".into()));
    }
    out.iter_mut().for_each(|x| *x /= n);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_history_gives_the_normalised_utterance() {
        let h = attn_pool(&[3.0, 4.0], &[], &AttnPoolConfig::default()).unwrap();
        assert!((h[0] - 0.6).abs() < 1e-6 && (h[1] - 0.8).abs() < 1e-6);
    }

    #[test]
    fn similar_history_items_weigh_more_and_the_utterance_dominates() {
        let u = [1.0f32, 0.0, 0.0];
        let similar = [0.8f32, 0.6, 0.0];
        let other = [0.0f32, 0.0, 1.0];
        let h = attn_pool(&u, &[&other, &similar], &AttnPoolConfig::default()).unwrap();
        // Pulled towards `similar` (y), barely towards `other` (z).
        assert!(h[1] > 0.2 && h[2] < 0.01, "{h:?}");
        assert!(h[0] > h[1]);
        let n: f32 = h.iter().map(|x| x * x).sum();
        assert!((n - 1.0).abs() < 1e-5);
    }

    #[test]
    fn bad_vectors_are_errors() {
        let cfg = AttnPoolConfig::default();
        assert!(attn_pool(&[0.0, 0.0], &[], &cfg).is_err());
        assert!(attn_pool(&[1.0, 0.0], &[&[1.0, 0.0, 0.0]], &cfg).is_err());
        assert!(attn_pool(&[1.0, f32::NAN], &[], &cfg).is_err());
    }
}
