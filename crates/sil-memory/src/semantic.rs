//! Semantic memory (paper §III-C): episodes distilled, per task type, into
//! success patterns, failure patterns, common clarification triggers and
//! co-adaptation patterns (periods of sustained belief convergence).
//!
//! - A success pattern is a plan that succeeded, keyed by its canonical JSON,
//!   with how often, one example input and the latest episode.
//! - A failure pattern is a failure reason (the outcome's detail, else its
//!   status) the same way.
//! - A clarification trigger is the agent's dominant source of uncertainty
//!   (intent, parameters, destination) in turns where it asked.
//! - A convergence period is a run of at least `min_run` consecutive
//!   episodes of the task type with ρ ≥ `rho_threshold`.
//!
//! Each list keeps its `max_patterns` most frequent entries (ties: the most
//! recent); counts of attempts and successes are exact.

use serde::{Deserialize, Serialize};
use sil_core::{Episode, EpisodeId, OutcomeStatus, UncertaintySource};

/// Settings of the consolidation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SemanticConfig {
    /// ρ at or above which beliefs count as converged (0.75).
    pub rho_threshold: f32,
    /// Consecutive converged episodes that make a period (3).
    pub min_run: usize,
    /// Entries kept per pattern list (20).
    pub max_patterns: usize,
}

impl Default for SemanticConfig {
    fn default() -> Self {
        Self {
            rho_threshold: 0.75,
            min_run: 3,
            max_patterns: 20,
        }
    }
}

/// One recurring pattern.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pattern {
    /// What recurs (a plan's JSON, a failure reason, an uncertainty source).
    pub key: String,
    /// How often.
    pub count: u64,
    /// An input where it happened.
    pub example: String,
    /// The latest episode where it happened.
    pub last_episode: EpisodeId,
}

/// A period of sustained belief convergence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConvergencePeriod {
    /// First episode of the run.
    pub first_episode: EpisodeId,
    /// Last episode of the run (so far).
    pub last_episode: EpisodeId,
    /// Episodes in the run.
    pub episodes: u64,
    /// Mean ρ over the run.
    pub mean_rho: f32,
}

/// What one task type's episodes distil into.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct TaskPatterns {
    /// Episodes of this type.
    pub attempts: u64,
    /// Successful ones.
    pub successes: u64,
    /// Turns that asked for clarification.
    pub clarifications: u64,
    /// Mean ρ over all of them.
    pub mean_rho: f32,
    /// Plans that succeeded.
    pub success_patterns: Vec<Pattern>,
    /// Reasons of failures.
    pub failure_patterns: Vec<Pattern>,
    /// What the agent was unsure about when it asked.
    pub clarification_triggers: Vec<Pattern>,
    /// Completed and ongoing periods of convergence (an ongoing one is last
    /// while `run` is non-zero).
    pub convergence: Vec<ConvergencePeriod>,
    /// Length of the current run of converged episodes.
    pub run: u64,
}

fn bump(list: &mut Vec<Pattern>, key: String, example: &str, id: EpisodeId, max: usize) {
    match list.iter_mut().find(|p| p.key == key) {
        Some(p) => {
            p.count += 1;
            p.last_episode = id;
            p.example = example.to_string();
        }
        None => list.push(Pattern {
            key,
            count: 1,
            example: example.to_string(),
            last_episode: id,
        }),
    }
    list.sort_by(|a, b| {
        b.count
            .cmp(&a.count)
            .then(b.last_episode.cmp(&a.last_episode))
    });
    list.truncate(max.max(1));
}

fn source_name(s: UncertaintySource) -> &'static str {
    match s {
        UncertaintySource::Intent => "intent",
        UncertaintySource::Parameters => "parameters",
        UncertaintySource::Destination => "destination",
    }
}

impl TaskPatterns {
    /// Blanks every example that quotes `input` (a forgotten episode's
    /// words); the counts stay.
    pub fn scrub_example(&mut self, input: &str) {
        for list in [
            &mut self.success_patterns,
            &mut self.failure_patterns,
            &mut self.clarification_triggers,
        ] {
            for p in list.iter_mut().filter(|p| p.example == input) {
                p.example.clear();
            }
        }
    }

    /// Success rate, or `None` before the first attempt.
    pub fn success_rate(&self) -> Option<f32> {
        (self.attempts > 0).then(|| self.successes as f32 / self.attempts as f32)
    }

    /// Folds episode `id` into the patterns.
    pub fn observe(&mut self, id: EpisodeId, e: &Episode, cfg: &SemanticConfig) {
        self.attempts += 1;
        self.mean_rho += (e.rho - self.mean_rho) / self.attempts as f32;
        if e.success {
            self.successes += 1;
            if let Some(plan) = &e.context.plan {
                bump(
                    &mut self.success_patterns,
                    plan.to_string(),
                    &e.input,
                    id,
                    cfg.max_patterns,
                );
            }
        } else if e.context.outcome != OutcomeStatus::Clarified {
            let reason = if e.context.detail.trim().is_empty() {
                format!("{:?}", e.context.outcome).to_lowercase()
            } else {
                e.context.detail.trim().to_string()
            };
            bump(
                &mut self.failure_patterns,
                reason,
                &e.input,
                id,
                cfg.max_patterns,
            );
        }
        if e.clarification_asked {
            self.clarifications += 1;
            let (source, _) = e.agent.u.dominant();
            bump(
                &mut self.clarification_triggers,
                source_name(source).to_string(),
                &e.input,
                id,
                cfg.max_patterns,
            );
        }
        if e.rho >= cfg.rho_threshold {
            self.run += 1;
            let min = cfg.min_run.max(1) as u64;
            if self.run == min {
                self.convergence.push(ConvergencePeriod {
                    first_episode: id,
                    last_episode: id,
                    episodes: 0,
                    mean_rho: 0.0,
                });
            }
            if self.run >= min {
                if let Some(p) = self.convergence.last_mut() {
                    p.episodes += 1;
                    p.last_episode = id;
                    p.mean_rho += (e.rho - p.mean_rho) / p.episodes as f32;
                }
            }
        } else {
            self.run = 0;
        }
        if self.convergence.len() > cfg.max_patterns.max(1) {
            self.convergence.remove(0);
        }
    }
}
