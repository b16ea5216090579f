//! The error type of `sil-world`.

use std::path::PathBuf;

/// Errors of loading worlds (each names the file and, where there is one, the entry).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// A YAML file does not parse or does not have the expected shape.
    #[error("{path}: {detail}")]
    Yaml {
        /// The file.
        path: PathBuf,
        /// The parser's message (with line and column).
        detail: String,
    },
    /// A key (or a value of a closed set) that the file format does not have.
    #[error("{0}")]
    Unknown(Box<UnknownName>),
    /// An entry of a file is invalid.
    #[error("{path}: entry `{entry}`: {detail}")]
    Entry {
        /// The file.
        path: PathBuf,
        /// The entry (a place key, an object index, a field).
        entry: String,
        /// What is wrong with it.
        detail: String,
    },
    /// The occupancy image is malformed.
    #[error("{path}: {detail}")]
    Image {
        /// The image file.
        path: PathBuf,
        /// What is wrong with it.
        detail: String,
    },
    /// Bytes of an image, or a robot's occupancy grid, that cannot be read:
    /// the plain reason, which the caller puts in context (file or topic).
    #[error("{0}")]
    Malformed(String),
    /// A place of the world where navigation cannot end.
    #[error("{0}")]
    NoGoal(String),
    /// A world name is neither built in nor a loadable directory.
    #[error("unknown world `{0}`: not a built-in world (office) and not a world directory")]
    UnknownWorld(String),
    /// Writing a picture failed.
    #[error("cannot render {path}: {detail}")]
    Render {
        /// The output file.
        path: PathBuf,
        /// What went wrong.
        detail: String,
    },
}

/// An unknown key or value, where it is, and the nearest valid one.
#[derive(Debug, thiserror::Error)]
#[error(
    "{path}: `{name}`: unknown {what}{}, {hint}{}",
    in_context(context),
    at_location(location)
)]
pub struct UnknownName {
    /// The file.
    pub path: PathBuf,
    /// `key` or `value`.
    pub what: &'static str,
    /// The unknown key or value.
    pub name: String,
    /// Where in the file (a dotted path of keys; empty at the top level).
    pub context: String,
    /// The nearest valid name ("did you mean `x`?") or the valid names.
    pub hint: String,
    /// Line and column, when the parser gave them.
    pub location: Option<String>,
}

fn in_context(context: &str) -> String {
    if context.is_empty() {
        String::new()
    } else {
        format!(" in `{context}`")
    }
}

fn at_location(location: &Option<String>) -> String {
    location
        .as_deref()
        .map(|l| format!(" ({l})"))
        .unwrap_or_default()
}

/// [`Error::Malformed`] with `detail`.
pub(crate) fn malformed(detail: impl Into<String>) -> Error {
    Error::Malformed(detail.into())
}

impl Error {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }

    pub(crate) fn entry(
        path: impl Into<PathBuf>,
        entry: impl Into<String>,
        detail: impl Into<String>,
    ) -> Self {
        Self::Entry {
            path: path.into(),
            entry: entry.into(),
            detail: detail.into(),
        }
    }
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
