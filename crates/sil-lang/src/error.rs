//! Errors of the language crate.

/// What can go wrong while interpreting.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The utterance is longer than an interpreter accepts.
    #[error("the command is {len} bytes long; at most {max} are accepted — say it in fewer words")]
    TooLong {
        /// Its length in bytes.
        len: usize,
        /// The limit.
        max: usize,
    },
    /// The utterance holds no words.
    #[error("the command is empty")]
    Empty,
    /// A network backend could not be reached, timed out or answered with an error.
    #[error("LLM backend {backend}: {detail}")]
    Backend {
        /// Which backend.
        backend: String,
        /// What happened (never the API key).
        detail: String,
    },
    /// The model's answer was not a valid plan, also when asked again.
    #[error("LLM backend {backend} gave no valid plan after {attempts} attempts: {detail}")]
    InvalidAnswer {
        /// Which backend.
        backend: String,
        /// How often it was asked.
        attempts: u32,
        /// Why the last answer was refused.
        detail: String,
    },
    /// An embedding or uncertainty computation failed.
    #[error(transparent)]
    Core(#[from] sil_core::Error),
    /// The local model failed.
    #[error("local model: {0}")]
    Model(String),
    /// A configuration value is out of range.
    #[error("invalid configuration: {0}")]
    Config(String),
}

/// Result of the language crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;
