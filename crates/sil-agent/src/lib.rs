//! The SIL agent (DESIGN.md §2): one [`Agent::turn`] per utterance wires the
//! embedders, φ, the interpreter ensemble, the shared beliefs, the
//! clarification protocol, the safety layer, a [`Robot`], the memory and
//! online learning, and emits typed [`Event`]s.

pub mod agent;
pub mod answers;
pub mod clarify;
pub mod config;
pub mod context;
mod error;
pub mod events;
pub mod execute;
pub mod feedback;
pub mod lock;
pub mod nicknames;
mod panics;
mod policy;
pub mod reply;
pub mod robot;
pub mod safety;
pub mod sil_config;
pub mod sim_robot;
pub mod state;
pub mod store;
pub mod timing;

pub use agent::{task_type, Agent, AgentParts, TurnReport, READINESS_LIMIT, READINESS_STEP};
pub use config::{AgentConfig, Variant};
pub use context::{build_context, places_of};
pub use error::{Error, Refusal, Result};
pub use events::{BeliefMetrics, Event, EventSink};
pub use execute::StopHandle;
pub use lock::PersonLock;
pub use panics::panic_text;
pub use policy::Policy;
pub use robot::{Command, Limits, Observation, Robot, RobotError};
pub use sim_robot::SimulatedRobot;
pub use state::SessionState;
pub use store::AnyStore;
pub use timing::{Stage, StageTimes};
