//! The turn's first stage: the gates an utterance passes before it is
//! interpreted — nothing said, words the interpreters cannot take, a stop
//! (which always wins and never waits for memory), the memory server gone,
//! and a correction of the previous turn or of an open question.

use super::{answer, resolution, Agent, TurnReport};
use crate::events::EventSink;
use crate::feedback::{correction, is_bare_no, Correction};
use crate::safety;
use crate::{Error, Result};
use sil_core::plan::{Plan, Step};
use sil_core::OutcomeStatus;
use sil_lang::Utterance;

/// What the gates made of an utterance.
pub(super) enum Intake {
    /// The turn ends here with this report.
    Done(Box<TurnReport>),
    /// The command to understand (a correction's own words, for one).
    Command(String),
}

impl Agent {
    /// Passes `text` through the gates, in order.
    pub(super) fn intake(&mut self, text: &str, sink: &mut dyn EventSink) -> Result<Intake> {
        let trimmed = text.trim();
        if trimmed.is_empty() {
            return Ok(Intake::Done(Box::new(Self::only_said(
                sink,
                "I didn't hear a command. Try, for example, \"go to the kitchen\".",
            ))));
        }
        if let Err(e) = Utterance::new(trimmed) {
            return Ok(Intake::Done(Box::new(Self::only_said(
                sink,
                format!("I can't take that: {e}."),
            ))));
        }
        if safety::is_stop_with(trimmed, &self.config.stop_words) {
            return Ok(Intake::Done(Box::new(self.stopped(sink))));
        }
        // Another robot of the fleet may have written this person's memory
        // since; and with the memory server gone the robot does not act, as
        // it could not remember what it did (a stop, above, never waits).
        let refreshed = self
            .memory
            .refresh()
            .map_err(Error::from)
            .and_then(|_| self.pull_person_state());
        if let Err(e) = refreshed {
            tracing::warn!("memory unavailable: {e}");
            return Ok(Intake::Done(Box::new(Self::only_said(
                sink,
                format!(
                    "I can't reach my memory right now ({e}), so I won't act on that. Please say it again in a moment."
                ),
            ))));
        }
        // Words left open are resolved by this turn, or by the answer to
        // the question this turn asked about them.
        if self.pending.is_none() {
            self.resolving = None;
        }
        self.corrected(trimmed, sink)
    }

    /// A stop: the robot stops and an open question is cancelled.
    fn stopped(&mut self, sink: &mut dyn EventSink) -> TurnReport {
        self.robot.stop();
        let mut r = TurnReport::new(OutcomeStatus::Interrupted);
        let stop = Plan::new(vec![Step::Stop]);
        r.plan = Some(stop.paraphrase());
        r.reading = Some(stop);
        let text = if self.pending.take().is_some() {
            // A cancelled question was not a question that failed to
            // help: asked again later, it is asked afresh.
            self.last_question = None;
            "Okay, cancelled. What would you like me to do?"
        } else {
            "Stopped."
        };
        Self::say(sink, &mut r, text);
        r
    }

    /// "No, …": with a question open it answers the question by a new
    /// instruction (a bare "no" declines it, later); otherwise it says the
    /// previous turn was wrong. The rest of the words is the command.
    fn corrected(&mut self, trimmed: &str, sink: &mut dyn EventSink) -> Result<Intake> {
        let correcting =
            correction(trimmed).filter(|_| !(self.pending.is_some() && is_bare_no(trimmed)));
        let Some(c) = correcting else {
            return Ok(Intake::Command(trimmed.to_string()));
        };
        match self.pending.take() {
            Some(p) => {
                self.learn_abandoned()?;
                self.resolving = answer::resolving(&p).or_else(|| self.resolving.take());
            }
            None => match self.previous_turn() {
                Some((input, plan)) => {
                    self.mark_previous_failed()?;
                    self.contradict_nicknames(&input, &plan)?;
                    if matches!(c, Correction::Instead(_)) {
                        self.resolving =
                            self.naming_words(&input, &plan)
                                .map(|phrase| resolution::Resolving {
                                    phrase,
                                    said: input.clone(),
                                    wrong: Some(plan.clone()),
                                    by: "correction",
                                });
                    }
                }
                // "No" before anything was done: nothing to correct.
                None if c == Correction::Only => {
                    return Ok(Intake::Done(Box::new(Self::only_said(
                        sink,
                        "There is nothing of mine to correct. What would you like me to do?",
                    ))));
                }
                None => {}
            },
        }
        Ok(match c {
            Correction::Only => Intake::Done(Box::new(Self::only_said(
                sink,
                "Sorry about that. What did you mean?",
            ))),
            Correction::Instead(rest) => Intake::Command(rest),
        })
    }
}
