//! [`Agent`]: the SIL turn (DESIGN.md §2) — embed → AttnPool → φ → ensemble
//! → beliefs and ρ → clarification or safety check → robot → reply →
//! learning — with the clarification protocol across turns.

use crate::clarify::{read_answer, Answer, ClarOption, Pending, PendingKind};
use crate::config::AgentConfig;
use crate::context::{build_context, ContextInputs};
use crate::events::{BeliefMetrics, Event, EventSink};
use crate::execute::{area_of, Execution, Executor, StopHandle};
use crate::feedback::{correction, Correction};
use crate::lock::PersonLock;
use crate::reply::{options_question, Style};
use crate::robot::Robot;
use crate::safety::{self, Verdict};
use crate::state::SessionState;
use crate::store::AnyStore;
use crate::timing::{Stage, StageTimes};
use crate::{Error, Result};
use sil_core::clarify::{rank_candidates, Candidate as RankCandidate};
use sil_core::plan::{PlaceRef, Plan, Setting, Slot, Step};
use sil_core::{Embedder, EpisodeId, OutcomeStatus, SharedBeliefs};
use sil_lang::{Ensemble, Interpretation, Interpreter, Utterance};
use sil_memory::{Memory, MemoryStore, Origin, Query, Teach};
use sil_models::phi::{attn_pool, AttnPoolConfig, LearnerConfig, OnlineLearner};
use sil_world::perception::{SemanticMap, TrackerConfig};
use sil_world::World;
use std::collections::{HashMap, VecDeque};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Utterances of the dialogue kept for AttnPool.
const DIALOGUE: usize = 8;
/// MiniLM similarity a past command needs to be offered as an option.
const RETRIEVED_SIMILARITY: f32 = 0.6;
/// Turns between automatic saves of the session state and φ.
const SAVE_EVERY: u64 = 10;

/// What the agent is built from.
pub struct AgentParts {
    /// The world model (map and places; its objects are the simulator's ground truth).
    pub world: Arc<World>,
    /// The robot it drives.
    pub robot: Box<dyn Robot>,
    /// The interpreter behind the ensemble.
    pub interpreter: Arc<dyn Interpreter>,
    /// The sentence embedder of φ's input (all-mpnet-base-v2, 768-d).
    pub mpnet: Arc<dyn Embedder>,
    /// The embedder of paraphrases and similarities (all-MiniLM-L6-v2).
    pub minilm: Arc<dyn Embedder>,
    /// Where memory lives.
    pub store: Box<dyn MemoryStore + Send>,
    /// Whose memory.
    pub user: String,
    /// Where φ's checkpoints and the session state live (`None`: nothing persists but memory).
    pub state_dir: Option<PathBuf>,
    /// Settings.
    pub config: AgentConfig,
}

/// What one turn did.
#[derive(Debug, Clone, PartialEq)]
pub struct TurnReport {
    /// How it ended.
    pub outcome: OutcomeStatus,
    /// Everything the agent said.
    pub said: Vec<String>,
    /// Whether a clarification question is open after it.
    pub asked: bool,
    /// ρ of the turn (None when nothing was interpreted).
    pub rho: Option<f32>,
    /// The plan it executed, in words (None when it executed none).
    pub plan: Option<String>,
    /// The plan of the reading it acted on or asked about: the consensus,
    /// or the option that was chosen (None when nothing was interpreted).
    pub reading: Option<Plan>,
    /// Places entered.
    pub visits: Vec<String>,
    /// Highest speed, m/s.
    pub max_speed_mps: f64,
    /// The path driven.
    pub path: Vec<sil_world::Point>,
    /// Time per stage.
    pub times: StageTimes,
}

impl TurnReport {
    fn new(outcome: OutcomeStatus) -> Self {
        Self {
            outcome,
            said: Vec::new(),
            asked: false,
            rho: None,
            plan: None,
            reading: None,
            visits: Vec::new(),
            max_speed_mps: 0.0,
            path: Vec::new(),
            times: StageTimes::default(),
        }
    }

    /// Whether the turn achieved what was asked.
    pub fn success(&self) -> bool {
        self.outcome == OutcomeStatus::Succeeded
    }
}

/// One interpreted command, before acting.
struct Understood {
    text: String,
    u: Vec<f32>,
    z: Vec<f32>,
    interp: Interpretation,
    options: Vec<ClarOption>,
    consensus: usize,
}

/// The SIL agent.
pub struct Agent {
    config: AgentConfig,
    world: Arc<World>,
    robot: Box<dyn Robot>,
    seen: SemanticMap,
    memory: Memory<AnyStore>,
    ensemble: Ensemble,
    mpnet: Arc<dyn Embedder>,
    minilm: Arc<dyn Embedder>,
    learner: OnlineLearner,
    state: SessionState,
    state_dir: Option<PathBuf>,
    dialogue: VecDeque<Vec<f32>>,
    pending: Option<Pending>,
    stop: StopHandle,
    /// MiniLM embeddings of past inputs (for φ's triplets), by input text.
    similar_cache: HashMap<String, Vec<f32>>,
    /// MPNet embeddings of past inputs, by input text.
    u_cache: HashMap<String, Vec<f32>>,
    last_episode: Option<EpisodeId>,
    turns: u64,
    /// The last question asked and how often in a row (a question that did
    /// not help is narrowed, never repeated word for word).
    last_question: Option<(String, usize)>,
    /// This process's hold on the person's state folder.
    _lock: Option<PersonLock>,
}

impl Agent {
    /// An agent from its parts; resumes φ and the session state from
    /// `state_dir` and the user's memory from the store.
    pub fn new(parts: AgentParts) -> Result<Self> {
        let AgentParts {
            world,
            robot,
            interpreter,
            mpnet,
            minilm,
            store,
            user,
            state_dir,
            config,
        } = parts;
        if mpnet.dim() != sil_models::phi::INPUT_DIM {
            return Err(Error::Config(format!(
                "φ takes {}-d sentence embeddings; the embedder gives {}",
                sil_models::phi::INPUT_DIM,
                mpnet.dim()
            )));
        }
        let user = user.trim().to_string();
        sil_memory::check_user(&user).map_err(Error::Config)?;
        let lock = match &state_dir {
            Some(d) => Some(PersonLock::acquire(d, &user)?),
            None => None,
        };
        let memory = Memory::open(AnyStore(store), &user, config.memory.clone())?;
        let mut learner_config = LearnerConfig {
            seed: config.seed,
            ..LearnerConfig::default()
        };
        learner_config.train.ewc = config.ewc;
        let phi_dir = state_dir.as_ref().map(|d| d.join("phi"));
        let learner = OnlineLearner::open(phi_dir.as_deref(), learner_config)?;
        let state = match &state_dir {
            Some(d) => SessionState::load(d, &config.core)?,
            None => SessionState::default(),
        };
        let mut ensemble_config = config.ensemble.clone();
        ensemble_config.seed = config.seed;
        let ensemble = Ensemble::new(interpreter, minilm.clone(), ensemble_config)?;
        let seen = SemanticMap::from_tracks(state.seen.clone(), TrackerConfig::default());
        Ok(Self {
            seen,
            config,
            world,
            robot,
            memory,
            ensemble,
            mpnet,
            minilm,
            learner,
            state,
            state_dir,
            dialogue: VecDeque::new(),
            pending: None,
            stop: StopHandle::default(),
            similar_cache: HashMap::new(),
            u_cache: HashMap::new(),
            last_episode: None,
            turns: 0,
            last_question: None,
            _lock: lock,
        })
    }

    /// The settings.
    pub fn config(&self) -> &AgentConfig {
        &self.config
    }

    /// The world model.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The robot.
    pub fn robot(&self) -> &dyn Robot {
        self.robot.as_ref()
    }

    /// The memory.
    pub fn memory(&self) -> &Memory<AnyStore> {
        &self.memory
    }

    /// The beliefs (None before the first command).
    pub fn beliefs(&self) -> Option<&SharedBeliefs> {
        self.state.beliefs.as_ref()
    }

    /// The agent's perception map.
    pub fn semantic_map(&self) -> &SemanticMap {
        &self.seen
    }

    /// The online learner (φ).
    pub fn learner(&self) -> &OnlineLearner {
        &self.learner
    }

    /// A handle that stops the current motion from another thread.
    pub fn stop_handle(&self) -> StopHandle {
        self.stop.clone()
    }

    /// Whether a clarification question is open.
    pub fn is_waiting(&self) -> bool {
        self.pending.is_some()
    }

    /// Writes φ's checkpoint and the session state (beliefs, influence
    /// matrices, human model, reply settings) to the state folder.
    pub fn save(&mut self) -> Result<()> {
        if let Some(dir) = &self.state_dir {
            self.learner.checkpoint()?;
            self.state.seen = self.seen.tracks().to_vec();
            self.state.save(dir)?;
        }
        Ok(())
    }

    /// The explicit "task completed": φ consolidates the task (EWC) and checkpoints.
    pub fn task_completed(&mut self) -> Result<()> {
        self.learner.task_completed()?;
        Ok(())
    }

    fn style(&self) -> Style {
        let terse = self.state.terse.unwrap_or_else(|| {
            self.state
                .beliefs
                .as_ref()
                .and_then(|b| match &b.human.model {
                    sil_core::ActorModel::Human(m) => Some(m.prefers_terse()),
                    _ => None,
                })
                .unwrap_or(false)
        });
        if terse {
            Style::Terse
        } else {
            Style::Normal
        }
    }

    /// One turn: the human says `text`; events go to `sink`.
    pub fn turn(&mut self, text: &str, sink: &mut dyn EventSink) -> TurnReport {
        self.stop.clear();
        let mut times = StageTimes::default();
        let t0 = Instant::now();
        let mut report = match self.turn_inner(text, sink, &mut times) {
            Ok(r) => r,
            Err(e) => {
                // Nothing an utterance does may crash the session: say what broke.
                tracing::warn!("turn failed: {e}");
                let text = format!("Sorry, something went wrong on my side: {e}");
                sink.emit(Event::Reply { text: text.clone() });
                let mut r = TurnReport::new(OutcomeStatus::Failed);
                r.said.push(text);
                r
            }
        };
        times.add(Stage::Total, t0.elapsed());
        report.times = times;
        sink.emit(Event::Done {
            success: report.success(),
            outcome: outcome_name(report.outcome).into(),
        });
        self.turns += 1;
        if self.turns.is_multiple_of(SAVE_EVERY) {
            if let Err(e) = self.save() {
                tracing::warn!("could not save the session: {e}");
            }
        }
        report
    }

    fn say(sink: &mut dyn EventSink, report: &mut TurnReport, text: impl Into<String>) {
        let text = text.into();
        report.said.push(text.clone());
        sink.emit(Event::Reply { text });
    }

    fn turn_inner(
        &mut self,
        text: &str,
        sink: &mut dyn EventSink,
        times: &mut StageTimes,
    ) -> Result<TurnReport> {
        let trimmed = text.trim();
        if trimmed.is_empty() {
            let mut r = TurnReport::new(OutcomeStatus::Failed);
            Self::say(
                sink,
                &mut r,
                "I didn't hear a command. Try, for example, \"go to the kitchen\".",
            );
            return Ok(r);
        }
        if let Err(e) = Utterance::new(trimmed) {
            let mut r = TurnReport::new(OutcomeStatus::Failed);
            Self::say(sink, &mut r, format!("I can't take that: {e}."));
            return Ok(r);
        }
        if safety::is_stop(trimmed) {
            self.robot.stop();
            let mut r = TurnReport::new(OutcomeStatus::Interrupted);
            let stop = Plan::new(vec![Step::Stop]);
            r.plan = Some(stop.paraphrase());
            r.reading = Some(stop);
            let text = if self.pending.take().is_some() {
                "Okay, cancelled. What would you like me to do?"
            } else {
                "Stopped."
            };
            Self::say(sink, &mut r, text);
            return Ok(r);
        }
        let mut text = trimmed.to_string();
        if let Some(c) = correction(trimmed) {
            // With a question open, "no, I meant …" answers it by a new
            // instruction; otherwise it says the previous turn was wrong.
            match self.pending.take() {
                Some(_) => self.learn_abandoned()?,
                None => self.mark_previous_failed()?,
            }
            match c {
                Correction::Only => {
                    let mut r = TurnReport::new(OutcomeStatus::Failed);
                    Self::say(sink, &mut r, "Sorry about that. What did you mean?");
                    return Ok(r);
                }
                Correction::Instead(rest) => text = rest,
            }
        }
        if let Some(pending) = self.pending.take() {
            let answered = decision_time(times, |times| {
                self.answer_pending(&text, pending, sink, times)
            })?;
            if let Some(r) = answered {
                return Ok(r);
            }
        }
        let understood = self.understand(&text, times)?;
        // Say when the configured interpreter did not answer, and why.
        let note = understood.interp.fallback.as_ref().map(|why| {
            format!(
                "(The {} interpreter answered instead: {why}.)",
                understood.interp.backend
            )
        });
        if let Some(n) = &note {
            sink.emit(Event::Reply { text: n.clone() });
        }
        let mut report = decision_time(times, |times| self.decide(understood, 0, sink, times))?;
        if let Some(n) = note {
            report.said.insert(0, n);
        }
        Ok(report)
    }

    /// The human's reply to an open question; `None` when it is a new instruction.
    fn answer_pending(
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
                let option = match pending.kind.clone() {
                    PendingKind::Choose(mut o) => o.swap_remove(i),
                    PendingKind::Confirm(o) => o,
                };
                if let Some(b) = self.state.beliefs.as_mut() {
                    if self.config.adapt {
                        b.clarification_resolved();
                    }
                }
                let r = self.act(&pending, option, true, sink, times)?;
                Ok(Some(r))
            }
            Answer::Decline => {
                // The question did not help: a negative episode for φ and memory.
                self.learn_abandoned()?;
                let mut r = TurnReport::new(OutcomeStatus::Failed);
                Self::say(
                    sink,
                    &mut r,
                    "Okay, I won't do that. What would you like me to do?",
                );
                Ok(Some(r))
            }
            Answer::NewInstruction => {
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

    /// An answer that only names a place ("the kitchen") fills the unclear
    /// destination of the pending command.
    fn named_place_answer(&self, text: &str, pending: &Pending) -> Result<Option<ClarOption>> {
        let Some(template) = &pending.template else {
            return Ok(None);
        };
        if text.split_whitespace().count() > 6 {
            return Ok(None);
        }
        let Some(best) = self.world.find_places(text, 0.85).into_iter().next() else {
            return Ok(None);
        };
        Ok(self
            .substituted(template, vec![best.key])?
            .into_iter()
            .next())
    }

    /// Embedding, pooling, φ, context and the ensemble.
    fn understand(&mut self, text: &str, times: &mut StageTimes) -> Result<Understood> {
        // Interpret first: the utterance and the consensus paraphrase then
        // go through MPNet in one batch, and C_ctx joins U once φ's latent
        // is known.
        let t = Instant::now();
        let mut ctx = build_context(ContextInputs {
            world: &self.world,
            seen: &self.seen,
            memory: &self.memory,
            here: area_of(&self.world, self.robot.pose().point()),
            recent_places: &self.state.recent_places,
            visited_places: &self.state.visited_places,
            last_plan: self.state.last_plan.as_ref(),
            episodic: self.config.episodic,
            preferences: self.config.core.ablation.preference_model,
            max_similarity: None,
        });
        ctx.ask_missing_angle = self.config.ask_missing_angle;
        let x = Utterance::new(text)?;
        let mut interp = self.ensemble.interpret(&x, &ctx)?;
        times.add(Stage::Interpret, t.elapsed());
        let t = Instant::now();
        let mut embedded = self
            .mpnet
            .embed(&[text, interp.consensus_paraphrase.as_str()])?
            .into_iter();
        let (Some(u), Some(v)) = (embedded.next(), embedded.next()) else {
            return Err(Error::Config(
                "the embedder returned too few embeddings".into(),
            ));
        };
        let u = u.into_vec();
        times.add(Stage::Embed, t.elapsed());
        let t = Instant::now();
        let z = self.encode(&u)?;
        let z_consensus = self.encode(v.as_slice())?;
        let max_similarity = if self.config.episodic {
            self.memory.max_similarity(&z)?
        } else {
            None
        };
        self.ensemble.rescore_context(&mut interp, max_similarity);
        times.add(Stage::Encode, t.elapsed());
        if self.state.beliefs.is_none() {
            self.state.beliefs = Some(SharedBeliefs::new(&z, self.config.core.clone())?);
        }
        let t = Instant::now();
        let (mut options, consensus) = self.candidates(text, &interp, &z)?;
        if let Some(o) = options.get_mut(consensus) {
            if o.label == interp.consensus_paraphrase {
                o.z = z_consensus;
            }
        }
        times.add(Stage::Candidates, t.elapsed());
        Ok(Understood {
            text: text.to_string(),
            u,
            z,
            interp,
            options,
            consensus,
        })
    }

    fn encode(&self, u: &[f32]) -> Result<Vec<f32>> {
        let history: Vec<&[f32]> = self.dialogue.iter().map(Vec::as_slice).collect();
        let h = attn_pool(u, &history, &AttnPoolConfig::default())?;
        Ok(self.learner.encode(&h)?)
    }

    /// The ensemble's distinct plans (with their support and latents), then
    /// executable plans of similar past episodes (belief-aware retrieval).
    fn candidates(
        &mut self,
        text: &str,
        interp: &Interpretation,
        z: &[f32],
    ) -> Result<(Vec<ClarOption>, usize)> {
        let mut plans: Vec<(Plan, String, f32, String)> = Vec::new();
        let mut consensus = 0;
        for (i, m) in interp.members.iter().enumerate() {
            match plans.iter_mut().position(|(p, _, _, _)| *p == m.plan) {
                Some(k) => {
                    plans[k].2 += m.support;
                    if i == interp.consensus_index {
                        consensus = k;
                    }
                }
                None => {
                    if i == interp.consensus_index {
                        consensus = plans.len();
                    }
                    plans.push((
                        m.plan.clone(),
                        m.paraphrase.clone(),
                        m.support,
                        m.by.clone(),
                    ));
                }
            }
        }
        if self.config.episodic {
            if let Some(b) = &self.state.beliefs {
                let hits = self.memory.retrieve(&Query {
                    latent: z,
                    agent_z: b.agent.z(),
                    agent_k: b.agent.k(),
                })?;
                // Successful past commands with a readable plan, best first.
                let found: Vec<(String, Plan, f32)> = hits
                    .iter()
                    .filter_map(|hit| {
                        let e = self.memory.episode(hit.id).filter(|e| e.success)?;
                        let plan = serde_json::from_value::<Plan>(e.context.plan.clone()?).ok()?;
                        Some((e.input.clone(), plan, hit.probability))
                    })
                    .collect();
                let said = self.similarity_vector(text)?;
                for (input, plan, probability) in found {
                    // Offered only when the past command also reads like this one.
                    let past = self.similarity_vector(&input)?;
                    if sil_core::vector::dot(&said, &past) < RETRIEVED_SIMILARITY {
                        continue;
                    }
                    if !plans.iter().any(|(p, _, _, _)| *p == plan) {
                        let words = plan.paraphrase();
                        plans.push((plan, words, probability * 0.5, "memory".into()));
                    }
                }
            }
        }
        let options = plans
            .into_iter()
            .map(|(plan, label, score, by)| ClarOption {
                plan,
                label,
                z: Vec::new(),
                score,
                from_interpreter: true,
                by,
            })
            .collect();
        Ok((options, consensus))
    }

    /// φ of the paraphrase of every option that has no latent yet, in one
    /// MPNet batch (computed only for options that are offered or executed).
    fn with_latents(&self, options: &mut [ClarOption]) -> Result<()> {
        let missing: Vec<usize> = (0..options.len())
            .filter(|&i| options[i].z.is_empty())
            .collect();
        if missing.is_empty() {
            return Ok(());
        }
        let labels: Vec<&str> = missing.iter().map(|&i| options[i].label.as_str()).collect();
        let embedded = self.mpnet.embed(&labels)?;
        for (i, v) in missing.into_iter().zip(embedded) {
            options[i].z = self.encode(v.as_slice())?;
        }
        Ok(())
    }

    /// Acts on an understood command: executes, asks, or refuses.
    fn decide(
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
        let misaligned = beliefs.is_misaligned(u_raw);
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
        let mut consensus = understood.options[understood.consensus].clone();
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
        let pending = |kind| Pending {
            utterance: understood.text.clone(),
            u: understood.u.clone(),
            z: understood.z.clone(),
            uncertainty: u_raw,
            kind,
            attempts: attempts + 1,
            template: template.clone(),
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
            let options = self.ranked_options(&understood, &verdict, place_doubt)?;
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
                sink.emit(Event::Clarification {
                    question: question.clone(),
                    options: labels,
                    plans: options.iter().map(|o| o.plan.clone()).collect(),
                });
                let mut r = TurnReport::new(OutcomeStatus::Clarified);
                r.said.push(question);
                r.asked = true;
                r.rho = Some(rho);
                r.reading = Some(consensus.plan.clone());
                self.pending = Some(pending(PendingKind::Choose(options)));
                return Ok(r);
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
            self.pending = Some(pending(PendingKind::Confirm(consensus)));
            return Ok(r);
        }
        let p = pending(PendingKind::Choose(Vec::new()));
        let mut r = self.act(&p, consensus, false, sink, times)?;
        r.rho = Some(rho);
        Ok(r)
    }

    /// A second question about words that the first did not clear up: it
    /// names them and lists the world's names closest to them (or, with
    /// none close, what the robot can do).
    fn narrower_lead(&self, about: &str) -> String {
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

    /// Options for a question, best first: executable candidates, or for an
    /// unresolved place the consensus with each likely place substituted.
    fn ranked_options(
        &self,
        u: &Understood,
        verdict: &Verdict,
        place_doubt: bool,
    ) -> Result<Vec<ClarOption>> {
        let mut opts: Vec<ClarOption> = u
            .options
            .iter()
            .filter(|o| {
                matches!(
                    safety::check_plan(&o.plan, &self.world, &self.robot.limits(), None),
                    Verdict::Go
                )
            })
            .cloned()
            .collect();
        if let Verdict::Clarify {
            slot: Slot::Destination,
            about,
        } = verdict
        {
            // The command as said, with each likely place for the unclear one.
            let mut places = self.place_options(&u.options[u.consensus].plan, about)?;
            places.retain(|p| !opts.iter().any(|o| o.plan == p.plan));
            opts.extend(places);
        } else if place_doubt {
            // The reading's place is a guess: the dialogue's other places instead.
            let plan = &u.options[u.consensus].plan;
            let here = area_of(&self.world, self.robot.pose().point());
            let used = places_of(plan);
            let keys: Vec<String> = self
                .state
                .recent_places
                .iter()
                .filter(|k| Some(*k) != here.as_ref())
                .filter(|k| !used.contains(&PlaceRef::Named { name: (*k).clone() }))
                .take(self.config.max_options)
                .cloned()
                .collect();
            let mut places = self.substituted_where(plan, keys, true)?;
            places.retain(|p| !opts.iter().any(|o| o.plan == p.plan));
            opts.extend(places);
        }
        // The interpreters' candidates are ranked by alignment with the
        // agent's belief (φ of each paraphrase); the dialogue's substitutes
        // by their recency alone (a neutral alignment), which spares an MPNet
        // batch of long paraphrases in every place question.
        let (mut read, substitutes): (Vec<ClarOption>, Vec<ClarOption>) =
            opts.into_iter().partition(|o| o.from_interpreter);
        read.sort_by(|a, b| b.score.total_cmp(&a.score));
        read.truncate(self.config.max_options.max(1));
        self.with_latents(&mut read)?;
        const W_ALIGN: f32 = 0.5;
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
        let mut substitutes: Vec<ClarOption> = substitutes
            .into_iter()
            .map(|o| ClarOption {
                score: W_ALIGN * 0.5 + (1.0 - W_ALIGN) * o.score.clamp(0.0, 1.0),
                ..o
            })
            .collect();
        substitutes.sort_by(|a, b| b.score.total_cmp(&a.score));
        out.extend(substitutes);
        out.truncate(self.config.max_options.max(1));
        Ok(out)
    }

    /// The plan with its unresolved place replaced by each likely place:
    /// the dialogue's recent places, then those whose names resemble the words.
    fn place_options(&self, plan: &Plan, about: &str) -> Result<Vec<ClarOption>> {
        let mut keys: Vec<String> = self.state.recent_places.clone();
        for m in self.world.find_places(about, 0.8) {
            if !keys.contains(&m.key) {
                keys.push(m.key);
            }
        }
        let here = area_of(&self.world, self.robot.pose().point());
        for p in self.world.places() {
            if !keys.contains(&p.key) {
                keys.push(p.key.clone());
            }
        }
        keys.retain(|k| Some(k) != here.as_ref());
        keys.truncate(self.config.max_options.max(1) + 2);
        self.substituted(plan, keys)
    }

    /// `plan` with its unclear places replaced by each of `keys`, as options
    /// scored by their order.
    fn substituted(&self, plan: &Plan, keys: Vec<String>) -> Result<Vec<ClarOption>> {
        self.substituted_where(plan, keys, false)
    }

    /// As [`Self::substituted`]; with `first_named`, the plan's first known
    /// place is the one replaced (a reading whose place is in doubt).
    fn substituted_where(
        &self,
        plan: &Plan,
        keys: Vec<String>,
        first_named: bool,
    ) -> Result<Vec<ClarOption>> {
        let mut plans = Vec::new();
        let first = places_of(plan).into_iter().find_map(|r| match r {
            PlaceRef::Named { name } if first_named => Some(name),
            _ => None,
        });
        for key in keys {
            let mut p = plan.clone();
            sil_core::plan::for_each_place_mut(&mut p.steps, &mut |r| {
                let bad = match r {
                    PlaceRef::Unresolved { .. } => true,
                    PlaceRef::Named { name } => {
                        self.world.place(name).is_none() || first.as_ref() == Some(name)
                    }
                    _ => false,
                };
                if bad {
                    *r = PlaceRef::Named { name: key.clone() };
                }
            });
            p.steps.retain(|s| !matches!(s, Step::Clarify { .. }));
            if !p.steps.is_empty() {
                plans.push(p);
            }
        }
        let n = plans.len().max(1) as f32;
        Ok(plans
            .into_iter()
            .enumerate()
            .map(|(i, plan)| ClarOption {
                label: plan.paraphrase(),
                plan,
                z: Vec::new(),
                score: 1.0 - i as f32 / n,
                from_interpreter: false,
                by: "clarification".into(),
            })
            .collect())
    }

    /// Executes `option` for the command in `p`, replies and learns.
    fn act(
        &mut self,
        p: &Pending,
        mut option: ClarOption,
        clarified: bool,
        sink: &mut dyn EventSink,
        times: &mut StageTimes,
    ) -> Result<TurnReport> {
        self.with_latents(std::slice::from_mut(&mut option))?;
        self.last_question = None;
        let t = Instant::now();
        let style = self.style();
        let start_pose = self.robot.pose();
        let start_area = area_of(&self.world, start_pose.point());
        let exec = {
            let mut ex = Executor::new(
                self.robot.as_mut(),
                &self.world,
                &mut self.seen,
                &self.memory,
                self.config.episodic,
                &self.stop,
                sink,
                style,
            );
            ex.absorb_perception();
            ex.run(&option.plan.steps);
            let quiet = ex.out.said.is_empty() || ex.out.unreported_motion;
            if quiet && ex.out.failure.is_none() && !ex.out.interrupted {
                let done = match style {
                    Style::Terse => "Done.".to_string(),
                    Style::Normal => format!("Done: {}.", option.plan.paraphrase()),
                };
                ex.say(done);
            }
            ex.out
        };
        times.add(Stage::Execute, t.elapsed());
        let outcome = if exec.interrupted {
            OutcomeStatus::Interrupted
        } else if exec.failure.is_some() {
            OutcomeStatus::Failed
        } else {
            OutcomeStatus::Succeeded
        };
        let mut report = TurnReport::new(outcome);
        report.said = exec.said.clone();
        report.plan = Some(option.plan.paraphrase());
        report.reading = Some(option.plan.clone());
        report.visits = exec.visits.clone();
        report.max_speed_mps = exec.max_speed_mps;
        report.path = exec.path.clone();
        let t = Instant::now();
        self.apply_settings(&exec);
        let suggestion = self.learn(
            p, &option, &exec, outcome, clarified, start_pose, start_area,
        )?;
        times.add(Stage::Learn, t.elapsed());
        if let Some(s) = suggestion {
            if style == Style::Normal {
                Self::say(sink, &mut report, s);
            }
        }
        Ok(report)
    }

    fn apply_settings(&mut self, exec: &Execution) {
        for (_, s) in &exec.settings {
            match s {
                Setting::Confirm { on } => self.state.confirm = Some(*on),
                Setting::Replies { terse } => self.state.terse = Some(*terse),
                Setting::Speed { .. } => {}
            }
        }
        if self.config.core.ablation.preference_model {
            if let Some(b) = self.state.beliefs.as_mut() {
                if let Some(m) = b.human_model_mut() {
                    for (k, s) in &exec.settings {
                        m.set_preference(k, &crate::execute::setting_words(s), None);
                    }
                }
            }
        }
    }

    /// Learning after a turn (DESIGN.md §2): s_t, the belief update and
    /// confidences, the human model, the episode with what it taught,
    /// semantic consolidation, one step of φ and task-shift detection.
    /// Returns an adaptive suggestion from semantic memory, if any.
    #[allow(clippy::too_many_arguments)]
    fn learn(
        &mut self,
        p: &Pending,
        option: &ClarOption,
        exec: &Execution,
        outcome: OutcomeStatus,
        clarified: bool,
        start_pose: sil_world::Pose,
        start_area: Option<String>,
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
            .collect();
        if self.config.episodic {
            let triplet = if self.config.adapt {
                self.triplet(&p.utterance, &p.u)?
            } else {
                None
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

    /// A past successful, similar command and a dissimilar or failed one,
    /// as φ's training triplet anchored on this command.
    /// The MiniLM embedding of `text`, through the agent's cache of past commands.
    fn similarity_vector(&mut self, text: &str) -> Result<Vec<f32>> {
        if let Some(v) = self.similar_cache.get(text) {
            return Ok(v.clone());
        }
        let v = self.minilm.embed_one(text)?.into_vec();
        self.similar_cache.insert(text.to_string(), v.clone());
        Ok(v)
    }

    fn triplet(&mut self, text: &str, u: &[f32]) -> Result<Option<sil_models::phi::Triplet>> {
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
            0.7,
            0.3,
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
    fn suggestion(&self, task_type: &str, plan: &Plan, success: bool) -> Option<String> {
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
    fn learn_abandoned(&mut self) -> Result<()> {
        if let Some(b) = self.state.beliefs.as_mut() {
            if self.config.adapt {
                let down = self.config.core.confidence.agent_down;
                let k = b.agent.k();
                b.agent.set_k(k - down * k);
            }
        }
        Ok(())
    }

    /// "No, I meant …": the previous turn failed.
    fn mark_previous_failed(&mut self) -> Result<()> {
        if let Some(b) = self.state.beliefs.as_mut() {
            if self.config.adapt {
                b.record_outcome(0.0, 0.0);
            }
        }
        if let (Some(id), true) = (self.last_episode, self.config.episodic) {
            self.memory.mark_failed(id, "the user said it was wrong")?;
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

/// Runs `f`, adding its time outside execution and learning to the
/// candidates stage (ranking options, their latents, the safety check).
fn decision_time<T>(
    times: &mut StageTimes,
    f: impl FnOnce(&mut StageTimes) -> Result<T>,
) -> Result<T> {
    let acted = |t: &StageTimes| t.get(Stage::Execute) + t.get(Stage::Learn);
    let before = acted(times);
    let t = Instant::now();
    let out = f(times);
    let other = t.elapsed().as_secs_f64() - (acted(times) - before);
    times.add(
        Stage::Candidates,
        std::time::Duration::from_secs_f64(other.max(0.0)),
    );
    out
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

fn places_of(p: &Plan) -> Vec<PlaceRef> {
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

fn outcome_name(o: OutcomeStatus) -> &'static str {
    match o {
        OutcomeStatus::Succeeded => "succeeded",
        OutcomeStatus::Failed => "failed",
        OutcomeStatus::Clarified => "clarified",
        OutcomeStatus::Interrupted => "interrupted",
    }
}

fn now_ms() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}
