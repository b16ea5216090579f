//! Belief-aware retrieval (paper §III-C, "memory retrieval"):
//! S(x_t, e_i) = w_s S_s(φ(x_t), φ(x_i)) + w_b S_b, with
//! S_b = cos(z^A_t, φ(x_i)) · k^A_t · ρ_i, and π(i | x_t) = softmax(S / τ);
//! plus the max-similarity query behind C_ctx = 1 − max_i S_s.

use crate::matrix::LatentMatrix;
use crate::Result;
use serde::{Deserialize, Serialize};
use sil_core::EpisodeId;

/// Weights of the score and the softmax.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RetrievalConfig {
    /// w_s, weight of sentence-level similarity (0.6, the paper's Appendix).
    pub w_s: f32,
    /// w_b, weight of belief alignment (0.4).
    pub w_b: f32,
    /// τ, softmax temperature (0.1; the paper does not give it).
    pub temperature: f32,
    /// Episodes returned (5).
    pub top_k: usize,
}

impl Default for RetrievalConfig {
    fn default() -> Self {
        Self {
            w_s: 0.6,
            w_b: 0.4,
            temperature: 0.1,
            top_k: 5,
        }
    }
}

/// What the retrieval is asked with.
#[derive(Debug, Clone, Copy)]
pub struct Query<'a> {
    /// φ(x_t), the current command's latent.
    pub latent: &'a [f32],
    /// z^A_t, the agent's current belief direction.
    pub agent_z: &'a [f32],
    /// k^A_t, the agent's current confidence.
    pub agent_k: f32,
}

/// One retrieved episode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Retrieved {
    /// The episode.
    pub id: EpisodeId,
    /// S(x_t, e_i).
    pub score: f32,
    /// π(i | x_t) over all of the user's episodes.
    pub probability: f32,
    /// S_s, the cosine of the latents.
    pub similarity: f32,
}

fn unit(v: &[f32]) -> Vec<f32> {
    let n = sil_core::vector::norm(v);
    let s = if n > 0.0 { 1.0 / n } else { 0.0 };
    v.iter().map(|x| x * s).collect()
}

/// For every `dim`-wide row of `data`: (row · a, row · b), in one pass over
/// the matrix with the widest SIMD the CPU has (pulp picks AVX2/FMA or
/// AVX-512 at run time, SSE2 otherwise).
struct Scan<'a> {
    data: &'a [f32],
    dim: usize,
    a: &'a [f32],
    b: &'a [f32],
    out_a: &'a mut [f32],
    out_b: &'a mut [f32],
}

impl pulp::WithSimd for Scan<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        let (ah, at) = S::as_simd_f32s(self.a);
        let (bh, bt) = S::as_simd_f32s(self.b);
        let rows = self.data.chunks_exact(self.dim);
        for ((row, oa), ob) in rows.zip(self.out_a.iter_mut()).zip(self.out_b.iter_mut()) {
            let (rh, rt) = S::as_simd_f32s(row);
            let zero = simd.splat_f32s(0.0);
            let (mut a0, mut a1, mut b0, mut b1) = (zero, zero, zero, zero);
            let mut pairs = rh.chunks_exact(2);
            let mut k = 0;
            for r in &mut pairs {
                a0 = simd.mul_add_f32s(r[0], ah[k], a0);
                b0 = simd.mul_add_f32s(r[0], bh[k], b0);
                a1 = simd.mul_add_f32s(r[1], ah[k + 1], a1);
                b1 = simd.mul_add_f32s(r[1], bh[k + 1], b1);
                k += 2;
            }
            for r in pairs.remainder() {
                a0 = simd.mul_add_f32s(*r, ah[k], a0);
                b0 = simd.mul_add_f32s(*r, bh[k], b0);
                k += 1;
            }
            let tail = |q: &[f32]| rt.iter().zip(q).map(|(x, y)| x * y).sum::<f32>();
            *oa = simd.reduce_sum_f32s(simd.add_f32s(a0, a1)) + tail(at);
            *ob = simd.reduce_sum_f32s(simd.add_f32s(b0, b1)) + tail(bt);
        }
    }
}

/// (row · a, row · b) for every row of `data`.
fn scan(data: &[f32], dim: usize, a: &[f32], b: &[f32]) -> (Vec<f32>, Vec<f32>) {
    let rows = data.len() / dim.max(1);
    let (mut out_a, mut out_b) = (vec![0.0f32; rows], vec![0.0f32; rows]);
    pulp::Arch::new().dispatch(Scan {
        data,
        dim,
        a,
        b,
        out_a: &mut out_a,
        out_b: &mut out_b,
    });
    (out_a, out_b)
}

impl LatentMatrix {
    /// The top-k episodes by S, with their softmax probabilities over all rows.
    pub fn retrieve(&self, q: &Query<'_>, cfg: &RetrievalConfig) -> Result<Vec<Retrieved>> {
        self.check(q.latent, "query latent")?;
        self.check(q.agent_z, "agent belief")?;
        if self.is_empty() || cfg.top_k == 0 {
            return Ok(Vec::new());
        }
        let (qa, qb) = (unit(q.latent), unit(q.agent_z));
        let (ids, rho, data) = self.parts();
        let d = self.dim();
        let belief = cfg.w_b * q.agent_k.clamp(0.0, 1.0);
        let (sims, beliefs) = scan(data, d, &qa, &qb);
        let scores: Vec<f32> = sims
            .iter()
            .zip(&beliefs)
            .zip(rho)
            .map(|((s, b), r)| cfg.w_s * s + belief * b * r)
            .collect();
        let tau = if cfg.temperature > 0.0 {
            cfg.temperature
        } else {
            1.0
        };
        let max = scores.iter().fold(f32::NEG_INFINITY, |m, s| m.max(*s));
        let total: f32 = scores.iter().map(|s| ((s - max) / tau).exp()).sum();
        let mut order: Vec<usize> = (0..scores.len()).collect();
        let k = cfg.top_k.min(order.len());
        let by_score = |a: &usize, b: &usize| {
            scores[*b]
                .total_cmp(&scores[*a])
                .then(ids[*b].cmp(&ids[*a]))
        };
        if k < order.len() {
            order.select_nth_unstable_by(k - 1, by_score);
            order.truncate(k);
        }
        order.sort_by(by_score);
        Ok(order
            .into_iter()
            .map(|i| Retrieved {
                id: ids[i],
                score: scores[i],
                probability: ((scores[i] - max) / tau).exp() / total,
                similarity: sims[i],
            })
            .collect())
    }

    /// max_i cos(φ(x), φ(x_i)), or `None` for an empty memory.
    pub fn max_similarity(&self, latent: &[f32]) -> Result<Option<f32>> {
        self.check(latent, "query latent")?;
        if self.is_empty() {
            return Ok(None);
        }
        let q = unit(latent);
        let (_, _, data) = self.parts();
        let (sims, _) = scan(data, self.dim(), &q, &q);
        Ok(sims.into_iter().reduce(f32::max))
    }
}
