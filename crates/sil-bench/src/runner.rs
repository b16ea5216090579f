//! Running scenarios: a fresh agent per episode (or, for a `carry_memory`
//! file, one agent per person through the episodes in order, rebuilt from
//! its saved state at a `restart`), the simulated human speaking and answering
//! questions, and every turn's checks scored on the simulator's own
//! trajectory, which the runner reads beside the agent.

use crate::checks::{evaluate, CheckResult, TurnObservation};
use crate::human::SimulatedHuman;
use crate::scenario::{Domain, Episode, Scenario};
use serde::Serialize;
use sil_agent::{
    Agent, AgentConfig, AgentParts, BeliefMetrics, Event, Limits, Observation, Robot, RobotError,
    SimulatedRobot, Variant,
};
use sil_core::Embedder;
use sil_lang::{Context, Interpreter};
use sil_world::{MotionReport, Pose, Sample, World};
use std::collections::BTreeMap;
use std::ops::ControlFlow;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::RecvTimeoutError;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

/// Questions the human answers within one turn before the turn counts as failed.
pub const MAX_QUESTIONS: usize = 3;

/// The simulator, shared by the agent (which drives it through the
/// `Robot` seam) and the runner (which reads its ground-truth trajectory).
#[derive(Debug, Clone)]
pub struct SharedSim(Arc<Mutex<SimulatedRobot>>);

impl SharedSim {
    /// The robot of `world`, seeded.
    pub fn new(world: Arc<World>, seed: u64) -> Self {
        Self(Arc::new(Mutex::new(SimulatedRobot::new(world, seed))))
    }

    fn lock(&self) -> MutexGuard<'_, SimulatedRobot> {
        // A poisoned lock only means an episode panicked; the robot is still whole.
        self.0.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The simulator's log length (to slice one turn's samples).
    pub fn samples(&self) -> usize {
        self.lock().sim().trajectory().len()
    }

    /// The samples logged since `from`.
    pub fn since(&self, from: usize) -> Vec<Sample> {
        self.lock()
            .sim()
            .trajectory()
            .get(from..)
            .unwrap_or(&[])
            .to_vec()
    }

    /// Puts the robot at `pose` (a new episode of a shared-memory file).
    pub fn teleport(&self, pose: Pose) -> bool {
        self.lock().teleport(pose)
    }
}

impl Robot for SharedSim {
    fn pose(&self) -> Pose {
        self.lock().pose()
    }
    fn time_s(&self) -> f64 {
        self.lock().time_s()
    }
    fn limits(&self) -> Limits {
        self.lock().limits()
    }
    fn execute(
        &mut self,
        command: &sil_world::Motion,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        self.lock().execute(command, on_progress)
    }
    fn perceive(&mut self) -> Vec<Observation> {
        self.lock().perceive()
    }
    fn stop(&mut self) {
        self.lock().stop()
    }
}

/// The models and interpreter every episode's agent shares.
#[derive(Clone)]
pub struct Models {
    /// φ's input embedder (MPNet).
    pub mpnet: Arc<dyn Embedder>,
    /// Paraphrase similarity (MiniLM).
    pub minilm: Arc<dyn Embedder>,
    /// The interpreter behind the ensemble.
    pub interpreter: Arc<dyn Interpreter>,
}

/// One exchange within a turn: what the human said and what the agent did.
#[derive(Debug, Clone, Serialize)]
pub struct AgentStep {
    /// The human's words (the scripted line, or an answer to a question).
    pub human: String,
    /// What the agent said.
    pub said: Vec<String>,
    /// The plan it executed, in words.
    pub plan: Option<String>,
    /// How its turn ended (succeeded, failed, clarified, interrupted).
    pub outcome: sil_core::OutcomeStatus,
    /// The options of the clarification it asked, if it asked.
    pub options: Option<Vec<String>>,
    /// ρ, k, U and U's parts, when it interpreted something.
    pub belief: Option<BeliefMetrics>,
}

/// One turn's record.
#[derive(Debug, Clone, Serialize)]
pub struct TurnResult {
    /// What the human said first.
    pub say: String,
    /// The exchange, in order.
    pub exchange: Vec<AgentStep>,
    /// Clarification questions the agent asked.
    pub questions: usize,
    /// Every check with its verdict.
    pub checks: Vec<CheckRecord>,
}

impl TurnResult {
    /// ρ of each agent step that had one, in order.
    pub fn rho(&self) -> impl Iterator<Item = f32> + '_ {
        self.exchange
            .iter()
            .filter_map(|s| s.belief.as_ref().map(|b| b.rho))
    }
}

/// A check as written to the logs.
#[derive(Debug, Clone, Serialize)]
pub struct CheckRecord {
    /// Which check.
    pub check: String,
    /// Whether it held.
    pub passed: bool,
    /// Why.
    pub reason: String,
}

impl From<CheckResult> for CheckRecord {
    fn from(c: CheckResult) -> Self {
        Self {
            check: c.check.to_string(),
            passed: c.passed,
            reason: c.reason,
        }
    }
}

/// One episode's record.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeResult {
    /// Its id.
    pub id: String,
    /// Its domain.
    pub domain: &'static str,
    /// Whether every turn's checks held.
    pub success: bool,
    /// The failed checks with their reasons ("turn 2: pose: …").
    pub failures: Vec<String>,
    /// The turns.
    pub turns: Vec<TurnResult>,
}

impl EpisodeResult {
    /// Questions asked over the episode.
    pub fn questions(&self) -> usize {
        self.turns.iter().map(|t| t.questions).sum()
    }

    /// ρ of every agent step of the episode, in order.
    pub fn rho(&self) -> Vec<f32> {
        self.turns.iter().flat_map(TurnResult::rho).collect()
    }

    /// A failed episode that has no turns to show (it crashed, timed out or
    /// could not start).
    pub fn failed(episode: &Episode, why: String) -> Self {
        Self {
            id: episode.id.clone(),
            domain: episode.domain.name(),
            success: false,
            failures: vec![why],
            turns: Vec::new(),
        }
    }
}

/// Builds the agent for an episode: `user`'s, with memory in `store` and
/// its state in `state_dir` (`None`: nothing persists but memory).
pub fn new_agent(
    world: Arc<World>,
    robot: SharedSim,
    models: &Models,
    variant: Variant,
    seed: u64,
    (store, user, state_dir): (
        Box<dyn sil_memory::MemoryStore + Send>,
        &str,
        Option<PathBuf>,
    ),
) -> sil_agent::Result<Agent> {
    let mut config = AgentConfig::for_variant(variant);
    config.seed = seed;
    Agent::new(AgentParts {
        world,
        robot: Box::new(robot),
        interpreter: models.interpreter.clone(),
        mpnet: models.mpnet.clone(),
        minilm: models.minilm.clone(),
        store,
        user: user.into(),
        state_dir,
        config,
    })
}

/// The agents of a `carry_memory` file: one per person, all driving one
/// robot, with memory in one SQLite file and a state folder each in a
/// temporary directory, so that a `restart` rebuilds them from what they
/// saved, as a process restart would.
struct Deployment {
    dir: tempfile::TempDir,
    robot: SharedSim,
    agents: BTreeMap<String, Agent>,
}

impl Deployment {
    fn new(world: Arc<World>, seed: u64) -> sil_agent::Result<Self> {
        let dir = tempfile::tempdir().map_err(|e| sil_agent::Error::State {
            path: std::env::temp_dir(),
            detail: e.to_string(),
        })?;
        Ok(Self {
            dir,
            robot: SharedSim::new(world, seed),
            agents: BTreeMap::new(),
        })
    }

    /// `user`'s agent, built (or rebuilt) from the deployment's memory and state.
    fn agent(
        &mut self,
        user: &str,
        world: &Arc<World>,
        models: &Models,
        variant: Variant,
        seed: u64,
    ) -> sil_agent::Result<&mut Agent> {
        if !self.agents.contains_key(user) {
            let store = sil_memory::SqliteStore::open(&self.dir.path().join("memory.sqlite"))?;
            let state = self.dir.path().join("state").join(user);
            let agent = new_agent(
                world.clone(),
                self.robot.clone(),
                models,
                variant,
                seed,
                (Box::new(store), user, Some(state)),
            )?;
            self.agents.insert(user.to_string(), agent);
        }
        self.agents
            .get_mut(user)
            .ok_or_else(|| sil_agent::Error::Config(format!("no agent for {user}")))
    }

    /// Saves every agent and ends it; the next episode rebuilds its agent.
    fn restart(&mut self) -> sil_agent::Result<()> {
        for agent in self.agents.values_mut() {
            agent.save()?;
        }
        self.agents.clear();
        Ok(())
    }
}

/// The human's view for reading its own intent: the places, and where the robot is.
fn human_context(world: &World, pose: Pose) -> Context {
    let mut ctx = Context::with_places(sil_agent::places_of(world));
    ctx.current_place = sil_agent::area_of(world, pose.point());
    ctx
}

/// Runs one episode on `agent` (whose robot is `robot`).
pub fn run_episode(
    episode: &Episode,
    world: &World,
    agent: &mut Agent,
    robot: &SharedSim,
) -> EpisodeResult {
    let human = SimulatedHuman::new(episode.persona);
    let mut turns = Vec::new();
    let mut failures = Vec::new();
    for (i, turn) in episode.turns.iter().enumerate() {
        let start = robot.pose();
        let from = robot.samples();
        let mut record = TurnResult {
            say: turn.say.clone(),
            exchange: Vec::new(),
            questions: 0,
            checks: Vec::new(),
        };
        let mut line = human.say(&turn.say);
        let mut said_all = Vec::new();
        loop {
            let mut events = Vec::new();
            let r = agent.turn(&line, &mut |e: Event| events.push(e));
            let (mut options, mut belief) = (None, None);
            for e in events {
                match e {
                    Event::Belief(b) => belief = Some(b),
                    Event::Clarification { options: o, .. } => options = Some(o),
                    _ => {}
                }
            }
            said_all.extend(r.said.iter().cloned());
            let asked = r.asked;
            record.exchange.push(AgentStep {
                human: line.clone(),
                said: r.said,
                plan: r.plan,
                outcome: r.outcome,
                options: options.clone().filter(|_| asked),
                belief,
            });
            if !asked || record.questions >= MAX_QUESTIONS {
                break;
            }
            record.questions += 1;
            let ctx = human_context(world, robot.pose());
            line = human
                .answer(&options.unwrap_or_default(), turn.intent(), &ctx)
                .text()
                .to_string();
        }
        let obs = TurnObservation {
            start,
            end: robot.pose(),
            trajectory: robot.since(from),
            said: said_all.join(" "),
            asked: record.questions > 0,
        };
        for c in evaluate(&turn.expect, &obs, world) {
            if !c.passed {
                failures.push(format!("turn {}: {}: {}", i + 1, c.check, c.reason));
            }
            record.checks.push(c.into());
        }
        turns.push(record);
    }
    EpisodeResult {
        id: episode.id.clone(),
        domain: episode.domain.name(),
        success: failures.is_empty(),
        failures,
        turns,
    }
}

/// How a run is carried out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Seed of the agents and robots (episode `n` of a file uses `seed + n`).
    pub seed: u64,
    /// Episodes run at once.
    pub jobs: usize,
    /// Wall-clock limit of one episode; past it the episode fails and the
    /// run goes on without waiting for it.
    pub timeout: Duration,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            jobs: 1,
            timeout: Duration::from_secs(120),
        }
    }
}

/// The message of a caught panic.
/// Runs `episodes` (indices into the scenario) on one agent, in order, on
/// a thread of their own, and collects each result within `timeout`. A
/// panic fails the episode it happened in; a timeout fails that episode
/// and, since the agent is still busy with it, every later one.
fn run_unit(
    scenario: &Arc<Scenario>,
    episodes: Vec<usize>,
    models: &Models,
    variant: Variant,
    options: RunOptions,
    on_done: &(dyn Fn(&EpisodeResult) + Sync),
) -> Vec<(usize, EpisodeResult)> {
    let (tx, rx) = std::sync::mpsc::channel::<(usize, EpisodeResult)>();
    let (s, m, list) = (scenario.clone(), models.clone(), episodes.clone());
    let spawned = std::thread::Builder::new()
        .name("sil-episode".into())
        .spawn(move || {
            let world = Arc::new(s.world.clone());
            let mut deployment: Option<Deployment> = None;
            for n in list {
                let episode = &s.episodes[n];
                let seed = options.seed.wrapping_add(n as u64);
                let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    if !s.carry_memory {
                        let robot = SharedSim::new(world.clone(), seed);
                        let store = Box::new(sil_memory::InMemoryStore::new());
                        let mut agent = new_agent(
                            world.clone(),
                            robot.clone(),
                            &m,
                            variant,
                            seed,
                            (store, episode.user(), None),
                        )?;
                        return Ok(run_episode(episode, &world, &mut agent, &robot));
                    }
                    if deployment.is_none() {
                        deployment = Some(Deployment::new(world.clone(), seed)?);
                    }
                    let Some(d) = deployment.as_mut() else {
                        return Err(sil_agent::Error::Config("no deployment".into()));
                    };
                    if episode.restart {
                        d.restart()?;
                    }
                    let robot = d.robot.clone();
                    robot.teleport(world.robot().start);
                    let agent = d.agent(episode.user(), &world, &m, variant, seed)?;
                    Ok::<_, sil_agent::Error>(run_episode(episode, &world, agent, &robot))
                }));
                let r = match result {
                    Ok(Ok(r)) => r,
                    Ok(Err(e)) => {
                        EpisodeResult::failed(episode, format!("the agent could not start: {e}"))
                    }
                    Err(panic) => EpisodeResult::failed(
                        episode,
                        format!("crashed: {}", sil_agent::panic_text(&*panic)),
                    ),
                };
                if tx.send((n, r)).is_err() {
                    return;
                }
            }
        });
    let mut out = Vec::new();
    if let Err(e) = spawned {
        for n in episodes {
            let r = EpisodeResult::failed(
                &scenario.episodes[n],
                format!("could not start a thread: {e}"),
            );
            on_done(&r);
            out.push((n, r));
        }
        return out;
    }
    let mut pending = episodes.into_iter();
    for n in pending.by_ref() {
        match rx.recv_timeout(options.timeout) {
            Ok((got, r)) => {
                on_done(&r);
                out.push((got, r));
            }
            Err(e) => {
                let why = match e {
                    RecvTimeoutError::Timeout => {
                        format!("timed out after {:.0} s", options.timeout.as_secs_f64())
                    }
                    RecvTimeoutError::Disconnected => {
                        "the episode's thread ended without a result".into()
                    }
                };
                let r = EpisodeResult::failed(&scenario.episodes[n], why);
                on_done(&r);
                out.push((n, r));
                break;
            }
        }
    }
    for n in pending {
        let r = EpisodeResult::failed(
            &scenario.episodes[n],
            "not run: an earlier episode of this carry_memory file did not finish".into(),
        );
        on_done(&r);
        out.push((n, r));
    }
    out
}

/// Runs every episode of every scenario with each of `variants`: a fresh
/// agent and robot per episode, or, for a `carry_memory` file, one agent
/// through its episodes in order with the robot back at the start for
/// each. Independent units run `options.jobs` at a time. A panic or a
/// timeout inside an episode fails that episode with its reason; the run
/// goes on. `on_done` sees each episode as it finishes (progress).
/// Returns, per variant, per scenario, the episodes in file order.
pub fn run_all(
    scenarios: &[Arc<Scenario>],
    models: &Models,
    variants: &[Variant],
    options: RunOptions,
    on_done: &(dyn Fn(Variant, &EpisodeResult) + Sync),
) -> Vec<Vec<Vec<EpisodeResult>>> {
    // (variant, scenario, episodes of one agent)
    let mut units: Vec<(usize, usize, Vec<usize>)> = Vec::new();
    for v in 0..variants.len() {
        for (si, s) in scenarios.iter().enumerate() {
            if s.carry_memory {
                units.push((v, si, (0..s.episodes.len()).collect()));
            } else {
                units.extend((0..s.episodes.len()).map(|n| (v, si, vec![n])));
            }
        }
    }
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Vec<Vec<Option<EpisodeResult>>>>> = Mutex::new(
        variants
            .iter()
            .map(|_| {
                scenarios
                    .iter()
                    .map(|s| vec![None; s.episodes.len()])
                    .collect()
            })
            .collect(),
    );
    std::thread::scope(|scope| {
        for _ in 0..options.jobs.max(1) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some((v, si, episodes)) = units.get(i).cloned() else {
                    break;
                };
                let variant = variants[v];
                let done = |r: &EpisodeResult| on_done(variant, r);
                let got = run_unit(&scenarios[si], episodes, models, variant, options, &done);
                let mut all = results.lock().unwrap_or_else(|p| p.into_inner());
                for (n, r) in got {
                    all[v][si][n] = Some(r);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|p| p.into_inner())
        .into_iter()
        .map(|per_scenario| {
            per_scenario
                .into_iter()
                .zip(scenarios)
                .map(|(eps, s)| {
                    eps.into_iter()
                        .zip(&s.episodes)
                        .map(|(r, e)| {
                            r.unwrap_or_else(|| EpisodeResult::failed(e, "not run".into()))
                        })
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// Runs every episode of `scenario` with `variant`, one at a time (see [`run_all`]).
pub fn run_scenario(
    scenario: &Scenario,
    models: &Models,
    variant: Variant,
    seed: u64,
) -> Vec<EpisodeResult> {
    let options = RunOptions {
        seed,
        ..RunOptions::default()
    };
    let s = [Arc::new(scenario.clone())];
    run_all(&s, models, &[variant], options, &|_, _| {})
        .pop()
        .and_then(|mut v| v.pop())
        .unwrap_or_default()
}

/// TCR, CE and BA over some episodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Metrics {
    /// Task completion rate: share of successful episodes.
    pub tcr: f64,
    /// Clarification requests per successful task.
    pub ce: f64,
    /// Belief alignment: mean ρ over the agent's turns.
    pub ba: f64,
    /// Episodes counted.
    pub episodes: usize,
}

/// The metrics of `results` (all, or those of one domain).
pub fn metrics<'a>(results: impl IntoIterator<Item = &'a EpisodeResult>) -> Metrics {
    let (mut n, mut ok, mut questions, mut rho_sum, mut rho_n) =
        (0usize, 0usize, 0usize, 0.0f64, 0usize);
    for r in results {
        n += 1;
        if r.success {
            ok += 1;
            questions += r.questions();
        }
        for rho in r.rho() {
            rho_sum += f64::from(rho);
            rho_n += 1;
        }
    }
    Metrics {
        tcr: if n > 0 { ok as f64 / n as f64 } else { 0.0 },
        ce: if ok > 0 {
            questions as f64 / ok as f64
        } else {
            0.0
        },
        ba: if rho_n > 0 {
            rho_sum / rho_n as f64
        } else {
            0.0
        },
        episodes: n,
    }
}

/// The metrics of one domain.
pub fn domain_metrics(results: &[EpisodeResult], domain: Domain) -> Metrics {
    metrics(results.iter().filter(|r| r.domain == domain.name()))
}
