//! Errors of the memory crate.

use std::path::PathBuf;

/// What can go wrong in memory.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A latent vector of the wrong dimension.
    #[error("latent of dimension {got}, expected {expected}")]
    Dimension {
        /// The store's dimension.
        expected: usize,
        /// The vector's.
        got: usize,
    },
    /// A vector holding NaN or infinity.
    #[error("{0} holds NaN or infinity")]
    NotFinite(&'static str),
    /// The database file is not a SQLite database, or is damaged.
    #[error("memory database {path} is corrupt or not a SIL memory ({detail}); it was left untouched — move it away to start afresh")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What SQLite said.
        detail: String,
    },
    /// The database was written by a newer SIL.
    #[error("memory database {path} has schema version {found}; this build reads up to {supported} — upgrade SIL (the file was left untouched)")]
    NewerSchema {
        /// The file.
        path: PathBuf,
        /// Its schema version.
        found: i64,
        /// The newest this build knows.
        supported: i64,
    },
    /// No database at the path given.
    #[error("there is no memory database at {path} (check the path; nothing was created)")]
    Missing {
        /// The path.
        path: PathBuf,
    },
    /// A database of an older schema opened only to read.
    #[error("memory database {path} has schema version {found}; reading it needs {supported} — open it for writing once (e.g. `sil chat`) to migrate it")]
    OlderSchema {
        /// The file.
        path: PathBuf,
        /// Its schema version.
        found: i64,
        /// The one this build reads.
        supported: i64,
    },
    /// The database (or its directory) cannot be written.
    #[error("memory database {path} is not writable: {detail}")]
    NotWritable {
        /// The file.
        path: PathBuf,
        /// Why.
        detail: String,
    },
    /// A record that does not parse (import, or a damaged row).
    #[error("bad memory record{}: {detail}", line.map(|l| format!(" at line {l}")).unwrap_or_default())]
    BadRecord {
        /// The line of a JSON Lines import.
        line: Option<usize>,
        /// What is wrong.
        detail: String,
    },
    /// Any other SQLite error.
    #[error("memory database: {0}")]
    Sqlite(#[from] rusqlite::Error),
    /// Reading or writing an export.
    #[error("memory export/import: {0}")]
    Io(#[from] std::io::Error),
}

/// Result with the memory [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
