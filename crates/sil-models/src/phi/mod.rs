//! The latent task encoder φ: ℝ⁷⁶⁸ → 𝒵 (paper §III-B, Appendix table) and
//! the attention pooling of the dialogue history that feeds it.
//!
//! Status: the network (seeded), AttnPool, online triplet training with
//! fused Adam and the EWC penalty, and atomic checkpoints with resume.
//! Task-shift detection is still to come.

mod attn_pool;
mod checkpoint;
mod network;
mod train;

pub use attn_pool::{attn_pool, AttnPoolConfig};
pub use network::{Phi, HIDDEN_1, HIDDEN_2, INPUT_DIM, LATENT_DIM};
pub use train::{EwcTask, StepReport, TrainConfig, Trainer, Triplet};
