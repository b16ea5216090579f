//! The human model (paper §III-C): exponential moving averages of each
//! utterance's style, and an explicit preference store with provenance.
//!
//! Style features of one utterance, each in [0, 1]:
//! - **verbosity**: words / 25, capped at 1 (a 25-word request is fully verbose);
//! - **formality**: 0.5 + 0.2 per politeness marker ("please", "could you",
//!   "would you", "kindly", "thank", …) − 0.2 per informal marker ("hey",
//!   "gonna", "wanna", "yo", "dude", "!!", …), clamped;
//! - **specificity**: 3 × (specific tokens / words), capped at 1, where
//!   specific tokens are numbers (digits or number words), units and
//!   directions — "move forward 1.5 m" is specific, "move a bit" is not.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Style features of one utterance.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Style {
    /// How many words, scaled to [0, 1].
    pub verbosity: f32,
    /// Politeness against informality, [0, 1].
    pub formality: f32,
    /// Share of concrete parameters, [0, 1].
    pub specificity: f32,
}

const POLITE: &[&str] = &[
    "please",
    "could you",
    "would you",
    "kindly",
    "thank",
    "would you mind",
    "if you could",
    "may i",
    "pardon",
];
const INFORMAL: &[&str] = &[
    "hey", "gonna", "wanna", "yo ", "dude", "!!", "lol", "ok go", "yeah", "nah",
];
const SPECIFIC_WORDS: &[&str] = &[
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "half",
    "twenty",
    "thirty",
    "forty",
    "fifty",
    "ninety",
    "hundred",
    "m",
    "cm",
    "meter",
    "meters",
    "metre",
    "metres",
    "degrees",
    "degree",
    "deg",
    "°",
    "seconds",
    "left",
    "right",
    "forward",
    "backward",
    "backwards",
    "north",
    "south",
    "east",
    "west",
    "clockwise",
    "counterclockwise",
];

impl Style {
    /// Measures one utterance.
    pub fn of(text: &str) -> Self {
        let lower = text.to_lowercase();
        let words: Vec<&str> = lower
            .split(|c: char| c.is_whitespace() || matches!(c, ',' | ';' | '?' | '.'))
            .filter(|w| !w.is_empty())
            .collect();
        let n = words.len();
        let count = |markers: &[&str]| markers.iter().filter(|m| lower.contains(*m)).count() as f32;
        let specific = words
            .iter()
            .filter(|w| w.chars().any(|c| c.is_ascii_digit()) || SPECIFIC_WORDS.contains(w))
            .count();
        Self {
            verbosity: (n as f32 / 25.0).min(1.0),
            formality: (0.5 + 0.2 * count(POLITE) - 0.2 * count(INFORMAL)).clamp(0.0, 1.0),
            specificity: if n == 0 {
                0.0
            } else {
                (3.0 * specific as f32 / n as f32).min(1.0)
            },
        }
    }
}

/// A preference the human stated, with where it came from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Preference {
    /// The setting ("fastest speed", "0.3 m/s", …).
    pub value: String,
    /// The episode that taught it, if known.
    pub episode: Option<u64>,
    /// Interaction count at which it was set.
    pub turn: u64,
}

/// Ψ^H: the human's style (EMA) and stated preferences.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HumanModel {
    /// EMA of the utterances' style.
    pub style: Style,
    /// EMA rate (default 0.3).
    pub rate: f32,
    /// Utterances seen.
    pub turns: u64,
    preferences: BTreeMap<String, Preference>,
}

impl Default for HumanModel {
    fn default() -> Self {
        Self {
            style: Style {
                verbosity: 0.3,
                formality: 0.5,
                specificity: 0.5,
            },
            rate: 0.3,
            turns: 0,
            preferences: BTreeMap::new(),
        }
    }
}

impl HumanModel {
    /// Folds one utterance into the style averages (the first one replaces the prior).
    pub fn observe(&mut self, text: &str) {
        let s = Style::of(text);
        let a = if self.turns == 0 {
            1.0
        } else {
            self.rate.clamp(0.0, 1.0)
        };
        let ema = |old: f32, new: f32| old + a * (new - old);
        self.style = Style {
            verbosity: ema(self.style.verbosity, s.verbosity),
            formality: ema(self.style.formality, s.formality),
            specificity: ema(self.style.specificity, s.specificity),
        };
        self.turns += 1;
    }

    /// Whether replies should be short (a terse human).
    pub fn prefers_terse(&self) -> bool {
        self.style.verbosity < 0.15
    }

    /// Sets (or replaces) a preference; keys are matched case-insensitively.
    pub fn set_preference(&mut self, key: &str, value: &str, episode: Option<u64>) {
        self.preferences.insert(
            key.trim().to_lowercase(),
            Preference {
                value: value.trim().to_string(),
                episode,
                turn: self.turns,
            },
        );
    }

    /// A preference by key.
    pub fn preference(&self, key: &str) -> Option<&Preference> {
        self.preferences.get(&key.trim().to_lowercase())
    }

    /// Removes a preference; returns it.
    pub fn forget_preference(&mut self, key: &str) -> Option<Preference> {
        self.preferences.remove(&key.trim().to_lowercase())
    }

    /// Every preference, by key.
    pub fn preferences(&self) -> &BTreeMap<String, Preference> {
        &self.preferences
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn style_features_separate_terse_polite_and_specific() {
        let terse = Style::of("kitchen");
        let polite =
            Style::of("Could you please go to the kitchen and then come back to me, thank you");
        let specific = Style::of("move forward 1.5 m then turn left 90 degrees");
        let vague = Style::of("move a bit over there");
        assert!(terse.verbosity < 0.1 && polite.verbosity > 0.5);
        assert!(polite.formality > 0.9 && Style::of("hey dude gonna go").formality < 0.1);
        assert!(specific.specificity > 0.9 && vague.specificity < 0.1);
        assert_eq!(Style::of("").specificity, 0.0);
    }

    #[test]
    fn ema_moves_towards_the_recent_style_and_preferences_keep_provenance() {
        let mut m = HumanModel::default();
        m.observe(
            "Could you please kindly drive to the kitchen, thank you very much for your help",
        );
        let formal = m.style.formality;
        for _ in 0..10 {
            m.observe("hey go");
        }
        assert!(m.style.formality < formal && m.prefers_terse());
        m.set_preference("Quick", "fastest speed", Some(7));
        assert_eq!(m.preference("quick").unwrap().episode, Some(7));
        m.set_preference("quick", "0.8 m/s", Some(9));
        assert_eq!(m.preference("QUICK").unwrap().value, "0.8 m/s");
        assert!(m.forget_preference("quick").is_some() && m.preference("quick").is_none());
    }
}
