//! What `sil chat`, `sil demo` and `sil bench turn` share: choosing the
//! interpreter and building an agent in a world, with memory and session
//! state under `$SIL_HOME` (or nowhere, for a fresh demo).

use super::world::WorldArg;
use anyhow::Result;
use clap::{Args, ValueEnum};
use sil_agent::SilConfig;
use sil_agent::{Agent, AgentConfig, AgentParts, Robot, SimulatedRobot, Variant};
use sil_lang::{Interpreter, OpenAiConfig, OpenAiInterpreter, RulesInterpreter};
use sil_world::World;
use std::path::PathBuf;
use std::sync::Arc;

/// Which interpreter the ensemble samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Llm {
    /// The rule-based parser (no model).
    Rules,
    /// SmolLM2-135M on the CPU, schema-constrained.
    Local,
    /// An OpenAI-compatible server (SIL_LLM_URL, SIL_LLM_MODEL, SIL_LLM_API_KEY).
    Openai,
}

/// The interpreter for `llm` (an OpenAI-compatible one reached with `openai`).
pub fn interpreter(llm: Llm, openai: OpenAiConfig) -> Result<Arc<dyn Interpreter>> {
    Ok(match llm {
        Llm::Rules => Arc::new(RulesInterpreter::new()),
        Llm::Openai => Arc::new(OpenAiInterpreter::new(openai)?),
        Llm::Local => Arc::new(sil_lang::LocalInterpreter::from_store(
            &sil_models::ModelStore::from_env()?,
        )?),
    })
}

/// How an agent session is set up.
#[derive(Debug, Clone, Args)]
pub struct SessionArgs {
    #[command(flatten)]
    pub world: WorldArg,
    /// The interpreter behind the ensemble.
    #[arg(long, value_enum, default_value = "rules")]
    pub llm: Llm,
    /// Whose memory and beliefs (users are kept apart).
    #[arg(long, default_value = "default")]
    pub user: String,
    /// The agent variant (paper Table II): full, static, no-coadapt,
    /// no-episodic, no-ewc, no-uncertainty, no-preference.
    #[arg(long, default_value = "full")]
    pub variant: Variant,
    /// The memory: a SQLite file, or a PostgreSQL URL
    /// (postgres://user:password@host:port/database) that a fleet of robots
    /// shares [default: $SIL_HOME/memory.sqlite].
    #[arg(long, env = "SIL_DB")]
    pub db: Option<String>,
    /// Seed of φ, the beliefs and the ensemble.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Ask for the angle of a turn that names none ("turn left") instead of
    /// turning the default 90°.
    #[arg(long)]
    pub ask_missing_angle: bool,
    /// The SIL authors' `sil_config.yaml`: its speeds, stop words, camera,
    /// LLM and SIL settings apply (README, "sil_config.yaml"). Default: the
    /// world's, when its places file is one or its folder holds one.
    #[arg(long)]
    pub config: Option<PathBuf>,
}

/// Where a session keeps its memory and state.
pub enum Persistence {
    /// `$SIL_HOME` (or `--db`): memory, φ and beliefs survive.
    Home,
    /// Nothing kept (demos, benchmarks).
    None,
}

/// Builds the agent of `args`.
pub fn open(args: &SessionArgs, persistence: Persistence) -> Result<Agent> {
    open_with(args, persistence, sil_models::EmbedOptions::default())
}

/// Builds the agent of `args` with the embedders' `options` (a benchmark
/// turns their caches off), driving the simulated robot.
pub fn open_with(
    args: &SessionArgs,
    persistence: Persistence,
    options: sil_models::EmbedOptions,
) -> Result<Agent> {
    let prepared = prepare(args, args.world.load()?, &[])?;
    let robot = Box::new(SimulatedRobot::new(prepared.world.clone(), args.seed));
    assemble(args, persistence, options, prepared, robot)
}

/// A world and the settings of an agent, before the agent is built.
pub struct Prepared {
    /// The world, with the robot of `sil_config.yaml` when one applies.
    pub world: Arc<World>,
    config: AgentConfig,
    openai: OpenAiConfig,
}

impl Prepared {
    /// The agent's settings (variant restrictions not yet applied).
    pub fn config(&self) -> &AgentConfig {
        &self.config
    }
}

/// Applies the `sil_config.yaml` of `args` (default: the world's) to
/// `world` and the settings. The keys of the file this project has no
/// setting for are listed once, but for `used_elsewhere` (read by the caller).
pub fn prepare(args: &SessionArgs, mut world: World, used_elsewhere: &[&str]) -> Result<Prepared> {
    let mut config = AgentConfig::for_variant(Variant::Full);
    let mut openai = OpenAiConfig::default();
    let file = args
        .config
        .clone()
        .or_else(|| world.sil_config().map(std::path::Path::to_path_buf));
    if let Some(file) = file {
        let sil = SilConfig::load(&file)?;
        let mut robot = world.robot().clone();
        sil.apply(&mut sil_agent::Settings {
            agent: &mut config,
            robot: &mut robot,
            llm: &mut openai,
        })?;
        world.set_robot(robot, &file)?;
        let ignored: Vec<&str> = sil
            .ignored()
            .into_iter()
            .filter(|k| !used_elsewhere.contains(k))
            .collect();
        // Once per process: a demo opens an agent per dialogue.
        static LISTED: std::sync::Once = std::sync::Once::new();
        if !ignored.is_empty() {
            LISTED.call_once(|| {
                eprintln!(
                    "ignored from {} (no setting here): {}",
                    file.display(),
                    ignored.join(", ")
                )
            });
        }
    }
    Ok(Prepared {
        world: Arc::new(world),
        config,
        openai,
    })
}

/// What every agent of a process can share: the embedders and the interpreter.
pub struct Shared {
    mpnet: Arc<sil_models::Mpnet>,
    minilm: Arc<sil_models::Bert>,
    interpreter: Arc<dyn Interpreter>,
}

impl Shared {
    /// Loads the models of `args` (the interpreter's settings from `prepared`).
    pub fn load(
        args: &SessionArgs,
        prepared: &Prepared,
        options: sil_models::EmbedOptions,
    ) -> Result<Self> {
        let store = sil_models::ModelStore::from_env()?;
        Ok(Self {
            mpnet: Arc::new(sil_models::Mpnet::from_store_with(&store, options.clone())?),
            minilm: Arc::new(sil_models::Bert::from_store_with(&store, options)?),
            interpreter: interpreter(args.llm, prepared.openai.clone().overridden_by_env())?,
        })
    }
}

/// Builds the agent of `args` in the prepared world, driving `robot`.
pub fn assemble(
    args: &SessionArgs,
    persistence: Persistence,
    options: sil_models::EmbedOptions,
    prepared: Prepared,
    robot: Box<dyn Robot>,
) -> Result<Agent> {
    let shared = Shared::load(args, &prepared, options)?;
    build(args, &persistence, &prepared, &shared, robot)
}

/// Builds the agent of `args` (its user, variant, memory) in the prepared
/// world with the `shared` models, driving `robot`.
pub fn build(
    args: &SessionArgs,
    persistence: &Persistence,
    prepared: &Prepared,
    shared: &Shared,
    robot: Box<dyn Robot>,
) -> Result<Agent> {
    let (memory, state_dir): (Box<dyn sil_memory::MemoryStore + Send>, _) = match persistence {
        Persistence::Home => {
            let home = sil_models::sil_home()?;
            let store = super::db::Db::from_arg(args.db.as_deref())?.open()?;
            (store, Some(state_dir(&home, &args.user)))
        }
        Persistence::None => {
            if let Some(db) = &args.db {
                // Once per process: a server or a demo builds many agents.
                static SAID: std::sync::Once = std::sync::Once::new();
                SAID.call_once(|| {
                    eprintln!(
                        "memory is kept in the process here (--ephemeral, a demo or a benchmark): the database {} of --db or SIL_DB is not used",
                        sil_memory::redacted(db)
                    )
                });
            }
            (Box::new(sil_memory::InMemoryStore::new()), None)
        }
    };
    build_on(args, prepared, shared, robot, memory, state_dir)
}

/// Builds the agent of `args` on the memory `store`, its φ and session
/// state in `state_dir` (`None`: kept nowhere).
pub fn build_on(
    args: &SessionArgs,
    prepared: &Prepared,
    shared: &Shared,
    robot: Box<dyn Robot>,
    memory: Box<dyn sil_memory::MemoryStore + Send>,
    state_dir: Option<std::path::PathBuf>,
) -> Result<Agent> {
    let mut config = prepared.config.clone().restricted_to(args.variant);
    config.seed = args.seed;
    config.ask_missing_angle = args.ask_missing_angle;
    Ok(Agent::new(AgentParts {
        robot,
        world: prepared.world.clone(),
        interpreter: shared.interpreter.clone(),
        mpnet: shared.mpnet.clone(),
        minilm: shared.minilm.clone(),
        store: memory,
        user: args.user.clone(),
        state_dir,
        config,
    })?)
}

/// The folder of `user`'s φ checkpoints and session state under `home`.
pub fn state_dir(home: &std::path::Path, user: &str) -> std::path::PathBuf {
    home.join("state").join(state_folder(user))
}

/// A file-system-safe folder name for a user (any user name is allowed).
fn state_folder(user: &str) -> String {
    let safe: String = user
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    // The hash keeps "a b" and "a_b" apart.
    let h = user.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    });
    format!("{safe}-{:08x}", h as u32)
}
