//! The live sessions, by id. A person has at most one live session: their
//! memory and φ have one writer.

use crate::auth::same_secret;
use crate::error::ApiError;
use crate::session::Session;
use std::collections::HashMap;
use std::sync::{Arc, RwLock};

/// The live sessions.
#[derive(Default)]
pub struct Registry {
    sessions: RwLock<HashMap<String, Arc<Session>>>,
}

impl Registry {
    /// Takes out the sessions nobody has used for `idle` (the caller closes
    /// them, which saves their memory and state).
    pub fn take_idle(&self, idle: std::time::Duration) -> Vec<Arc<Session>> {
        let mut sessions = self.sessions.write().unwrap_or_else(|e| e.into_inner());
        let ids: Vec<String> = sessions
            .iter()
            .filter(|(_, s)| s.is_idle_for(idle))
            .map(|(id, _)| id.clone())
            .collect();
        ids.iter().filter_map(|id| sessions.remove(id)).collect()
    }

    /// The session `id`, for a request that presents `key`.
    pub fn get(&self, id: &str, key: Option<&str>) -> Result<Arc<Session>, ApiError> {
        let session = self
            .sessions
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .get(id)
            .cloned()
            .ok_or_else(|| ApiError::not_found(format!("there is no session {id:?}")))?;
        match key {
            Some(k) if same_secret(k, &session.info.key) => {
                session.touch();
                Ok(session)
            }
            Some(_) => Err(ApiError::forbidden(
                "this session is someone else's: its key does not match",
            )),
            None => Err(ApiError::forbidden(
                "a session's requests need its key (X-Session-Key header or session_key parameter)",
            )),
        }
    }

    /// The live session of `user`, if any.
    pub fn of_user(&self, user: &str) -> Option<Arc<Session>> {
        self.sessions
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .values()
            .find(|s| s.info.user == user)
            .cloned()
    }

    /// Adds `session`, unless its person has one already.
    pub fn insert(&self, session: Arc<Session>) -> Result<(), ApiError> {
        let mut sessions = self.sessions.write().unwrap_or_else(|e| e.into_inner());
        if sessions.values().any(|s| s.info.user == session.info.user) {
            return Err(ApiError::conflict(format!(
                "{} already has a session on this server",
                session.info.user
            )));
        }
        sessions.insert(session.info.id.clone(), session);
        Ok(())
    }

    /// Takes session `id` out (the caller closes it).
    pub fn remove(&self, id: &str) -> Option<Arc<Session>> {
        self.sessions
            .write()
            .unwrap_or_else(|e| e.into_inner())
            .remove(id)
    }

    /// How many sessions are live.
    pub fn len(&self) -> usize {
        self.sessions
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .len()
    }

    /// Whether none is.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Closes every session (each saves what it must).
    pub fn close_all(&self) {
        let all: Vec<Arc<Session>> = self
            .sessions
            .write()
            .unwrap_or_else(|e| e.into_inner())
            .drain()
            .map(|(_, s)| s)
            .collect();
        for s in all {
            s.close();
        }
    }
}
