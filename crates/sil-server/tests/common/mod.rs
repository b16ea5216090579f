//! Shared helpers of the server's tests: an [`App`] whose sessions are real
//! agents (the real embedders, loaded once per test binary; the rules
//! interpreter; memory in the process), requests through the router, and a
//! real listener with WebSocket clients.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use axum::body::Body;
use axum::http::{Method, Request, StatusCode};
use futures_util::{SinkExt, StreamExt};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use sil_agent::{Agent, AgentConfig, AgentParts, Robot};
use sil_models::{Bert, ModelStore, Mpnet};
use sil_server::{Access, AgentFactory, App, ServerConfig};
use sil_world::World;
use std::sync::{Arc, OnceLock};
use std::time::Duration;
use tokio_tungstenite::tungstenite::Message;
use tower::ServiceExt;

/// The token of the test servers.
pub const TOKEN: &str = "test-token-0123456789abcdef";

/// Real agents in the office world, memory in the process.
pub struct Agents {
    world: Arc<World>,
    mpnet: Arc<Mpnet>,
    minilm: Arc<Bert>,
}

impl AgentFactory for Agents {
    fn world(&self) -> Arc<World> {
        self.world.clone()
    }

    fn open(&self, user: &str, robot: Box<dyn Robot>) -> Result<Agent, sil_server::Error> {
        Ok(Agent::new(AgentParts {
            robot,
            world: self.world.clone(),
            interpreter: Arc::new(sil_lang::RulesInterpreter::new()),
            mpnet: self.mpnet.clone(),
            minilm: self.minilm.clone(),
            store: Box::new(sil_memory::InMemoryStore::new()),
            user: user.to_string(),
            state_dir: None,
            config: AgentConfig::default(),
        })?)
    }
}

/// The factory, its models loaded once per test binary.
pub fn agents() -> Arc<Agents> {
    static MODELS: OnceLock<(Arc<Mpnet>, Arc<Bert>)> = OnceLock::new();
    let (mpnet, minilm) = MODELS.get_or_init(|| {
        let store = ModelStore::from_env().unwrap();
        (
            Arc::new(Mpnet::from_store(&store).unwrap()),
            Arc::new(Bert::from_store(&store).unwrap()),
        )
    });
    Arc::new(Agents {
        world: Arc::new(World::builtin("office").unwrap()),
        mpnet: mpnet.clone(),
        minilm: minilm.clone(),
    })
}

/// A server with the test token; the simulator at `sim_speed`.
pub fn app(sim_speed: f64) -> Arc<App> {
    app_with(ServerConfig {
        access: Access::Token(TOKEN.into()),
        sim_speed,
        ..ServerConfig::default()
    })
}

/// A server of `config`.
pub fn app_with(config: ServerConfig) -> Arc<App> {
    App::new(config, agents()).unwrap()
}

/// A response's status and body (JSON when it parses, else a string).
pub struct Reply {
    pub status: StatusCode,
    pub json: Value,
    pub bytes: Vec<u8>,
}

/// One request through the router; `token` and `key` as given.
pub async fn request(
    app: &Arc<App>,
    method: Method,
    path: &str,
    token: Option<&str>,
    key: Option<&str>,
    body: Option<&str>,
) -> Reply {
    let mut r = Request::builder().method(method).uri(path);
    if let Some(t) = token {
        r = r.header("Authorization", format!("Bearer {t}"));
    }
    if let Some(k) = key {
        r = r.header("X-Session-Key", k);
    }
    let body = match body {
        Some(b) => {
            r = r.header("Content-Type", "application/json");
            Body::from(b.to_string())
        }
        None => Body::empty(),
    };
    let response = sil_server::router(app.clone())
        .oneshot(r.body(body).unwrap())
        .await
        .unwrap();
    let status = response.status();
    let bytes = response
        .into_body()
        .collect()
        .await
        .unwrap()
        .to_bytes()
        .to_vec();
    let json = serde_json::from_slice(&bytes)
        .unwrap_or_else(|_| Value::String(String::from_utf8_lossy(&bytes).into()));
    Reply {
        status,
        json,
        bytes,
    }
}

/// `GET path` with the test token and the session `key`.
pub async fn get(app: &Arc<App>, path: &str, key: &str) -> Reply {
    request(app, Method::GET, path, Some(TOKEN), Some(key), None).await
}

/// `DELETE path` with the test token and the session `key`.
pub async fn delete(app: &Arc<App>, path: &str, key: &str) -> Reply {
    request(app, Method::DELETE, path, Some(TOKEN), Some(key), None).await
}

/// A session of `user`: (id, key).
pub async fn open_session(app: &Arc<App>, user: &str) -> (String, String) {
    let r = request(
        app,
        Method::POST,
        "/api/sessions",
        Some(TOKEN),
        None,
        Some(&json!({ "user": user }).to_string()),
    )
    .await;
    assert_eq!(r.status, StatusCode::CREATED, "{}", r.json);
    (
        r.json["id"].as_str().unwrap().to_string(),
        r.json["key"].as_str().unwrap().to_string(),
    )
}

/// `GET …/state` of a session.
pub async fn state(app: &Arc<App>, id: &str, key: &str) -> Value {
    let r = request(
        app,
        Method::GET,
        &format!("/api/sessions/{id}/state"),
        Some(TOKEN),
        Some(key),
        None,
    )
    .await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.json);
    r.json
}

/// Waits until the session has run `turns` turns and none runs or waits.
pub async fn settle(app: &Arc<App>, id: &str, key: &str, turns: usize) -> Value {
    for _ in 0..1200 {
        let s = state(app, id, key).await;
        let done = s["turns"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|t| !t["outcome"].is_null())
            .count();
        if done >= turns && !s["busy"].as_bool().unwrap() && s["queued"] == 0 {
            return s;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    panic!("the session did not finish {turns} turns in a minute");
}

/// The server on a free loopback port; its address.
pub async fn listen(app: Arc<App>) -> std::net::SocketAddr {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    tokio::spawn(async move {
        axum::serve(listener, sil_server::router(app))
            .await
            .unwrap();
    });
    addr
}

/// A WebSocket client.
pub type Socket =
    tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// Opens the session's WebSocket and reads its `hello`.
pub async fn socket(addr: std::net::SocketAddr, id: &str, key: &str) -> Socket {
    let url = format!("ws://{addr}/api/sessions/{id}/ws?token={TOKEN}&session_key={key}");
    let (mut ws, _) = tokio_tungstenite::connect_async(url).await.unwrap();
    let hello = next_event(&mut ws).await.unwrap();
    assert_eq!(hello["type"], "hello");
    ws
}

/// Sends `value` as a text message.
pub async fn send(ws: &mut Socket, value: Value) {
    ws.send(Message::Text(value.to_string().into()))
        .await
        .unwrap();
}

/// The next JSON event within 30 s (`None`: the socket closed).
pub async fn next_event(ws: &mut Socket) -> Option<Value> {
    loop {
        let m = tokio::time::timeout(Duration::from_secs(30), ws.next())
            .await
            .expect("no event in 30 s")?;
        match m {
            Ok(Message::Text(t)) => return Some(serde_json::from_str(t.as_str()).unwrap()),
            Ok(Message::Close(_)) | Err(_) => return None,
            Ok(_) => continue,
        }
    }
}

/// Events up to and including the first that `stop` accepts.
pub async fn events_until(ws: &mut Socket, stop: impl Fn(&Value) -> bool) -> Vec<Value> {
    let mut seen = Vec::new();
    while let Some(e) = next_event(ws).await {
        let end = stop(&e);
        seen.push(e);
        if end {
            return seen;
        }
    }
    panic!("the socket closed; events so far: {seen:?}");
}
