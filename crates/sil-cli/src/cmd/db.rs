//! `--db` / `SIL_DB`: where memory lives — a SQLite file (the default,
//! `$SIL_HOME/memory.sqlite`, one robot) or a PostgreSQL database named by
//! its URL (`postgres://…`, a fleet sharing one memory).

use anyhow::{Context, Result};
use sil_memory::{MemoryStore, PgStore, SqliteStore};
use std::path::PathBuf;

/// A memory database.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Db {
    /// A SQLite file.
    File(PathBuf),
    /// A PostgreSQL database.
    Postgres(String),
}

/// A boxed store of either kind.
pub type Store = Box<dyn MemoryStore + Send>;

impl Db {
    /// `--db` as given (or `SIL_DB`), else `$SIL_HOME/memory.sqlite`.
    pub fn from_arg(arg: Option<&str>) -> Result<Self> {
        Ok(match arg {
            Some(s) if sil_memory::is_postgres_url(s) => Db::Postgres(s.to_string()),
            Some(s) if s.starts_with("sqlite:") => Db::File(PathBuf::from(&s["sqlite:".len()..])),
            Some(s) => Db::File(PathBuf::from(s)),
            None => Db::File(sil_models::sil_home()?.join("memory.sqlite")),
        })
    }

    /// Where it is, for messages (a password hidden).
    pub fn describe(&self) -> String {
        match self {
            Db::File(p) => p.display().to_string(),
            Db::Postgres(url) => sil_memory::redacted(url),
        }
    }

    /// Opens it for an agent, creating it where there is none.
    pub fn open(&self) -> Result<Store> {
        Ok(match self {
            Db::File(p) => {
                if !p.exists() {
                    eprintln!("creating a new memory database at {}", p.display());
                }
                Box::new(
                    SqliteStore::open(p)
                        .with_context(|| format!("opening the memory database {}", p.display()))?,
                )
            }
            Db::Postgres(url) => Box::new(PgStore::open(url)?),
        })
    }

    /// Opens it to change it; it must hold a memory already.
    pub fn open_existing(&self) -> Result<Store> {
        Ok(match self {
            Db::File(p) => Box::new(SqliteStore::open_existing(p)?),
            Db::Postgres(url) => Box::new(PgStore::open_existing(url)?),
        })
    }

    /// Opens it only to read (a read-only SQLite file is fine).
    pub fn open_to_read(&self) -> Result<Store> {
        Ok(match self {
            Db::File(p) => Box::new(SqliteStore::open_read_only(p)?),
            Db::Postgres(url) => Box::new(PgStore::open_existing(url)?),
        })
    }

    /// Whether there is nothing at all yet (a SQLite file not created).
    pub fn is_missing(&self) -> bool {
        matches!(self, Db::File(p) if !p.exists())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn urls_are_postgres_and_anything_else_a_file() {
        assert_eq!(
            Db::from_arg(Some("postgres://sil@db/sil")).unwrap(),
            Db::Postgres("postgres://sil@db/sil".into())
        );
        assert_eq!(
            Db::from_arg(Some("fleet.sqlite")).unwrap(),
            Db::File("fleet.sqlite".into())
        );
        assert_eq!(
            Db::from_arg(Some("sqlite:/tmp/m.sqlite")).unwrap(),
            Db::File("/tmp/m.sqlite".into())
        );
        assert_eq!(
            Db::Postgres("postgresql://sil:pw@db/sil".into()).describe(),
            "postgresql://sil:***@db/sil"
        );
    }
}
