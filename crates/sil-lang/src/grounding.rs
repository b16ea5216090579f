//! Grounding: whether a plan is supported by what was said and by the
//! context, checked for every interpreter's plan before it may move the
//! robot (an LLM's confident answer is one opinion, not evidence).
//!
//! A plan is grounded when each of its parts is:
//!
//! - **numbers** — a distance, angle, speed, radius, repetition count,
//!   compared value or coordinate is a number said (in any unit the parser
//!   knows, converted), a number of the context (the previous plan, a
//!   taught alias or preference), or one of the documented defaults
//!   ([`DEFAULT_DISTANCES_M`], [`DEFAULT_ANGLES_DEG`]) — and a default
//!   only where the words ask for that kind of motion (a direction, a turn,
//!   a verb of motion);
//! - **directions** — a side or a way (forward, back) the plan takes is one
//!   the words name, when they name any;
//! - **places** — by their kind, in the table below;
//! - **objects** — an object is said, or referred to ("it") and known;
//! - **skills** — teaching and forgetting only from words that read as
//!   teaching or forgetting; a taught alias only when its phrase is said; a
//!   speed only when a word of speed (or a taught preference) is said.
//!
//! Questions, reports, images, stop and clarification move nothing and are
//! grounded whatever their numbers; the places a question or a condition
//! names are grounded like any other.
//!
//! A place a plan goes to is grounded, by its kind, when:
//!
//! | place (`ref`) | grounded when the words … | or the context … |
//! |---|---|---|
//! | a named place (`named`) | name it, as closely as the rules parser needs to consider it (typos, part of a name, its number) | has it among the dialogue's places and the words refer back ("there", "the previous room"); a taught alias or a past command of the person's that names it is said |
//! | the session's start (`session_start`) | say a word of the start (`START_PHRASES`, `lexicon/grounding.yaml`: "the start", "home", "where you began", "base", "your dock"; a charge, when no charger is on the map — phrases, so that "the seminar is starting" or "the loading dock" name none) | has a taught alias said whose plan goes there; the last plan goes there and the words refer back ("do that again") |
//! | where this turn began (`turn_start`) | refer to where the speaker or robot is (`HERE_PHRASES`: "here", "where I am", "to me") or return (`RETURN_PHRASES`: "come back", "return", "and back"; "back" alone is a direction) | as for the start |
//! | a place nobody knows (`unresolved`) | always: it moves nothing, the agent asks | |

use crate::rules::lexer::{angle_unit, distance_unit, time_unit, tokenize, Tok};
use crate::rules::places::MIN_NAME_SCORE;
use crate::rules::{lexicon, teach};
use crate::Context;
use sil_core::names::{normalize_name, rank_names};
use sil_core::plan::{
    named_places, walk, Condition, Nested, PlaceRef, Plan, Quantity, Setting, Side, Speed, Step,
};
use std::collections::HashSet;

/// Distances a motion may take when none was said: the rules parser's
/// readings of "move forward" (1 m, or 0.5 m or 2 m), "a bit" (0.3 m,
/// 0.5 m, 1 m) and "go back" (1 m).
pub const DEFAULT_DISTANCES_M: &[f64] = &[0.3, 0.5, 1.0, 2.0];
/// Angles a turn may take when none was said: "turn left" (90°), "a bit"
/// (15°, 30°, 45°), "turn around" (180°), "spin" (360°).
pub const DEFAULT_ANGLES_DEG: &[f64] = &[15.0, 30.0, 45.0, 90.0, 180.0, 360.0];

// The vocabulary, from `lexicon/grounding.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/grounding.rs"));

/// Whether `w` could name something ("wc" can): no number, not a
/// [`FUNCTION`] word.
fn is_content_word(w: &str) -> bool {
    w.parse::<f64>().is_err() && !FUNCTION.contains(&w)
}

/// Whether `phrase` holds a word that names something by itself rather
/// than referring back ("the brew room" does; "there", "that room" and
/// "the same place" do not): the test for a phrase the agent may learn as
/// a person's name for a place.
pub fn can_name(phrase: &str) -> bool {
    normalize_name(phrase)
        .split(' ')
        .any(|w| !w.is_empty() && is_content_word(w) && !REFERRING.contains(&w))
}

/// Whether `phrase` could be a person's own name for a place: it
/// [`can_name`] something, and none of its words (articles aside) is a word
/// of commands — a function word, a number, a motion, a side, a way or a
/// speed ("brew room" could; "please drive", "over there" and "left
/// corner" could not).
pub fn can_be_nickname(phrase: &str) -> bool {
    can_name(phrase)
        && normalize_name(phrase)
            .split(' ')
            .filter(|w| !w.is_empty())
            .all(|w| w.parse::<f64>().is_err() && !FUNCTION.contains(&w) && !names_motion(w))
}

/// Whether `word` asks for a motion, a turn, a way, a side or a speed.
pub(crate) fn names_motion(word: &str) -> bool {
    [MOVING, TURNING, FORWARD, BACKWARD, LEFT, RIGHT, FAST, SLOW]
        .iter()
        .any(|list| list.contains(&word))
}

/// Whether `word` names a way or a side to go, or a speed ("left",
/// "back", "slowly"), not the act of moving itself.
pub(crate) fn names_way(word: &str) -> bool {
    [FORWARD, BACKWARD, LEFT, RIGHT, FAST, SLOW]
        .iter()
        .any(|list| list.contains(&word))
}

/// Words of a repetition without a number.
const REPEATING: &[(&str, f64)] = &[("twice", 2.0), ("again", 2.0), ("thrice", 3.0)];

/// Why a plan is not grounded in what was said.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("not grounded in the words: {0}")]
pub struct Ungrounded(pub String);

/// What the words and the context give a plan to stand on, read once per
/// utterance and used for every member's plan ([`Evidence::check`]).
pub struct Evidence<'a> {
    ctx: &'a Context,
    toks: Vec<Tok>,
    words: HashSet<String>,
    /// Numbers said, as said, each with the unit word after it, if any.
    said: Vec<(f64, Option<String>)>,
    /// Numbers of the context's plans and settings.
    known: Vec<f64>,
    named: Option<HashSet<String>>,
    /// Distances and angles said with their units.
    said_distances: usize,
    said_angles: usize,
    /// Words naming a side, and a way (forward, back).
    side_words: usize,
    way_words: usize,
    /// Straight drives and turns of the plan (a default may stand only for
    /// a motion whose number was not said).
    drives: usize,
    turns: usize,
    /// A number was written that reads as none ("1/0"): no default nor a
    /// lone unit word stands for it.
    unreadable_number: bool,
}

fn count_motions(steps: &[Step], drives: &mut usize, turns: &mut usize) {
    for s in walk(steps, Nested::ALL).steps() {
        match s {
            Step::Forward { .. } | Step::Backward { .. } => *drives += 1,
            Step::Turn { .. } | Step::Rotate { .. } | Step::Arc { .. } => *turns += 1,
            _ => {}
        }
    }
}

/// Whether `w` counts whole turns ("a quarter turn", "two rotations").
fn is_turn_unit(w: &str) -> bool {
    matches!(
        w,
        "turn" | "turns" | "rotation" | "rotations" | "circle" | "circles"
    )
}

fn close(a: f64, b: f64) -> bool {
    (a.abs() - b.abs()).abs() <= 0.005 + 0.01 * b.abs()
}

fn numbers_of(steps: &[Step], out: &mut Vec<f64>) {
    for s in walk(steps, Nested::ALL).steps() {
        match s {
            Step::Forward { distance_m } | Step::Backward { distance_m } => out.push(*distance_m),
            Step::Turn { angle_deg, .. } | Step::Rotate { angle_deg } => out.push(*angle_deg),
            Step::Arc {
                radius_m,
                angle_deg,
                ..
            } => out.extend([*radius_m, *angle_deg]),
            Step::GoTo { x, y, .. } => out.extend([*x, *y]),
            Step::SetSpeed {
                speed: Speed::Value { m_s },
            } => out.push(*m_s),
            Step::If {
                condition: Condition::Compare { value, .. },
                ..
            } => out.push(*value),
            Step::Repeat { times, .. } => out.push(*times as f64),
            _ => {}
        }
    }
}

/// Whether `w` is written as a number that the lexer could not read
/// ("1/0", "1e999"): digits and number signs only, unlike "2nd".
fn is_unreadable_number(w: &str) -> bool {
    w.starts_with(|c: char| c.is_ascii_digit())
        && w.chars()
            .all(|c| c.is_ascii_digit() || ".,/^eE+-".contains(c))
}

/// The numbers in `toks`, each with the unit word after it, if any.
fn numbers_said(toks: &[Tok]) -> Vec<(f64, Option<String>)> {
    toks.iter()
        .enumerate()
        .filter_map(|(i, t)| {
            let unit = toks
                .get(i + 1)
                .and_then(Tok::word)
                .filter(|w| crate::rules::lexer::is_unit_word(w) || is_turn_unit(w))
                .map(str::to_string);
            t.num().map(|n| (n, unit))
        })
        .collect()
}

impl<'a> Evidence<'a> {
    /// The evidence of `utterance` in `ctx`.
    pub fn new(utterance: &str, ctx: &'a Context) -> Self {
        let toks = tokenize(utterance, &lexicon(ctx));
        let unit_after = |f: fn(&str) -> bool| {
            toks.windows(2)
                .filter(|w| {
                    (w[0].num().is_some() || matches!(w[0].word(), Some("a" | "an")))
                        && w[1].word().is_some_and(f)
                })
                .count()
        };
        let said_distances = unit_after(|w| distance_unit(w).is_some());
        let unreadable_number = toks
            .iter()
            .any(|t| t.word().is_some_and(is_unreadable_number));
        let said_angles = unit_after(|w| angle_unit(w) || is_turn_unit(w));
        let words = toks
            .iter()
            .filter_map(|t| match t {
                Tok::Word(w) => Some(w.clone()),
                _ => None,
            })
            .collect();
        let mut said = numbers_said(&toks);
        // "1,500": the number read with a decimal comma is said too.
        if let Some(other) = crate::rules::digits::european_reading(utterance) {
            said.extend(numbers_said(&tokenize(&other, &lexicon(ctx))));
        }
        let count = |ws: &[&str]| {
            toks.iter()
                .filter(|t| t.word().is_some_and(|w| ws.contains(&w)))
                .count()
        };
        let side_words = count(LEFT) + count(RIGHT);
        let way_words = count(FORWARD) + count(BACKWARD);
        let mut known = Vec::new();
        if let Some(p) = &ctx.last_plan {
            numbers_of(&p.steps, &mut known);
        }
        for a in &ctx.aliases {
            numbers_of(&a.plan.steps, &mut known);
        }
        for p in &ctx.preferences {
            if let Setting::Speed {
                speed: Speed::Value { m_s },
            } = p.setting
            {
                known.push(m_s);
            }
        }
        Self {
            ctx,
            toks,
            words,
            said,
            known,
            named: None,
            said_distances,
            said_angles,
            side_words,
            way_words,
            drives: 0,
            unreadable_number,
            turns: 0,
        }
    }

    /// Whether one of `phrases` is said, its words in a row.
    fn says_any(&self, phrases: &[&[&str]]) -> bool {
        let words: Vec<&str> = self.toks.iter().filter_map(Tok::word).collect();
        phrases
            .iter()
            .any(|p| words.windows(p.len()).any(|w| w == *p))
    }

    /// Where the turn began or the session's start (`to`): grounded by its
    /// own words (a return grounds only the first), by a taught alias said
    /// whose plan goes there, or by the last plan, referred to.
    fn deictic(&self, to: &PlaceRef) -> Result<(), Ungrounded> {
        let said = match to {
            PlaceRef::SessionStart => self.says_any(START_PHRASES),
            _ => self.says_any(HERE_PHRASES) || self.says_any(RETURN_PHRASES),
        };
        let goes_there = |p: &Plan| sil_core::plan::places(&p.steps).contains(to);
        let taught = self
            .ctx
            .aliases
            .iter()
            .any(|a| goes_there(&a.plan) && self.says_phrase(&a.phrase));
        let referred = self.ctx.last_plan.as_ref().is_some_and(goes_there) && self.has(REFERRING);
        if said || taught || referred {
            return Ok(());
        }
        let (what, words) = match to {
            PlaceRef::SessionStart => ("the start", "start, home, where it began"),
            _ => ("where this turn began", "here, where you are, come back"),
        };
        Err(Ungrounded(format!(
            "goes to {what}, but no word refers to it ({words})"
        )))
    }

    fn has(&self, ws: &[&str]) -> bool {
        ws.iter().any(|w| self.words.contains(*w))
    }

    /// Whether `phrase` (a taught alias or preference key) is said: every
    /// word of it, or at least half of them for longer phrases.
    fn says_phrase(&self, phrase: &str) -> bool {
        let norm = normalize_name(phrase);
        let ws: Vec<&str> = norm.split_whitespace().collect();
        if ws.is_empty() {
            return false;
        }
        let quoted = self.toks.iter().any(|t| match t {
            Tok::Quoted(q) => normalize_name(q) == norm,
            _ => false,
        });
        let hits = ws.iter().filter(|w| self.words.contains(**w)).count();
        quoted || hits * 2 >= ws.len().max(2)
    }

    /// Whether every content word of `said` (a word the grammar gives no
    /// meaning to) is said now, and it has one.
    fn says_content(&self, said: &str) -> bool {
        let norm = normalize_name(said);
        let content: Vec<&str> = norm
            .split_whitespace()
            .filter(|w| !crate::rules::is_grammar_word(w) && w.parse::<f64>().is_err())
            .collect();
        !content.is_empty() && content.iter().all(|w| self.words.contains(*w))
    }

    /// Whether `v` is a number said, converted by `unit` (the factor of
    /// the unit word after it, `Some(1)` for a bare number, `None` for a
    /// unit of another kind), one unit alone ("a foot"), or a known number.
    fn supports(&self, v: f64, unit: &dyn Fn(Option<&str>) -> Option<f64>) -> bool {
        self.said
            .iter()
            .any(|(n, u)| unit(u.as_deref()).is_some_and(|f| close(v, n * f)))
            || !self.unreadable_number
                && self
                    .words
                    .iter()
                    .any(|w| unit(Some(w)).is_some_and(|f| close(v, f)))
            || self.known.iter().any(|n| close(v, *n))
    }

    fn distance(&self, v: f64, what: &str) -> Result<(), Ungrounded> {
        if self.supports(v, &|u| match u {
            None => Some(1.0),
            Some(w) => distance_unit(w),
        }) {
            return Ok(());
        }
        if DEFAULT_DISTANCES_M.iter().any(|d| close(v, *d))
            && !self.unreadable_number
            && self.drives > self.said_distances
            && (self.has(MOVING) || self.has(FORWARD))
        {
            return Ok(());
        }
        Err(Ungrounded(format!(
            "{what} {v} m, a distance that was not said"
        )))
    }

    fn angle(&self, v: f64, what: &str) -> Result<(), Ungrounded> {
        let said = self.said.iter().any(|(n, u)| {
            let f = match u.as_deref() {
                None => 1.0,
                Some(w) if angle_unit(w) => 1.0,
                Some(w) if is_turn_unit(w) => 360.0,
                Some(_) => return false,
            };
            close(v, n * f)
        }) || (close(v, 360.0) && self.words.iter().any(|w| is_turn_unit(w)))
            || self.known.iter().any(|n| close(v, *n));
        if said
            || self.turns > self.said_angles
                && !self.unreadable_number
                && DEFAULT_ANGLES_DEG.iter().any(|d| close(v, *d))
                && (self.has(TURNING) || self.has(LEFT) || self.has(RIGHT))
        {
            return Ok(());
        }
        Err(Ungrounded(format!(
            "{what} {v}°, an angle that was not said"
        )))
    }

    fn side(&self, side: Side, what: &str) -> Result<(), Ungrounded> {
        let (left, right) = (self.has(LEFT), self.has(RIGHT));
        // Fewer sides said than turns: some turn's side was not said.
        let ok = self.side_words < self.turns
            || match side {
                Side::Left => left || !right,
                Side::Right => right || !left,
            };
        if ok {
            return Ok(());
        }
        let name = match side {
            Side::Left => "left",
            Side::Right => "right",
        };
        Err(Ungrounded(format!(
            "{what} {name}, a side that was not said"
        )))
    }

    fn way(&self, back: bool) -> Result<(), Ungrounded> {
        let (forward, backward) = (self.has(FORWARD), self.has(BACKWARD));
        let ok = self.way_words < self.drives
            || if back {
                backward || !forward
            } else {
                forward || !backward
            };
        if ok {
            return Ok(());
        }
        let name = if back { "backward" } else { "forward" };
        Err(Ungrounded(format!(
            "drives {name}, a way that was not said"
        )))
    }

    fn speed(&self, speed: &Speed) -> Result<(), Ungrounded> {
        let taught = self
            .ctx
            .preferences
            .iter()
            .any(|p| self.says_phrase(&p.key));
        let ok = match speed {
            Speed::Normal => true,
            Speed::Max => self.has(FAST) || taught,
            Speed::Slow => self.has(SLOW) || taught,
            Speed::Value { m_s } => {
                let said = self.said.iter().any(|(n, _)| {
                    [1.0, 0.01, 1.0 / 3.6, 0.447_04]
                        .iter()
                        .any(|f| close(*m_s, n * f))
                });
                said || self.known.iter().any(|n| close(*m_s, *n)) || taught
            }
        };
        if ok {
            return Ok(());
        }
        let asked = match speed {
            Speed::Max => "the maximum speed".to_string(),
            Speed::Slow => "a slow speed".to_string(),
            Speed::Normal => "the normal speed".to_string(),
            Speed::Value { m_s } => format!("{m_s} m/s"),
        };
        Err(Ungrounded(format!(
            "sets {asked}, a speed that was not asked for"
        )))
    }

    /// The places the words name, typos allowed.
    fn named(&mut self) -> &HashSet<String> {
        if self.named.is_none() {
            let words: Vec<String> = self
                .toks
                .iter()
                .filter(|t| !matches!(t, Tok::Punct(_)))
                .map(Tok::text)
                .collect();
            let mut found = HashSet::new();
            for n in 1..=6.min(words.len()) {
                for w in words.windows(n) {
                    // A place's number alone ("go to 206"), a name said
                    // another way ("the room of professor Kim").
                    found.extend(crate::rules::places::named_another_way(
                        &w.join(" "),
                        self.ctx,
                    ));
                    // As loosely as the rules parser matches a place phrase,
                    // but only for words that could name something.
                    if !w.iter().any(|x| is_content_word(x)) {
                        continue;
                    }
                    let entries = self.ctx.places.iter().map(|p| {
                        let names: Vec<&str> = p.names().chain(p.room_type.as_deref()).collect();
                        (p.key.as_str(), names)
                    });
                    found.extend(
                        rank_names(entries, &w.join(" "), MIN_NAME_SCORE)
                            .into_iter()
                            .map(|m| m.key),
                    );
                }
            }
            for a in &self.ctx.aliases {
                if self.says_phrase(&a.phrase) {
                    found.extend(named_places(&a.plan.steps));
                }
            }
            // The user's own words of before, understood then (through a
            // question): "my hideout" names the place it meant.
            for past in &self.ctx.past_commands {
                if self.says_content(&past.said) {
                    found.extend(named_places(&past.plan.steps));
                }
            }
            self.named = Some(found);
        }
        self.named.get_or_insert_with(HashSet::new)
    }

    fn place(&mut self, key: &str) -> Result<(), Ungrounded> {
        if self.named().contains(key) {
            return Ok(());
        }
        let ctx = self.ctx;
        let in_dialogue = ctx.recent_places.iter().any(|k| k == key)
            || ctx.visited_places.iter().any(|k| k == key)
            || ctx.current_place.as_deref() == Some(key)
            || ctx
                .last_plan
                .as_ref()
                .is_some_and(|p| named_places(&p.steps).iter().any(|k| k == key));
        if in_dialogue && self.has(REFERRING) {
            return Ok(());
        }
        Err(Ungrounded(format!(
            "goes to {key}, a place that was not named or referred to"
        )))
    }

    fn object(&self, object: &str, what: &str) -> Result<(), Ungrounded> {
        let norm = normalize_name(object);
        let said = norm.split_whitespace().any(|w| {
            let one = crate::rules::objects::singular(w);
            self.words
                .iter()
                .any(|s| *s == w || crate::rules::objects::singular(s) == one)
        });
        // The person's learned name for the class, said.
        let nicknamed = self
            .ctx
            .object_aliases
            .iter()
            .filter(|a| normalize_name(&a.class) == norm)
            .any(|a| {
                normalize_name(&a.phrase)
                    .split_whitespace()
                    .all(|w| self.words.iter().any(|s| s == w))
            });
        let known = self.ctx.objects.iter().any(|o| normalize_name(o) == norm);
        if said || nicknamed || (known && self.has(REFERRING)) {
            return Ok(());
        }
        Err(Ungrounded(format!(
            "{what} {object}, an object that was not named"
        )))
    }

    /// Checks that `plan` is supported by these words (see the module
    /// docs); the error says which part is not.
    pub fn check(&mut self, plan: &Plan) -> Result<(), Ungrounded> {
        let (mut drives, mut turns) = (0, 0);
        count_motions(&plan.steps, &mut drives, &mut turns);
        (self.drives, self.turns) = (drives, turns);
        self.steps(&plan.steps)
    }

    /// Every step, nested ones included, in the order of the walk.
    fn steps(&mut self, steps: &[Step]) -> Result<(), Ungrounded> {
        for s in walk(steps, Nested::ALL).steps() {
            self.step(s)?;
        }
        Ok(())
    }

    fn step(&mut self, s: &Step) -> Result<(), Ungrounded> {
        match s {
            Step::Forward { distance_m } => {
                self.way(false)?;
                self.distance(*distance_m, "drives forward")
            }
            Step::Backward { distance_m } => {
                self.way(true)?;
                self.distance(*distance_m, "drives back")
            }
            Step::Turn { side, angle_deg } => {
                self.side(*side, "turns")?;
                self.angle(*angle_deg, "turns")
            }
            Step::Rotate { angle_deg } => {
                // Half and full turns end in the same heading either way.
                if angle_deg.abs() % 180.0 != 0.0 {
                    let side = if *angle_deg >= 0.0 {
                        Side::Left
                    } else {
                        Side::Right
                    };
                    self.side(side, "rotates")?;
                }
                self.angle(*angle_deg, "rotates")
            }
            Step::Arc {
                radius_m,
                angle_deg,
                side,
            } => {
                self.side(*side, "curves")?;
                self.distance(*radius_m, "curves with a radius of")?;
                self.angle(*angle_deg, "curves by")
            }
            Step::GoTo { x, y, .. } => self.coordinates(*x, *y),
            Step::Navigate { to } => match to {
                PlaceRef::Named { name } => self.place(name),
                PlaceRef::TurnStart | PlaceRef::SessionStart => self.deictic(to),
                PlaceRef::Unresolved { .. } => Ok(()),
            },
            Step::MoveToObject { object } => self.object(object, "drives to the"),
            Step::SetSpeed { speed } => self.speed(speed),
            Step::If { condition, .. } => self.condition(s, condition),
            Step::Repeat { times, .. } => self.count(*times),
            Step::TeachAlias { phrase, .. } => self.teaching(&format!("learns \"{phrase}\"")),
            Step::TeachPreference { key, .. } => {
                self.teaching(&format!("learns what \"{key}\" means"))
            }
            Step::Forget { phrase } => {
                if !teach::reads_as_forgetting(&self.toks) {
                    return Err(Ungrounded(format!(
                        "forgets \"{phrase}\", but the words do not ask to forget"
                    )));
                }
                Ok(())
            }
            Step::RunAlias { phrase } => self.run_alias(s, phrase),
            // A question moves nothing, but the places it asks about are
            // named or referred to like any other.
            Step::Answer { .. } => self.places_of(s),
            Step::SendImage
            | Step::DescribeSurroundings
            | Step::ReportCoordinates
            | Step::ReportOrientation
            | Step::Stop
            | Step::Clarify { .. } => Ok(()),
        }
    }

    /// A coordinate goal: both numbers said.
    fn coordinates(&self, x: f64, y: f64) -> Result<(), Ungrounded> {
        for v in [x, y] {
            if !self.said.iter().any(|(n, _)| close(v, *n)) {
                return Err(Ungrounded(format!(
                    "drives to the coordinate {v}, which was not said (a place that is not known is {{\"ref\": \"unresolved\"}})"
                )));
            }
        }
        Ok(())
    }

    /// An `if` step `s`: the number compared with said, a speed or an
    /// object it names supported, and every place under it, its branches'
    /// too, before the branches' other checks.
    fn condition(&mut self, s: &Step, condition: &Condition) -> Result<(), Ungrounded> {
        match condition {
            Condition::Compare {
                quantity, value, ..
            } => {
                let unit = |u: Option<&str>| match u {
                    None => Some(1.0),
                    Some(w) => distance_unit(w).or_else(|| time_unit(w)),
                };
                if !self.supports(*value, &unit) {
                    return Err(Ungrounded(format!(
                        "compares with {value}, a number that was not said"
                    )));
                }
                if let Quantity::TravelTime { speed, .. } | Quantity::RouteTime { speed, .. } =
                    quantity
                {
                    if !matches!(speed, Speed::Normal) {
                        self.speed(speed)?;
                    }
                }
            }
            Condition::Seen { object, .. } => self.object(object, "looks for the")?,
        }
        self.places_of(s)
    }

    /// Every place under `s` (a condition's, a question's, its branches'),
    /// each grounded by its kind.
    fn places_of(&mut self, s: &Step) -> Result<(), Ungrounded> {
        for p in sil_core::plan::places(std::slice::from_ref(s)) {
            match &p {
                PlaceRef::Named { name } => self.place(name)?,
                PlaceRef::TurnStart | PlaceRef::SessionStart => self.deictic(&p)?,
                PlaceRef::Unresolved { .. } => {}
            }
        }
        Ok(())
    }

    /// A repetition's count: once, said, known from the context, or a word
    /// of repeating ("twice").
    fn count(&self, times: u32) -> Result<(), Ungrounded> {
        let t = times as f64;
        let counted = t == 1.0
            || self.said.iter().any(|(n, _)| *n == t)
            || self.known.contains(&t)
            || REPEATING
                .iter()
                .any(|(w, n)| *n == t && self.words.contains(*w));
        if !counted {
            return Err(Ungrounded(format!(
                "repeats {times} times, a count that was not said"
            )));
        }
        Ok(())
    }

    /// A step that learns (`what` it learns, in words): the words must teach.
    fn teaching(&self, what: &str) -> Result<(), Ungrounded> {
        if !teach::reads_as_teaching(&self.toks) {
            return Err(Ungrounded(format!(
                "{what}, but the words do not teach anything"
            )));
        }
        Ok(())
    }

    /// Running a taught command `s`: its phrase taught and said, or the
    /// last plan referred to ("do that again").
    fn run_alias(&self, s: &Step, phrase: &str) -> Result<(), Ungrounded> {
        let taught = self
            .ctx
            .aliases
            .iter()
            .any(|a| normalize_name(&a.phrase) == normalize_name(phrase));
        let referred = self
            .ctx
            .last_plan
            .as_ref()
            .is_some_and(|p| p.steps.contains(s))
            && self.has(REFERRING);
        if (taught && self.says_phrase(phrase)) || referred {
            return Ok(());
        }
        Err(Ungrounded(format!(
            "runs \"{phrase}\", a taught command that was not said"
        )))
    }
}

/// Checks that `plan` is supported by `utterance` and `ctx` (see the
/// module docs); the error says which part is not.
pub fn check(plan: &Plan, utterance: &str, ctx: &Context) -> Result<(), Ungrounded> {
    Evidence::new(utterance, ctx).check(plan)
}

#[cfg(test)]
mod tests;
