//! Self-repairs of spoken commands: "turn left, no, right", "go to the
//! kitchen no sorry the workshop", "drive forward three no two meters",
//! "move back one meter, actually make that two meters".
//!
//! The words after a repair marker replace the part of what came before
//! that is of the same kind: a side replaces the last side, a number the
//! last number (keeping its unit if the repair names none), a place phrase
//! the destination after the last "to", a new verb the whole command. A
//! repair with nothing after it ("go to the kitchen, no,") leaves the
//! command open: it becomes a question.

use super::lexer::{is_unit_word, Tok};
use super::sequence::is_clause_start;
use super::words::{find, starts_with};

// The vocabulary, from `lexicon/repair.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/repair.rs"));

/// What a repair left.
#[derive(Debug, PartialEq)]
pub(crate) enum Repaired {
    /// No repair, or the command as repaired.
    Said(Vec<Tok>),
    /// A repair with nothing after it: what was said before it is withdrawn.
    Open(Vec<Tok>),
}

/// `toks` with every self-repair applied.
pub(crate) fn repair(toks: &[Tok]) -> Repaired {
    // Teaching says "I mean" on purpose ("when I say X, I mean Y").
    if find(toks, &["say"]).is_some() || find(toks, &["means"]).is_some() {
        return Repaired::Said(toks.to_vec());
    }
    let mut cur = toks.to_vec();
    for _ in 0..4 {
        let Some((at, len)) = marker(&cur) else {
            break;
        };
        let head: Vec<Tok> = trim_punct_end(&cur[..at]).to_vec();
        let mut rest = &cur[at + len..];
        // What may follow a marker before the repair proper: punctuation,
        // its tail words and further markers ("uh, scratch that, …").
        while let Some(t) = rest.first() {
            if matches!(t, Tok::Punct(_)) || t.word().is_some_and(|w| MARKER_TAIL.contains(&w)) {
                rest = &rest[1..];
            } else if let Some(m) = MARKERS.iter().find(|m| starts_with(rest, m)) {
                rest = &rest[m.len()..];
            } else {
                break;
            }
        }
        if rest.iter().all(|t| matches!(t, Tok::Punct(_))) {
            return Repaired::Open(head);
        }
        cur = replace(&head, rest);
    }
    Repaired::Said(cur)
}

fn trim_punct_end(toks: &[Tok]) -> &[Tok] {
    let mut t = toks;
    while let Some(Tok::Punct(_)) = t.last() {
        t = &t[..t.len() - 1];
    }
    t
}

/// The first repair marker after some content: (position, length).
fn marker(toks: &[Tok]) -> Option<(usize, usize)> {
    for i in 1..toks.len() {
        let prev = toks[..i].iter().rev().find(|t| !matches!(t, Tok::Punct(_)));
        let Some(prev) = prev else { continue };
        for m in MARKERS {
            if !starts_with(&toks[i..], m) {
                continue;
            }
            if *m == ["no"] && prev.word().is_some_and(|w| NOT_REPAIR_BEFORE.contains(&w)) {
                continue;
            }
            if *m == ["actually"] && toks[..i].iter().all(|t| matches!(t, Tok::Punct(_))) {
                continue;
            }
            // "can you make it to the lab": reaching, no repair.
            if *m == ["make", "it"] && toks.get(i + 2).is_some_and(|t| t.is("to")) {
                continue;
            }
            return Some((i, m.len()));
        }
        if edits_between_commas(toks, i) {
            return Some((i, 1));
        }
    }
    None
}

/// Whether `toks[i]` is a hesitation between commas followed by a phrase
/// that goes on no clause ("…, um, and then …" is no repair).
fn edits_between_commas(toks: &[Tok], i: usize) -> bool {
    let hesitation = toks[i].word().is_some_and(|w| EDITING.contains(&w));
    let commas = i > 0
        && matches!(toks[i - 1], Tok::Punct(','))
        && matches!(toks.get(i + 1), Some(Tok::Punct(',')));
    let next = toks[i + 1..].iter().find_map(Tok::word);
    let goes_on = next.is_some_and(|w| {
        is_clause_start(w) || matches!(w, "and" | "then" | "also" | "after" | "next")
    });
    hesitation && commas && next.is_some() && !goes_on
}

/// The command `head` with the repair `fix` in place of its part of the same kind.
fn replace(head: &[Tok], fix: &[Tok]) -> Vec<Tok> {
    let first = &fix[0];
    let last_of = |pred: &dyn Fn(&Tok) -> bool| head.iter().rposition(pred);
    let join = |keep: &[Tok], tail: &[Tok]| {
        let mut v = keep.to_vec();
        v.extend_from_slice(tail);
        v
    };
    if first.word().is_some_and(is_clause_start) {
        return fix.to_vec();
    }
    if first.word().is_some_and(|w| SIDES.contains(&w)) {
        if let Some(i) = last_of(&|t: &Tok| t.word().is_some_and(|w| SIDES.contains(&w))) {
            // "turn left 30 degrees, no, right": the side alone changes.
            let after: Vec<Tok> = if fix.len() == 1 {
                head[i + 1..].to_vec()
            } else {
                Vec::new()
            };
            return join(&join(&head[..i], fix), &after);
        }
        return join(head, fix);
    }
    if first.word().is_some_and(|w| DIRECTIONS.contains(&w)) {
        if let Some(i) = last_of(&|t: &Tok| t.word().is_some_and(|w| DIRECTIONS.contains(&w))) {
            return join(&head[..i], fix);
        }
    }
    // "…, a meter": an amount, as a number is.
    let a_unit = matches!(first.word(), Some("a" | "an"))
        && fix.get(1).and_then(Tok::word).is_some_and(is_unit_word);
    if first.num().is_some() || a_unit {
        if let Some(i) = last_of(&|t: &Tok| t.num().is_some()) {
            let fix_has_unit = fix.iter().any(|t| t.word().is_some_and(is_unit_word));
            let unit: Vec<Tok> = match head.get(i + 1) {
                Some(t) if !fix_has_unit && t.word().is_some_and(is_unit_word) => vec![t.clone()],
                _ => Vec::new(),
            };
            return join(&join(&head[..i], fix), &unit);
        }
    }
    // A place or object: the destination after the last preposition.
    if let Some(i) = last_of(&|t: &Tok| t.word().is_some_and(|w| PREPOSITIONS.contains(&w))) {
        return join(&head[..=i], fix);
    }
    match head.first() {
        Some(v) if v.word().is_some_and(is_clause_start) => join(&head[..1], fix),
        _ => fix.to_vec(),
    }
}

/// Drops what a command says not to do when it says what to do instead:
/// "don't go to the kitchen, go to the workshop" is "go to the workshop",
/// "go to the mail room, not the lounge" (or "instead of the lounge",
/// "rather than the lounge") is "go to the mail room". `names` tells
/// whether a phrase names a place. A negation with nothing said instead
/// stays (and is asked about).
pub(crate) fn drop_negated_alternatives(toks: &[Tok], names: &dyn Fn(&[Tok]) -> bool) -> Vec<Tok> {
    let body: Vec<Tok> = toks.to_vec();
    // "don't …, <verb> …"
    let negated_first = starts_with(&body, &["do", "not"]) || starts_with(&body, &["not"]);
    if negated_first {
        if let Some(c) = body.iter().position(|t| matches!(t, Tok::Punct(','))) {
            let mut rest = &body[c + 1..];
            while rest
                .first()
                .is_some_and(|t| t.is("just") || t.is("please") || t.is("then") || t.is("now"))
            {
                rest = &rest[1..];
            }
            let positive = rest
                .first()
                .and_then(Tok::word)
                .is_some_and(|w| is_clause_start(w) || w == "instead");
            if positive && !rest.iter().any(|t| t.is("not")) {
                let rest = if rest.first().is_some_and(|t| t.is("instead")) {
                    &rest[1..]
                } else {
                    rest
                };
                // "…, go to the lobby instead": the word said it already.
                let mut rest = trim_punct_end(rest);
                if rest.last().is_some_and(|t| t.is("instead")) {
                    rest = &rest[..rest.len() - 1];
                }
                return rest.to_vec();
            }
        }
    }
    // "…, not the lounge", "… instead of the lounge"
    for marker in INSTEAD_OF {
        if let Some(i) = find(&body, marker) {
            // A bare "not" comes after a comma ("…, not the lounge").
            if *marker == ["not"] && !(i > 0 && matches!(body[i - 1], Tok::Punct(','))) {
                continue;
            }
            let head = trim_punct_end(&body[..i]);
            let other = &body[i + marker.len()..];
            let side = other.len() == 1 && other[0].word().is_some_and(|w| SIDES.contains(&w));
            if !head.is_empty() && !head.iter().any(|t| t.is("not")) && (side || names(other)) {
                return head.to_vec();
            }
        }
    }
    body
}

#[cfg(test)]
mod tests {
    use super::super::lexer::{tokenize, words, Lexicon};
    use super::*;

    fn fixed(s: &str) -> String {
        match repair(&tokenize(s, &Lexicon::new([]))) {
            Repaired::Said(t) => words(&t),
            Repaired::Open(t) => format!("open: {}", words(&t)),
        }
    }

    #[test]
    fn what_to_do_instead_of_a_negation_stays() {
        let kitchen = |t: &[Tok]| words(t).ends_with("kitchen");
        let instead = |s: &str| {
            words(&drop_negated_alternatives(
                &tokenize(s, &Lexicon::new([])),
                &kitchen,
            ))
        };
        assert_eq!(
            instead("don't go to the lab, go to the kitchen"),
            "go to the kitchen"
        );
        assert_eq!(
            instead("don't worry, just go to the kitchen"),
            "go to the kitchen"
        );
        assert_eq!(instead("go to the lab, not the kitchen"), "go to the lab");
        assert_eq!(instead("turn right, not left"), "turn right");
        assert_eq!(
            instead("don't go to the kitchen"),
            "do not go to the kitchen"
        );
        assert_eq!(instead("go to the lab, not now"), "go to the lab not now");
    }

    #[test]
    fn repairs_replace_their_kind() {
        assert_eq!(fixed("turn left, no, right"), "turn right");
        assert_eq!(
            fixed("turn right uh I mean left 30 degrees"),
            "turn left 30 degrees"
        );
        assert_eq!(
            fixed("go to the kitchen no sorry the workshop"),
            "go to the workshop"
        );
        assert_eq!(
            fixed("drive forward three no two meters"),
            "drive forward 2 meters"
        );
        assert_eq!(
            fixed("turn left sixty, no, ninety degrees"),
            "turn left 90 degrees"
        );
        assert_eq!(
            fixed("move back one meter, actually make that two meters"),
            "move back 2 meters"
        );
        assert_eq!(
            fixed("go to the lab, I mean the meeting room"),
            "go to the meeting room"
        );
        assert_eq!(
            fixed("go to the toilet, wait, no, the elevator"),
            "go to the elevator"
        );
        assert_eq!(fixed("go to aisle a no aisle b"), "go to aisle b");
        assert_eq!(fixed("go to the kitchen, no, turn left"), "turn left");
        assert_eq!(fixed("go to the kitchen, no,"), "open: go to the kitchen");
        // Other markers people use.
        assert_eq!(
            fixed("move back half a meter, uh, scratch that, a full meter"),
            "move back a meter"
        );
        assert_eq!(
            fixed("drive forward two meters, make it one"),
            "drive forward 1 meters"
        );
        assert_eq!(
            fixed("go to the kitchen, uh, correction, the lab"),
            "go to the lab"
        );
        assert_eq!(fixed("go to aisle a wait nah aisle b"), "go to aisle b");
        assert_eq!(
            fixed("can you make it to the lab"),
            "can you make it to the lab"
        );
    }

    #[test]
    fn no_that_is_no_repair_stays() {
        assert_eq!(
            fixed("if there is no cup go to the kitchen"),
            "if there is no cup go to the kitchen"
        );
        assert_eq!(
            fixed("when I say patrol, I mean go to the corridor"),
            "when i say patrol i mean go to the corridor"
        );
        assert_eq!(fixed("actually, go to the lab"), "actually go to the lab");
    }
}
