//! Belief-aware retrieval (paper §III-C, "memory retrieval"):
//! S(x_t, e_i) = w_s S_s(φ(x_t), φ(x_i)) + w_b S_b, with
//! S_b = cos(z^A_t, φ(x_i)) · k^A_t · ρ_i, and π(i | x_t) = softmax(S / τ);
//! plus the max-similarity query behind C_ctx = 1 − max_i S_s.
//!
//! Up to [`RetrievalConfig::exact_up_to`] episodes every row is scored
//! exactly. Beyond, each row's score is first estimated from its int8 code
//! with a bound on the estimate's error (`scan.rs`); only the rows whose
//! upper bound reaches the k-th best lower bound — which include the true
//! top k — are scored exactly. The top k, their scores and similarities, and
//! C_ctx's maximum are therefore the exact ones; only π's denominator sums
//! the other rows' estimated terms, each within a factor exp(±bound/τ) of its
//! exact value (measured: π within 3·10⁻⁵ relative of the all-exact one on
//! 23 000 episodes with clusters of near-duplicates,
//! `tests::large_buffers_score_the_shortlist_exactly`).

use crate::matrix::LatentMatrix;
use crate::scan::{self, error_bound, quantize};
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
    /// Buffers of at most this many episodes are scanned exactly; larger
    /// ones estimate from int8 codes first and score a shortlist exactly
    /// (8192: the `f32` rows stay a few MB; beyond, the scan is bound by
    /// memory bandwidth). `usize::MAX` scores every row exactly.
    pub exact_up_to: usize,
}

impl Default for RetrievalConfig {
    fn default() -> Self {
        Self {
            w_s: 0.6,
            w_b: 0.4,
            temperature: 0.1,
            top_k: 5,
            exact_up_to: 8192,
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

/// Per row: the dot products with two unit queries, exact or estimated.
struct Dots<'m> {
    a: Vec<f32>,
    b: Vec<f32>,
    /// When estimated: (row residuals, query a's residual, query b's).
    coded: Option<(&'m [f32], f32, f32)>,
}

impl Dots<'_> {
    /// Bounds on the errors of row `i`'s (a, b); zero when exact.
    fn bounds(&self, i: usize) -> (f32, f32) {
        match self.coded {
            None => (0.0, 0.0),
            Some((rows, ea, eb)) => (error_bound(rows[i], ea), error_bound(rows[i], eb)),
        }
    }
}

/// The k-th largest of `values` (the smallest when there are fewer; k ≥ 1).
fn kth_largest(values: impl Iterator<Item = f32>, k: usize) -> f32 {
    let mut best: Vec<f32> = Vec::with_capacity(k + 1);
    for v in values {
        if best.len() < k || best.last().is_some_and(|last| v > *last) {
            let at = best.partition_point(|b| *b >= v);
            best.insert(at, v);
            best.truncate(k);
        }
    }
    best.last().copied().unwrap_or(f32::NEG_INFINITY)
}

/// The rows that can be among the k largest given estimates and their error
/// bounds — those whose upper bound reaches the k-th largest lower bound —
/// in slot order. With zero bounds: the k largest and any ties with the k-th.
fn shortlist(estimates: &[f32], bound: impl Fn(usize) -> f32, k: usize) -> Vec<usize> {
    let floor = kth_largest(
        estimates.iter().enumerate().map(|(i, e)| e - bound(i)),
        k.max(1),
    );
    (0..estimates.len())
        .filter(|&i| estimates[i] + bound(i) >= floor)
        .collect()
}

impl LatentMatrix {
    /// Every row's dot products with unit `a` and `b`: exact up to
    /// `exact_up_to` rows, estimated from the codes beyond.
    fn dots(&self, a: &[f32], b: &[f32], exact_up_to: usize) -> Dots<'_> {
        let (_, _, data) = self.parts();
        if self.len() <= exact_up_to {
            let (a, b) = scan::exact(data, self.dim(), a, b);
            return Dots { a, b, coded: None };
        }
        let (qa, qb) = (quantize(a), quantize(b));
        let (codes, scales, residuals) = self.codes();
        let (a, b) = scan::estimated(codes, scales, self.dim(), &qa, &qb);
        Dots {
            a,
            b,
            coded: Some((residuals, qa.residual, qb.residual)),
        }
    }

    /// Row `slot`'s exact dot products with `a` and `b` (taken from `dots`
    /// when those are exact).
    fn exact_dots(&self, dots: &Dots<'_>, slot: usize, a: &[f32], b: &[f32]) -> (f32, f32) {
        if dots.coded.is_none() {
            return (dots.a[slot], dots.b[slot]);
        }
        let (x, y) = scan::exact(self.row(slot), self.dim(), a, b);
        (x[0], y[0])
    }

    /// The top-k episodes by S, with their softmax probabilities over all rows.
    pub fn retrieve(&self, q: &Query<'_>, cfg: &RetrievalConfig) -> Result<Vec<Retrieved>> {
        self.check(q.latent, "query latent")?;
        self.check(q.agent_z, "agent belief")?;
        if self.is_empty() || cfg.top_k == 0 {
            return Ok(Vec::new());
        }
        let (qa, qb) = (unit(q.latent), unit(q.agent_z));
        let (ids, rho, _) = self.parts();
        let belief = cfg.w_b * q.agent_k.clamp(0.0, 1.0);
        let score = |sim: f32, align: f32, i: usize| cfg.w_s * sim + belief * align * rho[i];
        let dots = self.dots(&qa, &qb, cfg.exact_up_to);
        // Each row's S: estimated at first, exact once the row is scored.
        let mut scores: Vec<f32> = (0..self.len())
            .map(|i| score(dots.a[i], dots.b[i], i))
            .collect();
        let bound = |i: usize| {
            let (ea, eb) = dots.bounds(i);
            cfg.w_s * ea + belief * rho[i].abs() * eb
        };
        let k = cfg.top_k.min(self.len());
        // (slot, exact S, exact S_s), best first.
        let mut scored: Vec<(usize, f32, f32)> = shortlist(&scores, bound, k)
            .into_iter()
            .map(|i| {
                let (sim, align) = self.exact_dots(&dots, i, &qa, &qb);
                (i, score(sim, align, i), sim)
            })
            .collect();
        for (i, s, _) in &scored {
            scores[*i] = *s;
        }
        scored.sort_by(|x, y| y.1.total_cmp(&x.1).then(ids[y.0].cmp(&ids[x.0])));
        let tau = if cfg.temperature > 0.0 {
            cfg.temperature
        } else {
            1.0
        };
        // The best row is on the shortlist, and every other row's estimate
        // is below it, so no term of the sum exceeds 1.
        let max = scored.first().map_or(0.0, |s| s.1);
        let total = scores
            .iter()
            .map(|s| f64::from(((s - max) / tau).exp()))
            .sum::<f64>() as f32;
        scored.truncate(k);
        Ok(scored
            .into_iter()
            .map(|(i, s, sim)| Retrieved {
                id: ids[i],
                score: s,
                probability: ((s - max) / tau).exp() / total,
                similarity: sim,
            })
            .collect())
    }

    /// max_i cos(φ(x), φ(x_i)), or `None` for an empty memory (exact at
    /// every size: estimated rows only choose which rows are scored).
    pub fn max_similarity(&self, latent: &[f32], cfg: &RetrievalConfig) -> Result<Option<f32>> {
        self.check(latent, "query latent")?;
        if self.is_empty() {
            return Ok(None);
        }
        let q = unit(latent);
        let dots = self.dots(&q, &q, cfg.exact_up_to);
        let candidates = shortlist(&dots.a, |i| dots.bounds(i).0, 1);
        Ok(candidates
            .into_iter()
            .map(|i| self.exact_dots(&dots, i, &q, &q).0)
            .reduce(f32::max))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    fn vector(rng: &mut StdRng, d: usize) -> Vec<f32> {
        (0..d).map(|_| rng.random_range(-1.0f32..1.0)).collect()
    }

    #[test]
    fn kth_largest_and_shortlist() {
        let v = [0.3, 0.9, 0.1, 0.9, 0.5];
        assert_eq!(kth_largest(v.iter().copied(), 1), 0.9);
        assert_eq!(kth_largest(v.iter().copied(), 3), 0.5);
        assert_eq!(kth_largest(v.iter().copied(), 9), 0.1);
        // Exact scores: the k best and the ties with the k-th.
        assert_eq!(shortlist(&v, |_| 0.0, 1), vec![1, 3]);
        assert_eq!(shortlist(&v, |_| 0.0, 3), vec![1, 3, 4]);
        // Bounds widen it to every row that could still be in the top k.
        assert_eq!(shortlist(&v, |_| 0.25, 1), vec![1, 3, 4]);
    }

    #[test]
    fn large_buffers_score_the_shortlist_exactly() {
        let mut rng = StdRng::seed_from_u64(11);
        let (d, n) = (256, 20_000);
        let mut m = LatentMatrix::new(d, n);
        // Clusters of near-duplicates among random rows, and a ring that has
        // wrapped (the codes of overwritten slots must follow their rows).
        let centres: Vec<Vec<f32>> = (0..20).map(|_| vector(&mut rng, d)).collect();
        for i in 0..n + 3000 {
            let row = if i % 4 == 0 {
                let c = &centres[i % centres.len()];
                c.iter()
                    .map(|x| x + rng.random_range(-0.02..0.02))
                    .collect()
            } else {
                vector(&mut rng, d)
            };
            m.push(i as i64, &row, rng.random_range(-1.0..1.0)).unwrap();
        }
        let coded = RetrievalConfig::default();
        assert!(
            m.len() > coded.exact_up_to,
            "the coded path is the one tested"
        );
        let exact = RetrievalConfig {
            exact_up_to: usize::MAX,
            ..coded
        };
        let mut queries: Vec<(Vec<f32>, Vec<f32>, f32)> = (0..12)
            .map(|_| {
                (
                    vector(&mut rng, d),
                    vector(&mut rng, d),
                    rng.random_range(0.0..1.0),
                )
            })
            .collect();
        // A query at a cluster centre (many near-ties), and a zero belief.
        queries.push((centres[3].clone(), centres[5].clone(), 1.0));
        queries.push((centres[7].clone(), vec![0.0; d], 0.0));
        let mut worst = 0.0f32;
        for (latent, agent_z, agent_k) in &queries {
            let q = Query {
                latent,
                agent_z,
                agent_k: *agent_k,
            };
            for k in [1, 5, 40] {
                let (a, b) = (
                    m.retrieve(&q, &RetrievalConfig { top_k: k, ..coded })
                        .unwrap(),
                    m.retrieve(&q, &RetrievalConfig { top_k: k, ..exact })
                        .unwrap(),
                );
                assert_eq!(a.len(), k);
                for (x, y) in a.iter().zip(&b) {
                    assert_eq!((x.id, x.score, x.similarity), (y.id, y.score, y.similarity));
                    let rel = (x.probability - y.probability).abs() / y.probability;
                    worst = worst.max(rel);
                }
            }
            assert_eq!(
                m.max_similarity(latent, &coded).unwrap(),
                m.max_similarity(latent, &exact).unwrap()
            );
        }
        eprintln!("worst relative difference of π: {worst:e}");
        assert!(worst < 2e-4, "π differs by {worst} relative");
    }
}
