//! How memory's values are written into database rows and read back, the
//! same for every SQL store ([`crate::SqliteStore`], [`crate::PgStore`]):
//! JSON text for records, little-endian f32 bytes for latents, the taught
//! tables in one order.

use crate::semantic::TaskPatterns;
use crate::store::{resolve_patterns, sourced, TaughtWrite, TurnWrite, UserData};
use crate::taught::{Ended, PastDefinition, Taught, TaughtKind, TaughtTable};
use crate::{Error, Result};
use sil_core::{Episode, EpisodeId};

/// The tables that hold a person's memory in every SQL store, each with a
/// column naming the person (`user` in SQLite, `person` in PostgreSQL).
pub(crate) const PERSON_TABLES: [&str; 4] = ["episodes", "semantic", "taught", "taught_history"];

/// `v` as JSON text.
pub(crate) fn json<T: serde::Serialize>(v: &T) -> Result<String> {
    serde_json::to_string(v).map_err(|e| Error::BadRecord {
        line: None,
        detail: e.to_string(),
    })
}

/// JSON text read back; `what` names it in the error.
pub(crate) fn parse<T: serde::de::DeserializeOwned>(s: &str, what: &str) -> Result<T> {
    serde_json::from_str(s).map_err(|e| Error::BadRecord {
        line: None,
        detail: format!("{what}: {e}"),
    })
}

/// An episode's record: the episode as JSON, its latent left out (stored
/// apart as bytes).
pub(crate) fn record_of(e: &Episode) -> Result<String> {
    let mut record = e.clone();
    record.latent = Vec::new();
    json(&record)
}

/// A latent as little-endian f32 bytes.
pub(crate) fn latent_blob(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// A latent read back from its bytes.
pub(crate) fn latent_of(blob: &[u8]) -> Result<Vec<f32>> {
    if !blob.len().is_multiple_of(4) {
        return Err(Error::BadRecord {
            line: None,
            detail: format!("latent blob of {} bytes", blob.len()),
        });
    }
    Ok(blob
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect())
}

/// The columns (kind, key, value, source_episode, defined_ms, origin) of a
/// taught row.
pub(crate) type TaughtRow = (String, String, String, Option<i64>, i64, Option<String>);

/// A taught row read back.
pub(crate) fn taught_of(
    (kind, key, value, source_episode, defined_ms, origin): TaughtRow,
) -> Result<(TaughtKind, Taught)> {
    let kind = TaughtKind::parse(&kind).ok_or_else(|| Error::BadRecord {
        line: None,
        detail: format!("taught kind {kind:?}"),
    })?;
    let value = parse(&value, &format!("taught {key:?}"))?;
    let origin = match origin {
        Some(o) => Some(parse(&o, &format!("the origin of {key:?}"))?),
        None => None,
    };
    Ok((
        kind,
        Taught {
            key,
            value,
            source_episode,
            defined_ms,
            origin,
        },
    ))
}

/// A definition's origin as JSON text, if it has one.
pub(crate) fn origin_json(t: &Taught) -> Result<Option<String>> {
    t.origin.as_ref().map(json).transpose()
}

/// How a past definition ended, as stored.
pub(crate) fn ended_str(e: Ended) -> &'static str {
    match e {
        Ended::Redefined => "redefined",
        Ended::Forgotten => "forgotten",
    }
}

/// How a past definition ended, read back.
pub(crate) fn ended_of(s: &str) -> Ended {
    match s {
        "redefined" => Ended::Redefined,
        _ => Ended::Forgotten,
    }
}

/// The taught tables of `data`, each with its kind.
pub(crate) fn taught_tables(data: &UserData) -> [(TaughtKind, &TaughtTable); 3] {
    [
        (TaughtKind::Procedure, &data.procedures),
        (TaughtKind::Preference, &data.preferences),
        (TaughtKind::Learned, &data.learned),
    ]
}

/// The row operations a turn's write needs, inside one transaction of a
/// SQL store; [`write_turn`] and [`write_tables`] are the same for all.
pub(crate) trait TurnRows {
    /// Inserts `e`, under `id` when given (a restore), else a fresh id.
    fn insert_episode(
        &mut self,
        user: &str,
        e: &Episode,
        id: Option<EpisodeId>,
    ) -> Result<EpisodeId>;
    /// Deletes episode `id` of `user`.
    fn delete_episode(&mut self, user: &str, id: EpisodeId) -> Result<()>;
    /// Rewrites episode `id`'s success and record (a correction).
    fn correct_episode(&mut self, user: &str, id: EpisodeId, e: &Episode) -> Result<()>;
    /// Writes (or replaces) the semantic entry of `task`.
    fn put_semantic(&mut self, user: &str, task: &str, p: &TaskPatterns) -> Result<()>;
    /// Writes (or replaces) a current definition.
    fn put_taught(&mut self, user: &str, kind: TaughtKind, t: &Taught) -> Result<()>;
    /// Deletes a current definition.
    fn delete_taught(&mut self, user: &str, kind: TaughtKind, key: &str) -> Result<()>;
    /// Appends a past definition to the history.
    fn add_history(&mut self, user: &str, kind: TaughtKind, p: &PastDefinition) -> Result<()>;
}

/// Writes one turn; returns its episode's id.
pub(crate) fn write_turn(
    rows: &mut impl TurnRows,
    user: &str,
    turn: &TurnWrite,
) -> Result<Option<EpisodeId>> {
    let id = match &turn.episode {
        Some(e) => Some(rows.insert_episode(user, e, None)?),
        None => None,
    };
    for old in &turn.evict {
        rows.delete_episode(user, *old)?;
    }
    if let Some((task, p)) = &turn.semantic {
        rows.put_semantic(user, task, &resolve_patterns(p, id))?;
    }
    for (cid, e) in &turn.corrections {
        rows.correct_episode(user, *cid, e)?;
    }
    for w in &turn.taught {
        match w {
            TaughtWrite::Define {
                kind,
                taught,
                source,
                replaced,
            } => {
                if let Some(p) = replaced {
                    rows.add_history(user, *kind, p)?;
                }
                rows.put_taught(user, *kind, &sourced(taught, *source, id))?;
            }
            TaughtWrite::Forget { kind, past } => {
                rows.delete_taught(user, *kind, &past.taught.key)?;
                rows.add_history(user, *kind, past)?;
            }
        }
    }
    Ok(id)
}

/// Writes the semantic memory and the taught tables of `data` (an import
/// or a restore, after its episodes).
pub(crate) fn write_tables(rows: &mut impl TurnRows, user: &str, data: &UserData) -> Result<()> {
    for (task, p) in &data.semantic {
        rows.put_semantic(user, task, p)?;
    }
    for (kind, table) in taught_tables(data) {
        for t in table.current.values() {
            rows.put_taught(user, kind, t)?;
        }
        for p in &table.history {
            rows.add_history(user, kind, p)?;
        }
    }
    Ok(())
}

/// Milliseconds since the Unix epoch (0 before it).
pub(crate) fn now_ms() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}
