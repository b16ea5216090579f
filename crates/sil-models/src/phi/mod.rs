//! The latent task encoder φ: ℝ⁷⁶⁸ → 𝒵 (paper §III-B, Appendix table) and
//! the attention pooling of the dialogue history that feeds it.
//!
//! - [`Phi`]: the seeded network; [`attn_pool`]: the encoder's input.
//! - [`Trainer`]: triplet loss on a replay batch, fused Adam, EWC.
//! - [`OnlineLearner`]: one call per interaction — training, task-shift
//!   detection, consolidation, checkpoints and resume.
//! - [`forgetting_experiment`]: the measurement that EWC keeps old tasks.

mod adam;
mod attn_pool;
mod checkpoint;
mod forgetting;
mod fused;
mod network;
mod online;
mod task_shift;
mod train;

pub use attn_pool::{attn_pool, AttnPoolConfig};
pub use checkpoint::CheckpointFiles;
pub use forgetting::{forgetting_experiment, ForgettingConfig, ForgettingReport, ForgettingRun};
pub use network::{Phi, HIDDEN_1, HIDDEN_2, INPUT_DIM, LATENT_DIM};
pub use online::{Interaction, LearnReport, LearnerConfig, OnlineLearner};
pub use task_shift::{TaskShift, TaskShiftConfig, TaskShiftDetector};
pub use train::{EwcSums, StepReport, TrainConfig, Trainer, Triplet};
