//! LLM providers, one folder each. A provider must:
//! - take its endpoint, model and credentials from a config with
//!   environment overrides, and never log the credentials;
//! - build its prompt with [`prompt`] (world, memory context, schema), so
//!   every provider asks the same question;
//! - parse the answer with [`sil_core::Plan::from_json`] and re-ask once
//!   with the reason when it is not a valid plan, then return
//!   [`crate::Error::InvalidAnswer`];
//! - return [`crate::Error::Backend`] when the server cannot be reached or
//!   fails, so the ensemble can fall back to the rules interpreter;
//! - say whether it waits on a network (`Interpreter::is_remote`).

#[cfg(feature = "local-llm")]
pub mod local;
pub mod openai;
pub mod prompt;

use crate::Context;
use sil_core::names::{normalize_name, rank_names};
use sil_core::plan::{for_each_place_mut, PlaceRef, Plan, Step};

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

/// Refuses coordinates the person did not say: an LLM's `go_to` whose x or
/// y is not among the utterance's numbers is an invented place (a place
/// the model could not resolve must be `unresolved`, never a coordinate).
pub(crate) fn check_grounded(plan: &Plan, utterance: &str) -> Result<(), String> {
    let said = crate::rules::numbers_in(utterance);
    fn walk(steps: &[Step], said: &[f64]) -> Result<(), String> {
        for s in steps {
            match s {
                Step::GoTo { x, y, .. } => {
                    for v in [x, y] {
                        if !said.iter().any(|n| (n - v).abs() < 1e-6) {
                            return Err(format!("go_to coordinate {v} was not said; an unknown place is {{\"ref\": \"unresolved\"}}"));
                        }
                    }
                }
                Step::If {
                    then, otherwise, ..
                } => {
                    walk(then, said)?;
                    walk(otherwise, said)?;
                }
                Step::Repeat { steps, .. } | Step::TeachAlias { plan: steps, .. } => {
                    walk(steps, said)?
                }
                _ => {}
            }
        }
        Ok(())
    }
    walk(&plan.steps, &said)
}
