//! Asides: what a speaker says around a request that asks for nothing —
//! a greeting, thanks, a reason, news ("Good morning! Could you go to the
//! lobby?", "Could you go to the kitchen? I left my phone there.", "We're
//! doing an inventory check, so please head to aisle B", "I know you're
//! busy, but can you …").
//!
//! A sentence (or the part of one before ", so" or ", but", or a reason
//! after "because") is an aside when it asks nothing — its first word,
//! past politeness and the frame of a request, opens no command and no
//! question, and no verb of the robot's skills is in it — and carries
//! nothing the robot could act on or must heed: no number, no name of the
//! world or the session (a whole name: "the kids are in class" names no
//! "Art Class"), no negation and no word of caution or of a condition ("the
//! kitchen is closed", "careful, it's wet"). Asides are dropped when another part of the utterance is a
//! request; an utterance of asides alone is left as it is (and asked
//! about).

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

/// `toks` without its asides (see the module docs).
pub(crate) fn drop_asides(toks: &[Tok], ctx: &Context) -> Vec<Tok> {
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

/// The parts of an utterance: sentences (to ".", "!", "?", ";"), each cut
/// before ", so" and ", but" (the part before is a concession when "but"
/// follows) and before "because".
fn split(toks: &[Tok]) -> Vec<(std::ops::Range<usize>, bool)> {
    let mut out = Vec::new();
    let mut start = 0;
    for i in 0..toks.len() {
        let end_of_sentence = matches!(toks[i], Tok::Punct('.' | '!' | '?' | ';'));
        let next = toks.get(i + 1);
        let so_or_but =
            matches!(toks[i], Tok::Punct(',')) && next.is_some_and(|n| n.is("so") || n.is("but"));
        let because = i > start && toks[i].is("because");
        if end_of_sentence {
            out.push((start..i + 1, false));
            start = i + 1;
        } else if so_or_but {
            out.push((start..i, next.is_some_and(|n| n.is("but"))));
            start = i;
        } else if because {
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
    strip_politeness(&mut body);
    let Some(first) = body.iter().find_map(Tok::word) else {
        return Part::Other;
    };
    if is_clause_start(first) || opens_question(first) {
        return Part::Request;
    }
    let words: Vec<&str> = body.iter().filter_map(Tok::word).collect();
    // "once you're there, take a picture": a request inside.
    if words.iter().any(|w| ACTION_VERBS.contains(w)) {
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
        // What the robot must heed, or may refer to, stays.
        for kept in [
            "The floor is wet. Turn left.",
            "The kitchen is nice. Go there.",
            "Don't hurry. Turn left.",
            "I'm not happy, but turn left",
        ] {
            assert_eq!(dropped(kept), words(&tokenize(kept, &Lexicon::new([]))));
        }
        // Asides alone are left to be asked about.
        assert_eq!(dropped("Good morning! Thanks."), "good morning thanks");
    }
}
