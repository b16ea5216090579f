//! `sil memory show|export|import|forget`: look into, move and prune the
//! memory database (`$SIL_HOME/memory.sqlite` unless `--db` or `SIL_DB`
//! names another file or a PostgreSQL database).

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use sil_memory::{
    export, import, ImportOptions, Memory, MemoryConfig, MemoryStore, TaughtKind, Teach,
};
use std::io::{BufReader, Read, Write};
use std::path::PathBuf;

use super::db::{Db, Store};

/// The database to use.
#[derive(Debug, Args)]
pub struct DbArg {
    /// The memory: a SQLite file, or a PostgreSQL URL
    /// (postgres://user:password@host:port/database) [default:
    /// $SIL_HOME/memory.sqlite].
    #[arg(long, global = true, env = "SIL_DB")]
    db: Option<String>,
}

/// `sil memory …`
#[derive(Debug, Subcommand)]
pub enum MemoryCommand {
    /// The users, or one user's episodes, semantic memory, procedures and preferences.
    Show {
        /// The user (default: list the users).
        #[arg(long)]
        user: Option<String>,
        /// Most recent episodes to list.
        #[arg(long, default_value_t = 10)]
        episodes: usize,
        #[command(flatten)]
        db: DbArg,
    },
    /// Write memory as JSON Lines (one line per user).
    Export {
        /// Users to export (default: all).
        #[arg(long)]
        user: Vec<String>,
        /// Output file (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        db: DbArg,
    },
    /// Read an export (a file, or - for standard input); users must not have memory yet.
    Import {
        /// The export.
        file: PathBuf,
        /// A person with more episodes than a memory keeps (2000): import
        /// the newest ones instead of refusing.
        #[arg(long)]
        newest: bool,
        #[command(flatten)]
        db: DbArg,
    },
    /// Move every person's memory to another database exactly (episode ids
    /// kept, both exports compared afterwards): a robot's SQLite file into
    /// the fleet's PostgreSQL, or back. The target must hold no memory.
    Migrate {
        /// The source: `sqlite:PATH`, a path, or a PostgreSQL URL.
        #[arg(long)]
        from: String,
        /// The target, likewise (created where it is a new file).
        #[arg(long)]
        to: String,
    },
    /// Forget a taught procedure, a preference, a learned nickname, or everything of a user.
    Forget {
        /// The user.
        #[arg(long)]
        user: String,
        /// An alias phrase to forget.
        #[arg(long, conflicts_with_all = ["preference", "learned", "all"])]
        procedure: Option<String>,
        /// A preference to forget.
        #[arg(long, conflicts_with_all = ["learned", "all"])]
        preference: Option<String>,
        /// A nickname learned from interaction to forget.
        #[arg(long, conflicts_with = "all")]
        learned: Option<String>,
        /// All of the user's memory.
        #[arg(long)]
        all: bool,
        #[command(flatten)]
        db: DbArg,
    },
}

fn db_of(db: &DbArg) -> Result<Db> {
    Db::from_arg(db.db.as_deref())
}

/// Runs `sil memory …`.
pub fn run(command: MemoryCommand) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match command {
        MemoryCommand::Show { user, episodes, db } => {
            let named = db.db.is_some();
            let db = db_of(&db)?;
            if db.is_missing() && !named {
                writeln!(out, "no memory yet")?;
                return Ok(());
            }
            let store = db.open_to_read()?;
            match user {
                None => {
                    let users = store.users()?;
                    if users.is_empty() {
                        writeln!(out, "no memory in {}", db.describe())?;
                    }
                    for u in users {
                        let data = store.load(&u)?;
                        writeln!(
                            out,
                            "{u}\t{} episodes\t{} procedures\t{} preferences\t{} learned",
                            data.episodes.len(),
                            data.procedures.current.len(),
                            data.preferences.current.len(),
                            data.learned.current.len()
                        )?;
                    }
                }
                Some(u) => show_user(&mut out, store, &u, episodes)?,
            }
        }
        MemoryCommand::Export {
            user,
            out: file,
            db,
        } => {
            let store = db_of(&db)?.open_to_read()?;
            let users = (!user.is_empty()).then_some(user.as_slice());
            let n = match file {
                Some(path) => {
                    let f = std::fs::File::create(&path)
                        .with_context(|| format!("creating {}", path.display()))?;
                    export(&store, users, std::io::BufWriter::new(f))?
                }
                None => export(&store, users, &mut out)?,
            };
            eprintln!("exported {n} user(s)");
        }
        MemoryCommand::Migrate { from, to } => {
            let (from, to) = (Db::from_arg(Some(&from))?, Db::from_arg(Some(&to))?);
            anyhow::ensure!(from != to, "--from and --to are the same database");
            let source = from.open_to_read()?;
            let mut target = to.open()?;
            let r = sil_memory::migrate(&source, &mut target)
                .with_context(|| format!("migrating {} to {}", from.describe(), to.describe()))?;
            writeln!(
                out,
                "moved {} {} and {} episodes from {} to {}; both export the same {} bytes",
                r.users,
                if r.users == 1 { "person" } else { "people" },
                r.episodes,
                from.describe(),
                to.describe(),
                r.export_bytes
            )?;
            if r.states > 0 {
                writeln!(out, "and the session state and φ of {} of them", r.states)?;
            }
        }
        MemoryCommand::Import { file, newest, db } => {
            let mut store = db_of(&db)?.open()?;
            let options = ImportOptions {
                newest,
                ..ImportOptions::default()
            };
            let mut text = Vec::new();
            if file.as_os_str() == "-" {
                std::io::stdin().lock().read_to_end(&mut text)?;
            } else {
                std::fs::File::open(&file)
                    .and_then(|mut f| f.read_to_end(&mut text))
                    .with_context(|| format!("reading {}", file.display()))?;
            }
            // Not while a chat serves one of the people in the file.
            let home = sil_models::sil_home()?;
            let _locks = people_in(&text)
                .iter()
                .map(|u| sil_agent::PersonLock::acquire(&super::session::state_dir(&home, u), u))
                .collect::<std::result::Result<Vec<_>, _>>()?;
            let report = import(&mut store, BufReader::new(text.as_slice()), &options)?;
            for (user, n) in &report.left_out {
                writeln!(
                    out,
                    "left out the {n} oldest episode(s) of {user}: a memory keeps {}",
                    options.memory.capacity
                )?;
            }
            writeln!(
                out,
                "imported {} episode(s) of {}",
                report.episodes,
                report.users.join(", ")
            )?;
        }
        MemoryCommand::Forget {
            user,
            procedure,
            preference,
            learned,
            all,
            db,
        } => {
            let mut store = db_of(&db)?.open_existing()?;
            // Not while a chat serves this person: it would write back what
            // is forgotten.
            let state = super::session::state_dir(&sil_models::sil_home()?, &user);
            let _lock = sil_agent::PersonLock::acquire(&state, &user)?;
            if all {
                if !store.users()?.contains(&user) && !has_state(&state) {
                    bail!("there is no memory of {user:?} to forget");
                }
                store.delete_user(&user)?;
                // Beliefs, recent places and φ are memory too.
                forget_state(&state)?;
                writeln!(out, "forgot all memory of {user}")?;
                return Ok(());
            }
            let (kind, phrase) = match (procedure, preference, learned) {
                (Some(p), None, None) => (TaughtKind::Procedure, p),
                (None, Some(p), None) => (TaughtKind::Preference, p),
                (None, None, Some(p)) => (TaughtKind::Learned, p),
                _ => bail!(
                    "say what to forget: --procedure PHRASE, --preference KEY, --learned PHRASE or --all"
                ),
            };
            let mut memory = Memory::open(store, &user, MemoryConfig::default())?;
            if memory.table(kind).get(&phrase).is_none() {
                bail!("{user} has no {} {phrase:?}", kind.as_str());
            }
            memory.teach(&[Teach::Forget {
                kind,
                phrase: phrase.clone(),
            }])?;
            writeln!(out, "forgot the {} {phrase:?} of {user}", kind.as_str())?;
        }
    }
    Ok(())
}

/// The people an export names, line by line (lines that do not parse are
/// left to the import, which names them).
fn people_in(text: &[u8]) -> Vec<String> {
    #[derive(serde::Deserialize)]
    struct Person {
        user: String,
    }
    text.split(|b| *b == b'\n')
        .filter_map(|line| serde_json::from_slice::<Person>(line).ok())
        .map(|p| p.user)
        .filter(|u| sil_memory::check_user(u).is_ok())
        .collect()
}

/// Whether `state` holds anything besides its lock.
fn has_state(state: &std::path::Path) -> bool {
    std::fs::read_dir(state).is_ok_and(|entries| {
        entries
            .flatten()
            .any(|e| e.file_name() != sil_agent::LOCK_FILE)
    })
}

/// Removes everything in a person's state folder but its lock.
fn forget_state(state: &std::path::Path) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(state) else {
        return Ok(());
    };
    for e in entries.flatten() {
        if e.file_name() == sil_agent::LOCK_FILE {
            continue;
        }
        let path = e.path();
        let removed = if path.is_dir() {
            std::fs::remove_dir_all(&path)
        } else {
            std::fs::remove_file(&path)
        };
        removed.with_context(|| format!("removing {}", path.display()))?;
    }
    Ok(())
}

fn show_user(out: &mut impl Write, store: Store, user: &str, recent: usize) -> Result<()> {
    let config = MemoryConfig {
        capacity: usize::MAX / 2,
        ..MemoryConfig::default()
    };
    let memory = Memory::open(store, user, config)?;
    writeln!(out, "user {user}: {} episodes", memory.len())?;
    for (id, e) in memory.episodes().rev().take(recent) {
        writeln!(
            out,
            "  #{id} [{}] {:?} → {:?} ({:?}, ρ {:.2}{})",
            e.task_type,
            e.input,
            e.response,
            e.context.outcome,
            e.rho,
            if e.clarification_asked { ", asked" } else { "" }
        )?;
    }
    for (task, p) in memory.semantic_all() {
        writeln!(
            out,
            "  {task}: {} attempts, {:.0} % success, {} clarifications, mean ρ {:.2}",
            p.attempts,
            100.0 * p.success_rate().unwrap_or(0.0),
            p.clarifications,
            p.mean_rho
        )?;
        for (label, list) in [
            ("succeeded", &p.success_patterns),
            ("failed", &p.failure_patterns),
            ("asked about", &p.clarification_triggers),
        ] {
            for pat in list.iter().take(3) {
                writeln!(
                    out,
                    "    {label} ×{}: {} (e.g. {:?})",
                    pat.count, pat.key, pat.example
                )?;
            }
        }
        if let Some(c) = p.convergence.last() {
            writeln!(
                out,
                "    converged over {} episode(s) up to #{} (mean ρ {:.2})",
                c.episodes, c.last_episode, c.mean_rho
            )?;
        }
    }
    for (label, table) in [
        ("procedure", memory.procedures()),
        ("preference", memory.preferences()),
    ] {
        for t in table.current.values() {
            let source = t
                .source_episode
                .map_or_else(|| "-".to_string(), |s| format!("#{s}"));
            let by = t.origin.as_ref().map_or_else(String::new, |o| {
                format!(", read by {} from {:?}", o.by, o.said)
            });
            writeln!(
                out,
                "  {label} {:?} = {} (taught in {source}{by})",
                t.key, t.value
            )?;
        }
        if !table.history.is_empty() {
            writeln!(
                out,
                "  {} earlier {label} definition(s)",
                table.history.len()
            )?;
        }
    }
    // Learned nicknames are not taught: they carry their evidence.
    for (t, l) in memory.learned_names() {
        let by = t.origin.as_ref().map_or_else(String::new, |o| {
            format!(", last by {} from {:?}", o.by, o.said)
        });
        writeln!(
            out,
            "  learned {:?} = {} {} (confirmed {}×, contradicted {}×, since {}, last {}{by})",
            t.key,
            match l.target {
                sil_memory::Target::Place(_) => "place",
                sil_memory::Target::Object(_) => "object",
            },
            l.target.key(),
            l.confirmed,
            l.contradicted,
            utc_minute(l.first_ms),
            utc_minute(l.last_ms),
        )?;
    }
    if !memory.learned().history.is_empty() {
        writeln!(
            out,
            "  {} earlier learned evidence record(s)",
            memory.learned().history.len()
        )?;
    }
    Ok(())
}

/// Unix ms as "YYYY-MM-DD HH:MM UTC" (the raw number when out of range).
fn utc_minute(ms: i64) -> String {
    match time::OffsetDateTime::from_unix_timestamp(ms.div_euclid(1000)) {
        Ok(t) => format!(
            "{:04}-{:02}-{:02} {:02}:{:02} UTC",
            t.year(),
            u8::from(t.month()),
            t.day(),
            t.hour(),
            t.minute()
        ),
        Err(_) => format!("{ms} ms"),
    }
}
