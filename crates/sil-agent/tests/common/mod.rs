//! Shared helpers of the agent's tests: the office world, the real
//! embedders (loaded once per test binary), the rules interpreter.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use sil_agent::{Agent, AgentConfig, AgentParts, Event, SimulatedRobot, TurnReport, Variant};
use sil_core::Embedder;
use sil_memory::{InMemoryStore, MemoryStore};
use sil_models::{Bert, ModelStore, Mpnet};
use std::path::Path;
use std::sync::{Arc, OnceLock};

/// MPNet and MiniLM from the model store, loaded once.
pub fn models() -> (Arc<dyn Embedder>, Arc<dyn Embedder>) {
    static MODELS: OnceLock<(Arc<Mpnet>, Arc<Bert>)> = OnceLock::new();
    let (m, b) = MODELS.get_or_init(|| {
        let store = ModelStore::from_env().unwrap();
        (
            Arc::new(Mpnet::from_store(&store).unwrap()),
            Arc::new(Bert::from_store(&store).unwrap()),
        )
    });
    (m.clone(), b.clone())
}

/// The built-in office world.
pub fn office() -> Arc<sil_world::World> {
    Arc::new(sil_world::World::builtin("office").unwrap())
}

/// An agent of `variant` in the office world, with `store` and `state_dir`.
pub fn agent_with(
    variant: Variant,
    store: Box<dyn MemoryStore + Send>,
    state_dir: Option<&Path>,
    user: &str,
) -> Agent {
    try_agent_with(variant, store, state_dir, user).unwrap()
}

/// As [`agent_with`], with the error of a failed start.
pub fn try_agent_with(
    variant: Variant,
    store: Box<dyn MemoryStore + Send>,
    state_dir: Option<&Path>,
    user: &str,
) -> sil_agent::Result<Agent> {
    build(AgentConfig::for_variant(variant), store, state_dir, user)
}

/// The full agent of `user` with memory in `dir/memory.sqlite` and its
/// state in `dir/state/<user>` (what a restart reopens).
pub fn open_in(dir: &Path, user: &str) -> Agent {
    let store = sil_memory::SqliteStore::open(&dir.join("memory.sqlite")).unwrap();
    agent_with(
        Variant::Full,
        Box::new(store),
        Some(&dir.join("state").join(user)),
        user,
    )
}

/// An agent with `config`, memory in the process only.
pub fn agent_configured(config: AgentConfig) -> Agent {
    build(config, Box::new(InMemoryStore::new()), None, "tester").unwrap()
}

/// The office world's agent with the real embedders and the rules interpreter.
fn build(
    config: AgentConfig,
    store: Box<dyn MemoryStore + Send>,
    state_dir: Option<&Path>,
    user: &str,
) -> sil_agent::Result<Agent> {
    build_in(office(), config, store, state_dir, user)
}

/// An agent in `world` with memory in the process only.
pub fn agent_in(world: Arc<sil_world::World>) -> Agent {
    build_in(
        world,
        AgentConfig::default(),
        Box::new(InMemoryStore::new()),
        None,
        "tester",
    )
    .unwrap()
}

/// An agent in `world` with the real embedders and the rules interpreter.
fn build_in(
    world: Arc<sil_world::World>,
    config: AgentConfig,
    store: Box<dyn MemoryStore + Send>,
    state_dir: Option<&Path>,
    user: &str,
) -> sil_agent::Result<Agent> {
    build_full(
        world,
        Arc::new(sil_lang::RulesInterpreter::new()),
        config,
        store,
        state_dir,
        user,
    )
}

/// A full agent in the office world behind `interpreter`, memory in the process only.
pub fn agent_behind(interpreter: Arc<dyn sil_lang::Interpreter>) -> Agent {
    build_full(
        office(),
        interpreter,
        AgentConfig::default(),
        Box::new(InMemoryStore::new()),
        None,
        "tester",
    )
    .unwrap()
}

/// A full agent in the office world driving `robot`, memory in the process only.
pub fn agent_driving(robot: SimulatedRobot) -> Agent {
    let world = office();
    let (mpnet, minilm) = models();
    Agent::new(AgentParts {
        robot: Box::new(robot),
        world,
        interpreter: Arc::new(sil_lang::RulesInterpreter::new()),
        mpnet,
        minilm,
        store: Box::new(InMemoryStore::new()),
        user: "tester".into(),
        state_dir: None,
        config: AgentConfig::default(),
    })
    .unwrap()
}

fn build_full(
    world: Arc<sil_world::World>,
    interpreter: Arc<dyn sil_lang::Interpreter>,
    config: AgentConfig,
    store: Box<dyn MemoryStore + Send>,
    state_dir: Option<&Path>,
    user: &str,
) -> sil_agent::Result<Agent> {
    let (mpnet, minilm) = models();
    Agent::new(AgentParts {
        robot: Box::new(SimulatedRobot::new(world.clone(), 7)),
        world,
        interpreter,
        mpnet,
        minilm,
        store,
        user: user.into(),
        state_dir: state_dir.map(Path::to_path_buf),
        config,
    })
}

/// An agent of `variant` with memory in the process only.
pub fn agent_of(variant: Variant) -> Agent {
    agent_with(variant, Box::new(InMemoryStore::new()), None, "tester")
}

/// A full agent with memory in the process only.
pub fn agent() -> Agent {
    agent_of(Variant::Full)
}

/// One turn: its report and events.
pub fn say(agent: &mut Agent, text: &str) -> (TurnReport, Vec<Event>) {
    let mut events = Vec::new();
    let r = agent.turn(text, &mut |e| events.push(e));
    eprintln!("> {text}");
    for s in &r.said {
        eprintln!("  {s}");
    }
    eprintln!(
        "  [{:?}, rho {:?}, visits {:?}]",
        r.outcome, r.rho, r.visits
    );
    (r, events)
}

/// Everything said in a turn, lower case.
pub fn said(r: &TurnReport) -> String {
    r.said.join(" ").to_lowercase()
}

/// Distance of the robot from a place of the office world.
pub fn distance_to(agent: &Agent, key: &str) -> f64 {
    let p = agent.world().place(key).unwrap().position;
    agent.robot().pose().point().distance(p)
}
