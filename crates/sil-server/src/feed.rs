//! A session's outgoing side: every event goes to the WebSockets open on
//! the session (a broadcast channel) and, but for the live pose, into the
//! session's [`View`] for pages that connect later.

use crate::view::View;
use serde_json::Value;
use std::sync::{Arc, Mutex, MutexGuard};
use tokio::sync::broadcast;

/// Events a slow socket may fall behind by before it is told it missed some.
pub const BACKLOG: usize = 1024;

/// Where a session's events go.
#[derive(Clone)]
pub struct Feed {
    view: Arc<Mutex<View>>,
    events: broadcast::Sender<Arc<str>>,
}

impl Feed {
    /// A feed around `view`.
    pub fn new(view: View) -> Self {
        Self {
            view: Arc::new(Mutex::new(view)),
            events: broadcast::channel(BACKLOG).0,
        }
    }

    /// The view, locked. A thread that panicked while holding it left it
    /// in a usable state (every update is a few assignments), so a poisoned
    /// lock is taken over rather than passed on as a panic.
    pub fn view(&self) -> MutexGuard<'_, View> {
        self.view.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Sends `event` to the sockets and keeps it in the transcript.
    pub fn publish(&self, event: Value) {
        let text: Arc<str> = event.to_string().into();
        self.view().remember(event);
        // No socket open is not an error: the transcript has it.
        let _ = self.events.send(text);
    }

    /// Sends `event` to the sockets only (live poses: many, and the view
    /// keeps the pose itself).
    pub fn publish_live(&self, event: &Value) {
        let _ = self.events.send(event.to_string().into());
    }

    /// A receiver of everything published from now on.
    pub fn subscribe(&self) -> broadcast::Receiver<Arc<str>> {
        self.events.subscribe()
    }

    /// How many sockets listen.
    pub fn listeners(&self) -> usize {
        self.events.receiver_count()
    }
}

impl Feed {
    /// Whether `other` is this same feed.
    pub fn same(&self, other: &Feed) -> bool {
        Arc::ptr_eq(&self.view, &other.view)
    }
}

/// The feeds that see a robot: one session's, or every session's when
/// they share the robot.
#[derive(Clone, Default)]
pub struct Audience(Arc<Mutex<Vec<Feed>>>);

impl Audience {
    /// An audience of one feed.
    pub fn of(feed: Feed) -> Self {
        Self(Arc::new(Mutex::new(vec![feed])))
    }

    /// Adds `feed`.
    pub fn join(&self, feed: Feed) {
        self.lock().push(feed);
    }

    /// Removes `feed`.
    pub fn leave(&self, feed: &Feed) {
        self.lock().retain(|f| !f.same(feed));
    }

    /// The feeds, now.
    pub fn feeds(&self) -> Vec<Feed> {
        self.lock().clone()
    }

    fn lock(&self) -> MutexGuard<'_, Vec<Feed>> {
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
}
