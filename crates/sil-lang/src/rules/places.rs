//! Place phrases: world names and aliases with fuzzy matching, "here" and
//! "the start", and deictic references ("there", "that room") resolved from
//! the dialogue into scored alternatives.

use super::lexer::{words, Tok};
use super::words::{starts_with, trim_leading, trim_trailing, LEADERS};
use crate::Context;
use sil_core::names::{normalize_name, rank_names};
use sil_core::plan::PlaceRef;

/// Lowest name similarity that still counts as a candidate.
pub(crate) const MIN_NAME_SCORE: f64 = 0.5;
/// Sharpness of the preference for better name matches: a candidate's
/// weight is exp(SHARPNESS · (score − 1)).
const SHARPNESS: f64 = 20.0;
/// How far below the best fuzzy match a candidate may score and still count.
const FUZZY_SPREAD: f64 = 0.15;
/// The score "I could not tell" competes with when no name matches exactly:
/// a typo scoring 0.95 wins clearly, a distant match (0.7) loses.
const UNRESOLVED_SCORE: f64 = 0.8;
/// How much each older dialogue referent counts against the newer one.
const RECENCY: f64 = 0.5;
/// Weight of referents from earlier turns once this utterance named a place.
const OLDER: f64 = 0.25;
/// Weight of "none of those" beside dialogue referents for a deictic word.
const DEICTIC_OPEN: f64 = 0.35;

// The vocabulary, from `lexicon/places.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/places.rs"));

/// Dialogue referents: places mentioned or visited, most recent first.
#[derive(Debug, Clone, Default)]
pub(crate) struct Referents {
    recent: Vec<String>,
    visited: Vec<String>,
    current: Option<String>,
    /// Places named in this utterance (never excluded as "where the robot is").
    fresh: Vec<String>,
    /// Whether an earlier clause of this utterance moves the robot.
    pub(crate) moved: bool,
}

impl Referents {
    pub(crate) fn of(ctx: &Context) -> Self {
        Self {
            recent: ctx.recent_places.clone(),
            visited: ctx.visited_places.clone(),
            current: ctx.current_place.clone(),
            fresh: Vec::new(),
            moved: false,
        }
    }

    /// The newest referent, if any.
    pub(crate) fn latest(&self) -> Option<&str> {
        self.recent.first().map(String::as_str)
    }

    /// A place named in this utterance becomes the newest referent.
    pub(crate) fn mention(&mut self, key: &str) {
        self.recent.retain(|k| k != key);
        self.recent.insert(0, key.to_string());
        self.fresh.push(key.to_string());
    }

    /// Referents a deictic word may mean, with weights: places named in this
    /// utterance first, then older ones (a quarter as likely), newest first
    /// within each; never the place the robot is in unless just named
    /// (nobody says "go there" of where the robot stands).
    fn candidates(&self) -> Vec<(&str, f64)> {
        let fresh = |k: &str| self.fresh.iter().any(|f| f == k);
        let mut out: Vec<(&str, f64)> = Vec::new();
        for pass_fresh in [true, false] {
            let factor = if pass_fresh { 1.0 } else { OLDER };
            let n = out.len();
            for k in self.recent.iter().map(String::as_str) {
                if fresh(k) == pass_fresh && (pass_fresh || self.current.as_deref() != Some(k)) {
                    let i = (out.len() - n) as i32;
                    out.push((k, factor * RECENCY.powi(i)));
                }
            }
        }
        if out.first().is_some_and(|(k, _)| !fresh(k)) {
            // Only older referents: they count fully.
            for o in &mut out {
                o.1 /= OLDER;
            }
        }
        out
    }
}

fn matches_exactly(toks: &[Tok], table: &[&[&str]]) -> bool {
    table
        .iter()
        .any(|p| p.len() == toks.len() && starts_with(toks, p))
}

/// The noun phrase of a place: leading articles/prepositions and trailing
/// punctuation removed, and a last word that orders or times the trip
/// ("the kitchenette first", "the lab now").
pub(crate) fn phrase(toks: &[Tok]) -> &[Tok] {
    trim_trailing(
        trim_leading(toks, LEADERS),
        &["please", "again", "now", "first"],
    )
}

/// Whether a phrase names one of the world's places well: its best
/// candidate is a place, far likelier than "I could not tell".
pub(crate) fn names_a_place(toks: &[Tok], ctx: &Context) -> bool {
    let said = said(toks);
    !said.is_empty()
        && named(&said, ctx).first().is_some_and(|(to, w)| {
            matches!(to, PlaceRef::Named { .. }) && *w > 5.0 * weight(UNRESOLVED_SCORE)
        })
}

/// Whether some run of up to four of `words` is a whole name of one of the
/// world's places ("the kids are in class" names no "Art Class").
pub(crate) fn mentions_place(words: &[&str], ctx: &Context) -> bool {
    (1..=4.min(words.len())).any(|n| words.windows(n).any(|w| is_exact_place(&w.join(" "), ctx)))
}

/// The words of a place phrase ([`phrase`]), as one string.
pub(crate) fn said(toks: &[Tok]) -> String {
    words(phrase(toks))
}

/// Whether the phrase is deictic ("there", "that room").
pub(crate) fn is_deictic(toks: &[Tok]) -> bool {
    matches_exactly(phrase(toks), DEICTIC) || matches_exactly(toks, DEICTIC)
}

/// What a place phrase may mean, with weights (unnormalised), best first.
/// Empty when `toks` holds no words.
pub(crate) fn resolve(toks: &[Tok], ctx: &Context, refs: &Referents) -> Vec<(PlaceRef, f64)> {
    let p = phrase(toks);
    if p.is_empty() {
        return Vec::new();
    }
    if matches_exactly(p, HERE) || matches_exactly(toks, HERE) {
        return vec![(PlaceRef::TurnStart, 1.0)];
    }
    let said = words(p);
    if matches_exactly(p, START) || matches_exactly(toks, START) {
        // The world's own "home" or "charging station" comes first; "the
        // start" is the fallback when the world has no place of that name.
        if is_exact_place(&said, ctx) {
            return named(&said, ctx);
        }
        return vec![(PlaceRef::SessionStart, 1.0)];
    }
    // "back home", "back to the lab": where to go back to.
    if p.len() > 1 && p[0].is("back") && !is_deictic(toks) {
        return resolve(&p[1..], ctx, refs);
    }
    if matches_exactly(p, LAST_VISITED) || matches_exactly(toks, LAST_VISITED) {
        return match refs.visited.first().or(refs.recent.first()) {
            Some(k) => vec![(PlaceRef::Named { name: k.clone() }, 1.0)],
            None => vec![(PlaceRef::Unresolved { phrase: said }, 1.0)],
        };
    }
    if is_deictic(toks) {
        // "… then go back there": back is where the robot is not by then.
        let back = toks.iter().any(|t| t.is("back")) && refs.moved;
        let skip = usize::from(back && refs.recent.first().is_some_and(|k| refs.fresh.contains(k)));
        let mut out: Vec<(PlaceRef, f64)> = refs
            .candidates()
            .into_iter()
            .skip(skip)
            .take(3)
            .map(|(k, w)| {
                (
                    PlaceRef::Named {
                        name: k.to_string(),
                    },
                    w,
                )
            })
            .collect();
        let open = match out.first() {
            None => 1.0,
            Some((PlaceRef::Named { name }, _)) if refs.fresh.contains(name) => DEICTIC_OPEN / 3.0,
            Some(_) => DEICTIC_OPEN,
        };
        out.push((PlaceRef::Unresolved { phrase: said }, open));
        return out;
    }
    named(&said, ctx)
}

/// Candidates for a spoken name among the context's places: every exact
/// match (several when the name is shared, like a room type); otherwise the
/// close fuzzy matches and "unresolved", weighted by exp(SHARPNESS · (score − 1))
/// with "unresolved" scored [`UNRESOLVED_SCORE`].
pub(crate) fn named(said: &str, ctx: &Context) -> Vec<(PlaceRef, f64)> {
    if let Some(key) = named_another_way(said, ctx) {
        return vec![(PlaceRef::Named { name: key }, 1.0)];
    }
    let entries = ctx.places.iter().map(|p| {
        let names: Vec<&str> = p.names().chain(p.room_type.as_deref()).collect();
        (p.key.as_str(), names)
    });
    let ranked = rank_names(entries, said, MIN_NAME_SCORE);
    let best = ranked.first().map(|m| m.score).unwrap_or(0.0);
    let floor = if best >= 1.0 {
        1.0
    } else {
        best - FUZZY_SPREAD
    };
    let mut out: Vec<(PlaceRef, f64)> = ranked
        .iter()
        .filter(|m| m.score >= floor)
        .take(6)
        .map(|m| {
            (
                PlaceRef::Named {
                    name: m.key.clone(),
                },
                weight(m.score),
            )
        })
        .collect();
    if best < 1.0 {
        let phrase: String = sil_core::plan::clip_text(said);
        out.push((PlaceRef::Unresolved { phrase }, weight(UNRESOLVED_SCORE)));
    }
    out
}

/// The one place a name that is no exact name of the world says another
/// way: its number alone ("go to 206" in a world with one "Room 206"), a
/// name with a room word after it ("the ladies room" for "Ladies"), "the
/// room of professor Kim" for "Kim's room", and a room word after words
/// that only one place's names hold ("Kim's room" for "Prof. Kim's Lab").
/// `None` when no such place is one of a kind.
pub(crate) fn named_another_way(said: &str, ctx: &Context) -> Option<String> {
    // Only a number alone, an "of" or a room word at the end can say a
    // name another way (checked first: grounding asks of every window).
    let words: Vec<&str> = said.split_whitespace().collect();
    let may = match words.as_slice() {
        [one] => one.starts_with(|c: char| c.is_ascii_digit()),
        [.., last] => words.contains(&"of") || ROOM_HEADS.contains(last),
        [] => false,
    };
    if !may {
        return None;
    }
    let q = normalize_name(said);
    if q.is_empty() || is_exact_place(&q, ctx) {
        return None;
    }
    let mut ws: Vec<&str> = q.split(' ').collect();
    // "room of professor kim": "professor kim room".
    if let Some(of) = ws.iter().position(|w| *w == "of") {
        if of > 0 && of + 1 < ws.len() {
            let inverted = [&ws[of + 1..], &ws[..of]].concat().join(" ");
            return named_another_way(&inverted, ctx)
                .or_else(|| is_exact_place(&inverted, ctx).then(|| only_place(&inverted, ctx))?);
        }
    }
    let names_of = |p: &crate::PlaceInfo| -> Vec<String> {
        p.names()
            .chain(p.room_type.as_deref())
            .chain(std::iter::once(p.key.as_str()))
            .map(normalize_name)
            .collect()
    };
    let one = |hit: &dyn Fn(&[String]) -> bool| -> Option<String> {
        let mut found = ctx.places.iter().filter(|p| hit(&names_of(p)));
        let first = found.next()?;
        found.next().is_none().then(|| first.key.clone())
    };
    let number = ws.len() == 1 && ws[0].starts_with(|c: char| c.is_ascii_digit());
    if number {
        return one(&|names| names.iter().any(|n| n.split(' ').any(|w| w == ws[0])));
    }
    if ws.len() > 1 && ROOM_HEADS.contains(ws.last()?) {
        ws.pop();
        let rest = ws.join(" ");
        if is_exact_place(&rest, ctx) {
            return only_place(&rest, ctx);
        }
        return one(&|names| {
            ws.iter()
                .all(|w| names.iter().any(|n| n.split(' ').any(|x| x == *w)))
        });
    }
    None
}

/// The key of the one place an exact name names (`None` when it is shared).
fn only_place(said: &str, ctx: &Context) -> Option<String> {
    let q = normalize_name(said);
    let mut found = ctx.places.iter().filter(|p| {
        p.names()
            .chain(p.room_type.as_deref())
            .any(|n| sil_core::names::same_name(&normalize_name(n), &q))
    });
    let first = found.next()?;
    found.next().is_none().then(|| first.key.clone())
}

fn weight(score: f64) -> f64 {
    (SHARPNESS * (score - 1.0)).exp()
}

/// Whether a phrase names a known place well (an exact match after normalisation).
pub(crate) fn is_exact_place(said: &str, ctx: &Context) -> bool {
    let q = normalize_name(said);
    ctx.places.iter().any(|p| {
        p.names()
            .any(|n| sil_core::names::same_name(&normalize_name(n), &q))
    })
}
