//! Long deployments (issue 19): several people on one robot over many
//! sessions, each with their own nicknames for places that no file of the
//! world knows, and for objects the world calls otherwise ("the old beast"
//! for the coffee machine). A nickname's first use is resolved through the
//! robot's question (the simulated human answers from its intent); it comes
//! back later in other wordings, between plain errands of every domain; two
//! people use one phrase for different places; there are restarts; and late
//! in the deployment one person's habit changes (the nickname now means
//! another place, said once by a correction). An object's nickname is first
//! used right after a trip to the object's place, where the ground truth's
//! camera sees it, and its check is the robot ending beside an object of
//! the class.
//!
//! Episode ids say what each episode is, for the report
//! ([`crate::deployment`]): `first-…` (a place nickname's first use),
//! `reuse-…` (a later use), `conflict-…` (the first use by a second person
//! of a phrase another person uses for another place), `change-…` (the use
//! and correction that changes a habit), `object_first-…` and
//! `object_reuse-…` (the same for object nicknames), `errand-…` (anything
//! else).

use super::{at_place, turn, Gen, GenerateError, Generated, Truth};
use crate::scenario::{Domain, Episode, Expect, Persona, PoseCheck, Turn, DEFAULT_OBJECT_TOL_M};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use sil_world::{Place, Point, World};

/// Shape of a generated deployment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DeploymentShape {
    /// People using the robot.
    pub people: usize,
    /// Place nicknames each person has.
    pub nicknames: usize,
    /// Object nicknames each person has.
    pub object_nicknames: usize,
    /// Later uses of each nickname.
    pub reuses: usize,
    /// Plain errand sessions.
    pub errands: usize,
    /// Sessions between restarts.
    pub restart_every: usize,
}

impl Default for DeploymentShape {
    fn default() -> Self {
        Self {
            people: 3,
            nicknames: 2,
            object_nicknames: 1,
            reuses: 6,
            errands: 70,
            restart_every: 25,
        }
    }
}

/// Who may use the robot.
const PEOPLE: [&str; 6] = ["ana", "ben", "chen", "dara", "emil", "fay"];
/// First words of invented nicknames.
const HEADS: [&str; 12] = [
    "brew", "snack", "cozy", "sunny", "blue", "green", "quiet", "tea", "copper", "maple", "cedar",
    "lemon",
];
/// Last words of invented nicknames.
const NOUNS: [&str; 10] = [
    "room", "corner", "den", "nook", "cave", "hub", "hideout", "nest", "cabin", "alcove",
];
/// First words of invented object nicknames.
const OBJECT_HEADS: [&str; 8] = [
    "old", "trusty", "noisy", "shiny", "humming", "grumpy", "lucky", "magic",
];
/// Last words of invented object nicknames.
const OBJECT_NOUNS: [&str; 5] = ["beast", "gadget", "gizmo", "contraption", "wonder"];
/// How people ask for a place by its nickname the first time.
const FIRST: [&str; 4] = [
    "go to the {}",
    "take me to the {}",
    "head to the {}",
    "drive to the {}",
];
/// How they ask again later.
const AGAIN: [&str; 8] = [
    "take me to the {} please",
    "head over to the {}",
    "could you drive to the {}",
    "go to the {}",
    "can you go to the {} now",
    "I need you at the {}",
    "navigate to the {}",
    "the {}, please",
];

/// One person's nickname.
#[derive(Debug, Clone)]
struct Nick {
    person: usize,
    phrase: String,
    place: String,
}

/// A session before ordering.
struct Session {
    /// Position in the deployment, 0 … 1.
    at: f64,
    kind: &'static str,
    domain: Domain,
    person: usize,
    turns: Vec<Turn>,
}

/// Whether `phrase` reads as no name of `world` (nothing resembling it):
/// no place's, no object's.
fn unheard_of(world: &World, phrase: &str) -> bool {
    let objects = sil_lang::Context {
        objects: world.objects().iter().map(|o| o.class.clone()).collect(),
        ..Default::default()
    };
    world.find_places(phrase, 0.6).is_empty()
        && sil_lang::object_class(phrase, &objects).is_none()
        && !phrase.split(' ').any(|w| {
            world
                .places()
                .iter()
                .any(|p| p.names().any(|n| n.contains(w)))
        })
}

fn fill(template: &str, phrase: &str) -> String {
    template.replace("{}", phrase)
}

/// A trip to `place` asked for by `say`, meaning the place.
fn trip(say: String, p: &Place) -> Turn {
    Turn {
        intent: Some(format!("go to the {}", p.display_name)),
        ..turn(
            say,
            Expect {
                pose: Some(at_place(&p.key)),
                ..Default::default()
            },
        )
    }
}

/// Objects worth a nickname: classes of which the world has one object, in
/// a place the robot can reach whose objects the ground truth's camera sees
/// from the place, that the robot can then stop beside (within the check's
/// tolerance): (class, place).
fn nameable_objects(world: &World, reachable: &[&Place]) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for o in world.objects() {
        let one = world
            .objects()
            .iter()
            .filter(|p| p.class == o.class)
            .count()
            == 1;
        let Some(place) = o.place.as_deref() else {
            continue;
        };
        if o.class.is_empty() || !one || !reachable.iter().any(|p| p.key == place) {
            continue;
        }
        let mut truth = Truth::new(world);
        let at = Point::new(o.x, o.y);
        // A free point within a metre beyond the robot's radius.
        let beside = (world.robot().radius + 1.0).min(DEFAULT_OBJECT_TOL_M);
        if truth.navigate(place)
            && truth.seen_in(place).contains(&o.class)
            && truth.approach(at, beside)
            && truth.pose().point().distance(at) <= beside
        {
            out.push((o.class.clone(), place.to_string()));
        }
    }
    out
}

/// A drive to the object of `class`, asked for by `say`.
fn to_object(say: String, class: &str) -> Turn {
    Turn {
        intent: Some(format!("go to the {}", class.replace('_', " "))),
        ..turn(
            say,
            Expect {
                pose: Some(PoseCheck {
                    object: Some(class.to_string()),
                    ..PoseCheck::default()
                }),
                ..Default::default()
            },
        )
    }
}

/// Generates a deployment of `shape` for `world` (named `world_ref` in the file).
pub fn generate_deployment(
    world: &World,
    world_ref: &str,
    seed: u64,
    shape: DeploymentShape,
) -> Result<Generated, GenerateError> {
    let fail = |why: String| GenerateError {
        world: world.name().into(),
        domain: "deployment",
        why,
    };
    let people = shape.people.clamp(1, PEOPLE.len());
    let reachable = super::reachable_places(world);
    if reachable.len() < 4 {
        return Err(fail(format!(
            "it has {} places the robot can reach (at least 4 are needed)",
            reachable.len()
        )));
    }
    let mut rng = StdRng::seed_from_u64(seed);
    let nicks = place_nicknames(world, &reachable, people, &shape, &mut rng).map_err(fail)?;
    let mut sessions = place_sessions(&reachable, &nicks, people, &shape, &mut rng);
    sessions.extend(object_sessions(world, &reachable, people, &shape, seed));
    sessions.extend(errand_sessions(world, &reachable, people, &shape, &mut rng).map_err(fail)?);
    sessions.sort_by(|a, b| a.at.total_cmp(&b.at));
    // Each person keeps one way of speaking.
    let personas: Vec<Option<Persona>> = (0..people)
        .map(|_| {
            Some(Persona {
                verbosity: Some(f64::from(rng.random_range(0..=10u32)) / 10.0),
                formality: Some(f64::from(rng.random_range(0..=10u32)) / 10.0),
            })
        })
        .collect();
    let episodes = sessions
        .into_iter()
        .enumerate()
        .map(|(i, s)| Episode {
            id: format!("{}-{:03}-{}", s.kind, i + 1, PEOPLE[s.person]),
            domain: s.domain,
            persona: personas[s.person],
            user: Some(PEOPLE[s.person].to_string()),
            restart: i > 0 && i % shape.restart_every.max(1) == 0,
            turns: s.turns,
        })
        .collect();
    Ok(Generated {
        world: world_ref.to_string(),
        carry_memory: true,
        episodes,
    })
}

/// Each person's nicknames of places: phrases none resembling a name of
/// the world, each for another reachable place of the person's.
fn place_nicknames(
    world: &World,
    reachable: &[&Place],
    people: usize,
    shape: &DeploymentShape,
    rng: &mut StdRng,
) -> Result<Vec<Nick>, String> {
    let mut phrases: Vec<String> = HEADS
        .iter()
        .flat_map(|h| NOUNS.iter().map(move |n| format!("{h} {n}")))
        .filter(|p| unheard_of(world, p))
        .collect();
    let mut nicks: Vec<Nick> = Vec::new();
    for person in 0..people {
        let mut used: Vec<String> = Vec::new();
        for _ in 0..shape.nicknames {
            if phrases.is_empty() {
                return Err("no unused nickname is left".into());
            }
            let phrase = phrases.swap_remove(rng.random_range(0..phrases.len()));
            let pool: Vec<&&Place> = reachable
                .iter()
                .filter(|p| !used.contains(&p.key))
                .collect();
            let p = pool[rng.random_range(0..pool.len())];
            used.push(p.key.clone());
            nicks.push(Nick {
                person,
                phrase,
                place: p.key.clone(),
            });
        }
    }
    Ok(nicks)
}

/// The sessions that use the place nicknames: each one's first use, the
/// reuses, the phrase a second person means another place by (a
/// conflict), and the last person's habit that changes at 70 %.
fn place_sessions(
    reachable: &[&Place],
    nicks: &[Nick],
    people: usize,
    shape: &DeploymentShape,
    rng: &mut StdRng,
) -> Vec<Session> {
    let mut sessions: Vec<Session> = Vec::new();
    let place = |key: &str| reachable.iter().find(|p| p.key == key).copied();
    // A phrase two people use for different places: the second person's
    // first use comes after the first person has used it a while.
    let conflict = (people >= 2).then(|| {
        let a = nicks[0].clone();
        let other: Vec<&&Place> = reachable.iter().filter(|p| p.key != a.place).collect();
        let p = other[rng.random_range(0..other.len())];
        Nick {
            person: 1,
            phrase: a.phrase.clone(),
            place: p.key.clone(),
        }
    });
    // The habit that changes: the last person's first nickname, at 70 %.
    let changed = nicks
        .iter()
        .rposition(|n| n.person == people - 1)
        .map(|i| (i, 0.7));
    for (i, n) in nicks.iter().chain(conflict.iter()).enumerate() {
        let is_conflict = i >= nicks.len();
        let Some(p) = place(&n.place) else { continue };
        let first_at = if is_conflict {
            0.35
        } else {
            rng.random_range(0.0..0.25)
        };
        let say = fill(FIRST[rng.random_range(0..FIRST.len())], &n.phrase);
        sessions.push(Session {
            at: first_at,
            kind: if is_conflict { "conflict" } else { "first" },
            domain: Domain::Lpl,
            person: n.person,
            turns: vec![trip(say, p)],
        });
        let change = changed.filter(|(c, _)| *c == i && !is_conflict);
        let mut new_place: Option<&Place> = None;
        if let Some((_, at)) = change {
            let other: Vec<&&Place> = reachable
                .iter()
                .filter(|q| {
                    q.key != n.place
                        && !nicks
                            .iter()
                            .any(|m| m.person == n.person && m.place == q.key)
                })
                .collect();
            let q = *other[rng.random_range(0..other.len())];
            new_place = Some(q);
            let said = fill(AGAIN[rng.random_range(0..AGAIN.len())], &n.phrase);
            sessions.push(Session {
                at,
                kind: "change",
                domain: Domain::Lpl,
                person: n.person,
                turns: vec![
                    // Whatever the robot does, the person then says what they meant.
                    Turn {
                        intent: Some(format!("go to the {}", q.display_name)),
                        ..turn(said, Expect::default())
                    },
                    trip(format!("no, I meant the {}", q.display_name), q),
                ],
            });
        }
        for k in 0..shape.reuses {
            let lo = first_at + 0.05;
            let at =
                lo + (1.0 - lo) * (k as f64 + rng.random_range(0.0..1.0)) / shape.reuses as f64;
            let target = match (change, new_place) {
                (Some((_, c)), Some(q)) if at > c => q,
                _ => p,
            };
            let say = fill(AGAIN[rng.random_range(0..AGAIN.len())], &n.phrase);
            sessions.push(Session {
                at,
                kind: "reuse",
                domain: Domain::Lpl,
                person: n.person,
                turns: vec![trip(say, target)],
            });
        }
    }
    sessions
}

/// Each person's nicknames of objects and their sessions, drawn from a
/// generator of their own so that the rest of a seed's deployment is the
/// same with or without them.
fn object_sessions(
    world: &World,
    reachable: &[&Place],
    people: usize,
    shape: &DeploymentShape,
    seed: u64,
) -> Vec<Session> {
    let mut sessions: Vec<Session> = Vec::new();
    let mut rng_objects = StdRng::seed_from_u64(seed.wrapping_add(0x0b_1ec7));
    let mut objects = nameable_objects(world, reachable);
    let mut object_phrases: Vec<String> = OBJECT_HEADS
        .iter()
        .flat_map(|h| OBJECT_NOUNS.iter().map(move |n| format!("{h} {n}")))
        .filter(|p| unheard_of(world, p))
        .collect();
    for person in 0..people {
        for _ in 0..shape.object_nicknames {
            if objects.is_empty() || object_phrases.is_empty() {
                break;
            }
            let (class, place) = objects.swap_remove(rng_objects.random_range(0..objects.len()));
            let phrase =
                object_phrases.swap_remove(rng_objects.random_range(0..object_phrases.len()));
            let Some(p) = reachable.iter().find(|p| p.key == place) else {
                continue;
            };
            let first_at = rng_objects.random_range(0.0..0.25);
            let say = fill(FIRST[rng_objects.random_range(0..FIRST.len())], &phrase);
            sessions.push(Session {
                at: first_at,
                kind: "object_first",
                domain: Domain::Lpl,
                person,
                turns: vec![
                    trip(format!("go to the {}", p.display_name), p),
                    to_object(say, &class),
                ],
            });
            for k in 0..shape.reuses {
                let lo = first_at + 0.05;
                let at = lo
                    + (1.0 - lo) * (k as f64 + rng_objects.random_range(0.0..1.0))
                        / shape.reuses as f64;
                let say = fill(AGAIN[rng_objects.random_range(0..AGAIN.len())], &phrase);
                sessions.push(Session {
                    at,
                    kind: "object_reuse",
                    domain: Domain::Lpl,
                    person,
                    turns: vec![to_object(say, &class)],
                });
            }
        }
    }
    sessions
}

/// Plain errands of every domain, from the paper's generator.
fn errand_sessions(
    world: &World,
    reachable: &[&Place],
    people: usize,
    shape: &DeploymentShape,
    rng: &mut StdRng,
) -> Result<Vec<Session>, String> {
    let mut sessions: Vec<Session> = Vec::new();
    let domains = [
        (Domain::Eif, 4),
        (Domain::Qor, 3),
        (Domain::Miir, 1),
        (Domain::Lpl, 1),
        (Domain::Pds, 1),
    ];
    let weights: u32 = domains.iter().map(|(_, w)| w).sum();
    let mut errands = 0;
    let mut tries = 0;
    while errands < shape.errands {
        tries += 1;
        if tries > 200 * shape.errands.max(1) {
            return Err("no errand fits its places and map".into());
        }
        let mut pick = rng.random_range(0..weights);
        let domain = domains
            .iter()
            .find(|(_, w)| {
                let hit = pick < *w;
                pick = pick.saturating_sub(*w);
                hit
            })
            .map_or(Domain::Eif, |(d, _)| *d);
        let sub = StdRng::seed_from_u64(rng.random());
        let mut g = Gen::new(world, reachable, sub);
        let Some(turns) = g.episode(domain).filter(|t| !t.is_empty()) else {
            continue;
        };
        errands += 1;
        sessions.push(Session {
            at: rng.random_range(0.0..1.0),
            kind: "errand",
            domain,
            person: rng.random_range(0..people),
            turns,
        });
    }
    Ok(sessions)
}
