//! Explicit feedback from `/sil_feedback`: a JSON object with the
//! authors' keys, `satisfaction` (0–1), `needed_more_clarification` and
//! `too_many_questions`. Unknown keys are errors.

use crate::error::{unreadable, Result};
use serde::Deserialize;
use sil_agent::Agent;
use sil_agent::Rating;

/// One feedback message.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExplicitFeedback {
    /// How satisfied the person was with the previous turn, 0–1.
    pub satisfaction: f64,
    /// The robot should have asked more.
    #[serde(default)]
    pub needed_more_clarification: bool,
    /// The robot asked too much.
    #[serde(default)]
    pub too_many_questions: bool,
}

impl ExplicitFeedback {
    /// Reads a message.
    pub fn parse(json: &str) -> Result<Self> {
        let f: Self = serde_json::from_str(json).map_err(|e| unreadable(e.to_string()))?;
        if !(0.0..=1.0).contains(&f.satisfaction) {
            return Err(unreadable(format!(
                "`satisfaction` must be in [0, 1], got {}",
                f.satisfaction
            )));
        }
        Ok(f)
    }

    /// Learns from it; returns what was done, in words.
    pub fn apply(&self, agent: &mut Agent) -> Result<String> {
        Ok(agent.rate_previous(Rating {
            satisfaction: self.satisfaction as f32,
            needed_more_clarification: self.needed_more_clarification,
            too_many_questions: self.too_many_questions,
        })?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn feedback_is_read_strictly() {
        let f = ExplicitFeedback::parse(r#"{"satisfaction": 0.2, "too_many_questions": true}"#)
            .unwrap();
        assert!(f.too_many_questions && !f.needed_more_clarification);
        assert!(ExplicitFeedback::parse(r#"{"satisfaction": 1.5}"#).is_err());
        let e = ExplicitFeedback::parse(r#"{"satisfation": 0.5}"#).unwrap_err();
        assert!(e.to_string().contains("unknown field"), "{e}");
    }
}
