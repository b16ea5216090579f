//! The human's answer to an open question (paper §III-B): an option
//! chosen, a no, the name of the place the question asked for, or a new
//! instruction instead.

use super::resolution::{with_object, Resolving};
use super::{Agent, TurnReport};
use crate::clarify::{read_answer, Answer, ClarOption, Pending, PendingKind};
use crate::events::EventSink;
use crate::nicknames::phrase_key;
use crate::timing::StageTimes;
use crate::Result;

impl Agent {
    /// The human's reply to an open question; `None` when it is a new instruction.
    pub(super) fn answer_pending(
        &mut self,
        text: &str,
        pending: Pending,
        sink: &mut dyn EventSink,
        times: &mut StageTimes,
    ) -> Result<Option<TurnReport>> {
        let labels: Vec<String> = match &pending.kind {
            PendingKind::Choose(o) => o.iter().map(|o| o.label.clone()).collect(),
            PendingKind::Confirm(o) => vec![o.label.clone()],
        };
        match read_answer(text, &labels) {
            Answer::Choose(i) => {
                let learned = match &pending.kind {
                    PendingKind::Choose(o) => o.iter().find(|o| o.by == "learned").cloned(),
                    PendingKind::Confirm(_) => None,
                };
                let option = match pending.kind.clone() {
                    PendingKind::Choose(mut o) => o.swap_remove(i),
                    PendingKind::Confirm(o) => o,
                };
                // Another place than the nickname's, when asked about it.
                if let Some(l) = learned.filter(|l| l.plan != option.plan) {
                    self.contradict_nicknames(&pending.utterance, &l.plan)?;
                }
                self.resolving = resolving(&pending).or_else(|| self.resolving.take());
                if let Some(b) = self.state.beliefs.as_mut() {
                    if self.config.adapt {
                        b.clarification_resolved();
                    }
                }
                let r = self.act(&pending, option, true, sink, times)?;
                Ok(Some(r))
            }
            Answer::Decline => {
                self.resolving = None;
                // The question did not help: a negative episode for φ and memory.
                self.learn_abandoned()?;
                Ok(Some(Self::only_said(
                    sink,
                    "Okay, I won't do that. What would you like me to do?",
                )))
            }
            Answer::NewInstruction if pending.only_misaligned => {
                // Not an objection to the reading: the person moved on.
                self.moved_on = true;
                Ok(None)
            }
            Answer::NewInstruction => {
                // An answer that restates the command says what the words
                // meant — and that a nickname offered was not it.
                if let PendingKind::Choose(o) = &pending.kind {
                    if let Some(l) = o.iter().find(|o| o.by == "learned") {
                        self.contradict_nicknames(&pending.utterance, &l.plan)?;
                    }
                }
                self.resolving = resolving(&pending).or_else(|| self.resolving.take());
                if let Some(option) = self.named_place_answer(text, &pending)? {
                    if let Some(b) = self.state.beliefs.as_mut() {
                        if self.config.adapt {
                            b.clarification_resolved();
                        }
                    }
                    return Ok(Some(self.act(&pending, option, true, sink, times)?));
                }
                self.learn_abandoned()?;
                Ok(None)
            }
        }
    }

    /// An answer that only names a place ("the kitchen"), or a class of
    /// object ("the coffee machine"), fills the unclear destination of the
    /// pending command.
    pub(super) fn named_place_answer(
        &self,
        text: &str,
        pending: &Pending,
    ) -> Result<Option<ClarOption>> {
        let Some(template) = &pending.template else {
            return Ok(None);
        };
        if text.split_whitespace().count() > self.config.policy.naming_answer_words {
            return Ok(None);
        }
        let place = self
            .world
            .find_places(text, sil_world::PLACE_NAME_SCORE)
            .into_iter()
            .next();
        let object = self.seen_object_class(&phrase_key(text));
        // A place's own name first, then an object's, then a place's
        // resembling name ("the coffee machine" is not the "coffee room").
        if let Some(best) = place.filter(|p| p.score >= 1.0 || object.is_none()) {
            return Ok(self
                .substituted(template, vec![best.key])?
                .into_iter()
                .next());
        }
        Ok(object.map(|class| {
            let plan = with_object(template, &class);
            ClarOption::offered(plan, "clarification", false)
        }))
    }
}

/// The words an open question leaves to the person, to be learned from
/// the answer.
pub(super) fn resolving(p: &Pending) -> Option<Resolving> {
    Some(Resolving {
        phrase: p.phrase.clone()?,
        said: p.utterance.clone(),
        wrong: p.template.clone().or_else(|| p.reading.clone()),
        by: "clarification",
    })
}
