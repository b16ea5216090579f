//! The error type of `sil-core`.

/// Errors of the core types and of the seams defined here.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Two vectors that must share a dimension do not.
    #[error("dimension mismatch: expected {expected}, got {got}")]
    DimensionMismatch {
        /// The dimension required.
        expected: usize,
        /// The dimension given.
        got: usize,
    },
    /// A vector holds NaN or an infinity.
    #[error("vector holds a non-finite value at index {index}")]
    NonFinite {
        /// The first offending component.
        index: usize,
    },
    /// A vector that must have a direction is zero.
    #[error("zero vector has no direction")]
    ZeroVector,
    /// An operation needs at least one element.
    #[error("{0}")]
    Empty(&'static str),
    /// A stored value (a state file's influence matrix) that does not
    /// read back: what is wrong with it.
    #[error("{0}")]
    Stored(String),
    /// An embedder implementation failed.
    #[error("embedder {model}: {source}")]
    Embedder {
        /// Which model failed.
        model: String,
        /// What went wrong inside it.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
