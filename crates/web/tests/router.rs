//! The router in-process, with a recording stand-in for the command layer: how requests
//! become typed requests, what is refused before anything runs, and how answers and failures
//! are told.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use handsynth_commands::{
    Error, HandFile, HandOptions, Request as Command, SynthesizeRequest, WorkspaceRequest,
};
use handsynth_web::{Executor, Limits, router, router_with};
use tower::ServiceExt;

/// The orientation that makes the stand-in fail as the command layer would on bad input.
const BAD_PHI: f64 = 111.0;
/// The orientation that makes it fail otherwise (HTTP 500).
const BROKEN_PHI: f64 = 222.0;
/// The orientation that makes it sleep for 600 ms.
const SLOW_PHI: f64 = 333.0;

/// An executor that records every request and answers with the command layer, except for the
/// orientations above.
fn recording() -> (Executor, Arc<Mutex<Vec<Command>>>) {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let log = seen.clone();
    let executor: Executor = Arc::new(move |request: &Command| {
        log.lock().expect("not poisoned").push(request.clone());
        if let Command::Workspace(w) = request {
            if w.phi == BAD_PHI {
                return Err(Error::BadInput(
                    "invalid value '111' for '--phi': refused".to_owned(),
                ));
            }
            if w.phi == BROKEN_PHI {
                return Err(Error::Internal("it broke".to_owned()));
            }
            if w.phi == SLOW_PHI {
                std::thread::sleep(Duration::from_millis(600));
            }
        }
        handsynth_commands::run(request)
    });
    (executor, seen)
}

async fn send(app: &axum::Router, request: Request<Body>) -> (StatusCode, String, String) {
    let response = app.clone().oneshot(request).await.expect("infallible");
    let status = response.status();
    let content_type = response
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_owned();
    let bytes = axum::body::to_bytes(response.into_body(), 1 << 24)
        .await
        .expect("a body");
    (
        status,
        content_type,
        String::from_utf8(bytes.to_vec()).expect("UTF-8"),
    )
}

async fn get(app: &axum::Router, uri: &str) -> (StatusCode, String, String) {
    send(
        app,
        Request::get(uri).body(Body::empty()).expect("a request"),
    )
    .await
}

fn error_of(body: &str) -> String {
    let v: serde_json::Value = serde_json::from_str(body).expect("JSON error");
    v["error"].as_str().expect("an error message").to_owned()
}

const SYMMETRIC: &str = "base-side=1&links=0.6%2C0.4&grasp-radius=0.3";

#[tokio::test]
async fn a_query_becomes_the_typed_request_with_json_output() {
    let (executor, seen) = recording();
    let app = router_with(executor, Limits::default());
    let (status, content_type, body) =
        get(&app, &format!("/api/workspace?{SYMMETRIC}&phi=-20")).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert_eq!(content_type, "application/json");
    let request = seen.lock().expect("not poisoned")[0].clone();
    assert_eq!(
        request,
        Command::Workspace(WorkspaceRequest {
            hand: HandOptions {
                base_side: Some(1.0),
                links: Some(vec![0.6, 0.4]),
                grasp_radius: Some(0.3),
                file: None,
                ..Default::default()
            },
            phi: -20.0,
            phi_range: None,
            actuated: None,
            characteristic_length: None,
        })
    );
    // The JSON is the command line's.
    let answer: serde_json::Value = serde_json::from_str(&body).expect("JSON");
    assert_eq!(answer["phi_deg"], -20.0);
    assert_eq!(answer["outcome"], "region");
}

#[tokio::test]
async fn flags_take_true_or_false() {
    let (executor, seen) = recording();
    let app = router_with(executor, Limits::default());
    let (status, _, body) = get(&app, "/api/synthesize?planar=true&mixed=false&count").await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let request = seen.lock().expect("not poisoned")[0].clone();
    let Command::Synthesize(SynthesizeRequest {
        count,
        mixed,
        limits,
        ..
    }) = request
    else {
        panic!("not a synthesis: {request:?}");
    };
    assert!(count && !mixed && limits.planar);
    let (status, _, body) = get(&app, "/api/synthesize?planar=yes").await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains("'yes' for '--planar'"), "{body}");
}

#[tokio::test]
async fn unknown_commands_options_and_routes_are_refused_without_running() {
    let (executor, seen) = recording();
    let app = router_with(executor, Limits::default());
    for (uri, status, needle) in [
        (
            "/api/serve",
            StatusCode::BAD_REQUEST,
            "unknown command 'serve'",
        ),
        (
            "/api/report?out=/tmp/x",
            StatusCode::BAD_REQUEST,
            "unknown command 'report'",
        ),
        (
            "/api/workspace?svg=/etc/passwd",
            StatusCode::BAD_REQUEST,
            "unknown option 'svg'",
        ),
        (
            "/api/workspace?format=text",
            StatusCode::BAD_REQUEST,
            "unknown option 'format'",
        ),
        (
            "/api/workspace?hand=/etc/passwd",
            StatusCode::BAD_REQUEST,
            "upload a hand file with POST",
        ),
        (
            "/api/workspace?phi=1&phi=2",
            StatusCode::BAD_REQUEST,
            "more than once",
        ),
        (
            "/api/workspace?phi=%zz",
            StatusCode::BAD_REQUEST,
            "percent escape",
        ),
        (
            "/api/workspace?phi=1&phi-range=0..10",
            StatusCode::BAD_REQUEST,
            "cannot be used with",
        ),
        (
            "/svg/criteria?base-side=1",
            StatusCode::BAD_REQUEST,
            "draws no picture",
        ),
        ("/csv/workspace", StatusCode::BAD_REQUEST, "writes no CSV"),
        (
            "/api/synthesize?verify=true",
            StatusCode::BAD_REQUEST,
            "unknown option 'verify'",
        ),
        ("/nothing/here", StatusCode::NOT_FOUND, "no such page"),
    ] {
        let (got, content_type, body) = get(&app, uri).await;
        assert_eq!(got, status, "{uri}: {body}");
        assert_eq!(content_type, "application/json", "{uri}");
        assert!(error_of(&body).contains(needle), "{uri}: {body}");
    }
    assert!(seen.lock().expect("not poisoned").is_empty());
}

#[tokio::test]
async fn requests_over_the_limits_are_refused() {
    let (executor, seen) = recording();
    let app = router_with(executor, Limits::default());
    let long = format!("/api/workspace?phi={}", "1".repeat(300));
    let huge_query = format!("/api/contacts?{}", "a=1&".repeat(600));
    for (uri, needle) in [
        (
            "/api/atlas?grid=41&l1=0..1&l2=0..1&base-side=1&grasp-radius=0.3",
            "'41' for '--grid'",
        ),
        (
            "/api/atlas?grid=6&l1=0..1&l2=0..1&base-side=1&grasp-radius=0.3&metric=orientation&object=triangle",
            "'6' for '--grid'",
        ),
        ("/api/synthesize?fingers=3..9", "'3..9' for '--fingers'"),
        ("/api/synthesize?mobility=100", "'100' for '--mobility'"),
        (
            "/api/mobility?joints=1,1,1,1,1,1,1,1,1&contact-dof=0",
            "'--joints'",
        ),
        ("/api/orientation?profile=100000", "'--profile'"),
        (long.as_str(), "longer than 256 bytes"),
        (huge_query.as_str(), "query is longer than"),
    ] {
        let (status, _, body) = get(&app, uri).await;
        assert_eq!(status, StatusCode::BAD_REQUEST, "{uri}: {body}");
        assert!(error_of(&body).contains(needle), "{uri}: {body}");
    }
    assert!(seen.lock().expect("not poisoned").is_empty());
}

#[tokio::test]
async fn bad_values_and_failures_become_400_and_500() {
    let (executor, _) = recording();
    let app = router_with(executor, Limits::default());
    let (status, _, body) = get(&app, "/api/workspace?phi=bad").await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert_eq!(
        error_of(&body),
        "invalid value 'bad' for '--phi': 'bad' is not a number: expected an angle in degrees"
    );
    let (status, _, body) = get(&app, &format!("/api/workspace?phi={BAD_PHI}")).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert_eq!(error_of(&body), "invalid value '111' for '--phi': refused");
    let (status, _, body) = get(&app, &format!("/api/workspace?phi={BROKEN_PHI}")).await;
    assert_eq!(status, StatusCode::INTERNAL_SERVER_ERROR);
    assert_eq!(error_of(&body), "it broke");
}

#[tokio::test]
async fn an_answer_over_the_size_limit_is_refused() {
    let (executor, _) = recording();
    let limits = Limits {
        max_answer_bytes: 1000,
        ..Limits::default()
    };
    let app = router_with(executor, limits);
    let (status, _, body) = get(&app, "/api/criteria?base-side=1&links=0.6,0.4").await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let (status, _, body) = get(&app, "/api/synthesize?fingers=3..8&mobility=0..12").await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{body}");
    assert!(error_of(&body).contains("narrow the query"), "{body}");
}

#[tokio::test]
async fn a_request_past_its_time_is_answered_503_and_the_slot_is_kept() {
    let (executor, _) = recording();
    let limits = Limits {
        timeout: Duration::from_millis(150),
        max_concurrent: 1,
        ..Limits::default()
    };
    let app = router_with(executor, limits);
    let started = std::time::Instant::now();
    let (status, _, body) = get(&app, &format!("/api/workspace?{SYMMETRIC}&phi={SLOW_PHI}")).await;
    assert_eq!(status, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert!(error_of(&body).contains("took longer than"), "{body}");
    assert!(started.elapsed() < Duration::from_millis(500));
    // The slow command still holds the only slot: the next request finds the server busy.
    let (status, _, body) = get(&app, &format!("/api/workspace?{SYMMETRIC}&phi=1")).await;
    assert_eq!(status, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert!(error_of(&body).contains("busy"), "{body}");
    // Once it is done, requests run again.
    tokio::time::sleep(Duration::from_millis(600)).await;
    let (status, _, body) = get(&app, &format!("/api/workspace?{SYMMETRIC}&phi=1")).await;
    assert_eq!(status, StatusCode::OK, "{body}");
}

#[tokio::test]
async fn pictures_and_tables_come_from_the_answer_with_no_file_written() {
    let app = router(Limits::default());
    let before: Vec<_> = std::fs::read_dir(std::env::temp_dir())
        .expect("a temporary folder")
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().starts_with("handsynth-web"))
        .collect();
    let (status, content_type, body) =
        get(&app, &format!("/svg/workspace?{SYMMETRIC}&phi=3")).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert_eq!(content_type, "image/svg+xml");
    assert!(body.starts_with("<svg"), "{body}");
    let (status, content_type, body) = get(
        &app,
        "/csv/atlas?grid=2&l1=0.5..1&l2=0.5..1&base-side=1&grasp-radius=0.3",
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert!(content_type.starts_with("text/csv"));
    assert!(body.starts_with("l1,l2,area\n0.5,0.5,"), "{body}");
    assert_eq!(body.lines().count(), 5, "{body}");
    // One request gives the page the answer and the picture of one computation.
    let (status, _, body) = get(&app, &format!("/view/workspace?{SYMMETRIC}&phi=3")).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let view: serde_json::Value = serde_json::from_str(&body).expect("JSON");
    assert_eq!(view["answer"]["phi_deg"], 3.0);
    assert!(view["svg"].as_str().is_some_and(|s| s.starts_with("<svg")));
    let after = std::fs::read_dir(std::env::temp_dir())
        .expect("a temporary folder")
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().starts_with("handsynth-web"))
        .count();
    assert_eq!(after, before.len(), "the server wrote temporary files");
}

#[tokio::test]
async fn an_uploaded_hand_goes_by_its_own_name_and_is_bounded() {
    let (executor, seen) = recording();
    let limits = Limits {
        max_body_bytes: 4096,
        ..Limits::default()
    };
    let app = router_with(executor, limits);
    let finger = "[[finger]]\nbase = [0, 0]\nlinks = [1, 1]\ncontact = [0, 0]\n";
    let hand = finger.repeat(2);
    let request = Request::post("/api/workspace?phi=10")
        .header("x-hand-name", "my-hand.toml")
        .body(Body::from(hand.clone()))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let Command::Workspace(w) = seen.lock().expect("not poisoned")[0].clone() else {
        panic!("not a workspace");
    };
    assert_eq!(
        w.hand.file,
        Some(HandFile {
            name: "my-hand.toml".to_owned(),
            text: hand.clone()
        })
    );
    // Without a name it is `hand.toml`, in messages too.
    let request = Request::post("/api/workspace")
        .body(Body::from("[[finger]]\nbase = [0, 0]\n"))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains("hand file 'hand.toml'"), "{body}");

    let nine = finger.repeat(9);
    let request = Request::post("/api/workspace")
        .body(Body::from(nine))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains("9 fingers"), "{body}");

    let request = Request::post("/api/workspace")
        .body(Body::from("x".repeat(5000)))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::PAYLOAD_TOO_LARGE);
    assert!(error_of(&body).contains("larger than 4096 bytes"), "{body}");

    let request = Request::post("/api/criteria")
        .body(Body::from(hand.clone()))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains("takes no hand file"), "{body}");
}

#[tokio::test]
async fn the_page_its_assets_and_the_api_document_are_served() {
    let app = router(Limits::default());
    for (uri, kind, needle) in [
        ("/", "text/html", "id=\"error\""),
        ("/app.js", "text/javascript", "view(\"workspace\""),
        ("/style.css", "text/css", "#error"),
        ("/favicon.svg", "image/svg+xml", "<svg"),
        (
            "/api/openapi.json",
            "application/json",
            "\"/api/workspace\"",
        ),
    ] {
        let (status, content_type, body) = get(&app, uri).await;
        assert_eq!(status, StatusCode::OK, "{uri}");
        assert!(content_type.starts_with(kind), "{uri}: {content_type}");
        assert!(body.contains(needle), "{uri}");
    }
}

#[tokio::test]
async fn the_api_document_lists_every_option_of_every_command() {
    let document: serde_json::Value =
        serde_json::to_value(handsynth_web::openapi::document()).expect("JSON");
    for command in handsynth_commands::COMMANDS {
        let path = &document["paths"][format!("/api/{}", command.name)]["get"];
        let names: Vec<&str> = path["parameters"]
            .as_array()
            .map(|p| p.iter().filter_map(|p| p["name"].as_str()).collect())
            .unwrap_or_default();
        let expected: Vec<&str> = command.options().map(|o| o.name).collect();
        assert_eq!(names, expected, "{}", command.name);
    }
}

/// The JSON answers are declared by the command layer's answer schemas, every reference of the
/// document resolves among its components, and `/view` is `{"answer": …, "svg": string}`.
#[tokio::test]
async fn the_api_document_declares_every_json_answer_by_its_schema() {
    let document: serde_json::Value =
        serde_json::to_value(handsynth_web::openapi::document()).expect("JSON");
    let components = &document["components"]["schemas"];
    fn references<'a>(value: &'a serde_json::Value, out: &mut Vec<&'a str>) {
        match value {
            serde_json::Value::Object(map) => {
                if let Some(r) = map.get("$ref").and_then(serde_json::Value::as_str) {
                    out.push(r);
                }
                map.values().for_each(|v| references(v, out));
            }
            serde_json::Value::Array(list) => list.iter().for_each(|v| references(v, out)),
            _ => {}
        }
    }
    let mut all = Vec::new();
    references(&document, &mut all);
    assert!(!all.is_empty());
    for reference in all {
        let name = reference
            .strip_prefix("#/components/schemas/")
            .unwrap_or_else(|| panic!("{reference}"));
        assert!(components[name].is_object(), "{reference} does not resolve");
    }
    let schema = |path: &str| {
        document["paths"][path]["get"]["responses"]["200"]["content"]["application/json"]["schema"]
            .clone()
    };
    for command in handsynth_commands::COMMANDS {
        let expected = serde_json::to_value(
            handsynth_commands::answer_schema(command.name).expect("a command"),
        )
        .expect("JSON");
        assert_eq!(
            schema(&format!("/api/{}", command.name)),
            expected,
            "{}",
            command.name
        );
        if command.draws {
            let view = schema(&format!("/view/{}", command.name));
            assert_eq!(view["properties"]["answer"], expected, "{}", command.name);
            assert_eq!(view["properties"]["svg"]["type"], "string");
            assert_eq!(view["required"], serde_json::json!(["answer", "svg"]));
        }
    }
}

/// Issue 12: a method a route does not take is 405 with `{"error": …}` and `Allow`, not an
/// empty body; and an error line cuts a long quoted value to a readable length.
#[tokio::test]
async fn other_methods_and_long_values_get_a_readable_error() {
    let app = router(Limits::default());
    for (method, uri, allowed) in [
        ("PUT", "/api/workspace", "GET, POST"),
        ("DELETE", "/svg/atlas", "GET, POST"),
        ("PUT", "/", "GET"),
        ("PATCH", "/api/openapi.json", "GET"),
    ] {
        let response = app
            .clone()
            .oneshot(
                Request::builder()
                    .method(method)
                    .uri(uri)
                    .body(Body::empty())
                    .expect("a request"),
            )
            .await
            .expect("infallible");
        assert_eq!(
            response.status(),
            StatusCode::METHOD_NOT_ALLOWED,
            "{method} {uri}"
        );
        assert_eq!(
            response
                .headers()
                .get(header::ALLOW)
                .and_then(|v| v.to_str().ok()),
            Some(allowed),
            "{method} {uri}"
        );
        let body = axum::body::to_bytes(response.into_body(), 1 << 16)
            .await
            .expect("a body");
        let message = error_of(std::str::from_utf8(&body).expect("UTF-8"));
        assert!(message.contains(&format!("method {method}")), "{message}");
    }
    let long = "9".repeat(200);
    let (status, _, body) = get(&app, &format!("/api/workspace?{SYMMETRIC}&phi=x{long}")).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    let message = error_of(&body);
    assert!(message.len() < 300, "{message}");
    assert!(message.contains("more characters)"), "{message}");
}

/// Fuzzing's F1, F5, F7: a line break in a command's name, a hand file that is not TOML (its
/// whole report, excerpt included, was the error), a long path: each gets one short line.
#[tokio::test]
async fn errors_are_one_short_line_whatever_the_request_held() {
    let app = router(Limits::default());
    let (status, _, body) = get(&app, "/svg/%0Ax%07").await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{body}");
    let message = error_of(&body);
    assert!(
        !message.contains('\n') && message.contains("\\n"),
        "{message}"
    );
    let request = Request::post("/api/workspace")
        .header("x-hand-name", "mine.toml")
        .body(Body::from(format!("x = \"{}", "a".repeat(3000))))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    let message = error_of(&body);
    assert!(
        message.starts_with("hand file 'mine.toml': line 1, column "),
        "{message}"
    );
    assert!(message.len() < 200, "{}", message.len());
    let (status, _, body) = get(&app, &format!("/other/{}", "p".repeat(2300))).await;
    assert_eq!(status, StatusCode::NOT_FOUND);
    assert!(error_of(&body).len() < 300, "{body}");
}
