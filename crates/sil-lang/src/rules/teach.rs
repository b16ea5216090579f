//! Teaching and forgetting: "when I say 'patrol now', go between the
//! corridor and the kitchen", "'quick' means the fastest speed",
//! "forget patrol now".

use super::alts::Alts;
use super::clause::clarify;
use super::lexer::{words, Tok};
use super::motion::take_speed;
use super::words::{find, has_any, starts_with, trim_leading, trim_trailing};
use super::{sequence_alts, Parse};
use sil_core::plan::{Setting, Slot, Step, MAX_TEXT};

// The vocabulary, from `lexicon/teach.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/teach.rs"));

/// "let's call the packing area the pack zone": a new name for a place,
/// taught as an alias that goes there. The place must be a name the world
/// knows exactly; the rest is the new name.
fn naming(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    let o = NAMING_OPENERS.iter().find(|o| starts_with(toks, o))?;
    let rest = trim_trailing(&toks[o.len()..], &["from", "now", "on"]);
    for cut in (1..rest.len()).rev() {
        let place = super::places::phrase(&rest[..cut]);
        let name = trim_leading(&rest[cut..], &["the", "a", "an", "my", "our"]);
        let name = trim_trailing(name, &["from", "now", "on"]);
        if name.is_empty() || place.is_empty() {
            continue;
        }
        let said = words(place);
        if !super::places::is_exact_place(&said, p.ctx) {
            continue;
        }
        let (to, _) = super::places::named(&said, p.ctx).into_iter().next()?;
        return Some(Alts::one(vec![Step::TeachAlias {
            phrase: said_phrase(&words(name), p),
            plan: vec![Step::Navigate { to }],
        }]));
    }
    None
}

/// Whether the words are a short noun phrase, "is" and a phrase with its
/// article: "the boss's office is the dean's office", "my corner is the
/// lounge" (a name given without an announcing opener).
fn names_as_noun_phrase(toks: &[Tok]) -> bool {
    let opens = toks
        .first()
        .is_some_and(|t| t.word().is_some_and(|w| DETERMINERS.contains(&w)));
    let is = toks.iter().position(|t| t.is("is") || t.is("are"));
    opens
        && is.is_some_and(|i| {
            (2..=5).contains(&i)
                && toks.get(i + 1).is_some_and(|t| t.is("the"))
                && !toks[..i]
                    .iter()
                    .any(|t| t.word().is_some_and(|w| ROUTE_NOUNS.contains(&w)))
        })
}

/// "remember, my spot is the cloakroom", "let's say the den is the meeting
/// room", "the cold room is what I call cold storage": a new name for a
/// place, taught as an alias that goes there. A bare "is" needs an
/// announcing opener, or a noun phrase before it and a place said with its
/// article after it ("the boss's office is the dean's office"); the naming
/// connectors stand alone.
fn equating(toks: &[Tok], p: &Parse<'_>) -> Option<Alts> {
    let opener = LEARN_OPENERS.iter().find(|o| starts_with(toks, o));
    let body = trim_leading(opener.map_or(toks, |o| &toks[o.len()..]), &["that"]);
    let word = WORD_OPENERS.iter().find(|o| starts_with(body, o));
    let body = word.map_or(body, |o| &body[o.len()..]);
    // With a bare "is" the new name comes first ("my spot is the
    // cloakroom"; "the cafe is closed" names nothing); "for" joins only
    // after "use the word".
    let connectors = if word.is_some() {
        &EQUATING[EQUATING.len() - 1..]
    } else {
        &EQUATING[..EQUATING.len() - 1]
    };
    let (a, b, either_way) = match split_at(body, connectors) {
        Some((a, b)) => (a, b, true),
        None => {
            let (a, b) = split_at(body, &[&["is"], &["are"]])?;
            // Without an opener, a name said as a noun phrase and a place said
            // with its article: "the boss's office is the dean's office".
            if opener.is_none() && !names_as_noun_phrase(body) {
                return None;
            }
            (a, b, false)
        }
    };
    let side = |t: &[Tok]| -> Vec<Tok> {
        trim_trailing(trim_leading(t, &["the", "a", "an"]), &["from", "now", "on"]).to_vec()
    };
    let (a, b) = (side(a), side(b));
    let place_of = |t: &[Tok]| -> Option<sil_core::plan::PlaceRef> {
        let said = words(super::places::phrase(t));
        if !super::places::is_exact_place(&said, p.ctx) {
            return None;
        }
        super::places::named(&said, p.ctx)
            .into_iter()
            .next()
            .map(|(to, _)| to)
    };
    let (name, to) = match (place_of(&b), place_of(&a)) {
        (Some(to), _) => (a, to),
        (None, Some(to)) if either_way => (b, to),
        _ => return None,
    };
    let is_name = !name.is_empty()
        && name.len() <= 4
        && name
            .iter()
            .all(|t| t.word().is_some_and(|w| !NOT_IN_NAMES.contains(&w)));
    if !is_name {
        return None;
    }
    Some(Alts::one(vec![Step::TeachAlias {
        phrase: said_phrase(&words(&name), p),
        plan: vec![Step::Navigate { to }],
    }]))
}

/// A taught phrase as it was said: its leading article dropped ("the
/// statues" is taught as "statues") and the words typo correction changed
/// put back ("statues", not "statue").
fn said_phrase(phrase: &str, p: &Parse<'_>) -> String {
    let mut ws: Vec<&str> = phrase.split_whitespace().collect();
    while ws.len() > 1 && matches!(ws[0], "the" | "a" | "an") {
        ws.remove(0);
    }
    let ws: Vec<&str> = ws
        .into_iter()
        .map(|w| {
            p.corrections
                .iter()
                .find(|(c, _)| c == w)
                .map_or(w, |(_, said)| said.as_str())
        })
        .collect();
    sil_core::plan::clip_text(&ws.join(" "))
}

fn split_at_connector(toks: &[Tok]) -> Option<(&[Tok], &[Tok])> {
    split_at(toks, CONNECTORS)
}

fn split_at<'a>(toks: &'a [Tok], connectors: &[&[&str]]) -> Option<(&'a [Tok], &'a [Tok])> {
    let mut best: Option<(usize, usize)> = None;
    for c in connectors {
        if let Some(i) = find(toks, c) {
            if i > 0 && best.is_none_or(|(b, _)| i < b) {
                best = Some((i, c.len()));
            }
        }
    }
    let (i, n) = best?;
    Some((&toks[..i], &toks[i + n..]))
}

/// A teaching utterance's readings, or `None` when it teaches nothing.
pub(crate) fn teaching(toks: &[Tok], p: &mut Parse<'_>) -> Option<Alts> {
    if let Some(a) = naming(toks, p) {
        return Some(a);
    }
    if let Some(a) = equating(toks, p) {
        return Some(a);
    }
    // "From now on, when I say …": the learn opener only announces the definition.
    for o in LEARN_OPENERS {
        if starts_with(toks, o) {
            let mut rest = &toks[o.len()..];
            while let Some(Tok::Punct(',')) = rest.first() {
                rest = &rest[1..];
            }
            if TEACH_OPENERS.iter().any(|t| starts_with(rest, t)) {
                return teaching(rest, p);
            }
        }
    }
    let opener = TEACH_OPENERS.iter().find(|o| starts_with(toks, o));
    let (phrase, meaning): (String, &[Tok]) = if let Some(o) = opener {
        let rest = &toks[o.len()..];
        match rest.first() {
            Some(Tok::Quoted(q)) => (q.clone(), &rest[1..]),
            _ => {
                // The phrase runs to a comma or a connector.
                let comma = rest.iter().position(|t| matches!(t, Tok::Punct(',')));
                match (split_at_connector(rest), comma) {
                    (Some((a, _)), Some(c)) if c < a.len() => (words(&rest[..c]), &rest[c + 1..]),
                    (Some((a, b)), _) => (words(a), b),
                    (None, Some(c)) => (words(&rest[..c]), &rest[c + 1..]),
                    (None, None) => return Some(Alts::one(clarify(Slot::Intent, toks))),
                }
            }
        }
    } else {
        let body = LEARN_OPENERS
            .iter()
            .find(|o| starts_with(toks, o))
            .map_or(toks, |o| &toks[o.len()..]);
        match body.first() {
            Some(Tok::Quoted(q)) if split_at(body, DEFINING).is_some() => {
                let (_, b) = split_at(body, DEFINING)?;
                (q.clone(), b)
            }
            _ => {
                let (a, b) = split_at(body, DEFINING)?;
                // "it means" inside an ordinary command is no definition.
                if a.len() > 5 || has_any(a, &["if", "how", "what", "where"]) {
                    return None;
                }
                (words(a), b)
            }
        }
    };
    let phrase = said_phrase(
        phrase.trim().trim_matches(|c: char| !c.is_alphanumeric()),
        p,
    );
    if phrase.is_empty() || phrase.len() > MAX_TEXT {
        return Some(Alts::one(clarify(Slot::Intent, toks)));
    }
    // "…, I want you to go slowly": the connector as a whole, then what
    // is left of one.
    let meaning = strip_connector(meaning);
    let meaning = trim_leading(
        meaning,
        &["that", "it", "means", "mean", "to", "you", "should", "i"],
    );
    let meaning = strip_connector(meaning);
    if meaning.is_empty() {
        return Some(Alts::one(clarify(Slot::Intent, toks)));
    }
    if let Some(setting) = setting(meaning) {
        return Some(Alts::one(vec![Step::TeachPreference {
            key: phrase,
            setting,
        }]));
    }
    let plan = sequence_alts(meaning, p);
    Some(plan.map(|steps| {
        if steps.iter().any(|s| matches!(s, Step::Clarify { .. })) {
            steps
        } else {
            vec![Step::TeachAlias {
                phrase: phrase.clone(),
                plan: steps,
            }]
        }
    }))
}

fn strip_connector(toks: &[Tok]) -> &[Tok] {
    for c in CONNECTORS {
        if starts_with(toks, c) {
            return &toks[c.len()..];
        }
    }
    toks
}

/// A setting phrase ("the fastest speed", "slowly", "ask me first", "short answers").
fn setting(toks: &[Tok]) -> Option<Setting> {
    let mut rest = toks.to_vec();
    if let Some(speed) = take_speed(&mut rest, &[]) {
        let only_fillers = rest.iter().all(|t| {
            matches!(t, Tok::Punct(_)) || t.word().is_some_and(|w| SETTING_FILLERS.contains(&w))
        });
        if only_fillers {
            return Some(Setting::Speed { speed });
        }
        return None;
    }
    let w: Vec<&str> = toks.iter().filter_map(Tok::word).collect();
    let has = |x: &str| w.contains(&x);
    if (has("ask") || has("confirm") || has("check")) && (has("first") || has("before")) {
        return Some(Setting::Confirm { on: true });
    }
    if (has("short") || has("brief") || has("terse") || has("concise"))
        && (has("answers") || has("replies") || has("answer") || has("reply"))
    {
        return Some(Setting::Replies { terse: true });
    }
    if (has("detailed") || has("long") || has("verbose"))
        && (has("answers") || has("replies") || has("answer") || has("reply"))
    {
        return Some(Setting::Replies { terse: false });
    }
    None
}

/// Whether the words read as teaching: an opener ("when I say", "from
/// now on", "let's call") or a connector ("means", "stands for") anywhere,
/// or a name given as a noun phrase ([`names_as_noun_phrase`]).
pub(crate) fn reads_as_teaching(toks: &[Tok]) -> bool {
    [
        TEACH_OPENERS,
        LEARN_OPENERS,
        NAMING_OPENERS,
        CONNECTORS,
        DEFINING,
        EQUATING,
    ]
    .iter()
    .any(|list| list.iter().any(|seq| find(toks, seq).is_some()))
        || names_as_noun_phrase(toks)
}

/// Whether the words ask to forget something taught.
pub(crate) fn reads_as_forgetting(toks: &[Tok]) -> bool {
    toks.iter().enumerate().any(|(i, t)| {
        matches!(t.word(), Some("forget" | "unlearn" | "delete" | "remove"))
            || (t.is("drop") && !toks.get(i + 1).is_some_and(|n| n.is("by")))
    })
}

/// "forget patrol now", "forget what 'quick' means", "unlearn the alias X".
pub(crate) fn forgetting(toks: &[Tok]) -> Option<Alts> {
    let first = toks.first()?.word()?;
    if !matches!(first, "forget" | "unlearn" | "delete" | "remove" | "drop") {
        return None;
    }
    // "drop by the kitchen" is a visit.
    if first == "drop" && toks.get(1).is_some_and(|t| t.is("by")) {
        return None;
    }
    let quoted = toks.iter().find_map(|t| match t {
        Tok::Quoted(q) => Some(q.clone()),
        _ => None,
    });
    let phrase = quoted.unwrap_or_else(|| {
        let rest = trim_leading(
            &toks[1..],
            &[
                "about",
                "the",
                "alias",
                "preference",
                "word",
                "phrase",
                "command",
                "what",
                "that",
                "my",
                "meaning",
                "of",
            ],
        );
        let rest = trim_trailing(
            rest,
            &[
                "means",
                "meant",
                "is",
                "was",
                "alias",
                "preference",
                "please",
            ],
        );
        words(rest)
    });
    let phrase = phrase.trim().to_string();
    if phrase.is_empty()
        || matches!(phrase.as_str(), "it" | "that" | "this")
        || phrase.len() > MAX_TEXT
    {
        return Some(Alts::one(clarify(Slot::Intent, toks)));
    }
    Some(Alts::one(vec![Step::Forget { phrase }]))
}
