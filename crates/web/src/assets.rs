//! The page, its script and its style sheet, embedded in the binary (no network needed).

use axum::http::header;
use axum::response::{IntoResponse, Response};

/// The page.
const PAGE: &str = include_str!("../assets/index.html");
/// Its script, plain JavaScript.
const SCRIPT: &str = include_str!("../assets/app.js");
/// Its style sheet.
const STYLE: &str = include_str!("../assets/style.css");
/// Its icon.
const FAVICON: &str = include_str!("../assets/favicon.svg");

fn asset(content_type: &'static str, body: &'static str) -> Response {
    ([(header::CONTENT_TYPE, content_type)], body).into_response()
}

pub(crate) fn page() -> Response {
    asset("text/html; charset=utf-8", PAGE)
}

pub(crate) fn script() -> Response {
    asset("text/javascript; charset=utf-8", SCRIPT)
}

pub(crate) fn style() -> Response {
    asset("text/css; charset=utf-8", STYLE)
}

pub(crate) fn favicon() -> Response {
    asset("image/svg+xml", FAVICON)
}
