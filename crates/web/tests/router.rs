//! The router in-process, with a stand-in runner: how requests become command lines, what is
//! refused before anything runs, and how the runner's answers and failures are told.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use handsynth_web::{ApiError, Limits, Runner, router};
use tower::ServiceExt;

/// A runner that records every command line and answers `{"argv": [...]}`; it writes the files
/// that `--svg=`/`--csv=` name, reads the hand file `--hand=` names into the answer, fails on
/// `--phi=bad` (bad input) and `--phi=boom` (internal), and sleeps on `--phi=slow`.
fn recording() -> (Runner, Arc<Mutex<Vec<Vec<String>>>>) {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let log = seen.clone();
    let runner: Runner = Arc::new(move |argv: Vec<String>| {
        log.lock().expect("not poisoned").push(argv.clone());
        let mut hand = None;
        for arg in &argv {
            if let Some(path) = arg.strip_prefix("--svg=") {
                std::fs::write(path, "<svg>picture</svg>").expect("writable");
            }
            if let Some(path) = arg.strip_prefix("--csv=") {
                std::fs::write(path, "l1,l2,area\n0.5,0.5,1\n").expect("writable");
            }
            if let Some(path) = arg.strip_prefix("--hand=") {
                hand = Some(std::fs::read_to_string(path).expect("the hand file exists"));
            }
            match arg.as_str() {
                "--phi=bad" => {
                    return Err(ApiError::BadInput(
                        "invalid value 'bad' for '--phi': not a number".to_owned(),
                    ));
                }
                "--phi=boom" => return Err(ApiError::Internal("it broke".to_owned())),
                "--phi=slow" => std::thread::sleep(Duration::from_millis(600)),
                _ => {}
            }
        }
        Ok(serde_json::json!({ "argv": argv, "hand": hand }).to_string())
    });
    (runner, seen)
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

#[tokio::test]
async fn a_query_runs_as_the_command_line_with_json_output() {
    let (runner, seen) = recording();
    let app = router(runner, Limits::default());
    let (status, content_type, body) = get(
        &app,
        "/api/workspace?base-side=1&links=0.6%2C0.4&grasp-radius=0.3&phi=-20",
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert_eq!(content_type, "application/json");
    let argv = seen.lock().expect("not poisoned")[0].clone();
    assert_eq!(
        argv,
        [
            "workspace",
            "--base-side=1",
            "--links=0.6,0.4",
            "--grasp-radius=0.3",
            "--phi=-20",
            "--format",
            "json"
        ]
    );
}

#[tokio::test]
async fn flags_become_bare_switches() {
    let (runner, seen) = recording();
    let app = router(runner, Limits::default());
    let (status, _, body) = get(&app, "/api/synthesize?planar=true&mixed=false&count").await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let argv = seen.lock().expect("not poisoned")[0].clone();
    assert_eq!(
        argv,
        ["synthesize", "--planar", "--count", "--format", "json"]
    );
}

#[tokio::test]
async fn unknown_commands_options_and_routes_are_refused_without_running() {
    let (runner, seen) = recording();
    let app = router(runner, Limits::default());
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
    let (runner, seen) = recording();
    let app = router(runner, Limits::default());
    let long = format!("/api/workspace?phi={}", "1".repeat(300));
    let huge_query = format!("/api/contacts?{}", "a=1&".repeat(600));
    for (uri, needle) in [
        (
            "/api/atlas?grid=41&l1=0..1&l2=0..1&base-side=1&grasp-radius=0.3",
            "'41' for '--grid'",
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
async fn the_runners_failures_become_400_and_500() {
    let (runner, _) = recording();
    let app = router(runner, Limits::default());
    let (status, _, body) = get(&app, "/api/workspace?phi=bad").await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert_eq!(
        error_of(&body),
        "invalid value 'bad' for '--phi': not a number"
    );
    let (status, _, body) = get(&app, "/api/workspace?phi=boom").await;
    assert_eq!(status, StatusCode::INTERNAL_SERVER_ERROR);
    assert_eq!(error_of(&body), "it broke");
}

#[tokio::test]
async fn an_answer_over_the_size_limit_is_refused() {
    let (runner, _) = recording();
    let limits = Limits {
        max_answer_bytes: 60,
        ..Limits::default()
    };
    let app = router(runner, limits);
    let (status, _, body) = get(&app, "/api/contacts").await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let (status, _, body) = get(&app, "/api/synthesize?fingers=3..8&mobility=0..12").await;
    assert_eq!(status, StatusCode::BAD_REQUEST, "{body}");
    assert!(error_of(&body).contains("narrow the query"), "{body}");
}

#[tokio::test]
async fn a_request_past_its_time_is_answered_503_and_the_slot_is_kept() {
    let (runner, _) = recording();
    let limits = Limits {
        timeout: Duration::from_millis(150),
        max_concurrent: 1,
        ..Limits::default()
    };
    let app = router(runner, limits);
    let started = std::time::Instant::now();
    let (status, _, body) = get(&app, "/api/workspace?phi=slow").await;
    assert_eq!(status, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert!(error_of(&body).contains("took longer than"), "{body}");
    assert!(started.elapsed() < Duration::from_millis(500));
    // The slow command still holds the only slot: the next request finds the server busy.
    let (status, _, body) = get(&app, "/api/workspace?phi=1").await;
    assert_eq!(status, StatusCode::SERVICE_UNAVAILABLE, "{body}");
    assert!(error_of(&body).contains("busy"), "{body}");
    // Once it is done, requests run again.
    tokio::time::sleep(Duration::from_millis(600)).await;
    let (status, _, body) = get(&app, "/api/workspace?phi=1").await;
    assert_eq!(status, StatusCode::OK, "{body}");
}

#[tokio::test]
async fn pictures_and_tables_come_from_the_files_the_command_writes() {
    let (runner, seen) = recording();
    let app = router(runner, Limits::default());
    let (status, content_type, body) = get(&app, "/svg/workspace?phi=3").await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert_eq!(content_type, "image/svg+xml");
    assert_eq!(body, "<svg>picture</svg>");
    let (status, content_type, body) = get(&app, "/csv/atlas?grid=2").await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert!(content_type.starts_with("text/csv"));
    assert_eq!(body, "l1,l2,area\n0.5,0.5,1\n");
    // The temporary files are gone once answered.
    for argv in seen.lock().expect("not poisoned").iter() {
        for arg in argv {
            if let Some((_, path)) = arg
                .split_once('=')
                .filter(|(k, _)| k.starts_with("--s") || k.starts_with("--c"))
            {
                assert!(!std::path::Path::new(path).exists(), "{path} left behind");
            }
        }
    }
}

#[tokio::test]
async fn an_uploaded_hand_is_passed_as_a_file_and_bounded() {
    let (runner, seen) = recording();
    let limits = Limits {
        max_body_bytes: 4096,
        ..Limits::default()
    };
    let app = router(runner, limits);
    let hand = "[[finger]]\nbase = [0, 0]\nlinks = [1, 1]\ncontact = [0, 0]\n";
    let request = Request::post("/api/workspace?phi=10")
        .body(Body::from(hand))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let answer: serde_json::Value = serde_json::from_str(&body).expect("JSON");
    assert_eq!(answer["hand"], hand);
    // The request's folder is not shown: the answer names the file as the user would.
    assert!(body.contains("\"--hand=hand.toml\""), "{body}");
    let argv = seen.lock().expect("not poisoned")[0].clone();
    let path = argv
        .iter()
        .find_map(|a| a.strip_prefix("--hand="))
        .expect("--hand passed");
    assert!(!std::path::Path::new(path).exists(), "{path} left behind");

    let nine = hand.repeat(9);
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
        .body(Body::from(hand))
        .expect("a request");
    let (status, _, body) = send(&app, request).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains("takes no hand file"), "{body}");
}

#[tokio::test]
async fn the_page_and_its_assets_are_served() {
    let (runner, _) = recording();
    let app = router(runner, Limits::default());
    for (uri, kind, needle) in [
        ("/", "text/html", "id=\"error\""),
        ("/app.js", "text/javascript", "/svg/workspace"),
        ("/style.css", "text/css", "#error"),
    ] {
        let (status, content_type, body) = get(&app, uri).await;
        assert_eq!(status, StatusCode::OK, "{uri}");
        assert!(content_type.starts_with(kind), "{uri}: {content_type}");
        assert!(body.contains(needle), "{uri}");
    }
}
