//! # sil-memory
//!
//! SIL's memory (paper §III-C): an episodic buffer of interactions whose
//! latents sit in one contiguous matrix, semantic memory distilled from it
//! per task type, taught procedures (alias → plan) and preferences
//! (word or condition → setting) and nicknames learned from interaction
//! (phrase → place, with evidence) with their history, belief-aware retrieval
//! (Eq. S with its softmax) and the max-similarity query behind C_ctx — one
//! user at a time, persisted through a [`MemoryStore`]: [`SqliteStore`]
//! (bundled SQLite, WAL, schema migrations, one transaction per turn),
//! [`PgStore`] (a PostgreSQL server a fleet of robots shares) or
//! [`InMemoryStore`]. Export and import as JSON Lines ([`export`], [`import`]).
//!
//! ```
//! use sil_memory::{InMemoryStore, Memory, MemoryConfig};
//! let memory = Memory::open(InMemoryStore::new(), "alice", MemoryConfig::default())?;
//! assert!(memory.is_empty());
//! # Ok::<(), sil_memory::Error>(())
//! ```

mod error;
mod jsonl;
mod learned;
mod matrix;
mod memory;
mod migrate;
mod person_state;
mod pg;
mod retrieval;
mod rows;
mod scan;
mod semantic;
mod sqlite;
mod store;
mod taught;

pub use error::{Error, Result};
pub use jsonl::{check_user, export, import, ImportOptions, ImportReport, MAX_FIELD, MAX_INPUT};
pub use learned::{LearnedName, Target};
pub use matrix::LatentMatrix;
pub use memory::{Memory, MemoryConfig, Teach, TripletIds};
pub use migrate::{migrate, MigrationReport};
pub use person_state::{PersonState, PersonStateWrite, PhiFiles, StateSaved};
pub use pg::{is_postgres_url, redacted, PgStore, PG_SCHEMA_VERSION};
pub use retrieval::{Query, RetrievalConfig, Retrieved};
pub use semantic::{ConvergencePeriod, Pattern, SemanticConfig, TaskPatterns};
pub use sqlite::{SqliteStore, SCHEMA_VERSION};
pub use store::{
    Committed, InMemoryStore, MemoryStore, Source, TaughtWrite, TurnWrite, UserData, THIS_TURN,
};
pub use taught::{normalize_key, Ended, Origin, PastDefinition, Taught, TaughtKind, TaughtTable};
