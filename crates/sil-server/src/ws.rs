//! `WS /api/sessions/{id}/ws`: the page's live connection. In:
//! `{"type":"say","text":…}`, `{"type":"stop"}`, `{"type":"ping"}`. Out:
//! the events of `sil chat --json` (belief, pose, progress, clarification,
//! reply, done) as they happen, and the server's own: `hello`, `turn` (a
//! turn starts, with the words), `live_pose` and `planned_path` while the
//! robot moves, `stopped`, `dropped` (a waiting turn a STOP dropped),
//! `error` (this socket's message was not taken, or the agent failed) and
//! `pong`. A socket that closes mid-turn does not stop the turn: it
//! finishes, and its memory is saved.

use crate::api::{refused, session_key};
use crate::error::ApiError;
use crate::session::Session;
use crate::App;
use axum::extract::ws::rejection::WebSocketUpgradeRejection;
use axum::extract::ws::{CloseFrame, Message, WebSocket, WebSocketUpgrade};
use axum::extract::{Path, State};
use axum::http::{HeaderMap, Uri};
use axum::response::Response;
use futures_util::{SinkExt, StreamExt};
use serde::Deserialize;
use serde_json::{json, Value};
use std::sync::Arc;
use tokio::sync::broadcast::error::RecvError;

/// Close code for a message over the size limit (RFC 6455).
const TOO_BIG: u16 = 1009;
/// Close code of a server that shuts down (RFC 6455).
const GOING_AWAY: u16 = 1001;

/// What a page may send.
#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum Incoming {
    Say { text: String },
    Stop,
    Ping,
}

/// Upgrades to the session's WebSocket.
pub(crate) async fn socket(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
    upgrade: Result<WebSocketUpgrade, WebSocketUpgradeRejection>,
) -> Result<Response, ApiError> {
    let session = app
        .sessions
        .get(&id, session_key(&headers, &uri).as_deref())?;
    let upgrade = upgrade.map_err(|e| {
        ApiError::bad_request(format!("{}: connect with a WebSocket", e.body_text()))
    })?;
    let limit = app.config.limits.max_message_bytes;
    Ok(upgrade
        .max_message_size(limit)
        .max_frame_size(limit)
        .on_upgrade(move |socket| serve(socket, session, limit, app.closing())))
}

fn error_event(message: impl Into<String>) -> Message {
    Message::Text(
        json!({ "type": "error", "message": message.into() })
            .to_string()
            .into(),
    )
}

/// What `text` from the page asks; the answer for this socket alone, if any.
fn handle(session: &Session, text: &str) -> Option<Message> {
    match serde_json::from_str::<Incoming>(text) {
        Err(e) => Some(error_event(format!(
            "could not read that message ({e}); send {{\"type\":\"say\",\"text\":…}}, \
             {{\"type\":\"stop\"}} or {{\"type\":\"ping\"}}"
        ))),
        Ok(Incoming::Say { text }) => session
            .say(&text)
            .err()
            .map(|r| error_event(refused(r).message)),
        Ok(Incoming::Stop) => {
            session.stop();
            None
        }
        Ok(Incoming::Ping) => Some(Message::Text(json!({ "type": "pong" }).to_string().into())),
    }
}

async fn serve(
    socket: WebSocket,
    session: Arc<Session>,
    limit: usize,
    closing: tokio::sync::watch::Receiver<bool>,
) {
    let (mut sink, mut stream) = socket.split();
    let mut events = session.feed().subscribe();
    let hello: Value = json!({
        "type": "hello",
        "session": session.info.id,
        "user": session.info.user,
    });
    if sink
        .send(Message::Text(hello.to_string().into()))
        .await
        .is_err()
    {
        return;
    }
    let mut going = Box::pin(async move {
        let mut closing = closing;
        // Closed also when the server's state is gone.
        let _ = closing.wait_for(|c| *c).await.is_ok();
    });
    loop {
        tokio::select! {
            () = &mut going => {
                let _ = sink.send(Message::Close(Some(CloseFrame {
                    code: GOING_AWAY,
                    reason: "the server is shutting down".into(),
                }))).await;
                break;
            }
            incoming = stream.next() => {
                let reply = match incoming {
                    None | Some(Ok(Message::Close(_))) => break,
                    Some(Ok(Message::Text(text))) => handle(&session, text.as_str()),
                    Some(Ok(Message::Binary(_))) => Some(error_event("send JSON as text messages")),
                    Some(Ok(Message::Ping(_) | Message::Pong(_))) => None,
                    Some(Err(e)) => {
                        // Over the size limit, or the connection broke: say
                        // why if it still listens, then close.
                        let _ = sink.send(error_event(format!(
                            "the connection is closed: {e} (a message may have at most {limit} bytes)"
                        ))).await;
                        let _ = sink.send(Message::Close(Some(CloseFrame {
                            code: TOO_BIG,
                            reason: "message not read".into(),
                        }))).await;
                        break;
                    }
                };
                if let Some(reply) = reply {
                    if sink.send(reply).await.is_err() {
                        break;
                    }
                }
            }
            event = events.recv() => match event {
                Ok(text) => {
                    if sink.send(Message::Text(text.as_ref().into())).await.is_err() {
                        break;
                    }
                }
                Err(RecvError::Lagged(n)) => {
                    let note = error_event(format!(
                        "this connection fell behind and missed {n} events; GET …/state has the full picture"
                    ));
                    if sink.send(note).await.is_err() {
                        break;
                    }
                }
                Err(RecvError::Closed) => break,
            },
        }
    }
}
