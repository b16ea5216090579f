//! The SIL agent (DESIGN.md §2): one [`Agent::turn`] per utterance wires the
//! embedders, φ, the interpreter ensemble, the shared beliefs, the
//! clarification protocol, the safety layer, a [`Robot`], the memory and
//! online learning, and emits typed [`Event`]s.
//!
//! Every public item is named here, at the crate's root; the modules are
//! the code's own organisation. The turn reads top-down in
//! `agent/mod.rs`: intake → answer to an open question → understand →
//! decide (a pure function of what was understood, the beliefs and the
//! [`Policy`]) → act or ask → learn.
//!
//! An agent over the simulator, in the built-in office world, with the
//! rules interpreter and memory in the process:
//!
//! ```
//! use sil_agent::{Agent, AgentConfig, AgentParts, Event, SimulatedRobot};
//! use std::sync::Arc;
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let world = Arc::new(sil_world::World::builtin("office")?);
//! let models = sil_models::ModelStore::from_env()?;
//! let mut agent = Agent::new(AgentParts {
//!     robot: Box::new(SimulatedRobot::new(world.clone(), 0)),
//!     world,
//!     interpreter: Arc::new(sil_lang::RulesInterpreter::new()),
//!     mpnet: Arc::new(sil_models::Mpnet::from_store(&models)?),
//!     minilm: Arc::new(sil_models::Bert::from_store(&models)?),
//!     store: Box::new(sil_memory::InMemoryStore::new()),
//!     user: "ada".into(),
//!     state_dir: None,
//!     config: AgentConfig::default(),
//! })?;
//! let report = agent.turn("go to the kitchen", &mut |e: Event| {
//!     if let Event::Reply { text, .. } = e {
//!         println!("robot: {text}");
//!     }
//! });
//! assert!(report.success());
//! assert_eq!(report.visits.last().map(String::as_str), Some("kitchen"));
//! # Ok(())
//! # }
//! ```

mod agent;
mod answers;
mod clarify;
mod config;
mod context;
mod error;
mod events;
mod execute;
mod feedback;
mod lock;
mod nicknames;
mod panics;
mod policy;
mod reply;
mod robot;
mod safety;
mod sil_config;
mod sim_robot;
mod state;
mod store;
mod timing;

pub use agent::{
    task_type, Agent, AgentParts, AskBasis, Thresholds, TurnReport, READINESS_LIMIT, READINESS_STEP,
};
pub use config::{AgentConfig, Variant};
pub use context::{build_context, places_of, ContextInputs};
pub use error::{Error, Refusal, Result};
pub use events::{BeliefMetrics, Event, EventSink};
pub use execute::{area_of, StopHandle};
pub use feedback::Rating;
pub use lock::{PersonLock, LOCK_FILE};
pub use nicknames::{display_name, nicknames, Nickname, Standing};
pub use panics::panic_text;
pub use policy::Policy;
pub use robot::{Limits, Observation, Robot, RobotError};
pub use safety::{is_stop_with, STOP_WORDS};
pub use sil_config::{BadValue, ConfigError, Settings, SilConfig, MAPPED};
pub use sim_robot::SimulatedRobot;
pub use state::{SessionState, STATE_FILE};
pub use store::AnyStore;
pub use timing::{Stage, StageTimes};
