//! What the schema cannot say: numbers finite and in range, names not
//! empty, a bounded plan ([`Plan::validate`]); and whether a plan still
//! needs a question ([`Plan::needs_clarification`]).

use super::types::*;
use super::walk::{places, walk, Nested, Visit};

/// Deepest nesting of conditions and repetitions accepted.
pub const MAX_DEPTH: usize = 8;
/// Most steps in a plan, counting nested ones.
pub const MAX_STEPS: usize = 64;
/// Longest name or phrase accepted, in bytes.
pub const MAX_TEXT: usize = 200;

/// `text` cut to at most [`MAX_TEXT`] bytes at a character boundary (200
/// characters of another script can be 800 bytes).
pub fn clip_text(text: &str) -> String {
    let mut end = text.len().min(MAX_TEXT);
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    text[..end].to_string()
}

/// Why a plan is not acceptable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// Not JSON, or not of the schema.
    #[error("not a plan: {0}")]
    Schema(String),
    /// Of the schema, but not executable as written.
    #[error("invalid plan: {0}")]
    Invalid(String),
}

fn check_number(what: &str, v: f64, min: f64, max: f64) -> Result<(), PlanError> {
    if !v.is_finite() || v < min || v > max {
        return Err(PlanError::Invalid(format!(
            "{what} must be a number in [{min}, {max}], got {v}"
        )));
    }
    Ok(())
}

fn check_text(what: &str, s: &str) -> Result<(), PlanError> {
    if s.trim().is_empty() || s.len() > MAX_TEXT {
        return Err(PlanError::Invalid(format!(
            "{what} must be 1 to {MAX_TEXT} bytes of text"
        )));
    }
    Ok(())
}

fn check_place(p: &PlaceRef) -> Result<(), PlanError> {
    match p {
        PlaceRef::Named { name } => check_text("a place name", name),
        PlaceRef::Unresolved { phrase } => check_text("an unresolved reference", phrase),
        PlaceRef::TurnStart | PlaceRef::SessionStart => Ok(()),
    }
}

fn check_speed(s: &Speed) -> Result<(), PlanError> {
    match s {
        Speed::Value { m_s } => check_number("a speed (m/s)", *m_s, 0.0, 10.0),
        _ => Ok(()),
    }
}

fn check_quantity(q: &Quantity) -> Result<(), PlanError> {
    match q {
        Quantity::TravelTime {
            from, to, speed, ..
        } => {
            from.iter().try_for_each(check_place)?;
            check_place(to)?;
            check_speed(speed)
        }
        Quantity::Distance { from, to, .. } => {
            from.iter().try_for_each(check_place)?;
            check_place(to)
        }
        Quantity::RouteTime { speed, .. } => check_speed(speed),
        Quantity::RouteLength { .. } => Ok(()),
    }
}

fn check_question(q: &Question) -> Result<(), PlanError> {
    match q {
        Question::WhatSeen { place } => place.iter().try_for_each(check_place),
        Question::WasThere { object, place } => {
            check_text("an object", object)?;
            check_place(place)
        }
        Question::WhereSeen { object } => check_text("an object", object),
        Question::HowLong {
            from, to, speed, ..
        } => {
            from.iter().try_for_each(check_place)?;
            check_place(to)?;
            speed.iter().try_for_each(check_speed)
        }
        Question::HowFar { from, to, .. } => {
            from.iter().try_for_each(check_place)?;
            check_place(to)
        }
        Question::VisibleFrom { place, target } => {
            target.iter().try_for_each(check_place)?;
            check_place(place)
        }
        Question::TypicalObject { room_type } => check_text("a room type", room_type),
        Question::LastLocation | Question::LastTask | Question::WhereAmI | Question::Facing => {
            Ok(())
        }
    }
}

/// Every step, nested ones included, in the order of the walk: at most
/// [`MAX_STEPS`], no step list deeper than [`MAX_DEPTH`].
fn check_steps(steps: &[Step]) -> Result<(), PlanError> {
    for (i, Visit { step, depth }) in walk(steps, Nested::ALL).enumerate() {
        if i + 1 > MAX_STEPS {
            return Err(PlanError::Invalid(format!("more than {MAX_STEPS} steps")));
        }
        check_step(step)?;
        // A step that holds steps puts them one level deeper, even none.
        if Nested::is_container(step) && depth + 1 > MAX_DEPTH {
            return Err(PlanError::Invalid(format!(
                "steps nested deeper than {MAX_DEPTH}"
            )));
        }
    }
    Ok(())
}

/// The checks of one step, not of the steps nested in it.
fn check_step(s: &Step) -> Result<(), PlanError> {
    match s {
        Step::Forward { distance_m } | Step::Backward { distance_m } => {
            check_number("a distance (m)", *distance_m, 0.0, 1000.0)?
        }
        Step::Turn { angle_deg, .. } => check_number("an angle (°)", *angle_deg, 0.0, 3600.0)?,
        Step::Rotate { angle_deg } => check_number("an angle (°)", *angle_deg, -3600.0, 3600.0)?,
        Step::Navigate { to } => check_place(to)?,
        Step::GoTo { x, y, z } => {
            for (what, v) in [("x", x), ("y", y), ("z", z)] {
                check_number(what, *v, -1.0e5, 1.0e5)?;
            }
        }
        Step::MoveToObject { object } => check_text("an object", object)?,
        Step::Arc {
            radius_m,
            angle_deg,
            ..
        } => {
            check_number("a radius (m)", *radius_m, 0.0, 100.0)?;
            check_number("an arc angle (°)", *angle_deg, 0.0, 3600.0)?;
        }
        Step::SetSpeed { speed } => check_speed(speed)?,
        Step::If { condition, .. } => match condition {
            Condition::Compare {
                quantity, value, ..
            } => {
                check_quantity(quantity)?;
                check_number("a comparison value", *value, -1.0e9, 1.0e9)?;
            }
            Condition::Seen { object, place } => {
                check_text("an object", object)?;
                place.iter().try_for_each(check_place)?;
            }
        },
        Step::Repeat { times, .. } => {
            if !(1..=100).contains(times) {
                return Err(PlanError::Invalid(format!(
                    "repeat must be 1 to 100 times, got {times}"
                )));
            }
        }
        Step::Answer { question } => check_question(question)?,
        Step::TeachAlias { phrase, plan } => {
            check_text("an alias phrase", phrase)?;
            if plan.is_empty() {
                return Err(PlanError::Invalid(
                    "an alias must mean at least one step".into(),
                ));
            }
        }
        Step::TeachPreference { key, setting } => {
            check_text("a preference", key)?;
            if let Setting::Speed { speed } = setting {
                check_speed(speed)?;
            }
        }
        Step::Forget { phrase } | Step::RunAlias { phrase } => check_text("a phrase", phrase)?,
        Step::Clarify { about, .. } => check_text("what to clarify", about)?,
        Step::SendImage
        | Step::DescribeSurroundings
        | Step::ReportCoordinates
        | Step::ReportOrientation
        | Step::Stop => {}
    }
    Ok(())
}

impl Plan {
    /// Checks what the schema cannot say: finite numbers in range, non-empty
    /// names, at most [`MAX_STEPS`] steps nested at most [`MAX_DEPTH`] deep.
    pub fn validate(&self) -> Result<(), PlanError> {
        if self.steps.is_empty() {
            return Err(PlanError::Invalid("a plan needs at least one step".into()));
        }
        check_steps(&self.steps)
    }

    /// Whether any step (nested ones included) asks for clarification or
    /// refers to an unresolved place.
    pub fn needs_clarification(&self) -> bool {
        walk(&self.steps, Nested::ALL)
            .steps()
            .any(|s| matches!(s, Step::Clarify { .. }))
            || places(&self.steps)
                .iter()
                .any(|p| matches!(p, PlaceRef::Unresolved { .. }))
    }
}
