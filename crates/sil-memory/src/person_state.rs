//! What a fleet's database keeps of a person beside their memory: the
//! agent's session state (beliefs, dialogue, taught reply settings) and
//! φ's newest checkpoint, so that any robot can resume the person.
//!
//! The store treats both as opaque (the session state is JSON, the
//! checkpoint its two files); the agent decides what they mean and how two
//! robots' states merge. Every write carries the version it read: a write
//! over a version that another robot raised meanwhile is refused as a
//! [`StateSaved::Conflict`], never applied blindly.

/// φ's checkpoint as its files: the manifest and the tensors it names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PhiFiles {
    /// The checkpoint's name (the files' stem, `phi-<step>`).
    pub name: String,
    /// The manifest (JSON).
    pub manifest: Vec<u8>,
    /// The tensors (safetensors).
    pub tensors: Vec<u8>,
}

/// A person's state as stored.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PersonState {
    /// Raised by every write; 0 means nothing was ever stored.
    pub version: i64,
    /// The session state (JSON).
    pub session: String,
    /// φ's checkpoint, once one was stored.
    pub phi: Option<PhiFiles>,
    /// The person was forgotten (`sil memory forget --all`): this version
    /// is a tombstone, its session empty and without a checkpoint. A robot
    /// that still holds the person's state forgets it; the next write over
    /// this version starts the person afresh.
    pub forgotten: bool,
}

/// One write of a person's state.
#[derive(Debug, Clone, Copy)]
pub struct PersonStateWrite<'a> {
    /// The version this write follows (0: the first).
    pub follows: i64,
    /// The session state (JSON).
    pub session: &'a str,
    /// A new checkpoint of φ; `None` keeps the stored one.
    pub phi: Option<&'a PhiFiles>,
    /// Who writes (for an operator reading the table).
    pub by: &'a str,
}

/// What became of a write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateSaved {
    /// Written; the new version.
    Saved(i64),
    /// Another writer raised the version since it was read: nothing was
    /// written.
    Conflict,
}
