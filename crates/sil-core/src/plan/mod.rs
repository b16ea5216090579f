//! The plan schema (DESIGN.md §5 "Skills the plans can use"): what an
//! interpreter produces and the robot executes, as serde types from which
//! the JSON Schema that validates and constrains LLM output is generated
//! ([`plan_schema`]).
//!
//! A [`Plan`] is a sequence of [`Step`]s. Steps are the official SIL skill
//! primitives (forward/backward, turn, rotate, navigate, go to coordinates,
//! move to a seen object, circular motion, send image, describe
//! surroundings, report coordinates/orientation, stop) plus what the paper's
//! tasks need: speed settings, conditions over computed quantities,
//! repetition, questions answered from memory, the map and perception,
//! teaching an alias or a preference, forgetting, and asking for
//! clarification with the unresolved slot.
//!
//! Conventions: distances in metres, angles in degrees, yaw counter-clockwise
//! positive (REP 103); a place the interpreter could not resolve stays a
//! [`PlaceRef::Unresolved`] — it leads to clarification, never to an
//! invented coordinate.
//!
//! By concern: the schema's types (`types.rs`), validation
//! (`check.rs`), the one walk over a plan's steps that every crate uses
//! (`walk.rs`), and the English paraphrase (`words.rs`).

mod check;
mod types;
mod walk;
mod words;

pub use check::{clip_text, PlanError, MAX_DEPTH, MAX_STEPS, MAX_TEXT};
pub use types::*;
pub use walk::*;

#[cfg(test)]
mod tests;
