//! Task-shift detection (paper §III-C): a new task shows itself as a success
//! rate that falls significantly below its rolling average.
//!
//! The detector keeps the outcomes of the current task. Its *recent* rate is
//! the success share of the last `window` interactions; the *baseline* rate
//! that of the (up to `baseline`) interactions before them. A shift is the
//! one-sided test z = (p̂_base − p̂_recent) / √(p̃(1 − p̃)/window) ≥ `z`
//! together with a drop of at least `min_drop`, where p̃ is the baseline rate
//! with add-one smoothing (so a perfect baseline does not make every single
//! failure "significant"). It needs `min_baseline` baseline outcomes first.
//! After a shift the history restarts with the recent window, which already
//! belongs to the new task.

use std::collections::VecDeque;

/// Settings of the detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskShiftConfig {
    /// Interactions in the recent window (10).
    pub window: usize,
    /// Most interactions in the baseline before it (50).
    pub baseline: usize,
    /// Fewest baseline interactions before a shift can be declared (20).
    pub min_baseline: usize,
    /// One-sided z threshold (2.33, p ≈ 0.01).
    pub z: f32,
    /// Smallest drop of the success rate that counts (0.3).
    pub min_drop: f32,
}

impl Default for TaskShiftConfig {
    fn default() -> Self {
        Self {
            window: 10,
            baseline: 50,
            min_baseline: 20,
            z: 2.33,
            min_drop: 0.3,
        }
    }
}

/// A detected shift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskShift {
    /// Success rate of the recent window.
    pub recent_rate: f32,
    /// Success rate of the baseline before it.
    pub baseline_rate: f32,
    /// The test statistic.
    pub z: f32,
}

/// Rolling success-rate monitor.
#[derive(Debug, Clone)]
pub struct TaskShiftDetector {
    config: TaskShiftConfig,
    outcomes: VecDeque<bool>,
}

fn rate(outcomes: impl ExactSizeIterator<Item = bool>) -> (f32, usize) {
    let n = outcomes.len();
    let s = outcomes.filter(|o| *o).count();
    (if n == 0 { 0.0 } else { s as f32 / n as f32 }, n)
}

impl TaskShiftDetector {
    /// A detector with no history.
    pub fn new(config: TaskShiftConfig) -> Self {
        Self {
            config,
            outcomes: VecDeque::new(),
        }
    }

    /// Outcomes held for the current task.
    pub fn len(&self) -> usize {
        self.outcomes.len()
    }

    /// Whether no outcome is held.
    pub fn is_empty(&self) -> bool {
        self.outcomes.is_empty()
    }

    /// Forgets the history (an explicit "task completed").
    pub fn reset(&mut self) {
        self.outcomes.clear();
    }

    /// Records one interaction's outcome; `Some` when it completes a shift.
    pub fn record(&mut self, success: bool) -> Option<TaskShift> {
        let c = self.config;
        let window = c.window.max(1);
        self.outcomes.push_back(success);
        while self.outcomes.len() > window + c.baseline {
            self.outcomes.pop_front();
        }
        let split = self.outcomes.len().checked_sub(window)?;
        if split < c.min_baseline.max(1) {
            return None;
        }
        let (base, n_base) = rate(self.outcomes.iter().take(split).copied());
        let (recent, _) = rate(self.outcomes.iter().skip(split).copied());
        let smoothed = (base * n_base as f32 + 1.0) / (n_base as f32 + 2.0);
        let z = (base - recent) / (smoothed * (1.0 - smoothed) / window as f32).sqrt();
        if base - recent >= c.min_drop && z >= c.z {
            self.outcomes.drain(..split);
            Some(TaskShift {
                recent_rate: recent,
                baseline_rate: base,
                z,
            })
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feed(d: &mut TaskShiftDetector, pattern: impl IntoIterator<Item = bool>) -> Vec<usize> {
        pattern
            .into_iter()
            .enumerate()
            .filter_map(|(i, s)| d.record(s).map(|_| i))
            .collect()
    }

    #[test]
    fn a_sustained_drop_is_a_shift_and_noise_is_not() {
        let mut d = TaskShiftDetector::new(TaskShiftConfig::default());
        // 40 interactions at 90 % success (every tenth fails), then 0 %.
        let good = (0..40).map(|i| i % 10 != 9);
        assert!(feed(&mut d, good).is_empty());
        let first = (0..10).find(|_| d.record(false).is_some());
        assert!(first.is_some_and(|i| i < 6), "{first:?}");
        // The history restarted with the recent window, on the new task:
        // no second shift however long the failures go on.
        assert_eq!(d.len(), 10);
        assert!(feed(&mut d, std::iter::repeat_n(false, 30)).is_empty());
    }

    #[test]
    fn steady_mediocre_success_or_a_short_history_never_shifts() {
        let mut d = TaskShiftDetector::new(TaskShiftConfig::default());
        // 60 % success throughout, in a fixed interleaving.
        let steady = (0..200).map(|i| i % 5 < 3);
        assert!(feed(&mut d, steady).is_empty());
        let mut d = TaskShiftDetector::new(TaskShiftConfig::default());
        let short = std::iter::repeat_n(true, 10).chain(std::iter::repeat_n(false, 15));
        assert!(feed(&mut d, short).is_empty(), "baseline too short");
    }

    #[test]
    fn reset_forgets() {
        let mut d = TaskShiftDetector::new(TaskShiftConfig::default());
        feed(&mut d, std::iter::repeat_n(true, 30));
        d.reset();
        assert!(d.is_empty());
        assert!(feed(&mut d, std::iter::repeat_n(false, 10)).is_empty());
    }
}
