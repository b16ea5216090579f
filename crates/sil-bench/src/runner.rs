//! Running scenarios: a fresh agent per episode (or one shared agent for a
//! `carry_memory` file), the simulated human speaking and answering
//! questions, and every turn's checks scored on the simulator's own
//! trajectory, which the runner reads beside the agent.

use crate::checks::{evaluate, CheckResult, TurnObservation};
use crate::human::SimulatedHuman;
use crate::scenario::{Domain, Episode, Scenario};
use serde::Serialize;
use sil_agent::{
    Agent, AgentConfig, AgentParts, Command, Event, Limits, Observation, Robot, RobotError,
    SimulatedRobot, Variant,
};
use sil_core::Embedder;
use sil_lang::{Context, Interpreter};
use sil_world::{MotionReport, Pose, Sample, World};
use std::ops::ControlFlow;
use std::sync::{Arc, Mutex, MutexGuard};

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
        command: &Command,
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

/// One turn's record.
#[derive(Debug, Clone, Serialize)]
pub struct TurnResult {
    /// What the human said first.
    pub say: String,
    /// The exchange: the human's lines and the agent's replies, in order.
    pub exchange: Vec<(String, Vec<String>)>,
    /// Clarification questions the agent asked.
    pub questions: usize,
    /// ρ of each agent turn that had one.
    pub rho: Vec<f32>,
    /// U of each agent turn that had one.
    pub u: Vec<f32>,
    /// Every check with its verdict.
    pub checks: Vec<CheckRecord>,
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
}

/// Builds the agent for an episode.
pub fn new_agent(
    world: Arc<World>,
    robot: SharedSim,
    models: &Models,
    variant: Variant,
    seed: u64,
) -> sil_agent::Result<Agent> {
    let mut config = AgentConfig::for_variant(variant);
    config.seed = seed;
    Agent::new(AgentParts {
        world,
        robot: Box::new(robot),
        interpreter: models.interpreter.clone(),
        mpnet: models.mpnet.clone(),
        minilm: models.minilm.clone(),
        store: Box::new(sil_memory::InMemoryStore::new()),
        user: "simulated-human".into(),
        state_dir: None,
        config,
    })
}

/// The human's view for reading its own intent: the places, and where the robot is.
fn human_context(world: &World, pose: Pose) -> Context {
    let mut ctx = Context::with_places(sil_agent::places_of(world));
    ctx.current_place = sil_agent::execute::area_of(world, pose.point());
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
            rho: Vec::new(),
            u: Vec::new(),
            checks: Vec::new(),
        };
        let mut line = human.say(&turn.say);
        let mut said_all = Vec::new();
        loop {
            let mut events = Vec::new();
            let r = agent.turn(&line, &mut |e: Event| events.push(e));
            let mut options = None;
            for e in &events {
                match e {
                    Event::Belief(b) => {
                        record.rho.push(b.rho);
                        record.u.push(b.u);
                    }
                    Event::Clarification { options: o, .. } => options = Some(o.clone()),
                    _ => {}
                }
            }
            said_all.extend(r.said.iter().cloned());
            record.exchange.push((line.clone(), r.said.clone()));
            if !r.asked || record.questions >= MAX_QUESTIONS {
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

/// Runs every episode of `scenario` with `variant`: a fresh agent and robot
/// per episode, or, for a `carry_memory` file, one agent in order with the
/// robot back at the start for each episode. A panic inside an episode
/// fails that episode with its message; the run goes on.
pub fn run_scenario(
    scenario: &Scenario,
    models: &Models,
    variant: Variant,
    seed: u64,
) -> Vec<EpisodeResult> {
    let world = Arc::new(scenario.world.clone());
    let mut shared: Option<(Agent, SharedSim)> = None;
    let mut out = Vec::new();
    for (n, episode) in scenario.episodes.iter().enumerate() {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let seed = seed.wrapping_add(n as u64);
            if scenario.carry_memory {
                let (agent, robot) = match shared.take() {
                    Some(s) => s,
                    None => {
                        let robot = SharedSim::new(world.clone(), seed);
                        let agent = new_agent(world.clone(), robot.clone(), models, variant, seed)?;
                        (agent, robot)
                    }
                };
                let (mut agent, robot) = (agent, robot);
                robot.teleport(world.robot().start);
                let r = run_episode(episode, &world, &mut agent, &robot);
                shared = Some((agent, robot));
                Ok::<_, sil_agent::Error>(r)
            } else {
                let robot = SharedSim::new(world.clone(), seed);
                let mut agent = new_agent(world.clone(), robot.clone(), models, variant, seed)?;
                Ok(run_episode(episode, &world, &mut agent, &robot))
            }
        }));
        let failed = |why: String| EpisodeResult {
            id: episode.id.clone(),
            domain: episode.domain.name(),
            success: false,
            failures: vec![why],
            turns: Vec::new(),
        };
        out.push(match result {
            Ok(Ok(r)) => r,
            Ok(Err(e)) => failed(format!("the agent could not start: {e}")),
            Err(panic) => {
                let msg = panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_else(|| "unknown panic".into());
                failed(format!("crashed: {msg}"))
            }
        });
    }
    out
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
        for t in &r.turns {
            rho_sum += t.rho.iter().map(|x| f64::from(*x)).sum::<f64>();
            rho_n += t.rho.len();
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
