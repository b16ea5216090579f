//! `sil chat`: talk to the simulated robot. On a terminal it is a REPL with
//! line editing and history; otherwise it reads one utterance per line from
//! standard input and answers each in turn (scriptable). `--json` prints
//! every event as one JSON line.

use super::session::{self, Persistence, SessionArgs};
use anyhow::{Context, Result};
use clap::Args;
use sil_agent::{Agent, Event};
use sil_world::Point;
use std::io::{BufRead, IsTerminal, Write};
use std::path::{Path, PathBuf};

/// `sil chat …`
#[derive(Debug, Args)]
pub struct ChatArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// Print every event as a JSON line.
    #[arg(long)]
    pub json: bool,
    /// Keep nothing: memory in the process only, no φ checkpoint or beliefs saved.
    #[arg(long)]
    pub ephemeral: bool,
}

const HELP: &str = "Talk to the robot in plain English, e.g. \"go to the kitchen\", \
\"go there and return here\", \"what was the last location you visited?\", \
\"when I say patrol now, I mean go to the corridor and then the kitchen\".
Commands: /beliefs  the shared beliefs and ρ
          /memory   what the robot remembers of you
          /map [FILE.png|FILE.svg]  a picture of the map with the path driven (default sil-map.png)
          /help     this text
          /quit     leave (also Ctrl-D)";

/// The chat loop's own state.
struct Chat {
    agent: Agent,
    json: bool,
    path: Vec<Point>,
}

impl Chat {
    /// One line from the user: a slash command or a turn. `false` to leave.
    fn line(&mut self, line: &str, out: &mut dyn Write) -> Result<bool> {
        let trimmed = line.trim();
        if let Some(cmd) = trimmed.strip_prefix('/') {
            let mut parts = cmd.split_whitespace();
            match parts.next().unwrap_or("") {
                "quit" | "exit" | "q" => return Ok(false),
                "help" | "?" => writeln!(out, "{HELP}")?,
                "beliefs" => self.beliefs(out)?,
                "memory" => self.memory(out)?,
                "map" => {
                    let file = PathBuf::from(parts.next().unwrap_or("sil-map.png"));
                    self.map(&file)?;
                    writeln!(out, "wrote {}", file.display())?;
                }
                other => writeln!(out, "unknown command /{other}; /help lists them")?,
            }
            return Ok(true);
        }
        let json = self.json;
        let mut write_err = None;
        let report = self.agent.turn(line, &mut |e: Event| {
            if let Err(e) = write_event(json, &e, out) {
                write_err.get_or_insert(e);
            }
        });
        if let Some(e) = write_err {
            return Err(e.into());
        }
        self.path.extend(report.path);
        out.flush()?;
        Ok(true)
    }

    /// Says that a line was no text (not UTF-8) and was not read; the
    /// chat goes on with the next line.
    fn unreadable(&self, out: &mut dyn Write) -> Result<()> {
        let e = Event::reply("I could not read that line: it is not UTF-8 text. Nothing was done.");
        write_event(self.json, &e, out)?;
        out.flush()?;
        Ok(())
    }

    fn beliefs(&self, out: &mut dyn Write) -> Result<()> {
        match self.agent.beliefs() {
            None => writeln!(out, "no beliefs yet: say a command first")?,
            Some(b) => {
                writeln!(
                    out,
                    "ρ = {:.3}  k^H = {:.3}  k^A = {:.3}  turns in history: {}",
                    b.alignment(),
                    b.human.k(),
                    b.agent.k(),
                    b.agent.history.len()
                )?;
                if let sil_core::ActorModel::Human(m) = &b.human.model {
                    writeln!(
                        out,
                        "your style: verbosity {:.2}, formality {:.2}, specificity {:.2}",
                        m.style.verbosity, m.style.formality, m.style.specificity
                    )?;
                }
            }
        }
        Ok(())
    }

    fn memory(&self, out: &mut dyn Write) -> Result<()> {
        let m = self.agent.memory();
        writeln!(out, "{} episodes of user {}", m.len(), m.user())?;
        for (id, e) in m.episodes().rev().take(5) {
            let ok = if e.success { "ok" } else { "failed" };
            writeln!(out, "  #{id} [{ok}] \"{}\" → {}", e.input, e.response)?;
        }
        for (kind, table) in [("alias", m.procedures()), ("preference", m.preferences())] {
            for t in table.current.values() {
                writeln!(out, "  {kind} \"{}\" = {}", t.key, t.value)?;
            }
        }
        for n in sil_agent::nicknames(m, self.agent.world()) {
            let how = match n.standing {
                sil_agent::Standing::Trusted => "used without asking",
                sil_agent::Standing::Confirm => "confirmed when said",
            };
            writeln!(
                out,
                "  learned \"{}\" = {} (confirmed {}×, contradicted {}×; {how})",
                n.phrase,
                sil_agent::display_name(self.agent.world(), &n.target),
                n.evidence.confirmed,
                n.evidence.contradicted
            )?;
        }
        Ok(())
    }

    fn map(&self, file: &Path) -> Result<()> {
        let overlay = sil_world::render::Overlay {
            path: (!self.path.is_empty()).then_some(&self.path[..]),
            labels: true,
            crop: true,
        };
        sil_world::render::render(self.agent.world(), &overlay, file)?;
        Ok(())
    }
}

/// An event for a person to read.
fn show(e: &Event, out: &mut dyn Write) -> std::io::Result<()> {
    match e {
        Event::Reply { text, .. } => writeln!(out, "robot: {text}"),
        Event::Clarification { question, .. } => writeln!(out, "robot: {question}"),
        Event::Progress { text, .. } => writeln!(out, "  … {text}"),
        Event::Pose { .. } | Event::Belief(_) | Event::Done { .. } => Ok(()),
    }
}

/// Runs `sil chat`.
pub fn run(args: ChatArgs) -> Result<()> {
    let persistence = if args.ephemeral {
        Persistence::None
    } else {
        Persistence::Home
    };
    let agent = session::open(&args.session, persistence)?;
    let mut chat = Chat {
        agent,
        json: args.json,
        path: Vec::new(),
    };
    let stdout = std::io::stdout();
    let result = if std::io::stdin().is_terminal() && !args.json {
        repl(&mut chat)
    } else {
        let stdin = std::io::stdin().lock();
        let mut out = stdout.lock();
        let mut go = Ok(());
        // Lines as bytes: one that is not UTF-8 is answered and skipped,
        // never the end of the chat.
        for line in stdin.split(b'\n') {
            let bytes = line.context("reading standard input")?;
            let bytes = bytes.strip_suffix(b"\r").unwrap_or(&bytes);
            let said = match std::str::from_utf8(bytes) {
                Ok(text) => chat.line(text, &mut out),
                Err(_) => chat.unreadable(&mut out).map(|()| true),
            };
            match said {
                Ok(true) => {}
                Ok(false) => break,
                Err(e) => {
                    go = Err(e);
                    break;
                }
            }
        }
        go
    };
    chat.agent.save().context("saving the session")?;
    result
}

/// One event as a JSON line (`--json`) or as the terminal shows it.
fn write_event(json: bool, e: &Event, out: &mut dyn Write) -> std::io::Result<()> {
    if json {
        let s = serde_json::to_string(e).map_err(std::io::Error::other)?;
        writeln!(out, "{s}")
    } else {
        show(e, out)
    }
}

fn repl(chat: &mut Chat) -> Result<()> {
    let mut rl = rustyline::DefaultEditor::new()?;
    let history = sil_models::sil_home()
        .ok()
        .map(|h| h.join("chat_history.txt"));
    if let Some(h) = &history {
        // No history yet is fine.
        let _ = rl.load_history(h);
    }
    println!(
        "SIL in the {} world (user {}). /help for commands, Ctrl-D to leave.",
        chat.agent.world().name(),
        chat.agent.memory().user()
    );
    loop {
        match rl.readline("you> ") {
            Ok(line) => {
                if !line.trim().is_empty() {
                    let _ = rl.add_history_entry(line.as_str());
                }
                let mut out = std::io::stdout().lock();
                if !chat.line(&line, &mut out)? {
                    break;
                }
            }
            Err(rustyline::error::ReadlineError::Interrupted) => {
                println!("(Ctrl-C: type /quit or press Ctrl-D to leave)");
            }
            Err(rustyline::error::ReadlineError::Eof) => break,
            Err(e) => return Err(e.into()),
        }
    }
    if let Some(h) = &history {
        if let Some(dir) = h.parent() {
            std::fs::create_dir_all(dir)?;
        }
        rl.save_history(h)?;
    }
    Ok(())
}
