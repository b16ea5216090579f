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
        state.fit(config);
        Ok(state)
    }

    /// Reads a state kept elsewhere (a fleet's database), as [`Self::load`]
    /// reads the file; `from` names the place in an error.
    pub fn parse(text: &str, from: &Path, config: &CoreConfig) -> Result<Self> {
        let mut state: Self = serde_json::from_str(text).map_err(|e| Error::State {
            path: from.to_path_buf(),
            detail: format!("not a session state ({e})"),
        })?;
        state.fit(config);
        Ok(state)
    }

    /// Beliefs saved under another configuration (dimension, ablations)
    /// start afresh.
    fn fit(&mut self, config: &CoreConfig) {
        if self.beliefs.as_ref().is_some_and(|b| b.config() != config) {
            tracing::info!("saved beliefs used other settings; starting them afresh");
            self.beliefs = None;
        }
    }

    /// Two robots' states of one person brought together, field by field:
    /// where `mine` changed a field since `base` (the state both last
    /// shared) it is kept, otherwise `theirs` is taken. A field both
    /// changed keeps `mine` (the later writer's).
    pub fn merged(base: &Self, mine: &Self, theirs: &Self) -> Result<Self> {
        let value = |s: &Self| {
            serde_json::to_value(s).map_err(|e| Error::State {
                path: PathBuf::from(STATE_FILE),
                detail: e.to_string(),
            })
        };
        let (base, mine, mut out) = (value(base)?, value(mine)?, value(theirs)?);
        if let (Some(base), Some(mine), Some(out)) =
            (base.as_object(), mine.as_object(), out.as_object_mut())
        {
            for (key, v) in mine {
                if base.get(key) != Some(v) {
                    out.insert(key.clone(), v.clone());
                }
            }
        }
        serde_json::from_value(out).map_err(|e| Error::State {
            path: PathBuf::from(STATE_FILE),
            detail: e.to_string(),
        })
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_robot_keeps_the_fields_it_changed() {
        let base = SessionState {
            visited_places: vec!["kitchen".into()],
            ..SessionState::default()
        };
        let mine = SessionState {
            terse: Some(true),
            visited_places: vec!["lab".into(), "kitchen".into()],
            ..base.clone()
        };
        let theirs = SessionState {
            ask_readiness_steps: 2,
            visited_places: vec!["toilet".into(), "kitchen".into()],
            ..base.clone()
        };
        let m = SessionState::merged(&base, &mine, &theirs).unwrap();
        assert_eq!(m.terse, Some(true));
        assert_eq!(m.ask_readiness_steps, 2);
        assert_eq!(m.visited_places, mine.visited_places, "both changed: mine");
        assert_eq!(SessionState::merged(&base, &base, &theirs).unwrap(), theirs);
    }
}
