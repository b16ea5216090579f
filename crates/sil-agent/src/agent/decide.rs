//! Stage iii: beliefs, ρ and the decision to act, confirm or ask (paper
//! §III-B), and the reading of the human's answer to an open question.

use super::resolution::{with_object, Resolving};
use super::{Agent, TurnReport, Understood};
use crate::clarify::{read_answer, Answer, ClarOption, Pending, PendingKind};
use crate::events::{BeliefMetrics, Event, EventSink};
use crate::nicknames::phrase_key;
use crate::nicknames::{display_name, goes_to, Standing, Target};
use crate::reply::options_question;
use crate::safety::Verdict;
use crate::timing::StageTimes;
use crate::{safety, Error, Result};
use sil_core::plan::{PlaceRef, Plan, Slot, Step};
use sil_core::OutcomeStatus;
use sil_lang::Interpretation;

impl Agent {
    /// Acts on an understood command: executes, asks, or refuses.
    pub(super) fn decide(
        &mut self,
        understood: Understood,
        attempts: usize,
        sink: &mut dyn EventSink,
        times: &mut StageTimes,
    ) -> Result<TurnReport> {
        let u_raw = understood.interp.u;
        let beliefs = self
            .state
            .beliefs
            .as_ref()
            .ok_or_else(|| Error::Config("beliefs missing after initialisation".into()))?;
        let rho = beliefs.turn_alignment(u_raw);
        let u_eff = beliefs.effective_uncertainty(u_raw);
        // A person who moved on from a "just to be sure" to a new command
        // did not object: the low alignment alone does not ask again (it
        // would, every turn, since only acting lets ρ recover).
        let moved_on = std::mem::take(&mut self.moved_on);
        let readiness = self.ask_readiness();
        let ask_above = beliefs.ask_above(readiness);
        let misaligned = if moved_on {
            u_raw > ask_above
        } else {
            beliefs.is_misaligned(u_raw, readiness)
        };
        let source = {
            let map = uncertainty_map(&understood);
            let (s, _) = map.dominant();
            format!("{s:?}").to_lowercase()
        };
        sink.emit(Event::Belief(BeliefMetrics {
            rho,
            k_h: beliefs.human.k(),
            k_a: beliefs.turn_confidence(u_raw),
            u: u_eff,
            d: understood.interp.d,
            c_ling: understood.interp.c_ling,
            c_ctx: understood.interp.c_ctx,
            source: source.clone(),
        }));
        // A reading that only asks what to do, beside one that goes to a
        // place nobody knows, is a question about the place.
        let mut consensus = self
            .destination_reading(&understood)
            .unwrap_or_else(|| understood.options[understood.consensus].clone());
        self.with_latents(std::slice::from_mut(&mut consensus))?;
        let limits = self.robot.limits();
        let confirm = (self.state.confirm.unwrap_or(self.config.confirm_risky))
            .then_some((self.config.risky_distance_m, self.config.risky_speed_mps));
        let verdict = safety::check_plan(&consensus.plan, &self.world, &limits, confirm);
        let template = match &verdict {
            Verdict::Clarify {
                slot: Slot::Destination,
                ..
            } => Some(consensus.plan.clone()),
            _ => None,
        };
        let reading = consensus.plan.clone();
        let pending = |kind, phrase| Pending {
            utterance: understood.text.clone(),
            u: understood.u.clone(),
            z: understood.z.clone(),
            uncertainty: u_raw,
            kind,
            attempts: attempts + 1,
            template: template.clone(),
            phrase,
            reading: Some(reading.clone()),
            only_misaligned: false,
        };
        let unclear = matches!(verdict, Verdict::Clarify { .. });
        let reading_p = understood
            .interp
            .members
            .get(understood.interp.consensus_index)
            .map_or(1.0, |m| m.score.min(0.0).exp());
        let has_places = places_of(&consensus.plan)
            .iter()
            .any(|p| matches!(p, PlaceRef::Named { .. }));
        let disagreement = place_disagreement(&understood.interp);
        let doubtful_reading = reading_p < self.config.min_reading_probability;
        let in_doubt = disagreement >= self.config.place_disagreement || doubtful_reading;
        let place_doubt = in_doubt && (disagreement > 0.0 || has_places);
        // A learned nickname said, that the reading does not follow (a
        // trusted one leads every interpreter there; one to be confirmed,
        // or that is a name of another place of the map, does not): its
        // place is offered first ("Last time … meant …").
        let doubted = self
            .said_nicknames(&understood.text)
            .into_iter()
            .find(|n| !goes_to(&consensus.plan, &n.target));
        if let Some(n) = doubted {
            let options = self.nickname_options(&n, &consensus)?;
            if !self.config.clarify && n.standing == Standing::Trusted {
                let p = pending(PendingKind::Choose(Vec::new()), None);
                let chosen = options.into_iter().next().unwrap_or(consensus);
                let mut r = self.act(&p, chosen, false, sink, times)?;
                r.rho = Some(rho);
                return Ok(r);
            }
            if self.config.clarify {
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
                let question = options_question(&lead, &labels);
                let p = pending(PendingKind::Choose(Vec::new()), Some(n.phrase));
                return Ok(self.ask(question, options, rho, &consensus.plan, p, sink));
            }
        }
        if self.config.clarify && (unclear || misaligned || in_doubt) {
            let unread = understood
                .interp
                .members
                .get(understood.interp.consensus_index)
                .map(|m| m.unread.join(" "))
                .unwrap_or_default();
            let about = match &verdict {
                Verdict::Clarify { about, .. } => about.clone(),
                _ if !unread.is_empty() => unread.clone(),
                _ => understood.text.clone(),
            };
            let options =
                self.ranked_options(&understood, &consensus.plan, &verdict, place_doubt)?;
            let source = if place_doubt {
                "destination"
            } else {
                source.as_str()
            };
            let lead = if !unread.is_empty() && !unclear {
                format!("I understood \"{}\" but not \"{unread}\".", consensus.label)
            } else if options.len() == 1 && !unclear {
                "Just to be sure.".to_string()
            } else {
                clarification_lead(&verdict, source)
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
            if attempts.max(times) >= self.config.max_clarifications {
                self.last_question = None;
                let mut r = TurnReport::new(OutcomeStatus::Failed);
                r.rho = Some(rho);
                r.reading = Some(consensus.plan.clone());
                Self::say(
                    sink,
                    &mut r,
                    format!(
                        "I'm sorry, I still don't understand \"{about}\". Could you say the whole command another way?"
                    ),
                );
                return Ok(r);
            }
            self.last_question = Some((first.clone(), times + 1));
            let question = if times == 0 {
                first
            } else {
                let narrower = self.narrower_lead(&about);
                if labels.is_empty() {
                    narrower
                } else {
                    options_question(&narrower, &labels)
                }
            };
            if !options.is_empty() {
                let phrase =
                    self.question_phrase(&understood, &verdict, &consensus.plan, place_doubt);
                let p = Pending {
                    only_misaligned: !unclear
                        && !in_doubt
                        && unread.is_empty()
                        && u_raw <= ask_above,
                    ..pending(PendingKind::Choose(Vec::new()), phrase)
                };
                return Ok(self.ask(question, options, rho, &consensus.plan, p, sink));
            }
            if unclear {
                let mut r = TurnReport::new(OutcomeStatus::Clarified);
                r.rho = Some(rho);
                r.asked = true;
                r.reading = Some(consensus.plan.clone());
                sink.emit(Event::Clarification {
                    question: question.clone(),
                    options: Vec::new(),
                    plans: Vec::new(),
                });
                r.said.push(question);
                return Ok(r);
            }
        }
        if let Verdict::Confirm(what) = &verdict {
            let question = format!("That would {what}. Shall I go ahead?");
            sink.emit(Event::Clarification {
                question: question.clone(),
                options: vec![consensus.label.clone()],
                plans: vec![consensus.plan.clone()],
            });
            let mut r = TurnReport::new(OutcomeStatus::Clarified);
            r.said.push(question);
            r.asked = true;
            r.rho = Some(rho);
            r.reading = Some(consensus.plan.clone());
            self.pending = Some(pending(PendingKind::Confirm(consensus), None));
            return Ok(r);
        }
        let p = pending(PendingKind::Choose(Vec::new()), None);
        let mut r = self.act(&p, consensus, false, sink, times)?;
        r.rho = Some(rho);
        Ok(r)
    }

    /// Asks `question` offering `options` about `reading`; `pending` (its
    /// kind replaced by the options) waits for the answer.
    fn ask(
        &mut self,
        question: String,
        options: Vec<ClarOption>,
        rho: f32,
        reading: &Plan,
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
        r.reading = Some(reading.clone());
        self.pending = Some(Pending {
            kind: PendingKind::Choose(options),
            ..pending
        });
        r
    }

    /// A second question about words that the first did not clear up: it
    /// names them and lists the world's names closest to them (or, with
    /// none close, what the robot can do).
    pub(super) fn narrower_lead(&self, about: &str) -> String {
        let near: Vec<String> = self
            .world
            .find_places(about, 0.3)
            .into_iter()
            .take(3)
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
        if text.split_whitespace().count() > 6 {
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

fn uncertainty_map(u: &Understood) -> sil_core::UncertaintyMap {
    // Attribute U to the slot the members disagree on.
    let plans: Vec<&Plan> = u.interp.members.iter().map(|m| &m.plan).collect();
    let mut dest = 0.0;
    let mut params = 0.0;
    let mut intent = 0.0;
    let first = plans.first().copied();
    for p in &plans {
        let Some(f) = first else { break };
        if *p == f {
            continue;
        }
        let kinds = |q: &Plan| -> Vec<std::mem::Discriminant<Step>> {
            q.steps.iter().map(std::mem::discriminant).collect()
        };
        if kinds(p) != kinds(f) {
            intent += 1.0;
        } else if places_of(p) != places_of(f) {
            dest += 1.0;
        } else {
            params += 1.0;
        }
    }
    let has_unresolved = plans.iter().any(|p| {
        places_of(p)
            .iter()
            .any(|r| matches!(r, PlaceRef::Unresolved { .. }))
    });
    if has_unresolved {
        dest += plans.len() as f32;
    }
    let n = plans.len().max(1) as f32;
    let scale = u.interp.u.max(0.01);
    if intent + params + dest == 0.0 {
        // The members agree: what doubt there is lies in the words.
        intent = 1.0 - u.interp.c_ling;
    }
    sil_core::UncertaintyMap::new(
        (intent / n).min(1.0) * scale,
        (params / n).min(1.0) * scale,
        (dest / n).min(1.0) * scale,
    )
}

/// The share of members whose plan goes to other places than the consensus.
fn place_disagreement(i: &Interpretation) -> f32 {
    let Some(c) = i.members.get(i.consensus_index) else {
        return 0.0;
    };
    let want = places_of(&c.plan);
    let differ = i
        .members
        .iter()
        .filter(|m| places_of(&m.plan) != want)
        .count();
    differ as f32 / i.members.len().max(1) as f32
}

pub(super) fn places_of(p: &Plan) -> Vec<PlaceRef> {
    sil_core::plan::places(&p.steps)
}

fn clarification_lead(verdict: &Verdict, source: &str) -> String {
    match verdict {
        Verdict::Clarify {
            slot: Slot::Destination,
            about,
        } => format!("I'm not sure where \"{about}\" is."),
        Verdict::Clarify { about, .. } => format!("I'm not sure what you mean by \"{about}\"."),
        _ if source == "destination" => "I'm not sure which place you mean.".into(),
        _ => match source {
            "destination" => "I'm not sure which place you mean.".into(),
            "parameters" => "I'm not sure how far or how much you mean.".into(),
            _ => "I'm not sure what you want me to do.".into(),
        },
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
