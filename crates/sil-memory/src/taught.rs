//! What users teach: procedures (an alias phrase → a plan) and preferences
//! (a word or condition → a setting), each with the episode it came from.
//! Redefining replaces the meaning and moves the old one to the history;
//! forgetting removes it (the history records that too).

use serde::{Deserialize, Serialize};
use sil_core::EpisodeId;
use std::collections::BTreeMap;

/// Which table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TaughtKind {
    /// Alias phrase → plan.
    Procedure,
    /// Word or condition → setting.
    Preference,
    /// A nickname → a place or a class of object, learned from an
    /// answered question or a correction, with its evidence
    /// ([`crate::LearnedName`]).
    Learned,
}

impl TaughtKind {
    /// The name used in the database and exports.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Procedure => "procedure",
            Self::Preference => "preference",
            Self::Learned => "learned",
        }
    }

    /// The kind named `s`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "procedure" => Some(Self::Procedure),
            "preference" => Some(Self::Preference),
            "learned" => Some(Self::Learned),
            _ => None,
        }
    }
}

/// Who made a definition: the interpreter that read the words as
/// teaching, and the words.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Origin {
    /// The interpreter ("rules", "retrieval", "openai:gpt-4o", or
    /// "clarification" for an option the agent built).
    pub by: String,
    /// The utterance.
    pub said: String,
}

/// One current definition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Taught {
    /// The normalised phrase or key.
    pub key: String,
    /// The plan (procedures) or setting (preferences), as JSON.
    pub value: serde_json::Value,
    /// The episode it was taught in.
    pub source_episode: Option<EpisodeId>,
    /// When, Unix ms.
    pub defined_ms: i64,
    /// Who made it (absent for definitions older than schema 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub origin: Option<Origin>,
}

/// Why a definition ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Ended {
    /// Replaced by a new meaning.
    Redefined,
    /// Removed by "forget …".
    Forgotten,
}

/// A definition that no longer holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PastDefinition {
    /// What it was.
    pub taught: Taught,
    /// When it ended, Unix ms.
    pub ended_ms: i64,
    /// How.
    pub ended: Ended,
}

/// The current definitions of one kind and their history.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaughtTable {
    /// Key → its current definition.
    pub current: BTreeMap<String, Taught>,
    /// Ended definitions, oldest first.
    pub history: Vec<PastDefinition>,
}

/// The normal form of a taught phrase: lower case, single spaces, no
/// surrounding quotes or final punctuation.
pub fn normalize_key(phrase: &str) -> String {
    let words: Vec<String> = phrase
        .split_whitespace()
        .map(|w| w.to_lowercase())
        .collect();
    words
        .join(" ")
        .trim_matches(|c: char| c == '"' || c == '\'' || c == '“' || c == '”')
        .trim_end_matches(['.', '!', '?', ',', ';', ':'])
        .trim()
        .to_string()
}

impl TaughtTable {
    /// The current definition of `phrase` (normalised).
    pub fn get(&self, phrase: &str) -> Option<&Taught> {
        self.current.get(&normalize_key(phrase))
    }

    /// Defines `taught` (its key already normalised); returns the definition it replaced.
    pub fn define(&mut self, taught: Taught) -> Option<PastDefinition> {
        let now = taught.defined_ms;
        let past = self
            .current
            .insert(taught.key.clone(), taught)
            .map(|old| PastDefinition {
                taught: old,
                ended_ms: now,
                ended: Ended::Redefined,
            });
        if let Some(p) = &past {
            self.history.push(p.clone());
        }
        past
    }

    /// Forgets `key` (normalised); returns what was forgotten.
    pub fn forget(&mut self, key: &str, now_ms: i64) -> Option<PastDefinition> {
        let past = self.current.remove(key).map(|old| PastDefinition {
            taught: old,
            ended_ms: now_ms,
            ended: Ended::Forgotten,
        });
        if let Some(p) = &past {
            self.history.push(p.clone());
        }
        past
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(key: &str, v: i64, at: i64) -> Taught {
        Taught {
            key: normalize_key(key),
            value: serde_json::json!(v),
            source_episode: Some(v),
            defined_ms: at,
            origin: None,
        }
    }

    #[test]
    fn keys_normalise() {
        assert_eq!(normalize_key("  Patrol   NOW! "), "patrol now");
        assert_eq!(normalize_key("\"quick\""), "quick");
    }

    #[test]
    fn redefine_replaces_and_keeps_history_forget_removes() {
        let mut table = TaughtTable::default();
        assert!(table.define(t("patrol now", 1, 10)).is_none());
        let old = table.define(t("Patrol now", 2, 20)).unwrap();
        assert_eq!(old.taught.value, serde_json::json!(1));
        assert_eq!(table.get("PATROL NOW").unwrap().value, serde_json::json!(2));
        assert_eq!(table.history.len(), 1);
        let gone = table.forget("patrol now", 30).unwrap();
        assert_eq!(gone.ended, Ended::Forgotten);
        assert!(table.get("patrol now").is_none());
        assert_eq!(table.history.len(), 2);
        assert!(table.forget("patrol now", 40).is_none());
    }
}
