//! Scenario files (DESIGN.md §5), loaded exactly as specified: unknown keys
//! and unknown checks are errors; every place a check names must exist in
//! the scenario's world (or be `start`); every error names the file, the
//! episode and the turn.

use crate::error::expectation;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sil_world::World;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The place name that means the robot's start pose in checks.
pub const START: &str = "start";

/// Default `pose` tolerance, metres (the paper's 0.5 m for navigation).
pub const DEFAULT_POSE_TOL_M: f64 = 0.5;
/// Default `pose {object}` tolerance, metres: the robot stops beside an
/// object, not on it (the agent: at the free point nearest the object's
/// centre, at most its radius and 1 m away).
pub const DEFAULT_OBJECT_TOL_M: f64 = 1.5;
/// Default `orientation` tolerance, degrees.
pub const DEFAULT_ORIENTATION_TOL_DEG: f64 = 10.0;
/// Default relative `answer_number` tolerance.
pub const DEFAULT_NUMBER_TOL: f64 = 0.15;

/// The paper's five task domains.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize, Serialize)]
pub enum Domain {
    /// Embodied instruction following.
    #[serde(rename = "EIF")]
    Eif,
    /// Memory-based interactive information retrieval.
    #[serde(rename = "MIIR")]
    Miir,
    /// Query-oriented reasoning.
    #[serde(rename = "QOR")]
    Qor,
    /// Proactive dialogue and suggestion.
    #[serde(rename = "PDS")]
    Pds,
    /// Long-term preference learning.
    #[serde(rename = "LPL")]
    Lpl,
}

impl Domain {
    /// The domain's name as the paper writes it.
    pub fn name(self) -> &'static str {
        match self {
            Domain::Eif => "EIF",
            Domain::Miir => "MIIR",
            Domain::Qor => "QOR",
            Domain::Pds => "PDS",
            Domain::Lpl => "LPL",
        }
    }
}

/// The simulated human's style.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Persona {
    /// 0 = terse … 1 = wordy.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub verbosity: Option<f64>,
    /// 0 = casual … 1 = formal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub formality: Option<f64>,
}

/// `pose {place | x, y | object ; tol}`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PoseCheck {
    /// A place key (or `start`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<String>,
    /// Map x, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<f64>,
    /// Map y, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
    /// An object class: the robot ends beside one of the world's objects
    /// of this class (their true positions).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub object: Option<String>,
    /// Metres (default 0.5; beside an object, [`DEFAULT_OBJECT_TOL_M`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tol: Option<f64>,
}

/// `orientation {deg, tol}`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OrientationCheck {
    /// Heading, degrees, counter-clockwise from +x.
    pub deg: f64,
    /// Degrees (default 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tol: Option<f64>,
}

/// `answer_number {value, tol}`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct NumberCheck {
    /// The expected number.
    pub value: f64,
    /// Relative tolerance (default 0.15).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tol: Option<f64>,
}

/// `speed {at_least | at_most}`, m/s actually reached.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedCheck {
    /// The highest speed must reach this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_least: Option<f64>,
    /// The highest speed must stay below this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_most: Option<f64>,
}

/// What must hold after a turn (all listed checks).
#[derive(Debug, Clone, PartialEq, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    /// Where the robot ends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose: Option<PoseCheck>,
    /// Places whose area it entered, in order (a subsequence).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub visits: Option<Vec<String>>,
    /// Its heading at the end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<OrientationCheck>,
    /// What it said contains one of these.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answer_any: Option<Vec<String>>,
    /// What it said contains all of these.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answer_all: Option<Vec<String>>,
    /// What it said contains none of these.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answer_none: Option<Vec<String>>,
    /// What it said holds a number close to this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answer_number: Option<NumberCheck>,
    /// Whether it asked for clarification.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clarify: Option<bool>,
    /// Whether the pose stayed the same.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub no_motion: Option<bool>,
    /// The highest linear speed of the turn.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<SpeedCheck>,
}

/// One turn of the human.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Turn {
    /// The human's words.
    pub say: String,
    /// What the human means (hidden; used only to answer a question).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intent: Option<String>,
    /// The checks.
    #[serde(default, skip_serializing_if = "Expect::is_empty")]
    pub expect: Expect,
}

impl Expect {
    /// Whether no check is listed.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }
}

impl Turn {
    /// The intent, defaulting to the words.
    pub fn intent(&self) -> &str {
        self.intent.as_deref().unwrap_or(&self.say)
    }
}

/// One episode.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Episode {
    /// Unique within the file.
    pub id: String,
    /// Its task domain.
    pub domain: Domain,
    /// The simulated human's style.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub persona: Option<Persona>,
    /// Who speaks (whose memory, beliefs and φ; `carry_memory` files only;
    /// default [`DEFAULT_USER`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub user: Option<String>,
    /// Before this episode the agents' state is saved and they are rebuilt
    /// from their state directories, as a process restart would
    /// (`carry_memory` files only).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub restart: bool,
    /// The turns, in order.
    pub turns: Vec<Turn>,
}

/// Whose memory an episode uses when it names no `user`.
pub const DEFAULT_USER: &str = "user";

impl Episode {
    /// Who speaks in it.
    pub fn user(&self) -> &str {
        self.user.as_deref().unwrap_or(DEFAULT_USER)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    world: String,
    #[serde(default)]
    carry_memory: bool,
    episodes: Vec<serde_yaml_ng::Value>,
}

/// Why a turn does not read, naming the check at fault (`expect.pose: …`).
fn turn_error(t: serde_yaml_ng::Value) -> Option<String> {
    let whole = serde_yaml_ng::from_value::<Turn>(t.clone()).err()?;
    if let Some(checks) = t.get("expect").and_then(|x| x.as_mapping()) {
        for (k, v) in checks {
            let mut one = serde_yaml_ng::Mapping::new();
            one.insert(k.clone(), v.clone());
            if let Err(e) = serde_yaml_ng::from_value::<Expect>(serde_yaml_ng::Value::Mapping(one))
            {
                let key = k.as_str().unwrap_or("?");
                return Some(format!("expect.{key}: {e}"));
            }
        }
    }
    Some(whole.to_string())
}

/// Deserialises one episode, naming its id and the turn that is wrong.
fn episode_from(v: serde_yaml_ng::Value, index: usize, file: &Path) -> Result<Episode> {
    let id = v
        .get("id")
        .and_then(|i| i.as_str())
        .map_or_else(|| format!("#{}", index + 1), str::to_string);
    let turns = v.get("turns").and_then(|t| t.as_sequence()).cloned();
    serde_yaml_ng::from_value::<Episode>(v).map_err(|e| {
        // Find the turn at fault by reading each on its own.
        let turn = turns
            .iter()
            .flatten()
            .position(|t| serde_yaml_ng::from_value::<Turn>(t.clone()).is_err());
        let detail = match turn.and_then(|i| turns.as_ref().map(|ts| ts[i].clone())) {
            Some(t) => turn_error(t).unwrap_or_else(|| e.to_string()),
            None => e.to_string(),
        };
        bad(file, Some(&id), turn.map(|i| i + 1), detail)
    })
}

/// A loaded, validated scenario file.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Where it came from.
    pub file: PathBuf,
    /// Its world, loaded.
    pub world: World,
    /// Whether episodes share memory and run in order.
    pub carry_memory: bool,
    /// The episodes.
    pub episodes: Vec<Episode>,
}

fn bad(file: &Path, episode: Option<&str>, turn: Option<usize>, detail: String) -> Error {
    Error::Scenario {
        file: file.to_path_buf(),
        episode: episode.map(str::to_string),
        turn,
        detail,
    }
}

impl Scenario {
    /// Reads and validates the scenario at `file`. A relative world path is
    /// resolved against the file's folder.
    pub fn load(file: &Path) -> Result<Self> {
        Self::load_on(file, None)
    }

    /// Reads the scenario at `file` and runs it on `world` (a built-in name
    /// or a directory, relative to the working directory) instead of the
    /// file's own world, when given; every place it names is checked
    /// against that world.
    pub fn load_on(file: &Path, world: Option<&str>) -> Result<Self> {
        let text = std::fs::read_to_string(file)
            .map_err(|e| bad(file, None, None, format!("cannot read it: {e}")))?;
        Self::parse_on(&text, file, world)
    }

    /// Parses and validates scenario `text` as if read from `file`.
    pub fn parse(text: &str, file: &Path) -> Result<Self> {
        Self::parse_on(text, file, None)
    }

    fn parse_on(text: &str, file: &Path, world: Option<&str>) -> Result<Self> {
        let raw: ScenarioFile = serde_yaml_ng::from_str(text)
            .map_err(|e| bad(file, None, None, format!("not a scenario file: {e}")))?;
        let world = match world {
            Some(w) => load_world(w, Path::new("."), file)?,
            None => load_world(&raw.world, file.parent().unwrap_or(Path::new(".")), file)?,
        };
        let mut ids = BTreeSet::new();
        if raw.episodes.is_empty() {
            return Err(bad(file, None, None, "it has no episodes".into()));
        }
        let episodes = raw
            .episodes
            .into_iter()
            .enumerate()
            .map(|(i, v)| episode_from(v, i, file))
            .collect::<Result<Vec<Episode>>>()?;
        for e in &episodes {
            if e.id.trim().is_empty() {
                return Err(bad(file, None, None, "an episode has an empty id".into()));
            }
            if !ids.insert(e.id.clone()) {
                return Err(bad(file, Some(&e.id), None, "the id is used twice".into()));
            }
            validate_episode(e, &world, file)?;
            if !raw.carry_memory && (e.user.is_some() || e.restart) {
                return Err(bad(
                    file,
                    Some(&e.id),
                    None,
                    "`user` and `restart` need `carry_memory: true` at the top of the file".into(),
                ));
            }
            if let Some(u) = &e.user {
                sil_memory::check_user(u)
                    .map_err(|why| bad(file, Some(&e.id), None, format!("`user`: {why}")))?;
            }
        }
        Ok(Self {
            file: file.to_path_buf(),
            world,
            carry_memory: raw.carry_memory,
            episodes,
        })
    }
}

/// The world `name`: built in, or a directory (relative to `base`).
pub(crate) fn load_world(name: &str, base: &Path, file: &Path) -> Result<World> {
    let err = |source| Error::World {
        file: file.to_path_buf(),
        world: name.to_string(),
        source,
    };
    if sil_world::BUILTIN_WORLDS.contains(&name) {
        return World::builtin(name).map_err(err);
    }
    let path = Path::new(name);
    let dir = if path.is_relative() {
        base.join(path)
    } else {
        path.to_path_buf()
    };
    World::load(&dir).map_err(err)
}

fn validate_episode(e: &Episode, world: &World, file: &Path) -> Result<()> {
    if e.turns.is_empty() {
        return Err(bad(
            file,
            Some(&e.id),
            None,
            "the episode has no turns".into(),
        ));
    }
    if let Some(p) = &e.persona {
        for (what, v) in [("verbosity", p.verbosity), ("formality", p.formality)] {
            if v.is_some_and(|v| !(0.0..=1.0).contains(&v)) {
                return Err(bad(
                    file,
                    Some(&e.id),
                    None,
                    format!("persona {what} must be in [0, 1]"),
                ));
            }
        }
    }
    for (i, t) in e.turns.iter().enumerate() {
        let at = |detail: String| bad(file, Some(&e.id), Some(i + 1), detail);
        if t.say.trim().is_empty() {
            return Err(at("`say` is empty".into()));
        }
        validate_expect(&t.expect, world).map_err(|e| at(e.to_string()))?;
    }
    Ok(())
}

fn known_place(world: &World, key: &str) -> Result<()> {
    if key == START || world.place(key).is_some() {
        return Ok(());
    }
    let keys: Vec<&str> = world.places().iter().map(|p| p.key.as_str()).collect();
    Err(expectation(format!(
        "no place `{key}` in world {} (its places: {}, or `start`)",
        world.name(),
        keys.join(", ")
    )))
}

fn tolerance(what: &str, v: Option<f64>) -> Result<()> {
    match v {
        Some(t) if !t.is_finite() || t < 0.0 => Err(expectation(format!(
            "{what} tolerance must be a number ≥ 0, got {t}"
        ))),
        _ => Ok(()),
    }
}

fn finite(what: &str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(expectation(format!("{what} must be a finite number")))
    }
}

fn validate_expect(x: &Expect, world: &World) -> Result<()> {
    if let Some(p) = &x.pose {
        match (&p.place, p.x, p.y, &p.object) {
            (Some(k), None, None, None) => known_place(world, k)?,
            (None, Some(a), Some(b), None) => {
                finite("pose x", a)?;
                finite("pose y", b)?;
            }
            (None, None, None, Some(class)) => {
                if !world.objects().iter().any(|o| o.class == *class) {
                    return Err(expectation(format!(
                        "`pose` names object {class:?}, which the world has none of"
                    )));
                }
            }
            _ => {
                return Err(expectation(
                    "`pose` needs exactly one of `place`, both `x` and `y`, or `object`",
                ))
            }
        }
        tolerance("pose", p.tol)?;
    }
    for k in x.visits.iter().flatten() {
        known_place(world, k)?;
    }
    if let Some(o) = &x.orientation {
        finite("orientation deg", o.deg)?;
        tolerance("orientation", o.tol)?;
    }
    if let Some(n) = &x.answer_number {
        finite("answer_number value", n.value)?;
        tolerance("answer_number", n.tol)?;
    }
    if let Some(s) = &x.speed {
        if s.at_least.is_none() && s.at_most.is_none() {
            return Err(expectation("`speed` needs `at_least` or `at_most`"));
        }
        for v in s.at_least.iter().chain(&s.at_most) {
            finite("speed", *v)?;
        }
    }
    for (what, list) in [
        ("answer_any", &x.answer_any),
        ("answer_all", &x.answer_all),
        ("answer_none", &x.answer_none),
    ] {
        if list
            .as_ref()
            .is_some_and(|l| l.is_empty() || l.iter().any(|s| s.is_empty()))
        {
            return Err(expectation(format!("`{what}` needs non-empty strings")));
        }
    }
    Ok(())
}
