//! LLM providers, one folder each. A provider must:
//! - take its endpoint, model and credentials from a config with
//!   environment overrides, and never log the credentials;
//! - build its prompt with [`prompt`] (world, memory context, schema), so
//!   every provider asks the same question;
//! - parse the answer and take it through `accept` (with
//!   [`sil_core::Plan::from_json`]; places onto the world, grounding in the
//!   words) and re-ask
//!   once with the reason when it is not a valid, grounded plan, then return
//!   [`crate::Error::InvalidAnswer`];
//! - return [`crate::Error::Backend`] when the server cannot be reached or
//!   fails, so the ensemble can fall back to the rules interpreter;
//! - say whether it waits on a network (`Interpreter::is_remote`).

#[cfg(feature = "local-llm")]
pub mod local;
pub mod openai;
pub mod prompt;

use crate::Context;
use serde_json::Value;
use sil_core::names::{normalize_name, rank_names};
use sil_core::plan::{for_each_place_mut, PlaceRef, Plan};

/// Maps every named place of an LLM's plan onto the world: a key stays, a
/// name or alias of a place becomes its key, anything else becomes
/// `unresolved` with the name as its phrase — a model cannot send the robot
/// to a place the world does not have.
pub(crate) fn ground_places(mut plan: Plan, ctx: &Context) -> Plan {
    for_each_place_mut(&mut plan.steps, &mut |p| {
        let PlaceRef::Named { name } = p else { return };
        let entries = ctx
            .places
            .iter()
            .map(|place| (place.key.as_str(), place.names()));
        *p = match rank_names(entries, name, 1.0).first() {
            Some(found) => PlaceRef::Named {
                name: found.key.clone(),
            },
            None => {
                let phrase = normalize_name(name);
                PlaceRef::Unresolved {
                    phrase: if phrase.is_empty() {
                        "the place".into()
                    } else {
                        phrase
                    },
                }
            }
        };
    });
    plan
}

/// Why an LLM's answer is not taken; its words are the reason the LLM is
/// re-asked with.
#[derive(Debug, thiserror::Error)]
pub(crate) enum Rejected {
    /// The answer is no valid plan.
    #[error(transparent)]
    Plan(#[from] sil_core::plan::PlanError),
    /// The words or the context do not support it.
    #[error(transparent)]
    Ungrounded(#[from] crate::grounding::Ungrounded),
}

/// An LLM's answer as the project takes it: a valid plan
/// ([`Plan::from_json`]), its places mapped onto the world
/// ([`ground_places`]) and every part supported by the words and the
/// context ([`crate::grounding`]).
pub(crate) fn accept(json: &str, utterance: &str, ctx: &Context) -> Result<Plan, Rejected> {
    let plan = ground_places(Plan::from_json(json)?, ctx);
    crate::grounding::check(&plan, utterance, ctx)?;
    Ok(plan)
}

/// A JSON Schema object's properties (none when it lists none) and the
/// names of the required ones, for the schema-constrained writers.
pub(crate) fn object_fields(schema: &Value) -> (&serde_json::Map<String, Value>, Vec<&str>) {
    static EMPTY: std::sync::OnceLock<serde_json::Map<String, Value>> = std::sync::OnceLock::new();
    let props = match schema.get("properties").and_then(Value::as_object) {
        Some(p) => p,
        None => EMPTY.get_or_init(serde_json::Map::new),
    };
    let required = schema
        .get("required")
        .and_then(Value::as_array)
        .map(|r| r.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    (props, required)
}
