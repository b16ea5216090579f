//! A person's nicknames for places and objects, learned from interaction:
//! when a question about a place phrase is answered ("go to the brew room"
//! — "which place?" — "the kitchen", or "go to the coffee machine"), or a
//! turn is corrected to another place ("no, I meant the kitchen"), the
//! phrase becomes that person's learned name for the place, or for the
//! class of object the robot then drove to, with evidence
//! ([`sil_memory::LearnedName`]). An object nickname names a class, as
//! plans do: the robot drives to the nearest one it has seen.
//!
//! **The rule** for using one, per person:
//! - it stands while it has more confirmations than contradictions; at
//!   confirmed ≤ contradicted it is forgotten (unlearned);
//! - it is used **without asking** — given to every interpreter as one of the
//!   place's names — when confirmed ≥ 1 + 2 × contradicted (one confirmed
//!   resolution is enough; after each time it was wrong, two more are
//!   needed) and the phrase is not already a name of another place of the
//!   map (nor, for an object nickname, of another class of object);
//! - otherwise it is **confirmed cheaply** when it is said: "Last time
//!   "the lab" meant the Kitchen." with that reading first among the options.
//!   A nickname that is a name of another place of the map is never used
//!   silently: the map's name is not overridden by a guess (teach it
//!   explicitly, "when I say the lab I mean the kitchen", to override it).

use sil_core::names::normalize_name;
use sil_core::plan::{named_places, objects_driven_to, Plan};
pub use sil_memory::Target;
use sil_memory::{LearnedName, Memory, MemoryStore};
use sil_world::World;

/// Words before a place phrase that are not part of its name.
const LEADS: &[&str] = &[
    "the", "a", "an", "my", "our", "your", "his", "her", "their", "this", "that", "to",
];

/// Words after a place phrase that are not part of its name.
const TRAILS: &[&str] = &["please", "now", "thanks", "thank", "you", "then", "again"];

/// How a learned nickname may be used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standing {
    /// Acted on without a question.
    Trusted,
    /// Offered first, with a question.
    Confirm,
}

/// One learned nickname, as the agent uses it in a world.
#[derive(Debug, Clone, PartialEq)]
pub struct Nickname {
    /// The phrase (normalised).
    pub phrase: String,
    /// The place or class of object it names.
    pub target: Target,
    /// How it may be used.
    pub standing: Standing,
    /// The other place of the map (or class of object) this phrase
    /// already names, if any.
    pub shadows: Option<Target>,
    /// The evidence.
    pub evidence: LearnedName,
}

/// The key a place phrase is learned under: its words in normal form
/// without leading articles and possessives ("the Brew-Room" → "brew room").
pub fn phrase_key(phrase: &str) -> String {
    let words: Vec<String> = phrase
        .split_whitespace()
        .map(|w| {
            w.trim_matches(|c: char| !c.is_alphanumeric() && c != '\'')
                .to_lowercase()
        })
        .filter(|w| !w.is_empty())
        .collect();
    let start = words
        .iter()
        .position(|w| !LEADS.contains(&w.as_str()))
        .unwrap_or(words.len());
    let end = words
        .iter()
        .rposition(|w| !TRAILS.contains(&w.as_str()))
        .map_or(start, |i| (i + 1).max(start));
    words[start..end].join(" ")
}

/// The other place of `world` — or, for an object nickname, the other
/// class of object — that `phrase` already names, if any.
pub fn shadowed(world: &World, phrase: &str, target: &Target) -> Option<Target> {
    let place = world
        .find_places(phrase, sil_world::PLACE_NAME_SCORE)
        .into_iter()
        .map(|m| m.key)
        .find(|k| !matches!(target, Target::Place(p) if p == k))
        .map(Target::Place);
    let Target::Object(class) = target else {
        return place;
    };
    place.or_else(|| {
        object_class_among(phrase, world.objects().iter().map(|o| o.class.clone()))
            .filter(|c| c != class)
            .map(Target::Object)
    })
}

/// The object class `phrase` names among `classes` and the common ones.
pub fn object_class_among(
    phrase: &str,
    classes: impl IntoIterator<Item = String>,
) -> Option<String> {
    let ctx = sil_lang::Context {
        objects: classes.into_iter().collect(),
        ..Default::default()
    };
    sil_lang::object_class(phrase, &ctx)
}

/// Whether `plan` goes to `target`: navigates to the place, or drives to
/// an object of the class.
pub fn goes_to(plan: &Plan, target: &Target) -> bool {
    match target {
        Target::Place(k) => named_places(&plan.steps).iter().any(|p| p == k),
        Target::Object(c) => objects_driven_to(&plan.steps).iter().any(|o| o == c),
    }
}

/// The places and classes of object `plan` goes to: places first.
pub fn targets(plan: &Plan) -> Vec<Target> {
    let mut out: Vec<Target> = named_places(&plan.steps)
        .into_iter()
        .map(Target::Place)
        .collect();
    out.extend(
        objects_driven_to(&plan.steps)
            .into_iter()
            .map(Target::Object),
    );
    out
}

/// What the person is told `target` is called ("Kitchen", "coffee machine").
pub fn display_name(world: &World, target: &Target) -> String {
    match target {
        Target::Place(k) => world
            .place(k)
            .map_or_else(|| k.clone(), |p| p.display_name.clone()),
        Target::Object(c) => c.replace('_', " "),
    }
}

/// The standing of a nickname with `evidence`, shadowing a map name or not.
pub fn standing(evidence: &LearnedName, shadows: bool) -> Standing {
    let needed = 1 + 2 * i64::from(evidence.contradicted);
    if !shadows && i64::from(evidence.confirmed) >= needed {
        Standing::Trusted
    } else {
        Standing::Confirm
    }
}

/// The person's nicknames that stand and name a place of `world` or a
/// class of object.
pub fn nicknames<S: MemoryStore>(memory: &Memory<S>, world: &World) -> Vec<Nickname> {
    memory
        .learned_names()
        .into_iter()
        .filter(|(_, l)| {
            l.net() > 0
                && match &l.target {
                    Target::Place(k) => world.place(k).is_some(),
                    Target::Object(_) => true,
                }
        })
        .map(|(t, l)| {
            let shadows = shadowed(world, &t.key, &l.target);
            Nickname {
                phrase: t.key.clone(),
                target: l.target.clone(),
                standing: standing(&l, shadows.is_some()),
                shadows,
                evidence: l,
            }
        })
        .collect()
}

/// Whether `text` says `phrase`: its words in a row, a plural or
/// possessive "s" aside ("take me to the brew rooms" says "brew room").
pub fn says(text: &str, phrase: &str) -> bool {
    let norm = |s: &str| -> Vec<String> {
        normalize_name(s)
            .split(' ')
            .filter(|w| !w.is_empty())
            .map(|w| {
                w.strip_suffix('s')
                    .filter(|r| r.len() > 2)
                    .unwrap_or(w)
                    .to_string()
            })
            .collect()
    };
    let said = norm(text);
    let want = norm(phrase);
    !want.is_empty() && said.windows(want.len()).any(|w| w == want.as_slice())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn evidence(confirmed: u32, contradicted: u32) -> LearnedName {
        LearnedName {
            confirmed,
            contradicted,
            ..LearnedName::new(Target::Place("kitchen".into()), "go to the brew room", 0)
        }
    }

    #[test]
    fn the_rule() {
        assert_eq!(standing(&evidence(1, 0), false), Standing::Trusted);
        assert_eq!(standing(&evidence(1, 0), true), Standing::Confirm);
        assert_eq!(standing(&evidence(2, 1), false), Standing::Confirm);
        assert_eq!(standing(&evidence(3, 1), false), Standing::Trusted);
        assert_eq!(standing(&evidence(9, 0), true), Standing::Confirm);
    }

    #[test]
    fn phrases_and_what_says_them() {
        assert_eq!(phrase_key("the Brew-Room"), "brew-room");
        assert_eq!(phrase_key("to my brew room"), "brew room");
        assert_eq!(phrase_key("the tea hub, please"), "tea hub");
        assert_eq!(phrase_key("the please"), "");
        assert!(says("take me to the brew rooms please", "brew room"));
        assert!(says("Brew room, now!", "brew room"));
        assert!(!says("go to the brewery", "brew room"));
        assert!(!says("anything", ""));
    }

    #[test]
    fn a_phrase_the_map_has_is_shadowing() {
        let world = World::builtin("office").unwrap();
        let kitchen = Target::Place("kitchen".into());
        assert_eq!(
            shadowed(&world, "the lab", &kitchen),
            Some(Target::Place("robotics_lab".into()))
        );
        assert_eq!(shadowed(&world, "brew room", &kitchen), None);
        assert_eq!(shadowed(&world, "kitchenette", &kitchen), None);
        let coffee = Target::Object("coffee_machine".into());
        assert_eq!(shadowed(&world, "bean machine", &coffee), None);
        assert_eq!(
            shadowed(&world, "the microwave", &coffee),
            Some(Target::Object("microwave".into()))
        );
        assert_eq!(
            shadowed(&world, "the kitchen", &coffee),
            Some(Target::Place("kitchen".into()))
        );
    }
}
