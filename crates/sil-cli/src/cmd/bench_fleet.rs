//! `sil bench fleet`: a fleet's robots on one memory database. Each robot
//! is an agent on a thread of its own (the models loaded once for all),
//! with a state folder of its own and the simulator unpaced. Every robot
//! serves every one of `--people` people in turn, `--turns` commands each
//! (a visit: the person's memory, session state and φ resumed from the
//! database, the commands, a save), robots 2k and 2k+1 visiting the same
//! person at the same time — so people move between robots and two robots
//! write one person at once. The robots' counts run 1, 2, 4 … up to
//! `--agents`, each count with people of its own; beside them one robot on
//! a SQLite file in a temporary folder, the single-robot figure. Every
//! count says the same commands (robot r to person p: `sil bench turn`'s
//! workload) with the embedders' caches off, so counts differ only in the
//! robots and the store; an untimed warm-up runs first. `--think-ms`
//! gives the people a pause between one command's end and their next (0:
//! the robots talk back to back, the machine's cores as the limit; with a
//! pause the robots leave the cores to the database much as a fleet of
//! robots on computers of their own would).
//!
//! Per turn: its wall time (the save every tenth turn included), the time
//! spent in the store's memory calls (episodes, semantic entries, taught
//! words, revisions: database round trips with their encoding; the
//! in-process retrieval is not counted) and apart from it in its
//! person-state calls (session state and φ, read or written), the calls
//! (each one transaction) and the bytes on the loopback interface (both ways, TCP
//! headers included; the database must be on loopback for that column to
//! mean anything). Errors are turns that said the memory was unreachable
//! or something went wrong. Afterwards every person's episodes in the
//! database are compared with the episode ids the robots' commits got
//! back: an id missing is a lost write, a stored episode no commit
//! returned a duplicate.

use super::db::{Db, Store};
use super::session::{self, Prepared, SessionArgs, Shared};
use super::turn_bench::{percentile, utterance};
use anyhow::{bail, Context, Result};
use clap::Args;
use serde::Serialize;
use sil_agent::SimulatedRobot;
use sil_memory::{
    Committed, MemoryStore, PersonState, PersonStateWrite, StateSaved, TurnWrite, UserData,
};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Arguments of `sil bench fleet`.
#[derive(Debug, Clone, Args)]
pub struct FleetBenchArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// The most robots at once (the counts run 1, 2, 4 … up to it).
    #[arg(long, default_value_t = 8)]
    pub agents: usize,
    /// The robot counts to measure instead of 1, 2, 4 … `--agents`
    /// (e.g. `--counts 8`).
    #[arg(long, value_delimiter = ',')]
    pub counts: Vec<usize>,
    /// People each robot serves, one visit each.
    #[arg(long, default_value_t = 50)]
    pub people: usize,
    /// Commands per visit.
    #[arg(long, default_value_t = 20)]
    pub turns: usize,
    /// A person's pause between a command's end and their next, in ms
    /// (not counted in the turn's latency; counted in turns per second).
    #[arg(long, default_value_t = 0)]
    pub think_ms: u64,
    /// Write the results as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// What a store's calls cost, as one robot's wrapper counts them.
#[derive(Debug, Default, Clone)]
struct Calls {
    calls: u64,
    /// Seconds in memory calls.
    seconds: f64,
    /// Seconds in person-state calls.
    state_seconds: f64,
    /// Episode ids the commits got back, per person.
    committed: BTreeMap<String, Vec<i64>>,
}

/// A store whose calls are timed and counted.
struct Timed {
    inner: Store,
    calls: Arc<Mutex<Calls>>,
}

/// Runs one memory call, timed and counted in `calls`.
fn timed<T>(calls: &Mutex<Calls>, f: impl FnOnce() -> T) -> T {
    timed_as(calls, false, f)
}

/// Runs one store call (a person-state call when `state`), timed and
/// counted in `calls`.
fn timed_as<T>(calls: &Mutex<Calls>, state: bool, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let out = f();
    let mut c = calls.lock().unwrap_or_else(|e| e.into_inner());
    c.calls += 1;
    let s = t.elapsed().as_secs_f64();
    if state {
        c.state_seconds += s;
    } else {
        c.seconds += s;
    }
    out
}

impl MemoryStore for Timed {
    fn load(&self, user: &str) -> sil_memory::Result<UserData> {
        timed(&self.calls, || self.inner.load(user))
    }
    fn commit(&mut self, user: &str, turn: &TurnWrite) -> sil_memory::Result<Committed> {
        let out = timed(&self.calls, || self.inner.commit(user, turn));
        if let Ok(Committed { id: Some(id), .. }) = &out {
            let mut c = self.calls.lock().unwrap_or_else(|e| e.into_inner());
            c.committed.entry(user.to_string()).or_default().push(*id);
        }
        out
    }
    fn revision(&self, user: &str) -> sil_memory::Result<Option<i64>> {
        timed(&self.calls, || self.inner.revision(user))
    }
    fn load_since(
        &self,
        user: &str,
        held: Option<(i64, &UserData)>,
    ) -> sil_memory::Result<(Option<i64>, UserData)> {
        timed(&self.calls, || self.inner.load_since(user, held))
    }
    fn users(&self) -> sil_memory::Result<Vec<String>> {
        timed(&self.calls, || self.inner.users())
    }
    fn delete_user(&mut self, user: &str) -> sil_memory::Result<()> {
        bail_store("delete_user", user)
    }
    fn import_user(&mut self, user: &str, _: &UserData) -> sil_memory::Result<()> {
        bail_store("import_user", user)
    }
    fn restore_user(&mut self, user: &str, _: &UserData) -> sil_memory::Result<()> {
        bail_store("restore_user", user)
    }
    fn keeps_person_state(&self) -> bool {
        self.inner.keeps_person_state()
    }
    fn person_state(&self, user: &str, newer_than: i64) -> sil_memory::Result<Option<PersonState>> {
        timed_as(&self.calls, true, || {
            self.inner.person_state(user, newer_than)
        })
    }
    fn save_person_state(
        &mut self,
        user: &str,
        write: &PersonStateWrite<'_>,
    ) -> sil_memory::Result<StateSaved> {
        timed_as(&self.calls, true, || {
            self.inner.save_person_state(user, write)
        })
    }
}

/// An agent never deletes, imports or restores a person.
fn bail_store(call: &str, user: &str) -> sil_memory::Result<()> {
    Err(sil_memory::Error::BadRecord {
        line: None,
        detail: format!("the benchmark's store does not {call} ({user})"),
    })
}

/// One robot's run.
#[derive(Debug, Default)]
struct RobotRun {
    turn_ms: Vec<f64>,
    store_ms: Vec<f64>,
    state_ms: Vec<f64>,
    store_calls: Vec<u64>,
    open_ms: Vec<f64>,
    errors: Vec<String>,
    committed: BTreeMap<String, Vec<i64>>,
}

/// One count of robots, measured.
#[derive(Debug, Serialize)]
struct Phase {
    backend: &'static str,
    agents: usize,
    people: usize,
    turns: usize,
    think_ms: u64,
    wall_s: f64,
    turns_per_s: f64,
    turn_p50_ms: f64,
    turn_p99_ms: f64,
    /// Memory calls a turn (the memory stage).
    store_p50_ms: f64,
    store_p99_ms: f64,
    /// Person-state calls a turn (session state and φ).
    state_p50_ms: f64,
    state_p99_ms: f64,
    store_calls_per_turn: f64,
    loopback_bytes_per_turn: f64,
    /// Opening an agent for a visit (memory, session state and φ read).
    open_p50_ms: f64,
    errors: usize,
    lost_writes: usize,
    duplicated_writes: usize,
    error_examples: Vec<String>,
}

/// Bytes received on the loopback interface so far (Linux), if readable.
fn loopback_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/net/dev").ok()?;
    text.lines().find_map(|l| {
        let (name, rest) = l.split_once(':')?;
        (name.trim() == "lo")
            .then(|| rest.split_whitespace().next()?.parse().ok())
            .flatten()
    })
}

/// The replies that say a turn could not be served.
fn failed(said: &[String]) -> Option<String> {
    said.iter()
        .find(|s| s.contains("can't reach my memory") || s.contains("went wrong on my side"))
        .cloned()
}

struct Setup<'a> {
    args: &'a FleetBenchArgs,
    prepared: &'a Prepared,
    shared: &'a Shared,
}

/// Robot `robot` of a phase tagged `tag`: one visit to each person.
fn run_robot(s: &Setup<'_>, db: &Db, home: &Path, tag: &str, robot: usize) -> Result<RobotRun> {
    let mut run = RobotRun::default();
    let calls = Arc::new(Mutex::new(Calls::default()));
    for k in 0..s.args.people {
        let person = (k + robot / 2) % s.args.people;
        let user = format!("{tag}-person{person}");
        let store = Timed {
            inner: db.open()?,
            calls: calls.clone(),
        };
        let t = Instant::now();
        let sim = Box::new(SimulatedRobot::new(
            s.prepared.world.clone(),
            s.args.session.seed,
        ));
        let visit = SessionArgs {
            user: user.clone(),
            ..s.args.session.clone()
        };
        let mut agent = session::build_on(
            &visit,
            s.prepared,
            s.shared,
            sim,
            Box::new(store),
            Some(session::state_dir(home, &user)),
        )?;
        run.open_ms.push(t.elapsed().as_secs_f64() * 1e3);
        for i in 0..s.args.turns {
            if i > 0 && s.args.think_ms > 0 {
                std::thread::sleep(std::time::Duration::from_millis(s.args.think_ms));
            }
            let text = utterance(robot * 7919 + person * 131 + i);
            let before = calls.lock().unwrap_or_else(|e| e.into_inner()).clone();
            let t = Instant::now();
            let mut said = agent.turn(&text, &mut |_| {}).said;
            if agent.is_waiting() {
                // The person answers with the first option, in the same turn.
                said.extend(agent.turn("1", &mut |_| {}).said);
            }
            run.turn_ms.push(t.elapsed().as_secs_f64() * 1e3);
            let after = calls.lock().unwrap_or_else(|e| e.into_inner()).clone();
            run.store_ms.push((after.seconds - before.seconds) * 1e3);
            run.state_ms
                .push((after.state_seconds - before.state_seconds) * 1e3);
            run.store_calls.push(after.calls - before.calls);
            if let Some(e) = failed(&said) {
                run.errors.push(format!("{user}: {text:?} → {e}"));
            }
        }
        if let Err(e) = agent.save() {
            run.errors.push(format!("{user}: saving: {e}"));
        }
    }
    run.committed = std::mem::take(&mut calls.lock().unwrap_or_else(|e| e.into_inner()).committed);
    Ok(run)
}

/// `agents` robots at once on `db`, people tagged `tag`. Every phase says
/// the same commands (robot r to person p), so phases differ only in the
/// robots and the store; the embedders' caches are off, so that no phase
/// is answered from another's.
fn phase(s: &Setup<'_>, db: &Db, backend: &'static str, agents: usize, tag: &str) -> Result<Phase> {
    let homes = tempfile::tempdir().context("a folder for the robots' state")?;
    let bytes0 = loopback_bytes();
    let t = Instant::now();
    let runs: Vec<Result<RobotRun>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..agents)
            .map(|r| {
                let home = homes.path().join(format!("robot{r}"));
                scope.spawn(move || run_robot(s, db, &home, tag, r))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(anyhow::anyhow!("a robot's thread panicked")))
            })
            .collect()
    });
    let wall_s = t.elapsed().as_secs_f64();
    let bytes = loopback_bytes().zip(bytes0).map(|(b, a)| b - a);
    let mut all = RobotRun::default();
    for r in runs {
        let r = r?;
        all.turn_ms.extend(r.turn_ms);
        all.store_ms.extend(r.store_ms);
        all.state_ms.extend(r.state_ms);
        all.store_calls.extend(r.store_calls);
        all.open_ms.extend(r.open_ms);
        all.errors.extend(r.errors);
        for (user, ids) in r.committed {
            all.committed.entry(user).or_default().extend(ids);
        }
    }
    // Every committed episode is stored once; nothing else is.
    let check = db.open_to_read()?;
    let (mut lost, mut duplicated) = (0, 0);
    for (user, ids) in &all.committed {
        let committed: BTreeSet<i64> = ids.iter().copied().collect();
        let stored: BTreeSet<i64> = check.load(user)?.episodes.iter().map(|(i, _)| *i).collect();
        lost += committed.difference(&stored).count() + (ids.len() - committed.len());
        duplicated += stored.difference(&committed).count();
    }
    let n = all.turn_ms.len();
    let sorted = |v: &[f64]| {
        let mut v = v.to_vec();
        v.sort_by(f64::total_cmp);
        v
    };
    let (turn, store, state, open) = (
        sorted(&all.turn_ms),
        sorted(&all.store_ms),
        sorted(&all.state_ms),
        sorted(&all.open_ms),
    );
    Ok(Phase {
        backend,
        agents,
        people: s.args.people,
        turns: n,
        think_ms: s.args.think_ms,
        wall_s,
        turns_per_s: n as f64 / wall_s,
        turn_p50_ms: percentile(&turn, 0.5),
        turn_p99_ms: percentile(&turn, 0.99),
        store_p50_ms: percentile(&store, 0.5),
        store_p99_ms: percentile(&store, 0.99),
        state_p50_ms: percentile(&state, 0.5),
        state_p99_ms: percentile(&state, 0.99),
        store_calls_per_turn: all.store_calls.iter().sum::<u64>() as f64 / n.max(1) as f64,
        loopback_bytes_per_turn: bytes.map_or(f64::NAN, |b| b as f64 / n.max(1) as f64),
        open_p50_ms: percentile(&open, 0.5),
        errors: all.errors.len(),
        lost_writes: lost,
        duplicated_writes: duplicated,
        error_examples: all.errors.into_iter().take(5).collect(),
    })
}

fn print_phase(p: &Phase) {
    println!(
        "{:<10} {:>2} robot(s) × {} people × {} turns, {} ms pauses: {} turns in {:.1} s ({:.1}/s); turn p50 {:.1} ms p99 {:.1} ms; memory p50 {:.2} ms p99 {:.2} ms; state p50 {:.2} ms p99 {:.2} ms; {:.1} store calls and {:.0} loopback bytes a turn; visit opened in {:.0} ms (p50); {} errors, {} lost, {} duplicated",
        p.backend,
        p.agents,
        p.people,
        p.turns / (p.agents * p.people).max(1),
        p.think_ms,
        p.turns,
        p.wall_s,
        p.turns_per_s,
        p.turn_p50_ms,
        p.turn_p99_ms,
        p.store_p50_ms,
        p.store_p99_ms,
        p.state_p50_ms,
        p.state_p99_ms,
        p.store_calls_per_turn,
        p.loopback_bytes_per_turn,
        p.open_p50_ms,
        p.errors,
        p.lost_writes,
        p.duplicated_writes
    );
    for e in &p.error_examples {
        println!("  error: {e}");
    }
}

/// The robot counts measured: `--counts`, else 1, 2, 4 … `--agents`.
fn counts(args: &FleetBenchArgs) -> Vec<usize> {
    if !args.counts.is_empty() {
        return args.counts.clone();
    }
    let mut out = vec![1];
    while out[out.len() - 1] < args.agents {
        out.push((out[out.len() - 1] * 2).min(args.agents));
    }
    out
}

/// Runs `sil bench fleet`.
pub fn run(args: FleetBenchArgs, threads: usize) -> Result<()> {
    if args.agents == 0 || args.people == 0 || args.turns == 0 || args.counts.contains(&0) {
        bail!("--agents, --counts, --people and --turns must be at least 1");
    }
    let fleet = Db::from_arg(args.session.db.as_deref())?;
    if !matches!(fleet, Db::Postgres(_)) {
        bail!("sil bench fleet needs --db postgres://… (or SIL_DB): the fleet's database");
    }
    let prepared = session::prepare(&args.session, args.session.world.load()?, &[])?;
    let uncached = sil_models::EmbedOptions {
        cache_capacity: 0,
        ..sil_models::EmbedOptions::default()
    };
    let shared = Shared::load(&args.session, &prepared, uncached)?;
    let s = Setup {
        args: &args,
        prepared: &prepared,
        shared: &shared,
    };
    // People of this run only: a database used before keeps its own.
    let run_id = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    println!(
        "sil bench fleet: {threads} compute thread(s) per robot, {} interpreter, fleet database {}",
        format!("{:?}", args.session.llm).to_lowercase(),
        fleet.describe()
    );
    let dir = tempfile::tempdir()?;
    let file = Db::File(dir.path().join("memory.sqlite"));
    // Untimed: the first turns of a process load what is loaded lazily
    // (the models' first calls, the world's paths and sight lines), so the
    // first robot's visits once, on a file of their own.
    let warm = Db::File(dir.path().join("warm-up.sqlite"));
    phase(
        &Setup {
            args: &FleetBenchArgs {
                people: args.people.min(3),
                think_ms: 0,
                ..args.clone()
            },
            ..s
        },
        &warm,
        "warm-up",
        1,
        &format!("r{run_id}-warmup"),
    )?;
    let mut phases = vec![phase(&s, &file, "sqlite", 1, &format!("r{run_id}-sqlite"))?];
    print_phase(&phases[0]);
    for agents in counts(&args) {
        let p = phase(
            &s,
            &fleet,
            "postgres",
            agents,
            &format!("r{run_id}-a{agents}"),
        )?;
        print_phase(&p);
        phases.push(p);
    }
    if let Some(path) = &args.json {
        std::fs::write(path, serde_json::to_string_pretty(&phases)?)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}
