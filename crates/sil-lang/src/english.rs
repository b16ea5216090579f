//! Word knowledge of English, from real sources rather than hand lists:
//! how often a word is used (the `wordfreq` data, Zipf scale) and how often
//! as each part of speech (WordNet 3.0's sense-tagged uses), read from
//! `lexicon/english.tsv` — the 40 000 commonest words, written by
//! `lexicon/make_english.py` from the wordfreq package and Debian's
//! `wordnet-base` (the script says how to rerun it).
//!
//! The parser asks it how much a word it could not read could change the
//! plan: a rare noun may name a thing ("the centrifuge"), a very common
//! word or one that is no noun ("first", "ya", "forth") names nothing the
//! robot could go to.

use std::collections::HashMap;
use std::sync::OnceLock;

/// The table, compiled in.
const TABLE: &str = include_str!("../lexicon/english.tsv");

/// What the table says of one word.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnglishWord {
    /// How often it is used, on the Zipf scale (log10 of uses per billion
    /// words: 7 is "the", 3 once per million).
    pub zipf: f32,
    /// Uses as noun, verb, adjective and adverb in WordNet's tagged texts,
    /// `None` for a part of speech it cannot be.
    pub uses: [Option<u32>; 4],
}

/// Index of the noun in [`EnglishWord::uses`].
const NOUN: usize = 0;
/// Index of the verb in [`EnglishWord::uses`].
const VERB: usize = 1;
/// Index of the adjective in [`EnglishWord::uses`].
const ADJECTIVE: usize = 2;

impl EnglishWord {
    /// The share of its uses as part of speech `k`, smoothed by one use per
    /// part it can be (a word WordNet knows only as a noun is all noun;
    /// one it does not know is none).
    fn share(&self, k: usize) -> f32 {
        let total: u32 = self.uses.iter().flatten().map(|c| c + 1).sum();
        match self.uses[k] {
            Some(c) if total > 0 => (c + 1) as f32 / total as f32,
            _ => 0.0,
        }
    }

    /// Whether the dictionary (WordNet) knows it as a noun, verb, adjective
    /// or adverb; a word it does not know is a function word, an
    /// interjection or a name ("the", "ya", "whoa").
    pub fn in_dictionary(&self) -> bool {
        self.uses.iter().any(Option::is_some)
    }

    /// The share of its uses as a noun.
    pub fn noun_share(&self) -> f32 {
        self.share(NOUN)
    }

    /// The share of its uses as a verb.
    pub fn verb_share(&self) -> f32 {
        self.share(VERB)
    }

    /// The share of its uses as an adjective.
    pub fn adjective_share(&self) -> f32 {
        self.share(ADJECTIVE)
    }

    /// How much the word tells, in [0, 1]: 0 for the commonest words (Zipf
    /// 6 and above: "know", "first", "very"), 1 for words used less than
    /// about three times per million (Zipf 3.5 and below).
    pub fn informativeness(&self) -> f32 {
        ((6.0 - self.zipf) / 2.5).clamp(0.0, 1.0)
    }
}

/// The table, parsed once.
fn table() -> &'static HashMap<&'static str, EnglishWord> {
    static WORDS: OnceLock<HashMap<&'static str, EnglishWord>> = OnceLock::new();
    WORDS.get_or_init(|| TABLE.lines().filter_map(parse_line).collect())
}

/// One line of the table (`word<TAB>zipf<TAB>n3 v40`); comments and bad
/// lines give nothing (the unit test checks there are none).
fn parse_line(line: &'static str) -> Option<(&'static str, EnglishWord)> {
    if line.starts_with('#') {
        return None;
    }
    let mut cols = line.split('\t');
    let (word, zipf, parts) = (cols.next()?, cols.next()?, cols.next()?);
    let zipf: f32 = zipf.parse().ok()?;
    let mut uses = [None; 4];
    if parts != "-" {
        for part in parts.split(' ') {
            let k = "nvar".find(part.get(..1)?)?;
            uses[k] = Some(part[1..].parse().ok()?);
        }
    }
    Some((word, EnglishWord { zipf, uses }))
}

/// What the table says of `word` (lower case), if it is among the commonest
/// 40 000 English words.
pub fn lookup(word: &str) -> Option<EnglishWord> {
    table().get(word).copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_line_of_the_table_reads() {
        let lines = TABLE.lines().filter(|l| !l.starts_with('#')).count();
        assert!(lines > 35_000, "{lines} words");
        assert_eq!(table().len(), lines, "a line of english.tsv does not parse");
    }

    #[test]
    fn common_words_tell_little_and_rare_nouns_much() {
        let know = lookup("know").unwrap();
        assert!(know.informativeness() < 0.1 && know.noun_share() < 0.01);
        assert!(know.verb_share() > 0.9);
        let centrifuge = lookup("centrifuge").unwrap();
        assert!(centrifuge.informativeness() > 0.9 && centrifuge.noun_share() > 0.2);
        // "forth" is an adverb far more than a noun (the river).
        assert!(lookup("forth").unwrap().noun_share() < 0.2);
        // An interjection is in the frequency list but no part of speech.
        let ya = lookup("ya").unwrap();
        assert_eq!((ya.noun_share(), ya.verb_share()), (0.0, 0.0));
        assert!(lookup("xqzvw").is_none());
    }
}
