//! Export and import of memory as JSON Lines: one line per user, holding
//! that user's whole memory (episodes with their latents, semantic memory,
//! procedures and preferences with their history). Importing writes each
//! user in one transaction and refuses a user who already has memory.

use crate::store::{MemoryStore, UserData};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};

/// Format version of an export line.
const FORMAT: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
struct Line {
    format: u32,
    user: String,
    memory: UserData,
}

/// Writes the memory of `users` (all users for `None`) to `out`; returns how many.
pub fn export<S: MemoryStore>(
    store: &S,
    users: Option<&[String]>,
    mut out: impl Write,
) -> Result<usize> {
    let all;
    let users = match users {
        Some(u) => u,
        None => {
            all = store.users()?;
            &all
        }
    };
    for user in users {
        let line = Line {
            format: FORMAT,
            user: user.clone(),
            memory: store.load(user)?,
        };
        serde_json::to_writer(&mut out, &line).map_err(|e| Error::BadRecord {
            line: None,
            detail: e.to_string(),
        })?;
        out.write_all(b"\n")?;
    }
    out.flush()?;
    Ok(users.len())
}

/// What an import did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImportReport {
    /// Users imported.
    pub users: Vec<String>,
    /// Episodes imported.
    pub episodes: usize,
}

/// Reads an export from `input` into `store`. Every line is parsed and
/// checked before anything is written.
pub fn import<S: MemoryStore>(store: &mut S, input: impl BufRead) -> Result<ImportReport> {
    let mut lines = Vec::new();
    for (i, text) in input.lines().enumerate() {
        let text = text?;
        if text.trim().is_empty() {
            continue;
        }
        let line: Line = serde_json::from_str(&text).map_err(|e| Error::BadRecord {
            line: Some(i + 1),
            detail: e.to_string(),
        })?;
        if line.format != FORMAT {
            return Err(Error::BadRecord {
                line: Some(i + 1),
                detail: format!("export format {} (this build reads {FORMAT})", line.format),
            });
        }
        if let Some((_, e)) = line
            .memory
            .episodes
            .iter()
            .find(|(_, e)| e.user != line.user)
        {
            return Err(Error::BadRecord {
                line: Some(i + 1),
                detail: format!(
                    "an episode of user {:?} inside user {:?}",
                    e.user, line.user
                ),
            });
        }
        lines.push(line);
    }
    let mut report = ImportReport::default();
    for line in lines {
        store.import_user(&line.user, &line.memory)?;
        report.episodes += line.memory.episodes.len();
        report.users.push(line.user);
    }
    Ok(report)
}
