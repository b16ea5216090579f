//! Small matchers over token slices used by every grammar module.

use super::lexer::Tok;

/// Whether `toks` begins with the words `ws`.
pub(crate) fn starts_with(toks: &[Tok], ws: &[&str]) -> bool {
    toks.len() >= ws.len() && toks.iter().zip(ws).all(|(t, w)| t.is(w))
}

/// The index of the first occurrence of the word sequence `ws`.
pub(crate) fn find(toks: &[Tok], ws: &[&str]) -> Option<usize> {
    if ws.is_empty() || toks.len() < ws.len() {
        return None;
    }
    (0..=toks.len() - ws.len()).find(|&i| starts_with(&toks[i..], ws))
}

/// Whether the word sequence `ws` occurs in `toks`.
pub(crate) fn has(toks: &[Tok], ws: &[&str]) -> bool {
    find(toks, ws).is_some()
}

/// Whether any of the single words `ws` occurs.
pub(crate) fn has_any(toks: &[Tok], ws: &[&str]) -> bool {
    toks.iter()
        .any(|t| t.word().is_some_and(|w| ws.contains(&w)))
}

/// `toks` without leading words found in `ws` (repeatedly).
pub(crate) fn trim_leading<'a>(mut toks: &'a [Tok], ws: &[&str]) -> &'a [Tok] {
    while let Some(first) = toks.first() {
        if first.word().is_some_and(|w| ws.contains(&w)) || matches!(first, Tok::Punct(_)) {
            toks = &toks[1..];
        } else {
            break;
        }
    }
    toks
}

/// `toks` without trailing words found in `ws` or punctuation (repeatedly).
pub(crate) fn trim_trailing<'a>(mut toks: &'a [Tok], ws: &[&str]) -> &'a [Tok] {
    while let Some(last) = toks.last() {
        if last.word().is_some_and(|w| ws.contains(&w)) || matches!(last, Tok::Punct(_)) {
            toks = &toks[..toks.len() - 1];
        } else {
            break;
        }
    }
    toks
}

/// Removes the first occurrence of the word sequence `ws`; whether it did.
pub(crate) fn remove(toks: &mut Vec<Tok>, ws: &[&str]) -> bool {
    match find(toks, ws) {
        Some(i) => {
            toks.drain(i..i + ws.len());
            true
        }
        None => false,
    }
}

// The vocabulary, from `lexicon/words.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/words.rs"));
