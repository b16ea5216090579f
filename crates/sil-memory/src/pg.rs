//! [`PgStore`]: memory on a PostgreSQL server, shared by a fleet — every
//! robot that serves a person reads and writes the same rows, so what the
//! person taught one robot the next one knows.
//!
//! The same tables as [`crate::SqliteStore`] (the person's column is
//! `person`: `user` is a reserved word in PostgreSQL), a schema version
//! table and forward-only migrations applied at start under an advisory
//! lock (two robots starting at once migrate once), one transaction per
//! turn, parameterised queries only. A load reads one snapshot (repeatable
//! read), so a turn committed by another robot meanwhile is seen whole or
//! not at all.
//!
//! Client: the synchronous `postgres` crate (tokio-postgres underneath):
//! the agent runs a turn on a thread of its own and its [`MemoryStore`] is
//! synchronous, so an async client (sqlx) would only add a runtime to every
//! agent. Connections are plain TCP or a Unix socket (`host=/run/…`); TLS is
//! not built in.
//!
//! Every statement a turn runs is prepared once per connection and kept
//! (a cached [`Statement`]): a query is then one round trip to the server
//! instead of two (parse, then execute), and a read of one row (the
//! person's revision, asked at every turn) runs without a transaction of
//! its own. On a loaded machine each round trip also waits for the server
//! and the robot to be scheduled, so the round trips are what a turn's
//! memory calls cost.
//!
//! A connection the server closed (a restart, a network cut) is reopened at
//! the next call; a write whose connection broke is an error, never retried
//! blindly (whether it committed is then unknown to the client — the
//! turn's episode id tells on the next load).

use crate::person_state::{PersonState, PersonStateWrite, PhiFiles, StateSaved};
use crate::rows::{
    ended_of, ended_str, json, latent_blob, latent_of, origin_json, parse, record_of, taught_of,
    write_tables, write_turn, TurnRows,
};
use crate::semantic::TaskPatterns;
use crate::store::{remap_sources, Committed, MemoryStore, TurnWrite, UserData};
use crate::taught::{PastDefinition, Taught, TaughtKind};
use crate::{Error, Result};
use postgres::types::ToSql;
use postgres::{Client, IsolationLevel, NoTls, Row, Statement, Transaction};
use sil_core::{Episode, EpisodeId};
use std::collections::HashMap;
use std::sync::{Mutex, MutexGuard};

/// The newest schema this build writes.
pub const PG_SCHEMA_VERSION: i64 = 5;

/// `MIGRATIONS[v]` takes a database from version `v` to `v + 1`.
const MIGRATIONS: &[&str] = &[
    r#"
CREATE TABLE sil_schema (version BIGINT NOT NULL);
INSERT INTO sil_schema (version) VALUES (0);
CREATE TABLE episodes (
    id        BIGSERIAL PRIMARY KEY,
    person    TEXT             NOT NULL,
    ts_ms     BIGINT           NOT NULL,
    task_type TEXT             NOT NULL,
    success   BOOLEAN          NOT NULL,
    rho       DOUBLE PRECISION NOT NULL,
    record    TEXT             NOT NULL,  -- the episode as JSON, latent left out
    latent    BYTEA            NOT NULL   -- phi(x_i) as little-endian f32
);
CREATE INDEX episodes_by_person ON episodes (person, id);
CREATE TABLE semantic (
    person    TEXT NOT NULL,
    task_type TEXT NOT NULL,
    patterns  TEXT NOT NULL,
    PRIMARY KEY (person, task_type)
);
CREATE TABLE taught (
    person         TEXT   NOT NULL,
    kind           TEXT   NOT NULL,
    key            TEXT   NOT NULL,
    value          TEXT   NOT NULL,
    source_episode BIGINT,
    defined_ms     BIGINT NOT NULL,
    origin         TEXT,
    PRIMARY KEY (person, kind, key)
);
CREATE TABLE taught_history (
    id             BIGSERIAL PRIMARY KEY,
    person         TEXT   NOT NULL,
    kind           TEXT   NOT NULL,
    key            TEXT   NOT NULL,
    value          TEXT   NOT NULL,
    source_episode BIGINT,
    defined_ms     BIGINT NOT NULL,
    ended_ms       BIGINT NOT NULL,
    ended          TEXT   NOT NULL CHECK (ended IN ('redefined', 'forgotten')),
    origin         TEXT
);
CREATE INDEX taught_history_by_person ON taught_history (person, kind, id);
"#,
    r#"
-- Schema 2: a revision per person, raised by every write of their memory,
-- so that a robot sees at the start of a turn whether another robot wrote.
CREATE TABLE revisions (
    person   TEXT   PRIMARY KEY,
    revision BIGINT NOT NULL
);
"#,
    r#"
-- Schema 3: each person's session state and phi's newest checkpoint, so
-- that any robot resumes them; a version per person orders the writers.
CREATE TABLE person_state (
    person       TEXT   PRIMARY KEY,
    version      BIGINT NOT NULL,
    session      TEXT   NOT NULL,  -- the agent's session state as JSON
    phi_name     TEXT,             -- the checkpoint's stem (phi-<step>)
    phi_manifest BYTEA,
    phi_tensors  BYTEA,
    saved_ms     BIGINT NOT NULL,
    saved_by     TEXT   NOT NULL,
    CHECK ((phi_name IS NULL) = (phi_manifest IS NULL) AND (phi_name IS NULL) = (phi_tensors IS NULL))
);
"#,
    r#"
-- Schema 4: forgetting a person leaves a tombstone (forgotten_ms set, the
-- session empty, no checkpoint) in place of their state, so that a robot
-- still holding the person's folder forgets it too instead of storing it
-- again.
ALTER TABLE person_state ADD COLUMN forgotten_ms BIGINT;
ALTER TABLE person_state ADD CHECK (forgotten_ms IS NULL OR (session = '' AND phi_name IS NULL));
"#,
    r#"
-- Schema 5: the person's revision at which each episode and semantic entry
-- was last written, stamped by the server (every write raises the revision
-- first), so that a robot holding the memory reads again only the rows
-- written since it read (and the ids of the rest, to see what went).
-- Rows from before this schema carry 0.
ALTER TABLE episodes ADD COLUMN revision BIGINT NOT NULL DEFAULT 0;
ALTER TABLE semantic ADD COLUMN revision BIGINT NOT NULL DEFAULT 0;
CREATE FUNCTION sil_stamp_revision() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    NEW.revision := COALESCE((SELECT r.revision FROM revisions r WHERE r.person = NEW.person), 0);
    RETURN NEW;
END
$$;
CREATE TRIGGER episodes_revision BEFORE INSERT OR UPDATE ON episodes
    FOR EACH ROW EXECUTE FUNCTION sil_stamp_revision();
CREATE TRIGGER semantic_revision BEFORE INSERT OR UPDATE ON semantic
    FOR EACH ROW EXECUTE FUNCTION sil_stamp_revision();
"#,
];

/// The advisory lock key under which migrations run ("SILm").
const MIGRATION_LOCK: i64 = 0x5349_4c6d;

/// Statements prepared on one connection, by their text.
type Prepared = HashMap<&'static str, Statement>;

/// A connection and the statements prepared on it.
struct Connection {
    client: Client,
    prepared: Prepared,
}

/// Prepares `sql` on the connection the first time; the statement after.
fn prepared<'p>(
    prepared: &'p mut Prepared,
    sql: &'static str,
    prepare: impl FnOnce(&str) -> std::result::Result<Statement, postgres::Error>,
) -> Result<&'p Statement> {
    if !prepared.contains_key(sql) {
        let statement = prepare(sql)?;
        prepared.insert(sql, statement);
    }
    Ok(&prepared[sql])
}

/// One transaction, with the connection's prepared statements.
struct Tx<'a, 'c> {
    tx: &'a mut Transaction<'c>,
    prepared: &'a mut Prepared,
}

impl Tx<'_, '_> {
    /// The statement of `sql`, prepared on this connection once.
    fn statement(&mut self, sql: &'static str) -> Result<Statement> {
        let tx = &mut *self.tx;
        Ok(prepared(self.prepared, sql, |q| tx.prepare(q))?.clone())
    }

    fn query(&mut self, sql: &'static str, params: &[&(dyn ToSql + Sync)]) -> Result<Vec<Row>> {
        let st = self.statement(sql)?;
        Ok(self.tx.query(&st, params)?)
    }

    fn query_one(&mut self, sql: &'static str, params: &[&(dyn ToSql + Sync)]) -> Result<Row> {
        let st = self.statement(sql)?;
        Ok(self.tx.query_one(&st, params)?)
    }

    fn query_opt(
        &mut self,
        sql: &'static str,
        params: &[&(dyn ToSql + Sync)],
    ) -> Result<Option<Row>> {
        let st = self.statement(sql)?;
        Ok(self.tx.query_opt(&st, params)?)
    }

    fn execute(&mut self, sql: &'static str, params: &[&(dyn ToSql + Sync)]) -> Result<u64> {
        let st = self.statement(sql)?;
        Ok(self.tx.execute(&st, params)?)
    }
}

/// Memory on a PostgreSQL server.
pub struct PgStore {
    client: Mutex<Option<Connection>>,
    url: String,
    shown: String,
}

impl std::fmt::Debug for PgStore {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PgStore").field("url", &self.shown).finish()
    }
}

/// `url` with its password replaced by `***`, for messages.
pub fn redacted(url: &str) -> String {
    let Some((scheme, rest)) = url.split_once("://") else {
        return url.to_string();
    };
    let (auth, host) = match rest.rsplit_once('@') {
        Some(parts) => parts,
        None => return url.to_string(),
    };
    match auth.split_once(':') {
        Some((user, _)) => format!("{scheme}://{user}:***@{host}"),
        None => url.to_string(),
    }
}

/// Whether `spec` names a PostgreSQL database (`postgres://` or
/// `postgresql://`).
pub fn is_postgres_url(spec: &str) -> bool {
    spec.starts_with("postgres://") || spec.starts_with("postgresql://")
}

fn unavailable(shown: &str, e: &postgres::Error) -> Error {
    Error::Unavailable {
        url: shown.to_string(),
        detail: describe(e),
    }
}

/// The server's message where there is one (postgres::Error's Display
/// says only "db error").
fn describe(e: &postgres::Error) -> String {
    match e.as_db_error() {
        Some(db) => format!("{} ({})", db.message(), db.code().code()),
        None => e.to_string(),
    }
}

/// Raises `person`'s revision (their first write: 1); returns it. The row
/// lock also orders two robots' writes of one person.
fn bump(tx: &mut Tx<'_, '_>, person: &str) -> Result<i64> {
    Ok(tx
        .query_one(
            "INSERT INTO revisions (person, revision) VALUES ($1, 1)
             ON CONFLICT (person) DO UPDATE SET revision = revisions.revision + 1
             RETURNING revision",
            &[&person],
        )?
        .get(0))
}

/// Whether `e` says the server is gone or going: a closed connection, a
/// failure to talk to it (an I/O error underneath), or SQLSTATE class 08
/// "connection exception" or 57 "operator intervention" (a shutdown, a
/// restart).
fn server_gone(e: &postgres::Error) -> bool {
    if e.is_closed() {
        return true;
    }
    match e.as_db_error() {
        None => std::error::Error::source(e).is_some_and(|s| s.is::<std::io::Error>()),
        Some(db) => {
            let code = db.code().code();
            code.starts_with("08") || code.starts_with("57")
        }
    }
}

fn db(shown: &str, e: postgres::Error) -> Error {
    if server_gone(&e) {
        unavailable(shown, &e)
    } else {
        Error::Postgres {
            url: shown.to_string(),
            detail: describe(&e),
        }
    }
}

impl PgStore {
    /// Connects to the database at `url` (`postgres://user:pw@host:port/db`),
    /// creating SIL's tables in an empty database and migrating an older
    /// schema. A database holding other tables but not SIL's, or SIL's
    /// tables of a newer schema, is refused untouched.
    pub fn open(url: &str) -> Result<Self> {
        let store = Self::unconnected(url);
        store.migrate()?;
        Ok(store)
    }

    /// The store of `url`, not connected yet.
    fn unconnected(url: &str) -> Self {
        Self {
            client: Mutex::new(None),
            url: url.to_string(),
            shown: redacted(url),
        }
    }

    /// Connects to SIL's memory at `url`, which must hold it already (a
    /// mistyped database is an error, not a new empty memory); an older
    /// schema is migrated.
    pub fn open_existing(url: &str) -> Result<Self> {
        let store = Self::unconnected(url);
        if store.schema_version()? == 0 {
            return Err(Error::NoPgMemory { url: store.shown });
        }
        store.migrate()?;
        Ok(store)
    }

    /// The connection, made (again, when the server closed it: the
    /// statements prepared on the old one are gone with it).
    fn connection(&self) -> Result<MutexGuard<'_, Option<Connection>>> {
        let mut guard = self.client.lock().unwrap_or_else(|e| e.into_inner());
        if guard.as_ref().is_none_or(|c| c.client.is_closed()) {
            let client =
                Client::connect(&self.url, NoTls).map_err(|e| unavailable(&self.shown, &e))?;
            *guard = Some(Connection {
                client,
                prepared: Prepared::new(),
            });
        }
        Ok(guard)
    }

    /// The server's error of `e` as this store's.
    fn classified(&self, e: Error) -> Error {
        match e {
            Error::Pg(e) => db(&self.shown, e),
            other => other,
        }
    }

    /// Runs `f` in one transaction of `level`, committed when it returns Ok.
    fn in_transaction<T>(
        &self,
        level: IsolationLevel,
        read_only: bool,
        f: impl FnOnce(&mut Tx<'_, '_>) -> Result<T>,
    ) -> Result<T> {
        let mut guard = self.connection()?;
        let shown = self.shown.clone();
        let conn = guard.as_mut().ok_or_else(|| Error::Unavailable {
            url: shown.clone(),
            detail: "not connected".into(),
        })?;
        let mut tx = conn
            .client
            .build_transaction()
            .isolation_level(level)
            .read_only(read_only)
            .start()
            .map_err(|e| db(&shown, e))?;
        let out = f(&mut Tx {
            tx: &mut tx,
            prepared: &mut conn.prepared,
        })
        .map_err(|e| self.classified(e))?;
        tx.commit().map_err(|e| db(&shown, e))?;
        Ok(out)
    }

    /// Runs one statement of one row at most on its own (atomic without a
    /// transaction around it: one round trip).
    fn query_opt(&self, sql: &'static str, params: &[&(dyn ToSql + Sync)]) -> Result<Option<Row>> {
        let mut guard = self.connection()?;
        let conn = guard.as_mut().ok_or_else(|| Error::Unavailable {
            url: self.shown.clone(),
            detail: "not connected".into(),
        })?;
        let client = &mut conn.client;
        let run = prepared(&mut conn.prepared, sql, |q| client.prepare(q))
            .and_then(|st| Ok(client.query_opt(st, params)?));
        run.map_err(|e| self.classified(e))
    }

    /// The schema version of the database (0: none of SIL's tables yet).
    pub fn schema_version(&self) -> Result<i64> {
        let shown = self.shown.clone();
        self.in_transaction(IsolationLevel::ReadCommitted, true, |tx| {
            version_in(tx, &shown)
        })
    }

    fn migrate(&self) -> Result<()> {
        let shown = self.shown.clone();
        self.in_transaction(IsolationLevel::ReadCommitted, false, |tx| {
            tx.tx
                .execute("SELECT pg_advisory_xact_lock($1)", &[&MIGRATION_LOCK])?;
            let found = version_in(tx, &shown)?;
            if found > PG_SCHEMA_VERSION {
                return Err(Error::NewerPgSchema {
                    url: shown.clone(),
                    found,
                    supported: PG_SCHEMA_VERSION,
                });
            }
            for v in found..PG_SCHEMA_VERSION {
                tx.tx.batch_execute(MIGRATIONS[v as usize])?;
                tx.tx
                    .execute("UPDATE sil_schema SET version = $1", &[&(v + 1)])?;
                tracing::info!("memory database {shown} migrated to schema {}", v + 1);
            }
            Ok(())
        })
    }

    /// Row counts per table and the number of rows that name an episode
    /// that is not there (0 for a sound memory): `(table, rows)` and the
    /// dangling references.
    pub fn census(&self) -> Result<(Vec<(String, i64)>, i64)> {
        self.in_transaction(IsolationLevel::RepeatableRead, true, |tx| {
            let mut counts = Vec::new();
            for table in crate::rows::PERSON_TABLES {
                let n: i64 = tx
                    .tx
                    .query_one(&format!("SELECT count(*) FROM {table}"), &[])?
                    .get(0);
                counts.push((table.to_string(), n));
            }
            let dangling: i64 = tx
                .query_one(
                    "SELECT count(*) FROM taught t WHERE t.source_episode IS NOT NULL
                     AND NOT EXISTS (SELECT 1 FROM episodes e WHERE e.id = t.source_episode)",
                    &[],
                )?
                .get(0);
            Ok((counts, dangling))
        })
    }
}

/// The schema version seen by `tx`.
fn version_in(tx: &mut Tx<'_, '_>, shown: &str) -> Result<i64> {
    let ours: bool = tx
        .query_one("SELECT to_regclass('sil_schema') IS NOT NULL", &[])?
        .get(0);
    if ours {
        return Ok(tx.query_one("SELECT version FROM sil_schema", &[])?.get(0));
    }
    let tables: i64 = tx
        .query_one(
            "SELECT count(*) FROM information_schema.tables
             WHERE table_schema = current_schema()",
            &[],
        )?
        .get(0);
    if tables > 0 {
        return Err(Error::NotSilDatabase {
            url: shown.to_string(),
        });
    }
    Ok(0)
}

/// One turn's rows in a PostgreSQL transaction.
struct Rows<'t, 'a, 'c>(&'t mut Tx<'a, 'c>);

impl TurnRows for Rows<'_, '_, '_> {
    fn insert_episode(
        &mut self,
        person: &str,
        e: &Episode,
        id: Option<EpisodeId>,
    ) -> Result<EpisodeId> {
        let row = self.0.query_one(
            "INSERT INTO episodes (id, person, ts_ms, task_type, success, rho, record, latent)
             VALUES (COALESCE($1, nextval(pg_get_serial_sequence('episodes', 'id'))),
                     $2, $3, $4, $5, $6, $7, $8) RETURNING id",
            &[
                &id,
                &person,
                &e.timestamp_ms,
                &e.task_type,
                &e.success,
                &f64::from(e.rho),
                &record_of(e)?,
                &latent_blob(&e.latent),
            ],
        )?;
        Ok(row.get(0))
    }

    fn delete_episode(&mut self, person: &str, id: EpisodeId) -> Result<()> {
        self.0.execute(
            "DELETE FROM episodes WHERE person = $1 AND id = $2",
            &[&person, &id],
        )?;
        Ok(())
    }

    fn correct_episode(&mut self, person: &str, id: EpisodeId, e: &Episode) -> Result<()> {
        self.0.execute(
            "UPDATE episodes SET success = $1, record = $2 WHERE person = $3 AND id = $4",
            &[&e.success, &record_of(e)?, &person, &id],
        )?;
        Ok(())
    }

    fn put_semantic(&mut self, person: &str, task: &str, p: &TaskPatterns) -> Result<()> {
        self.0.execute(
            "INSERT INTO semantic (person, task_type, patterns) VALUES ($1, $2, $3)
             ON CONFLICT (person, task_type) DO UPDATE SET patterns = EXCLUDED.patterns",
            &[&person, &task, &json(p)?],
        )?;
        Ok(())
    }

    fn put_taught(&mut self, person: &str, kind: TaughtKind, t: &Taught) -> Result<()> {
        self.0.execute(
            "INSERT INTO taught (person, kind, key, value, source_episode, defined_ms, origin)
             VALUES ($1, $2, $3, $4, $5, $6, $7)
             ON CONFLICT (person, kind, key) DO UPDATE SET value = EXCLUDED.value,
               source_episode = EXCLUDED.source_episode, defined_ms = EXCLUDED.defined_ms,
               origin = EXCLUDED.origin",
            &[
                &person,
                &kind.as_str(),
                &t.key,
                &json(&t.value)?,
                &t.source_episode,
                &t.defined_ms,
                &origin_json(t)?,
            ],
        )?;
        Ok(())
    }

    fn delete_taught(&mut self, person: &str, kind: TaughtKind, key: &str) -> Result<()> {
        self.0.execute(
            "DELETE FROM taught WHERE person = $1 AND kind = $2 AND key = $3",
            &[&person, &kind.as_str(), &key],
        )?;
        Ok(())
    }

    fn add_history(&mut self, person: &str, kind: TaughtKind, p: &PastDefinition) -> Result<()> {
        self.0.execute(
            "INSERT INTO taught_history
             (person, kind, key, value, source_episode, defined_ms, ended_ms, ended, origin)
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9)",
            &[
                &person,
                &kind.as_str(),
                &p.taught.key,
                &json(&p.taught.value)?,
                &p.taught.source_episode,
                &p.taught.defined_ms,
                &p.ended_ms,
                &ended_str(p.ended),
                &origin_json(&p.taught)?,
            ],
        )?;
        Ok(())
    }
}

/// A taught row's first six columns read back.
fn taught_in(row: &postgres::Row) -> Result<(TaughtKind, Taught)> {
    taught_of((
        row.get(0),
        row.get(1),
        row.get(2),
        row.get(3),
        row.get(4),
        row.get(5),
    ))
}

/// The person's revision, as `tx` sees it (0 before their first write).
fn revision_in(tx: &mut Tx<'_, '_>, person: &str) -> Result<i64> {
    let row = tx.query_opt(REVISION, &[&person])?;
    Ok(row.map_or(0, |r| r.get(0)))
}

/// The query of a person's revision.
const REVISION: &str = "SELECT revision FROM revisions WHERE person = $1";

/// What a robot holds of a person's memory: exact as stored at revision
/// `basis`, apart from rows written after it (its own writes since, read
/// again).
#[derive(Clone, Copy)]
struct Held<'a> {
    basis: i64,
    data: &'a UserData,
}

/// An episode's row (`id, record, latent`).
fn episode_in(row: &Row) -> Result<(EpisodeId, Episode)> {
    let id: i64 = row.get(0);
    let record: String = row.get(1);
    let blob: Vec<u8> = row.get(2);
    let mut e: Episode = parse(&record, &format!("episode {id}"))?;
    e.latent = latent_of(&blob)?;
    Ok((id, e))
}

/// A semantic entry's row (`task_type, patterns`).
fn semantic_in(row: &Row) -> Result<(String, TaskPatterns)> {
    let task: String = row.get(0);
    let text: String = row.get(1);
    let p = parse(&text, &format!("semantic entry {task}"))?;
    Ok((task, p))
}

/// The person's episodes, oldest first. With `held`, only the rows it
/// lacks or that were written after its basis are read whole; the rest
/// are taken from it (a row's revision is stamped by the server, schema 5).
fn episodes_in(
    tx: &mut Tx<'_, '_>,
    person: &str,
    held: Option<Held<'_>>,
) -> Result<Vec<(EpisodeId, Episode)>> {
    let Some(held) = held else {
        let rows = tx.query(
            "SELECT id, record, latent FROM episodes WHERE person = $1 ORDER BY id",
            &[&person],
        )?;
        return rows.iter().map(episode_in).collect();
    };
    let mut kept: HashMap<EpisodeId, &Episode> =
        held.data.episodes.iter().map(|(i, e)| (*i, e)).collect();
    let stored = tx.query(
        "SELECT id, revision FROM episodes WHERE person = $1 ORDER BY id",
        &[&person],
    )?;
    let ids: Vec<EpisodeId> = stored.iter().map(|r| r.get(0)).collect();
    let wanted: Vec<EpisodeId> = stored
        .iter()
        .filter(|r| r.get::<_, i64>(1) > held.basis || !kept.contains_key(&r.get(0)))
        .map(|r| r.get(0))
        .collect();
    let mut read: HashMap<EpisodeId, Episode> = HashMap::new();
    if !wanted.is_empty() {
        for row in tx.query(
            "SELECT id, record, latent FROM episodes WHERE person = $1 AND id = ANY($2)",
            &[&person, &wanted],
        )? {
            let (id, e) = episode_in(&row)?;
            read.insert(id, e);
        }
    }
    ids.into_iter()
        .map(
            |id| match read.remove(&id).or_else(|| kept.remove(&id).cloned()) {
                Some(e) => Ok((id, e)),
                // Stored, wanted, and not read in the same snapshot: cannot be.
                None => Err(Error::BadRecord {
                    line: None,
                    detail: format!("episode {id} of {person:?} vanished while read"),
                }),
            },
        )
        .collect()
}

/// The person's semantic entries; with `held`, as [`episodes_in`].
fn semantics_in(
    tx: &mut Tx<'_, '_>,
    person: &str,
    held: Option<Held<'_>>,
) -> Result<std::collections::BTreeMap<String, TaskPatterns>> {
    let Some(held) = held else {
        let rows = tx.query(
            "SELECT task_type, patterns FROM semantic WHERE person = $1",
            &[&person],
        )?;
        return rows.iter().map(semantic_in).collect();
    };
    let stored = tx.query(
        "SELECT task_type, revision FROM semantic WHERE person = $1",
        &[&person],
    )?;
    let mut out = std::collections::BTreeMap::new();
    let mut wanted: Vec<String> = Vec::new();
    for r in &stored {
        let task: String = r.get(0);
        match held.data.semantic.get(&task) {
            Some(p) if r.get::<_, i64>(1) <= held.basis => {
                out.insert(task, p.clone());
            }
            _ => wanted.push(task),
        }
    }
    if !wanted.is_empty() {
        for row in tx.query(
            "SELECT task_type, patterns FROM semantic WHERE person = $1 AND task_type = ANY($2)",
            &[&person, &wanted],
        )? {
            let (task, p) = semantic_in(&row)?;
            out.insert(task, p);
        }
    }
    Ok(out)
}

/// The person's memory; with `held`, only what changed is read whole.
/// What they taught is small and always read.
fn load_in(tx: &mut Tx<'_, '_>, person: &str, held: Option<Held<'_>>) -> Result<UserData> {
    let mut data = UserData {
        episodes: episodes_in(tx, person, held)?,
        semantic: semantics_in(tx, person, held)?,
        ..UserData::default()
    };
    for row in tx.query(
        "SELECT kind, key, value, source_episode, defined_ms, origin FROM taught
         WHERE person = $1 ORDER BY kind, key",
        &[&person],
    )? {
        let (kind, taught) = taught_in(&row)?;
        data.table_mut(kind)
            .current
            .insert(taught.key.clone(), taught);
    }
    for row in tx.query(
        "SELECT kind, key, value, source_episode, defined_ms, origin, ended_ms, ended
         FROM taught_history WHERE person = $1 ORDER BY id",
        &[&person],
    )? {
        let (kind, taught) = taught_in(&row)?;
        let ended_ms: i64 = row.get(6);
        let ended: String = row.get(7);
        data.table_mut(kind).history.push(PastDefinition {
            taught,
            ended_ms,
            ended: ended_of(&ended),
        });
    }
    Ok(data)
}

impl MemoryStore for PgStore {
    fn load(&self, user: &str) -> Result<UserData> {
        self.in_transaction(IsolationLevel::RepeatableRead, true, |tx| {
            load_in(tx, user, None)
        })
    }

    fn load_since(
        &self,
        user: &str,
        held: Option<(i64, &UserData)>,
    ) -> Result<(Option<i64>, UserData)> {
        // One snapshot: the memory is exactly the revision read with it.
        let held = held.map(|(basis, data)| Held { basis, data });
        self.in_transaction(IsolationLevel::RepeatableRead, true, |tx| {
            let revision = revision_in(tx, user)?;
            Ok((Some(revision), load_in(tx, user, held)?))
        })
    }

    fn commit(&mut self, user: &str, turn: &TurnWrite) -> Result<Committed> {
        self.in_transaction(IsolationLevel::ReadCommitted, false, |tx| {
            // The revision first: its row lock orders two robots' writes of
            // the person, and a write computed over an older revision is
            // refused before anything is written.
            let revision = bump(tx, user)?;
            if turn.follows.is_some_and(|f| revision != f + 1) {
                return Err(Error::Stale {
                    user: user.to_string(),
                });
            }
            let id = write_turn(&mut Rows(tx), user, turn)?;
            Ok(Committed {
                id,
                revision: Some(revision),
            })
        })
    }

    fn revision(&self, user: &str) -> Result<Option<i64>> {
        let row = self.query_opt(REVISION, &[&user])?;
        Ok(Some(row.map_or(0, |r| r.get(0))))
    }

    fn users(&self) -> Result<Vec<String>> {
        self.in_transaction(IsolationLevel::RepeatableRead, true, |tx| {
            Ok(tx
                .query(
                    "SELECT person FROM episodes UNION SELECT person FROM semantic
                     UNION SELECT person FROM taught UNION SELECT person FROM taught_history
                     ORDER BY 1",
                    &[],
                )?
                .iter()
                .map(|r| r.get(0))
                .collect())
        })
    }

    fn delete_user(&mut self, user: &str) -> Result<()> {
        self.in_transaction(IsolationLevel::ReadCommitted, false, |tx| {
            for table in crate::rows::PERSON_TABLES {
                tx.tx
                    .execute(&format!("DELETE FROM {table} WHERE person = $1"), &[&user])?;
            }
            // The state becomes a tombstone under a newer version: a robot
            // that still holds it forgets it at its next look, and its
            // write over an older version is refused.
            let now = crate::rows::now_ms();
            tx.execute(
                "INSERT INTO person_state (person, version, session, saved_ms, saved_by, forgotten_ms)
                 VALUES ($1, 1, '', $2, 'sil memory forget', $2)
                 ON CONFLICT (person) DO UPDATE SET version = person_state.version + 1,
                   session = '', phi_name = NULL, phi_manifest = NULL, phi_tensors = NULL,
                   saved_ms = $2, saved_by = 'sil memory forget', forgotten_ms = $2",
                &[&user, &now],
            )?;
            bump(tx, user)?;
            Ok(())
        })
    }

    fn import_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        self.in_transaction(IsolationLevel::Serializable, false, |tx| {
            if !load_in(tx, user, None)?.is_empty() {
                return Err(Error::BadRecord {
                    line: None,
                    detail: format!("user {user:?} already has memory; forget it first"),
                });
            }
            // The revision first, as in every write: the rows carry it.
            bump(tx, user)?;
            let mut rows = Rows(tx);
            let mut fresh = Vec::with_capacity(data.episodes.len());
            for (_, e) in &data.episodes {
                fresh.push(rows.insert_episode(user, e, None)?);
            }
            write_tables(&mut rows, user, &remap_sources(data, &fresh))?;
            Ok(())
        })
    }

    fn keeps_person_state(&self) -> bool {
        true
    }

    fn person_state(&self, user: &str, newer_than: i64) -> Result<Option<PersonState>> {
        self.in_transaction(IsolationLevel::ReadCommitted, true, |tx| {
            let Some(row) = tx.query_opt(
                "SELECT version, session, phi_name, phi_manifest, phi_tensors, forgotten_ms IS NOT NULL
                 FROM person_state WHERE person = $1 AND version > $2",
                &[&user, &newer_than],
            )?
            else {
                return Ok(None);
            };
            let name: Option<String> = row.get(2);
            Ok(Some(PersonState {
                version: row.get(0),
                session: row.get(1),
                phi: name.map(|name| PhiFiles {
                    name,
                    manifest: row.get(3),
                    tensors: row.get(4),
                }),
                forgotten: row.get(5),
            }))
        })
    }

    fn save_person_state(&mut self, user: &str, w: &PersonStateWrite<'_>) -> Result<StateSaved> {
        let now = crate::rows::now_ms();
        let (name, manifest, tensors) = match w.phi {
            Some(p) => (Some(&p.name), Some(&p.manifest), Some(&p.tensors)),
            None => (None, None, None),
        };
        self.in_transaction(IsolationLevel::ReadCommitted, false, |tx| {
            // The first write inserts (a robot that lost the race to insert
            // reads the other's); later ones update the version they read.
            // Either way the row lock orders two robots' writes.
            let row = if w.follows == 0 {
                tx.query_opt(
                    "INSERT INTO person_state
                     (person, version, session, phi_name, phi_manifest, phi_tensors, saved_ms, saved_by)
                     VALUES ($1, 1, $2, $3, $4, $5, $6, $7)
                     ON CONFLICT (person) DO NOTHING RETURNING version",
                    &[&user, &w.session, &name, &manifest, &tensors, &now, &w.by],
                )?
            } else {
                tx.query_opt(
                    "UPDATE person_state SET version = version + 1, session = $3,
                       phi_name = COALESCE($4, phi_name),
                       phi_manifest = COALESCE($5, phi_manifest),
                       phi_tensors = COALESCE($6, phi_tensors),
                       saved_ms = $7, saved_by = $8, forgotten_ms = NULL
                     WHERE person = $1 AND version = $2 RETURNING version",
                    &[&user, &w.follows, &w.session, &name, &manifest, &tensors, &now, &w.by],
                )?
            };
            Ok(row.map_or(StateSaved::Conflict, |r| StateSaved::Saved(r.get(0))))
        })
    }

    fn restore_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        self.in_transaction(IsolationLevel::ReadCommitted, false, |tx| {
            bump(tx, user)?;
            let mut rows = Rows(tx);
            for (id, e) in &data.episodes {
                rows.insert_episode(user, e, Some(*id))?;
            }
            // Fresh ids continue after the restored ones.
            rows.0.execute(
                "SELECT setval(pg_get_serial_sequence('episodes', 'id'),
                        GREATEST((SELECT max(id) FROM episodes),
                                 (SELECT last_value FROM episodes_id_seq)))",
                &[],
            )?;
            write_tables(&mut rows, user, data)?;
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passwords_stay_out_of_messages() {
        assert_eq!(
            redacted("postgres://sil:secret@db.local:5432/sil"),
            "postgres://sil:***@db.local:5432/sil"
        );
        assert_eq!(
            redacted("postgres://sil@db.local/sil"),
            "postgres://sil@db.local/sil"
        );
        assert!(is_postgres_url("postgresql://x/y") && !is_postgres_url("/tmp/m.sqlite"));
    }
}
