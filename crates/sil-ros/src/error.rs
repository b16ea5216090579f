//! Errors of the ROS bridge.

use crate::bus::BusError;

/// What can go wrong in the bridge: the middleware, a message on an input
/// topic that cannot be read, or the agent behind it.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The middleware failed.
    #[error(transparent)]
    Bus(#[from] BusError),
    /// A message on an input topic (a detection, explicit feedback) that
    /// cannot be read: what is wrong with it.
    #[error("{0}")]
    Message(String),
    /// The agent failed (saving at shutdown, learning from feedback).
    #[error(transparent)]
    Agent(#[from] sil_agent::Error),
}

/// [`Error::Message`] with `detail`.
pub(crate) fn unreadable(detail: impl Into<String>) -> Error {
    Error::Message(detail.into())
}

/// Result with the bridge's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
