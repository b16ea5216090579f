//! Nicknames learned from interaction: a phrase a person used for a place
//! the map does not call so ("the brew room"), resolved through the robot's
//! question or a correction, with the evidence for it. Stored as a
//! [`crate::Taught`] of kind [`crate::TaughtKind::Learned`] whose value is a
//! [`LearnedPlace`]; every change of evidence is a redefinition, so the
//! history is the record of when it was confirmed or contradicted, and by
//! what (the definition's [`crate::Origin`]).

use serde::{Deserialize, Serialize};

/// Utterances kept as examples of a nickname's use.
pub const EXAMPLES: usize = 5;

/// What a learned nickname means, and the evidence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearnedPlace {
    /// The place's key.
    pub place: String,
    /// Times the person confirmed it: chose it in answer to a question,
    /// said yes to "…, as last time?", or corrected a turn to it.
    pub confirmed: u32,
    /// Times it turned out wrong: the person corrected or stopped a turn
    /// that used it, or chose another place when asked.
    pub contradicted: u32,
    /// When it was first learned, Unix ms.
    pub first_ms: i64,
    /// When the evidence last changed, Unix ms.
    pub last_ms: i64,
    /// Utterances that confirmed it, newest last (at most [`EXAMPLES`]).
    #[serde(default)]
    pub examples: Vec<String>,
}

impl LearnedPlace {
    /// A nickname for `place` confirmed once, at `now_ms`, in `said`.
    pub fn new(place: &str, said: &str, now_ms: i64) -> Self {
        Self {
            place: place.to_string(),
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
        let mut l = LearnedPlace::new("kitchen", "go to the brew room", 10);
        l.confirm("the brew room please", 20);
        l.contradict(30);
        assert_eq!((l.confirmed, l.contradicted, l.net()), (2, 1, 1));
        assert_eq!(LearnedPlace::from_value(&l.to_value()).unwrap(), l);
        for i in 0..10 {
            l.confirm(&format!("say {i}"), 40 + i);
        }
        assert_eq!(l.examples.len(), EXAMPLES);
        assert_eq!(l.examples.last().unwrap(), "say 9");
    }

    #[test]
    fn a_misspelt_field_is_refused() {
        let v = serde_json::json!({"place": "kitchen", "confirmd": 1, "contradicted": 0,
            "first_ms": 0, "last_ms": 0});
        assert!(LearnedPlace::from_value(&v).is_err());
    }
}
