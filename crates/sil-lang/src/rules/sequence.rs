//! Splitting an utterance into the clauses of a sequence ("go to the lab,
//! then turn left and after that come back").

use super::lexer::Tok;
use super::words::starts_with;

// The vocabulary, from `lexicon/sequence.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/sequence.rs"));

/// Whether `w` starts a new action when it follows "and" or a comma: an
/// action verb ([`super::words::ACTION_VERBS`]) or one of the other
/// clause starts.
pub(crate) fn is_clause_start(w: &str) -> bool {
    super::words::ACTION_VERBS.contains(&w) || OTHER_CLAUSE_STARTS.contains(&w)
}

/// Ordinals that open a clause after a comma ("first go to the kitchen,
/// second the workshop"; "the second aisle" is a name).
pub(crate) const ORDINALS: &[&str] =
    &["second", "secondly", "third", "thirdly", "fourth", "lastly"];

/// The clauses of `toks`, in order; separators dropped, a question mark kept
/// at the end of its clause.
pub(crate) fn split(toks: &[Tok]) -> Vec<&[Tok]> {
    let mut out = Vec::new();
    let mut start = 0;
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        match t {
            Tok::Punct(c @ ('?' | ';' | '.' | '!' | ':')) => {
                let end = if *c == '?' { i + 1 } else { i };
                out.push(&toks[start..end]);
                i += 1;
                start = i;
                continue;
            }
            Tok::Punct(',') => {
                let next = toks.get(i + 1);
                if next
                    .and_then(Tok::word)
                    .is_some_and(|w| ORDINALS.contains(&w))
                {
                    out.push(&toks[start..i]);
                    i += 2;
                    start = i;
                    continue;
                }
                let starts_clause = next.and_then(Tok::word).is_some_and(is_clause_start)
                    || SEPARATORS.iter().any(|s| starts_with(&toks[i + 1..], s))
                    || next.is_some_and(|n| n.is("and"));
                if starts_clause {
                    out.push(&toks[start..i]);
                    i += 1;
                    start = i;
                    continue;
                }
            }
            _ => {}
        }
        if let Some(sep) = SEPARATORS.iter().find(|s| starts_with(&toks[i..], s)) {
            out.push(&toks[start..i]);
            i += sep.len();
            start = i;
            continue;
        }
        if t.is("and") {
            let next = toks.get(i + 1).and_then(Tok::word);
            let back_up = next == Some("back") && toks.get(i + 2).is_some_and(|t| t.is("up"));
            if next.is_some_and(is_clause_start) || back_up {
                out.push(&toks[start..i]);
                i += 1;
                start = i;
                continue;
            }
        }
        i += 1;
    }
    out.push(&toks[start..]);
    out.into_iter()
        .filter(|c| c.iter().any(|t| !matches!(t, Tok::Punct(_))))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::lexer::{tokenize, words, Lexicon};
    use super::*;

    fn clauses(s: &str) -> Vec<String> {
        let toks = tokenize(s, &Lexicon::new([]));
        split(&toks).into_iter().map(words).collect()
    }

    #[test]
    fn sequences_split_at_their_markers() {
        assert_eq!(
            clauses("go to the lab, then turn left and after that come back"),
            ["go to the lab", "turn left", "come back"]
        );
        assert_eq!(
            clauses("go there and return here"),
            ["go there", "return here"]
        );
        assert_eq!(
            clauses("navigate between the corridor and the kitchen"),
            ["navigate between the corridor and the kitchen"]
        );
        assert_eq!(
            clauses("go to the kitchen and back"),
            ["go to the kitchen and back"]
        );
        assert_eq!(
            clauses("move forward 2 m. Turn right."),
            ["move forward 2 m", "turn right"]
        );
        assert_eq!(
            clauses("first move forward, then turn left, finally stop"),
            ["first move forward", "turn left", "stop"]
        );
    }
}
