//! Clarification support (paper §III-B, stages i–ii): the dominant source of
//! uncertainty, and candidates ranked by their alignment with the current belief.

use crate::vector::cosine;
use crate::Result;
use serde::{Deserialize, Serialize};

pub use crate::belief::UncertaintySource;

/// A candidate interpretation (an ensemble member or a retrieved episode).
#[derive(Debug, Clone, Copy)]
pub struct Candidate<'a> {
    /// Its latent embedding (φ of its paraphrase or of the past command).
    pub z: &'a [f32],
    /// Its own support in [0, 1] (ensemble score, retrieval probability).
    pub prior: f32,
}

/// A ranked candidate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ranked {
    /// Index into the candidates given.
    pub index: usize,
    /// w · (1 + cos(z_c, z_belief)) / 2 + (1 − w) · prior.
    pub score: f32,
}

/// Ranks candidates by alignment with `belief_z`, weighted `w_align`
/// against their own support; best first, ties by index.
pub fn rank_candidates(
    belief_z: &[f32],
    candidates: &[Candidate<'_>],
    w_align: f32,
) -> Result<Vec<Ranked>> {
    let w = w_align.clamp(0.0, 1.0);
    let mut out = candidates
        .iter()
        .enumerate()
        .map(|(index, c)| {
            let align = (1.0 + cosine(belief_z, c.z)?) / 2.0;
            Ok(Ranked {
                index,
                score: w * align + (1.0 - w) * c.prior.clamp(0.0, 1.0),
            })
        })
        .collect::<Result<Vec<_>>>()?;
    out.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.index.cmp(&b.index)));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::belief::UncertaintyMap;

    #[test]
    fn dominant_source_and_ranking() {
        let u = UncertaintyMap::new(0.1, 0.2, 0.7);
        assert_eq!(u.dominant(), (UncertaintySource::Destination, 0.7));
        assert_eq!(UncertaintyMap::new(f32::NAN, 0.0, 0.0).dominant().1, 1.0);
        let belief = [1.0f32, 0.0];
        let near = [0.9f32, 0.1];
        let far = [-1.0f32, 0.0];
        let ranked = rank_candidates(
            &belief,
            &[
                Candidate {
                    z: &far,
                    prior: 0.9,
                },
                Candidate {
                    z: &near,
                    prior: 0.1,
                },
            ],
            0.8,
        )
        .unwrap();
        assert_eq!(ranked[0].index, 1);
        assert!(rank_candidates(
            &belief,
            &[Candidate {
                z: &[0.0, 0.0],
                prior: 0.5
            }],
            0.5
        )
        .is_err());
    }
}
