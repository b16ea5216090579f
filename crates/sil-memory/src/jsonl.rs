//! Export and import of memory as JSON Lines: one line per user, holding
//! that user's whole memory (episodes with their latents, semantic memory,
//! procedures and preferences with their history). Importing writes each
//! user in one transaction and refuses a user who already has memory.

use crate::error::invalid;
use crate::store::{MemoryStore, UserData};
use crate::MemoryConfig;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::io::{BufRead, Write};

/// Format version of an export line.
const FORMAT: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
    /// Older episodes left out to fit the capacity, per user (only with
    /// [`ImportOptions::newest`]).
    pub left_out: Vec<(String, usize)>,
}

/// What an import accepts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImportOptions {
    /// Episodes a person may have and the latents' dimension: those of the
    /// memory that will open them.
    pub memory: MemoryConfig,
    /// With more episodes than the capacity, import the newest ones
    /// (and say how many were left out) instead of refusing.
    pub newest: bool,
}

/// Longest text of an episode's utterance, in bytes (the agent accepts no
/// longer command).
pub const MAX_INPUT: usize = 2000;
/// Longest text of an episode's reply, detail, task type or taught key, in bytes.
pub const MAX_FIELD: usize = 16 * 1024;

/// Whether `user` is a name a person may have: 1 to 64 characters, none a
/// control character, no space around it.
pub fn check_user(user: &str) -> Result<()> {
    if user.is_empty()
        || user.chars().count() > 64
        || user.chars().any(char::is_control)
        || user.trim() != user
    {
        return Err(invalid(format!(
            "a user name must be 1 to 64 printable characters without surrounding spaces, not {:?}",
            user.chars().take(80).collect::<String>()
        )));
    }
    Ok(())
}

fn check_vector(v: &[f32], what: &str) -> Result<()> {
    if v.iter().any(|x| !x.is_finite()) {
        return Err(invalid(format!("{what} holds a value that is not finite")));
    }
    Ok(())
}

fn check_text(text: &str, what: &str, max: usize) -> Result<()> {
    if text.len() > max {
        return Err(invalid(format!(
            "{what} is {} bytes long; at most {max} are accepted",
            text.len()
        )));
    }
    Ok(())
}

/// Checks one user's memory as the database and the agent will need it.
fn check_memory(data: &UserData, config: &MemoryConfig) -> Result<()> {
    for (id, e) in &data.episodes {
        let what = |field: &str| format!("episode {id}: {field}");
        if e.latent.len() != config.dim {
            return Err(invalid(format!(
                "episode {id}: a latent of {} values; this memory's latents have {}",
                e.latent.len(),
                config.dim
            )));
        }
        check_vector(&e.latent, &what("the latent"))?;
        check_vector(&e.human.z, &what("the human belief"))?;
        check_vector(&e.agent.z, &what("the agent belief"))?;
        for (x, field) in [
            (e.rho, "rho"),
            (e.human.k, "the human confidence"),
            (e.agent.k, "the agent confidence"),
        ] {
            if !x.is_finite() {
                return Err(invalid(what(&format!("{field} is not finite"))));
            }
        }
        check_text(&e.input, &what("the utterance"), MAX_INPUT)?;
        check_text(&e.response, &what("the reply"), MAX_FIELD)?;
        check_text(&e.task_type, &what("the task type"), MAX_FIELD)?;
        check_text(&e.context.detail, &what("the outcome's detail"), MAX_FIELD)?;
        let plan = serde_json::to_string(&e.context.plan).unwrap_or_default();
        check_text(&plan, &what("the plan"), MAX_FIELD)?;
    }
    for table in [&data.procedures, &data.preferences, &data.learned] {
        for t in table.current.values() {
            check_text(&t.key, "a taught key", MAX_FIELD)?;
            let value = serde_json::to_string(&t.value).unwrap_or_default();
            check_text(&value, &format!("what {:?} means", t.key), MAX_FIELD)?;
        }
    }
    Ok(())
}

/// Reads an export from `input` into `store`. Every line is parsed and
/// checked — names, latents' dimension and finiteness, text sizes, the
/// capacity, and that no person in it has memory already — before
/// anything is written; each person is then written in one transaction.
pub fn import<S: MemoryStore>(
    store: &mut S,
    input: impl BufRead,
    options: &ImportOptions,
) -> Result<ImportReport> {
    let mut lines = Vec::new();
    let mut report = ImportReport::default();
    for (i, text) in input.lines().enumerate() {
        let text = text?;
        if text.trim().is_empty() {
            continue;
        }
        let bad = |detail: String| Error::BadRecord {
            line: Some(i + 1),
            detail,
        };
        let mut line: Line = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
        if line.format != FORMAT {
            return Err(bad(format!(
                "export format {} (this build reads {FORMAT})",
                line.format
            )));
        }
        check_user(&line.user).map_err(|e| bad(e.to_string()))?;
        if let Some((_, e)) = line
            .memory
            .episodes
            .iter()
            .find(|(_, e)| e.user != line.user)
        {
            return Err(bad(format!(
                "an episode of user {:?} inside user {:?}",
                e.user, line.user
            )));
        }
        if lines.iter().any(|l: &Line| l.user == line.user) {
            return Err(bad(format!("user {:?} is in the file twice", line.user)));
        }
        check_memory(&line.memory, &options.memory).map_err(|e| bad(e.to_string()))?;
        let capacity = options.memory.capacity.max(1);
        let n = line.memory.episodes.len();
        if n > capacity {
            if !options.newest {
                return Err(bad(format!(
                    "user {:?} has {n} episodes; a person's memory keeps {capacity} —                      import the newest {capacity} (--newest) or raise the capacity",
                    line.user
                )));
            }
            line.memory
                .episodes
                .sort_by_key(|(id, e)| (e.timestamp_ms, *id));
            line.memory.episodes.drain(..n - capacity);
            report.left_out.push((line.user.clone(), n - capacity));
        }
        if !store.load(&line.user)?.is_empty() {
            return Err(bad(format!(
                "user {:?} already has memory; forget it first",
                line.user
            )));
        }
        lines.push(line);
    }
    for line in lines {
        store.import_user(&line.user, &line.memory)?;
        report.episodes += line.memory.episodes.len();
        report.users.push(line.user);
    }
    Ok(report)
}
