//! Questions the robot answers from memory, the map and perception.

use super::alts::Alts;
use super::lexer::Tok;
use super::objects::{object_class, object_phrase, singular};
use super::places::{resolve, Referents};
use super::words::{has, has_any, starts_with};
use crate::Context;
use sil_core::plan::{PlaceRef, Question, Speed, Step};

// The vocabulary, from `lexicon/questions.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/questions.rs"));

/// Whether `word` opens a question ("which", "where", "is", …).
pub(crate) fn opens_question(word: &str) -> bool {
    QUESTION_WORDS.contains(&word)
}

/// Whether the clause reads as a question.
pub(crate) fn is_question(toks: &[Tok]) -> bool {
    let body = strip_asking(toks);
    matches!(toks.last(), Some(Tok::Punct('?')))
        || body
            .first()
            .and_then(Tok::word)
            .is_some_and(|w| QUESTION_WORDS.contains(&w))
        || body.len() < toks.len()
}

fn strip_asking(toks: &[Tok]) -> &[Tok] {
    for a in ASKING {
        if starts_with(toks, a) {
            return &toks[a.len()..];
        }
    }
    toks
}

/// The words after the first of `markers`, up to the next of `stops`.
fn span_after<'a>(toks: &'a [Tok], markers: &[&str], stops: &[&str]) -> Option<&'a [Tok]> {
    let i = toks
        .iter()
        .position(|t| t.word().is_some_and(|w| markers.contains(&w)))?;
    let rest = &toks[i + 1..];
    let end = rest
        .iter()
        .position(|t| matches!(t, Tok::Punct(_)) || t.word().is_some_and(|w| stops.contains(&w)))
        .unwrap_or(rest.len());
    Some(&rest[..end])
}

/// "Was there a chair in the last visited area?", "did you see a cup in …":
/// the question is about an object, whatever place it names.
fn asks_about_object(q: &[Tok]) -> bool {
    ["was", "is", "were", "are"]
        .iter()
        .any(|w| starts_with(q, &[w, "there"]))
        || has(q, &["did", "you", "see"])
        || has(q, &["have", "you", "seen", "a"])
}

/// A question over one place: one alternative per reading of the place.
fn over_place(
    toks: &[Tok],
    ctx: &Context,
    refs: &Referents,
    make: impl Fn(PlaceRef) -> Question,
) -> Option<Alts> {
    let options = resolve(toks, ctx, refs);
    if options.is_empty() {
        return None;
    }
    Some(Alts::weighted(
        options
            .into_iter()
            .map(|(p, w)| (vec![Step::Answer { question: make(p) }], w)),
    ))
}

fn answer(q: Question) -> Alts {
    Alts::one(vec![Step::Answer { question: q }])
}

/// Route words of "how long / how far" questions: the destination, an
/// optional start ("from P"), whether it is a round trip.
struct Route<'a> {
    to: &'a [Tok],
    from: Option<&'a [Tok]>,
}

/// Verbs of arriving that may open a destination ("to reach the lab").
const ARRIVE: [&str; 6] = ["reach", "get", "go", "drive", "travel", "arrive"];

fn route(toks: &[Tok]) -> Option<Route<'_>> {
    let stops = [
        "and", "at", "from", "with", "if", "in", "using", "round", "both", "there", "back",
        "takes", "take",
    ];
    // "the distance between the lab and the kitchen": from the first to the second.
    if let Some(i) = toks.iter().position(|t| t.is("between")) {
        let rest = &toks[i + 1..];
        if let Some(j) = rest.iter().position(|t| t.is("and")) {
            let (from, to) = (&rest[..j], &rest[j + 1..]);
            let end = to
                .iter()
                .position(|t| matches!(t, Tok::Punct(_)) || stops[1..].iter().any(|s| t.is(s)))
                .unwrap_or(to.len());
            if !from.is_empty() && end > 0 {
                return Some(Route {
                    to: &to[..end],
                    from: Some(from),
                });
            }
        }
    }
    // The destination follows the last "to" ("how long does it take to get to the lab").
    let last_to = toks
        .iter()
        .rposition(|t| t.is("to"))
        .map_or(toks, |i| &toks[i..]);
    let to = span_after(last_to, &["to"], &stops)
        .map(|s| match s.first() {
            // "to reach the lab", "to get to …" (the last "to" is the one kept).
            Some(t) if ARRIVE.iter().any(|v| t.is(v)) => &s[1..],
            _ => s,
        })
        .filter(|s| !s.is_empty())
        .or_else(|| span_after(toks, &["reach", "is", "till", "until"], &stops))
        .filter(|s| !s.is_empty())
        .or_else(|| {
            span_after(toks, &["get", "go", "drive", "travel"], &stops).filter(|s| !s.is_empty())
        })
        // "how far away the lift is".
        .or_else(|| span_after(toks, &["away"], &["is", "from"]).filter(|s| !s.is_empty()))
        .or_else(|| span_after(toks, &["far"], &["is", "from"]).filter(|s| !s.is_empty()))?;
    let from =
        span_after(toks, &["from"], &["to", "and", "at", "if", "with"]).filter(|s| !s.is_empty());
    // "how far is it from the lab to the kitchen": destination after "to".
    let to = if to.iter().all(|t| t.is("it")) {
        span_after(toks, &["to"], &stops).filter(|s| !s.is_empty())?
    } else {
        to
    };
    Some(Route { to, from })
}

fn route_options(
    r: &Route<'_>,
    ctx: &Context,
    refs: &Referents,
) -> Vec<(Option<PlaceRef>, PlaceRef, f64)> {
    let to = resolve(r.to, ctx, refs);
    let from: Vec<(Option<PlaceRef>, f64)> = match r.from {
        // "from here" is from where the robot is: no start of its own.
        Some(f) => resolve(f, ctx, refs)
            .into_iter()
            .map(|(p, w)| (Some(p).filter(|p| *p != PlaceRef::TurnStart), w))
            .collect(),
        None => vec![(None, 1.0)],
    };
    let mut out = Vec::new();
    for (f, wf) in &from {
        for (t, wt) in &to {
            out.push((f.clone(), t.clone(), wf * wt));
        }
    }
    out
}

/// Parses a question clause: each kind of question in turn, the first
/// that the words ask deciding.
pub(crate) fn question(
    toks: &[Tok],
    ctx: &Context,
    refs: &Referents,
    speed: Option<Speed>,
) -> Option<Alts> {
    let q = strip_asking(toks);
    let core: Vec<Tok> = q
        .iter()
        .filter(|t| !t.word().is_some_and(|w| QUESTION_ADVERBS.contains(&w)))
        .cloned()
        .collect();
    if let Some(a) = about_the_robot(q, &core).or_else(|| about_the_past(q)) {
        return Some(a);
    }
    let how_long = has(q, &["how", "long"])
        || has(q, &["how", "much", "time"])
        || has(q, &["how", "many", "seconds"])
        || has(q, &["how", "many", "minutes"])
        || has_any(q, &["eta"])
        || ["travel", "driving", "drive", "journey", "trip"]
            .iter()
            .any(|w| has(q, &[w, "time"]));
    let how_far = has(q, &["how", "far"])
        || has_any(q, &["distance"])
        || has(q, &["how", "many", "meters"])
        || has(q, &["how", "many", "metres"]);
    if how_long || how_far {
        return route_question(q, ctx, refs, speed, how_long);
    }
    // Visibility from a place.
    // "if you were in X", "imagine you stood in X", "suppose you were at X".
    let supposed_at = SUPPOSING
        .iter()
        .filter_map(|s| super::words::find(q, s))
        .min();
    let supposed = supposed_at.is_some();
    let visible = has_any(q, &["visible"])
        || has(q, &["be", "seen", "from"])
        || has(q, &["in", "view"])
        || has(q, &["in", "sight"])
        || (has_any(q, &["see"]) && (has_any(q, &["from"]) || supposed));
    if visible && (has_any(q, &["from"]) || supposed) {
        return visible_from(q, supposed_at, ctx, refs);
    }
    if has_any(
        q,
        &[
            "usually",
            "typically",
            "normally",
            "typical",
            "commonly",
            "generally",
            "often",
            "frequently",
            "mostly",
        ],
    ) || has(q, &["most", "common"])
    {
        return typical_objects(q, ctx);
    }
    // Was there an X in P / did you see an X in P.
    let seen_verb = has_any(
        q,
        &[
            "see", "saw", "seen", "notice", "noticed", "spot", "spotted", "find", "found",
        ],
    );
    let there_is = starts_with(q, &["was", "there"])
        || starts_with(q, &["is", "there"])
        || starts_with(q, &["were", "there"])
        || starts_with(q, &["are", "there"]);
    if (there_is || seen_verb)
        && has_any(q, &["in", "at", "inside"])
        && !has_any(q, &["what", "which", "where"])
    {
        return was_there(q, there_is, ctx, refs);
    }
    if starts_with(q, &["where"]) || (seen_verb && !has_any(q, &["what", "which"])) {
        return where_seen(q, ctx, refs);
    }
    what_seen(q, ctx, refs)
}

/// Where the robot is, which way it faces, its coordinates.
fn about_the_robot(q: &[Tok], core: &[Tok]) -> Option<Alts> {
    // Where am I / which way am I facing.
    let where_now = has(core, &["where", "are", "you"])
        || has(core, &["where", "you", "are"])
        || has(core, &["where", "am", "i"])
        || has(core, &["which", "room", "are", "you"])
        || has(core, &["what", "room", "are", "you"])
        || has(core, &["your", "location"])
        || has(core, &["your", "whereabouts"]);
    let elsewhere = [
        "going", "headed", "seen", "see", "saw", "been", "last", "were",
    ];
    if where_now && !has_any(q, &elsewhere) {
        return Some(answer(Question::WhereAmI));
    }
    if has_any(q, &["heading", "orientation", "bearing"]) {
        return Some(Alts::one(vec![Step::ReportOrientation]));
    }
    if has_any(q, &["facing"])
        || has(q, &["which", "way", "are", "you"])
        || has(q, &["what", "way", "are", "you"])
        || has(q, &["which", "direction"])
        || has(q, &["what", "direction"])
        || (has_any(q, &["way", "direction"]) && has_any(q, &["pointed", "pointing"]))
    {
        return Some(answer(Question::Facing));
    }
    if has_any(q, &["coordinates", "coordinate", "position"]) {
        return Some(Alts::one(vec![Step::ReportCoordinates]));
    }
    None
}

/// The last place visited or task done.
fn about_the_past(q: &[Tok]) -> Option<Alts> {
    // The last location / task.
    let last = has_any(
        q,
        &[
            "last",
            "latest",
            "previous",
            "previously",
            "recently",
            "just",
        ],
    );
    if last
        && has_any(
            q,
            &[
                "location",
                "place",
                "room",
                "where",
                "destination",
                "visit",
                "visited",
                "been",
            ],
        )
        && !has_any(q, &["task", "command", "thing", "action"])
        && !asks_about_object(q)
    {
        return Some(answer(Question::LastLocation));
    }
    if (last
        && has_any(
            q,
            &[
                "task", "command", "thing", "action", "do", "did", "done", "job",
            ],
        )
        && !asks_about_object(q))
        || has(q, &["what", "did", "you", "do"])
        || has(q, &["what", "have", "you", "done"])
    {
        return Some(answer(Question::LastTask));
    }
    if has(q, &["where", "have", "you", "been"])
        || has(q, &["where", "did", "you", "go"])
        || has(q, &["where", "were", "you"])
    {
        return Some(answer(Question::LastLocation));
    }
    None
}

/// How long or how far (`how_long` false) the way to a place is.
fn route_question(
    q: &[Tok],
    ctx: &Context,
    refs: &Referents,
    speed: Option<Speed>,
    how_long: bool,
) -> Option<Alts> {
    let options = match route(q) {
        Some(r) => route_options(&r, ctx, refs),
        // "how long does it take": the route last spoken of.
        None if has_any(q, &["it", "that", "there"]) => {
            let latest = refs.latest()?;
            vec![(
                None,
                PlaceRef::Named {
                    name: latest.to_string(),
                },
                1.0,
            )]
        }
        None => return None,
    };
    let round_trip = ROUND_TRIP.iter().any(|r| has(q, r));
    let explicit_speed = speed.or_else(|| {
        has_any(q, &["max", "maximum", "fastest", "full", "top"]).then_some(Speed::Max)
    });
    Some(Alts::weighted(options.into_iter().map(|(from, to, w)| {
        let question = if how_long {
            Question::HowLong {
                from,
                to,
                round_trip,
                speed: explicit_speed,
            }
        } else {
            Question::HowFar {
                from,
                to,
                round_trip,
            }
        };
        (vec![Step::Answer { question }], w)
    })))
}

/// Which places can be seen from a place, or whether one can; the robot
/// supposed to stand somewhere when `supposed_at` says where the words
/// suppose it.
fn visible_from(
    q: &[Tok],
    supposed_at: Option<usize>,
    ctx: &Context,
    refs: &Referents,
) -> Option<Alts> {
    let span = match supposed_at {
        _ if has_any(q, &["from"]) => span_after(q, &["from"], &[])?,
        // Where the robot is supposed to stand: after the supposing words.
        Some(i) => span_after(&q[i..], &["in", "at"], &[])?,
        None => return None,
    };
    // "Is the lab visible from …?", "can you see the lab from …?": a
    // place between the verb and "from" is asked about, yes or no
    // ("which places are visible from …" names none there).
    let stops = [
        "directly", "visible", "from", "be", "seen", "clearly", "you", "i", "we", "in",
    ];
    // The question's own words, before any supposing ("… if you were in X").
    let asked = &q[..supposed_at.unwrap_or(q.len())];
    let asked = &asked[..asked.iter().position(|t| t.is("if")).unwrap_or(asked.len())];
    let target = span_after(asked, &["see"], &stops)
        .filter(|s| !s.is_empty())
        .or_else(|| span_after(asked, &["is", "are"], &stops))
        .filter(|s| !s.is_empty())
        .or_else(|| span_after(asked, &["can", "could"], &stops))
        .filter(|s| !s.is_empty())
        // The likeliest reading: a distant name loses to "not known".
        .and_then(|s| {
            resolve(s, ctx, refs)
                .into_iter()
                .max_by(|a, b| a.1.total_cmp(&b.1))
        })
        .map(|(p, _)| p);
    over_place(span, ctx, refs, |place| Question::VisibleFrom {
        place,
        target: target.clone(),
    })
}

/// What a room of a type usually has.
fn typical_objects(q: &[Tok], ctx: &Context) -> Option<Alts> {
    let span = span_after(
        q,
        &["in", "do", "does", "of"],
        &[
            "usually",
            "typically",
            "normally",
            "commonly",
            "generally",
            "have",
            "has",
            "contain",
            "contains",
        ],
    )
    .filter(|s| !s.is_empty())
    .or_else(|| span_after(q, &["a", "an"], &["usually", "have", "has", "contain"]))?;
    let mut room: Vec<String> = span
        .iter()
        .filter_map(Tok::word)
        .filter(|w| {
            !matches!(
                *w,
                "a" | "an" | "the" | "rooms" | "room" | "of" | "type" | "kind"
            )
        })
        .map(singular)
        .collect();
    // "Based on the offices you have seen, what is often found in them?":
    // the room type is named elsewhere in the question.
    let types: Vec<&str> = ctx
        .places
        .iter()
        .filter_map(|p| p.room_type.as_deref())
        .collect();
    if let Some(t) = room.iter().find(|r| types.contains(&r.as_str())) {
        if room.len() > 1 && !(room.len() == 2 && room[1] == "room") {
            room = vec![t.clone()];
        }
    } else {
        if let Some(t) = q
            .iter()
            .filter_map(Tok::word)
            .map(singular)
            .find(|w| types.contains(&w.as_str()))
        {
            room = vec![t];
        }
    }
    if room.is_empty() {
        return None;
    }
    // "rooms of type kitchen" / "kitchens" / "meeting rooms"
    if has(span, &["meeting"]) && room == ["meeting"] {
        room = vec!["meeting_room".into()];
    }
    Some(answer(Question::TypicalObject {
        room_type: room.join("_"),
    }))
}

/// Whether an object was seen in a place (`there_is`: "was there …").
fn was_there(q: &[Tok], there_is: bool, ctx: &Context, refs: &Referents) -> Option<Alts> {
    let at = q.iter().rposition(|t| {
        t.word()
            .is_some_and(|w| matches!(w, "in" | "at" | "inside"))
    })?;
    let obj_start = if there_is {
        2
    } else {
        q.iter().position(|t| {
            t.word().is_some_and(|w| {
                matches!(
                    w,
                    "see"
                        | "saw"
                        | "seen"
                        | "notice"
                        | "noticed"
                        | "spot"
                        | "spotted"
                        | "find"
                        | "found"
                )
            })
        })? + 1
    };
    if obj_start >= at {
        return None;
    }
    let object = object_name(&q[obj_start..at], ctx)?;
    over_place(&q[at + 1..], ctx, refs, |place| Question::WasThere {
        object: object.clone(),
        place,
    })
}

/// Where an object was seen, or where a place is (how far).
fn where_seen(q: &[Tok], ctx: &Context, refs: &Referents) -> Option<Alts> {
    let span = span_after(
        q,
        &[
            "see", "saw", "seen", "is", "are", "was", "were", "find", "found", "spot", "spotted",
            "notice", "noticed",
        ],
        &[],
    )
    .filter(|s| !s.is_empty())?;
    let said = object_phrase(span);
    if super::places::is_exact_place(&said, ctx) {
        // "where is the kitchen": how far it is.
        return over_place(span, ctx, refs, |to| Question::HowFar {
            from: None,
            to,
            round_trip: false,
        });
    }
    let object = object_name(span, ctx)?;
    Some(answer(Question::WhereSeen { object }))
}

/// What was seen, in a place or anywhere, or what is around now.
fn what_seen(q: &[Tok], ctx: &Context, refs: &Referents) -> Option<Alts> {
    // What did you see (in P) / what is in P.
    if has_any(q, &["what", "which", "anything", "objects", "things"]) {
        let past = has_any(q, &["did", "saw", "seen", "was", "were", "have", "had"]);
        let span = span_after(q, &["in", "at", "inside"], &[]).filter(|s| !s.is_empty());
        if let Some(span) = span {
            return over_place(span, ctx, refs, |p| Question::WhatSeen { place: Some(p) });
        }
        if past {
            return Some(answer(Question::WhatSeen { place: None }));
        }
        if has_any(q, &["see", "around", "surroundings"]) {
            return Some(Alts::one(vec![Step::DescribeSurroundings]));
        }
    }
    None
}

/// The object class named by `toks`, or the phrase itself when it is no
/// known class (a question may ask about anything).
fn object_name(toks: &[Tok], ctx: &Context) -> Option<String> {
    let said = object_phrase(toks);
    if said.is_empty() {
        return None;
    }
    Some(
        object_class(&said, ctx)
            .unwrap_or_else(|| said.split(' ').map(singular).collect::<Vec<_>>().join("_")),
    )
}
