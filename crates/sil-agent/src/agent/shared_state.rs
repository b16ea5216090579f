//! A person's session state and φ on a fleet's database, so that any robot
//! resumes them ([`sil_memory::MemoryStore::keeps_person_state`]).
//!
//! The robot's state folder stays the working copy; the database holds
//! what the robots share, under a version per person:
//! - at start the stored state is written into the folder before it is
//!   read (a person new to the database brings the folder's state, which
//!   the first save stores — how a robot's own state joins the fleet);
//! - at the start of every turn a newer stored state is taken in;
//! - every save ([`Agent::save`]: every few turns, after a rating, at the
//!   end) stores the state over the version it follows. When another robot
//!   stored in between, the save is refused and this robot takes the newer
//!   state in, then saves again.
//!
//! Taking a newer state in loses no one's learning: the session state is
//! merged field by field ([`SessionState::merged`]: a field this robot
//! changed since it last shared keeps its value, the others take the
//! stored ones; a field both changed keeps this robot's), and φ adopts the
//! stored checkpoint and steps again on the triplets this robot stepped on
//! since it last shared ([`OnlineLearner::adopt`]) — so φ's steps add up
//! across robots. An EWC consolidation made on the robot that had to
//! take the other's φ in is not carried over; its next one is.
//!
//! Forgetting a person (`sil memory forget --all`) leaves a tombstone as
//! the stored state. A robot that meets it — at start, at a turn, or when
//! its save is refused — forgets what it holds of the person too (session
//! state, φ, the dialogue) instead of storing it again; its next save
//! starts the person afresh.

use super::Agent;
use crate::state::SessionState;
use crate::{Error, Result};
use sil_memory::{MemoryStore, PersonState, PersonStateWrite, PhiFiles, StateSaved};
use sil_models::phi::CheckpointFiles;
use sil_world::perception::{SemanticMap, TrackerConfig};
use std::path::{Path, PathBuf};

/// Saves tried before a save that keeps meeting newer states gives up.
const SAVE_TRIES: usize = 5;

/// What this robot last shared of the person (read or written).
#[derive(Debug)]
pub(super) struct Shared {
    /// The stored version it follows.
    version: i64,
    /// The session state as stored at that version.
    base: SessionState,
    /// φ's stored manifest at that version (it names the tensors' hash).
    phi_manifest: Option<Vec<u8>>,
    /// φ's stored checkpoint to adopt once the learner is open (at start).
    adopt: Option<PhiFiles>,
    /// The person was forgotten: φ forgets once the learner is open.
    forget_phi: bool,
}

impl Shared {
    /// Nothing shared yet at `version` (0: nothing stored; else a
    /// tombstone, whose φ is to be forgotten when `forget_phi`).
    fn fresh(version: i64, forget_phi: bool) -> Self {
        Self {
            version,
            base: SessionState::default(),
            phi_manifest: None,
            adopt: None,
            forget_phi,
        }
    }
}

/// Where an error about the stored state points.
fn stored_at(user: &str) -> PathBuf {
    PathBuf::from(format!("memory database: state of {user}"))
}

fn files(p: &PhiFiles) -> CheckpointFiles {
    CheckpointFiles {
        name: p.name.clone(),
        manifest: p.manifest.clone(),
        tensors: p.tensors.clone(),
    }
}

/// Who writes, for an operator reading the table.
fn writer() -> String {
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|h| h.trim().to_string())
        .unwrap_or_else(|_| "robot".into());
    format!("{host} pid {}", std::process::id())
}

/// At start, before the state folder `dir` is read: the stored session
/// state of `user` written into it, and what was shared.
pub(super) fn fetch(
    store: &dyn MemoryStore,
    user: &str,
    dir: &Path,
    config: &sil_core::CoreConfig,
) -> Result<Shared> {
    let Some(stored) = store.person_state(user, 0)? else {
        return Ok(Shared::fresh(0, false));
    };
    if stored.forgotten {
        // What the folder holds is from before the forgetting.
        SessionState::default().save(dir)?;
        return Ok(Shared::fresh(stored.version, true));
    }
    let base = SessionState::parse(&stored.session, &stored_at(user), config)?;
    base.save(dir)?;
    Ok(Shared {
        version: stored.version,
        base,
        phi_manifest: stored.phi.as_ref().map(|p| p.manifest.clone()),
        adopt: stored.phi,
        forget_phi: false,
    })
}

impl Agent {
    /// Right after start: φ becomes the stored checkpoint.
    pub(super) fn adopt_fetched_phi(&mut self) -> Result<()> {
        let Some(shared) = self.shared.as_mut() else {
            return Ok(());
        };
        if std::mem::take(&mut shared.forget_phi) {
            self.learner.forget()?;
        }
        if let Some(phi) = shared.adopt.take() {
            self.learner.adopt(&files(&phi))?;
            self.learner.mark_shared();
        }
        Ok(())
    }

    /// Takes in the person's state when another robot stored a newer one.
    pub(super) fn pull_person_state(&mut self) -> Result<()> {
        let Some(shared) = &self.shared else {
            return Ok(());
        };
        let newer = self
            .memory
            .store()
            .person_state(self.memory.user(), shared.version)?;
        match newer {
            Some(stored) => self.take_in(stored),
            None => Ok(()),
        }
    }

    /// Merges `stored` (newer than what was shared) into this robot's state.
    fn take_in(&mut self, stored: PersonState) -> Result<()> {
        let user = self.memory.user().to_string();
        if stored.forgotten {
            return self.forget_person(stored.version);
        }
        let theirs = SessionState::parse(&stored.session, &stored_at(&user), &self.config.core)?;
        let Some(shared) = self.shared.as_mut() else {
            return Ok(());
        };
        self.state.seen = self.seen.tracks().to_vec();
        let merged = SessionState::merged(&shared.base, &self.state, &theirs)?;
        if merged.seen != self.state.seen {
            self.seen = SemanticMap::from_tracks(merged.seen.clone(), TrackerConfig::default());
        }
        self.state = merged;
        if let Some(phi) = &stored.phi {
            if shared.phi_manifest.as_ref() != Some(&phi.manifest) {
                self.learner.adopt(&files(phi))?;
                tracing::info!(
                    "φ of {user} taken from the fleet's {} and {} step(s) of this robot taken again",
                    phi.name,
                    self.learner.unshared_steps()
                );
            }
        }
        shared.version = stored.version;
        shared.base = theirs;
        shared.phi_manifest = stored.phi.map(|p| p.manifest);
        Ok(())
    }

    /// The person was forgotten on the database (tombstone `version`):
    /// everything this robot holds of them goes too — the session state,
    /// φ, the dialogue and what it saw for them. Their memory was deleted
    /// with the tombstone and is read again empty.
    fn forget_person(&mut self, version: i64) -> Result<()> {
        tracing::info!(
            "{} was forgotten on the fleet's database; this robot forgets its state of them too",
            self.memory.user()
        );
        self.state = SessionState::default();
        self.seen = SemanticMap::from_tracks(Vec::new(), TrackerConfig::default());
        self.learner.forget()?;
        self.dialogue.clear();
        self.pending = None;
        self.last_episode = None;
        self.last_question = None;
        self.resolving = None;
        self.moved_on = false;
        self.similar_cache.clear();
        self.u_cache.clear();
        self.memory.refresh()?;
        if let Some(dir) = self.state_dir.clone() {
            self.state.save(&dir)?;
        }
        if let Some(shared) = self.shared.as_mut() {
            shared.version = version;
            shared.base = SessionState::default();
            shared.phi_manifest = None;
        }
        Ok(())
    }

    /// Stores the person's state (after [`Agent::save`] wrote the folder;
    /// `manifest` is φ's checkpoint just written there).
    pub(super) fn push_person_state(&mut self, dir: &Path, mut manifest: PathBuf) -> Result<()> {
        let by = writer();
        for _ in 0..SAVE_TRIES {
            let Some(shared) = &self.shared else {
                return Ok(());
            };
            // The manifest names the tensors' hash: the tensors (MBs) are
            // read only when it changed.
            let named = std::fs::read(&manifest).map_err(|e| Error::State {
                path: manifest.clone(),
                detail: e.to_string(),
            })?;
            let phi = if shared.phi_manifest.as_ref() == Some(&named) {
                None
            } else {
                let f = CheckpointFiles::read(&manifest)?;
                Some(PhiFiles {
                    name: f.name,
                    manifest: f.manifest,
                    tensors: f.tensors,
                })
            };
            let session = serde_json::to_string(&self.state).map_err(|e| Error::State {
                path: dir.to_path_buf(),
                detail: e.to_string(),
            })?;
            let user = self.memory.user().to_string();
            let write = PersonStateWrite {
                follows: shared.version,
                session: &session,
                phi: phi.as_ref(),
                by: &by,
            };
            match self.memory.store_mut().save_person_state(&user, &write)? {
                StateSaved::Saved(version) => {
                    if let Some(shared) = self.shared.as_mut() {
                        shared.version = version;
                        shared.base = self.state.clone();
                        if let Some(p) = phi {
                            shared.phi_manifest = Some(p.manifest);
                        }
                    }
                    self.learner.mark_shared();
                    return Ok(());
                }
                StateSaved::Conflict => {
                    let version = shared.version;
                    if let Some(stored) = self.memory.store().person_state(&user, version)? {
                        self.take_in(stored)?;
                    }
                    manifest = self.write_folder(dir)?;
                }
            }
        }
        Err(Error::Busy(format!(
            "the state of {} kept changing on other robots while this one saved it; it is kept in this robot's folder and stored at the next save",
            self.memory.user()
        )))
    }
}
