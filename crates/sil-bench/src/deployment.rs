//! What a long deployment shows (issue 19): per kind of episode (a
//! nickname's first use, its re-uses, a second person's use of the same
//! phrase, a changed habit, an object nickname's first use and re-uses,
//! errands — the id's first word, see
//! [`crate::generate::generate_deployment`]) how often the robot succeeded
//! and how often it asked, and the learning curve: TCR and CE per block of
//! consecutive episodes.

use crate::runner::{metrics, EpisodeResult, Metrics};
use serde::Serialize;

/// Kinds of episode a generated deployment names.
pub const KINDS: [&str; 7] = [
    "first",
    "reuse",
    "conflict",
    "change",
    "object_first",
    "object_reuse",
    "errand",
];

/// One kind's numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KindStats {
    /// The kind.
    pub kind: &'static str,
    /// Episodes of it.
    pub episodes: usize,
    /// Share that succeeded (every check held).
    pub success: f64,
    /// Share in which the robot asked nothing.
    pub unasked: f64,
    /// Share that succeeded without a question.
    pub unasked_success: f64,
    /// Episodes that failed without a question (the robot acted on a wrong
    /// reading unasked).
    pub silent_failures: usize,
}

/// A deployment's report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeploymentReport {
    /// Per kind, in [`KINDS`] order (kinds with no episode left out).
    pub kinds: Vec<KindStats>,
    /// TCR, CE and BA per block of consecutive episodes.
    pub blocks: Vec<Metrics>,
    /// CE of the last quarter over CE of the first (`None` when the first is 0).
    pub ce_last_over_first: Option<f64>,
}

/// The kind of episode `id` (its first word), if it is one of [`KINDS`].
pub fn kind_of(id: &str) -> Option<&'static str> {
    let first = id.split('-').next()?;
    KINDS.iter().copied().find(|k| *k == first)
}

/// Whether `results` come from a generated deployment (some ids name a kind
/// of nickname episode).
pub fn is_deployment(results: &[EpisodeResult]) -> bool {
    results
        .iter()
        .any(|r| kind_of(&r.id).is_some_and(|k| k != "errand"))
}

/// The report of `results` (in deployment order) with `blocks` blocks.
pub fn report(results: &[EpisodeResult], blocks: usize) -> DeploymentReport {
    let kinds = KINDS
        .iter()
        .filter_map(|&kind| {
            let of: Vec<&EpisodeResult> = results
                .iter()
                .filter(|r| kind_of(&r.id) == Some(kind))
                .collect();
            let n = of.len();
            if n == 0 {
                return None;
            }
            let share = |f: &dyn Fn(&EpisodeResult) -> bool| {
                of.iter().filter(|r| f(r)).count() as f64 / n as f64
            };
            Some(KindStats {
                kind,
                episodes: n,
                success: share(&|r| r.success),
                unasked: share(&|r| r.questions() == 0),
                unasked_success: share(&|r| r.success && r.questions() == 0),
                silent_failures: of
                    .iter()
                    .filter(|r| !r.success && r.questions() == 0)
                    .count(),
            })
        })
        .collect();
    let chunks = |k: usize| -> Vec<Metrics> {
        let k = k.max(1);
        let size = results.len().div_ceil(k).max(1);
        results.chunks(size).map(metrics).collect()
    };
    let quarters = chunks(4);
    let ce_last_over_first = match (quarters.first(), quarters.last()) {
        (Some(a), Some(b)) if a.ce > 0.0 => Some(b.ce / a.ce),
        _ => None,
    };
    DeploymentReport {
        kinds,
        blocks: chunks(blocks),
        ce_last_over_first,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_come_from_ids() {
        assert_eq!(kind_of("reuse-012-ana"), Some("reuse"));
        assert_eq!(kind_of("eif-001"), None);
    }
}
