//! Learning from a resolved question or a correction (part of stage v):
//! the words the person used for a place become their learned nickname for
//! the place — or the class of object — they turned out to mean, φ gets
//! the triplet (utterance, meant plan, wrong plan), and a nickname that
//! turned out wrong loses evidence. The rule for using a nickname is in
//! [`crate::nicknames`].

use super::{now_ms, Agent, Interpreted};
use crate::clarify::ClarOption;
use crate::nicknames::{self, goes_to, phrase_key, targets, Nickname, Target};
use crate::safety::Verdict;
use crate::Result;
use sil_core::names::rank_names;
use sil_core::plan::{for_each_step_mut, named_places, PlaceRef, Plan, Slot, Step};
use sil_lang::grounding::{can_be_nickname, can_name};
use sil_memory::{LearnedName, Origin, TaughtKind, Teach};
use sil_models::phi::Triplet;

/// Longest span of words taken as the name of a place.
const SPAN_WORDS: usize = 4;
/// How closely a span must match a place's name to be the words that named it.
const SPAN_SCORE: f64 = 0.5;

/// Words of a place the person has yet to say what they meant by.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Resolving {
    /// The place words (a nickname key).
    pub phrase: String,
    /// The utterance they were said in.
    pub said: String,
    /// The reading that was wrong or unclear.
    pub wrong: Option<Plan>,
    /// How it was resolved: "clarification" or "correction".
    pub by: &'static str,
}

/// What a turn that resolved some words teaches.
#[derive(Debug, Default)]
pub(super) struct Lesson {
    /// The nickname's new evidence (written with the turn's episode).
    pub teach: Vec<Teach>,
    /// φ's triplet (utterance, meant plan, wrong plan).
    pub triplet: Option<Triplet>,
}

/// The one place or class of object `meant` goes to that `wrong` does not
/// (the one of `meant` when it has only one and there is no wrong reading).
fn resolved_target(meant: &Plan, wrong: Option<&Plan>) -> Option<Target> {
    let mut new = targets(meant);
    if let Some(w) = wrong {
        let old = targets(w);
        new.retain(|t| !old.contains(t));
    }
    new.dedup();
    match new.as_slice() {
        [one] => Some(one.clone()),
        _ => None,
    }
}

/// `plan` with its unclear destination — its first navigation to a place
/// nobody knows, else its first navigation — made a drive to an object of
/// `class`; a plan with no navigation becomes that drive.
pub(super) fn with_object(plan: &Plan, class: &str) -> Plan {
    let unresolved = |s: &Step| {
        matches!(
            s,
            Step::Navigate {
                to: PlaceRef::Unresolved { .. }
            }
        )
    };
    let mut p = plan.clone();
    let mut any_unresolved = false;
    for_each_step_mut(&mut p.steps.clone(), &mut |s| {
        any_unresolved |= unresolved(s)
    });
    let mut done = false;
    for_each_step_mut(&mut p.steps, &mut |s| {
        let hit = if any_unresolved {
            unresolved(s)
        } else {
            matches!(s, Step::Navigate { .. } | Step::MoveToObject { .. })
        };
        if hit && !done {
            *s = Step::MoveToObject {
                object: class.to_string(),
            };
            done = true;
        }
    });
    p.steps.retain(|s| !matches!(s, Step::Clarify { .. }));
    if !done || p.steps.is_empty() {
        return Plan::new(vec![Step::MoveToObject {
            object: class.to_string(),
        }]);
    }
    p
}

impl Agent {
    /// The person's standing nicknames said in `text`.
    pub(super) fn said_nicknames(&self, text: &str) -> Vec<Nickname> {
        if !self.config.learn_nicknames {
            return Vec::new();
        }
        nicknames::nicknames(&self.memory, &self.world)
            .into_iter()
            .filter(|n| nicknames::says(text, &n.phrase))
            .collect()
    }

    /// For a reading that only asks what to do, a member's reading of the
    /// words as going to a place nobody knows ("go to the brew room"), or
    /// to a place whose name the words only resemble: the question is then
    /// where the words' place is (the member's guess becomes unresolved).
    pub(super) fn destination_reading(&self, u: &Interpreted) -> Option<ClarOption> {
        let consensus = &u.options.get(u.consensus)?.plan;
        let asks_only = !consensus.steps.is_empty()
            && consensus.steps.iter().all(|s| {
                matches!(
                    s,
                    Step::Clarify {
                        slot: Slot::Intent,
                        ..
                    }
                )
            });
        if !asks_only {
            return None;
        }
        let read = u.options.iter().find_map(|o| {
            if o.plan
                .steps
                .iter()
                .any(|s| matches!(s, Step::Clarify { .. }))
            {
                return None;
            }
            let places = sil_core::plan::places(&o.plan.steps);
            if places
                .iter()
                .any(|p| matches!(p, PlaceRef::Unresolved { phrase } if can_name(phrase)))
            {
                return Some(o.clone());
            }
            let guess = named_places(&o.plan.steps).into_iter().next()?;
            let phrase = self.naming_words(&u.text, &o.plan)?;
            let strong = self
                .world
                .find_places(&phrase, sil_world::PLACE_NAME_SCORE)
                .iter()
                .any(|m| m.key == guess);
            if strong {
                return None;
            }
            let mut plan = o.plan.clone();
            sil_core::plan::for_each_place_mut(&mut plan.steps, &mut |r| {
                if matches!(r, PlaceRef::Named { name } if *name == guess) {
                    *r = PlaceRef::Unresolved {
                        phrase: phrase.clone(),
                    };
                }
            });
            Some(ClarOption {
                label: plan.paraphrase(),
                plan,
                z: Vec::new(),
                ..o.clone()
            })
        });
        read.or_else(|| self.corrected_place(u))
    }

    /// The object class `phrase` names, among those the robot has seen and
    /// the common ones.
    pub(super) fn seen_object_class(&self, phrase: &str) -> Option<String> {
        nicknames::object_class_among(phrase, self.seen.tracks().iter().map(|t| t.class.clone()))
    }

    /// "No, I meant the brew room" with a name nobody knows: the corrected
    /// command with its place unresolved, to be asked about; "no, I meant
    /// the microwave": the corrected command driving to the object.
    fn corrected_place(&self, u: &Interpreted) -> Option<ClarOption> {
        let r = self.resolving.as_ref().filter(|r| r.by == "correction")?;
        let phrase = phrase_key(&u.text);
        if phrase.split(' ').count() > SPAN_WORDS || !can_be_nickname(&phrase) {
            return None;
        }
        if let Some(class) = self.seen_object_class(&phrase) {
            let plan = r.wrong.as_ref().map_or_else(
                || with_object(&Plan::new(Vec::new()), &class),
                |w| with_object(w, &class),
            );
            return Some(ClarOption::offered(plan, "correction", true));
        }
        let unresolved = PlaceRef::Unresolved {
            phrase: phrase.clone(),
        };
        let first = r
            .wrong
            .as_ref()
            .and_then(|w| named_places(&w.steps).into_iter().next());
        let plan = match (&r.wrong, first) {
            (Some(w), Some(first)) => {
                let mut p = w.clone();
                sil_core::plan::for_each_place_mut(&mut p.steps, &mut |x| {
                    if matches!(x, PlaceRef::Named { name } if *name == first) {
                        *x = unresolved.clone();
                    }
                });
                p
            }
            _ => Plan::new(vec![Step::Navigate { to: unresolved }]),
        };
        Some(ClarOption::offered(plan, "correction", true))
    }

    /// The place words a question about `u` leaves to the person: the
    /// unclear destination's, a member's unknown place, or the words that
    /// named the reading's doubtful place.
    pub(super) fn question_phrase(
        &self,
        u: &Interpreted,
        verdict: &Verdict,
        reading: &Plan,
        place_doubt: bool,
    ) -> Option<String> {
        if let Verdict::Clarify {
            slot: Slot::Destination,
            about,
        } = verdict
        {
            let phrase = phrase_key(about);
            if can_be_nickname(&phrase) {
                return Some(phrase);
            }
        }
        let unknown = u.options.iter().find_map(|o| {
            sil_core::plan::places(&o.plan.steps)
                .into_iter()
                .find_map(|p| match p {
                    PlaceRef::Unresolved { phrase } if can_be_nickname(&phrase_key(&phrase)) => {
                        Some(phrase)
                    }
                    _ => None,
                })
        });
        if let Some(p) = unknown {
            return Some(phrase_key(&p));
        }
        if place_doubt {
            return self.naming_words(&u.text, reading);
        }
        None
    }

    /// The words of `text` that named the first place of `plan` (or, with
    /// none, the first object it drives to): a learned nickname for it,
    /// else the span that matches one of its names best.
    pub(super) fn naming_words(&self, text: &str, plan: &Plan) -> Option<String> {
        let target = targets(plan).into_iter().next()?;
        if let Some(n) = self
            .said_nicknames(text)
            .into_iter()
            .find(|n| n.target == target)
        {
            return Some(n.phrase);
        }
        let names: Vec<String> = match &target {
            Target::Place(k) => self.world.place(k)?.names().map(str::to_string).collect(),
            Target::Object(c) => vec![c.replace('_', " ")],
        };
        let words: Vec<&str> = text.split_whitespace().collect();
        let key = |a: usize, b: usize| phrase_key(&words[a..b].join(" "));
        let mut best: Option<(f64, usize, usize)> = None;
        for n in 1..=SPAN_WORDS.min(words.len()) {
            for start in 0..=words.len() - n {
                let span = key(start, start + n);
                if !can_be_nickname(&span) {
                    continue;
                }
                let entry = (target.key(), names.iter().map(String::as_str));
                let score = rank_names([entry], &span, SPAN_SCORE)
                    .first()
                    .map_or(0.0, |m| m.score);
                if score >= SPAN_SCORE && best.is_none_or(|(b, _, _)| score > b) {
                    best = Some((score, start, start + n));
                }
            }
        }
        // The whole name the words say, not the part that resembled one
        // ("blue nest", not "blue").
        let (_, mut a, mut b) = best?;
        while b < words.len() && can_be_nickname(&key(a, b + 1)) {
            b += 1;
        }
        while a > 0 && key(a - 1, b) != key(a, b) && can_be_nickname(&key(a - 1, b)) {
            a -= 1;
        }
        Some(key(a, b)).filter(|k| !k.is_empty())
    }

    /// The options of a cheap confirmation of nickname `n`: the reading
    /// with its place or object, then the consensus when it can be executed.
    pub(super) fn nickname_options(
        &self,
        n: &Nickname,
        consensus: &ClarOption,
    ) -> Result<Vec<ClarOption>> {
        let place = match &n.target {
            Target::Place(k) => k.clone(),
            Target::Object(class) => {
                let plan = with_object(&consensus.plan, class);
                let learned = ClarOption::offered(plan, "learned", false);
                return Ok(self.with_consensus(vec![learned], consensus));
            }
        };
        let has_unresolved = sil_core::plan::places(&consensus.plan.steps)
            .iter()
            .any(|p| matches!(p, PlaceRef::Unresolved { .. }));
        let asks_only = consensus
            .plan
            .steps
            .iter()
            .all(|s| matches!(s, Step::Clarify { .. }));
        let mut options = if asks_only {
            let plan = Plan::new(vec![Step::Navigate {
                to: PlaceRef::Named {
                    name: place.clone(),
                },
            }]);
            vec![ClarOption::offered(plan, "learned", false)]
        } else {
            self.substituted_where(&consensus.plan, vec![place], !has_unresolved)?
        };
        for o in &mut options {
            o.by = "learned".into();
        }
        Ok(self.with_consensus(options, consensus))
    }

    /// `options` and then the consensus, when it can be executed and is
    /// not among them.
    fn with_consensus(
        &self,
        mut options: Vec<ClarOption>,
        consensus: &ClarOption,
    ) -> Vec<ClarOption> {
        let executable = matches!(
            crate::safety::check_plan(&consensus.plan, &self.world, &self.robot.limits(), None),
            Verdict::Go
        );
        if executable && !options.iter().any(|o| o.plan == consensus.plan) {
            options.push(consensus.clone());
        }
        options
    }

    /// What executing `meant` for the words of `r` teaches: the nickname's
    /// evidence, and φ's triplet when there was a wrong reading.
    pub(super) fn lesson(&self, r: &Resolving, meant: &Plan) -> Result<Lesson> {
        let mut lesson = Lesson::default();
        let Some(target) = resolved_target(meant, r.wrong.as_ref()) else {
            return Ok(lesson);
        };
        let key = phrase_key(&r.phrase);
        if can_be_nickname(&key) && self.config.learn_nicknames {
            lesson.teach = self.nickname_evidence(r, key, &target);
        }
        if let Some(wrong) = r.wrong.as_ref().filter(|w| *w != meant) {
            let (m, w) = (meant.paraphrase(), wrong.paraphrase());
            let batch = [r.said.as_str(), m.as_str(), w.as_str()];
            let mut e = self.mpnet.embed(&batch)?.into_iter();
            if let (Some(anchor), Some(positive), Some(negative)) = (e.next(), e.next(), e.next()) {
                lesson.triplet = Some(Triplet {
                    anchor: anchor.into_vec(),
                    positive: positive.into_vec(),
                    negative: negative.into_vec(),
                });
            }
        }
        Ok(lesson)
    }

    /// The change to nickname `key`'s evidence when the words of `r` turned
    /// out to mean `target`.
    fn nickname_evidence(&self, r: &Resolving, key: String, target: &Target) -> Vec<Teach> {
        let mut teach = Vec::new();
        let now = now_ms();
        let names_it = match target {
            Target::Place(place) => self
                .world
                .find_places(&key, sil_world::PLACE_NAME_SCORE)
                .first()
                .is_some_and(|m| m.key == *place),
            Target::Object(class) => {
                nicknames::object_class_among(&key, [class.clone()]).as_ref() == Some(class)
            }
        };
        let existing = self
            .memory
            .learned()
            .get(&key)
            .and_then(|t| LearnedName::from_value(&t.value).ok());
        let next = match existing {
            Some(mut l) if l.target == *target => {
                l.confirm(&r.said, now);
                Some(l)
            }
            Some(mut l) => {
                l.contradict(now);
                if l.net() > 0 {
                    Some(l)
                } else if names_it {
                    teach.push(Teach::Forget {
                        kind: TaughtKind::Learned,
                        phrase: key.clone(),
                    });
                    None
                } else {
                    Some(LearnedName::new(target.clone(), &r.said, now))
                }
            }
            // Words that already name the place or object teach nothing new.
            None if names_it => None,
            None => Some(LearnedName::new(target.clone(), &r.said, now)),
        };
        if let Some(l) = next {
            teach.push(Teach::Define {
                kind: TaughtKind::Learned,
                phrase: key,
                value: l.to_value(),
                origin: Some(Origin {
                    by: r.by.to_string(),
                    said: r.said.clone(),
                }),
            });
        }
        teach
    }

    /// The nicknames said in `text` that led to `plan`, which the person
    /// said was wrong: each loses evidence, and one left with no more
    /// confirmations than contradictions is forgotten.
    pub(super) fn contradict_nicknames(&mut self, text: &str, plan: &Plan) -> Result<()> {
        let now = now_ms();
        let teach: Vec<Teach> = self
            .said_nicknames(text)
            .into_iter()
            .filter(|n| goes_to(plan, &n.target))
            .map(|n| {
                let mut l = n.evidence;
                l.contradict(now);
                if l.net() > 0 {
                    Teach::Define {
                        kind: TaughtKind::Learned,
                        phrase: n.phrase,
                        value: l.to_value(),
                        origin: Some(Origin {
                            by: "correction".into(),
                            said: text.to_string(),
                        }),
                    }
                } else {
                    Teach::Forget {
                        kind: TaughtKind::Learned,
                        phrase: n.phrase,
                    }
                }
            })
            .collect();
        if !teach.is_empty() {
            self.memory.teach(&teach)?;
        }
        Ok(())
    }
}
