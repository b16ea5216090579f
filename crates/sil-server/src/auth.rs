//! The access token: every request and WebSocket presents it as
//! `Authorization: Bearer TOKEN` or as the `token` query parameter (the URL
//! the server prints carries it; the page moves it out of the address bar).
//! As Jupyter does, the page opened with the token in its URL also gets it
//! as a cookie (HttpOnly, SameSite=Strict, named after the port), so that
//! reloading the page — now without the token in its address — still works.

use crate::error::ApiError;
use crate::App;
use axum::extract::{Request, State};
use axum::http::{header, HeaderMap, HeaderValue, Uri};
use axum::middleware::Next;
use axum::response::Response;
use rand::Rng;
use std::sync::Arc;

/// Who may use the server.
#[derive(Clone, PartialEq, Eq)]
pub enum Access {
    /// Requests must carry this token.
    Token(String),
    /// No token (`--no-token`): only for a server bound to loopback.
    Open,
}

impl std::fmt::Debug for Access {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Never into a log.
        match self {
            Access::Token(_) => f.write_str("Token(…)"),
            Access::Open => f.write_str("Open"),
        }
    }
}

/// A fresh random token: 24 bytes from the operating system's generator, hex.
pub fn random_token() -> String {
    let bytes: [u8; 24] = rand::rng().random();
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The value of query parameter `name` in `uri`, if given.
pub(crate) fn query_param(uri: &Uri, name: &str) -> Option<String> {
    let query = uri.query()?;
    form_urlencoded::parse(query.as_bytes())
        .find(|(k, _)| k == name)
        .map(|(_, v)| v.into_owned())
}

/// The name of the token's cookie: one per port, since cookies are shared
/// by every port of a host.
fn cookie_name(headers: &HeaderMap) -> String {
    let port = headers
        .get(header::HOST)
        .and_then(|v| v.to_str().ok())
        .and_then(|h| h.rsplit_once(':'))
        .map_or("80", |(_, p)| p)
        .to_string();
    format!(
        "sil-token-{}",
        port.replace(|c: char| !c.is_ascii_digit(), "")
    )
}

/// The token a request presents, from its header, its query or the cookie.
fn presented(headers: &HeaderMap, uri: &Uri) -> Option<String> {
    let bearer = headers
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.strip_prefix("Bearer "))
        .map(|t| t.trim().to_string());
    let cookie = || {
        let name = cookie_name(headers);
        headers
            .get_all(header::COOKIE)
            .iter()
            .filter_map(|v| v.to_str().ok())
            .flat_map(|v| v.split(';'))
            .filter_map(|kv| kv.trim().split_once('='))
            .find(|(k, _)| *k == name)
            .map(|(_, v)| v.to_string())
    };
    bearer.or_else(|| query_param(uri, "token")).or_else(cookie)
}

/// Compares without an early exit, so that the time taken does not tell
/// how much of a guess was right.
pub(crate) fn same_secret(a: &str, b: &str) -> bool {
    a.len() == b.len()
        && a.bytes()
            .zip(b.bytes())
            .fold(0u8, |acc, (x, y)| acc | (x ^ y))
            == 0
}

/// Middleware: 401 unless the request carries the server's token.
pub(crate) async fn require_token(
    State(app): State<Arc<App>>,
    request: Request,
    next: Next,
) -> Result<Response, ApiError> {
    let mut cookie = None;
    if let Access::Token(token) = &app.config.access {
        match presented(request.headers(), request.uri()) {
            Some(given) if same_secret(&given, token) => {
                if request.uri().path() == "/" && query_param(request.uri(), "token").is_some() {
                    cookie = Some(format!(
                        "{}={token}; HttpOnly; SameSite=Strict; Path=/",
                        cookie_name(request.headers())
                    ));
                }
            }
            Some(_) => return Err(ApiError::unauthorized("wrong access token")),
            None => {
                return Err(ApiError::unauthorized(
                    "this server needs its access token: open the URL it printed, or send \
                     `Authorization: Bearer TOKEN`",
                ))
            }
        }
    }
    let mut response = next.run(request).await;
    if let Some(c) = cookie.and_then(|c| HeaderValue::from_str(&c).ok()) {
        response.headers_mut().insert(header::SET_COOKIE, c);
    }
    Ok(response)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_are_long_and_differ() {
        let (a, b) = (random_token(), random_token());
        assert_eq!(a.len(), 48);
        assert_ne!(a, b);
    }

    #[test]
    fn secrets_compare_by_content() {
        assert!(same_secret("abc", "abc"));
        assert!(!same_secret("abc", "abd"));
        assert!(!same_secret("abc", "abcd"));
    }

    #[test]
    fn the_token_comes_from_the_header_or_the_query() {
        let uri: Uri = "/api/world?token=q%20t".parse().unwrap();
        assert_eq!(presented(&HeaderMap::new(), &uri).as_deref(), Some("q t"));
        let mut headers = HeaderMap::new();
        headers.insert(header::AUTHORIZATION, "Bearer h".parse().unwrap());
        assert_eq!(presented(&headers, &uri).as_deref(), Some("h"));
        assert_eq!(presented(&HeaderMap::new(), &"/".parse().unwrap()), None);
        let mut headers = HeaderMap::new();
        headers.insert(header::HOST, "127.0.0.1:8080".parse().unwrap());
        headers.insert(
            header::COOKIE,
            "a=b; sil-token-8080=c; sil-token-9=d".parse().unwrap(),
        );
        assert_eq!(
            presented(&headers, &"/".parse().unwrap()).as_deref(),
            Some("c")
        );
    }
}
