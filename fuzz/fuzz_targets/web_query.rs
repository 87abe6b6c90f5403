//! The web API's handling of a request up to the command: the route, the query string
//! (`crates/web/src/query.rs`: pairs, percent escapes, UTF-8), the uploaded hand, the option
//! table and value parsers (`Request::from_query`) and the web's own bounds (`bounds.rs`),
//! through the real router in-process. The command is never run: the executor is a stand-in
//! that checks the request it is given is within the web page's bounds and answers 500 with a
//! marker.
//!
//! Never a panic (a panic in a handler would be a dropped connection); every answer is JSON
//! `{"error": "…"}` of one line, with 400, 404, 405 or 413 (or the stand-in's 500).

#![no_main]

use std::sync::{Arc, OnceLock};

use arbitrary::Arbitrary;
use axum::Router;
use axum::body::Body;
use axum::http::{Request as HttpRequest, StatusCode};
use handsynth_commands::{COMMANDS, Error, Request};
use handsynth_fuzz::check_error_line;
use handsynth_web::{Executor, Limits, router_with};
use libfuzzer_sys::fuzz_target;
use tower::ServiceExt;

/// What the stand-in executor answers: the request got through every check.
const NOT_RUN: &str = "fuzz: the request was accepted (not run)";

#[derive(Debug, Arbitrary)]
struct Input {
    /// `/api`, `/svg`, `/csv`, `/view`, or another first segment.
    kind: u8,
    /// A command of the layer, or `other`.
    command: u8,
    other: String,
    query: Query,
    /// A POST body (a hand file), with the `X-Hand-Name` header.
    body: Option<(String, Option<String>)>,
}

#[derive(Debug, Arbitrary)]
enum Query {
    /// The query string as bytes (those a URI cannot hold are percent-escaped; `%` is kept).
    Raw(Vec<u8>),
    /// `name=value` pairs: names of the command's options (or any), values as text, escaped
    /// to the degree `escape` says.
    Pairs(Vec<(Name, String, u8)>),
}

#[derive(Debug, Arbitrary)]
enum Name {
    /// The command's option of this index.
    Option(u8),
    /// Any name.
    Any(String),
}

fn runtime() -> &'static tokio::runtime::Runtime {
    static RUNTIME: OnceLock<tokio::runtime::Runtime> = OnceLock::new();
    RUNTIME.get_or_init(|| {
        tokio::runtime::Builder::new_current_thread()
            .enable_time()
            .build()
            .expect("a runtime")
    })
}

fn app() -> &'static Router {
    static APP: OnceLock<Router> = OnceLock::new();
    APP.get_or_init(|| {
        let executor: Executor = Arc::new(|request: &Request| {
            within_bounds(request, &Limits::default());
            Err(Error::Internal(NOT_RUN.to_owned()))
        });
        router_with(executor, Limits::default())
    })
}

/// A request that reached the executor is within the web page's bounds (`Limits`).
fn within_bounds(request: &Request, limits: &Limits) {
    let check_limits = |l: &handsynth_commands::LimitOptions| {
        assert!(l.fingers.max() <= limits.max_fingers, "{request:?}");
        assert!(l.mobility.max() <= limits.max_mobility, "{request:?}");
        assert!(l.min_joints <= limits.max_joints, "{request:?}");
        assert!(
            l.max_joints.is_none_or(|m| m <= limits.max_joints),
            "{request:?}"
        );
    };
    match request {
        Request::Mobility(r) => {
            assert!(r.joints.len() <= limits.max_fingers as usize, "{request:?}");
            assert!(
                r.trials.is_none_or(|t| t <= limits.max_trials),
                "{request:?}"
            );
            check_limits(&r.limits);
        }
        Request::Synthesize(r) => {
            assert!(!r.verify, "{request:?}");
            check_limits(&r.limits);
        }
        Request::Atlas(r) => assert!(r.grid <= limits.max_atlas_grid, "{request:?}"),
        Request::Orientation(r) => {
            assert!(
                r.profile.is_none_or(|p| p <= limits.max_profile),
                "{request:?}"
            );
            hand_within(&r.hand, limits);
        }
        Request::Workspace(r) => hand_within(&r.hand, limits),
        _ => {}
    }
}

/// An uploaded hand has at most `max_fingers` fingers.
fn hand_within(hand: &handsynth_commands::HandOptions, limits: &Limits) {
    if let Some(file) = &hand.file
        && let Ok(h) = handsynth_workspace::PlanarHand::from_toml(&file.text)
    {
        assert!(
            h.fingers.len() <= limits.max_fingers as usize,
            "{} fingers",
            h.fingers.len()
        );
    }
}

/// Whether `b` may stand in a URI's query as it is.
fn query_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b"-._~!$&'()*+,;=:@/?%".contains(&b)
}

fn escape(bytes: &[u8], everything: bool, out: &mut String) {
    for &b in bytes {
        if query_byte(b) && (!everything || b.is_ascii_alphanumeric()) {
            out.push(char::from(b));
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
}

fuzz_target!(|input: Input| {
    let kind = ["api", "svg", "csv", "view", "other"][usize::from(input.kind) % 5];
    let spec = COMMANDS.get(usize::from(input.command) % (COMMANDS.len() + 1));
    let mut path = format!("/{kind}/");
    match spec {
        Some(spec) => path.push_str(spec.name),
        None if input.other.is_empty() => path.push('x'),
        None => escape(input.other.as_bytes(), true, &mut path),
    }
    let mut query = String::new();
    match &input.query {
        Query::Raw(bytes) => escape(bytes, false, &mut query),
        Query::Pairs(pairs) => {
            let options: Vec<&str> =
                spec.map_or_else(Vec::new, |s| s.options().map(|o| o.name).collect());
            for (i, (name, value, how)) in pairs.iter().enumerate() {
                if i > 0 {
                    query.push('&');
                }
                let name = match name {
                    Name::Option(k) if !options.is_empty() => {
                        options[usize::from(*k) % options.len()]
                    }
                    Name::Option(_) => "x",
                    Name::Any(s) => s.as_str(),
                };
                escape(name.as_bytes(), how & 1 == 1, &mut query);
                if how & 2 == 0 {
                    query.push('=');
                    escape(value.as_bytes(), how & 4 == 4, &mut query);
                }
            }
        }
    }
    let uri = if query.is_empty() {
        path
    } else {
        format!("{path}?{query}")
    };
    let mut builder = HttpRequest::builder().uri(&uri);
    let body = match &input.body {
        None => Body::empty(),
        Some((text, name)) => {
            builder = builder.method("POST");
            if let Some(name) = name {
                builder = builder.header("x-hand-name", name.as_bytes());
            }
            Body::from(text.clone())
        }
    };
    let Ok(request) = builder.body(body) else {
        // Not a request a client could send (an invalid URI or header).
        return;
    };
    let (status, text) = runtime().block_on(async {
        let response = app()
            .clone()
            .oneshot(request)
            .await
            .expect("the router is infallible");
        let status = response.status();
        let bytes = axum::body::to_bytes(response.into_body(), usize::MAX)
            .await
            .expect("a body");
        (status, bytes)
    });
    let json: serde_json::Value = serde_json::from_slice(&text)
        .unwrap_or_else(|e| panic!("{uri}: {status} with a body that is not JSON ({e}): {text:?}"));
    let object = json.as_object().expect("an object");
    assert_eq!(object.len(), 1, "{uri}: {json}");
    let message = object
        .get("error")
        .and_then(|m| m.as_str())
        .unwrap_or_else(|| panic!("{uri}: {status} {json}"));
    check_error_line(&uri, message);
    match status {
        StatusCode::BAD_REQUEST
        | StatusCode::NOT_FOUND
        | StatusCode::METHOD_NOT_ALLOWED
        | StatusCode::PAYLOAD_TOO_LARGE => {}
        StatusCode::INTERNAL_SERVER_ERROR => assert_eq!(message, NOT_RUN, "{uri}"),
        other => panic!("{uri}: status {other}: {message}"),
    }
});
