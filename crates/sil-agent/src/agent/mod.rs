//! [`Agent`]: the SIL turn (DESIGN.md §2), read top-down in
//! [`Agent::turn`]: intake (the gates: nothing said, a stop, memory gone, a
//! correction) → the answer to an open question → understand (ensemble,
//! embed, AttnPool, φ, candidates, safety check) → decide (beliefs and ρ:
//! act, confirm or ask; a pure function) → act or ask → learn. Each stage
//! has its module: `intake`, `answer`, `understand` with `candidates`,
//! `decide`, `act` and `ask`, `learn` with `resolution`.

mod act;
mod answer;
mod ask;
mod candidates;
mod decide;
pub use decide::{AskBasis, Thresholds};
mod intake;
mod learn;
mod rating;
mod resolution;
mod shared_state;
mod understand;

pub use learn::task_type;
pub use rating::{READINESS_LIMIT, READINESS_STEP};

use crate::clarify::{ClarOption, Pending};
use crate::config::AgentConfig;
use crate::events::{Event, EventSink};
use crate::execute::StopHandle;
use crate::lock::PersonLock;
use crate::reply::Style;
use crate::robot::Robot;
use crate::safety;
use crate::state::SessionState;
use crate::store::AnyStore;
use crate::timing::{Stage, StageTimes};
use crate::{Error, Result};
use decide::Decision;
use intake::Intake;
use sil_core::plan::Plan;
use sil_core::{Embedder, EpisodeId, OutcomeStatus, SharedBeliefs};
use sil_lang::{Ensemble, Interpretation, Interpreter};
use sil_memory::{Memory, MemoryStore};
use sil_models::phi::{LearnerConfig, OnlineLearner};
use sil_world::perception::{SemanticMap, TrackerConfig};
use sil_world::World;
use std::collections::{HashMap, VecDeque};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Utterances of the dialogue kept for AttnPool.
const DIALOGUE: usize = 8;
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
    /// What the decision to ask rested on (None when nothing was
    /// interpreted), to replay it at other thresholds.
    pub ask_basis: Option<AskBasis>,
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
    /// The ensemble's reading of the turn's command, every member with it
    /// (None when no command was interpreted this turn).
    pub interpretation: Option<Box<Interpretation>>,
}

impl TurnReport {
    fn new(outcome: OutcomeStatus) -> Self {
        Self {
            outcome,
            said: Vec::new(),
            asked: false,
            rho: None,
            ask_basis: None,
            plan: None,
            reading: None,
            visits: Vec::new(),
            max_speed_mps: 0.0,
            path: Vec::new(),
            times: StageTimes::default(),
            interpretation: None,
        }
    }

    /// Whether the turn achieved what was asked.
    pub fn success(&self) -> bool {
        self.outcome == OutcomeStatus::Succeeded
    }
}

/// One command as the ensemble read it (stages i–ii).
struct Interpreted {
    /// The words.
    text: String,
    /// Their sentence embedding (MPNet, 768-d).
    u: Vec<f32>,
    /// Their latent φ(AttnPool(u, dialogue)).
    z: Vec<f32>,
    /// The ensemble's reading, U and its parts.
    interp: Interpretation,
    /// The distinct candidate plans: the members', then similar past episodes'.
    options: Vec<ClarOption>,
    /// Which of `options` is the consensus.
    consensus: usize,
}

/// Everything the decision ([`decide::decide`]) reads about one command.
struct Understood {
    /// The ensemble's reading and candidates.
    heard: Interpreted,
    /// The reading acted on or asked about, with its latent: the consensus,
    /// or for a consensus that only asks what to do, a member's reading of
    /// the words as a place nobody knows.
    reading: ClarOption,
    /// The safety check of `reading`.
    verdict: safety::Verdict,
    /// A learned nickname said that `reading` does not follow, with the
    /// options of its question.
    doubted_nickname: Option<(crate::nicknames::Nickname, Vec<ClarOption>)>,
    /// The candidates that can run as they are.
    executable: Vec<ClarOption>,
    /// For an unclear destination: the command with each likely place.
    place_options: Vec<ClarOption>,
    /// For a reading whose place is a guess: the dialogue's other places instead.
    dialogue_places: Vec<ClarOption>,
    /// How readily this person is asked ([`Agent::ask_readiness`]).
    readiness: f32,
    /// The person moved on from a question only the misalignment asked.
    moved_on: bool,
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
    /// Place words the person is saying what they meant by, this turn.
    resolving: Option<resolution::Resolving>,
    /// The person gave a new command instead of answering a question that
    /// only the beliefs' misalignment asked.
    moved_on: bool,
    /// What was last shared of the person on a fleet's database (`None`:
    /// a store that keeps no person state, or no state folder).
    shared: Option<shared_state::Shared>,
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
        sil_memory::check_user(&user).map_err(|e| Error::Config(e.to_string()))?;
        let lock = match &state_dir {
            Some(d) => Some(PersonLock::acquire(d, &user)?),
            None => None,
        };
        let memory = Memory::open(AnyStore(store), &user, config.memory.clone())?;
        // On a fleet's database the stored state is the newest: it goes
        // into the folder before the folder is read.
        let shared = match &state_dir {
            Some(d) if memory.store().keeps_person_state() => {
                Some(shared_state::fetch(memory.store(), &user, d, &config.core)?)
            }
            _ => None,
        };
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
            resolving: None,
            moved_on: false,
            shared,
            _lock: lock,
        })
        .and_then(|mut agent| {
            agent.adopt_fetched_phi()?;
            Ok(agent)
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
    /// matrices, human model, reply settings) to the state folder, and on a
    /// fleet's database stores them there too (merged with what another
    /// robot stored meanwhile; see `shared_state`).
    pub fn save(&mut self) -> Result<()> {
        let Some(dir) = self.state_dir.clone() else {
            return Ok(());
        };
        let manifest = self.write_folder(&dir)?;
        self.push_person_state(&dir, manifest)
    }

    /// Writes φ's checkpoint and the session state into `dir`; returns the
    /// checkpoint's manifest.
    fn write_folder(&mut self, dir: &std::path::Path) -> Result<PathBuf> {
        let manifest = self
            .learner
            .checkpoint()?
            .ok_or_else(|| Error::Config("φ has no checkpoint folder".into()))?;
        self.state.seen = self.seen.tracks().to_vec();
        self.state.save(dir)?;
        Ok(manifest)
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
                sink.emit(Event::reply(text.clone()));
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
        sink.emit(Event::reply(text));
    }

    /// Says an adaptive suggestion (a reply marked as one).
    fn suggest(sink: &mut dyn EventSink, report: &mut TurnReport, text: String) {
        report.said.push(text.clone());
        sink.emit(Event::Reply {
            text,
            suggestion: true,
        });
    }

    /// A turn that did nothing but say `text` (a failed outcome).
    fn only_said(sink: &mut dyn EventSink, text: impl Into<String>) -> TurnReport {
        let mut r = TurnReport::new(OutcomeStatus::Failed);
        Self::say(sink, &mut r, text);
        r
    }

    /// The turn's stages, top-down.
    fn turn_inner(
        &mut self,
        text: &str,
        sink: &mut dyn EventSink,
        times: &mut StageTimes,
    ) -> Result<TurnReport> {
        let text = match self.intake(text, sink)? {
            Intake::Done(r) => return Ok(*r),
            Intake::Command(t) => t,
        };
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
        let note = understood.heard.interp.fallback.as_ref().map(|why| {
            format!(
                "(The {} interpreter answered instead: {why}.)",
                understood.heard.interp.backend
            )
        });
        if let Some(n) = &note {
            sink.emit(Event::reply(n.clone()));
        }
        let mut report = decision_time(times, |times| {
            let beliefs = self
                .state
                .beliefs
                .as_ref()
                .ok_or_else(|| Error::Config("beliefs missing after initialisation".into()))?;
            sink.emit(Event::Belief(decide::belief_metrics(&understood, beliefs)));
            let rho = beliefs.turn_alignment(understood.heard.interp.u);
            let basis = decide::ask_basis(&understood, beliefs, &self.config.policy);
            let mut r = match decide::decide(&understood, beliefs, &self.config.policy) {
                Decision::Act(option) => {
                    let p = ask::pending_for(&understood, None);
                    let mut r = self.act(&p, option, false, sink, times)?;
                    r.rho = Some(rho);
                    r
                }
                Decision::Confirm { option, risk } => {
                    self.confirm(&understood, option, &risk, rho, sink)
                }
                Decision::Ask(a) => self.ask(&understood, a, rho, sink)?,
            };
            r.ask_basis = Some(basis);
            Ok(r)
        })?;
        if let Some(n) = note {
            report.said.insert(0, n);
        }
        report.interpretation = Some(Box::new(understood.heard.interp));
        Ok(report)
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
