//! The page: one HTML document with its style and script inlined (sources
//! in `crates/sil-server/web/`), so that it loads with the one request the
//! token authorises, needs no CDN and works offline.

use axum::http::header;
use axum::response::{IntoResponse, Response};
use std::sync::LazyLock;

const HTML: &str = include_str!("../web/index.html");
const STYLE: &str = include_str!("../web/style.css");
const SCRIPT: &str = include_str!("../web/app.js");

static PAGE: LazyLock<String> = LazyLock::new(|| {
    HTML.replace("/*STYLE*/", STYLE)
        .replace("/*SCRIPT*/", SCRIPT)
});

/// `GET /`: the page.
pub(crate) async fn page() -> Response {
    (
        [
            (header::CONTENT_TYPE, "text/html; charset=utf-8"),
            // The URL carries the token: never send it on to another site.
            (header::REFERRER_POLICY, "no-referrer"),
            (header::CACHE_CONTROL, "no-store"),
        ],
        PAGE.as_str(),
    )
        .into_response()
}
