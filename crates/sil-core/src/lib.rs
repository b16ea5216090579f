//! # sil-core
//!
//! Pure types and math of SIL (Symbiotic Interactive Learning): embeddings and
//! the [`Embedder`] seam. No I/O and no ML framework live here, so every other
//! crate shares one definition of each quantity.
//!
//! ```
//! use sil_core::Embedding;
//! let a = Embedding::new(vec![1.0, 0.0]).unwrap();
//! let b = Embedding::new(vec![0.0, 2.0]).unwrap();
//! assert_eq!(a.cosine(&b).unwrap(), 0.0);
//! ```
//!
//! Features:
//! - `test-utils`: the deterministic [`HashEmbedder`], for other crates' unit tests only.

mod embedding;
mod error;
#[cfg(feature = "test-utils")]
mod hash_embedder;

pub use embedding::{Embedder, Embedding};
pub use error::{Error, Result};
#[cfg(feature = "test-utils")]
pub use hash_embedder::HashEmbedder;
