//! The session state that survives a restart beside memory and φ: the
//! beliefs with their influence matrices and the human model, the
//! dialogue's referents, the previous plan, taught reply settings and the
//! agent's perception map.
//! One JSON file, written atomically (temporary file, then rename).

use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sil_core::plan::Plan;
use sil_core::{CoreConfig, SharedBeliefs};
use std::path::{Path, PathBuf};

/// The file name inside the state folder.
pub const STATE_FILE: &str = "session.json";

/// What is kept.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SessionState {
    /// B^H, B^A, W_HA, W_AH and Ψ (None before the first command).
    pub beliefs: Option<SharedBeliefs>,
    /// The dialogue's places, newest first.
    pub recent_places: Vec<String>,
    /// The places the robot went to, newest first.
    pub visited_places: Vec<String>,
    /// The previous plan ("do that again").
    pub last_plan: Option<Plan>,
    /// Taught: ask before risky actions.
    pub confirm: Option<bool>,
    /// Taught: short replies.
    pub terse: Option<bool>,
    /// Learned from the checkboxes of explicit feedback: by how many steps
    /// this person wants to be asked more readily (> 0) or less readily
    /// (< 0) when the words are uncertain; see
    /// [`crate::Agent::ask_readiness`].
    pub ask_readiness_steps: i32,
    /// The agent's perception map (what it has seen where).
    pub seen: Vec<sil_world::perception::Track>,
}

fn file(dir: &Path) -> PathBuf {
    dir.join(STATE_FILE)
}

impl SessionState {
    /// Loads the state from `dir` (empty when there is none). Beliefs saved
    /// under another configuration (dimension, ablations) are started afresh.
    pub fn load(dir: &Path, config: &CoreConfig) -> Result<Self> {
        let path = file(dir);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Self::default()),
            Err(e) => {
                return Err(Error::State {
                    path,
                    detail: e.to_string(),
                })
            }
        };
        let mut state: Self = serde_json::from_str(&text).map_err(|e| Error::State {
            path: path.clone(),
            detail: format!("not a session state ({e}); move it away to start afresh"),
        })?;
        if let Some(b) = &state.beliefs {
            if b.config() != config {
                tracing::info!("saved beliefs used other settings; starting them afresh");
                state.beliefs = None;
            }
        }
        Ok(state)
    }

    /// Writes the state to `dir` atomically.
    pub fn save(&self, dir: &Path) -> Result<()> {
        let path = file(dir);
        let err = |e: std::io::Error| Error::State {
            path: path.clone(),
            detail: e.to_string(),
        };
        std::fs::create_dir_all(dir).map_err(err)?;
        let text = serde_json::to_string(self).map_err(|e| Error::State {
            path: path.clone(),
            detail: e.to_string(),
        })?;
        // A temporary file of this writer's own; removed when it cannot be
        // completed (a full disk), so nothing is left behind.
        let tmp = dir.join(format!(".{STATE_FILE}.{}.tmp", std::process::id()));
        if let Err(e) = std::fs::write(&tmp, text).and_then(|()| std::fs::rename(&tmp, &path)) {
            let _ = std::fs::remove_file(&tmp);
            return Err(err(e));
        }
        Ok(())
    }
}
