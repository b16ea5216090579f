//! Object phrases ("the red chair", "a coffee machine", "cups").

use super::lexer::{words, Tok};
use super::words::{trim_leading, trim_trailing, LEADERS};
use crate::Context;
use sil_core::names::{name_similarity, normalize_name};

// The vocabulary, from `lexicon/objects.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/objects.rs"));

/// The noun phrase of an object, articles, adjectives and trailing words dropped.
pub(crate) fn object_phrase(toks: &[Tok]) -> String {
    let mut lead: Vec<&str> = LEADERS.to_vec();
    lead.extend_from_slice(ADJECTIVES);
    let p = trim_trailing(
        trim_leading(toks, &lead),
        &[
            "please",
            "again",
            "now",
            "there",
            "anywhere",
            "somewhere",
            "yet",
            "today",
            "all",
        ],
    );
    words(p)
}

/// The singular of a simple English plural ("cups" → "cup", "benches" → "bench").
pub(crate) fn singular(w: &str) -> String {
    if let Some(stem) = w.strip_suffix("ies") {
        return format!("{stem}y");
    }
    for suffix in ["ches", "shes", "xes", "ses"] {
        if let Some(stem) = w.strip_suffix(suffix) {
            return format!("{stem}{}", &suffix[..suffix.len() - 2]);
        }
    }
    match w.strip_suffix('s') {
        Some(stem) if !w.ends_with("ss") && stem.len() >= 2 => stem.to_string(),
        _ => w.to_string(),
    }
}

/// The object class `said` is the person's learned name for
/// (`ctx.object_aliases`), compared without articles, adjectives and plurals.
pub(crate) fn learned_class(said: &str, ctx: &Context) -> Option<String> {
    let bare = |phrase: &str| -> String {
        normalize_name(phrase)
            .split(' ')
            .filter(|w| !ADJECTIVES.contains(w) && !LEADERS.contains(w))
            .map(singular)
            .collect::<Vec<_>>()
            .join(" ")
    };
    let want = bare(said);
    if want.is_empty() {
        return None;
    }
    ctx.object_aliases
        .iter()
        .find(|a| bare(&a.phrase) == want)
        .map(|a| a.class.clone())
}

/// The object class `said` names: the person's learned name for one
/// (`ctx.object_aliases`), one the robot knows of (`ctx.objects`) or a
/// common one, matched after normalisation, singular form and small typos.
pub fn object_class(said: &str, ctx: &Context) -> Option<String> {
    let q = normalize_name(said);
    if q.is_empty() {
        return None;
    }
    if let Some(class) = learned_class(said, ctx) {
        return Some(class);
    }
    let q1: String = q.split(' ').map(singular).collect::<Vec<_>>().join(" ");
    let known = ctx
        .objects
        .iter()
        .map(String::as_str)
        .chain(COMMON_OBJECTS.iter().copied());
    let mut best: Option<(f64, String)> = None;
    for name in known {
        let n = normalize_name(name);
        let s = name_similarity(&q1, &n).max(name_similarity(&q, &n));
        if s >= 0.9 && best.as_ref().is_none_or(|(b, _)| s > *b) {
            best = Some((s, name.replace(' ', "_")));
        }
    }
    best.map(|(_, n)| n)
}
