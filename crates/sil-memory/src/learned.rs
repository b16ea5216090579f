//! Nicknames learned from interaction: a phrase a person used for a place
//! the map does not call so ("the brew room"), or for a kind of object the
//! robot knows by another name ("the bean machine"), resolved through the
//! robot's question or a correction, with the evidence for it. Stored as a
//! [`crate::Taught`] of kind [`crate::TaughtKind::Learned`] whose value is a
//! [`LearnedName`]; every change of evidence is a redefinition, so the
//! history is the record of when it was confirmed or contradicted, and by
//! what (the definition's [`crate::Origin`]).

use serde::{Deserialize, Serialize};

/// Utterances kept as examples of a nickname's use.
pub const EXAMPLES: usize = 5;

/// What a learned nickname names.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Target {
    /// A place of the map, by key.
    Place(String),
    /// A class of object the robot can drive to ("coffee_machine").
    Object(String),
}

impl Target {
    /// The place key or object class.
    pub fn key(&self) -> &str {
        match self {
            Self::Place(k) | Self::Object(k) => k,
        }
    }
}

/// What a learned nickname means, and the evidence.
///
/// Stored as JSON with exactly one of `place` (a place key) or `object` (an
/// object class); records written before object nicknames have `place`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Stored", into = "Stored")]
pub struct LearnedName {
    /// What it names.
    pub target: Target,
    /// Times the person confirmed it: chose it in answer to a question,
    /// said yes to "…, as last time?", or corrected a turn to it.
    pub confirmed: u32,
    /// Times it turned out wrong: the person corrected or stopped a turn
    /// that used it, or chose something else when asked.
    pub contradicted: u32,
    /// When it was first learned, Unix ms.
    pub first_ms: i64,
    /// When the evidence last changed, Unix ms.
    pub last_ms: i64,
    /// Utterances that confirmed it, newest last (at most `EXAMPLES`).
    pub examples: Vec<String>,
}

/// The stored form of a [`LearnedName`].
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Stored {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    place: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    object: Option<String>,
    confirmed: u32,
    contradicted: u32,
    first_ms: i64,
    last_ms: i64,
    #[serde(default)]
    examples: Vec<String>,
}

impl TryFrom<Stored> for LearnedName {
    type Error = crate::Error;

    fn try_from(s: Stored) -> crate::Result<Self> {
        let target = match (s.place, s.object) {
            (Some(p), None) => Target::Place(p),
            (None, Some(o)) => Target::Object(o),
            (Some(_), Some(_)) => {
                return Err(crate::Error::Invalid(
                    "a learned name has both `place` and `object`".into(),
                ))
            }
            (None, None) => {
                return Err(crate::Error::Invalid(
                    "a learned name needs `place` or `object`".into(),
                ))
            }
        };
        Ok(Self {
            target,
            confirmed: s.confirmed,
            contradicted: s.contradicted,
            first_ms: s.first_ms,
            last_ms: s.last_ms,
            examples: s.examples,
        })
    }
}

impl From<LearnedName> for Stored {
    fn from(l: LearnedName) -> Self {
        let (place, object) = match l.target {
            Target::Place(p) => (Some(p), None),
            Target::Object(o) => (None, Some(o)),
        };
        Self {
            place,
            object,
            confirmed: l.confirmed,
            contradicted: l.contradicted,
            first_ms: l.first_ms,
            last_ms: l.last_ms,
            examples: l.examples,
        }
    }
}

impl LearnedName {
    /// A nickname for `target` confirmed once, at `now_ms`, in `said`.
    pub fn new(target: Target, said: &str, now_ms: i64) -> Self {
        Self {
            target,
            confirmed: 1,
            contradicted: 0,
            first_ms: now_ms,
            last_ms: now_ms,
            examples: vec![said.to_string()],
        }
    }

    /// The record as stored.
    pub fn to_value(&self) -> serde_json::Value {
        serde_json::to_value(self).unwrap_or(serde_json::Value::Null)
    }

    /// The record stored as `value`.
    pub fn from_value(value: &serde_json::Value) -> Result<Self, serde_json::Error> {
        serde_json::from_value(value.clone())
    }

    /// Confirmed once more, in `said`.
    pub fn confirm(&mut self, said: &str, now_ms: i64) {
        self.confirmed = self.confirmed.saturating_add(1);
        self.last_ms = now_ms;
        self.examples.retain(|e| e != said);
        self.examples.push(said.to_string());
        if self.examples.len() > EXAMPLES {
            self.examples.remove(0);
        }
    }

    /// Found wrong once more.
    pub fn contradict(&mut self, now_ms: i64) {
        self.contradicted = self.contradicted.saturating_add(1);
        self.last_ms = now_ms;
    }

    /// Confirmations left after the contradictions.
    pub fn net(&self) -> i64 {
        i64::from(self.confirmed) - i64::from(self.contradicted)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_counts_evidence() {
        let place = Target::Place("kitchen".into());
        let mut l = LearnedName::new(place, "go to the brew room", 10);
        l.confirm("the brew room please", 20);
        l.contradict(30);
        assert_eq!((l.confirmed, l.contradicted, l.net()), (2, 1, 1));
        assert_eq!(LearnedName::from_value(&l.to_value()).unwrap(), l);
        for i in 0..10 {
            l.confirm(&format!("say {i}"), 40 + i);
        }
        assert_eq!(l.examples.len(), EXAMPLES);
        assert_eq!(l.examples.last().unwrap(), "say 9");
        let object = Target::Object("coffee_machine".into());
        let o = LearnedName::new(object, "go to the bean machine", 10);
        assert_eq!(o.to_value()["object"], "coffee_machine");
        assert!(o.to_value().get("place").is_none());
        assert_eq!(LearnedName::from_value(&o.to_value()).unwrap(), o);
    }

    #[test]
    fn a_record_of_the_first_format_loads() {
        let v = serde_json::json!({"place": "kitchen", "confirmed": 1, "contradicted": 0,
            "first_ms": 0, "last_ms": 0, "examples": ["go to the brew room"]});
        let l = LearnedName::from_value(&v).unwrap();
        assert_eq!(l.target, Target::Place("kitchen".into()));
    }

    #[test]
    fn a_misspelt_or_ambiguous_record_is_refused() {
        let v = serde_json::json!({"place": "kitchen", "confirmd": 1, "contradicted": 0,
            "first_ms": 0, "last_ms": 0});
        assert!(LearnedName::from_value(&v).is_err());
        let both = serde_json::json!({"place": "kitchen", "object": "cup", "confirmed": 1,
            "contradicted": 0, "first_ms": 0, "last_ms": 0});
        assert!(LearnedName::from_value(&both).is_err());
        let neither = serde_json::json!({"confirmed": 1, "contradicted": 0,
            "first_ms": 0, "last_ms": 0});
        assert!(LearnedName::from_value(&neither).is_err());
    }
}
