//! Errors of the server: [`Error`] for starting it and opening a
//! person's agent, and [`ApiError`], a status and a sentence sent as
//! `{"error": "…"}`.

use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::Json;

/// What can go wrong starting the server or opening a person's agent.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Another process serves this person (their state folder is held).
    #[error("{0}")]
    Busy(String),
    /// The person's agent could not be opened: every cause, in words.
    #[error("{0}")]
    Open(String),
    /// The map's picture could not be drawn.
    #[error("drawing the map: {0}")]
    Map(#[from] image::ImageError),
    /// A thread of the server could not start.
    #[error("starting a thread: {0}")]
    Thread(#[from] std::io::Error),
}

impl From<sil_agent::Error> for Error {
    fn from(e: sil_agent::Error) -> Self {
        match e {
            sil_agent::Error::Busy(why) => Self::Busy(why),
            other => Self::Open(other.to_string()),
        }
    }
}

/// An HTTP error with a message for the person or program that sent the request.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{status}: {message}")]
pub struct ApiError {
    /// The status.
    pub status: StatusCode,
    /// What went wrong, in words.
    pub message: String,
}

impl ApiError {
    /// An error with `status`.
    pub fn new(status: StatusCode, message: impl Into<String>) -> Self {
        Self {
            status,
            message: message.into(),
        }
    }

    /// 400: the request is malformed.
    pub fn bad_request(message: impl Into<String>) -> Self {
        Self::new(StatusCode::BAD_REQUEST, message)
    }

    /// 401: no or a wrong access token.
    pub fn unauthorized(message: impl Into<String>) -> Self {
        Self::new(StatusCode::UNAUTHORIZED, message)
    }

    /// 403: the session is someone else's.
    pub fn forbidden(message: impl Into<String>) -> Self {
        Self::new(StatusCode::FORBIDDEN, message)
    }

    /// 404: no such thing.
    pub fn not_found(message: impl Into<String>) -> Self {
        Self::new(StatusCode::NOT_FOUND, message)
    }

    /// 409: it conflicts with what is there.
    pub fn conflict(message: impl Into<String>) -> Self {
        Self::new(StatusCode::CONFLICT, message)
    }

    /// 503: the session cannot take it now.
    pub fn unavailable(message: impl Into<String>) -> Self {
        Self::new(StatusCode::SERVICE_UNAVAILABLE, message)
    }

    /// 500: something broke on the server's side.
    pub fn internal(message: impl Into<String>) -> Self {
        Self::new(StatusCode::INTERNAL_SERVER_ERROR, message)
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (
            self.status,
            Json(serde_json::json!({ "error": self.message })),
        )
            .into_response()
    }
}
