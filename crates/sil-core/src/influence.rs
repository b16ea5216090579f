//! Cross-agent influence (Eq. lin-trans): δ = tanh(W z).
//!
//! The paper says W_HA and W_AH are "updated online based on accumulated
//! interaction gradients" without naming the loss. Here each matrix learns to
//! predict where the *other* side's influence should take a belief:
//!
//! - W_HA (human → agent): L_A = ½ · s_t · ‖tanh(W_HA z^H_t) − z^A_{t+1}‖².
//!   After a successful interaction the agent's new belief is the
//!   interpretation that worked, so δ^A learns to map the human's belief to
//!   the agent belief that succeeds for it; failures (s_t ≈ 0) teach nothing.
//! - W_AH (agent → human): L_H = ½ · (2 − s_t)/2 · ‖tanh(W_AH z^A_t) − z^H_{t+1}‖².
//!   δ^H learns how the human's belief moves in response to the agent's,
//!   weighted like the human's adaptation in (Eq. belief-change): most after failures.
//!
//! Gradient: ∂L/∂W = w · ((δ − target) ⊙ (1 − δ²)) zᵀ; plain SGD.
//!
//! Saved, the entries are one base64 string of little-endian f32 bytes
//! (exact, ~350 KB for d = 256 against ~900 KB as JSON numbers, and ~20×
//! cheaper to write); the older form, a JSON array of numbers, still loads.
//! Loading checks the length (d²) and that every entry is finite, as
//! [`InfluenceMatrix::from_rows`] does.

use crate::vector::check;
use crate::{Error, Result};
use base64::Engine;
use rand::Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize, Serializer};

/// A `d × d` influence matrix, row-major.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Stored")]
pub struct InfluenceMatrix {
    dim: usize,
    #[serde(serialize_with = "packed")]
    w: Vec<f32>,
}

/// The saved form: the entries packed, or (older files) as numbers.
#[derive(Deserialize)]
struct Stored {
    dim: usize,
    w: Entries,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Entries {
    Packed(String),
    Numbers(Vec<f32>),
}

fn packed<S: Serializer>(w: &[f32], s: S) -> std::result::Result<S::Ok, S::Error> {
    let bytes: Vec<u8> = w.iter().flat_map(|v| v.to_le_bytes()).collect();
    s.serialize_str(&base64::engine::general_purpose::STANDARD.encode(bytes))
}

impl TryFrom<Stored> for InfluenceMatrix {
    type Error = Error;

    fn try_from(stored: Stored) -> Result<Self> {
        let w = match stored.w {
            Entries::Numbers(w) => w,
            Entries::Packed(text) => {
                let bytes = base64::engine::general_purpose::STANDARD
                    .decode(text)
                    .map_err(|e| Error::Stored(format!("influence matrix entries: {e}")))?;
                if bytes.len() % 4 != 0 {
                    return Err(Error::Stored(format!(
                        "influence matrix entries: {} bytes is not a whole number of f32",
                        bytes.len()
                    )));
                }
                bytes
                    .chunks_exact(4)
                    .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect()
            }
        };
        Self::from_rows(stored.dim, w).map_err(|e| Error::Stored(format!("influence matrix: {e}")))
    }
}

impl InfluenceMatrix {
    /// Entries drawn from N(0, σ²) with `rng`.
    pub fn random(dim: usize, sigma: f32, rng: &mut impl Rng) -> Self {
        let normal = Normal::new(0.0f32, sigma.max(0.0)).ok();
        let w = (0..dim * dim)
            .map(|_| normal.map_or(0.0, |n| n.sample(rng)))
            .collect();
        Self { dim, w }
    }

    /// A matrix from row-major entries (`dim²` of them, all finite; a `dim`
    /// whose square overflows matches no length).
    pub fn from_rows(dim: usize, w: Vec<f32>) -> Result<Self> {
        check(&w, dim.saturating_mul(dim))?;
        Ok(Self { dim, w })
    }

    /// The dimension d.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Row-major entries.
    pub fn entries(&self) -> &[f32] {
        &self.w
    }

    /// δ = tanh(W z).
    pub fn influence(&self, z: &[f32]) -> Result<Vec<f32>> {
        check(z, self.dim)?;
        Ok(self
            .w
            .chunks_exact(self.dim)
            .map(|row| crate::vector::dot(row, z).tanh())
            .collect())
    }

    /// One SGD step on `½ · weight · ‖tanh(W z) − target‖²`; returns the loss before the step.
    pub fn learn(&mut self, z: &[f32], target: &[f32], weight: f32, lr: f32) -> Result<f32> {
        let delta = self.influence(z)?;
        self.learn_with(z, &delta, target, weight, lr)
    }

    /// [`learn`](Self::learn) given `delta = tanh(W z)` already computed with the current W.
    pub fn learn_with(
        &mut self,
        z: &[f32],
        delta: &[f32],
        target: &[f32],
        weight: f32,
        lr: f32,
    ) -> Result<f32> {
        check(z, self.dim)?;
        check(delta, self.dim)?;
        check(target, self.dim)?;
        let loss = 0.5
            * weight
            * delta
                .iter()
                .zip(target)
                .map(|(d, t)| (d - t).powi(2))
                .sum::<f32>();
        let scale = lr * weight;
        if scale == 0.0 {
            return Ok(loss);
        }
        for ((row, d), t) in self.w.chunks_exact_mut(self.dim).zip(delta).zip(target) {
            let g = scale * (d - t) * (1.0 - d * d);
            for (w, zj) in row.iter_mut().zip(z) {
                *w -= g * zj;
            }
        }
        Ok(loss)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn saved_matrices_round_trip_exactly_and_older_files_still_load() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let m = InfluenceMatrix::random(16, 0.01, &mut rng);
        let text = serde_json::to_string(&m).unwrap();
        assert!(text.len() < 16 * 16 * 6, "{} bytes", text.len());
        let back: InfluenceMatrix = serde_json::from_str(&text).unwrap();
        assert_eq!(back, m);
        // The earlier form: the entries as JSON numbers.
        let old = serde_json::json!({"dim": 16, "w": m.entries()}).to_string();
        assert_eq!(serde_json::from_str::<InfluenceMatrix>(&old).unwrap(), m);
    }

    #[test]
    fn corrupt_saved_matrices_are_refused() {
        let nan = base64::engine::general_purpose::STANDARD.encode(
            [1.0f32, f32::NAN, 0.0, 0.0]
                .iter()
                .flat_map(|v| v.to_le_bytes())
                .collect::<Vec<u8>>(),
        );
        for bad in [
            r#"{"dim": 2, "w": [1.0, 2.0, 3.0]}"#.to_string(),
            r#"{"dim": 2, "w": "not base64!"}"#.to_string(),
            r#"{"dim": 2, "w": "AAAAAAA="}"#.to_string(),
            format!(r#"{{"dim": 2, "w": "{nan}"}}"#),
            r#"{"dim": 4294967296, "w": []}"#.to_string(),
            r#"{"dim": 2}"#.to_string(),
        ] {
            assert!(
                serde_json::from_str::<InfluenceMatrix>(&bad).is_err(),
                "{bad}"
            );
        }
    }

    #[test]
    fn influence_is_tanh_of_the_product() {
        let m = InfluenceMatrix::from_rows(2, vec![1.0, 0.0, 0.5, -2.0]).unwrap();
        let d = m.influence(&[0.5, 0.25]).unwrap();
        assert!((d[0] - 0.5f32.tanh()).abs() < 1e-7);
        assert!((d[1] - (0.25f32 - 0.5).tanh()).abs() < 1e-7);
    }

    #[test]
    fn random_init_has_the_requested_spread_and_is_seeded() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let m = InfluenceMatrix::random(256, 0.01, &mut rng);
        let n = m.entries().len() as f32;
        let mean = m.entries().iter().sum::<f32>() / n;
        let sd = (m.entries().iter().map(|x| (x - mean).powi(2)).sum::<f32>() / n).sqrt();
        assert!(
            mean.abs() < 1e-3 && (sd - 0.01).abs() < 5e-4,
            "mean {mean} sd {sd}"
        );
        let again = InfluenceMatrix::random(256, 0.01, &mut rand::rngs::StdRng::seed_from_u64(3));
        assert_eq!(m, again);
    }

    #[test]
    fn learning_reduces_the_loss_and_zero_weight_changes_nothing() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        let mut m = InfluenceMatrix::random(8, 0.01, &mut rng);
        let z = [0.5f32, -0.5, 0.5, -0.5, 0.0, 0.0, 0.0, 0.0];
        let target = [0.3f32, 0.0, -0.3, 0.1, 0.0, 0.2, 0.0, 0.0];
        let frozen = m.clone();
        m.learn(&z, &target, 0.0, 0.5).unwrap();
        assert_eq!(m, frozen);
        let first = m.learn(&z, &target, 1.0, 0.5).unwrap();
        let mut last = first;
        for _ in 0..200 {
            last = m.learn(&z, &target, 1.0, 0.5).unwrap();
        }
        assert!(last < first * 0.01, "{first} -> {last}");
    }
}
