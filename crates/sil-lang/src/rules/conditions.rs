//! Conditional commands: "if the round trip to the kitchen at maximum
//! speed takes under 15 seconds, go there and come back; otherwise tell me
//! how long it takes", "if you saw a cup in the kitchen, go there".

use super::alts::{Alt, Alts, BEAM};
use super::lexer::{distance_unit, time_unit, Tok};
use super::motion::take_speed;
use super::objects::{object_class, object_phrase, singular};
use super::places::resolve;
use super::sequence::is_clause_start;
use super::words::{find, has, has_any};
use super::{sequence_alts, Parse};
use sil_core::plan::{Cmp, Condition, PlaceRef, Quantity, Question, Speed, Step};

const COMPARATORS: &[(&[&str], Cmp)] = &[
    (&["less", "than"], Cmp::Lt),
    (&["fewer", "than"], Cmp::Lt),
    (&["shorter", "than"], Cmp::Lt),
    (&["faster", "than"], Cmp::Lt),
    (&["quicker", "than"], Cmp::Lt),
    (&["closer", "than"], Cmp::Lt),
    (&["nearer", "than"], Cmp::Lt),
    (&["farther", "than"], Cmp::Gt),
    (&["further", "than"], Cmp::Gt),
    (&["under"], Cmp::Lt),
    (&["below"], Cmp::Lt),
    (&["within"], Cmp::Le),
    (&["at", "most"], Cmp::Le),
    (&["no", "more", "than"], Cmp::Le),
    (&["not", "more", "than"], Cmp::Le),
    (&["more", "than"], Cmp::Gt),
    (&["longer", "than"], Cmp::Gt),
    (&["greater", "than"], Cmp::Gt),
    (&["over"], Cmp::Gt),
    (&["above"], Cmp::Gt),
    (&["at", "least"], Cmp::Ge),
];

// The vocabulary, from `lexicon/conditions.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/conditions.rs"));

/// Splits "if COND[,| then] THEN [otherwise ELSE]" or "THEN if COND".
fn parts(toks: &[Tok]) -> Option<(&[Tok], &[Tok], &[Tok])> {
    let at = toks.iter().position(|t| t.is("if"))?;
    if at > 0 && find(&toks[..at], &["when", "i", "say"]).is_some() {
        return None;
    }
    // "If you were in the kitchen, which places would you see?" is a
    // hypothetical question, not a condition to act on.
    if find(&toks[at..], &["if", "you", "were"]) == Some(0) {
        return None;
    }
    let (cond_and_then, otherwise) = match ELSE
        .iter()
        .filter_map(|e| find(toks, e).filter(|i| *i > at).map(|i| (i, e.len())))
        .min()
    {
        Some((i, n)) => (&toks[..i], &toks[i + n..]),
        None => (toks, &toks[toks.len()..]),
    };
    if at > 0 {
        // "go to the kitchen if …"
        let then = &cond_and_then[..at];
        let cond = &cond_and_then[at + 1..];
        return Some((cond, then, otherwise));
    }
    let body = &cond_and_then[1..];
    let has_comparator = COMPARATORS.iter().any(|(ws, _)| has(body, ws));
    // The condition ends after its number and unit, at a comma or "then"
    // that leaves something to do, or at the first action verb after its subject.
    let unit_end = body
        .windows(2)
        .position(|w| {
            w[0].num().is_some()
                && w[1]
                    .word()
                    .is_some_and(|u| time_unit(u).is_some() || distance_unit(u).is_some())
        })
        .map(|i| i + 2)
        .filter(|_| has_comparator);
    let states = |part: &[Tok]| {
        COMPARATORS.iter().any(|(ws, _)| has(part, ws))
            || has_any(
                part,
                &["seen", "saw", "see", "spotted", "found", "noticed", "there"],
            )
    };
    let marker = body
        .iter()
        .enumerate()
        .find(|(i, t)| (matches!(t, Tok::Punct(',')) || t.is("then")) && *i + 1 < body.len())
        .map(|(i, _)| i)
        .filter(|m| states(&body[..*m]));
    let verb = || {
        body.iter()
            .enumerate()
            .skip(2)
            .find(|(_, t)| {
                t.word().is_some_and(|w| {
                    is_clause_start(w)
                        && !matches!(w, "have" | "was" | "were" | "did" | "take" | "get")
                })
            })
            .map(|(i, _)| i)
    };
    let split = marker.or(unit_end).or_else(verb)?;
    let cond = &body[..split];
    let mut then = &body[split..];
    while then
        .first()
        .is_some_and(|t| matches!(t, Tok::Punct(',')) || t.is("then"))
    {
        then = &then[1..];
    }
    Some((cond, then, otherwise))
}

/// The condition's readings with weights: something seen, or a
/// quantity compared with a number.
fn condition(toks: &[Tok], p: &Parse<'_>) -> Vec<(Condition, f64)> {
    let seen = has_any(toks, &["seen", "saw", "see", "spotted", "found", "noticed"])
        || (has_any(toks, &["there"])
            && has_any(toks, &["is", "was", "are", "were"])
            && !has_any(toks, &["trip", "takes", "far", "distance"]));
    if seen {
        return seen_condition(toks, p);
    }
    comparison(toks, p)
}

/// "If you have seen a mug (in the kitchen)": the object, and the place's
/// readings.
fn seen_condition(toks: &[Tok], p: &Parse<'_>) -> Vec<(Condition, f64)> {
    let verb = toks.iter().position(|t| {
        t.word().is_some_and(|w| {
            matches!(
                w,
                "seen"
                    | "saw"
                    | "see"
                    | "spotted"
                    | "found"
                    | "noticed"
                    | "is"
                    | "was"
                    | "are"
                    | "were"
            )
        })
    });
    let Some(v) = verb else { return Vec::new() };
    let in_at = toks.iter().rposition(|t| {
        t.word()
            .is_some_and(|w| matches!(w, "in" | "at" | "inside"))
    });
    let obj_end = in_at.filter(|i| *i > v).unwrap_or(toks.len());
    let said = object_phrase(&toks[v + 1..obj_end]);
    if said.is_empty() {
        return Vec::new();
    }
    let object = object_class(&said, p.ctx)
        .unwrap_or_else(|| said.split(' ').map(singular).collect::<Vec<_>>().join("_"));
    match in_at.filter(|i| *i > v) {
        Some(i) => resolve(&toks[i + 1..], p.ctx, &p.refs)
            .into_iter()
            .map(|(place, w)| {
                (
                    Condition::Seen {
                        object: object.clone(),
                        place: Some(place),
                    },
                    w,
                )
            })
            .collect(),
        None => vec![(
            Condition::Seen {
                object,
                place: None,
            },
            1.0,
        )],
    }
}

/// "If the trip to P takes less than 30 s", "if P is under 10 m away", "if
/// the round trip is under 15 s": the quantity, the comparison, the value
/// in seconds or metres, and the destination's readings (none: the route
/// of the steps the condition guards).
fn comparison(toks: &[Tok], p: &Parse<'_>) -> Vec<(Condition, f64)> {
    let Some((cmp_at, cmp_len, cmp)) = COMPARATORS
        .iter()
        .filter_map(|(ws, c)| find(toks, ws).map(|i| (i, ws.len(), *c)))
        .min_by_key(|x| x.0)
    else {
        return Vec::new();
    };
    let after = &toks[cmp_at + cmp_len..];
    let Some(value) = after.iter().find_map(Tok::num) else {
        return Vec::new();
    };
    let unit = after
        .iter()
        .skip_while(|t| t.num().is_none())
        .nth(1)
        .and_then(Tok::word);
    let (is_time, value) = match unit {
        Some(u) if time_unit(u).is_some() => (true, value * time_unit(u).unwrap_or(1.0)),
        Some(u) if distance_unit(u).is_some() => (false, value * distance_unit(u).unwrap_or(1.0)),
        _ => (
            !has_any(toks, &["far", "distance", "away", "long"])
                || has_any(toks, &["takes", "take", "time", "trip"]),
            value,
        ),
    };
    let mut head: Vec<Tok> = toks[..cmp_at].to_vec();
    let speed = take_speed(&mut head, &p.taught_speeds).unwrap_or(Speed::Normal);
    let round_trip = has(&head, &["round", "trip"])
        || has_any(&head, &["round-trip", "roundtrip"])
        || has(&head, &["and", "back"])
        || has(&head, &["there", "and", "back"])
        || has(&head, &["both", "ways"]);
    // The destination: after "to", or the subject before "is" ("the lab is less than 10 m away").
    let stops = [
        "at", "and", "takes", "take", "is", "would", "will", "with", "round", "there",
    ];
    let to_span = |part: &[Tok]| -> Option<Vec<Tok>> {
        let i = part.iter().rposition(|t| t.is("to"))?;
        Some(
            part[i + 1..]
                .iter()
                .take_while(|t| !t.word().is_some_and(|w| stops.contains(&w)))
                .cloned()
                .collect(),
        )
    };
    // "… to P takes less than", "it takes less than 30 s to get to P", "P is less than 10 m away".
    let to_words: Vec<Tok> = to_span(&head)
        .or_else(|| to_span(after))
        .unwrap_or_else(|| {
            head.iter()
                .take_while(|t| {
                    !t.word()
                        .is_some_and(|w| matches!(w, "is" | "takes" | "would" | "will"))
                })
                .cloned()
                .collect()
        });
    // "If the round-trip time is under 15 s, go between A and B": no
    // destination of its own — the route of the steps it guards.
    let route_only = to_words
        .iter()
        .all(|t| t.word().is_some_and(|w| ROUTE_WORDS.contains(&w)) || matches!(t, Tok::Punct(_)));
    if route_only {
        let quantity = if is_time {
            Quantity::RouteTime { round_trip, speed }
        } else {
            Quantity::RouteLength { round_trip }
        };
        return vec![(
            Condition::Compare {
                quantity,
                cmp,
                value,
            },
            1.0,
        )];
    }
    let targets: Vec<(PlaceRef, f64)> = {
        let r = resolve(&to_words, p.ctx, &p.refs);
        if r.is_empty() {
            vec![(
                PlaceRef::Unresolved {
                    phrase: "the destination".into(),
                },
                1.0,
            )]
        } else {
            r
        }
    };
    targets
        .into_iter()
        .map(|(to, w)| {
            let quantity = if is_time {
                Quantity::TravelTime {
                    from: None,
                    to,
                    round_trip,
                    speed,
                }
            } else {
                Quantity::Distance {
                    from: None,
                    to,
                    round_trip,
                }
            };
            (
                Condition::Compare {
                    quantity,
                    cmp,
                    value,
                },
                w,
            )
        })
        .collect()
}

/// A conditional utterance's readings, or `None` when it is no condition.
pub(crate) fn conditional(toks: &[Tok], p: &mut Parse<'_>) -> Option<Alts> {
    let (cond, then, otherwise) = parts(toks)?;
    let conditions = condition(cond, p);
    if conditions.is_empty() || then.is_empty() {
        return None;
    }
    // The condition's place is what "there" in its branches means.
    if let Some((
        Condition::Compare {
            quantity:
                Quantity::TravelTime {
                    to: PlaceRef::Named { name },
                    ..
                }
                | Quantity::Distance {
                    to: PlaceRef::Named { name },
                    ..
                },
            ..
        }
        | Condition::Seen {
            place: Some(PlaceRef::Named { name }),
            ..
        },
        _,
    )) = conditions.first()
    {
        p.refs.mention(name);
    }
    // Each branch starts from the referents after the condition.
    let after_condition = p.refs.clone();
    let then_alts = sequence_alts(then, p);
    p.refs = after_condition;
    let else_alts = if otherwise.is_empty() {
        Alts::one(Vec::new())
    } else {
        sequence_alts(otherwise, p)
    };
    let inherit = |alts: Alts, c: &Condition| {
        alts.map(|steps| steps.into_iter().map(|s| inherit_route(s, c)).collect())
    };
    let mut out = Vec::new();
    for (c, wc) in &conditions {
        let then_alts = inherit(then_alts.clone(), c);
        let else_alts = inherit(else_alts.clone(), c);
        for t in &then_alts.0 {
            for e in &else_alts.0 {
                out.push(Alt {
                    steps: vec![Step::If {
                        condition: c.clone(),
                        then: t.steps.clone(),
                        otherwise: e.steps.clone(),
                    }],
                    weight: wc * t.weight * e.weight,
                });
            }
        }
        if out.len() > 4 * BEAM {
            break;
        }
    }
    Some(Alts(out).normalized())
}

/// "Otherwise tell me how long it takes": a question about the condition's
/// destination asks about the condition's route (round trip, speed).
fn inherit_route(step: Step, c: &Condition) -> Step {
    let Condition::Compare { quantity, .. } = c else {
        return step;
    };
    match (step, quantity) {
        (
            Step::Answer {
                question:
                    Question::HowLong {
                        from: None,
                        to,
                        round_trip: false,
                        speed: None,
                    },
            },
            Quantity::TravelTime {
                from,
                to: cto,
                round_trip,
                speed,
            },
        ) if &to == cto => Step::Answer {
            question: Question::HowLong {
                from: from.clone(),
                to,
                round_trip: *round_trip,
                speed: Some(*speed),
            },
        },
        (
            Step::Answer {
                question:
                    Question::HowFar {
                        from: None,
                        to,
                        round_trip: false,
                    },
            },
            Quantity::Distance {
                from,
                to: cto,
                round_trip,
            },
        ) if &to == cto => Step::Answer {
            question: Question::HowFar {
                from: from.clone(),
                to,
                round_trip: *round_trip,
            },
        },
        (s, _) => s,
    }
}
