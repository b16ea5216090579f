//! Motion clauses: straight drives, turns, rotations, arcs and speed words.

use super::alts::Alts;
use super::lexer::{angle_unit, distance_unit, Tok};
use super::words::{find, has, has_any, remove, starts_with};
use sil_core::plan::{Side, Speed, Step};

// The vocabulary, from `lexicon/motion.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/motion.rs"));

/// The side named in `toks`, if any.
pub(crate) fn side_of(toks: &[Tok]) -> Option<Side> {
    let left = has_any(toks, &["left", "counterclockwise", "anticlockwise", "ccw"])
        || has(toks, &["counter", "clockwise"])
        || has(toks, &["anti", "clockwise"]);
    let right = !left && has_any(toks, &["right", "clockwise", "cw"]);
    match (left, right) {
        (true, _) => Some(Side::Left),
        (_, true) => Some(Side::Right),
        _ => None,
    }
}

/// The first distance (a number followed by a distance unit), in metres.
pub(crate) fn distance_of(toks: &[Tok]) -> Option<f64> {
    toks.windows(2)
        .find_map(|w| {
            let v = w[0].num()?;
            let unit = distance_unit(w[1].word()?)?;
            Some(v * unit)
        })
        .or_else(|| {
            // "a meter", "a foot"
            toks.windows(2).find_map(|w| {
                matches!(w[0].word(), Some("a" | "an" | "one"))
                    .then(|| distance_unit(w[1].word()?))
                    .flatten()
            })
        })
}

/// The first angle: a number with a degree unit, "a quarter turn",
/// "half a turn", "a full turn/circle".
pub(crate) fn angle_of(toks: &[Tok]) -> Option<f64> {
    let degrees = toks.windows(2).find_map(|w| {
        let v = w[0].num()?;
        angle_unit(w[1].word()?).then_some(v)
    });
    degrees
        .or_else(|| {
            let turn_word =
                |t: &Tok| matches!(t.word(), Some("turn" | "turns" | "rotation" | "circle"));
            toks.windows(2).find_map(|w| {
                let v = w[0].num()?;
                turn_word(&w[1]).then_some(v * 360.0)
            })
        })
        .or_else(|| {
            (has(toks, &["full", "turn"])
                || has(toks, &["full", "circle"])
                || has(toks, &["full", "rotation"]))
            .then_some(360.0)
        })
}

/// A bare number with no unit, if the clause has exactly one.
fn bare_number(toks: &[Tok]) -> Option<f64> {
    let nums: Vec<(usize, f64)> = toks
        .iter()
        .enumerate()
        .filter_map(|(i, t)| t.num().map(|v| (i, v)))
        .collect();
    match nums.as_slice() {
        [(i, v)]
            if toks
                .get(i + 1)
                .and_then(Tok::word)
                .is_none_or(|w| !super::lexer::is_unit_word(w)) =>
        {
            Some(*v)
        }
        _ => None,
    }
}

pub(crate) fn is_vague(toks: &[Tok]) -> bool {
    VAGUE.iter().any(|v| has(toks, v))
}

fn make_linear(back: bool, d: f64) -> Vec<Step> {
    if back {
        vec![Step::Backward { distance_m: d }]
    } else {
        vec![Step::Forward { distance_m: d }]
    }
}

/// A straight drive ("move forward 2 m", "back up half a meter", "go 3 m").
pub(crate) fn linear(toks: &[Tok]) -> Option<Alts> {
    let verb = has_any(
        toks,
        &[
            "move", "go", "drive", "head", "roll", "walk", "travel", "advance", "proceed", "step",
            "come", "get",
        ],
    ) || starts_with(toks, &["back", "up"])
        || starts_with(toks, &["reverse"])
        || starts_with(toks, &["forward"])
        || starts_with(toks, &["straight"])
        // "back three feet", "ahead 2 m": a direction and a distance, no verb.
        || (toks.first().and_then(Tok::word).is_some_and(|w| {
            matches!(w, "back" | "backward" | "backwards" | "ahead" | "forwards")
        }) && distance_of(toks).is_some())
        // Another verb, then a direction and a distance ("nudge back 30 cm",
        // "glide forward two meters"): a straight drive, whatever the verb.
        || (toks.first().and_then(Tok::word).is_some_and(|w| {
            !matches!(w, "not" | "never" | "no" | "dont" | "do")
        }) && toks.get(1).and_then(Tok::word).is_some_and(|w| {
            FORWARD.contains(&w) || BACKWARD.contains(&w)
        }) && distance_of(toks).is_some());
    if !verb {
        return None;
    }
    let forward = has_any(toks, FORWARD) || has_any(toks, &["further", "farther", "closer"]);
    let backward = has_any(toks, BACKWARD) && !has(toks, &["come", "back"]);
    if !forward && !backward && distance_of(toks).is_none() {
        // "move a bit", "move some distance": which way and how far are both open.
        if !is_vague(toks) && !has(toks, &["some", "distance"]) {
            return None;
        }
        return Some(Alts::weighted([
            (make_linear(false, 0.3), 0.3),
            (make_linear(false, 0.5), 0.3),
            (make_linear(false, 1.0), 0.2),
            (make_linear(true, 0.3), 0.2),
        ]));
    }
    let distance = distance_of(toks).or_else(|| {
        // "move forward 2" — a bare number after a direction reads as metres.
        (forward || backward).then(|| bare_number(toks)).flatten()
    });
    let make = make_linear;
    match (forward, backward, distance) {
        (true, _, Some(d)) => Some(Alts::one(make(false, d))),
        (false, true, Some(d)) => Some(Alts::one(make(true, d))),
        (false, false, Some(d)) => Some(Alts::weighted([
            (make(false, d), 0.8),
            (make(true, d), 0.2),
        ])),
        (f, b, None) if f || b => {
            let back = !f;
            let options = if is_vague(toks) {
                vec![
                    (make(back, 0.3), 0.35),
                    (make(back, 0.5), 0.35),
                    (make(back, 1.0), 0.3),
                ]
            } else {
                vec![
                    (make(back, 1.0), 0.6),
                    (make(back, 0.5), 0.2),
                    (make(back, 2.0), 0.2),
                ]
            };
            Some(Alts::weighted(options))
        }
        _ => None,
    }
}

/// Degrees of a turn that names a side but no angle ("turn left"), unless
/// the context asks for the angle instead.
pub(crate) const DEFAULT_TURN_DEG: f64 = 90.0;

/// A turn or rotation ("turn left 45 degrees", "rotate 90° clockwise",
/// "turn around", "spin twice"); with `ask_angle`, a side without an angle
/// is a question instead of [`DEFAULT_TURN_DEG`].
pub(crate) fn turn(toks: &[Tok], ask_angle: bool) -> Option<Alts> {
    // "turn left or right": both sides named in one clause are either.
    let lefts = ["left", "counterclockwise", "anticlockwise", "ccw"];
    let rights = ["right", "clockwise", "cw"];
    if has_any(toks, &lefts) && has_any(toks, &rights) {
        let without = |ws: &[&str]| -> Vec<Tok> {
            toks.iter()
                .filter(|t| !t.word().is_some_and(|w| ws.contains(&w)))
                .cloned()
                .collect()
        };
        let a = turn(&without(&rights), ask_angle)?;
        let b = turn(&without(&lefts), ask_angle)?;
        return Some(Alts(
            a.normalized()
                .0
                .into_iter()
                .chain(b.normalized().0)
                .collect(),
        ));
    }
    let side = side_of(toks);
    // "move forty five degrees to your right": an angle and a side make a
    // turn whatever the verb; so does a terse "left 45" or "right".
    let degrees = toks
        .windows(2)
        .any(|w| w[0].num().is_some() && w[1].word().is_some_and(angle_unit));
    let terse = toks.first().is_some_and(|t| t.is("left") || t.is("right"))
        && toks[1..]
            .iter()
            .all(|t| t.num().is_some() || t.word().is_some_and(angle_unit));
    // "do a three sixty", "make a one eighty": half and full turns.
    if let [Tok::Word(v), Tok::Word(a), Tok::Num(n), rest @ ..] = toks {
        let whole_turn = (*n - 180.0).abs() < 1e-9 || (*n - 360.0).abs() < 1e-9;
        let tail_ok = rest.iter().all(|t| {
            t.word()
                .is_some_and(|w| angle_unit(w) || matches!(w, "turn" | "spin"))
        });
        if matches!(v.as_str(), "do" | "make" | "pull" | "perform")
            && matches!(a.as_str(), "a" | "an")
            && whole_turn
            && tail_ok
        {
            return Some(Alts::one(vec![Step::Rotate { angle_deg: *n }]));
        }
    }
    let verb = has_any(toks, &["turn", "rotate", "spin", "pivot", "face", "u-turn"])
        || (degrees && side.is_some())
        || terse;
    if !verb || has_any(toks, &["arc", "circle"]) && !has(toks, &["full", "circle"]) {
        return None;
    }
    if has(toks, &["turn", "around"]) || has_any(toks, &["u-turn"]) || has(toks, &["about", "face"])
    {
        return Some(Alts::one(vec![Step::Rotate { angle_deg: 180.0 }]));
    }
    let angle = angle_of(toks).or_else(|| bare_number(toks));
    let spin = has_any(toks, &["spin"]);
    let rotate = has_any(toks, &["rotate", "spin"]);
    let signed = |side: Side, a: f64| match side {
        Side::Left => a,
        Side::Right => -a,
    };
    let step = |side: Side, a: f64| {
        if rotate {
            Step::Rotate {
                angle_deg: signed(side, a),
            }
        } else {
            Step::Turn { side, angle_deg: a }
        }
    };
    Some(match (side, angle) {
        (Some(s), Some(a)) if a < 0.0 => Alts::one(vec![step(s, -a)]).map(|mut v| {
            // "turn left -30°": the sign flips the side.
            if let Some(Step::Turn { side, .. }) = v.first_mut() {
                *side = match side {
                    Side::Left => Side::Right,
                    Side::Right => Side::Left,
                };
            }
            v
        }),
        (Some(s), Some(a)) => Alts::one(vec![step(s, a)]),
        (Some(s), None) if spin => Alts::one(vec![step(s, 360.0)]),
        // "turn left a bit": a small angle, how small is open.
        (Some(s), None) if is_vague(toks) => Alts::weighted([
            (vec![step(s, 15.0)], 0.35),
            (vec![step(s, 30.0)], 0.35),
            (vec![step(s, 45.0)], 0.3),
        ]),
        (None, None) if is_vague(toks) => Alts::weighted([
            (vec![step(Side::Left, 15.0)], 0.2),
            (vec![step(Side::Left, 30.0)], 0.2),
            (vec![step(Side::Right, 15.0)], 0.2),
            (vec![step(Side::Right, 30.0)], 0.2),
            (vec![step(Side::Left, 45.0)], 0.1),
            (vec![step(Side::Right, 45.0)], 0.1),
        ]),
        (Some(_), None) if ask_angle => Alts::one(clarify_parameters(toks)),
        (Some(s), None) => Alts::one(vec![step(s, DEFAULT_TURN_DEG)]),
        // Half a turn, or a full one, ends in the same heading either way.
        (None, Some(a)) if (a.abs() - 180.0).abs() < 1e-9 || (a.abs() - 360.0).abs() < 1e-9 => {
            Alts::one(vec![Step::Rotate { angle_deg: a }])
        }
        // A signed angle says its side ("rotate minus forty five degrees").
        (None, Some(a)) if rotate && a < 0.0 => Alts::one(vec![Step::Rotate { angle_deg: a }]),
        (None, Some(a)) if rotate => Alts::weighted([
            (vec![Step::Rotate { angle_deg: a }], 0.7),
            (vec![Step::Rotate { angle_deg: -a }], 0.3),
        ]),
        (None, None) if spin => Alts::one(vec![Step::Rotate { angle_deg: 360.0 }]),
        (None, Some(a)) => Alts::weighted([
            (
                vec![Step::Turn {
                    side: Side::Left,
                    angle_deg: a,
                }],
                0.5,
            ),
            (
                vec![Step::Turn {
                    side: Side::Right,
                    angle_deg: a,
                }],
                0.5,
            ),
        ]),
        (None, None) => Alts::weighted([
            (
                vec![Step::Turn {
                    side: Side::Left,
                    angle_deg: 90.0,
                }],
                0.4,
            ),
            (
                vec![Step::Turn {
                    side: Side::Right,
                    angle_deg: 90.0,
                }],
                0.4,
            ),
            (clarify_parameters(toks), 0.2),
        ]),
    })
}

/// A circular drive ("drive in a circle of radius 2 m", "make a 90 degree
/// arc to the right with a radius of 1.5 m").
pub(crate) fn arc(toks: &[Tok]) -> Option<Alts> {
    if !has_any(toks, &["arc", "circle", "circles", "semicircle"]) {
        return None;
    }
    let radius = find(toks, &["radius"])
        .and_then(|i| distance_of(&toks[i..]).or_else(|| bare_number(&toks[i..])))
        .or_else(|| {
            find(toks, &["diameter"])
                .and_then(|i| distance_of(&toks[i..]))
                .map(|d| d / 2.0)
        })
        .or_else(|| distance_of(toks));
    let angle = angle_of(toks).unwrap_or(if has_any(toks, &["semicircle"]) {
        180.0
    } else if has_any(toks, &["arc"]) {
        90.0
    } else {
        360.0
    });
    let side = side_of(toks);
    let make = |side: Side, r: f64| Step::Arc {
        radius_m: r,
        angle_deg: angle,
        side,
    };
    Some(match (side, radius) {
        (Some(s), Some(r)) => Alts::one(vec![make(s, r)]),
        (None, Some(r)) => Alts::weighted([
            (vec![make(Side::Left, r)], 0.7),
            (vec![make(Side::Right, r)], 0.3),
        ]),
        (Some(s), None) => Alts::weighted([
            (vec![make(s, 1.0)], 0.6),
            (vec![make(s, 0.5)], 0.2),
            (vec![make(s, 2.0)], 0.2),
        ]),
        (None, None) => Alts::weighted([
            (vec![make(Side::Left, 1.0)], 0.5),
            (vec![make(Side::Right, 1.0)], 0.2),
            (vec![make(Side::Left, 0.5)], 0.15),
            (vec![make(Side::Left, 2.0)], 0.15),
        ]),
    })
}

/// A clarification about numbers that are missing.
pub(crate) fn clarify_parameters(toks: &[Tok]) -> Vec<Step> {
    vec![Step::Clarify {
        slot: sil_core::plan::Slot::Parameters,
        about: sil_core::plan::clip_text(&super::lexer::words(toks)),
    }]
}

/// Speed phrases, longest first, with what they mean.
const SPEED_PHRASES: &[(&[&str], Speed)] = &[
    (&["as", "fast", "as", "you", "can"], Speed::Max),
    (&["as", "fast", "as", "possible"], Speed::Max),
    (&["as", "quickly", "as", "possible"], Speed::Max),
    (&["as", "quickly", "as", "you", "can"], Speed::Max),
    (&["at", "maximum", "speed"], Speed::Max),
    (&["at", "max", "speed"], Speed::Max),
    (&["at", "full", "speed"], Speed::Max),
    (&["at", "top", "speed"], Speed::Max),
    (&["at", "high", "speed"], Speed::Max),
    (&["at", "the", "fastest", "speed"], Speed::Max),
    (&["at", "fastest", "speed"], Speed::Max),
    (&["maximum", "speed"], Speed::Max),
    (&["max", "speed"], Speed::Max),
    (&["full", "speed"], Speed::Max),
    (&["top", "speed"], Speed::Max),
    (&["fastest", "speed"], Speed::Max),
    (&["at", "normal", "speed"], Speed::Normal),
    (&["at", "default", "speed"], Speed::Normal),
    (&["at", "regular", "speed"], Speed::Normal),
    (&["normal", "speed"], Speed::Normal),
    (&["default", "speed"], Speed::Normal),
    (&["at", "low", "speed"], Speed::Slow),
    (&["at", "slow", "speed"], Speed::Slow),
    (&["at", "minimum", "speed"], Speed::Slow),
    (&["slow", "speed"], Speed::Slow),
    (&["low", "speed"], Speed::Slow),
    (&["slowly"], Speed::Slow),
    (&["slow", "down"], Speed::Slow),
    (&["slow"], Speed::Slow),
    (&["carefully"], Speed::Slow),
    (&["gently"], Speed::Slow),
    (&["quickly"], Speed::Max),
    (&["fastest"], Speed::Max),
    (&["fast"], Speed::Max),
    (&["hurry"], Speed::Max),
];

/// Removes a speed phrase from `toks` and returns its speed: taught words
/// first (`taught`: key words and speeds), then "at 0.5 m/s", then the
/// built-in phrases.
pub(crate) fn take_speed(toks: &mut Vec<Tok>, taught: &[(Vec<String>, Speed)]) -> Option<Speed> {
    for (key, speed) in taught {
        let key: Vec<&str> = key.iter().map(String::as_str).collect();
        if remove(toks, &key) {
            return Some(*speed);
        }
    }
    // "0.5 m/s", "0.5 meters per second", "at 0.3 mps"
    for i in 0..toks.len() {
        let Some(v) = toks[i].num() else { continue };
        let rest: Vec<&str> = toks[i + 1..].iter().take(4).filter_map(Tok::word).collect();
        let (n, scale) = match rest.as_slice() {
            ["m", "s", ..] => (2, 1.0),
            ["mps", ..] => (1, 1.0),
            [unit, "per", "second" | "sec", ..] => match distance_unit(unit) {
                Some(scale) => (3, scale),
                None => continue,
            },
            _ => continue,
        };
        let start = if i > 0 && toks[i - 1].is("at") {
            i - 1
        } else {
            i
        };
        toks.drain(start..=i + n);
        return Some(Speed::Value { m_s: v * scale });
    }
    for (phrase, speed) in SPEED_PHRASES {
        if remove(toks, phrase) {
            return Some(*speed);
        }
    }
    None
}

/// A clause that only changes the speed ("slow down", "speed up", "set the
/// speed to 0.4 m/s", "go faster").
pub(crate) fn speed_only(toks: &[Tok], speed: Option<Speed>) -> Option<Alts> {
    let rest: Vec<&str> = toks.iter().filter_map(Tok::word).collect();
    let only_verbs = rest.iter().all(|w| {
        matches!(
            *w,
            "set"
                | "the"
                | "your"
                | "speed"
                | "to"
                | "use"
                | "go"
                | "move"
                | "drive"
                | "be"
                | "change"
                | "at"
                | "from"
                | "on"
                | "in"
                | "mode"
                | "switch"
        )
    });
    if let Some(s) = speed {
        if only_verbs {
            return Some(Alts::one(vec![Step::SetSpeed { speed: s }]));
        }
        return None;
    }
    if starts_with(toks, &["slow", "down"]) || has_any(toks, &["slower"]) {
        return Some(Alts::one(vec![Step::SetSpeed { speed: Speed::Slow }]));
    }
    if starts_with(toks, &["speed", "up"]) || has_any(toks, &["faster", "quicker"]) {
        return Some(Alts::weighted([
            (vec![Step::SetSpeed { speed: Speed::Max }], 0.7),
            (
                vec![Step::SetSpeed {
                    speed: Speed::Normal,
                }],
                0.3,
            ),
        ]));
    }
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use crate::{Context, RulesInterpreter, Utterance};

    #[test]
    fn both_sides_in_one_clause_are_either() {
        let best = RulesInterpreter::new()
            .n_best(
                &Utterance::new("turn left or right").unwrap(),
                &Context::default(),
            )
            .unwrap();
        let words: Vec<(String, f32)> = best
            .iter()
            .map(|c| (c.paraphrase.clone(), c.probability.unwrap_or(0.0)))
            .collect();
        assert_eq!(words.len(), 2, "{words:?}");
        assert!(
            words.iter().all(|(_, p)| (p - 0.5).abs() < 1e-3),
            "{words:?}"
        );
        assert!(words.iter().any(|(w, _)| w == "turn left 90°"));
        assert!(words.iter().any(|(w, _)| w == "turn right 90°"));
    }
}
