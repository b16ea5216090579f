//! [`SqliteStore`]: memory in one SQLite file (bundled SQLite), in WAL mode,
//! with a schema version table and forward-only migrations, one transaction
//! per turn and parameterised queries only.
//!
//! Durability: `synchronous = NORMAL` in WAL mode — a committed turn
//! survives the process being killed at any moment (the crash test in
//! `tests/crash.rs`); surviving a power cut as well needs
//! [`SqliteStore::set_full_sync`].
//!
//! A file that is not a SIL memory, is damaged, comes from a newer schema or
//! cannot be written is an error naming the file; it is never overwritten.

use crate::rows::{
    ended_of, ended_str, json, latent_blob, latent_of, origin_json, parse, record_of, taught_of,
    write_tables, write_turn, TaughtRow, TurnRows,
};
use crate::semantic::TaskPatterns;
use crate::store::{remap_sources, Committed, MemoryStore, TurnWrite, UserData};
use crate::taught::{PastDefinition, Taught, TaughtKind};
use crate::{Error, Result};
use rusqlite::{params, Connection, OpenFlags, OptionalExtension, Transaction};
use sil_core::{Episode, EpisodeId};
use std::path::{Path, PathBuf};

/// The newest schema this build writes.
pub const SCHEMA_VERSION: i64 = 3;

/// `MIGRATIONS[v]` takes a database from version `v` to `v + 1`.
const MIGRATIONS: &[&str] = &[
    r#"
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version (version) VALUES (0);
CREATE TABLE episodes (
    id        INTEGER PRIMARY KEY AUTOINCREMENT,
    user      TEXT    NOT NULL,
    ts_ms     INTEGER NOT NULL,
    task_type TEXT    NOT NULL,
    success   INTEGER NOT NULL,
    rho       REAL    NOT NULL,
    record    TEXT    NOT NULL,  -- the episode as JSON, latent left out
    latent    BLOB    NOT NULL   -- phi(x_i) as little-endian f32
);
CREATE INDEX episodes_by_user ON episodes (user, id);
CREATE TABLE semantic (
    user      TEXT NOT NULL,
    task_type TEXT NOT NULL,
    patterns  TEXT NOT NULL,
    PRIMARY KEY (user, task_type)
);
CREATE TABLE taught (
    user           TEXT    NOT NULL,
    kind           TEXT    NOT NULL,
    key            TEXT    NOT NULL,
    value          TEXT    NOT NULL,
    source_episode INTEGER,
    defined_ms     INTEGER NOT NULL,
    PRIMARY KEY (user, kind, key)
);
CREATE TABLE taught_history (
    id             INTEGER PRIMARY KEY AUTOINCREMENT,
    user           TEXT    NOT NULL,
    kind           TEXT    NOT NULL,
    key            TEXT    NOT NULL,
    value          TEXT    NOT NULL,
    source_episode INTEGER,
    defined_ms     INTEGER NOT NULL,
    ended_ms       INTEGER NOT NULL,
    ended          TEXT    NOT NULL
);
CREATE INDEX taught_history_by_user ON taught_history (user, kind, id);
"#,
    r#"
-- Schema 2: who made a definition, as JSON {"by": …, "said": …}.
ALTER TABLE taught ADD COLUMN origin TEXT;
ALTER TABLE taught_history ADD COLUMN origin TEXT;
"#,
    r#"
-- Schema 3: rows of kind 'learned' (nicknames learned from answered
-- questions and corrections, their evidence in the value), which builds of
-- schema 2 cannot read.
CREATE INDEX IF NOT EXISTS taught_by_kind ON taught (user, kind);
"#,
];

/// Memory persisted in a SQLite file.
#[derive(Debug)]
pub struct SqliteStore {
    conn: Connection,
    path: PathBuf,
}

fn classify(path: &Path, e: rusqlite::Error) -> Error {
    use rusqlite::ErrorCode as C;
    match e.sqlite_error_code() {
        Some(C::NotADatabase | C::DatabaseCorrupt) => Error::Corrupt {
            path: path.to_path_buf(),
            detail: e.to_string(),
        },
        Some(C::CannotOpen | C::ReadOnly | C::PermissionDenied | C::DiskFull) => {
            Error::NotWritable {
                path: path.to_path_buf(),
                detail: e.to_string(),
            }
        }
        _ => Error::Sqlite(e),
    }
}

impl SqliteStore {
    /// Opens (creating if missing) the memory database at `path`, migrating
    /// an older schema.
    pub fn open(path: &Path) -> Result<Self> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| Error::NotWritable {
                path: path.to_path_buf(),
                detail: format!("cannot create {}: {e}", dir.display()),
            })?;
        }
        Self::open_with(path, OpenFlags::SQLITE_OPEN_CREATE)
    }

    /// Opens the memory database at `path` for writing, refusing to create
    /// one (a mistyped path is an error, not a new empty memory).
    pub fn open_existing(path: &Path) -> Result<Self> {
        Self::must_exist(path)?;
        Self::open_with(path, OpenFlags::empty())
    }

    /// Opens the memory database at `path` only to read it: nothing is
    /// written, not even the journal mode, so a read-only file can be shown.
    /// A database of an older schema must be opened for writing once.
    pub fn open_read_only(path: &Path) -> Result<Self> {
        Self::must_exist(path)?;
        let bad = |e| classify(path, e);
        let conn = Connection::open_with_flags(
            path,
            OpenFlags::SQLITE_OPEN_READ_ONLY | OpenFlags::SQLITE_OPEN_NO_MUTEX,
        )
        .map_err(bad)?;
        conn.busy_timeout(std::time::Duration::from_secs(5))
            .map_err(bad)?;
        let store = Self {
            conn,
            path: path.to_path_buf(),
        };
        store.check_integrity()?;
        let found = store.schema_version()?;
        let path = path.to_path_buf();
        match found.cmp(&SCHEMA_VERSION) {
            std::cmp::Ordering::Equal => Ok(store),
            std::cmp::Ordering::Greater => Err(Error::NewerSchema {
                path,
                found,
                supported: SCHEMA_VERSION,
            }),
            std::cmp::Ordering::Less => Err(Error::OlderSchema {
                path,
                found,
                supported: SCHEMA_VERSION,
            }),
        }
    }

    fn must_exist(path: &Path) -> Result<()> {
        if !path.is_file() {
            return Err(Error::Missing {
                path: path.to_path_buf(),
            });
        }
        Ok(())
    }

    fn open_with(path: &Path, create: OpenFlags) -> Result<Self> {
        let bad = |e| classify(path, e);
        let conn = Connection::open_with_flags(
            path,
            OpenFlags::SQLITE_OPEN_READ_WRITE | create | OpenFlags::SQLITE_OPEN_NO_MUTEX,
        )
        .map_err(bad)?;
        if conn.is_readonly(rusqlite::MAIN_DB).map_err(bad)? {
            return Err(Error::NotWritable {
                path: path.to_path_buf(),
                detail: "the file is read-only".into(),
            });
        }
        conn.busy_timeout(std::time::Duration::from_secs(5))
            .map_err(bad)?;
        let mut store = Self {
            conn,
            path: path.to_path_buf(),
        };
        // A file that is corrupt or another program's database is refused
        // before anything is written to it (the journal mode included).
        store.check_integrity()?;
        store.schema_version()?;
        let mode: String = store
            .conn
            .query_row("PRAGMA journal_mode = WAL", [], |r| r.get(0))
            .map_err(bad)?;
        if !mode.eq_ignore_ascii_case("wal") {
            return Err(Error::NotWritable {
                path: path.to_path_buf(),
                detail: format!("cannot switch to WAL (journal mode {mode})"),
            });
        }
        store
            .conn
            .pragma_update(None, "synchronous", "NORMAL")
            .map_err(bad)?;
        store.migrate()?;
        Ok(store)
    }

    fn check_integrity(&self) -> Result<()> {
        let check: String = self
            .conn
            .query_row("PRAGMA quick_check", [], |r| r.get(0))
            .map_err(|e| classify(&self.path, e))?;
        if check != "ok" {
            return Err(Error::Corrupt {
                path: self.path.clone(),
                detail: check,
            });
        }
        Ok(())
    }

    /// The database file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// `synchronous = FULL`: every commit is synced to disk (power-cut safe, slower).
    pub fn set_full_sync(&self, full: bool) -> Result<()> {
        self.conn
            .pragma_update(None, "synchronous", if full { "FULL" } else { "NORMAL" })
            .map_err(|e| classify(&self.path, e))
    }

    /// The schema version of the open database.
    pub fn schema_version(&self) -> Result<i64> {
        let exists: Option<String> = self
            .conn
            .query_row(
                "SELECT name FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'",
                [],
                |r| r.get(0),
            )
            .optional()
            .map_err(|e| classify(&self.path, e))?;
        if exists.is_none() {
            let tables: i64 = self
                .conn
                .query_row("SELECT count(*) FROM sqlite_master", [], |r| r.get(0))
                .map_err(|e| classify(&self.path, e))?;
            if tables > 0 {
                return Err(Error::Corrupt {
                    path: self.path.clone(),
                    detail: "a SQLite database without SIL's schema_version table".into(),
                });
            }
            return Ok(0);
        }
        self.conn
            .query_row("SELECT version FROM schema_version", [], |r| r.get(0))
            .map_err(|e| classify(&self.path, e))
    }

    /// `PRAGMA integrity_check` — "ok" for a sound database.
    pub fn integrity_check(&self) -> Result<String> {
        self.conn
            .query_row("PRAGMA integrity_check", [], |r| r.get(0))
            .map_err(|e| classify(&self.path, e))
    }

    fn migrate(&mut self) -> Result<()> {
        let found = self.schema_version()?;
        if found > SCHEMA_VERSION {
            return Err(Error::NewerSchema {
                path: self.path.clone(),
                found,
                supported: SCHEMA_VERSION,
            });
        }
        for v in found..SCHEMA_VERSION {
            let path = self.path.clone();
            let bad = |e| classify(&path, e);
            let tx = self.conn.transaction().map_err(bad)?;
            tx.execute_batch(MIGRATIONS[v as usize]).map_err(bad)?;
            tx.execute("UPDATE schema_version SET version = ?1", params![v + 1])
                .map_err(bad)?;
            tx.commit().map_err(bad)?;
            tracing::info!(
                "memory database {} migrated to schema {}",
                path.display(),
                v + 1
            );
        }
        Ok(())
    }

    fn transaction(&mut self) -> Result<Transaction<'_>> {
        let path = self.path.clone();
        self.conn.transaction().map_err(|e| classify(&path, e))
    }
}

/// One turn's rows in a SQLite transaction.
struct Rows<'a, 'c>(&'a Transaction<'c>);

impl TurnRows for Rows<'_, '_> {
    fn insert_episode(
        &mut self,
        user: &str,
        e: &Episode,
        id: Option<EpisodeId>,
    ) -> Result<EpisodeId> {
        self.0.execute(
            "INSERT INTO episodes (id, user, ts_ms, task_type, success, rho, record, latent)
             VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
            params![
                id,
                user,
                e.timestamp_ms,
                e.task_type,
                e.success,
                f64::from(e.rho),
                record_of(e)?,
                latent_blob(&e.latent)
            ],
        )?;
        Ok(self.0.last_insert_rowid())
    }

    fn delete_episode(&mut self, user: &str, id: EpisodeId) -> Result<()> {
        self.0.execute(
            "DELETE FROM episodes WHERE user = ?1 AND id = ?2",
            params![user, id],
        )?;
        Ok(())
    }

    fn correct_episode(&mut self, user: &str, id: EpisodeId, e: &Episode) -> Result<()> {
        self.0.execute(
            "UPDATE episodes SET success = ?1, record = ?2 WHERE user = ?3 AND id = ?4",
            params![e.success, record_of(e)?, user, id],
        )?;
        Ok(())
    }

    fn put_semantic(&mut self, user: &str, task: &str, p: &TaskPatterns) -> Result<()> {
        self.0.execute(
            "INSERT OR REPLACE INTO semantic (user, task_type, patterns) VALUES (?1, ?2, ?3)",
            params![user, task, json(p)?],
        )?;
        Ok(())
    }

    fn put_taught(&mut self, user: &str, kind: TaughtKind, t: &Taught) -> Result<()> {
        self.0.execute(
            "INSERT OR REPLACE INTO taught (user, kind, key, value, source_episode, defined_ms, origin)
             VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
            params![
                user,
                kind.as_str(),
                t.key,
                json(&t.value)?,
                t.source_episode,
                t.defined_ms,
                origin_json(t)?
            ],
        )?;
        Ok(())
    }

    fn delete_taught(&mut self, user: &str, kind: TaughtKind, key: &str) -> Result<()> {
        self.0.execute(
            "DELETE FROM taught WHERE user = ?1 AND kind = ?2 AND key = ?3",
            params![user, kind.as_str(), key],
        )?;
        Ok(())
    }

    fn add_history(&mut self, user: &str, kind: TaughtKind, p: &PastDefinition) -> Result<()> {
        self.0.execute(
            "INSERT INTO taught_history (user, kind, key, value, source_episode, defined_ms, ended_ms, ended, origin)
             VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)",
            params![
                user,
                kind.as_str(),
                p.taught.key,
                json(&p.taught.value)?,
                p.taught.source_episode,
                p.taught.defined_ms,
                p.ended_ms,
                ended_str(p.ended),
                origin_json(&p.taught)?
            ],
        )?;
        Ok(())
    }
}

fn taught_row(r: &rusqlite::Row<'_>) -> rusqlite::Result<TaughtRow> {
    Ok((
        r.get(0)?,
        r.get(1)?,
        r.get(2)?,
        r.get(3)?,
        r.get(4)?,
        r.get(5)?,
    ))
}

impl MemoryStore for SqliteStore {
    fn load(&self, user: &str) -> Result<UserData> {
        let bad = |e| classify(&self.path, e);
        let mut data = UserData::default();
        let mut q = self
            .conn
            .prepare("SELECT id, record, latent FROM episodes WHERE user = ?1 ORDER BY id")
            .map_err(bad)?;
        let rows = q
            .query_map(params![user], |r| {
                Ok((
                    r.get::<_, i64>(0)?,
                    r.get::<_, String>(1)?,
                    r.get::<_, Vec<u8>>(2)?,
                ))
            })
            .map_err(bad)?;
        for row in rows {
            let (id, record, blob) = row.map_err(bad)?;
            let mut e: Episode = parse(&record, &format!("episode {id}"))?;
            e.latent = latent_of(&blob)?;
            data.episodes.push((id, e));
        }
        let mut q = self
            .conn
            .prepare("SELECT task_type, patterns FROM semantic WHERE user = ?1 ORDER BY task_type")
            .map_err(bad)?;
        let rows = q
            .query_map(params![user], |r| {
                Ok((r.get::<_, String>(0)?, r.get::<_, String>(1)?))
            })
            .map_err(bad)?;
        for row in rows {
            let (task, text) = row.map_err(bad)?;
            let p = parse(&text, &format!("semantic entry {task}"))?;
            data.semantic.insert(task, p);
        }
        let mut q = self
            .conn
            .prepare(
                "SELECT kind, key, value, source_episode, defined_ms, origin FROM taught
                 WHERE user = ?1 ORDER BY kind, key",
            )
            .map_err(bad)?;
        let rows = q.query_map(params![user], taught_row).map_err(bad)?;
        for row in rows {
            let (kind, taught) = taught_of(row.map_err(bad)?)?;
            data.table_mut(kind)
                .current
                .insert(taught.key.clone(), taught);
        }
        let mut q = self
            .conn
            .prepare(
                "SELECT kind, key, value, source_episode, defined_ms, origin, ended_ms, ended
                 FROM taught_history WHERE user = ?1 ORDER BY id",
            )
            .map_err(bad)?;
        let rows = q
            .query_map(params![user], |r| {
                Ok((taught_row(r)?, r.get::<_, i64>(6)?, r.get::<_, String>(7)?))
            })
            .map_err(bad)?;
        for row in rows {
            let (fields, ended_ms, ended) = row.map_err(bad)?;
            let (kind, taught) = taught_of(fields)?;
            data.table_mut(kind).history.push(PastDefinition {
                taught,
                ended_ms,
                ended: ended_of(&ended),
            });
        }
        Ok(data)
    }

    fn commit(&mut self, user: &str, turn: &TurnWrite) -> Result<Committed> {
        let path = self.path.clone();
        let tx = self.transaction()?;
        let id = write_turn(&mut Rows(&tx), user, turn).map_err(|e| match e {
            Error::Sqlite(e) => classify(&path, e),
            other => other,
        })?;
        tx.commit().map_err(|e| classify(&path, e))?;
        Ok(Committed { id, revision: None })
    }

    fn revision(&self, _user: &str) -> Result<Option<i64>> {
        // A person's memory in a file has one writer: the process holding
        // the person's lock.
        Ok(None)
    }

    fn users(&self) -> Result<Vec<String>> {
        let bad = |e| classify(&self.path, e);
        let mut q = self
            .conn
            .prepare(
                "SELECT user FROM episodes UNION SELECT user FROM semantic
                 UNION SELECT user FROM taught UNION SELECT user FROM taught_history ORDER BY 1",
            )
            .map_err(bad)?;
        let rows = q.query_map([], |r| r.get::<_, String>(0)).map_err(bad)?;
        rows.map(|r| r.map_err(bad)).collect()
    }

    fn delete_user(&mut self, user: &str) -> Result<()> {
        let path = self.path.clone();
        let bad = |e| classify(&path, e);
        let tx = self.transaction()?;
        for table in crate::rows::PERSON_TABLES {
            tx.execute(
                &format!("DELETE FROM {table} WHERE user = ?1"),
                params![user],
            )
            .map_err(bad)?;
        }
        tx.commit().map_err(bad)
    }

    fn import_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        if !self.load(user)?.is_empty() {
            return Err(Error::BadRecord {
                line: None,
                detail: format!("user {user:?} already has memory; forget it first"),
            });
        }
        let path = self.path.clone();
        let bad = |e| classify(&path, e);
        let tx = self.transaction()?;
        let mut rows = Rows(&tx);
        let mut fresh = Vec::with_capacity(data.episodes.len());
        for (_, e) in &data.episodes {
            fresh.push(rows.insert_episode(user, e, None)?);
        }
        write_tables(&mut rows, user, &remap_sources(data, &fresh))?;
        tx.commit().map_err(bad)
    }

    fn restore_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        let path = self.path.clone();
        let bad = |e| classify(&path, e);
        let tx = self.transaction()?;
        let mut rows = Rows(&tx);
        for (id, e) in &data.episodes {
            rows.insert_episode(user, e, Some(*id))?;
        }
        write_tables(&mut rows, user, data)?;
        tx.commit().map_err(bad)
    }
}
