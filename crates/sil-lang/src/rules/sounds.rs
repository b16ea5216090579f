//! The world's names heard through a speech recogniser's errors, put back
//! by how they sound (Double Metaphone, from the `rphonetic` crate):
//!
//! 1. **Split words**: two words that, said together, sound like a name of
//!    one word — "bake ery", "stare well", "chap pel", "kitchen net" for
//!    the bakery, the stairwell, the chapel, the kitchenette. The first is
//!    no verb of the robot's, function word or number ("go to" is never a
//!    place).
//! 2. **A word of a name misheard beside the rest of it**: "server rum",
//!    "loading doc", "dining haul", "isle seven" for the server room, the
//!    loading dock, the dining hall, aisle 7 — the other word of the name
//!    stands next to it (a number for a numbered name).
//! 3. **An unknown word that sounds like a word of a name**: "meating" for
//!    "meeting" (a word that is neither English nor the grammar's).
//!
//! A real word is only ever replaced by a word the world needs, and only
//! where the name it completes is said around it (rules 1 and 2).

use super::lexer::Tok;
use rphonetic::{DoubleMetaphone, Encoder};
use std::sync::OnceLock;

/// The primary Double Metaphone code of `w` (up to 8 sounds); empty for a
/// word that is not all ASCII letters (the encoder is for English spelling,
/// and slices its input by bytes).
fn code(w: &str) -> String {
    if w.is_empty() || !w.chars().all(|c| c.is_ascii_alphabetic()) {
        return String::new();
    }
    static ENCODER: OnceLock<DoubleMetaphone> = OnceLock::new();
    ENCODER
        .get_or_init(|| DoubleMetaphone::new(Some(8)))
        .encode(w)
}

/// Whether `said` (with its [`code`]) sounds like `name` (with its code),
/// is another word and is spelled nearly like it: codes of at least two
/// sounds ("a" and "eh" match nothing), and at most one edit per three
/// letters of the name, rounded up ("rum" is "room", "big" is no "PC").
fn sounds_like(said: &str, said_code: &str, name: &str, name_code: &str) -> bool {
    said != name
        && said_code.len() >= 2
        && said_code == name_code
        && strsim::damerau_levenshtein(said, name) <= name.chars().count().div_ceil(3)
}

/// Whether `w` is a number, in digits or words.
fn is_number(w: &str) -> bool {
    w.chars().all(|c| c.is_ascii_digit()) || crate::rules::lexer::is_number_word(w)
}

/// One name of the world: its words (lower case) and their [`code`]s.
#[derive(Debug, PartialEq)]
struct Name {
    words: Vec<String>,
    codes: Vec<String>,
}

/// The names of the world, for [`restore_names`]; each name's sounds are
/// encoded once, when it is added.
#[derive(Debug, Default)]
pub(crate) struct Names(Vec<Name>);

impl Names {
    /// Adds a name ("Server Room" → ["server", "room"]).
    pub(crate) fn add(&mut self, name: &str) {
        let words: Vec<String> = name
            .to_lowercase()
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| !w.is_empty() && *w != "s")
            .map(str::to_string)
            .collect();
        if !words.is_empty() && !self.0.iter().any(|n| n.words == words) {
            let codes = words.iter().map(|w| code(w)).collect();
            self.0.push(Name { words, codes });
        }
    }

    /// Whether `w` is a word of one of the names.
    pub(crate) fn has_word(&self, w: &str) -> bool {
        self.0.iter().flat_map(|n| &n.words).any(|n| n == w)
    }

    /// The one-word name two words said together sound like (rule 1).
    fn joined(&self, a: &str, b: &str) -> Option<&str> {
        let said = format!("{a}{b}");
        let said_code = code(&said);
        if said.len() < 5 || said_code.len() < 3 {
            return None;
        }
        self.0
            .iter()
            .filter(|n| n.words.len() == 1 && n.words[0] != a && n.words[0] != b)
            .find(|n| sounds_like(&said, &said_code, &n.words[0], &n.codes[0]))
            .map(|n| n.words[0].as_str())
    }

    /// The name word `a` or `b` was misheard for, beside the other word of
    /// the name (rule 2): (which of the two, the word).
    fn beside(&self, a: &str, b: &str) -> Option<(usize, &str)> {
        let (code_a, code_b) = (code(a), code(b));
        self.0.iter().find_map(|n| {
            (0..n.words.len().saturating_sub(1)).find_map(|j| {
                let (first, second) = (n.words[j].as_str(), n.words[j + 1].as_str());
                let numbered = second.chars().all(|c| c.is_ascii_digit()) && is_number(b);
                // A word of another name is said as meant ("the west ward").
                if a == first
                    && sounds_like(b, &code_b, second, &n.codes[j + 1])
                    && !is_number(b)
                    && !self.has_word(b)
                {
                    Some((1, second))
                } else if sounds_like(a, &code_a, first, &n.codes[j])
                    && (b == second || numbered)
                    && !self.has_word(a)
                {
                    Some((0, first))
                } else {
                    None
                }
            })
        })
    }

    /// The name word an unknown word sounds like (rule 3).
    fn alone(&self, w: &str) -> Option<&str> {
        if w.len() < 4 {
            return None;
        }
        let said_code = code(w);
        self.0.iter().find_map(|n| {
            n.words
                .iter()
                .zip(&n.codes)
                .find(|(word, c)| word.len() >= 4 && sounds_like(w, &said_code, word, c))
                .map(|(word, _)| word.as_str())
        })
    }
}

/// `toks` with the world's names put back where a recogniser misheard them
/// (see the module doc). `known` tells a word of the grammar or of English.
pub(crate) fn restore_names(toks: &mut Vec<Tok>, names: &Names, known: &dyn Fn(&str) -> bool) {
    if names.0.is_empty() {
        return;
    }
    // A verb of the robot's, a function word (no part of speech in
    // WordNet) or a number starts no name that was split.
    let grammar = |w: &str| {
        super::words::ACTION_VERBS.contains(&w)
            || is_number(w)
            || crate::english::lookup(w).is_some_and(|e| !e.in_dictionary())
    };
    let mut i = 0;
    while i < toks.len() {
        let a = toks[i].word().map(str::to_string);
        let b = toks.get(i + 1).and_then(Tok::word).map(str::to_string);
        if let (Some(a), Some(b)) = (a.as_deref(), b.as_deref()) {
            if !grammar(a) {
                if let Some(n) = names.joined(a, b) {
                    toks.splice(i..i + 2, [Tok::Word(n.to_string())]);
                    i += 1;
                    continue;
                }
            }
            if let Some((k, n)) = names.beside(a, b) {
                toks[i + k] = Tok::Word(n.to_string());
                i += 2;
                continue;
            }
        }
        if let Some(w) = a.as_deref().filter(|w| !known(w)) {
            if let Some(n) = names.alone(w) {
                toks[i] = Tok::Word(n.to_string());
            }
        }
        i += 1;
    }
}

/// A number word a transcriber split in two, put back by its sound: "nine
/// tee" is ninety, "four teen" fourteen. Only after a number word (so
/// "for tea" stays), never with a function word ("nine to five"), and only
/// into a tens or a teen.
pub(crate) fn restore_split_numbers(toks: &mut Vec<Tok>) {
    use sil_core::numbers::{TENS, UNITS};
    static WHOLE: OnceLock<Vec<(&str, String)>> = OnceLock::new();
    let whole = WHOLE.get_or_init(|| {
        TENS.iter()
            .chain(&UNITS[13..])
            .filter(|w| !w.is_empty())
            .map(|w| (*w, code(w)))
            .collect()
    });
    let mut i = 0;
    while i + 1 < toks.len() {
        let (Some(a), Some(b)) = (toks[i].word(), toks[i + 1].word()) else {
            i += 1;
            continue;
        };
        let said = format!("{a}{b}");
        let said_code = code(&said);
        // "nine to five" is a range: no function word, number or a word
        // that stands for one.
        let piece = b.len() <= 4
            && !is_number(b)
            && crate::rules::lexer::number_homophone(b).is_none()
            && crate::english::lookup(b).is_none_or(|e| e.in_dictionary());
        let joined = (sil_core::numbers::unit_value(a).is_some() && piece)
            .then(|| {
                whole
                    .iter()
                    .find(|(w, c)| *w == said || sounds_like(&said, &said_code, w, c))
            })
            .flatten();
        match joined {
            Some((w, _)) => {
                let w = (*w).to_string();
                toks.splice(i..i + 2, [Tok::Word(w)]);
            }
            None => i += 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_words_split_in_two_are_put_back() {
        let put_back = |s: &str| {
            let mut t: Vec<Tok> = s.split(' ').map(|w| Tok::Word(w.into())).collect();
            restore_split_numbers(&mut t);
            t.iter().filter_map(Tok::word).collect::<Vec<_>>().join(" ")
        };
        assert_eq!(
            put_back("turn right nine tee degrees"),
            "turn right ninety degrees"
        );
        assert_eq!(put_back("four teen meters"), "fourteen meters");
        assert_eq!(put_back("six tee"), "sixty");
        // Not after a word that is no number, nor into a unit's word.
        assert_eq!(put_back("go for tea"), "go for tea");
        assert_eq!(put_back("nine to five"), "nine to five");
    }

    fn heard(text: &str, names: &[&str]) -> String {
        let mut n = Names::default();
        for name in names {
            n.add(name);
        }
        let mut toks: Vec<Tok> = text.split(' ').map(|w| Tok::Word(w.into())).collect();
        let english = |w: &str| crate::english::lookup(w).is_some();
        restore_names(&mut toks, &n, &english);
        toks.iter()
            .filter_map(Tok::word)
            .collect::<Vec<_>>()
            .join(" ")
    }

    #[test]
    fn names_come_back_through_speech_errors() {
        let world = [
            "Bakery",
            "Stairwell",
            "Chapel",
            "Kitchenette",
            "Server Room",
            "Loading Dock",
            "Dining Hall",
            "Aisle 7",
            "Meeting Room",
        ];
        for (said, meant) in [
            ("go to the bake ery", "go to the bakery"),
            ("go to the stare well", "go to the stairwell"),
            ("go to the chap pel", "go to the chapel"),
            ("go to the kitchen net", "go to the kitchenette"),
            ("go to the server rum", "go to the server room"),
            ("go to the loading doc", "go to the loading dock"),
            ("go to the dining haul", "go to the dining hall"),
            ("go to isle seven", "go to aisle seven"),
            ("go to the meating room", "go to the meeting room"),
        ] {
            assert_eq!(heard(said, &world), meant, "{said}");
        }
    }

    #[test]
    fn words_of_other_scripts_are_left_alone() {
        assert_eq!(heard("名前MEANS room", &["Server Room"]), "名前MEANS room");
        assert_eq!(code("名前"), "");
    }

    #[test]
    fn real_words_stay_where_no_name_is_said() {
        let world = [
            "Server Room",
            "Loading Dock",
            "Gate",
            "Chapel",
            "Store",
            "PC Room",
        ];
        for said in [
            "stay where you are",
            "go to the west ward",
            "when I say tour",
            "let's call the auditorium the big room",
            "go to the room",
            "have a rum",
            "go to the kitchen",
            "go to the doc",
            "chap pel",
        ] {
            let want = if said == "chap pel" { "chapel" } else { said };
            assert_eq!(heard(said, &world), want, "{said}");
        }
    }
}
