//! Explicit feedback on the previous task — the satisfaction and the two
//! checkboxes of the authors' GUI — and what it teaches: the confidences,
//! a failed turn, and how readily this person wants to be asked.

use super::Agent;
use crate::feedback::Rating;
use crate::Result;

/// How far one "needed more clarification" or "too many questions" moves
/// the person's ask readiness.
pub const READINESS_STEP: f32 = 0.1;

/// The readiness stays within ± this many steps.
pub const READINESS_MAX_STEPS: i32 = 3;

/// The readiness stays within ± this: both thresholds it moves (τ_mis 0.6,
/// `ask_above` 0.5 by default) stay inside (0, 1), and the questions the
/// words need — a missing destination, interpreters that disagree on the
/// place, a risky action to confirm, a doubted nickname — are asked at
/// every readiness; only the "just to be sure" of an uncertain reading
/// moves.
pub const READINESS_LIMIT: f32 = READINESS_STEP * READINESS_MAX_STEPS as f32;

impl Agent {
    /// Explicit feedback on the previous task (the web page's satisfaction
    /// control, the ROS node's `/sil_feedback`). A satisfaction below one
    /// half learns the turn as failed, as after "no, I meant …"; otherwise
    /// it is the turn's success signal for the confidences (Eq.
    /// conf-update). "Needed more clarification" makes this person asked
    /// more readily from now on, "too many questions" (after a task that
    /// asked) less readily — saved with the session state at once. Returns
    /// what was learned, in words.
    pub fn rate_previous(&mut self, rating: Rating) -> Result<String> {
        let s = rating.satisfaction;
        if !(0.0..=1.0).contains(&s) {
            return Err(crate::Error::Config(format!(
                "satisfaction must be in [0, 1], got {s}"
            )));
        }
        let Some(id) = self.last_episode else {
            return Ok("there is no turn yet to learn from".into());
        };
        let asked = self
            .memory
            .episode(id)
            .is_some_and(|e| e.clarification_asked);
        let mut learned = Vec::new();
        if s < 0.5 {
            self.mark_previous_failed()?;
            learned.push("the previous turn is remembered as failed".to_string());
        } else if self.config.adapt {
            if let Some(b) = self.state.beliefs.as_mut() {
                b.record_outcome(s, 0.0);
            }
            learned.push("the confidences moved toward the satisfaction given".into());
        }
        let step = match (rating.needed_more_clarification, rating.too_many_questions) {
            (true, true) => {
                learned.push("both checkboxes at once say nothing about how often to ask".into());
                0
            }
            (true, false) => 1,
            (false, true) if asked => -1,
            (false, true) => {
                learned.push(
                    "the previous turn asked nothing, so how often I ask is unchanged".into(),
                );
                0
            }
            (false, false) => 0,
        };
        if step != 0 {
            if self.config.adapt && self.config.policy.clarify {
                let before = self.readiness_steps();
                let after = (before + step).clamp(-READINESS_MAX_STEPS, READINESS_MAX_STEPS);
                self.state.ask_readiness_steps = after;
                learned.push(if after == before {
                    "how readily I ask is already at its limit".into()
                } else if step > 0 {
                    "I will ask you more readily".into()
                } else {
                    "I will ask you less readily".into()
                });
            } else {
                learned.push("this variant does not learn how often to ask".into());
            }
        }
        if learned.is_empty() {
            learned.push("this variant does not adapt; nothing learned".into());
        }
        self.save()?;
        Ok(learned.join("; "))
    }

    /// How much more readily (> 0) or less readily (< 0) this person is
    /// asked when the words are uncertain: the learned steps ×
    /// [`READINESS_STEP`], within ± [`READINESS_LIMIT`] (a hand-edited
    /// state file cannot push it further).
    pub fn ask_readiness(&self) -> f32 {
        self.readiness_steps() as f32 * READINESS_STEP
    }

    fn readiness_steps(&self) -> i32 {
        self.state
            .ask_readiness_steps
            .clamp(-READINESS_MAX_STEPS, READINESS_MAX_STEPS)
    }
}
