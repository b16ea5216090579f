//! Stage v: learning after a turn — the beliefs, the episode, φ's triplet,
//! semantic memory's suggestions — and from a question not answered or a
//! turn said to be wrong.

use super::resolution::Lesson;
use super::{now_ms, Agent, DIALOGUE};
use crate::clarify::{ClarOption, Pending};
use crate::execute::Execution;
use crate::Result;
use sil_core::plan::{Plan, Step};
use sil_core::{EpisodeId, OutcomeStatus};
use sil_memory::{Origin, Teach};

/// MiniLM similarity above which a past successful command is φ's positive
/// for a triplet anchored on this one.
const POSITIVE_SIMILARITY: f32 = 0.7;
/// MiniLM similarity below which a past command is φ's negative (else the
/// most similar failed one is).
const NEGATIVE_SIMILARITY: f32 = 0.3;
/// The detail of an episode the person said was wrong.
const CORRECTED: &str = "the user said it was wrong";

impl Agent {
    /// Learning after a turn (DESIGN.md §2): s_t, the belief update and
    /// confidences, the human model, the episode with what it taught,
    /// semantic consolidation, one step of φ and task-shift detection.
    /// Returns an adaptive suggestion from semantic memory, if any.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn learn(
        &mut self,
        p: &Pending,
        option: &ClarOption,
        exec: &Execution,
        outcome: OutcomeStatus,
        clarified: bool,
        start_pose: sil_world::Pose,
        start_area: Option<String>,
        lesson: Lesson,
    ) -> Result<Option<String>> {
        let success = outcome == OutcomeStatus::Succeeded;
        // The beliefs learn whether the command was understood. A plan the
        // world stopped (an obstacle, no path, an object not seen) is still
        // the plan that was meant as far as anyone said — a correction ("no,
        // I meant …") or a stop says otherwise, and they are learned as
        // failures. Counting the world's refusals as misunderstandings made
        // one failed navigation lower k^H below τ_mis, and every following
        // command was asked back instead of run.
        let understood = if outcome == OutcomeStatus::Interrupted {
            0.0
        } else {
            1.0
        };
        let task_type = task_type(&option.plan);
        let mut rho = 0.0;
        if let Some(b) = self.state.beliefs.as_mut() {
            if self.config.adapt {
                b.update(&p.z, &option.z, understood)?;
                b.record_outcome(understood, p.uncertainty);
                if let Some(m) = b.human_model_mut() {
                    m.observe(&p.utterance);
                }
            }
            rho = b.alignment();
        }
        // Dialogue context for the next turns.
        self.dialogue.push_back(p.u.clone());
        while self.dialogue.len() > DIALOGUE {
            self.dialogue.pop_front();
        }
        let named = sil_core::plan::named_places(&option.plan.steps);
        // The dialogue's referents: the places the plan named; for a plan
        // without one, the area it ended in (not the corridors passed through).
        let referents: Vec<String> = if named.is_empty() {
            exec.visits.last().cloned().into_iter().collect()
        } else {
            named
        };
        for key in &referents {
            if let Some(place) = self.world.place(key) {
                let k = place.key.clone();
                self.state.recent_places.retain(|x| *x != k);
                self.state.recent_places.insert(0, k);
            }
        }
        self.state.recent_places.truncate(5);
        // The area a motion ended in is the last visited one.
        if let Some(k) = exec.visits.last() {
            self.state.visited_places.retain(|x| x != k);
            self.state.visited_places.insert(0, k.clone());
            self.state.visited_places.truncate(5);
        }
        if !exec.question_only {
            self.state.last_plan = Some(option.plan.clone());
        }
        if !self.config.adapt && !self.config.episodic {
            // The static baseline keeps nothing.
            return Ok(None);
        }
        let Some(b) = self.state.beliefs.as_ref() else {
            return Ok(None);
        };
        let episode = sil_core::Episode {
            user: self.memory.user().to_string(),
            timestamp_ms: now_ms(),
            input: p.utterance.clone(),
            response: exec.said.join(" "),
            context: sil_core::ExecutionContext {
                pose: [start_pose.x, start_pose.y, start_pose.yaw],
                place: start_area,
                plan: serde_json::to_value(&option.plan).ok(),
                outcome,
                detail: exec.failure.clone().unwrap_or_default(),
                visits: exec.visits.clone(),
            },
            task_type: task_type.clone(),
            clarification_asked: clarified,
            latent: p.z.clone(),
            human: sil_core::BeliefSnapshot::of(&b.human),
            agent: sil_core::BeliefSnapshot::of(&b.agent),
            rho,
            success,
        };
        // What is taught remembers who read the words so, and the words.
        let teach: Vec<Teach> = exec
            .teach
            .iter()
            .cloned()
            .map(|mut t| {
                if let Teach::Define { origin, .. } = &mut t {
                    *origin = Some(Origin {
                        by: option.by.clone(),
                        said: p.utterance.clone(),
                    });
                }
                t
            })
            .chain(lesson.teach)
            .collect();
        if self.config.episodic {
            // A resolved question's own triplet (utterance, meant, wrong)
            // before one drawn from memory.
            let triplet = match lesson.triplet {
                Some(t) if self.config.adapt => Some(t),
                _ if self.config.adapt => self.triplet(&p.utterance, &p.u)?,
                _ => None,
            };
            let id = self.memory.record(episode, &teach)?;
            self.last_episode = Some(id);
            self.u_cache.insert(p.utterance.clone(), p.u.clone());
            if self.config.adapt {
                self.learner
                    .record(sil_models::phi::Interaction { success, triplet })?;
            }
        } else {
            self.memory.teach(&teach)?;
            if self.config.adapt {
                self.learner.record(sil_models::phi::Interaction {
                    success,
                    triplet: None,
                })?;
            }
        }
        if let Some(dir) = &self.state_dir {
            self.state.seen = self.seen.tracks().to_vec();
            // The turn is stored: a state file that cannot be written (a full
            // disk) is said in the log, and the turn keeps its outcome.
            if let Err(e) = self.state.save(dir) {
                tracing::warn!("could not save the session state: {e}");
            }
        }
        Ok(self.suggestion(&task_type, &option.plan, success))
    }

    /// The MiniLM embedding of `text`, through the agent's cache of past commands.
    pub(super) fn similarity_vector(&mut self, text: &str) -> Result<Vec<f32>> {
        if let Some(v) = self.similar_cache.get(text) {
            return Ok(v.clone());
        }
        let v = self.minilm.embed_one(text)?.into_vec();
        self.similar_cache.insert(text.to_string(), v.clone());
        Ok(v)
    }

    /// A past successful, similar command and a dissimilar or failed one,
    /// as φ's training triplet anchored on this command.
    pub(super) fn triplet(
        &mut self,
        text: &str,
        u: &[f32],
    ) -> Result<Option<sil_models::phi::Triplet>> {
        let anchor = self.similarity_vector(text)?;
        let window = self.config.triplet_window;
        let recent: Vec<String> = self
            .memory
            .episodes()
            .rev()
            .take(window)
            .map(|(_, e)| e.input.clone())
            .collect();
        let missing: Vec<&str> = recent
            .iter()
            .filter(|t| !self.similar_cache.contains_key(*t))
            .map(String::as_str)
            .collect();
        if !missing.is_empty() {
            let embedded = self.minilm.embed(&missing)?;
            for (t, e) in missing.iter().zip(embedded) {
                self.similar_cache.insert((*t).to_string(), e.into_vec());
            }
        }
        // The caches hold only what the window can use: they stay bounded
        // however long the session runs.
        let keep: std::collections::HashSet<&str> =
            recent.iter().map(String::as_str).chain([text]).collect();
        self.similar_cache.retain(|k, _| keep.contains(k.as_str()));
        self.u_cache.retain(|k, _| keep.contains(k.as_str()));
        let cache = &self.similar_cache;
        let ids = self.memory.triplet_for(
            |input| {
                cache
                    .get(input)
                    .map_or(f32::NAN, |v| sil_core::vector::dot(v, &anchor))
            },
            POSITIVE_SIMILARITY,
            NEGATIVE_SIMILARITY,
        );
        let Some(ids) = ids else {
            return Ok(None);
        };
        let mut input_u = |id: EpisodeId| -> Result<Option<Vec<f32>>> {
            let Some(e) = self.memory.episode(id) else {
                return Ok(None);
            };
            if let Some(v) = self.u_cache.get(&e.input) {
                return Ok(Some(v.clone()));
            }
            let v = self.mpnet.embed_one(&e.input)?.into_vec();
            self.u_cache.insert(e.input.clone(), v.clone());
            Ok(Some(v))
        };
        let (Some(positive), Some(negative)) = (input_u(ids.positive)?, input_u(ids.negative)?)
        else {
            return Ok(None);
        };
        Ok(Some(sil_models::phi::Triplet {
            anchor: u.to_vec(),
            positive,
            negative,
        }))
    }

    /// An adaptive suggestion from semantic memory after a task.
    pub(super) fn suggestion(&self, task_type: &str, plan: &Plan, success: bool) -> Option<String> {
        if !self.config.episodic || task_type == "question" || task_type == "teach" {
            return None;
        }
        let patterns = self.memory.semantic(task_type)?;
        if success {
            // Semantic memory keys a plan by its stored JSON value.
            let key = serde_json::to_value(plan).ok()?.to_string();
            let top = patterns.success_patterns.iter().find(|p| p.key == key)?;
            let taught = self
                .memory
                .procedures()
                .current
                .values()
                .any(|t| serde_json::to_value(&plan.steps).ok().as_ref() == Some(&t.value));
            (top.count >= 3 && top.count % 3 == 0 && !taught).then(|| {
                format!(
                    "You've asked me this {} times. You can give it a short name: say \"<name> means {}\".",
                    top.count, top.example
                )
            })
        } else {
            let top = patterns.failure_patterns.first()?;
            (top.count >= 2).then(|| {
                format!(
                    "This kind of task has failed {} times for the same reason; another route or place may work better.",
                    top.count
                )
            })
        }
    }

    /// A question the human answered with something else: the agent's
    /// confidence in its reading falls (the human did nothing wrong).
    pub(super) fn learn_abandoned(&mut self) -> Result<()> {
        if let Some(b) = self.state.beliefs.as_mut() {
            if self.config.adapt {
                let down = self.config.core.confidence.agent_down;
                let k = b.agent.k();
                b.agent.set_k(k - down * k);
            }
        }
        Ok(())
    }

    /// The utterance and plan of the turn before this one, when it was
    /// stored and not already said to be wrong.
    pub(super) fn previous_turn(&self) -> Option<(String, Plan)> {
        let e = self.memory.episode(self.last_episode?)?;
        if !e.success && e.context.outcome == OutcomeStatus::Failed && e.context.detail == CORRECTED
        {
            return None;
        }
        let plan = serde_json::from_value::<Plan>(e.context.plan.clone()?).ok()?;
        Some((e.input.clone(), plan))
    }

    /// Forgets one taught alias (`Procedure`), preference or learned
    /// nickname of this person, as `sil memory forget` does; `false` when
    /// there is no such entry.
    pub fn forget(&mut self, kind: sil_memory::TaughtKind, phrase: &str) -> Result<bool> {
        if self.memory.table(kind).get(phrase).is_none() {
            return Ok(false);
        }
        self.memory.teach(&[Teach::Forget {
            kind,
            phrase: phrase.to_string(),
        }])?;
        Ok(true)
    }

    /// Forgets episode `id` of this person (the page's memory view) and the
    /// cached embeddings of its words; `false` when there is no such episode.
    pub fn forget_episode(&mut self, id: EpisodeId) -> Result<bool> {
        let Some(input) = self.memory.episode(id).map(|e| e.input.clone()) else {
            return Ok(false);
        };
        if !self.memory.forget_episode(id)? {
            return Ok(false);
        }
        self.u_cache.remove(&input);
        self.similar_cache.remove(&input);
        if self.last_episode == Some(id) {
            self.last_episode = None;
        }
        Ok(true)
    }

    /// Forgets the co-adaptation (`reset_adaptation`): the shared beliefs,
    /// their influence matrices and the human model start afresh at the
    /// next command. Memory and φ are kept.
    pub fn reset_adaptation(&mut self) -> Result<()> {
        self.state.beliefs = None;
        self.save()
    }

    /// "No, I meant …": the previous turn failed.
    pub(super) fn mark_previous_failed(&mut self) -> Result<()> {
        if let Some(b) = self.state.beliefs.as_mut() {
            if self.config.adapt {
                b.record_outcome(0.0, 0.0);
            }
        }
        if let (Some(id), true) = (self.last_episode, self.config.episodic) {
            self.memory.mark_failed(id, CORRECTED)?;
        }
        if self.config.adapt {
            self.learner.record(sil_models::phi::Interaction {
                success: false,
                triplet: None,
            })?;
        }
        Ok(())
    }
}

/// The task type of a plan, for semantic memory.
pub fn task_type(plan: &Plan) -> String {
    fn kind(s: &Step) -> &'static str {
        match s {
            Step::Answer { .. }
            | Step::ReportCoordinates
            | Step::ReportOrientation
            | Step::DescribeSurroundings
            | Step::SendImage => "question",
            Step::TeachAlias { .. } | Step::TeachPreference { .. } | Step::Forget { .. } => "teach",
            Step::RunAlias { .. } => "alias",
            Step::If { .. } => "conditional",
            Step::Navigate { .. } | Step::GoTo { .. } | Step::MoveToObject { .. } => "navigate",
            Step::Clarify { .. } => "clarify",
            _ => "motion",
        }
    }
    let kinds: Vec<&str> = plan.steps.iter().map(kind).collect();
    for k in [
        "teach",
        "conditional",
        "alias",
        "navigate",
        "motion",
        "question",
    ] {
        if kinds.contains(&k) {
            return k.to_string();
        }
    }
    "motion".into()
}
