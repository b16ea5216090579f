//! Stage iv when the decision asks: the options ranked by their alignment
//! with the agent's belief, the question worded, and the open question
//! kept for the answer. A question that did not help is narrowed the second
//! time, and past [`crate::Policy::max_clarifications`] the agent says what
//! it did not understand instead of asking it again.

use super::decide::{Ask, Doubt, Topic};
use super::{Agent, TurnReport, Understood};
use crate::clarify::{ClarOption, Pending, PendingKind};
use crate::events::{Event, EventSink};
use crate::nicknames::{display_name, Nickname, Target};
use crate::reply::options_question;
use crate::safety::Verdict;
use crate::Result;
use sil_core::clarify::{rank_candidates, Candidate as RankCandidate};
use sil_core::plan::Slot;
use sil_core::OutcomeStatus;

/// Weight of an option's alignment with the agent's belief against the
/// interpreter's own score, in a question's ranking.
const W_ALIGN: f32 = 0.5;

impl Agent {
    /// Asks the question `ask` about the command `u`; ρ of the turn goes
    /// into the report.
    pub(super) fn ask(
        &mut self,
        u: &Understood,
        ask: Ask,
        rho: f32,
        sink: &mut dyn EventSink,
    ) -> Result<TurnReport> {
        match ask.topic {
            Topic::Nickname(n) => {
                let question = self.nickname_question(&n, &ask.offered);
                let p = pending_for(u, Some(n.phrase));
                Ok(self.pose(question, ask.offered, rho, u, p, sink))
            }
            Topic::Reading(doubt) => self.ask_about_reading(u, doubt, ask.offered, rho, sink),
        }
    }

    /// "Last time "…" meant the …" (and what else the words name), with
    /// the nickname's options.
    fn nickname_question(&self, n: &Nickname, options: &[ClarOption]) -> String {
        let name = |t: &Target| display_name(&self.world, t);
        let mut lead = format!("Last time \"{}\" meant the {}.", n.phrase, name(&n.target));
        match &n.shadows {
            Some(t @ Target::Place(_)) => {
                lead.push_str(&format!(" The map calls the {} that too.", name(t)));
            }
            Some(t @ Target::Object(_)) => {
                lead.push_str(&format!(" It is also what a {} is called.", name(t)));
            }
            None => {}
        }
        let labels: Vec<String> = options.iter().map(|o| o.label.clone()).collect();
        options_question(&lead, &labels)
    }

    /// A question about the reading: its options ranked, the lead worded
    /// for why it is asked, narrowed or given up when it was asked before.
    fn ask_about_reading(
        &mut self,
        u: &Understood,
        doubt: Doubt,
        offered: Vec<ClarOption>,
        rho: f32,
        sink: &mut dyn EventSink,
    ) -> Result<TurnReport> {
        let options = self.ranked(offered, u.heard.interp.rules_lead)?;
        let lead = if !doubt.unread.is_empty() && !doubt.unclear {
            format!(
                "I understood \"{}\" but not \"{}\".",
                u.reading.label, doubt.unread
            )
        } else if options.len() == 1 && !doubt.unclear {
            "Just to be sure.".to_string()
        } else {
            clarification_lead(&u.verdict, &doubt.source)
        };
        let labels: Vec<String> = options.iter().map(|o| o.label.clone()).collect();
        let first = if labels.is_empty() {
            format!("{lead} Could you say it another way?")
        } else {
            options_question(&lead, &labels)
        };
        // The same question again means it did not help: narrower the
        // second time, and past the limit say what was not understood.
        let times = match &self.last_question {
            Some((q, n)) if *q == first => *n,
            _ => 0,
        };
        if times >= self.config.policy.max_clarifications {
            self.last_question = None;
            let mut r = TurnReport::new(OutcomeStatus::Failed);
            r.rho = Some(rho);
            r.reading = Some(u.reading.plan.clone());
            Self::say(
                sink,
                &mut r,
                format!(
                    "I'm sorry, I still don't understand \"{}\". Could you say the whole command another way?",
                    doubt.about
                ),
            );
            return Ok(r);
        }
        self.last_question = Some((first.clone(), times + 1));
        let question = if times == 0 {
            first
        } else {
            let narrower = self.narrower_lead(&doubt.about);
            if labels.is_empty() {
                narrower
            } else {
                options_question(&narrower, &labels)
            }
        };
        if options.is_empty() {
            // Nothing to offer for an unclear reading: ask for other words.
            let mut r = TurnReport::new(OutcomeStatus::Clarified);
            r.rho = Some(rho);
            r.asked = true;
            r.reading = Some(u.reading.plan.clone());
            sink.emit(Event::Clarification {
                question: question.clone(),
                options: Vec::new(),
                plans: Vec::new(),
            });
            r.said.push(question);
            return Ok(r);
        }
        let phrase = self.question_phrase(&u.heard, &u.verdict, &u.reading.plan, doubt.place_doubt);
        let p = Pending {
            only_misaligned: doubt.only_misaligned,
            ..pending_for(u, phrase)
        };
        Ok(self.pose(question, options, rho, u, p, sink))
    }

    /// Asks yes or no before the risky `option`.
    pub(super) fn confirm(
        &mut self,
        u: &Understood,
        option: ClarOption,
        risk: &str,
        rho: f32,
        sink: &mut dyn EventSink,
    ) -> TurnReport {
        let question = format!("That would {risk}. Shall I go ahead?");
        sink.emit(Event::Clarification {
            question: question.clone(),
            options: vec![option.label.clone()],
            plans: vec![option.plan.clone()],
        });
        let mut r = TurnReport::new(OutcomeStatus::Clarified);
        r.said.push(question);
        r.asked = true;
        r.rho = Some(rho);
        r.reading = Some(option.plan.clone());
        self.pending = Some(Pending {
            kind: PendingKind::Confirm(option),
            ..pending_for(u, None)
        });
        r
    }

    /// Asks `question` offering `options` about `u`'s reading; `pending`
    /// (its kind replaced by the options) waits for the answer.
    fn pose(
        &mut self,
        question: String,
        options: Vec<ClarOption>,
        rho: f32,
        u: &Understood,
        pending: Pending,
        sink: &mut dyn EventSink,
    ) -> TurnReport {
        sink.emit(Event::Clarification {
            question: question.clone(),
            options: options.iter().map(|o| o.label.clone()).collect(),
            plans: options.iter().map(|o| o.plan.clone()).collect(),
        });
        let mut r = TurnReport::new(OutcomeStatus::Clarified);
        r.said.push(question);
        r.asked = true;
        r.rho = Some(rho);
        r.reading = Some(u.reading.plan.clone());
        self.pending = Some(Pending {
            kind: PendingKind::Choose(options),
            ..pending
        });
        r
    }

    /// The offered options best first, at most
    /// [`crate::Policy::max_options`]: the interpreters' readings ranked by
    /// alignment with the agent's belief (φ of each paraphrase), then the
    /// places the agent substituted for an unclear one, by their order
    /// alone (a neutral alignment, which spares an MPNet batch of long
    /// paraphrases in every place question). With `rules_lead` (the rules
    /// parser read every word), a reading only an LLM gave comes after
    /// every other reading.
    fn ranked(&self, offered: Vec<ClarOption>, rules_lead: bool) -> Result<Vec<ClarOption>> {
        let most = self.config.policy.max_options.max(1);
        let (mut read, substitutes): (Vec<ClarOption>, Vec<ClarOption>) =
            offered.into_iter().partition(|o| o.from_interpreter);
        read.sort_by(|a, b| b.score.total_cmp(&a.score));
        read.truncate(most);
        self.with_latents(&mut read)?;
        let mut out: Vec<ClarOption> = match &self.state.beliefs {
            Some(b) => {
                let cands: Vec<RankCandidate<'_>> = read
                    .iter()
                    .map(|o| RankCandidate {
                        z: &o.z,
                        prior: o.score.clamp(0.0, 1.0),
                    })
                    .collect();
                rank_candidates(b.agent.z(), &cands, W_ALIGN)?
                    .into_iter()
                    .map(|r| ClarOption {
                        score: r.score,
                        ..read[r.index].clone()
                    })
                    .collect()
            }
            None => read,
        };
        // Readings an interpreter made of the words come before the places
        // the agent substitutes for an unclear one.
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        if rules_lead {
            out.sort_by_key(|o| o.only_llm);
        }
        let mut substitutes: Vec<ClarOption> = substitutes
            .into_iter()
            .map(|o| ClarOption {
                score: W_ALIGN * 0.5 + (1.0 - W_ALIGN) * o.score.clamp(0.0, 1.0),
                ..o
            })
            .collect();
        substitutes.sort_by(|a, b| b.score.total_cmp(&a.score));
        out.extend(substitutes);
        out.truncate(most);
        Ok(out)
    }

    /// A second question about words that the first did not clear up: it
    /// names them and lists the world's names closest to them (or, with
    /// none close, what the robot can do).
    pub(super) fn narrower_lead(&self, about: &str) -> String {
        let policy = &self.config.policy;
        let near: Vec<String> = self
            .world
            .find_places(about, policy.near_name_score)
            .into_iter()
            .take(policy.near_names)
            .filter_map(|m| self.world.place(&m.key).map(|p| p.display_name.clone()))
            .collect();
        if near.is_empty() {
            let examples: Vec<String> = self
                .world
                .places()
                .iter()
                .take(2)
                .map(|p| p.display_name.clone())
                .collect();
            format!(
                "I still don't know what \"{about}\" means. I can go to a place (like {}), drive or turn by an amount, take a picture, or tell you what I saw.",
                examples.join(" or ")
            )
        } else {
            format!(
                "I still don't know what \"{about}\" means. The names I know closest to it are {}.",
                near.join(", ")
            )
        }
    }
}

/// The open question for `u`'s command, choosing among options still to be
/// set; `phrase` is the place words the answer teaches.
pub(super) fn pending_for(u: &Understood, phrase: Option<String>) -> Pending {
    let template = matches!(
        u.verdict,
        Verdict::Clarify {
            slot: Slot::Destination,
            ..
        }
    )
    .then(|| u.reading.plan.clone());
    Pending {
        utterance: u.heard.text.clone(),
        u: u.heard.u.clone(),
        z: u.heard.z.clone(),
        uncertainty: u.heard.interp.u,
        kind: PendingKind::Choose(Vec::new()),
        template,
        phrase,
        reading: Some(u.reading.plan.clone()),
        only_misaligned: false,
    }
}

/// The lead of a question about the reading, from why it is asked.
fn clarification_lead(verdict: &Verdict, source: &str) -> String {
    match verdict {
        Verdict::Clarify {
            slot: Slot::Destination,
            about,
        } => format!("I'm not sure where \"{about}\" is."),
        Verdict::Clarify { about, .. } => format!("I'm not sure what you mean by \"{about}\"."),
        _ => match source {
            "destination" => "I'm not sure which place you mean.".into(),
            "parameters" => "I'm not sure how far or how much you mean.".into(),
            _ => "I'm not sure what you want me to do.".into(),
        },
    }
}
