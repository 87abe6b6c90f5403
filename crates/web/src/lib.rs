//! The handsynth web page and its JSON API, mirroring the command line.
//!
//! This crate computes nothing itself: every answer comes from a [`Runner`] that the binary
//! supplies — a function that runs one command line (`["workspace", "--phi=20", …,
//! "--format", "json"]`) and returns what the command prints. So `GET /api/workspace?phi=20&…`
//! returns exactly what `handsynth workspace --phi 20 … --format json` prints, by construction.
//!
//! # Map
//! - [`router`]: the routes, for serving or for calling in-process (tests).
//! - [`serve`], [`serve_blocking`]: serve the router on a listener until told to stop.
//! - [`Runner`], [`ApiError`]: what the binary supplies, and how its failures are told apart.
//! - [`Limits`]: what bounds the work of one request (time, concurrency, sizes).
//!
//! # Routes
//! | route | answer |
//! |---|---|
//! | `GET /` , `/app.js`, `/style.css` | the page, embedded in the binary |
//! | `GET /api/<command>?<option>=<value>&…` | the command's `--format json` output |
//! | `GET /svg/<command>?…` | the SVG that the command's `--svg FILE` writes |
//! | `GET /csv/atlas?…` | the CSV that `atlas --csv FILE` writes |
//! | `POST` to any of these | the same, with a hand file (TOML) as the body, passed as `--hand` |
//!
//! Options are the command's long options without the dashes; a boolean flag takes `true` or
//! `false`. Failures are JSON `{"error": "…"}` in one line: 400 for bad input (the command
//! line's own message, naming the value), 404 for an unknown route, 413 for a body that is too
//! large, 503 when the server is busy or a request runs out of time, 500 for anything else.

mod assets;
mod commands;
mod query;

use std::future::Future;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use axum::Router;
use axum::body::{Body, Bytes};
use axum::extract::{Path as UrlPath, RawQuery, State};
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{MethodRouter, get};
use tokio::sync::Semaphore;

use crate::commands::CommandSpec;

/// Runs one command line (without the program's name) and returns what it prints.
pub type Runner = Arc<dyn Fn(Vec<String>) -> Result<String, ApiError> + Send + Sync>;

/// Why a command line failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ApiError {
    /// The input makes no sense (the command line's exit code 2): HTTP 400, with this one-line
    /// message.
    BadInput(String),
    /// Anything else (exit code 1): HTTP 500, with this one-line message.
    Internal(String),
}

/// What bounds one request's work, so that no request can tie the server up.
#[derive(Debug, Clone)]
pub struct Limits {
    /// Longest a request may wait for a slot and run, before it is answered 503. A command
    /// still running then finishes in the background, keeping its slot.
    pub timeout: Duration,
    /// Commands running at once; more requests wait for a slot (within `timeout`).
    pub max_concurrent: usize,
    /// Longest query string, bytes.
    pub max_query_bytes: usize,
    /// Longest value of one option, bytes.
    pub max_value_bytes: usize,
    /// Largest uploaded hand file, bytes.
    pub max_body_bytes: usize,
    /// Most fingers in a hand: in an uploaded hand, in `--joints`/`--contact-dof` lists, and the
    /// upper end of `--fingers`.
    pub max_fingers: u32,
    /// Largest upper end of `--mobility`.
    pub max_mobility: u32,
    /// Largest `--min-joints` and `--max-joints`.
    pub max_joints: u32,
    /// Largest `--trials` of the screw-theory checks.
    pub max_trials: u32,
    /// Largest `atlas --grid`.
    pub max_atlas_grid: u32,
    /// Largest `orientation --profile`.
    pub max_profile: u32,
    /// Largest answer, bytes: a larger one is refused (400) and the query should be narrowed.
    pub max_answer_bytes: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            timeout: Duration::from_secs(5),
            max_concurrent: std::thread::available_parallelism().map_or(2, |n| n.get() * 2),
            max_query_bytes: 2048,
            max_value_bytes: 256,
            max_body_bytes: 64 * 1024,
            max_fingers: 8,
            max_mobility: 12,
            max_joints: 12,
            max_trials: 10,
            max_atlas_grid: 40,
            max_profile: 1440,
            max_answer_bytes: 8 << 20,
        }
    }
}

/// What the routes share.
struct App {
    runner: Runner,
    limits: Limits,
    slots: Arc<Semaphore>,
}

/// The routes of the page and the API (see the crate's docs), answering with `runner`.
pub fn router(runner: Runner, limits: Limits) -> Router {
    let slots = Arc::new(Semaphore::new(limits.max_concurrent.max(1)));
    let app = Arc::new(App {
        runner,
        limits,
        slots,
    });
    Router::new()
        .route("/", get(|| async { assets::page() }))
        .route("/app.js", get(|| async { assets::script() }))
        .route("/style.css", get(|| async { assets::style() }))
        .route("/api/{command}", command_route(Want::Json))
        .route("/svg/{command}", command_route(Want::Svg))
        .route("/csv/{command}", command_route(Want::Csv))
        .fallback(|method: Method, uri: axum::http::Uri| async move {
            failure(
                StatusCode::NOT_FOUND,
                &format!(
                    "no such page: {method} {}; the API is /api/<command>",
                    uri.path()
                ),
            )
        })
        .with_state(app)
}

/// Serves `router(runner, limits)` on `listener` until `shutdown` completes, then lets the
/// requests in flight finish.
pub async fn serve(
    listener: tokio::net::TcpListener,
    runner: Runner,
    limits: Limits,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    axum::serve(listener, router(runner, limits))
        .with_graceful_shutdown(shutdown)
        .await
}

/// [`serve`] on a runtime of its own, for a caller without one: serves until a message (or a
/// hang-up) arrives on `stop`.
pub fn serve_blocking(
    listener: std::net::TcpListener,
    runner: Runner,
    limits: Limits,
    stop: std::sync::mpsc::Receiver<()>,
) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        listener.set_nonblocking(true)?;
        let listener = tokio::net::TcpListener::from_std(listener)?;
        let stopped = async move {
            let _ = tokio::task::spawn_blocking(move || stop.recv()).await;
        };
        serve(listener, runner, limits, stopped).await
    })
}

/// What a request wants back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Want {
    /// The command's JSON.
    Json,
    /// The picture its `--svg FILE` writes.
    Svg,
    /// The table its `--csv FILE` writes.
    Csv,
}

/// GET and POST of `/<kind>/{command}`, answering with what `want` names.
fn command_route(want: Want) -> MethodRouter<Arc<App>> {
    let handler =
        move |State(app): State<Arc<App>>,
              UrlPath(command): UrlPath<String>,
              RawQuery(query): RawQuery,
              method: Method,
              body: Body| async move { answer(app, want, &command, query, method, body).await };
    get(handler).post(handler)
}

/// `{"error": message}` with `status`.
fn failure(status: StatusCode, message: &str) -> Response {
    let body = serde_json::json!({ "error": message }).to_string();
    (status, [(header::CONTENT_TYPE, "application/json")], body).into_response()
}

/// A refusal before anything runs.
struct Refused(StatusCode, String);

fn bad(message: impl Into<String>) -> Refused {
    Refused(StatusCode::BAD_REQUEST, message.into())
}

async fn answer(
    app: Arc<App>,
    want: Want,
    command: &str,
    query: Option<String>,
    method: Method,
    body: Body,
) -> Response {
    let limits = &app.limits;
    let hand = if method == Method::POST {
        match axum::body::to_bytes(body, limits.max_body_bytes).await {
            Ok(bytes) => Some(bytes),
            Err(_) => {
                return failure(
                    StatusCode::PAYLOAD_TOO_LARGE,
                    &format!(
                        "the hand file is larger than {} bytes",
                        limits.max_body_bytes
                    ),
                );
            }
        }
    } else {
        None
    };
    let job = match plan(want, command, query.as_deref(), hand, limits) {
        Ok(job) => job,
        Err(Refused(status, message)) => return failure(status, &message),
    };

    let deadline = tokio::time::Instant::now() + limits.timeout;
    let seconds = limits.timeout.as_secs_f64();
    let Ok(Ok(slot)) = tokio::time::timeout_at(deadline, app.slots.clone().acquire_owned()).await
    else {
        return failure(
            StatusCode::SERVICE_UNAVAILABLE,
            &format!("the server is busy: no slot became free within {seconds} s; try again"),
        );
    };
    let runner = app.runner.clone();
    let max_answer = limits.max_answer_bytes;
    // The slot goes with the work: a command that outlives its request keeps it until done.
    let task = tokio::task::spawn_blocking(move || {
        let result = job.run(&*runner, max_answer);
        drop(slot);
        result
    });
    match tokio::time::timeout_at(deadline, task).await {
        Err(_) => failure(
            StatusCode::SERVICE_UNAVAILABLE,
            &format!(
                "the request took longer than {seconds} s and was abandoned: ask for less (a smaller grid, fewer fingers, narrower ranges)"
            ),
        ),
        Ok(Err(_)) => failure(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error: the command stopped unexpectedly",
        ),
        Ok(Ok(Err(ApiError::BadInput(message)))) => failure(StatusCode::BAD_REQUEST, &message),
        Ok(Ok(Err(ApiError::Internal(message)))) => {
            failure(StatusCode::INTERNAL_SERVER_ERROR, &message)
        }
        Ok(Ok(Ok((content_type, bytes)))) => {
            let mut response = (StatusCode::OK, bytes).into_response();
            response
                .headers_mut()
                .insert(header::CONTENT_TYPE, HeaderValue::from_static(content_type));
            response
        }
    }
}

/// One command line to run, with the folder of the files it reads and writes.
struct Job {
    argv: Vec<String>,
    /// The request's own folder, removed when the job is dropped.
    folder: Option<Folder>,
    /// The file to answer with instead of the JSON, and its content type.
    answer_file: Option<(PathBuf, &'static str)>,
}

/// Checks the request against the allow-list and the limits and builds its command line.
fn plan(
    want: Want,
    command: &str,
    query: Option<&str>,
    hand: Option<Bytes>,
    limits: &Limits,
) -> Result<Job, Refused> {
    let spec: &CommandSpec = commands::find(command).map_err(bad)?;
    let query = query.unwrap_or("");
    if query.len() > limits.max_query_bytes {
        return Err(bad(format!(
            "the query is longer than {} bytes",
            limits.max_query_bytes
        )));
    }
    match want {
        Want::Svg if !spec.draws_svg => {
            return Err(bad(format!(
                "'{command}' draws no picture: use /api/{command}"
            )));
        }
        Want::Csv if spec.required_files().iter().all(|(o, _)| *o != "csv") => {
            return Err(bad(format!(
                "'{command}' writes no CSV: use /api/{command}"
            )));
        }
        _ => {}
    }
    let pairs = query::parse(query).map_err(bad)?;
    let mut argv = spec.argv(&pairs, limits).map_err(bad)?;

    let needs_folder = hand.is_some() || want != Want::Json || !spec.required_files().is_empty();
    let folder = if needs_folder {
        Some(Folder::new().map_err(|e| {
            Refused(
                StatusCode::INTERNAL_SERVER_ERROR,
                format!("cannot make a temporary folder: {e}"),
            )
        })?)
    } else {
        None
    };
    let mut answer_file = None;
    if let Some(folder) = &folder {
        if let Some(text) = hand {
            if !spec.takes_hand {
                return Err(bad(format!(
                    "'{command}' takes no hand file: send a GET request without a body"
                )));
            }
            check_hand(&text, limits).map_err(bad)?;
            let path = folder.path.join("hand.toml");
            std::fs::write(&path, &text).map_err(|e| {
                Refused(
                    StatusCode::INTERNAL_SERVER_ERROR,
                    format!("cannot store the hand file: {e}"),
                )
            })?;
            argv.push(format!("--hand={}", path.display()));
        }
        for (option, name) in spec.required_files() {
            let path = folder.path.join(name);
            argv.push(format!("--{option}={}", path.display()));
            if want == Want::Csv && *option == "csv" {
                answer_file = Some((path, "text/csv; charset=utf-8"));
            }
        }
        if want == Want::Svg {
            let path = folder.path.join("picture.svg");
            argv.push(format!("--svg={}", path.display()));
            answer_file = Some((path, "image/svg+xml"));
        }
    }
    argv.extend(["--format".to_owned(), "json".to_owned()]);
    Ok(Job {
        argv,
        folder,
        answer_file,
    })
}

/// An uploaded hand: UTF-8 TOML with at most `max_fingers` `[[finger]]` tables. Everything else
/// about it is the command line's to check.
fn check_hand(text: &[u8], limits: &Limits) -> Result<(), String> {
    let text = std::str::from_utf8(text).map_err(|_| "the hand file is not UTF-8".to_owned())?;
    let value: toml::Table =
        toml::from_str(text).map_err(|e| format!("hand file: {}", one_line(&e.to_string())))?;
    let fingers = value
        .get("finger")
        .and_then(toml::Value::as_array)
        .map_or(0, Vec::len);
    if fingers > limits.max_fingers as usize {
        return Err(format!(
            "hand file: {fingers} fingers; the web page allows at most {} (the command line allows more)",
            limits.max_fingers
        ));
    }
    Ok(())
}

fn one_line(text: &str) -> String {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

impl Job {
    /// Runs the command line and returns the answer's content type and bytes. Paths inside the
    /// request's folder are left out of messages and answers (`hand.toml`, not
    /// `/tmp/…/hand.toml`).
    fn run(
        self,
        runner: &(dyn Fn(Vec<String>) -> Result<String, ApiError> + Send + Sync),
        max_answer: usize,
    ) -> Result<(&'static str, Vec<u8>), ApiError> {
        let hide = |message: String| match &self.folder {
            Some(folder) => message.replace(&format!("{}/", folder.path.display()), ""),
            None => message,
        };
        let json = runner(self.argv.clone()).map_err(|e| match e {
            ApiError::BadInput(m) => ApiError::BadInput(hide(m)),
            ApiError::Internal(m) => ApiError::Internal(hide(m)),
        })?;
        let (content_type, bytes) =
            match &self.answer_file {
                None => ("application/json", hide(json).into_bytes()),
                Some((path, content_type)) => std::fs::read(path)
                    .map(|bytes| (*content_type, bytes))
                    .map_err(|e| ApiError::Internal(format!("the command wrote no file: {e}")))?,
            };
        if bytes.len() > max_answer {
            return Err(ApiError::BadInput(format!(
                "the answer is {} bytes, more than the web page's {max_answer}: narrow the query (or ask for --count)",
                bytes.len()
            )));
        }
        Ok((content_type, bytes))
    }
}

/// A request's own temporary folder, removed with everything in it when dropped.
struct Folder {
    path: PathBuf,
}

impl Folder {
    fn new() -> std::io::Result<Folder> {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let path = std::env::temp_dir().join(format!("handsynth-web-{}-{n}", std::process::id()));
        std::fs::create_dir(&path)?;
        Ok(Folder { path })
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.path);
    }
}
