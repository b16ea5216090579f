//! Slots: the parts of a clause that a plan takes as values (a place, a
//! distance, an angle, a side, an object, a taught phrase, a bare number),
//! found through the world's and the session's names and the lexer's
//! numbers and units. A clause is *delexicalised* by writing each slot as
//! one fixed filler, so that "head over to the loading bay" and "head over
//! to the kitchen" embed alike and the plan's values come from the words,
//! never from the exemplar.

use crate::rules::lexer::{self, Tok};
use crate::rules::objects::COMMON_OBJECTS;
use crate::Context;
use serde::{Deserialize, Serialize};
use sil_core::names::normalize_name;
use sil_core::plan::{PlaceRef, Side};
use std::collections::HashMap;

/// Longest name, in tokens, looked for.
const MAX_NAME_TOKENS: usize = 6;

/// What kind of value a slot holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlotKind {
    /// A place of the world (`{place}`).
    Place,
    /// A distance with its unit, in metres (`{distance}`).
    Distance,
    /// An angle in degrees (`{angle}`).
    Angle,
    /// A number without a unit (`{number}`); it may stand for a distance in
    /// metres or an angle in degrees where the exemplar wants one.
    Number,
    /// Left or right (`{side}`).
    Side,
    /// An object class (`{object}`).
    Object,
    /// A phrase the user taught (`{alias}`).
    Alias,
    /// A duration: no skill takes one, so a clause with one has no
    /// retrieval reading.
    Duration,
}

impl SlotKind {
    /// Every kind that an exemplar may name, by its marker word.
    pub const NAMED: [(SlotKind, &'static str); 7] = [
        (SlotKind::Place, "place"),
        (SlotKind::Distance, "distance"),
        (SlotKind::Angle, "angle"),
        (SlotKind::Number, "number"),
        (SlotKind::Side, "side"),
        (SlotKind::Object, "object"),
        (SlotKind::Alias, "alias"),
    ];

    /// The marker word of the kind (`place` in `{place}`).
    pub fn marker(self) -> &'static str {
        Self::NAMED
            .iter()
            .find(|(k, _)| *k == self)
            .map_or("duration", |(_, m)| m)
    }

    /// The kind of a marker word.
    pub fn of_marker(word: &str) -> Option<SlotKind> {
        Self::NAMED
            .iter()
            .find(|(_, m)| *m == word)
            .map(|(k, _)| *k)
    }

    /// The words a slot of this kind is written as in a delexicalised
    /// clause: one fixed, ordinary phrase per kind.
    pub fn filler(self) -> &'static str {
        match self {
            SlotKind::Place => "the room",
            SlotKind::Distance => "two meters",
            SlotKind::Angle => "ninety degrees",
            SlotKind::Number => "two",
            SlotKind::Side => "left",
            SlotKind::Object => "the object",
            SlotKind::Alias => "the routine",
            SlotKind::Duration => "ten seconds",
        }
    }
}

/// A slot's value, as the plan takes it.
#[derive(Debug, Clone, PartialEq)]
pub enum SlotValue {
    /// A place: a key of the world, or the words when several places share them.
    Place(PlaceRef),
    /// Metres, degrees, or a bare number.
    Number(f64),
    /// A side.
    Side(Side),
    /// An object class or a taught phrase, as the world or session names it.
    Text(String),
}

/// One slot found in a clause.
#[derive(Debug, Clone, PartialEq)]
pub struct Slot {
    /// Its kind.
    pub kind: SlotKind,
    /// Its value.
    pub value: SlotValue,
}

/// One piece of a delexicalised clause: a word as read, or a slot.
#[derive(Debug, Clone, PartialEq)]
pub enum Piece {
    /// A word (or a quoted phrase).
    Word(String),
    /// A slot, written as its kind's filler.
    Slot(Slot),
}

/// A clause with its slots written as fillers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Delexicalised {
    /// The pieces, in the order said.
    pub pieces: Vec<Piece>,
    /// The clause's words with every slot as its kind's filler.
    pub text: String,
    /// The slots, in the order said.
    pub slots: Vec<Slot>,
    /// Whether any word besides the slots is left (a clause of only a name
    /// is no command).
    pub has_words: bool,
}

impl Delexicalised {
    /// A clause of `pieces`.
    pub fn of(pieces: Vec<Piece>) -> Self {
        let text = pieces
            .iter()
            .map(|p| match p {
                Piece::Word(w) => w.as_str(),
                Piece::Slot(s) => s.kind.filler(),
            })
            .collect::<Vec<_>>()
            .join(" ");
        let slots = pieces
            .iter()
            .filter_map(|p| match p {
                Piece::Slot(s) => Some(s.clone()),
                Piece::Word(_) => None,
            })
            .collect();
        let has_words = pieces.iter().any(|p| matches!(p, Piece::Word(_)));
        Self {
            pieces,
            text,
            slots,
            has_words,
        }
    }

    /// The words besides the slots.
    pub fn words(&self) -> impl Iterator<Item = &str> {
        self.pieces.iter().filter_map(|p| match p {
            Piece::Word(w) => Some(w.as_str()),
            Piece::Slot(_) => None,
        })
    }
}

/// The names slots are found by: the world's places, the known objects,
/// the taught phrases.
pub struct Names<'a> {
    /// Every normalised place name with the keys of the places it names.
    places: HashMap<String, Vec<&'a str>>,
    /// Every normalised object name with the class it names.
    objects: HashMap<String, String>,
    aliases: Vec<(Vec<String>, &'a str)>,
}

impl<'a> Names<'a> {
    /// The names of `ctx`.
    pub fn of(ctx: &'a Context) -> Self {
        let mut places: HashMap<String, Vec<&str>> = HashMap::new();
        for p in &ctx.places {
            for n in p.names().chain(p.room_type.as_deref()) {
                let keys = places.entry(normalize_name(n)).or_default();
                if !keys.contains(&p.key.as_str()) {
                    keys.push(&p.key);
                }
            }
        }
        let mut objects: HashMap<String, String> = ctx
            .objects
            .iter()
            .map(String::as_str)
            .chain(COMMON_OBJECTS.iter().copied())
            .map(|o| (normalize_name(o), normalize_name(o)))
            .collect();
        for a in &ctx.object_aliases {
            objects.insert(normalize_name(&a.phrase), normalize_name(&a.class));
        }
        let aliases = ctx
            .aliases
            .iter()
            .map(|a| (words_of(&a.phrase), a.phrase.as_str()))
            .filter(|(w, _)| !w.is_empty())
            .collect();
        Self {
            places,
            objects,
            aliases,
        }
    }

    /// The place `said` names exactly: the one place with that name, or an
    /// unresolved reference when several share it (a room type).
    fn place(&self, said: &str) -> Option<PlaceRef> {
        let q = normalize_name(said);
        if q.is_empty() {
            return None;
        }
        match self.places.get(&q).map(Vec::as_slice).unwrap_or_default() {
            [] => None,
            [one] => Some(PlaceRef::Named {
                name: (*one).to_string(),
            }),
            _ => Some(PlaceRef::Unresolved {
                phrase: sil_core::plan::clip_text(said),
            }),
        }
    }

    fn object(&self, said: &str) -> Option<String> {
        let q = normalize_name(said);
        let singular = q.strip_suffix('s').unwrap_or(&q);
        let found = [q.as_str(), singular]
            .into_iter()
            .find_map(|o| self.objects.get(o).cloned());
        found
    }
}

/// The lower-case words of a phrase, through the lexer (numbers as digits).
fn words_of(phrase: &str) -> Vec<String> {
    lexer::tokenize(phrase, &lexer::Lexicon::new([]))
        .iter()
        .filter(|t| !matches!(t, Tok::Punct(_)))
        .map(Tok::text)
        .collect()
}

fn side_of(w: &str) -> Option<Side> {
    match w {
        "left" | "counterclockwise" | "anticlockwise" => Some(Side::Left),
        "right" | "clockwise" => Some(Side::Right),
        _ => None,
    }
}

/// A name starting at `toks[i]`: the longest span that names a taught
/// phrase, a place or an object, with its slot and length.
fn name_at(toks: &[Tok], i: usize, names: &Names<'_>) -> Option<(Slot, usize)> {
    let most = MAX_NAME_TOKENS.min(toks.len() - i);
    for (words, phrase) in &names.aliases {
        let n = words.len();
        if n <= toks.len() - i
            && toks[i..i + n]
                .iter()
                .zip(words)
                .all(|(t, w)| t.text() == *w)
        {
            let slot = Slot {
                kind: SlotKind::Alias,
                value: SlotValue::Text((*phrase).to_string()),
            };
            return Some((slot, n));
        }
    }
    for n in (1..=most).rev() {
        let span = &toks[i..i + n];
        if span.iter().any(|t| matches!(t, Tok::Punct(_))) {
            continue;
        }
        let said = lexer::words(span);
        if let Some(place) = names.place(&said) {
            let slot = Slot {
                kind: SlotKind::Place,
                value: SlotValue::Place(place),
            };
            return Some((slot, n));
        }
        if let Some(object) = names.object(&said) {
            let slot = Slot {
                kind: SlotKind::Object,
                value: SlotValue::Text(object),
            };
            return Some((slot, n));
        }
    }
    None
}

/// A number starting at `toks[i]` with the unit after it: the slot and how
/// many tokens it takes.
fn amount_at(toks: &[Tok], i: usize) -> Option<(Slot, usize)> {
    let v = toks[i].num()?;
    let unit = toks.get(i + 1).and_then(Tok::word);
    let (kind, value, n) = match unit {
        Some(u) if lexer::distance_unit(u).is_some() => {
            (SlotKind::Distance, v * lexer::distance_unit(u)?, 2)
        }
        Some(u) if lexer::angle_unit(u) => (SlotKind::Angle, v, 2),
        Some(u) if lexer::time_unit(u).is_some() => (SlotKind::Duration, v, 2),
        _ => (SlotKind::Number, v, 1),
    };
    let slot = Slot {
        kind,
        value: SlotValue::Number(value),
    };
    Some((slot, n))
}

/// `toks` delexicalised against `names`. Articles before a name go with it
/// ("the kitchen" → "the room").
pub fn delexicalise(toks: &[Tok], names: &Names<'_>) -> Delexicalised {
    let mut pieces = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        let article = t.is("the") || t.is("a") || t.is("an") || t.is("my") || t.is("your");
        let found = amount_at(toks, i)
            .or_else(|| name_at(toks, i, names))
            .or_else(|| {
                // "the kitchen": the article goes with the name.
                let (s, n) = if article && i + 1 < toks.len() {
                    name_at(toks, i + 1, names)?
                } else {
                    return None;
                };
                Some((s, n + 1))
            })
            .or_else(|| {
                // "right now", "right there": no side.
                let not_side = toks
                    .get(i + 1)
                    .and_then(Tok::word)
                    .is_some_and(|w| NOT_A_SIDE_AFTER_RIGHT.contains(&w));
                let side = side_of(t.word()?).filter(|_| !(t.is("right") && not_side))?;
                let slot = Slot {
                    kind: SlotKind::Side,
                    value: SlotValue::Side(side),
                };
                Some((slot, 1))
            });
        match found {
            Some((slot, n)) => {
                pieces.push(Piece::Slot(slot));
                i += n;
            }
            None => {
                match t {
                    Tok::Punct(_) => {}
                    Tok::Quoted(q) => pieces.push(Piece::Word(format!("\"{q}\""))),
                    other => pieces.push(Piece::Word(other.text())),
                }
                i += 1;
            }
        }
    }
    Delexicalised::of(pieces)
}

/// Words after which "right" means "immediately", not a side.
const NOT_A_SIDE_AFTER_RIGHT: &[&str] = &[
    "now", "away", "there", "here", "then", "after", "before", "behind",
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Context, PlaceInfo};

    fn ctx() -> Context {
        let place = |key: &str, name: &str, aliases: &[&str], room: &str| PlaceInfo {
            key: key.into(),
            display_name: name.into(),
            aliases: aliases.iter().map(|a| a.to_string()).collect(),
            room_type: Some(room.into()),
        };
        Context::with_places(vec![
            place("loading_bay", "Loading Bay", &["dock two"], "bay"),
            place("office_a", "Office A", &[], "office"),
            place("office_b", "Office B", &[], "office"),
        ])
    }

    fn delex(s: &str) -> Delexicalised {
        let c = ctx();
        let toks = lexer::tokenize(s, &crate::rules::lexicon(&c));
        delexicalise(&toks, &Names::of(&c))
    }

    #[test]
    fn names_numbers_and_sides_become_fillers() {
        let d = delex("head over to the loading bay");
        assert_eq!(d.text, "head over to the room");
        assert_eq!(
            d.slots[0].value,
            SlotValue::Place(PlaceRef::Named {
                name: "loading_bay".into()
            })
        );
        let d = delex("turn right forty five degrees then go 3 feet");
        assert_eq!(d.text, "turn left ninety degrees then go two meters");
        let kinds: Vec<SlotKind> = d.slots.iter().map(|s| s.kind).collect();
        assert_eq!(kinds, [SlotKind::Side, SlotKind::Angle, SlotKind::Distance]);
        assert_eq!(d.slots[2].value, SlotValue::Number(3.0 * 0.3048));
        let d = delex("go near the chairs");
        assert_eq!(d.text, "go near the object");
    }

    #[test]
    fn a_name_several_places_share_stays_unresolved() {
        let d = delex("go to the office");
        assert!(matches!(
            d.slots[0].value,
            SlotValue::Place(PlaceRef::Unresolved { .. })
        ));
        let d = delex("go to office b");
        assert_eq!(
            d.slots[0].value,
            SlotValue::Place(PlaceRef::Named {
                name: "office_b".into()
            })
        );
    }
}
