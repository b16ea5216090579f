//! [`Memory`]: one user's working memory over a [`MemoryStore`] — the
//! episodic buffer with its latent matrix, semantic memory, procedures and
//! preferences — with every change written through, one transaction per
//! turn, before it takes effect in the process (a failed write changes
//! nothing).
//!
//! Eviction policy: the buffer holds the user's `capacity` most recent
//! episodes (2000, the paper's M_ep); storing one more removes the oldest,
//! from the buffer and from the store, in the same transaction. What it
//! taught is not lost: semantic memory folded it in when it was stored, and
//! procedures and preferences live in their own tables (their source id may
//! then name an evicted episode).

use crate::learned::LearnedName;
use crate::matrix::LatentMatrix;
use crate::retrieval::{Query, RetrievalConfig, Retrieved};
use crate::rows::now_ms;
use crate::semantic::{SemanticConfig, TaskPatterns};
use crate::store::{apply, MemoryStore, Source, TaughtWrite, TurnWrite, UserData, THIS_TURN};
use crate::taught::{normalize_key, Origin, Taught, TaughtKind, TaughtTable};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sil_core::{Episode, EpisodeId};

/// Settings of the memory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MemoryConfig {
    /// Episodes kept per user (2000).
    pub capacity: usize,
    /// Dimension of the latents φ(x) (256).
    pub dim: usize,
    /// Retrieval weights.
    pub retrieval: RetrievalConfig,
    /// Semantic consolidation.
    pub semantic: SemanticConfig,
}

impl Default for MemoryConfig {
    fn default() -> Self {
        Self {
            capacity: 2000,
            dim: 256,
            retrieval: RetrievalConfig::default(),
            semantic: SemanticConfig::default(),
        }
    }
}

/// A change to what the user taught, made with a turn.
#[derive(Debug, Clone, PartialEq)]
pub enum Teach {
    /// Define (or redefine) `phrase` to mean `value`.
    Define {
        /// Procedures or preferences.
        kind: TaughtKind,
        /// The alias phrase or preference key (normalised here).
        phrase: String,
        /// The plan or setting, as JSON.
        value: serde_json::Value,
        /// Who made it.
        origin: Option<Origin>,
    },
    /// Forget `phrase`.
    Forget {
        /// Procedures or preferences.
        kind: TaughtKind,
        /// The phrase (normalised here).
        phrase: String,
    },
}

/// A pair of past episodes for a triplet anchored on the current command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TripletIds {
    /// A successful, similar command.
    pub positive: EpisodeId,
    /// A dissimilar or failed one.
    pub negative: EpisodeId,
}

/// One user's memory.
#[derive(Debug)]
pub struct Memory<S: MemoryStore> {
    store: S,
    user: String,
    config: MemoryConfig,
    data: UserData,
    matrix: LatentMatrix,
    /// The store's revision of this person that `data` is (None: unknown,
    /// or a store only this process writes).
    revision: Option<i64>,
    /// The newest revision at which `data` was exactly the store's, this
    /// process's writes after it applied on top (None: read it all again,
    /// or a store only this process writes): the next reload reads only
    /// what was written after it.
    basis: Option<i64>,
}

/// The revision `data` is at after this process's write produced
/// `written`, when it was at `seen` before: `written` if no other write came
/// in between (it is one more), else unknown (read again at the next
/// refresh).
fn following(seen: Option<i64>, written: Option<i64>) -> Option<i64> {
    match (seen, written) {
        (Some(s), Some(w)) if w == s + 1 => Some(w),
        _ => None,
    }
}

/// Writes of one turn tried again after another robot wrote meanwhile.
const STALE_TRIES: usize = 50;

impl<S: MemoryStore> Memory<S> {
    /// Loads `user`'s memory from `store`. Episodes beyond the capacity (a
    /// smaller capacity than before) are evicted, oldest first.
    pub fn open(store: S, user: &str, config: MemoryConfig) -> Result<Self> {
        let mut memory = Self {
            store,
            user: user.to_string(),
            matrix: LatentMatrix::new(config.dim, config.capacity),
            config,
            data: UserData::default(),
            revision: None,
            basis: None,
        };
        memory.reload()?;
        Ok(memory)
    }

    /// Reads the person's memory from the store again when another process
    /// (another robot on the fleet's database) wrote it since this one last
    /// read or wrote; returns whether it did. A store that only this
    /// process writes is not read. An unreachable store is an error, and
    /// what is held stays as it was.
    pub fn refresh(&mut self) -> Result<bool> {
        match self.store.revision(&self.user)? {
            Some(now) if Some(now) != self.revision => {
                self.reload()?;
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// Loads the person's memory and the revision it is at. Episodes beyond
    /// the capacity are evicted, oldest first.
    fn reload(&mut self) -> Result<()> {
        let held = self.basis.map(|basis| (basis, &self.data));
        let (revision, mut data) = self.store.load_since(&self.user, held)?;
        let basis = revision;
        let excess = data
            .episodes
            .len()
            .saturating_sub(self.config.capacity.max(1));
        let mut revision = revision;
        if excess > 0 {
            let evict: Vec<EpisodeId> = data.episodes[..excess].iter().map(|(i, _)| *i).collect();
            let c = self.store.commit(
                &self.user,
                &TurnWrite {
                    evict,
                    ..TurnWrite::default()
                },
            )?;
            revision = following(revision, c.revision);
            data.episodes.drain(..excess);
        }
        let mut matrix = LatentMatrix::new(self.config.dim, self.config.capacity);
        for (id, e) in &data.episodes {
            matrix.push(*id, &e.latent, e.rho)?;
        }
        self.data = data;
        self.matrix = matrix;
        self.revision = revision;
        self.basis = basis;
        Ok(())
    }

    /// Commits `turn` and keeps track of the revision; returns its id.
    /// After another process's write in between, what is held stays exact
    /// at the older basis (this write is read again from the store).
    fn commit(&mut self, turn: &TurnWrite) -> Result<Option<EpisodeId>> {
        let c = self.store.commit(&self.user, turn)?;
        self.revision = following(self.revision, c.revision);
        if self.revision.is_some() {
            self.basis = self.revision;
        }
        Ok(c.id)
    }

    /// The user this memory belongs to.
    pub fn user(&self) -> &str {
        &self.user
    }

    /// The settings.
    pub fn config(&self) -> &MemoryConfig {
        &self.config
    }

    /// The store underneath.
    pub fn store(&self) -> &S {
        &self.store
    }

    /// The store underneath, for what it keeps beside the memory (a
    /// person's state, [`MemoryStore::save_person_state`]); the memory
    /// itself is written through this type's methods only.
    pub fn store_mut(&mut self) -> &mut S {
        &mut self.store
    }

    /// Episodes held.
    pub fn len(&self) -> usize {
        self.data.episodes.len()
    }

    /// Whether no episode is held.
    pub fn is_empty(&self) -> bool {
        self.data.episodes.is_empty()
    }

    /// Stores a completed turn — its episode and what it taught — in one
    /// transaction; returns the episode's id. On a store that other robots
    /// write too, a write computed over an older memory than the store's is
    /// refused there; the memory is read again and the turn computed anew
    /// (so the semantic entry of a task counts both robots' turns).
    pub fn record(&mut self, episode: Episode, teach: &[Teach]) -> Result<EpisodeId> {
        if episode.user != self.user {
            return Err(Error::BadRecord {
                line: None,
                detail: format!(
                    "episode of user {:?} offered to the memory of {:?}",
                    episode.user, self.user
                ),
            });
        }
        self.matrix.check(&episode.latent, "latent")?;
        if !episode.rho.is_finite() {
            return Err(Error::NotFinite("rho"));
        }
        // A write of another kind that met another robot's leaves the
        // revision unknown: read the memory first, so the check holds.
        if self.revision.is_none() {
            self.refresh()?;
        }
        let (latent, rho) = (episode.latent.clone(), episode.rho);
        // Another robot of the fleet writing the person at the same moment
        // makes the store refuse this write (computed over an older
        // memory): read the memory again and compute it anew.
        let mut tries = 0;
        let (turn, id) = loop {
            let turn = self.turn_of(&episode, teach);
            match self.commit(&turn) {
                Ok(id) => break (turn, id),
                Err(Error::Stale { .. }) if tries < STALE_TRIES => {
                    tries += 1;
                    // A pause that grows and differs between writers, so
                    // that two robots in step do not collide again.
                    let jitter = std::time::SystemTime::now()
                        .duration_since(std::time::UNIX_EPOCH)
                        .map_or(0, |d| u64::from(d.subsec_micros()));
                    std::thread::sleep(std::time::Duration::from_micros(
                        jitter % (1000 * tries as u64),
                    ));
                    self.reload()?;
                }
                Err(e) => return Err(e),
            }
        };
        let id = id.ok_or_else(|| Error::BadRecord {
            line: None,
            detail: "the store assigned no episode id".into(),
        })?;
        apply(&mut self.data, &turn, Some(id));
        self.matrix.push(id, &latent, rho)?;
        Ok(id)
    }

    /// The writes of storing `episode` with `teach` over the memory held.
    fn turn_of(&self, episode: &Episode, teach: &[Teach]) -> TurnWrite {
        let mut turn = self.taught_writes(teach, episode.timestamp_ms, Source::ThisTurn);
        turn.evict = self.matrix.oldest().into_iter().collect();
        let mut patterns = self
            .data
            .semantic
            .get(&episode.task_type)
            .cloned()
            .unwrap_or_default();
        // The id is assigned by the store inside the transaction; the
        // semantic entry names this turn's episode by a placeholder that the
        // store resolves there.
        patterns.observe(THIS_TURN, episode, &self.config.semantic);
        turn.semantic = Some((episode.task_type.clone(), patterns));
        turn.episode = Some(episode.clone());
        turn.follows = self.revision;
        turn
    }

    /// Forgets episode `id` (the person asked to): it leaves the buffer,
    /// the latent matrix and the store in one transaction, as an evicted
    /// episode does, and semantic memory's examples that quote its words are
    /// blanked (its counts stay, as after an eviction). `Ok(false)` when the
    /// episode is not held.
    pub fn forget_episode(&mut self, id: EpisodeId) -> Result<bool> {
        let Some(e) = self.episode(id) else {
            return Ok(false);
        };
        let (task, input) = (e.task_type.clone(), e.input.clone());
        let semantic = self.data.semantic.get(&task).map(|p| {
            let mut p = p.clone();
            p.scrub_example(&input);
            (task, p)
        });
        let turn = TurnWrite {
            evict: vec![id],
            semantic,
            ..TurnWrite::default()
        };
        self.commit(&turn)?;
        apply(&mut self.data, &turn, None);
        let mut matrix = LatentMatrix::new(self.config.dim, self.config.capacity);
        for (i, e) in &self.data.episodes {
            matrix.push(*i, &e.latent, e.rho)?;
        }
        self.matrix = matrix;
        Ok(true)
    }

    /// Marks episode `id` failed with `reason` (the user said it was wrong):
    /// its success, outcome and detail are rewritten in one transaction.
    /// Semantic memory keeps what it distilled when the episode was stored.
    /// `Ok(false)` when the episode is no longer held.
    pub fn mark_failed(&mut self, id: EpisodeId, reason: &str) -> Result<bool> {
        let Some(old) = self.episode(id) else {
            return Ok(false);
        };
        let mut e = old.clone();
        e.success = false;
        e.context.outcome = sil_core::OutcomeStatus::Failed;
        e.context.detail = reason.to_string();
        let turn = TurnWrite {
            corrections: vec![(id, e)],
            ..TurnWrite::default()
        };
        self.commit(&turn)?;
        apply(&mut self.data, &turn, None);
        Ok(true)
    }

    /// Applies taught changes without an episode (e.g. `sil memory forget`).
    pub fn teach(&mut self, teach: &[Teach]) -> Result<()> {
        let turn = self.taught_writes(teach, now_ms(), Source::Episode(None));
        self.commit(&turn)?;
        apply(&mut self.data, &turn, None);
        Ok(())
    }

    fn taught_writes(&self, teach: &[Teach], at: i64, source: Source) -> TurnWrite {
        // Simulate on a copy so that several changes in one turn compose.
        let mut tables = UserData {
            procedures: self.data.procedures.clone(),
            preferences: self.data.preferences.clone(),
            learned: self.data.learned.clone(),
            ..UserData::default()
        };
        let mut writes = Vec::new();
        for t in teach {
            let table: &mut TaughtTable = match t {
                Teach::Define { kind, .. } | Teach::Forget { kind, .. } => tables.table_mut(*kind),
            };
            match t {
                Teach::Define {
                    kind,
                    phrase,
                    value,
                    origin,
                } => {
                    let taught = Taught {
                        key: normalize_key(phrase),
                        value: value.clone(),
                        source_episode: None,
                        defined_ms: at,
                        origin: origin.clone(),
                    };
                    let replaced = table.define(taught.clone());
                    writes.push(TaughtWrite::Define {
                        kind: *kind,
                        taught,
                        source,
                        replaced,
                    });
                }
                Teach::Forget { kind, phrase } => {
                    if let Some(past) = table.forget(&normalize_key(phrase), at) {
                        writes.push(TaughtWrite::Forget { kind: *kind, past });
                    }
                }
            }
        }
        TurnWrite {
            taught: writes,
            ..TurnWrite::default()
        }
    }

    /// Episodes, oldest first.
    pub fn episodes(&self) -> impl DoubleEndedIterator<Item = (EpisodeId, &Episode)> {
        self.data.episodes.iter().map(|(i, e)| (*i, e))
    }

    /// Episode `id`, if held.
    pub fn episode(&self, id: EpisodeId) -> Option<&Episode> {
        // Stores assign ids in increasing order, so the buffer is sorted by id.
        let i = self
            .data
            .episodes
            .binary_search_by_key(&id, |(i, _)| *i)
            .ok()?;
        Some(&self.data.episodes[i].1)
    }

    /// The newest episode matching `pred` ("what was the last location you visited?").
    pub fn last_where(&self, pred: impl Fn(&Episode) -> bool) -> Option<(EpisodeId, &Episode)> {
        self.episodes().rev().find(|(_, e)| pred(e))
    }

    /// The top-k episodes by belief-aware relevance S (Eq. S), with π.
    pub fn retrieve(&self, q: &Query<'_>) -> Result<Vec<Retrieved>> {
        self.matrix.retrieve(q, &self.config.retrieval)
    }

    /// max_i S_s(φ(x), φ(x_i)), for C_ctx; `None` with no episodes.
    pub fn max_similarity(&self, latent: &[f32]) -> Result<Option<f32>> {
        self.matrix.max_similarity(latent, &self.config.retrieval)
    }

    /// Picks a triplet's positive and negative for an anchor command:
    /// `similarity(input)` gives the sentence similarity of a past input to
    /// the anchor (MiniLM cosine in the agent). Positive: the most similar
    /// successful episode above `positive_above`; negative: the least
    /// similar episode below `negative_below`, else the most similar failed one.
    pub fn triplet_for(
        &self,
        similarity: impl Fn(&str) -> f32,
        positive_above: f32,
        negative_below: f32,
    ) -> Option<TripletIds> {
        let scored: Vec<(EpisodeId, f32, bool)> = self
            .episodes()
            .map(|(id, e)| (id, similarity(&e.input), e.success))
            .filter(|(_, s, _)| s.is_finite())
            .collect();
        let positive = scored
            .iter()
            .filter(|(_, s, ok)| *ok && *s > positive_above)
            .max_by(|a, b| a.1.total_cmp(&b.1))?
            .0;
        let dissimilar = scored
            .iter()
            .filter(|(_, s, _)| *s < negative_below)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let failed = || {
            scored
                .iter()
                .filter(|(id, _, ok)| !*ok && *id != positive)
                .max_by(|a, b| a.1.total_cmp(&b.1))
        };
        let negative = dissimilar.or_else(failed)?.0;
        Some(TripletIds { positive, negative })
    }

    /// Semantic memory of `task_type`.
    pub fn semantic(&self, task_type: &str) -> Option<&TaskPatterns> {
        self.data.semantic.get(task_type)
    }

    /// Semantic memory of every task type.
    pub fn semantic_all(&self) -> &std::collections::BTreeMap<String, TaskPatterns> {
        &self.data.semantic
    }

    /// Taught procedures.
    pub fn procedures(&self) -> &TaughtTable {
        &self.data.procedures
    }

    /// Taught preferences.
    pub fn preferences(&self) -> &TaughtTable {
        &self.data.preferences
    }

    /// The table of `kind`.
    pub fn table(&self, kind: TaughtKind) -> &TaughtTable {
        match kind {
            TaughtKind::Procedure => &self.data.procedures,
            TaughtKind::Preference => &self.data.preferences,
            TaughtKind::Learned => &self.data.learned,
        }
    }

    /// Nicknames learned from interaction, with their history.
    pub fn learned(&self) -> &TaughtTable {
        &self.data.learned
    }

    /// The current learned nicknames whose records read (a record that does
    /// not is left out and logged).
    pub fn learned_names(&self) -> Vec<(&Taught, LearnedName)> {
        self.data
            .learned
            .current
            .values()
            .filter_map(|t| match LearnedName::from_value(&t.value) {
                Ok(l) => Some((t, l)),
                Err(e) => {
                    tracing::warn!("learned nickname {:?} is not readable: {e}", t.key);
                    None
                }
            })
            .collect()
    }

    /// Everything held (for export).
    pub fn data(&self) -> &UserData {
        &self.data
    }
}
