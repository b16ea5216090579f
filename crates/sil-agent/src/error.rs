//! Errors of the agent.

/// What can go wrong building or running the agent.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A setting or part does not fit.
    #[error("{0}")]
    Config(String),
    /// Core math refused a vector.
    #[error(transparent)]
    Core(#[from] sil_core::Error),
    /// The models (φ, embedders).
    #[error(transparent)]
    Models(#[from] sil_models::Error),
    /// The memory.
    #[error(transparent)]
    Memory(#[from] sil_memory::Error),
    /// The interpreters.
    #[error(transparent)]
    Lang(#[from] sil_lang::Error),
    /// Another process serves this person.
    #[error("{0}")]
    Busy(String),
    /// A turn panicked ([`crate::Agent::turn_catching_panics`]): what the
    /// panic said.
    #[error("{0}")]
    Panicked(String),
    /// The session state file.
    #[error("session state {path}: {detail}")]
    State {
        /// The file.
        path: std::path::PathBuf,
        /// What is wrong.
        detail: String,
    },
}

/// Why a step is not done, in the words the robot says to the person
/// ("I don't know a place called …", "I can't drive that arc …"): the
/// safety layer's and the executor's refusals.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct Refusal(pub String);

impl From<Refusal> for String {
    fn from(r: Refusal) -> Self {
        r.0
    }
}

/// Result with the agent's error.
pub type Result<T, E = Error> = std::result::Result<T, E>;
