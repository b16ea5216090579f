//! The latent task encoder φ: ℝ⁷⁶⁸ → 𝒵 (paper §III-B, Appendix table) and
//! the attention pooling of the dialogue history that feeds it.
//!
//! Status: the network, its seeded initialisation and inference, and
//! AttnPool. Online triplet training, EWC and checkpoints build on this.

mod attn_pool;
mod network;

pub use attn_pool::{attn_pool, AttnPoolConfig};
pub use network::{Phi, HIDDEN_1, HIDDEN_2, INPUT_DIM, LATENT_DIM};
