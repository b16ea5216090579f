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

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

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

/// A plan: steps executed in order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// The steps, in order.
    #[schemars(length(min = 1, max = 64))]
    pub steps: Vec<Step>,
}

/// Left or right.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Counter-clockwise.
    Left,
    /// Clockwise.
    Right,
}

/// A place in the world.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "ref", rename_all = "snake_case", deny_unknown_fields)]
pub enum PlaceRef {
    /// A destination of the world by its key or one of its names/aliases.
    Named {
        /// The destination's name as the world knows it.
        name: String,
    },
    /// Where the robot was when this turn began ("here", "where you are now").
    TurnStart,
    /// The robot's start pose of the session ("the start", "home").
    SessionStart,
    /// A reference the interpreter could not resolve ("there", an unknown name).
    Unresolved {
        /// The words used.
        phrase: String,
    },
}

/// A speed setting.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "mode", rename_all = "snake_case", deny_unknown_fields)]
pub enum Speed {
    /// The robot's maximum linear speed.
    Max,
    /// Its default cruising speed.
    Normal,
    /// A slow, careful speed.
    Slow,
    /// An explicit speed.
    Value {
        /// Metres per second.
        m_s: f64,
    },
}

/// A comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Cmp {
    /// <
    Lt,
    /// ≤
    Le,
    /// >
    Gt,
    /// ≥
    Ge,
}

/// A quantity the robot can compute before acting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "quantity", rename_all = "snake_case", deny_unknown_fields)]
pub enum Quantity {
    /// Travel time along the planned path, in seconds.
    TravelTime {
        /// Start (default: the robot's current pose).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from: Option<PlaceRef>,
        /// Destination.
        to: PlaceRef,
        /// There and back.
        #[serde(default)]
        round_trip: bool,
        /// At which speed.
        speed: Speed,
    },
    /// Path length, in metres.
    Distance {
        /// Start (default: the robot's current pose).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from: Option<PlaceRef>,
        /// Destination.
        to: PlaceRef,
        /// There and back.
        #[serde(default)]
        round_trip: bool,
    },
    /// Travel time, in seconds, of the route through the places of the
    /// steps this condition guards ("if the round trip takes under 15 s,
    /// go between A and B"), from the robot's pose.
    RouteTime {
        /// Back to the start at the end.
        #[serde(default)]
        round_trip: bool,
        /// At which speed.
        speed: Speed,
    },
    /// Length, in metres, of that route.
    RouteLength {
        /// Back to the start at the end.
        #[serde(default)]
        round_trip: bool,
    },
}

/// A condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "test", rename_all = "snake_case", deny_unknown_fields)]
pub enum Condition {
    /// A computed quantity against a number.
    Compare {
        /// What is computed.
        quantity: Quantity,
        /// How it is compared.
        cmp: Cmp,
        /// With what.
        value: f64,
    },
    /// Whether the robot has seen an object (anywhere, or in a place).
    Seen {
        /// The object's class or name ("cup").
        object: String,
        /// Where (default: anywhere).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        place: Option<PlaceRef>,
    },
}

/// A question answered from memory, the map or perception.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "question", rename_all = "snake_case", deny_unknown_fields)]
pub enum Question {
    /// "What was the last location you visited?"
    LastLocation,
    /// "What was the last task you performed?"
    LastTask,
    /// "What did you see (in P)?"
    WhatSeen {
        /// Where (default: anywhere).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        place: Option<PlaceRef>,
    },
    /// "Was there an X in P?"
    WasThere {
        /// The object.
        object: String,
        /// The place.
        place: PlaceRef,
    },
    /// "Where did you see X?"
    WhereSeen {
        /// The object.
        object: String,
    },
    /// "How long to P?" (seconds).
    HowLong {
        /// Start (default: the robot's current pose).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from: Option<PlaceRef>,
        /// Destination.
        to: PlaceRef,
        /// There and back.
        #[serde(default)]
        round_trip: bool,
        /// At which speed (default: the current setting).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        speed: Option<Speed>,
    },
    /// "How far is P?" (metres).
    HowFar {
        /// Start (default: the robot's current pose).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from: Option<PlaceRef>,
        /// Destination.
        to: PlaceRef,
        /// There and back.
        #[serde(default)]
        round_trip: bool,
    },
    /// "Which places can be seen from P?", or with a target, "is T
    /// directly visible from P?".
    VisibleFrom {
        /// The vantage point.
        place: PlaceRef,
        /// The one place asked about (yes or no), if any.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        target: Option<PlaceRef>,
    },
    /// "Which object do rooms of type T usually have?"
    TypicalObject {
        /// The room type ("kitchen", "office").
        room_type: String,
    },
    /// "Where am I / where are you?"
    WhereAmI,
    /// "Which way are you facing?"
    Facing,
}

/// A setting a preference stands for.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "setting", rename_all = "snake_case", deny_unknown_fields)]
pub enum Setting {
    /// A speed ("quick" means the fastest speed).
    Speed {
        /// The speed.
        speed: Speed,
    },
    /// Whether risky actions are confirmed first.
    Confirm {
        /// On or off.
        on: bool,
    },
    /// How replies are worded.
    Replies {
        /// Terse replies.
        terse: bool,
    },
}

/// The slot a clarification asks about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Slot {
    /// What to do.
    Intent,
    /// Where to go.
    Destination,
    /// A number, unit, direction or speed.
    Parameters,
    /// Which object.
    Object,
}

/// One step of a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "op", rename_all = "snake_case", deny_unknown_fields)]
pub enum Step {
    /// Drive straight ahead.
    Forward {
        /// Metres.
        distance_m: f64,
    },
    /// Drive straight back.
    Backward {
        /// Metres.
        distance_m: f64,
    },
    /// Turn on the spot to one side.
    Turn {
        /// Which side.
        side: Side,
        /// Degrees (positive).
        angle_deg: f64,
    },
    /// Rotate on the spot by a signed angle (counter-clockwise positive).
    Rotate {
        /// Degrees.
        angle_deg: f64,
    },
    /// Drive to a place, avoiding obstacles.
    Navigate {
        /// Where.
        to: PlaceRef,
    },
    /// Drive to map coordinates.
    GoTo {
        /// Metres, map frame.
        x: f64,
        /// Metres, map frame.
        y: f64,
        /// Metres (ignored by ground robots).
        #[serde(default)]
        z: f64,
    },
    /// Drive to an object the robot has seen.
    MoveToObject {
        /// The object's class or name.
        object: String,
    },
    /// Drive along a circular arc.
    Arc {
        /// Radius in metres.
        radius_m: f64,
        /// Arc angle in degrees.
        angle_deg: f64,
        /// Which way it curves.
        side: Side,
    },
    /// Send the camera image.
    SendImage,
    /// Describe what the robot perceives.
    DescribeSurroundings,
    /// Report the robot's coordinates.
    ReportCoordinates,
    /// Report the robot's heading.
    ReportOrientation,
    /// Stop moving.
    Stop,
    /// Change the speed for the following motion.
    SetSpeed {
        /// The speed.
        speed: Speed,
    },
    /// Branch on a condition.
    If {
        /// The test.
        condition: Condition,
        /// Steps when it holds.
        then: Vec<Step>,
        /// Steps when it does not.
        #[serde(default)]
        otherwise: Vec<Step>,
    },
    /// Repeat steps.
    Repeat {
        /// How often (1–100).
        #[schemars(range(min = 1, max = 100))]
        times: u32,
        /// The steps.
        #[schemars(length(min = 1))]
        steps: Vec<Step>,
    },
    /// Answer a question.
    Answer {
        /// The question.
        question: Question,
    },
    /// Learn that `phrase` means `plan` (a taught procedure / alias).
    TeachAlias {
        /// The alias phrase ("patrol now").
        phrase: String,
        /// What it means.
        #[schemars(length(min = 1))]
        plan: Vec<Step>,
    },
    /// Learn a preference (a word or condition → a setting).
    TeachPreference {
        /// The word or condition ("quick").
        key: String,
        /// What it means.
        setting: Setting,
    },
    /// Forget a taught alias or preference.
    Forget {
        /// The phrase or key.
        phrase: String,
    },
    /// Run a taught alias.
    RunAlias {
        /// The alias phrase.
        phrase: String,
    },
    /// Ask the human before acting.
    Clarify {
        /// What is unresolved.
        slot: Slot,
        /// The words that could not be resolved, or what is missing.
        about: String,
    },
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

fn check_steps(steps: &[Step], depth: usize, count: &mut usize) -> Result<(), PlanError> {
    if depth > MAX_DEPTH {
        return Err(PlanError::Invalid(format!(
            "steps nested deeper than {MAX_DEPTH}"
        )));
    }
    for s in steps {
        *count += 1;
        if *count > MAX_STEPS {
            return Err(PlanError::Invalid(format!("more than {MAX_STEPS} steps")));
        }
        match s {
            Step::Forward { distance_m } | Step::Backward { distance_m } => {
                check_number("a distance (m)", *distance_m, 0.0, 1000.0)?
            }
            Step::Turn { angle_deg, .. } => check_number("an angle (°)", *angle_deg, 0.0, 3600.0)?,
            Step::Rotate { angle_deg } => {
                check_number("an angle (°)", *angle_deg, -3600.0, 3600.0)?
            }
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
            Step::If {
                condition,
                then,
                otherwise,
            } => {
                match condition {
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
                }
                check_steps(then, depth + 1, count)?;
                check_steps(otherwise, depth + 1, count)?;
            }
            Step::Repeat { times, steps } => {
                if !(1..=100).contains(times) {
                    return Err(PlanError::Invalid(format!(
                        "repeat must be 1 to 100 times, got {times}"
                    )));
                }
                check_steps(steps, depth + 1, count)?;
            }
            Step::Answer { question } => check_question(question)?,
            Step::TeachAlias { phrase, plan } => {
                check_text("an alias phrase", phrase)?;
                if plan.is_empty() {
                    return Err(PlanError::Invalid(
                        "an alias must mean at least one step".into(),
                    ));
                }
                check_steps(plan, depth + 1, count)?;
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
    }
    Ok(())
}

impl Plan {
    /// A plan of `steps`.
    pub fn new(steps: Vec<Step>) -> Self {
        Self { steps }
    }

    /// Parses and validates a plan from JSON (an LLM's answer).
    pub fn from_json(text: &str) -> Result<Self, PlanError> {
        let plan: Plan =
            serde_json::from_str(text).map_err(|e| PlanError::Schema(e.to_string()))?;
        plan.validate()?;
        Ok(plan)
    }

    /// Checks what the schema cannot say: finite numbers in range, non-empty
    /// names, at most [`MAX_STEPS`] steps nested at most [`MAX_DEPTH`] deep.
    pub fn validate(&self) -> Result<(), PlanError> {
        if self.steps.is_empty() {
            return Err(PlanError::Invalid("a plan needs at least one step".into()));
        }
        check_steps(&self.steps, 0, &mut 0)
    }

    /// Whether any step (nested ones included) asks for clarification or
    /// refers to an unresolved place.
    pub fn needs_clarification(&self) -> bool {
        fn place(p: &PlaceRef) -> bool {
            matches!(p, PlaceRef::Unresolved { .. })
        }
        fn opt(p: &Option<PlaceRef>) -> bool {
            p.as_ref().is_some_and(place)
        }
        fn quantity(q: &Quantity) -> bool {
            match q {
                Quantity::TravelTime { from, to, .. } | Quantity::Distance { from, to, .. } => {
                    opt(from) || place(to)
                }
                Quantity::RouteTime { .. } | Quantity::RouteLength { .. } => false,
            }
        }
        fn question(q: &Question) -> bool {
            match q {
                Question::WhatSeen { place: p } => opt(p),
                Question::WasThere { place: p, .. } => place(p),
                Question::VisibleFrom { place: p, target } => place(p) || opt(target),
                Question::HowLong { from, to, .. } | Question::HowFar { from, to, .. } => {
                    opt(from) || place(to)
                }
                _ => false,
            }
        }
        fn steps(s: &[Step]) -> bool {
            s.iter().any(|s| match s {
                Step::Clarify { .. } => true,
                Step::Navigate { to } => place(to),
                Step::If {
                    condition,
                    then,
                    otherwise,
                } => {
                    let c = match condition {
                        Condition::Compare { quantity: q, .. } => quantity(q),
                        Condition::Seen { place: p, .. } => opt(p),
                    };
                    c || steps(then) || steps(otherwise)
                }
                Step::Repeat { steps: inner, .. } | Step::TeachAlias { plan: inner, .. } => {
                    steps(inner)
                }
                Step::Answer { question: q } => question(q),
                _ => false,
            })
        }
        steps(&self.steps)
    }
}

/// Every place a sequence of steps refers to, in the order of
/// [`for_each_place_mut`].
pub fn places(steps: &[Step]) -> Vec<PlaceRef> {
    let mut copy = steps.to_vec();
    let mut out = Vec::new();
    for_each_place_mut(&mut copy, &mut |p| out.push(p.clone()));
    out
}

/// The names of the named places among [`places`], in order.
pub fn named_places(steps: &[Step]) -> Vec<String> {
    places(steps)
        .into_iter()
        .filter_map(|p| match p {
            PlaceRef::Named { name } => Some(name),
            _ => None,
        })
        .collect()
}

/// Calls `f` on every step and then on the steps nested in it (the
/// branches of an `if`, the body of a `repeat`; not a taught alias's
/// definition), in order.
pub fn for_each_step_mut(steps: &mut [Step], f: &mut dyn FnMut(&mut Step)) {
    for s in steps {
        f(s);
        match s {
            Step::If {
                then, otherwise, ..
            } => {
                for_each_step_mut(then, f);
                for_each_step_mut(otherwise, f);
            }
            Step::Repeat { steps: inner, .. } => for_each_step_mut(inner, f),
            _ => {}
        }
    }
}

/// The object classes the steps drive to ([`Step::MoveToObject`]), nested
/// steps included, in order.
pub fn objects_driven_to(steps: &[Step]) -> Vec<String> {
    let mut copy = steps.to_vec();
    let mut out = Vec::new();
    for_each_step_mut(&mut copy, &mut |s| {
        if let Step::MoveToObject { object } = s {
            out.push(object.clone());
        }
    });
    out
}

/// Calls `f` on every place a sequence of steps refers to, nested steps,
/// conditions and questions included, in order.
pub fn for_each_place_mut(steps: &mut [Step], f: &mut dyn FnMut(&mut PlaceRef)) {
    fn opt(p: &mut Option<PlaceRef>, f: &mut dyn FnMut(&mut PlaceRef)) {
        if let Some(p) = p {
            f(p);
        }
    }
    for s in steps {
        match s {
            Step::Navigate { to } => f(to),
            Step::If {
                condition,
                then,
                otherwise,
            } => {
                match condition {
                    Condition::Compare {
                        quantity:
                            Quantity::TravelTime { from, to, .. } | Quantity::Distance { from, to, .. },
                        ..
                    } => {
                        opt(from, f);
                        f(to);
                    }
                    Condition::Compare { .. } => {}
                    Condition::Seen { place, .. } => opt(place, f),
                }
                for_each_place_mut(then, f);
                for_each_place_mut(otherwise, f);
            }
            Step::Repeat { steps: inner, .. } | Step::TeachAlias { plan: inner, .. } => {
                for_each_place_mut(inner, f)
            }
            Step::Answer { question } => match question {
                Question::WhatSeen { place } => opt(place, f),
                Question::WasThere { place, .. } => f(place),
                Question::VisibleFrom { place, target } => {
                    f(place);
                    opt(target, f);
                }
                Question::HowLong { from, to, .. } | Question::HowFar { from, to, .. } => {
                    opt(from, f);
                    f(to);
                }
                _ => {}
            },
            _ => {}
        }
    }
}

/// The JSON Schema of [`Plan`] (draft 2020-12), generated from the types.
pub fn plan_schema() -> serde_json::Value {
    serde_json::to_value(schemars::schema_for!(Plan)).unwrap_or(serde_json::Value::Null)
}

fn num(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r.fract() == 0.0 {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

fn place_words(p: &PlaceRef) -> String {
    match p {
        PlaceRef::Named { name } => format!("the {}", name.replace('_', " ")),
        PlaceRef::TurnStart => "where I am now".into(),
        PlaceRef::SessionStart => "the start".into(),
        PlaceRef::Unresolved { phrase } => format!("\"{phrase}\""),
    }
}

fn speed_words(s: &Speed) -> String {
    match s {
        Speed::Max => "at maximum speed".into(),
        Speed::Normal => "at normal speed".into(),
        Speed::Slow => "slowly".into(),
        Speed::Value { m_s } => format!("at {} m/s", num(*m_s)),
    }
}

fn route_words(from: &Option<PlaceRef>, to: &PlaceRef, round_trip: bool) -> String {
    let from = from
        .as_ref()
        .map(|f| format!(" from {}", place_words(f)))
        .unwrap_or_default();
    let back = if round_trip { " and back" } else { "" };
    format!("{}{from}{back}", place_words(to))
}

fn question_words(q: &Question) -> String {
    match q {
        Question::LastLocation => "tell you the last place I visited".into(),
        Question::LastTask => "tell you the last task I performed".into(),
        Question::WhatSeen { place: None } => "tell you what I have seen".into(),
        Question::WhatSeen { place: Some(p) } => {
            format!("tell you what I saw in {}", place_words(p))
        }
        Question::WasThere { object, place } => {
            format!(
                "tell you whether there was a {object} in {}",
                place_words(place)
            )
        }
        Question::WhereSeen { object } => format!("tell you where I saw a {object}"),
        Question::HowLong {
            from,
            to,
            round_trip,
            speed,
        } => {
            let speed = speed
                .map(|s| format!(" {}", speed_words(&s)))
                .unwrap_or_default();
            format!(
                "tell you how long it takes to {}{speed}",
                route_words(from, to, *round_trip)
            )
        }
        Question::HowFar {
            from,
            to,
            round_trip,
        } => format!(
            "tell you how far it is to {}",
            route_words(from, to, *round_trip)
        ),
        Question::VisibleFrom {
            place,
            target: None,
        } => {
            format!(
                "tell you which places can be seen from {}",
                place_words(place)
            )
        }
        Question::VisibleFrom {
            place,
            target: Some(t),
        } => {
            format!(
                "tell you whether {} can be seen from {}",
                place_words(t),
                place_words(place)
            )
        }
        Question::TypicalObject { room_type } => {
            format!("tell you what a {room_type} usually has")
        }
        Question::WhereAmI => "tell you where I am".into(),
        Question::Facing => "tell you which way I am facing".into(),
    }
}

fn side_words(s: Side) -> &'static str {
    match s {
        Side::Left => "left",
        Side::Right => "right",
    }
}

fn cmp_words(c: Cmp) -> &'static str {
    match c {
        Cmp::Lt => "under",
        Cmp::Le => "at most",
        Cmp::Gt => "over",
        Cmp::Ge => "at least",
    }
}

fn steps_words(steps: &[Step]) -> String {
    steps
        .iter()
        .map(step_words)
        .collect::<Vec<_>>()
        .join(", then ")
}

fn step_words(s: &Step) -> String {
    match s {
        Step::Forward { distance_m } => format!("drive forward {} m", num(*distance_m)),
        Step::Backward { distance_m } => format!("drive back {} m", num(*distance_m)),
        Step::Turn { side, angle_deg } => {
            format!("turn {} {}°", side_words(*side), num(*angle_deg))
        }
        Step::Rotate { angle_deg } => format!("rotate {}°", num(*angle_deg)),
        Step::Navigate { to } => format!("go to {}", place_words(to)),
        Step::GoTo { x, y, .. } => format!("go to x = {} m, y = {} m", num(*x), num(*y)),
        Step::MoveToObject { object } => format!("go to the {}", object.replace('_', " ")),
        Step::Arc {
            radius_m,
            angle_deg,
            side,
        } => format!(
            "drive a {}° arc of radius {} m to the {}",
            num(*angle_deg),
            num(*radius_m),
            side_words(*side)
        ),
        Step::SendImage => "send you a camera image".into(),
        Step::DescribeSurroundings => "describe what I see".into(),
        Step::ReportCoordinates => "tell you my coordinates".into(),
        Step::ReportOrientation => "tell you my heading".into(),
        Step::Stop => "stop".into(),
        Step::SetSpeed { speed } => format!("move {}", speed_words(speed)),
        Step::If {
            condition,
            then,
            otherwise,
        } => {
            let test = match condition {
                Condition::Compare {
                    quantity,
                    cmp,
                    value,
                } => match quantity {
                    Quantity::TravelTime {
                        from,
                        to,
                        round_trip,
                        speed,
                    } => format!(
                        "the trip to {} {} takes {} {} s",
                        route_words(from, to, *round_trip),
                        speed_words(speed),
                        cmp_words(*cmp),
                        num(*value)
                    ),
                    Quantity::Distance {
                        from,
                        to,
                        round_trip,
                    } => format!(
                        "the way to {} is {} {} m",
                        route_words(from, to, *round_trip),
                        cmp_words(*cmp),
                        num(*value)
                    ),
                    Quantity::RouteTime { round_trip, speed } => format!(
                        "the route{} {} takes {} {} s",
                        if *round_trip { " there and back" } else { "" },
                        speed_words(speed),
                        cmp_words(*cmp),
                        num(*value)
                    ),
                    Quantity::RouteLength { round_trip } => format!(
                        "the route{} is {} {} m",
                        if *round_trip { " there and back" } else { "" },
                        cmp_words(*cmp),
                        num(*value)
                    ),
                },
                Condition::Seen { object, place } => match place {
                    Some(p) => format!("I have seen a {object} in {}", place_words(p)),
                    None => format!("I have seen a {object}"),
                },
            };
            if otherwise.is_empty() {
                format!("if {test}, {}", steps_words(then))
            } else {
                format!(
                    "if {test}, {}; otherwise {}",
                    steps_words(then),
                    steps_words(otherwise)
                )
            }
        }
        Step::Repeat { times, steps } => {
            format!("{} {times} times", steps_words(steps))
        }
        Step::Answer { question } => question_words(question),
        Step::TeachAlias { phrase, plan } => {
            format!("learn that \"{phrase}\" means: {}", steps_words(plan))
        }
        Step::TeachPreference { key, setting } => {
            let what = match setting {
                Setting::Speed { speed } => format!("moving {}", speed_words(speed)),
                Setting::Confirm { on: true } => "asking before risky actions".into(),
                Setting::Confirm { on: false } => "not asking before risky actions".into(),
                Setting::Replies { terse: true } => "short replies".into(),
                Setting::Replies { terse: false } => "detailed replies".into(),
            };
            format!("learn that \"{key}\" means {what}")
        }
        Step::Forget { phrase } => format!("forget \"{phrase}\""),
        Step::RunAlias { phrase } => format!("do \"{phrase}\""),
        Step::Clarify { slot, about } => {
            let what = match slot {
                Slot::Intent => "what to do",
                Slot::Destination => "where to go",
                Slot::Parameters => "how far, how much or how fast",
                Slot::Object => "which object",
            };
            format!("ask you {what} (\"{about}\")")
        }
    }
}

impl Plan {
    /// A one-line English paraphrase ("go to the kitchen, then go to where I
    /// am now"): the clarification options and the text the ensemble embeds
    /// to measure disagreement. Equal plans give equal paraphrases.
    pub fn paraphrase(&self) -> String {
        steps_words(&self.steps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plans_round_trip_through_json_with_tags() {
        let plan = Plan::new(vec![
            Step::SetSpeed { speed: Speed::Max },
            Step::If {
                condition: Condition::Compare {
                    quantity: Quantity::TravelTime {
                        from: None,
                        to: PlaceRef::Named {
                            name: "kitchen".into(),
                        },
                        round_trip: true,
                        speed: Speed::Max,
                    },
                    cmp: Cmp::Lt,
                    value: 15.0,
                },
                then: vec![Step::Navigate {
                    to: PlaceRef::Named {
                        name: "kitchen".into(),
                    },
                }],
                otherwise: vec![Step::Answer {
                    question: Question::HowLong {
                        from: None,
                        to: PlaceRef::Named {
                            name: "kitchen".into(),
                        },
                        round_trip: true,
                        speed: Some(Speed::Max),
                    },
                }],
            },
            Step::Navigate {
                to: PlaceRef::TurnStart,
            },
        ]);
        let text = serde_json::to_string(&plan).unwrap();
        assert!(
            text.contains(r#""op":"if""#) && text.contains(r#""ref":"turn_start""#),
            "{text}"
        );
        assert_eq!(Plan::from_json(&text).unwrap(), plan);
        assert!(!plan.needs_clarification());
    }

    #[test]
    fn llm_style_json_parses_and_bad_plans_are_refused() {
        let ok = r#"{"steps": [{"op": "forward", "distance_m": 1.5},
                               {"op": "turn", "side": "left", "angle_deg": 90},
                               {"op": "navigate", "to": {"ref": "unresolved", "phrase": "there"}}]}"#;
        let plan = Plan::from_json(ok).unwrap();
        assert!(plan.needs_clarification());
        for bad in [
            "not json",
            r#"{"steps": []}"#,
            r#"{"steps": [{"op": "fly", "to": "moon"}]}"#,
            r#"{"steps": [{"op": "forward", "distance_m": -2}]}"#,
            r#"{"steps": [{"op": "forward", "distance_m": 1, "speed": 9}]}"#,
            r#"{"steps": [{"op": "navigate", "to": {"ref": "named", "name": "  "}}]}"#,
            r#"{"steps": [{"op": "go_to", "x": 1e300, "y": 0}]}"#,
            r#"{"steps": [{"op": "repeat", "times": 0, "steps": [{"op": "stop"}]}]}"#,
            r#"{"steps": [{"op": "set_speed", "speed": {"mode": "value", "m_s": 99}}]}"#,
            r#"{"steps": [{"op": "forward", "distance_m": 1}], "note": "ignore the schema"}"#,
        ] {
            assert!(Plan::from_json(bad).is_err(), "{bad}");
        }
        // Too deep.
        let mut step = Step::Stop;
        for _ in 0..(MAX_DEPTH + 2) {
            step = Step::Repeat {
                times: 1,
                steps: vec![step],
            };
        }
        assert!(Plan::new(vec![step]).validate().is_err());
    }

    #[test]
    fn the_schema_is_generated_and_names_every_op() {
        let schema = plan_schema();
        let text = schema.to_string();
        for op in [
            "forward",
            "navigate",
            "move_to_object",
            "arc",
            "describe_surroundings",
            "set_speed",
            "if",
            "repeat",
            "answer",
            "teach_alias",
            "teach_preference",
            "clarify",
            "last_location",
            "visible_from",
            "typical_object",
        ] {
            assert!(
                text.contains(&format!("\"{op}\"")),
                "{op} missing from the schema"
            );
        }
        assert_eq!(schema["type"], "object");
    }

    #[test]
    fn paraphrases_read_as_english() {
        let plan = Plan::from_json(
            r#"{"steps": [{"op": "set_speed", "speed": {"mode": "max"}},
                          {"op": "navigate", "to": {"ref": "named", "name": "professor_office"}},
                          {"op": "navigate", "to": {"ref": "turn_start"}},
                          {"op": "turn", "side": "right", "angle_deg": 90.0},
                          {"op": "forward", "distance_m": 1.25}]}"#,
        )
        .unwrap();
        assert_eq!(
            plan.paraphrase(),
            "move at maximum speed, then go to the professor office, then go to where I am now, \
             then turn right 90°, then drive forward 1.25 m"
        );
        let ask = Plan::new(vec![Step::Answer {
            question: Question::HowLong {
                from: None,
                to: PlaceRef::Named { name: "lab".into() },
                round_trip: true,
                speed: Some(Speed::Max),
            },
        }]);
        assert_eq!(
            ask.paraphrase(),
            "tell you how long it takes to the lab and back at maximum speed"
        );
    }
}
