//! The HTTP routes (README "sil serve"; `/api/openapi.json` documents them).

use crate::auth::{query_param, require_token};
use crate::error::ApiError;
use crate::session::{Entry, Feedback, SessionInfo};
use crate::world_view::{WorldView, MAP_PNG};
use crate::App;
use axum::extract::rejection::JsonRejection;
use axum::extract::{DefaultBodyLimit, Path, State};
use axum::http::{header, HeaderMap, StatusCode, Uri};
use axum::response::{IntoResponse, Response};
use axum::routing::{delete, get, post};
use axum::{middleware, Json, Router};
use serde::Deserialize;
use serde_json::json;
use sil_memory::TaughtKind;
use std::sync::Arc;

/// Every route, as (method, path); the OpenAPI document lists the same.
pub const ROUTES: &[(&str, &str)] = &[
    ("GET", "/"),
    ("GET", "/api/openapi.json"),
    ("GET", "/api/world"),
    ("GET", MAP_PNG),
    ("POST", "/api/sessions"),
    ("DELETE", "/api/sessions/{id}"),
    ("GET", "/api/sessions/{id}/ws"),
    ("POST", "/api/sessions/{id}/say"),
    ("POST", "/api/sessions/{id}/stop"),
    ("GET", "/api/sessions/{id}/state"),
    ("GET", "/api/sessions/{id}/memory"),
    ("DELETE", "/api/sessions/{id}/memory/{kind}/{key}"),
    ("POST", "/api/sessions/{id}/feedback"),
];

/// The OpenAPI 3 document of the API.
pub const OPENAPI: &str = include_str!("openapi.json");

/// The server's routes, behind the access token.
pub fn router(app: Arc<App>) -> Router {
    let limit = app.config.limits.max_message_bytes;
    Router::new()
        .route("/", get(crate::web::page))
        .route("/api/openapi.json", get(openapi))
        .route("/api/world", get(world))
        .route(MAP_PNG, get(map_png))
        .route("/api/sessions", post(create_session))
        .route("/api/sessions/{id}", delete(close_session))
        .route("/api/sessions/{id}/ws", get(crate::ws::socket))
        .route("/api/sessions/{id}/say", post(say))
        .route("/api/sessions/{id}/stop", post(stop))
        .route("/api/sessions/{id}/state", get(state))
        .route("/api/sessions/{id}/memory", get(memory))
        .route("/api/sessions/{id}/memory/{kind}/{key}", delete(forget))
        .route("/api/sessions/{id}/feedback", post(feedback))
        .fallback(not_found)
        .layer(DefaultBodyLimit::max(limit))
        .layer(middleware::from_fn_with_state(app.clone(), require_token))
        .with_state(app)
}

/// The session key a request presents.
pub(crate) fn session_key(headers: &HeaderMap, uri: &Uri) -> Option<String> {
    headers
        .get("x-session-key")
        .and_then(|v| v.to_str().ok())
        .map(str::to_string)
        .or_else(|| query_param(uri, "session_key"))
}

/// A JSON body, or a 400 that says what is wrong with it.
fn body<T>(parsed: Result<Json<T>, JsonRejection>) -> Result<T, ApiError> {
    match parsed {
        Ok(Json(v)) => Ok(v),
        Err(e) => Err(ApiError::new(
            if e.status() == StatusCode::PAYLOAD_TOO_LARGE {
                StatusCode::PAYLOAD_TOO_LARGE
            } else {
                StatusCode::BAD_REQUEST
            },
            e.body_text(),
        )),
    }
}

async fn not_found(uri: Uri) -> ApiError {
    ApiError::not_found(format!("no such route: {}", uri.path()))
}

async fn openapi() -> Response {
    ([(header::CONTENT_TYPE, "application/json")], OPENAPI).into_response()
}

async fn world(State(app): State<Arc<App>>) -> Json<WorldView> {
    Json(WorldView::of(&app.factory.world()))
}

async fn map_png(State(app): State<Arc<App>>) -> Response {
    ([(header::CONTENT_TYPE, "image/png")], app.map_png.clone()).into_response()
}

/// `POST /api/sessions`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct NewSession {
    user: String,
}

async fn create_session(
    State(app): State<Arc<App>>,
    request: Result<Json<NewSession>, JsonRejection>,
) -> Result<(StatusCode, Json<SessionInfo>), ApiError> {
    let user = body(request)?.user.trim().to_string();
    sil_memory::check_user(&user).map_err(|e| ApiError::bad_request(e.to_string()))?;
    if app.sessions.of_user(&user).is_some() {
        return Err(ApiError::conflict(format!(
            "{user} already has a session on this server"
        )));
    }
    let opener = app.clone();
    let opened = tokio::task::spawn_blocking(move || opener.open_session(&user))
        .await
        .map_err(|e| ApiError::internal(format!("opening the session failed: {e}")))?;
    let session = opened.map_err(|e| match e {
        crate::Error::Busy(why) => ApiError::conflict(why),
        e => ApiError::internal(format!("could not open the session: {e}")),
    })?;
    if let Err(e) = app.sessions.insert(session.clone()) {
        tokio::task::spawn_blocking(move || session.close());
        return Err(e);
    }
    Ok((StatusCode::CREATED, Json(session.info.clone())))
}

/// The session of a request about session `id`.
fn session_of(
    app: &App,
    id: &str,
    headers: &HeaderMap,
    uri: &Uri,
) -> Result<Arc<crate::session::Session>, ApiError> {
    app.sessions.get(id, session_key(headers, uri).as_deref())
}

async fn close_session(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
) -> Result<StatusCode, ApiError> {
    session_of(&app, &id, &headers, &uri)?;
    if let Some(session) = app.sessions.remove(&id) {
        // The running turn finishes first: off the runtime's threads.
        tokio::task::spawn_blocking(move || session.close())
            .await
            .map_err(|e| ApiError::internal(format!("closing the session failed: {e}")))?;
    }
    Ok(StatusCode::NO_CONTENT)
}

/// `POST …/say`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Say {
    text: String,
}

async fn say(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
    request: Result<Json<Say>, JsonRejection>,
) -> Result<(StatusCode, Json<serde_json::Value>), ApiError> {
    let session = session_of(&app, &id, &headers, &uri)?;
    let text = body(request)?.text;
    session.say(&text).map_err(refused)?;
    Ok((StatusCode::ACCEPTED, Json(json!({ "queued": true }))))
}

/// The status of a turn that was not queued.
pub(crate) fn refused(r: crate::session::Refused) -> ApiError {
    use crate::session::Refused;
    match r {
        Refused::TooLong(..) => ApiError::new(StatusCode::PAYLOAD_TOO_LARGE, r.to_string()),
        Refused::Busy(_) | Refused::Closed => ApiError::unavailable(r.to_string()),
    }
}

async fn stop(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
) -> Result<Json<serde_json::Value>, ApiError> {
    session_of(&app, &id, &headers, &uri)?.stop();
    Ok(Json(json!({ "stopped": true })))
}

async fn state(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
) -> Result<Json<crate::view::View>, ApiError> {
    Ok(Json(session_of(&app, &id, &headers, &uri)?.view()))
}

async fn memory(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
) -> Result<Json<crate::view::MemoryView>, ApiError> {
    Ok(Json(session_of(&app, &id, &headers, &uri)?.memory()))
}

/// The memory entry a URL names.
fn entry(kind: &str, key: &str) -> Result<Entry, ApiError> {
    let taught = |k| Ok(Entry::Taught(k, key.to_string()));
    match kind {
        "alias" | "procedure" => taught(TaughtKind::Procedure),
        "preference" => taught(TaughtKind::Preference),
        "learned" => taught(TaughtKind::Learned),
        "episode" => key.parse().map(Entry::Episode).map_err(|_| {
            ApiError::bad_request(format!("an episode's key is its id, a number; got {key:?}"))
        }),
        other => Err(ApiError::bad_request(format!(
            "unknown kind {other:?}: alias, preference, learned or episode"
        ))),
    }
}

async fn forget(
    State(app): State<Arc<App>>,
    Path((id, kind, key)): Path<(String, String, String)>,
    headers: HeaderMap,
    uri: Uri,
) -> Result<StatusCode, ApiError> {
    let session = session_of(&app, &id, &headers, &uri)?;
    if session.forget(entry(&kind, &key)?).await? {
        Ok(StatusCode::NO_CONTENT)
    } else {
        Err(ApiError::not_found(format!(
            "{} has no {kind} {key:?}",
            session.info.user
        )))
    }
}

async fn feedback(
    State(app): State<Arc<App>>,
    Path(id): Path<String>,
    headers: HeaderMap,
    uri: Uri,
    request: Result<Json<Feedback>, JsonRejection>,
) -> Result<Json<serde_json::Value>, ApiError> {
    let session = session_of(&app, &id, &headers, &uri)?;
    let f = body(request)?;
    if !(1..=5).contains(&f.satisfaction) {
        return Err(ApiError::bad_request(format!(
            "satisfaction is 1 to 5, got {}",
            f.satisfaction
        )));
    }
    let learned = session.feedback(f).await?;
    Ok(Json(json!({ "learned": learned })))
}
