//! One clause of a sequence: aliases, repetition, speed words, questions
//! and the skills (stop, image, describe, report, arc, turn, go to
//! coordinates, navigate, move to an object, drive straight).

use super::alts::Alts;
use super::cleanup::strip_politeness;
use super::lexer::{distance_unit, words, Tok};
use super::motion::{self, take_speed};
use super::objects::{learned_class, object_class, object_phrase};
use super::places::{self, resolve};
use super::questions;
use super::words::{find, has, has_any, starts_with, trim_leading};
use super::Parse;
use sil_core::names::normalize_name;
use sil_core::plan::{named_places, PlaceRef, Slot, Speed, Step};

// The vocabulary, from `lexicon/clause.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/clause.rs"));

/// A clarification of what to do, quoting the words.
pub(crate) fn clarify(slot: Slot, toks: &[Tok]) -> Vec<Step> {
    clarify_text(slot, &words(toks))
}

/// A clarification naming the words that could not be read.
pub(crate) fn clarify_words(slot: Slot, said: &[String]) -> Vec<Step> {
    clarify_text(slot, &said.join(" "))
}

fn clarify_text(slot: Slot, text: &str) -> Vec<Step> {
    let about: String = sil_core::plan::clip_text(text);
    vec![Step::Clarify {
        slot,
        about: if about.trim().is_empty() {
            "the command".into()
        } else {
            about
        },
    }]
}

/// "N times", "twice", "three times over" at the end of a clause.
fn repeat_suffix(toks: &[Tok]) -> Option<(u32, &[Tok])> {
    let n = toks.len();
    let last = toks.last()?;
    let (times, cut) = match last.word() {
        Some("twice") => (2.0, 1),
        Some("thrice") => (3.0, 1),
        Some("times") => (toks.get(n.checked_sub(2)?)?.num()?, 2),
        _ => return None,
    };
    if !(1.0..=100.0).contains(&times) || times.fract() != 0.0 {
        return None;
    }
    Some((times as u32, &toks[..n - cut]))
}

/// "do that again", "repeat", "same again", "once more".
fn is_again(toks: &[Tok]) -> bool {
    let w: Vec<&str> = toks.iter().filter_map(Tok::word).collect();
    let pointing = w.iter().all(|w| {
        matches!(
            *w,
            "do" | "that"
                | "it"
                | "this"
                | "again"
                | "repeat"
                | "the"
                | "same"
                | "thing"
                | "once"
                | "more"
                | "last"
                | "task"
                | "command"
                | "one"
                | "what"
                | "you"
                | "just"
                | "did"
        )
    });
    pointing
        && (w.contains(&"again")
            || w.contains(&"repeat")
            || (w.contains(&"once") && w.contains(&"more")))
}

/// A taught alias the clause says (exactly, or nearly, or after words that
/// only say "do it"), as alternatives.
fn alias(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    let whole = normalize_name(&words(toks));
    let bare = normalize_name(&words(trim_leading(toks, ALIAS_LEADS)));
    let mut best: Option<(f64, &str)> = None;
    for a in &p.ctx.aliases {
        let phrase = normalize_name(&a.phrase);
        let s = strsim::normalized_levenshtein(&whole, &phrase)
            .max(strsim::normalized_levenshtein(&bare, &phrase));
        if best.is_none_or(|(b, _)| s > b) {
            best = Some((s, a.phrase.as_str()));
        }
    }
    let (score, phrase) = best.filter(|(s, _)| *s >= 0.85)?;
    let run = vec![Step::RunAlias {
        phrase: phrase.to_string(),
    }];
    if score >= 1.0 {
        return Some(Alts::one(run));
    }
    let other = actions(toks, p, None).unwrap_or_default();
    Some(Alts::weighted([(run, score)]).mix(other, 1.0 - score))
}

/// The readings of one clause. Never empty for a clause with words: what
/// cannot be read becomes a clarification of intent.
pub(crate) fn clause(raw: &[Tok], p: &mut Parse<'_>) -> Alts {
    if let Some((times, inner)) = repeat_suffix(super::words::trim_trailing(raw, &["please"])) {
        let inner = if inner.iter().all(|t| {
            t.word()
                .is_some_and(|w| matches!(w, "do" | "it" | "that" | "this"))
        }) {
            match &p.ctx.last_plan {
                Some(plan) => Alts::one(plan.steps.clone()),
                None => Alts::one(clarify(Slot::Intent, raw)),
            }
        } else {
            clause(inner, p)
        };
        return inner.map(|steps| {
            if steps.iter().any(|s| matches!(s, Step::Clarify { .. })) {
                steps
            } else {
                vec![Step::Repeat { times, steps }]
            }
        });
    }
    // A taught phrase is matched as said ("patrol now" keeps its "now").
    if let Some(a) = alias(super::words::trim_trailing(raw, &["please"]), p) {
        return a;
    }
    let mut toks = raw.to_vec();
    // Asked with a question mark, before politeness (and the mark) goes:
    // "can you see the lab from here?" — unless the clause opens with a
    // motion ("… and come back to where you are?" is a request).
    // "can you see the lab from the corridor" asks, question mark or not.
    let seeing = (starts_with(raw, &["see"])
        || [
            ["can", "you", "see"],
            ["could", "you", "see"],
            ["do", "you", "see"],
        ]
        .iter()
        .any(|w| starts_with(raw, w))
        || has(raw, &["able", "to", "see"]))
        && has_any(raw, &["from"]);
    let asked = seeing
        || matches!(raw.last(), Some(Tok::Punct('?')))
            && !raw
                .iter()
                .find_map(Tok::word)
                .is_some_and(|w| MOTION_STARTS.contains(&w));
    strip_politeness(&mut toks);
    if toks.iter().all(|t| matches!(t, Tok::Punct(_))) {
        return Alts::default();
    }
    if let Some(a) = alias(&toks, p) {
        return a;
    }
    if is_again(&toks) {
        return match &p.ctx.last_plan {
            Some(plan) => Alts::weighted([
                (plan.steps.clone(), 0.85),
                (clarify(Slot::Intent, &toks), 0.15),
            ]),
            None => Alts::one(clarify(Slot::Intent, &toks)),
        };
    }
    // "would you be so kind as to take a photo of what's in front of you?":
    // a request for a skill, question mark or not.
    let skill = toks
        .first()
        .and_then(Tok::word)
        .is_some_and(|w| MOTION_STARTS.contains(&w) || SKILL_STARTS.contains(&w));
    let question = (asked && !skill) || questions::is_question(&toks);
    let speed = take_speed(&mut toks, &p.taught_speeds);
    if question {
        if let Some(a) = questions::question(&toks, p.ctx, &p.refs, speed) {
            remember(p, &a);
            return a;
        }
    }
    if toks.iter().all(|t| matches!(t, Tok::Punct(_))) {
        return match speed {
            Some(s) => Alts::one(vec![Step::SetSpeed { speed: s }]),
            None => Alts::default(),
        };
    }
    if let Some(a) = motion::speed_only(&toks, speed) {
        return a;
    }
    let alts = actions(&toks, p, speed).unwrap_or_else(|| Alts::one(clarify(Slot::Intent, &toks)));
    remember(p, &alts);
    match speed {
        Some(speed) => alts.map(|mut steps| {
            if steps.iter().any(moves) {
                steps.insert(0, Step::SetSpeed { speed });
            }
            steps
        }),
        None => alts,
    }
}

/// The best reading's places become what later clauses' "there" means;
/// a reading that moves makes a later "come back" mean this turn's start.
fn remember(p: &mut Parse<'_>, alts: &Alts) {
    let best = alts.best().unwrap_or(&[]);
    for name in named_places(best) {
        p.refs.mention(&name);
    }
    if best.iter().any(moves) {
        p.refs.moved = true;
    }
}

/// Whether a step drives the robot.
fn moves(s: &Step) -> bool {
    matches!(
        s,
        Step::Forward { .. }
            | Step::Backward { .. }
            | Step::Turn { .. }
            | Step::Rotate { .. }
            | Step::Navigate { .. }
            | Step::GoTo { .. }
            | Step::MoveToObject { .. }
            | Step::Arc { .. }
            | Step::Repeat { .. }
            | Step::RunAlias { .. }
    )
}

/// The skills a clause may name, in the order they are tried.
fn actions(toks: &[Tok], p: &Parse<'_>, speed: Option<Speed>) -> Option<Alts> {
    halt(toks)
        .or_else(|| carrying(toks))
        .or_else(|| camera(toks))
        .or_else(|| reports(toks, p, speed))
        .or_else(|| motions(toks, p))
        .or_else(|| going(toks, p))
}

/// A stop: "stop", "emergency stop", "stand still", or a wait for as long
/// as the clause says.
fn halt(toks: &[Tok]) -> Option<Alts> {
    let first = toks.first().and_then(Tok::word).unwrap_or("");
    // "wait here until I come back", "stay put while I check": a stop for
    // as long as the clause says.
    let waiting = matches!(first, "wait" | "stay" | "remain" | "pause" | "hold")
        && has_any(toks, &["until", "till", "while"]);
    if matches!(first, "stop" | "halt" | "freeze" | "brake")
        || has(toks, &["emergency", "stop"])
        || has(toks, &["stand", "still"])
        || waiting
    {
        return Some(Alts::one(vec![Step::Stop]));
    }
    None
}

/// Carrying something, which the robot cannot: a question of intent.
fn carrying(toks: &[Tok]) -> Option<Alts> {
    let first = toks.first().and_then(Tok::word).unwrap_or("");
    // "bring me a coffee", "carry this box to the bay": the robot carries
    // nothing ("bring me to the lab" is going).
    if TRANSPORT_VERBS.contains(&first) {
        let object = toks[1..]
            .iter()
            .filter_map(Tok::word)
            .find(|w| !matches!(*w, "me" | "us"))
            .is_some_and(|w| {
                !matches!(
                    w,
                    "to" | "into" | "back" | "over" | "along" | "with" | "yourself" | "here"
                )
            });
        if object {
            return Some(Alts::one(clarify(Slot::Intent, toks)));
        }
    }
    None
}

/// The camera: "show me what you see", pictures (and how many).
fn camera(toks: &[Tok]) -> Option<Alts> {
    let first = toks.first().and_then(Tok::word).unwrap_or("");
    let image = |w: &str| {
        IMAGE_NOUNS.contains(&w) || IMAGE_NOUNS.iter().any(|n| w.strip_suffix('s') == Some(n))
    };
    // "grab a shot of the room": a shot taken is a picture.
    let shot = |(j, t): (usize, &Tok)| {
        t.is("shot")
            && toks[..j]
                .iter()
                .any(|v| v.word().is_some_and(|v| SHOOTING_VERBS.contains(&v)))
    };
    // "show me what you see", "show me the view": the camera's image.
    let show = first == "show"
        && toks.get(1).is_some_and(|t| t.is("me"))
        && has_any(toks, &["see", "view", "camera", "front"]);
    if show {
        return Some(Alts::one(vec![Step::SendImage]));
    }
    if let Some(at) = toks
        .iter()
        .enumerate()
        .position(|(j, t)| t.word().is_some_and(image) || shot((j, t)))
    {
        // "take two pictures": that many.
        let count = at
            .checked_sub(1)
            .and_then(|i| toks[i].num())
            .filter(|n| n.fract() == 0.0 && (2.0..=20.0).contains(n));
        let one = vec![Step::SendImage];
        return Some(Alts::one(match count {
            Some(n) => vec![Step::Repeat {
                times: n as u32,
                steps: one,
            }],
            None => one,
        }));
    }
    None
}

/// Describing the surroundings, reporting the pose, or a question asked
/// as a report ("tell me how far …").
fn reports(toks: &[Tok], p: &Parse<'_>, speed: Option<Speed>) -> Option<Alts> {
    let first = toks.first().and_then(Tok::word).unwrap_or("");
    if matches!(first, "describe")
        || has(toks, &["look", "around"])
        || has_any(toks, &["surroundings", "surrounding"])
    {
        return Some(Alts::one(vec![Step::DescribeSurroundings]));
    }
    let reporting = has_any(
        toks,
        &["report", "tell", "give", "say", "send", "share", "state"],
    );
    if reporting
        && has_any(
            toks,
            &["coordinates", "coordinate", "position", "location", "pose"],
        )
    {
        return Some(Alts::one(vec![Step::ReportCoordinates]));
    }
    if reporting
        && has_any(
            toks,
            &["orientation", "heading", "direction", "yaw", "bearing"],
        )
    {
        return Some(Alts::one(vec![Step::ReportOrientation]));
    }
    if reporting {
        if let Some(a) = questions::question(toks, p.ctx, &p.refs, speed) {
            return Some(a);
        }
    }
    None
}

/// A motion by amounts: an arc, a turn, coordinates, a straight drive.
fn motions(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    if let Some(a) = motion::arc(toks) {
        return Some(a);
    }
    if let Some(a) = motion::turn(toks, p.ctx.ask_missing_angle) {
        return Some(a);
    }
    if let Some(a) = coordinates(toks) {
        return Some(a);
    }
    let straight = motion::distance_of(toks).is_some()
        || has_any(
            toks,
            &[
                "forward",
                "forwards",
                "ahead",
                "backward",
                "backwards",
                "reverse",
            ],
        )
        || starts_with(toks, &["back", "up"])
        || starts_with(toks, &["straight"])
        || motion::is_vague(toks)
        || has_any(toks, &["further", "farther", "closer"])
        || has(toks, &["some", "distance"]);
    if straight && !has_any(toks, &["to", "into", "towards", "toward"]) {
        if let Some(a) = motion::linear(toks) {
            return Some(a);
        }
    }
    None
}

/// Going somewhere: charging, back to the turn's start, a place, an
/// object, or waiting where the robot is.
fn going(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    let first = toks.first().and_then(Tok::word).unwrap_or("");
    if let Some(a) = charging(toks, p) {
        return Some(a);
    }
    // "cafe then cloakroom then back": back to where this turn began.
    let only_back = toks.iter().all(|t| {
        t.word()
            .is_some_and(|w| matches!(w, "back" | "again" | "here"))
    });
    if p.refs.moved && only_back && has_any(toks, &["back"]) {
        return Some(Alts::one(vec![Step::Navigate {
            to: PlaceRef::TurnStart,
        }]));
    }
    if let Some(a) = navigation(toks, p) {
        return Some(a);
    }
    if let Some(a) = motion::linear(toks) {
        return Some(a);
    }
    if matches!(first, "approach" | "find") {
        let said = object_phrase(&toks[1..]);
        return Some(match object_class(&said, p.ctx) {
            Some(object) => Alts::one(vec![Step::MoveToObject { object }]),
            None => Alts::one(clarify(Slot::Object, toks)),
        });
    }
    if matches!(first, "wait" | "stay" | "pause" | "hold") {
        return Some(Alts::one(vec![Step::Stop]));
    }
    // A bare place name: "the kitchen".
    let said = places::phrase(toks);
    if !said.is_empty() && places::is_exact_place(&words(said), p.ctx) {
        return navigate_to(said, p);
    }
    // A room's number alone, as a room is numbered: "2.14 then 2.16", "214".
    if let [Tok::Num(v)] = said {
        let numbered = v.fract() != 0.0 || *v >= 100.0;
        if let Some(name) = numbered
            .then(|| places::named_another_way(&words(said), p.ctx))
            .flatten()
        {
            return Some(Alts::one(vec![Step::Navigate {
                to: PlaceRef::Named { name },
            }]));
        }
    }
    // A bare learned name of an object, as of a place: "the bean machine".
    if let Some(object) = learned_class(&object_phrase(toks), p.ctx) {
        return Some(Alts::one(vec![Step::MoveToObject { object }]));
    }
    None
}

/// Whether a place is where the robot charges (by its key, type or names).
pub(crate) fn is_charging_place(p: &crate::PlaceInfo) -> bool {
    p.names()
        .chain(p.room_type.as_deref())
        .any(|n| n.to_lowercase().contains("charg"))
}

/// "go and charge", "recharge your battery": to the world's charging
/// place (each, when there are several), or to where the session started
/// when the world has none.
fn charging(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    let charge = toks
        .iter()
        .any(|t| t.word().is_some_and(|w| CHARGE_VERBS.contains(&w)));
    let only = toks
        .iter()
        .all(|t| matches!(t, Tok::Punct(_)) || t.word().is_some_and(|w| CHARGE_WORDS.contains(&w)));
    if !charge || !only {
        return None;
    }
    let places: Vec<(Vec<Step>, f64)> = p
        .ctx
        .places
        .iter()
        .filter(|pl| is_charging_place(pl))
        .map(|pl| {
            let to = PlaceRef::Named {
                name: pl.key.clone(),
            };
            (vec![Step::Navigate { to }], 1.0)
        })
        .collect();
    if places.is_empty() {
        return Some(Alts::one(vec![Step::Navigate {
            to: PlaceRef::SessionStart,
        }]));
    }
    Some(Alts::weighted(places))
}

/// "go to x 3 y 4", "go to coordinates (3, -1.5)", "move to position 2, 5".
fn coordinates(toks: &[Tok]) -> Option<Alts> {
    if !has_any(toks, NAV_VERBS) && !has_any(toks, &["coordinates", "position", "point"]) {
        return None;
    }
    let nums: Vec<(usize, f64)> = toks
        .iter()
        .enumerate()
        .filter_map(|(i, t)| t.num().map(|v| (i, v)))
        .collect();
    if nums.len() < 2 || nums.len() > 3 {
        return None;
    }
    let unitless = nums.iter().all(|(i, _)| {
        toks.get(i + 1)
            .and_then(Tok::word)
            .is_none_or(|w| distance_unit(w) == Some(1.0) || !super::lexer::is_unit_word(w))
    });
    let marked = has_any(
        toks,
        &["coordinates", "coordinate", "position", "point", "x", "y"],
    );
    if !unitless || !(marked || has_any(toks, &["to"])) {
        return None;
    }
    let (x, y) = match (find(toks, &["x"]), find(toks, &["y"])) {
        (Some(ix), Some(iy)) => {
            let after = |i: usize| toks[i..].iter().find_map(Tok::num);
            (after(ix)?, after(iy)?)
        }
        _ => (nums[0].1, nums[1].1),
    };
    let z = nums.get(2).map(|n| n.1).unwrap_or(0.0);
    Some(Alts::one(vec![Step::GoTo { x, y, z }]))
}

/// "(2, 3, 0)", "the coordinates 2, 3": one end of "between … and …" given
/// as two or three bare numbers (x, y[, z]).
fn point_of(toks: &[Tok]) -> Option<Alts> {
    let nums: Vec<f64> = toks.iter().filter_map(Tok::num).collect();
    let words_ok = toks.iter().filter_map(Tok::word).all(|w| {
        matches!(
            w,
            "the" | "coordinates" | "coordinate" | "point" | "position" | "x" | "y" | "z"
        )
    });
    if !(2..=3).contains(&nums.len()) || !words_ok {
        return None;
    }
    Some(Alts::one(vec![Step::GoTo {
        x: nums[0],
        y: nums[1],
        z: nums.get(2).copied().unwrap_or(0.0),
    }]))
}

/// The destination phrase after a navigation verb.
fn destination(toks: &[Tok]) -> Option<&[Tok]> {
    let v = toks
        .iter()
        .position(|t| t.word().is_some_and(|w| NAV_VERBS.contains(&w)));
    let rest = match v {
        Some(i) => &toks[i + 1..],
        // Another verb of going ("journey to the lab", "advance to …"): what
        // follows its "to".
        None => match toks.iter().position(|t| {
            t.word()
                .is_some_and(|w| matches!(w, "to" | "into" | "towards" | "toward"))
        }) {
            Some(i) if i <= 3 => &toks[i..],
            Some(_) => toks,
            None => return None,
        },
    };
    // Keep "back here", "back there", "where you were" whole.
    if places::is_deictic(rest)
        || matches!(rest.first().and_then(Tok::word), Some("back")) && rest.len() <= 2
    {
        return Some(rest);
    }
    Some(trim_leading(rest, NAV_FILLERS))
}

fn navigation(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    let verb_at = toks
        .iter()
        .position(|t| t.word().is_some_and(|w| NAV_VERBS.contains(&w)));
    if verb_at.is_none() && !has_any(toks, &["to", "into", "towards", "toward"]) {
        return None;
    }
    let verb = verb_at.and_then(|i| toks[i].word()).unwrap_or("");
    // "and back" at the end: return to where the turn began.
    let mut body: Vec<Tok> = toks.to_vec();
    let round_trip = super::words::remove(&mut body, &["and", "come", "back"])
        || super::words::remove(&mut body, &["and", "back", "again"])
        || super::words::remove(&mut body, &["and", "back"])
        || super::words::remove(&mut body, &["and", "return"]);
    let back = |alts: Alts| {
        if round_trip {
            alts.then(Alts::one(vec![Step::Navigate {
                to: PlaceRef::TurnStart,
            }]))
        } else {
            alts
        }
    };
    // "between A and B": both, in order; "the room between A and B" is a
    // place described by two others, asked about.
    if let Some(i) = find(&body, &["between"]) {
        let described = body[..i]
            .last()
            .and_then(Tok::word)
            .is_some_and(|w| !NAV_VERBS.contains(&w) && !NAV_FILLERS.contains(&w) && w != "forth");
        if described {
            return Some(Alts::one(clarify(Slot::Destination, toks)));
        }
        let rest = &body[i + 1..];
        let and = rest.iter().position(|t| t.is("and"))?;
        let end = |span: &[Tok]| point_of(span).or_else(|| navigate_to(span, p));
        let a = end(&rest[..and])?;
        let b = end(&rest[and + 1..])?;
        return Some(back(a.then(b)));
    }
    // "go to the lab, or maybe the workshop": the alternative after a comma.
    let body: Vec<Tok> = body
        .into_iter()
        .filter(|t| !matches!(t, Tok::Punct(',')))
        .collect();
    let dest = destination(&body).unwrap_or(&[]);
    if dest.is_empty() || dest.iter().all(|t| t.is("back")) {
        return match verb {
            // "go there and come back": back to where this turn began; after
            // a trip, "go back" / "head back" with no amount is the way back
            // too.
            "return" | "come" | "go" | "head"
                if p.refs.moved
                    && (matches!(verb, "return" | "come")
                        || (has_any(toks, &["back"])
                            && toks.iter().all(|t| t.num().is_none()))) =>
            {
                Some(Alts::one(vec![Step::Navigate {
                    to: PlaceRef::TurnStart,
                }]))
            }
            "return" | "come" => Some(back(Alts::weighted([
                (
                    vec![Step::Navigate {
                        to: PlaceRef::TurnStart,
                    }],
                    0.7,
                ),
                (
                    vec![Step::Navigate {
                        to: PlaceRef::SessionStart,
                    }],
                    0.3,
                ),
            ]))),
            "go" | "move" | "drive" | "head" if has_any(toks, &["back"]) => {
                // "go back": drive backwards, or go back where it came from.
                let mut options = vec![(vec![Step::Backward { distance_m: 1.0 }], 0.4)];
                if let Some(prev) = p
                    .ctx
                    .recent_places
                    .iter()
                    .find(|k| p.ctx.current_place.as_deref() != Some(k.as_str()))
                {
                    options.push((
                        vec![Step::Navigate {
                            to: PlaceRef::Named { name: prev.clone() },
                        }],
                        0.4,
                    ));
                }
                options.push((
                    vec![Step::Navigate {
                        to: PlaceRef::TurnStart,
                    }],
                    0.2,
                ));
                Some(Alts::weighted(options))
            }
            _ if verb_at.is_some()
                && !matches!(
                    verb,
                    "move" | "drive" | "roll" | "make" | "take" | "run" | "get"
                ) =>
            {
                Some(Alts::one(clarify(Slot::Destination, toks)))
            }
            _ => None,
        };
    }
    navigate_to(dest, p).map(back)
}

/// Navigation to a phrase: an object the robot knows of, or a place; "A or
/// (maybe) B" is either, equally.
fn navigate_to(dest: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    if let Some(i) = dest.iter().position(|t| t.is("or")) {
        let b =
            super::words::trim_leading(&dest[i + 1..], &["maybe", "perhaps", "possibly", "else"]);
        let a = navigate_to(&dest[..i], p)?;
        return match navigate_to(b, p) {
            Some(b) => Some(Alts(
                a.normalized()
                    .0
                    .into_iter()
                    .chain(b.normalized().0)
                    .collect(),
            )),
            None => Some(a),
        };
    }
    let said = words(places::phrase(dest));
    if said.is_empty() {
        return None;
    }
    // "the computer labs": a plural of a place's name names the place.
    if !places::is_exact_place(&said, p.ctx) {
        if let Some((Tok::Word(last), head)) = dest.split_last() {
            if let Some(one) = last.strip_suffix('s').filter(|w| w.len() > 2) {
                let singular: Vec<Tok> = head
                    .iter()
                    .cloned()
                    .chain([Tok::Word(one.to_string())])
                    .collect();
                if places::is_exact_place(&words(places::phrase(&singular)), p.ctx) {
                    return navigate_to(&singular, p);
                }
            }
        }
    }
    if !places::is_exact_place(&said, p.ctx) && !places::is_deictic(dest) {
        if let Some(object) = object_class(&object_phrase(dest), p.ctx) {
            return Some(Alts::one(vec![Step::MoveToObject { object }]));
        }
    }
    let options = resolve(dest, p.ctx, &p.refs);
    if options.is_empty() {
        return None;
    }
    Some(Alts::weighted(
        options
            .into_iter()
            .map(|(to, w)| (vec![Step::Navigate { to }], w)),
    ))
}
