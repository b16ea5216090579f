//! # sil-lang
//!
//! Interpreters that turn what a person says into a [`Plan`](sil_core::plan::Plan),
//! behind one seam ([`Interpreter`]): the rule-based semantic parser
//! ([`RulesInterpreter`], the embedded default, no model needed).
//!
//! ```
//! use sil_lang::{Context, Interpreter, PlaceInfo, RulesInterpreter, Sampling, Utterance};
//! let ctx = Context::with_places(vec![PlaceInfo {
//!     key: "kitchen".into(),
//!     display_name: "Kitchen".into(),
//!     aliases: vec!["coffee room".into()],
//!     room_type: Some("kitchen".into()),
//! }]);
//! let x = Utterance::new("please go to the coffee room, then turn left").unwrap();
//! let c = RulesInterpreter::new()
//!     .interpret(&x, &ctx, Sampling { temperature: 0.0, seed: 1 })
//!     .unwrap();
//! assert_eq!(c.paraphrase, "go to the kitchen, then turn left 90°");
//! ```

mod context;
pub mod english;
mod ensemble;
mod error;
pub mod grounding;
mod interpreter;
#[cfg(test)]
#[path = "../lexicon/compile.rs"]
mod lexicon_compile;
#[cfg(test)]
mod lexicon_tests;
pub mod providers;
pub mod retrieval;
pub mod rules;

pub use context::{
    Candidate, Context, ObjectAlias, PastCommand, PlaceInfo, Sampling, TaughtAlias,
    TaughtPreference, Utterance, MAX_UTTERANCE,
};
pub use ensemble::{Ensemble, EnsembleConfig, Interpretation, MemberAnswer};
pub use error::{Error, Result};
pub use interpreter::Interpreter;
#[cfg(feature = "local-llm")]
pub use providers::local::LocalInterpreter;
pub use providers::openai::{OpenAiConfig, OpenAiInterpreter, StructuredOutput};
pub use retrieval::{Reading, RetrievalConfig, RetrievalParser};
pub use rules::objects::object_class;
pub use rules::RulesInterpreter;
