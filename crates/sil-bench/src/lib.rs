//! The evaluation of DESIGN.md §5 and issue 9: scenario files (a contract:
//! files written by others must load unchanged) and the checks of a turn,
//! scored against the simulated world's ground truth — the robot's real
//! trajectory and the world's places — never against what the agent says
//! about itself.

pub mod calibrate;
pub mod checks;
pub mod deployment;
mod error;
pub mod generate;
pub mod human;
pub mod lang;
pub mod paper;
pub mod runner;
pub mod scenario;

pub use checks::{evaluate, CheckResult, TurnObservation};
pub use error::{Error, Result};
pub use generate::{generate, generate_deployment, DeploymentShape, Generated, PAPER_COUNTS};
pub use human::{Reply, SimulatedHuman};
pub use runner::{metrics, run_scenario, EpisodeResult, Metrics, Models};
pub use scenario::{Domain, Episode, Expect, Persona, Scenario, Turn};
