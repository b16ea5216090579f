//! The persistence seam (DESIGN.md §4): a [`MemoryStore`] keeps each user's
//! episodes, semantic memory, procedures and preferences, and writes one
//! turn's changes in one transaction. [`InMemoryStore`] is for tests;
//! [`crate::SqliteStore`] for everything else.

use crate::person_state::{PersonState, PersonStateWrite, StateSaved};
use crate::semantic::TaskPatterns;
use crate::taught::{PastDefinition, Taught, TaughtKind, TaughtTable};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sil_core::{Episode, EpisodeId};
use std::collections::BTreeMap;

/// Everything stored for one user.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UserData {
    /// Episodes, oldest first, with their ids.
    pub episodes: Vec<(EpisodeId, Episode)>,
    /// Semantic memory by task type.
    pub semantic: BTreeMap<String, TaskPatterns>,
    /// Taught procedures.
    pub procedures: TaughtTable,
    /// Taught preferences.
    pub preferences: TaughtTable,
    /// Nicknames learned from interaction (absent in older exports).
    #[serde(default)]
    pub learned: TaughtTable,
}

impl UserData {
    /// Whether nothing is stored.
    pub fn is_empty(&self) -> bool {
        self.episodes.is_empty()
            && self.semantic.is_empty()
            && self.procedures.current.is_empty()
            && self.procedures.history.is_empty()
            && self.preferences.current.is_empty()
            && self.preferences.history.is_empty()
            && self.learned.current.is_empty()
            && self.learned.history.is_empty()
    }

    /// The table of `kind`.
    pub fn table_mut(&mut self, kind: TaughtKind) -> &mut TaughtTable {
        match kind {
            TaughtKind::Procedure => &mut self.procedures,
            TaughtKind::Preference => &mut self.preferences,
            TaughtKind::Learned => &mut self.learned,
        }
    }
}

/// Where a definition came from, as written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The episode of the same turn (its id is known only once stored).
    ThisTurn,
    /// An earlier episode, or none.
    Episode(Option<EpisodeId>),
}

/// A change to a taught table.
#[derive(Debug, Clone, PartialEq)]
pub enum TaughtWrite {
    /// A new current definition, and the one it replaced (to the history).
    Define {
        /// Which table.
        kind: TaughtKind,
        /// The definition (its `source_episode` is set from `source`).
        taught: Taught,
        /// Where it came from.
        source: Source,
        /// The definition it replaced.
        replaced: Option<PastDefinition>,
    },
    /// A definition forgotten (to the history).
    Forget {
        /// Which table.
        kind: TaughtKind,
        /// What was forgotten.
        past: PastDefinition,
    },
}

/// Placeholder for "this turn's episode" in a [`TurnWrite`]'s semantic
/// entry; the store replaces it with the id it assigns.
pub const THIS_TURN: EpisodeId = EpisodeId::MAX;

/// `p` with [`THIS_TURN`] replaced by `id`.
pub(crate) fn resolve_patterns(p: &TaskPatterns, id: Option<EpisodeId>) -> TaskPatterns {
    let mut p = p.clone();
    let Some(id) = id else {
        return p;
    };
    let fix = |x: &mut EpisodeId| {
        if *x == THIS_TURN {
            *x = id;
        }
    };
    for list in [
        &mut p.success_patterns,
        &mut p.failure_patterns,
        &mut p.clarification_triggers,
    ] {
        list.iter_mut().for_each(|q| fix(&mut q.last_episode));
    }
    for c in &mut p.convergence {
        fix(&mut c.first_episode);
        fix(&mut c.last_episode);
    }
    p
}

/// One turn's changes, written in one transaction.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TurnWrite {
    /// The turn's episode.
    pub episode: Option<Episode>,
    /// Episodes evicted from the buffer.
    pub evict: Vec<EpisodeId>,
    /// The semantic entry of the episode's task type, after consolidation
    /// (naming the turn's episode as [`THIS_TURN`]).
    pub semantic: Option<(String, TaskPatterns)>,
    /// Taught changes.
    pub taught: Vec<TaughtWrite>,
    /// Earlier episodes rewritten (the user said a turn was wrong), with
    /// their corrected records.
    pub corrections: Vec<(EpisodeId, Episode)>,
    /// The person's revision this write was computed from. A store that
    /// others write too ([`MemoryStore::revision`]) refuses the write with
    /// [`crate::Error::Stale`] when another writer raised the revision since,
    /// so that a read-modify-write (the semantic entry's counts) is
    /// computed again over the newer memory. `None`: no check.
    pub follows: Option<i64>,
}

/// What a commit wrote.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Committed {
    /// The new episode's id, when the turn had one.
    pub id: Option<EpisodeId>,
    /// The person's revision after this write, in a store that others
    /// write too ([`MemoryStore::revision`]).
    pub revision: Option<i64>,
}

/// A store of users' memories.
pub trait MemoryStore {
    /// Everything stored for `user` (empty for a new user).
    fn load(&self, user: &str) -> Result<UserData>;
    /// Writes one turn atomically; returns the new episode's id (ids increase
    /// with every episode stored) and the person's revision after it.
    fn commit(&mut self, user: &str, turn: &TurnWrite) -> Result<Committed>;
    /// A number that changes with every write of `user`'s memory, in a
    /// store that other processes write too (a fleet's PostgreSQL); `None`
    /// where this process is the only writer of `user`'s memory.
    fn revision(&self, user: &str) -> Result<Option<i64>>;
    /// `user`'s memory and the revision it is at. With `held` — `(basis,
    /// data)`: the memory as stored at revision `basis`, with this
    /// process's writes after it applied — a store that others write too
    /// reads again only the rows written after `basis` (and which rows are
    /// there), in one snapshot with the revision. By default everything is
    /// read, [`MemoryStore::revision`] first, then [`MemoryStore::load`]
    /// (a write between the two reads is seen at the next look, never
    /// missed).
    fn load_since(
        &self,
        user: &str,
        held: Option<(i64, &UserData)>,
    ) -> Result<(Option<i64>, UserData)> {
        let _ = held;
        let revision = self.revision(user)?;
        Ok((revision, self.load(user)?))
    }
    /// Users with stored memory.
    fn users(&self) -> Result<Vec<String>>;
    /// Removes everything of `user`.
    fn delete_user(&mut self, user: &str) -> Result<()>;
    /// Writes `data` as `user`'s memory (which must be empty), in one
    /// transaction; episodes get fresh ids and taught sources follow them.
    fn import_user(&mut self, user: &str, data: &UserData) -> Result<()>;
    /// Writes `data` as `user`'s memory keeping its episode ids (moving a
    /// whole memory to another backend, [`crate::migrate`]), in one
    /// transaction; an id already taken is an error.
    fn restore_user(&mut self, user: &str, data: &UserData) -> Result<()>;
    /// Whether this store keeps each person's session state and φ
    /// checkpoint (a fleet's database). Where it does not, they live in
    /// the robot's state folder.
    fn keeps_person_state(&self) -> bool {
        false
    }
    /// `user`'s stored state when its version is above `newer_than`
    /// (`None`: nothing newer, or a store that keeps none).
    fn person_state(&self, _user: &str, _newer_than: i64) -> Result<Option<PersonState>> {
        Ok(None)
    }
    /// Writes `user`'s state if the stored version is still
    /// `write.follows`, in one transaction.
    fn save_person_state(
        &mut self,
        _user: &str,
        _write: &PersonStateWrite<'_>,
    ) -> Result<StateSaved> {
        Err(Error::NoPersonState)
    }
}

impl<S: MemoryStore + ?Sized> MemoryStore for Box<S> {
    fn load(&self, user: &str) -> Result<UserData> {
        (**self).load(user)
    }
    fn commit(&mut self, user: &str, turn: &TurnWrite) -> Result<Committed> {
        (**self).commit(user, turn)
    }
    fn revision(&self, user: &str) -> Result<Option<i64>> {
        (**self).revision(user)
    }
    fn load_since(
        &self,
        user: &str,
        held: Option<(i64, &UserData)>,
    ) -> Result<(Option<i64>, UserData)> {
        (**self).load_since(user, held)
    }
    fn users(&self) -> Result<Vec<String>> {
        (**self).users()
    }
    fn delete_user(&mut self, user: &str) -> Result<()> {
        (**self).delete_user(user)
    }
    fn import_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        (**self).import_user(user, data)
    }
    fn restore_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        (**self).restore_user(user, data)
    }
    fn keeps_person_state(&self) -> bool {
        (**self).keeps_person_state()
    }
    fn person_state(&self, user: &str, newer_than: i64) -> Result<Option<PersonState>> {
        (**self).person_state(user, newer_than)
    }
    fn save_person_state(
        &mut self,
        user: &str,
        write: &PersonStateWrite<'_>,
    ) -> Result<StateSaved> {
        (**self).save_person_state(user, write)
    }
}

/// Applies `turn` to `data` with the new episode's `id` (shared by the
/// in-memory store and the working memory, so both read the same).
pub(crate) fn apply(data: &mut UserData, turn: &TurnWrite, id: Option<EpisodeId>) {
    if !turn.evict.is_empty() {
        data.episodes.retain(|(i, _)| !turn.evict.contains(i));
    }
    if let (Some(e), Some(id)) = (&turn.episode, id) {
        data.episodes.push((id, e.clone()));
    }
    for (cid, corrected) in &turn.corrections {
        if let Some((_, e)) = data.episodes.iter_mut().find(|(i, _)| i == cid) {
            *e = corrected.clone();
        }
    }
    if let Some((task, patterns)) = &turn.semantic {
        data.semantic
            .insert(task.clone(), resolve_patterns(patterns, id));
    }
    for w in &turn.taught {
        match w {
            TaughtWrite::Define {
                kind,
                taught,
                source,
                ..
            } => {
                data.table_mut(*kind).define(sourced(taught, *source, id));
            }
            TaughtWrite::Forget { kind, past } => {
                data.table_mut(*kind)
                    .forget(&past.taught.key, past.ended_ms);
            }
        }
    }
}

/// `taught` with its source episode set from `source` (this turn's is `this_turn`).
pub(crate) fn sourced(taught: &Taught, source: Source, this_turn: Option<EpisodeId>) -> Taught {
    Taught {
        source_episode: match source {
            Source::ThisTurn => this_turn,
            Source::Episode(id) => id,
        },
        ..taught.clone()
    }
}

/// Re-ids `data`'s episodes with `fresh` (in order) and remaps taught sources.
pub(crate) fn remap_sources(data: &UserData, fresh: &[EpisodeId]) -> UserData {
    let map: BTreeMap<EpisodeId, EpisodeId> = data
        .episodes
        .iter()
        .map(|(id, _)| *id)
        .zip(fresh.iter().copied())
        .collect();
    let mut out = data.clone();
    for ((id, _), new) in out.episodes.iter_mut().zip(fresh) {
        *id = *new;
    }
    let fix =
        |t: &mut Taught| t.source_episode = t.source_episode.and_then(|s| map.get(&s).copied());
    for table in [&mut out.procedures, &mut out.preferences, &mut out.learned] {
        table.current.values_mut().for_each(fix);
        table.history.iter_mut().for_each(|p| fix(&mut p.taught));
    }
    out
}

/// Memory kept in the process only (tests, `--memory none`).
#[derive(Debug, Default)]
pub struct InMemoryStore {
    users: BTreeMap<String, UserData>,
    next_id: EpisodeId,
}

impl InMemoryStore {
    /// An empty store.
    pub fn new() -> Self {
        Self::default()
    }

    fn fresh_id(&mut self) -> EpisodeId {
        self.next_id += 1;
        self.next_id
    }
}

impl MemoryStore for InMemoryStore {
    fn load(&self, user: &str) -> Result<UserData> {
        Ok(self.users.get(user).cloned().unwrap_or_default())
    }

    fn commit(&mut self, user: &str, turn: &TurnWrite) -> Result<Committed> {
        let id = turn.episode.as_ref().map(|_| self.fresh_id());
        apply(self.users.entry(user.to_string()).or_default(), turn, id);
        Ok(Committed { id, revision: None })
    }

    fn revision(&self, _user: &str) -> Result<Option<i64>> {
        Ok(None)
    }

    fn users(&self) -> Result<Vec<String>> {
        Ok(self.users.keys().cloned().collect())
    }

    fn delete_user(&mut self, user: &str) -> Result<()> {
        self.users.remove(user);
        Ok(())
    }

    fn import_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        if self.users.get(user).is_some_and(|d| !d.is_empty()) {
            return Err(crate::Error::BadRecord {
                line: None,
                detail: format!("user {user:?} already has memory; forget it first"),
            });
        }
        let fresh: Vec<EpisodeId> = data.episodes.iter().map(|_| self.fresh_id()).collect();
        self.users
            .insert(user.to_string(), remap_sources(data, &fresh));
        Ok(())
    }

    fn restore_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        let taken = |id: &EpisodeId| {
            self.users
                .values()
                .any(|d| d.episodes.iter().any(|(i, _)| i == id))
        };
        if let Some((id, _)) = data.episodes.iter().find(|(id, _)| taken(id)) {
            return Err(crate::Error::BadRecord {
                line: None,
                detail: format!("episode id {id} is taken already"),
            });
        }
        let top = data.episodes.iter().map(|(id, _)| *id).max().unwrap_or(0);
        self.next_id = self.next_id.max(top);
        self.users.insert(user.to_string(), data.clone());
        Ok(())
    }
}
