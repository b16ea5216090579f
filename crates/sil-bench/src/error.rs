//! Errors of the evaluation.

use std::path::PathBuf;

/// What can go wrong loading or checking scenarios.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A scenario file that cannot be used, with where in it.
    #[error("{}{}{}: {detail}", file.display(), episode.as_ref().map(|e| format!(", episode {e}")).unwrap_or_default(), turn.map(|t| format!(", turn {t}")).unwrap_or_default())]
    Scenario {
        /// The file.
        file: PathBuf,
        /// The episode's id, where known.
        episode: Option<String>,
        /// The turn, counted from 1, where known.
        turn: Option<usize>,
        /// What is wrong.
        detail: String,
    },
    /// An expectation of a turn that cannot be checked in its world: what
    /// is wrong, put in context (file, episode, turn) as a
    /// [`Error::Scenario`].
    #[error("{0}")]
    Expectation(String),
    /// The scenario's world does not load.
    #[error("{}: world `{world}`: {source}", file.display())]
    World {
        /// The scenario file.
        file: PathBuf,
        /// The world as named there.
        world: String,
        /// Why.
        source: sil_world::Error,
    },
}

/// [`Error::Expectation`] with `detail`.
pub(crate) fn expectation(detail: impl Into<String>) -> Error {
    Error::Expectation(detail.into())
}

/// Result with the evaluation's error.
pub type Result<T, E = Error> = std::result::Result<T, E>;
