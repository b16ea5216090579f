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
    /// The PostgreSQL server cannot be reached, or the connection broke
    /// (a turn being written then may or may not have been stored).
    #[error("the memory server {url} is unavailable: {detail}")]
    Unavailable {
        /// The database, password hidden.
        url: String,
        /// Why.
        detail: String,
    },
    /// The PostgreSQL server refused a statement.
    #[error("memory database {url}: {detail}")]
    Postgres {
        /// The database, password hidden.
        url: String,
        /// The server's message and SQLSTATE.
        detail: String,
    },
    /// A PostgreSQL database with other tables than SIL's.
    #[error("the database {url} holds tables that are not SIL's memory; give SIL a database of its own (nothing was written)")]
    NotSilDatabase {
        /// The database, password hidden.
        url: String,
    },
    /// A PostgreSQL database without SIL's memory, where one must be.
    #[error("the database {url} holds no SIL memory (check the URL; nothing was created)")]
    NoPgMemory {
        /// The database, password hidden.
        url: String,
    },
    /// A PostgreSQL database written by a newer SIL.
    #[error("memory database {url} has schema version {found}; this build reads up to {supported} — upgrade SIL (nothing was written)")]
    NewerPgSchema {
        /// The database, password hidden.
        url: String,
        /// Its schema version.
        found: i64,
        /// The newest this build knows.
        supported: i64,
    },
    /// Another writer (a robot of the fleet) wrote the person's memory
    /// since this write was computed; nothing was written.
    #[error("the memory of {user:?} changed on another robot meanwhile (nothing was written)")]
    Stale {
        /// Whose memory.
        user: String,
    },
    /// A person's state written to a store that keeps none (it lives in
    /// the robot's state folder there).
    #[error("this memory store keeps no person state (it lives in the robot's state folder)")]
    NoPersonState,
    /// A user name, or a field of a record, that memory does not accept:
    /// the plain reason, which the caller puts in context.
    #[error("{0}")]
    Invalid(String),
    /// A PostgreSQL error inside a transaction (reported as
    /// [`Error::Postgres`] or [`Error::Unavailable`] once it ends).
    #[error("memory database: {0}")]
    Pg(#[from] postgres::Error),
    /// Any other SQLite error.
    #[error("memory database: {0}")]
    Sqlite(#[from] rusqlite::Error),
    /// Reading or writing an export.
    #[error("memory export/import: {0}")]
    Io(#[from] std::io::Error),
}

/// [`Error::Invalid`] with `detail`.
pub(crate) fn invalid(detail: impl Into<String>) -> Error {
    Error::Invalid(detail.into())
}

/// Result with the memory [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
