//! One person's session: their agent on a thread of its own, fed by a
//! bounded queue of jobs (turns, feedback, forgetting), publishing what
//! happens on the session's [`Feed`]. The queue is bounded so that a client
//! that sends faster than the robot acts is told "busy" instead of growing
//! the server's memory; STOP does not queue: it stops the motion at once and
//! drops the turns waiting behind it.

use crate::feed::Feed;
use crate::view::{MemoryView, View};
use crate::ApiError;
use serde::{Deserialize, Serialize};
use serde_json::json;
use sil_agent::Rating;
use sil_agent::{Agent, Event, StopHandle};
use sil_memory::TaughtKind;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};
use tokio::sync::oneshot;

/// Limits of every session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SessionLimits {
    /// Turns that may wait behind the running one.
    pub queue: usize,
    /// Characters of one utterance, at most.
    pub max_text_chars: usize,
    /// Bytes of one WebSocket message, at most.
    pub max_message_bytes: usize,
}

impl Default for SessionLimits {
    fn default() -> Self {
        Self {
            queue: 16,
            max_text_chars: 2000,
            max_message_bytes: 64 * 1024,
        }
    }
}

/// The explicit feedback of the authors' GUI.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Feedback {
    /// Satisfaction with the last task, 1 (not at all) to 5 (fully).
    pub satisfaction: u8,
    /// "The robot needed more clarification."
    #[serde(default)]
    pub needed_more_clarification: bool,
    /// "The robot asked too many questions."
    #[serde(default)]
    pub too_many_questions: bool,
}

/// What the agent's thread is asked to do.
enum Job {
    Turn { text: String, ticket: u64 },
    Feedback(Feedback, oneshot::Sender<Result<String, ApiError>>),
    Forget(Entry, oneshot::Sender<Result<bool, ApiError>>),
}

/// An entry of a person's memory that can be forgotten.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Entry {
    /// A taught alias, a preference or a learned name, by its phrase.
    Taught(TaughtKind, String),
    /// An episode, by its id.
    Episode(i64),
}

/// A session as `POST /api/sessions` describes it.
#[derive(Debug, Clone, Serialize)]
pub struct SessionInfo {
    /// The session's id (in its URLs).
    pub id: String,
    /// The key every request about the session presents
    /// (`X-Session-Key` header or `session_key` query parameter).
    pub key: String,
    /// Whose it is.
    pub user: String,
}

/// A live session.
pub struct Session {
    /// Its id and key.
    pub info: SessionInfo,
    feed: Feed,
    jobs: Mutex<Option<SyncSender<Job>>>,
    stop: StopHandle,
    /// Tickets of turns, in the order they were queued.
    next_ticket: AtomicU64,
    /// Turns with a ticket below this were dropped by a STOP.
    dropped_below: Arc<AtomicU64>,
    memory: Arc<Mutex<MemoryView>>,
    thread: Mutex<Option<JoinHandle<()>>>,
    limits: SessionLimits,
    /// When the person last did something (a request, a socket).
    last_active: Mutex<Instant>,
    /// The robot this session shares with the others, if it does.
    shared: Option<Arc<crate::shared::SharedRobot>>,
}

/// Why a turn was not queued.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Refused {
    /// The queue is full.
    #[error("busy: {0} turns are already waiting; this one was not run")]
    Busy(usize),
    /// The utterance is too long.
    #[error("that is {0} characters long; an utterance may have at most {1}")]
    TooLong(usize, usize),
    /// The session has ended.
    #[error("the session has ended")]
    Closed,
}

impl Session {
    /// Starts `agent`'s thread; events go to `feed`; `shared` is the robot
    /// the agent shares with other sessions, if it does.
    pub fn start(
        info: SessionInfo,
        agent: Agent,
        feed: Feed,
        limits: SessionLimits,
        shared: Option<Arc<crate::shared::SharedRobot>>,
    ) -> Arc<Self> {
        let (tx, rx) = mpsc::sync_channel(limits.queue);
        let stop = agent.stop_handle();
        let dropped_below = Arc::new(AtomicU64::new(0));
        let memory = Arc::new(Mutex::new(MemoryView::of(&agent)));
        let worker = Worker {
            agent,
            feed: feed.clone(),
            dropped_below: dropped_below.clone(),
            memory: memory.clone(),
        };
        let thread = std::thread::Builder::new()
            .name(format!("sil-session-{}", info.user))
            .spawn(move || worker.run(rx))
            .ok();
        Arc::new(Self {
            info,
            feed,
            jobs: Mutex::new(thread.as_ref().map(|_| tx)),
            stop,
            next_ticket: AtomicU64::new(1),
            dropped_below,
            memory,
            thread: Mutex::new(thread),
            limits,
            last_active: Mutex::new(Instant::now()),
            shared,
        })
    }

    /// The session's events.
    pub fn feed(&self) -> &Feed {
        &self.feed
    }

    /// Notes that the person did something now.
    pub fn touch(&self) {
        *self.last_active.lock().unwrap_or_else(|e| e.into_inner()) = Instant::now();
    }

    /// Whether nobody has used the session for `idle`: no socket open,
    /// no turn running or waiting, no request.
    pub fn is_idle_for(&self, idle: Duration) -> bool {
        let view = self.feed.view();
        let quiet = !view.busy && view.queued == 0;
        drop(view);
        quiet
            && self.feed.listeners() == 0
            && self
                .last_active
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .elapsed()
                >= idle
    }

    /// The session's state now.
    pub fn view(&self) -> View {
        let mut view = self.feed.view().clone();
        view.sockets = self.feed.listeners();
        view
    }

    /// The person's memory as of the last turn.
    pub fn memory(&self) -> MemoryView {
        self.memory
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    fn send(&self, job: Job) -> Result<(), Refused> {
        let jobs = self.jobs.lock().unwrap_or_else(|e| e.into_inner());
        let tx = jobs.as_ref().ok_or(Refused::Closed)?;
        match tx.try_send(job) {
            Ok(()) => Ok(()),
            Err(TrySendError::Full(_)) => Err(Refused::Busy(self.limits.queue)),
            Err(TrySendError::Disconnected(_)) => Err(Refused::Closed),
        }
    }

    /// Queues a turn of `text`.
    pub fn say(&self, text: &str) -> Result<(), Refused> {
        let chars = text.chars().count();
        if chars > self.limits.max_text_chars {
            return Err(Refused::TooLong(chars, self.limits.max_text_chars));
        }
        let ticket = self.next_ticket.fetch_add(1, Ordering::SeqCst);
        // Counted before it is sent: the worker may take it at once.
        self.feed.view().queued += 1;
        let sent = self.send(Job::Turn {
            text: text.to_string(),
            ticket,
        });
        if sent.is_err() {
            self.feed.view().queued -= 1;
        }
        sent
    }

    /// Stops the motion now — a shared robot's too, whoever drives it —
    /// and drops the turns waiting.
    pub fn stop(&self) {
        self.stop.stop();
        if let Some(shared) = &self.shared {
            shared.stop();
        }
        let next = self.next_ticket.load(Ordering::SeqCst);
        self.dropped_below.fetch_max(next, Ordering::SeqCst);
        self.feed.publish(json!({ "type": "stopped" }));
    }

    /// Gives the agent the person's feedback on the last task.
    pub async fn feedback(&self, feedback: Feedback) -> Result<String, ApiError> {
        let (tx, rx) = oneshot::channel();
        self.send(Job::Feedback(feedback, tx))
            .map_err(|e| ApiError::unavailable(e.to_string()))?;
        answer(rx).await
    }

    /// Forgets an entry of the memory; `false` when there was none.
    pub async fn forget(&self, entry: Entry) -> Result<bool, ApiError> {
        let (tx, rx) = oneshot::channel();
        self.send(Job::Forget(entry, tx))
            .map_err(|e| ApiError::unavailable(e.to_string()))?;
        answer(rx).await
    }

    /// Ends the session: the running turn finishes, the waiting ones are
    /// dropped, the agent saves its memory and state, and its thread ends.
    pub fn close(&self) {
        if let Some(shared) = &self.shared {
            shared.leave(&self.feed);
        }
        self.dropped_below.store(u64::MAX, Ordering::SeqCst);
        self.jobs.lock().unwrap_or_else(|e| e.into_inner()).take();
        let thread = self.thread.lock().unwrap_or_else(|e| e.into_inner()).take();
        if let Some(t) = thread {
            if t.join().is_err() {
                tracing::error!("the thread of {}'s session panicked", self.info.user);
            }
        }
    }
}

async fn answer<T>(rx: oneshot::Receiver<Result<T, ApiError>>) -> Result<T, ApiError> {
    rx.await
        .unwrap_or_else(|_| Err(ApiError::unavailable("the session has ended")))
}

/// The agent's thread.
struct Worker {
    agent: Agent,
    feed: Feed,
    dropped_below: Arc<AtomicU64>,
    memory: Arc<Mutex<MemoryView>>,
}

impl Worker {
    fn run(mut self, jobs: Receiver<Job>) {
        for job in jobs {
            match job {
                Job::Turn { text, ticket } => {
                    self.feed.view().queued -= 1;
                    if ticket < self.dropped_below.load(Ordering::SeqCst) {
                        self.feed
                            .publish(json!({ "type": "dropped", "text": text }));
                        continue;
                    }
                    self.turn(&text);
                }
                Job::Feedback(f, reply) => {
                    let _ = reply.send(self.feedback(f));
                }
                Job::Forget(entry, reply) => {
                    let result = match entry {
                        Entry::Taught(kind, key) => self.agent.forget(kind, &key),
                        Entry::Episode(id) => self.agent.forget_episode(id),
                    }
                    .map_err(|e| ApiError::internal(e.to_string()));
                    self.remember_memory();
                    let _ = reply.send(result);
                }
            }
        }
        if let Err(e) = self.agent.save() {
            tracing::error!(
                "could not save {}'s session: {e}",
                self.agent.memory().user()
            );
        }
    }

    fn turn(&mut self, text: &str) {
        self.feed.view().start_turn(text);
        self.feed.publish(json!({ "type": "turn", "text": text }));
        let feed = &self.feed;
        let agent = &mut self.agent;
        let ran = agent.turn_catching_panics(text, &mut |e: Event| {
            feed.view().apply(&e);
            match serde_json::to_value(&e) {
                Ok(v) => feed.publish(v),
                Err(err) => tracing::error!("an event did not serialise: {err}"),
            }
        });
        if let Err(what) = ran {
            let message = format!(
                "The agent failed during this turn ({what}); the robot was stopped. You can go on."
            );
            self.agent.stop_handle().stop();
            self.feed.view().error = Some(message.clone());
            self.feed
                .publish(json!({ "type": "error", "message": message }));
            self.feed
                .publish(json!({ "type": "done", "success": false, "outcome": "failed" }));
        }
        self.feed.view().end_turn(&self.agent);
        self.remember_memory();
    }

    fn feedback(&mut self, f: Feedback) -> Result<String, ApiError> {
        if !(1..=5).contains(&f.satisfaction) {
            return Err(ApiError::internal(format!(
                "satisfaction is 1 to 5, got {}",
                f.satisfaction
            )));
        }
        let learned = self
            .agent
            .rate_previous(Rating {
                satisfaction: f32::from(f.satisfaction - 1) / 4.0,
                needed_more_clarification: f.needed_more_clarification,
                too_many_questions: f.too_many_questions,
            })
            .map_err(|e| ApiError::internal(e.to_string()))?;
        self.remember_memory();
        Ok(learned)
    }

    fn remember_memory(&self) {
        *self.memory.lock().unwrap_or_else(|e| e.into_inner()) = MemoryView::of(&self.agent);
    }
}
