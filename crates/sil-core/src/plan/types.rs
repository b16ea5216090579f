//! The plan schema's types: serde types from which the JSON Schema that
//! validates and constrains LLM output is generated ([`plan_schema`]).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::check::PlanError;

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
}

/// The JSON Schema of [`Plan`] (draft 2020-12), generated from the types.
pub fn plan_schema() -> serde_json::Value {
    serde_json::to_value(schemars::schema_for!(Plan)).unwrap_or(serde_json::Value::Null)
}
