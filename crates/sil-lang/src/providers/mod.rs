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
use sil_core::plan::{Plan, Step};

/// Maps every named place of an LLM's plan onto the world: a key stays, a
/// name or alias of a place becomes its key, anything else becomes
/// `unresolved` with the name as its phrase — a model cannot send the robot
/// to a place the world does not have.
pub(crate) fn ground_places(plan: Plan, ctx: &Context) -> Plan {
    fn walk(v: &mut serde_json::Value, ctx: &Context) {
        match v {
            serde_json::Value::Object(m) => {
                let named = m.get("ref").and_then(|r| r.as_str()) == Some("named");
                if named {
                    let name = m
                        .get("name")
                        .and_then(|n| n.as_str())
                        .unwrap_or("")
                        .to_string();
                    let entries = ctx.places.iter().map(|p| (p.key.as_str(), p.names()));
                    let exact = rank_names(entries, &name, 1.0);
                    match exact.first() {
                        Some(found) => {
                            m.insert("name".into(), found.key.clone().into());
                        }
                        None => {
                            m.clear();
                            m.insert("ref".into(), "unresolved".into());
                            let phrase = normalize_name(&name);
                            let phrase = if phrase.is_empty() {
                                "the place".to_string()
                            } else {
                                phrase
                            };
                            m.insert("phrase".into(), phrase.into());
                        }
                    }
                    return;
                }
                m.values_mut().for_each(|x| walk(x, ctx));
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(|x| walk(x, ctx)),
            _ => {}
        }
    }
    let Ok(mut v) = serde_json::to_value(&plan) else {
        return plan;
    };
    walk(&mut v, ctx);
    serde_json::from_value(v).unwrap_or(plan)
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
