//! The episode generator (issue 9): scenario files for any world, from its
//! places, objects and map, in the paper's proportions (EIF 120, MIIR 60,
//! QOR 80, PDS 40, LPL 50), seeded. Each domain draws from several kinds of
//! task and several wordings per kind (synonyms, numbers as words, units,
//! politeness, place aliases); multi-turn episodes mix in distractor tasks.
//! Every expectation is computed from the world's ground truth: the
//! simulator driven by the human's intent (`truth::Truth`), the planner's
//! route lengths, line-of-sight visibility, and what a noise-free camera
//! could have seen of each place's objects.

mod deployment;
mod eif;
mod lpl;
mod miir;
mod pds;
mod phrasing;
mod qor;
mod truth;

use crate::scenario::{
    Domain, Episode, Expect, NumberCheck, OrientationCheck, Persona, PoseCheck, SpeedCheck, Turn,
    START,
};
use phrasing::{digits, Phrasing};
use rand::rngs::StdRng;
use rand::SeedableRng;
use serde::Serialize;
use sil_world::{Place, Point, World};
use std::collections::BTreeMap;
use truth::Truth;

pub use deployment::{generate_deployment, DeploymentShape};

/// Episodes per domain in the paper (§IV-A): 350 in all.
pub const PAPER_COUNTS: [(Domain, usize); 5] = [
    (Domain::Eif, 120),
    (Domain::Miir, 60),
    (Domain::Qor, 80),
    (Domain::Pds, 40),
    (Domain::Lpl, 50),
];

/// Attempts at one episode before the generator gives up on the world.
const ATTEMPTS: usize = 200;

/// Why no scenario could be generated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("cannot generate {domain} episodes for world {world}: {why}")]
pub struct GenerateError {
    /// The world.
    pub world: String,
    /// The domain that failed.
    pub domain: &'static str,
    /// What the world lacks.
    pub why: String,
}

/// A generated scenario file (DESIGN.md §5).
#[derive(Debug, Clone, Serialize)]
pub struct Generated {
    /// How the file names its world.
    pub world: String,
    /// Whether episodes share memory and run in order (a deployment).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub carry_memory: bool,
    /// The episodes.
    pub episodes: Vec<Episode>,
}

impl Generated {
    /// The file's text, with `header` as its leading comment.
    pub fn to_yaml(&self, header: &str) -> String {
        let body = serde_yaml_ng::to_string(self).unwrap_or_default();
        let comment: String = header.lines().map(|l| format!("# {l}\n")).collect();
        let body: String = body.lines().map(|l| quote_yaml11_word(l) + "\n").collect();
        format!("{comment}{body}")
    }
}

/// Quotes a list item that YAML 1.1 readers (PyYAML) would take for a
/// boolean (`- yes` → `- "yes"`); YAML 1.2, which the loader reads, sees a
/// string either way.
fn quote_yaml11_word(line: &str) -> String {
    const WORDS: [&str; 8] = ["yes", "no", "on", "off", "y", "n", "true", "false"];
    match line.trim_start().strip_prefix("- ") {
        Some(w) if WORDS.contains(&w.to_lowercase().as_str()) => {
            let indent = &line[..line.len() - line.trim_start().len()];
            format!("{indent}- \"{w}\"")
        }
        _ => line.to_string(),
    }
}

/// Generates `counts` episodes for `world` (named `world_ref` in the file).
pub fn generate(
    world: &World,
    world_ref: &str,
    seed: u64,
    counts: &[(Domain, usize)],
) -> Result<Generated, GenerateError> {
    let reachable = reachable_places(world);
    if reachable.len() < 3 {
        return Err(GenerateError {
            world: world.name().into(),
            domain: "any",
            why: format!(
                "it has {} places the robot can reach (at least 3 are needed)",
                reachable.len()
            ),
        });
    }
    let mut rng = StdRng::seed_from_u64(seed);
    let mut episodes = Vec::new();
    for &(domain, n) in counts {
        let mut made = 0;
        let mut failures = 0;
        while made < n {
            let sub = StdRng::seed_from_u64(rand::Rng::random(&mut rng));
            let mut g = Gen::new(world, &reachable, sub);
            let turns = g.episode(domain);
            match turns {
                Some(turns) if !turns.is_empty() => {
                    made += 1;
                    let persona = g.persona();
                    episodes.push(Episode {
                        id: format!("{}-{made:03}", domain.name().to_lowercase()),
                        domain,
                        persona,
                        user: None,
                        restart: false,
                        turns,
                    });
                }
                _ => {
                    failures += 1;
                    if failures > ATTEMPTS * n.max(1) {
                        return Err(GenerateError {
                            world: world.name().into(),
                            domain: domain.name(),
                            why: "no task of this domain fits its places and map".into(),
                        });
                    }
                }
            }
        }
    }
    Ok(Generated {
        world: world_ref.to_string(),
        carry_memory: false,
        episodes,
    })
}

/// The places the robot can reach from its start.
fn reachable_places(world: &World) -> Vec<&Place> {
    let t = Truth::new(world);
    let start = world.robot().start.point();
    world
        .places()
        .iter()
        .filter(|p| t.route_m(start, p.position).is_some())
        .collect()
}

/// A turn with its words, hidden intent and checks.
fn turn(say: String, expect: Expect) -> Turn {
    Turn {
        say,
        intent: None,
        expect,
    }
}

/// A turn after which the robot must not have moved (a question, a teaching).
fn still(say: String, expect: Expect) -> Turn {
    turn(
        say,
        Expect {
            no_motion: Some(true),
            ..expect
        },
    )
}

/// The checks of a question whose true answer is no.
fn answered_no() -> Expect {
    Expect {
        answer_any: Some(vec!["no".into()]),
        answer_none: Some(vec!["yes".into()]),
        ..Default::default()
    }
}

/// The names an answer may use for a place.
fn names_of(p: &Place) -> Vec<String> {
    let mut v = vec![p.display_name.clone(), p.key.replace('_', " ")];
    v.extend(p.aliases.iter().cloned());
    v.dedup();
    v
}

/// The ways an answer may write an object class.
fn class_words(class: &str) -> Vec<String> {
    let spaced = class.replace('_', " ");
    if spaced == class {
        vec![class.to_string()]
    } else {
        vec![class.to_string(), spaced]
    }
}

fn at_place(key: &str) -> PoseCheck {
    PoseCheck {
        place: Some(key.to_string()),
        ..PoseCheck::default()
    }
}

fn at_point(p: Point, tol: f64) -> PoseCheck {
    PoseCheck {
        place: None,
        x: Some(round2(p.x)),
        y: Some(round2(p.y)),
        tol: Some(tol),
        ..PoseCheck::default()
    }
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

fn number(value: f64, tol: f64) -> NumberCheck {
    NumberCheck {
        value: round2(value),
        tol: Some(tol),
    }
}

/// Heading in degrees within (-180, 180].
fn heading_deg(yaw: f64) -> f64 {
    round2(sil_world::normalize_angle(yaw).to_degrees())
}

/// Words no place of the world is called by (for unknown-place requests).
const UNKNOWN_PLACES: [&str; 10] = [
    "cafeteria",
    "library",
    "gym",
    "server room",
    "reception",
    "garage",
    "basement",
    "archive",
    "rooftop",
    "mail room",
];

/// Made-up command phrases a user teaches (procedural aliases).
const ALIAS_PHRASES: [&str; 10] = [
    "patrol now",
    "do the rounds",
    "coffee run",
    "start the tour",
    "mail run",
    "security sweep",
    "inspection time",
    "morning check",
    "go on duty",
    "status walk",
];

/// One episode being built: the world, the wording and the ground truth.
struct Gen<'w> {
    world: &'w World,
    places: Vec<&'w Place>,
    ph: Phrasing,
    truth: Truth<'w>,
}

impl<'w> Gen<'w> {
    fn new(world: &'w World, places: &[&'w Place], rng: StdRng) -> Self {
        Self {
            world,
            places: places.to_vec(),
            ph: Phrasing::new(rng),
            truth: Truth::new(world),
        }
    }

    /// The turns of one episode of `domain`, when one fits the world.
    fn episode(&mut self, domain: Domain) -> Option<Vec<Turn>> {
        match domain {
            Domain::Eif => self.eif(),
            Domain::Miir => self.miir(),
            Domain::Qor => self.qor(),
            Domain::Pds => self.pds(),
            Domain::Lpl => self.lpl(),
        }
    }

    fn persona(&mut self) -> Option<Persona> {
        if self.ph.chance(0.3) {
            return None;
        }
        let v = f64::from(self.ph.int(0, 10)) / 10.0;
        let f = f64::from(self.ph.int(0, 10)) / 10.0;
        Some(Persona {
            verbosity: Some(v),
            formality: Some(f),
        })
    }

    /// A place other than the one the robot is in, and none of `not`.
    fn other_place(&mut self, not: &[&str]) -> &'w Place {
        let here = self.truth.current_place().map(|p| p.key.clone());
        let candidates: Vec<&'w Place> = self
            .places
            .iter()
            .copied()
            .filter(|p| Some(&p.key) != here.as_ref() && !not.contains(&p.key.as_str()))
            .collect();
        let pool = if candidates.is_empty() {
            &self.places
        } else {
            &candidates
        };
        pool[self.ph.index(pool.len())]
    }

    /// The check that the robot is where the truth is now.
    fn here(&self) -> PoseCheck {
        let p = self.truth.pose().point();
        if p.distance(self.world.robot().start.point()) < 0.1 {
            return at_place(START);
        }
        match self
            .world
            .places()
            .iter()
            .find(|pl| pl.position.distance(p) < 0.1)
        {
            Some(pl) => at_place(&pl.key),
            None => at_point(p, 0.5),
        }
    }

    // ---- tasks shared by the domains -------------------------------------

    /// "go to the X" → at X.
    fn navigate(&mut self, not: &[&str]) -> Option<(Turn, &'w Place)> {
        let p = self.other_place(not);
        let name = self.ph.place(p);
        let verb = self.ph.pick(&[
            "go to",
            "navigate to",
            "head to",
            "drive to",
            "move to",
            "go over to",
            "make your way to",
        ]);
        let say = self.ph.polite(&format!("{verb} {name}"));
        self.truth.navigate(&p.key).then_some(())?;
        Some((
            turn(
                say,
                Expect {
                    pose: Some(at_place(&p.key)),
                    ..Default::default()
                },
            ),
            p,
        ))
    }

    /// A turn on the spot by a stated angle → heading.
    fn rotation(&mut self) -> Option<Turn> {
        let deg = f64::from(*self.ph.pick(&[&30u32, &45, &60, &90, &90, &120, &180]));
        let left = self.ph.chance(0.5);
        let side = if left { "left" } else { "right" };
        let angle = self.ph.angle(deg);
        let say = if deg == 180.0 && self.ph.chance(0.5) {
            self.ph.pick(&["turn around", "do a u-turn"]).to_string()
        } else {
            match self.ph.int(0, 2) {
                0 => format!("turn {side} {angle}"),
                1 => format!("turn {angle} to the {side}"),
                _ => format!("rotate {angle} to the {side}"),
            }
        };
        let signed = if left || deg == 180.0 { deg } else { -deg };
        self.truth.rotate(signed).then_some(())?;
        let say = self.ph.polite(&say);
        Some(turn(
            say,
            Expect {
                orientation: Some(OrientationCheck {
                    deg: heading_deg(self.truth.pose().yaw),
                    tol: Some(5.0),
                }),
                ..Default::default()
            },
        ))
    }

    /// A straight drive by a stated distance → position.
    fn straight(&mut self) -> Option<Turn> {
        let d = *self.ph.pick(&[&0.5, &1.0, &1.0, &1.5, &2.0, &2.5, &3.0]);
        let back = self.ph.chance(0.25);
        let dist = self.ph.distance(d);
        let say = if back {
            let verb = self
                .ph
                .pick(&["move back", "back up", "reverse", "go backwards"]);
            format!("{verb} {dist}")
        } else {
            match self.ph.int(0, 3) {
                0 => format!("move forward {dist}"),
                1 => format!("go forward {dist}"),
                2 => format!("drive ahead {dist}"),
                _ => format!("move {dist} forward"),
            }
        };
        let ok = self.truth.straight(if back { -d } else { d });
        if !ok || !self.truth.free_at(self.truth.pose().point(), 0.05) {
            return None;
        }
        let say = self.ph.polite(&say);
        Some(turn(
            say,
            Expect {
                pose: Some(at_point(self.truth.pose().point(), 0.2)),
                ..Default::default()
            },
        ))
    }

    /// "how far is the X from here?" → the planner's route length.
    fn distance_question(&mut self) -> Option<Turn> {
        let p = self.other_place(&[]);
        let m = self.truth.route_m(self.truth.pose().point(), p.position)?;
        let name = self.ph.place(p);
        let say = match self.ph.int(0, 3) {
            0 => format!("how far is {name} from here?"),
            1 => format!("what is the distance to {name}?"),
            2 => format!("how far away is {name}?"),
            _ => format!("how many meters is it to {name} from here?"),
        };
        Some(still(
            say,
            Expect {
                answer_number: Some(number(m, 0.15)),
                ..Default::default()
            },
        ))
    }

    /// A task between the ones an episode is about.
    fn distractor(&mut self, motion: bool) -> Option<Turn> {
        match self.ph.int(0, if motion { 3 } else { 1 }) {
            0 => self.rotation(),
            1 => self.distance_question(),
            2 => self.navigate(&[]).map(|(t, _)| t),
            _ => self.straight(),
        }
    }

    /// Up to `most` distractors (at least `least`).
    fn distractors(&mut self, least: u32, most: u32, motion: bool) -> Option<Vec<Turn>> {
        let n = self.ph.int(least, most);
        (0..n).map(|_| self.distractor(motion)).collect()
    }
}
