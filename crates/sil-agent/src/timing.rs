//! Per-stage wall-clock times of a turn (for `sil bench turn` and `--json`).

use std::time::Duration;

/// A stage of the turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// MPNet embedding of the utterance.
    Embed,
    /// AttnPool and φ.
    Encode,
    /// Context and the interpreter ensemble (MiniLM included).
    Interpret,
    /// Candidate plans, their latents and retrieval.
    Candidates,
    /// Safety checks and the robot (simulated motion runs on its own clock).
    Execute,
    /// Beliefs, memory, φ's step.
    Learn,
    /// The whole turn.
    Total,
}

impl Stage {
    /// Every stage, in pipeline order.
    pub const ALL: [Stage; 7] = [
        Stage::Embed,
        Stage::Encode,
        Stage::Interpret,
        Stage::Candidates,
        Stage::Execute,
        Stage::Learn,
        Stage::Total,
    ];

    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Embed => "embed",
            Stage::Encode => "encode",
            Stage::Interpret => "interpret",
            Stage::Candidates => "candidates",
            Stage::Execute => "execute",
            Stage::Learn => "learn",
            Stage::Total => "total",
        }
    }
}

/// Seconds spent per stage in one turn.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageTimes([f64; 7]);

impl StageTimes {
    /// Adds `d` to `stage`.
    pub fn add(&mut self, stage: Stage, d: Duration) {
        self.0[stage as usize] += d.as_secs_f64();
    }

    /// Seconds in `stage`.
    pub fn get(&self, stage: Stage) -> f64 {
        self.0[stage as usize]
    }
}
