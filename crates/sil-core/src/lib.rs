//! # sil-core
//!
//! Pure types and math of SIL (Symbiotic Interactive Learning), one
//! definition of each equation of the paper for every other crate: belief
//! states (Eq. belief), influence (Eq. lin-trans), co-adaptation
//! (Eq. belief-change), alignment (Eq. belief-align), uncertainty
//! (Eq. dispersion, U, Eq. llm-int), clarification ranking and the human
//! model; plus embeddings and the [`Embedder`] seam. No I/O and no ML
//! framework live here.
//!
//! ```
//! use sil_core::{CoreConfig, SharedBeliefs};
//! let cfg = CoreConfig { dim: 4, ..CoreConfig::default() };
//! let mut beliefs = SharedBeliefs::new(&[1.0, 0.0, 0.0, 0.0], cfg).unwrap();
//! let rho0 = beliefs.alignment();
//! assert!(rho0 <= 0.4);                       // k^H0 · k^A0 = 0.8 · 0.5
//! assert!(!beliefs.is_misaligned(0.05, 0.0)); // a clear command is executed
//! beliefs.update(&[1.0, 0.1, 0.0, 0.0], &[1.0, 0.1, 0.0, 0.0], 1.0).unwrap();
//! beliefs.record_outcome(1.0, 0.05);
//! assert!(beliefs.alignment() > rho0);
//! ```
//!
//! Features:
//! - `test-utils`: the deterministic `HashEmbedder` and the fuzz targets'
//!   budget (`fuzz::cases`), for other crates' tests only.

mod belief;
pub mod clarify;
pub mod coadapt;
mod config;
mod embedding;
pub mod episode;
mod error;
#[cfg(feature = "test-utils")]
pub mod fuzz;
#[cfg(feature = "test-utils")]
mod hash_embedder;
pub mod human;
pub mod influence;
pub mod names;
pub mod numbers;
pub mod plan;
pub mod uncertainty;
pub mod vector;

pub use belief::{
    clamp_unit, ActorModel, BeliefState, History, HumanEstimate, UncertaintyMap, UncertaintySource,
};
pub use coadapt::{alignment, SharedBeliefs, UpdateReport};
pub use config::{Ablation, ConfidenceConfig, CoreConfig, UncertaintyConfig};
pub use embedding::{Embedder, Embedding};
pub use episode::{BeliefSnapshot, Episode, EpisodeId, ExecutionContext, OutcomeStatus};
pub use error::{Error, Result};
#[cfg(feature = "test-utils")]
pub use hash_embedder::HashEmbedder;
pub use human::{HumanModel, Preference, Style};
pub use influence::InfluenceMatrix;
pub use plan::{plan_schema, PlaceRef, Plan, PlanError, Step};
