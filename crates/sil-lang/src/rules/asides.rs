//! Asides: what a speaker says around a request that asks for nothing —
//! a greeting, thanks, a reason, news ("Good morning! Could you go to the
//! lobby?", "Could you go to the kitchen? I left my phone there.", "We're
//! doing an inventory check, so please head to aisle B", "I know you're
//! busy, but can you …").
//!
//! A sentence (or the part of one before ", so" or ", but", a reason
//! after "because", or a statement with a subject of its own after a
//! comma or "so": "go back six foot, you're blocking the door", "go to
//! reception so my son can find you") is an aside when it asks nothing —
//! its first word, past politeness and the frame of a request, opens no
//! command and no question, and no verb of the robot's skills is in it —
//! and carries nothing the robot could act on or must heed: no number, no
//! name of the world or the session (a whole name: "the kids are in class"
//! names no "Art Class"), no negation and no word of caution or of a
//! condition ("the kitchen is closed", "careful, it's wet"), and no word of
//! motion, side or way ("turn left, I think right"). Asides are dropped
//! when another part of the utterance is a request; an utterance of asides
//! alone is left as it is (and asked about).

use super::cleanup::strip_politeness;
use super::lexer::Tok;
use super::questions::opens_question;
use super::sequence::is_clause_start;
use super::words::ACTION_VERBS;
use crate::Context;

// The vocabulary, from `lexicon/asides.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/asides.rs"));

/// What a part of an utterance is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Part {
    /// It opens a command or a question.
    Request,
    /// It asks nothing and carries nothing to act on.
    Aside,
    /// Anything else (kept).
    Other,
}

/// `toks` without its asides (see the module docs) and without the
/// address of a radio call ([`radio_address`]).
pub(crate) fn drop_asides(toks: &[Tok], ctx: &Context) -> Vec<Tok> {
    let toks = &toks[radio_address(toks, ctx)..];
    let parts = split(toks);
    if parts.len() < 2 {
        return toks.to_vec();
    }
    let kinds: Vec<Part> = parts
        .iter()
        .map(|(range, concession)| kind(&toks[range.clone()], *concession, ctx))
        .collect();
    if !kinds.contains(&Part::Request) {
        return toks.to_vec();
    }
    let mut out = Vec::with_capacity(toks.len());
    for ((range, _), k) in parts.iter().zip(&kinds) {
        if *k != Part::Aside {
            out.extend_from_slice(&toks[range.clone()]);
        }
    }
    out
}

/// How many tokens at the start of `toks` address a radio call: a call
/// sign — a word of letters and digits that names no place, after "unit"
/// or "all" or not ("R2, …", "Unit R2, …"), or "all units" — and a comma,
/// then the caller's "this is X" up to a comma ("R2, this is Control,
/// proceed to …"). 0 when there is none.
fn radio_address(toks: &[Tok], ctx: &Context) -> usize {
    let call_sign = |w: &str| {
        w.chars().any(|c| c.is_ascii_digit())
            && w.chars().any(|c| c.is_ascii_alphabetic())
            && !super::places::mentions_place(&[w], ctx)
    };
    let words: Vec<&str> = toks.iter().map_while(Tok::word).collect();
    let sign = match words.as_slice() {
        [w] if call_sign(w) => 1,
        ["unit" | "all", w] if call_sign(w) => 2,
        ["all", "units"] => 2,
        _ => return 0,
    };
    if !matches!(toks.get(sign), Some(Tok::Punct(','))) {
        return 0;
    }
    let rest = &toks[sign + 1..];
    let caller: Vec<&str> = rest.iter().map_while(Tok::word).collect();
    let identifies = matches!(caller.as_slice(), ["this", "is", name @ ..] if (1..=2).contains(&name.len()))
        && matches!(rest.get(caller.len()), Some(Tok::Punct(',')));
    if identifies {
        sign + 1 + caller.len() + 1
    } else {
        sign + 1
    }
}

/// The parts of an utterance: sentences (to ".", "!", "?", ";"), each cut
/// before ", so" and ", but" (the part before is a concession when "but"
/// follows), before "because", and before a statement ([`states`]) after a
/// comma or "so".
fn split(toks: &[Tok]) -> Vec<(std::ops::Range<usize>, bool)> {
    let mut out = Vec::new();
    let mut start = 0;
    for i in 0..toks.len() {
        let end_of_sentence = matches!(toks[i], Tok::Punct('.' | '!' | '?' | ';'));
        let next = toks.get(i + 1);
        let so_or_but =
            matches!(toks[i], Tok::Punct(',')) && next.is_some_and(|n| n.is("so") || n.is("but"));
        let because = i > start && toks[i].is("because");
        let statement = i > start
            && (matches!(toks[i], Tok::Punct(',')) || toks[i].is("so"))
            && states(&words_of(&toks[i + 1..]));
        if end_of_sentence {
            out.push((start..i + 1, false));
            start = i + 1;
        } else if so_or_but {
            out.push((start..i, next.is_some_and(|n| n.is("but"))));
            start = i;
        } else if because || statement {
            out.push((start..i, false));
            start = i;
        }
    }
    if start < toks.len() {
        out.push((start..toks.len(), false));
    }
    out.retain(|(r, _)| toks[r.clone()].iter().any(|t| !matches!(t, Tok::Punct(_))));
    out
}

/// Whether a part is a request, an aside or neither. A concession (the
/// part before ", but") is kept only for a negation.
fn kind(part: &[Tok], concession: bool, ctx: &Context) -> Part {
    let mut body = part.to_vec();
    while body
        .first()
        .is_some_and(|t| matches!(t, Tok::Punct(_)) || t.is("so") || t.is("but") || t.is("because"))
    {
        body.remove(0);
    }
    // A statement is told by its own words, before the politeness pass
    // takes "my son can" for the frame of a request; one with a command
    // after a comma is none ("once you're there, take a picture").
    let commands_after_comma = body
        .windows(2)
        .any(|w| matches!(w[0], Tok::Punct(',')) && w[1].word().is_some_and(is_clause_start));
    // "…, is my train?" asks.
    let question = matches!(body.last(), Some(Tok::Punct('?')));
    let statement = !commands_after_comma
        && !question
        && states(&body.iter().filter_map(Tok::word).collect::<Vec<_>>());
    strip_politeness(&mut body);
    let Some(first) = body.iter().find_map(Tok::word) else {
        return Part::Other;
    };
    // "…, I mean return to the kitchen": what the words mean, said.
    if super::teach::CONNECTORS
        .iter()
        .any(|c| super::words::starts_with(&body, c))
    {
        return Part::Other;
    }
    let words: Vec<&str> = body.iter().filter_map(Tok::word).collect();
    // A terse request names its place alone: "Shower room, resident needs
    // a wash."
    let bare_place = super::places::names_a_place(&body, ctx)
        && super::places::is_exact_place(&super::places::said(&body), ctx);
    if !statement && (is_clause_start(first) || opens_question(first) || bare_place) {
        return Part::Request;
    }
    // "once you're there, take a picture": a request inside ("so my son
    // can find you" has a subject of its own).
    if !statement && words.iter().any(|w| ACTION_VERBS.contains(w)) {
        return Part::Other;
    }
    // "I think right" keeps a side; "I left my phone there" is a verb; a
    // word of motion after a noun or a determiner is a noun ("we need it
    // for the bed move", "a turn").
    let noun_before = |i: usize| {
        i > 0
            && (POSSESSIVES.contains(&words[i - 1])
                || matches!(words[i - 1], "the" | "a" | "an" | "this" | "that")
                || crate::english::lookup(words[i - 1]).is_some_and(|e| e.noun_share() > 0.0))
    };
    let motion = (0..words.len()).any(|i| {
        crate::grounding::names_motion(words[i])
            && !(i > 0 && SUBJECTS.contains(&words[i - 1]))
            && !(statement && noun_before(i) && !crate::grounding::names_way(words[i]))
    });
    if motion {
        return Part::Other;
    }
    let not_sure = |i: usize| words.get(i + 1) == Some(&"sure");
    let negated = words
        .iter()
        .enumerate()
        .any(|(i, w)| NEGATIONS.contains(w) && !not_sure(i));
    let heeded = !concession && words.iter().any(|w| CAUTIONS.contains(w));
    let named = names_something(&words, ctx);
    let number = body.iter().any(|t| t.num().is_some_and(|v| v != 1.0));
    if negated || heeded || named || number {
        Part::Other
    } else {
        Part::Aside
    }
}

/// The words of `toks`, up to the next punctuation mark.
fn words_of(toks: &[Tok]) -> Vec<&str> {
    toks.iter().map_while(Tok::word).collect()
}

/// Whether `words` open a statement with a subject of its own rather than
/// a command to the robot: a [`SUBJECTS`] word not followed by a verb of
/// the robot's ("it's going to hit the door", but "there turn left"),
/// "you" with a verb of [`STATES`] ("you're blocking the door"), or one to
/// three words that are no verb of the robot's before an [`AUXILIARIES`]
/// verb or a verb's "-ing" form ("the floor is wet", "my son can find
/// you", "the vicar's coming").
fn states(words: &[&str]) -> bool {
    let verb = |w: &&str| is_clause_start(w) || ACTION_VERBS.contains(w);
    match words {
        [first, second, ..] if SUBJECTS.contains(first) => !verb(second),
        ["you", second, ..] => STATES.contains(second),
        [be, possessive, ..] if PREDICATE_OPENERS.contains(be) => POSSESSIVES.contains(possessive),
        [first, ..] if super::coverage::is_subordinator(first) => false,
        _ => (1..words.len().min(4)).any(|k| {
            let w = words[k];
            let ing = w.ends_with("ing")
                && crate::english::lookup(w).is_some_and(|e| e.verb_share() >= 0.5);
            (AUXILIARIES.contains(&w) || ing) && !words[..k].iter().any(verb)
        }),
    }
}

/// Whether some words of `words` name a place of the world (a whole name
/// or alias: "class" is no "art class"), a known object or a taught
/// phrase.
fn names_something(words: &[&str], ctx: &Context) -> bool {
    let said = words.join(" ");
    let has = |phrase: &str| {
        let p = phrase.to_lowercase();
        !p.is_empty() && format!(" {said} ").contains(&format!(" {p} "))
    };
    super::places::mentions_place(words, ctx)
        || ctx.objects.iter().any(|o| has(o))
        || ctx.aliases.iter().any(|a| has(&a.phrase))
        || ctx.object_aliases.iter().any(|a| has(&a.phrase))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::lexer::{tokenize, words, Lexicon};
    use crate::PlaceInfo;

    fn ctx() -> Context {
        Context::with_places(vec![PlaceInfo {
            key: "kitchen".into(),
            display_name: "Kitchen".into(),
            aliases: vec![],
            room_type: None,
        }])
    }

    fn dropped(text: &str) -> String {
        words(&drop_asides(&tokenize(text, &Lexicon::new([])), &ctx()))
    }

    #[test]
    fn asides_go_and_what_a_request_depends_on_stays() {
        assert_eq!(
            dropped("Could you go to the kitchen? I left my phone there."),
            dropped("Could you go to the kitchen?")
        );
        assert_eq!(
            dropped("Good morning! Please turn left."),
            dropped("Please turn left.")
        );
        assert_eq!(
            dropped("We're doing an inventory count, so please turn left"),
            "so please turn left"
        );
        assert_eq!(
            dropped("I know you're busy, but can you turn left?"),
            "but can you turn left"
        );
        assert_eq!(
            dropped("turn left because a visitor is waiting"),
            "turn left"
        );
        // A statement with a subject of its own, after a comma or "so".
        assert_eq!(
            dropped("Go back six foot, you're blocking the door."),
            "go back 6 foot"
        );
        assert_eq!(dropped("turn left so my son can find you"), "turn left");
        assert_eq!(
            dropped("turn left, there are residents on the path"),
            "turn left"
        );
        assert_eq!(dropped("turn left, resident needs a wash."), "turn left");
        assert_eq!(
            dropped("Kitchen please, we need it for the bed move."),
            "kitchen please"
        );
        assert_eq!(dropped("Kitchen, please, is my train."), "kitchen please");
        // The address of a radio call.
        assert_eq!(dropped("R2, turn left"), "turn left");
        assert_eq!(dropped("Unit R2, this is Kitchen, turn left"), "turn left");
        assert_eq!(dropped("B2, turn left"), "turn left");
        assert_eq!(dropped("kitchen, turn left"), "kitchen turn left");
        // What the robot must heed, or may refer to, stays.
        for kept in [
            "The floor is wet. Turn left.",
            "The kitchen is nice. Go there.",
            "Don't hurry. Turn left.",
            "I'm not happy, but turn left",
            "Go to the lab, I think it's the kitchen",
            "Turn left, I mean right",
            "Go to the kitchen, you go there",
            "Go to the kitchen, is my bag there?",
            "When I say tour, I mean return to the kitchen and draw a circle",
            "Once you're there, take a picture. First, go to the kitchen.",
        ] {
            assert_eq!(dropped(kept), words(&tokenize(kept, &Lexicon::new([]))));
        }
        // Asides alone are left to be asked about.
        assert_eq!(dropped("Good morning! Thanks."), "good morning thanks");
    }
}
