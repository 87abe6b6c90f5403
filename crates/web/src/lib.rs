//! The handsynth web page and its JSON API, over the command layer.
//!
//! A request's query string (and an uploaded hand file) becomes a typed request of
//! [`handsynth_commands`] ([`Request::from_query`]), the same request the command line builds
//! from its arguments; the answer is the same typed answer, rendered as JSON, SVG or CSV. So
//! `GET /api/workspace?phi=20&…` returns exactly what `handsynth workspace --phi 20 …
//! --format json` prints, by construction: no command line is built and no file is written.
//!
//! # Map
//! - [`router`], [`router_with`], [`router_cancellable`]: the routes, for serving or for calling
//!   in-process (tests).
//! - [`serve`], [`serve_router`], [`serve_blocking`]: serve a router on a listener until told to
//!   stop, within the connection bounds of `server.rs` (connection cap, header and idle
//!   timeouts, a bounded shutdown).
//! - [`Executor`], [`CancellableExecutor`]: what answers a request (the command layer's
//!   [`handsynth_commands::run_cancellable`]).
//! - [`Limits`]: what bounds the server (connections, time, concurrency, sizes); see its fields
//!   for the numbers.
//! - [`openapi`]: the API's OpenAPI document, generated from the command layer's options.
//!
//! # Routes
//! | route | answer |
//! |---|---|
//! | `GET /` , `/app.js`, `/style.css` | the page, embedded in the binary |
//! | `GET /api/<command>?<option>=<value>&…` | the command's `--format json` output |
//! | `GET /svg/<command>?…` | the SVG that the command's `--svg FILE` writes |
//! | `GET /csv/atlas?…` | the CSV that `atlas --csv FILE` writes |
//! | `POST` to any of these | the same, with a hand file (TOML) as the body, as `--hand`; its name in the `X-Hand-Name` header |
//! | `GET /api/openapi.json` | the OpenAPI document of the API |
//!
//! Options are the command's long options without the dashes; a boolean flag takes `true` or
//! `false`. Failures are JSON `{"error": "…"}` in one line: 400 for bad input (the command
//! line's own message, naming the value, or an answer larger than [`Limits::max_answer_bytes`]),
//! 404 for an unknown route, 405 for a method the route does not take, 408 for a body that
//! does not arrive in time, 413 for a body that is too large, 503 when the server is busy or a
//! request runs out of time (its command is then told to stop), 500 for anything else.

mod assets;
mod bounds;
pub mod openapi;
mod query;
mod server;

use std::future::Future;
use std::sync::{Arc, OnceLock};
use std::time::Duration;

use axum::Router;
use axum::body::{Body, Bytes};
use axum::extract::{Path as UrlPath, RawQuery, State};
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{MethodRouter, get};
use handsynth_commands::{Answer, Cancel, Error, Format, HandFile, Request};
use tokio::sync::Semaphore;

/// Answers one request: [`handsynth_commands::run`], or a stand-in in tests.
pub type Executor = Arc<dyn Fn(&Request) -> Result<Answer, Error> + Send + Sync>;

/// Answers one request, stopping soon after the [`Cancel`] is set:
/// [`handsynth_commands::run_cancellable`], or a stand-in in tests.
pub type CancellableExecutor =
    Arc<dyn Fn(&Request, &Cancel) -> Result<Answer, Error> + Send + Sync>;

/// What bounds the server, so that no client and no request can tie it up. The defaults are
/// what `handsynth serve` uses.
#[derive(Debug, Clone)]
pub struct Limits {
    /// Longest a request may take to send its body, wait for a slot and run, before it is
    /// answered 503 (408 for a body still arriving): 5 s. Its command is then told to stop
    /// ([`Cancel`]) and keeps its slots until it does (within a fraction of a second for the
    /// command layer's commands).
    pub timeout: Duration,
    /// Commands running at once: twice the cores. More requests wait for a slot (within
    /// `timeout`).
    pub max_concurrent: usize,
    /// Heavy commands running at once (`synthesize`, `paper-check`, `atlas`, `orientation`
    /// with a profile, the total-orientation `workspace`): the cores. A heavy request finding
    /// none free is answered 503 at once, and the heavy ones never hold more than these of the
    /// `max_concurrent` slots, so the light ones (`contacts`, `mobility`, `criteria`, `chart`,
    /// `workspace`, `orientation`) find one.
    pub max_heavy: usize,
    /// Connections open at once: 512, or half the file-descriptor limit if that is lower. The
    /// next client waits in the listener's queue until one closes.
    pub max_connections: usize,
    /// Longest the server waits for a request's head (its line and headers), counted from the
    /// connection's start or from its previous answer: 10 s. A client that stops halfway
    /// through its headers, or leaves a kept-alive connection idle, is closed then.
    pub header_timeout: Duration,
    /// Longest an answer's bytes may wait for the client to take them: 10 s; then the
    /// connection is closed.
    pub idle_timeout: Duration,
    /// At shutdown, how long requests in flight get to finish: 2 s. Then every connection
    /// still open, stalled or working, is closed and its command told to stop.
    pub shutdown_grace: Duration,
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
    /// Largest answer, bytes: 8 MiB. A larger one is refused (400) and the query should be
    /// narrowed; where the request tells a lower bound on its answer's size
    /// ([`Request::json_bytes_at_least`]: `synthesize`'s listing, whose structures are counted
    /// first), it is refused before the answer is computed.
    pub max_answer_bytes: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        let cores = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
        Limits {
            timeout: Duration::from_secs(5),
            max_concurrent: cores * 2,
            max_heavy: cores,
            max_connections: server::default_max_connections(),
            header_timeout: Duration::from_secs(10),
            idle_timeout: Duration::from_secs(10),
            shutdown_grace: Duration::from_secs(2),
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
    executor: CancellableExecutor,
    limits: Limits,
    slots: Arc<Semaphore>,
    heavy: Arc<Semaphore>,
}

/// The routes of the page and the API (see the crate's docs), answered by the command layer.
pub fn router(limits: Limits) -> Router {
    router_cancellable(Arc::new(run_keeping_paper_check), limits)
}

/// The command layer's answer, `paper-check`'s kept: it takes no options and always gives the
/// same answer, but takes about 3 s (9 s on a loaded two-core machine, beyond
/// [`Limits::timeout`]), so the first one computed is kept and every later request gets it at
/// once. [`serve`] starts computing it as it starts; a request that comes before it is done
/// waits for that one computation (never a second), which runs to its end even if the request
/// is answered 503 meanwhile: it is bounded, and every later request needs it.
fn run_keeping_paper_check(request: &Request, cancel: &Cancel) -> Result<Answer, Error> {
    static PAPER_CHECK: OnceLock<Result<Answer, Error>> = OnceLock::new();
    if !matches!(request, Request::PaperCheck) {
        return handsynth_commands::run_cancellable(request, cancel);
    }
    PAPER_CHECK
        .get_or_init(|| handsynth_commands::run(&Request::PaperCheck))
        .clone()
}

/// [`router`], answered by `executor` (which is never told to stop).
pub fn router_with(executor: Executor, limits: Limits) -> Router {
    router_cancellable(Arc::new(move |request, _| executor(request)), limits)
}

/// [`router`], answered by `executor`, which is told to stop when its request runs out of
/// time or its client goes.
pub fn router_cancellable(executor: CancellableExecutor, limits: Limits) -> Router {
    let slots = Arc::new(Semaphore::new(limits.max_concurrent.max(1)));
    let heavy = Arc::new(Semaphore::new(limits.max_heavy.max(1)));
    let app = Arc::new(App {
        executor,
        limits,
        slots,
        heavy,
    });
    Router::new()
        .route("/", page(assets::page))
        .route("/app.js", page(assets::script))
        .route("/style.css", page(assets::style))
        .route("/favicon.svg", page(assets::favicon))
        .route("/api/openapi.json", page(openapi::response))
        .route("/api/{command}", command_route(Want::Json))
        .route("/svg/{command}", command_route(Want::Svg))
        .route("/csv/{command}", command_route(Want::Csv))
        .route("/view/{command}", command_route(Want::View))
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

/// Serves `router(limits)` on `listener` until `shutdown` completes, then gives the requests
/// in flight [`Limits::shutdown_grace`] to finish and closes every connection.
pub async fn serve(
    listener: tokio::net::TcpListener,
    limits: Limits,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    // Off the runtime, while the first requests come in (see `run_keeping_paper_check`).
    std::thread::spawn(|| run_keeping_paper_check(&Request::PaperCheck, &Cancel::never()));
    serve_router(listener, router(limits.clone()), &limits, shutdown).await
}

/// [`serve`] with any router (a [`router_with`] of a stand-in, in tests), within the connection
/// bounds of `limits`: [`Limits::max_connections`], [`Limits::header_timeout`],
/// [`Limits::idle_timeout`], [`Limits::shutdown_grace`].
pub async fn serve_router(
    listener: tokio::net::TcpListener,
    router: Router,
    limits: &Limits,
    shutdown: impl Future<Output = ()>,
) -> std::io::Result<()> {
    server::serve_router(listener, router, limits, shutdown).await
}

/// [`serve`] on a runtime of its own, for a caller without one: serves until a message (or a
/// hang-up) arrives on `stop`.
pub fn serve_blocking(
    listener: std::net::TcpListener,
    limits: Limits,
    stop: std::sync::mpsc::Receiver<()>,
) -> std::io::Result<()> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    let grace = limits.shutdown_grace;
    let served = runtime.block_on(async move {
        listener.set_nonblocking(true)?;
        let listener = tokio::net::TcpListener::from_std(listener)?;
        let stopped = async move {
            let _ = tokio::task::spawn_blocking(move || stop.recv()).await;
        };
        serve(listener, limits, stopped).await
    });
    // The commands still running were told to stop; wait no longer for them than the grace.
    runtime.shutdown_timeout(grace);
    served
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
    /// The JSON and the picture together, `{"answer": …, "svg": "…"}`: what the page draws
    /// from one computation.
    View,
}

/// GET and POST of `/<kind>/{command}`, answering with what `want` names.
fn command_route(want: Want) -> MethodRouter<Arc<App>> {
    let handler = move |State(app): State<Arc<App>>,
                        UrlPath(command): UrlPath<String>,
                        RawQuery(query): RawQuery,
                        method: Method,
                        headers: axum::http::HeaderMap,
                        body: Body| async move {
        answer(app, want, &command, query, method, headers, body).await
    };
    get(handler)
        .post(handler)
        .fallback(|method: Method, uri: axum::http::Uri| async move {
            not_allowed(&method, &uri, "GET, POST")
        })
}

/// A page or asset, answered to GET alone.
fn page(answer: fn() -> Response) -> MethodRouter<Arc<App>> {
    get(move || async move { answer() }).fallback(
        |method: Method, uri: axum::http::Uri| async move { not_allowed(&method, &uri, "GET") },
    )
}

/// A method the route does not take: 405 with `{"error": …}`, as every failure, and `Allow`.
fn not_allowed(method: &Method, uri: &axum::http::Uri, allowed: &'static str) -> Response {
    let mut response = failure(
        StatusCode::METHOD_NOT_ALLOWED,
        &format!(
            "method {method} is not allowed on {}: expected {allowed}",
            uri.path()
        ),
    );
    response
        .headers_mut()
        .insert(header::ALLOW, HeaderValue::from_static(allowed));
    response
}

/// The body of every failure.
#[derive(serde::Serialize)]
struct Failure<'a> {
    /// One line: what was wrong, naming the value.
    error: &'a str,
}

/// `{"error": message}` with `status`.
fn failure(status: StatusCode, message: &str) -> Response {
    let message = handsynth_commands::readable(message);
    let body = serde_json::to_string(&Failure { error: &message })
        .unwrap_or_else(|_| "{\"error\": \"internal error\"}".to_owned());
    (status, [(header::CONTENT_TYPE, "application/json")], body).into_response()
}

/// A refusal before anything runs.
struct Refused(StatusCode, String);

fn bad(message: impl Into<String>) -> Refused {
    Refused(StatusCode::BAD_REQUEST, message.into())
}

/// The name an uploaded hand goes by: its `X-Hand-Name` header (a file name, path dropped),
/// or `hand.toml`.
fn hand_name(headers: &axum::http::HeaderMap) -> String {
    headers
        .get("x-hand-name")
        .and_then(|v| v.to_str().ok())
        .map(|v| v.rsplit(['/', '\\']).next().unwrap_or(v).trim())
        .filter(|v| !v.is_empty() && v.len() <= 128 && !v.chars().any(char::is_control))
        .unwrap_or("hand.toml")
        .to_owned()
}

async fn answer(
    app: Arc<App>,
    want: Want,
    command: &str,
    query: Option<String>,
    method: Method,
    headers: axum::http::HeaderMap,
    body: Body,
) -> Response {
    let limits = &app.limits;
    let deadline = tokio::time::Instant::now() + limits.timeout;
    let seconds = limits.timeout.as_secs_f64();
    let hand = if method == Method::POST {
        let read = axum::body::to_bytes(body, limits.max_body_bytes);
        match tokio::time::timeout_at(deadline, read).await {
            Ok(Ok(bytes)) => Some(bytes),
            Ok(Err(_)) => {
                return failure(
                    StatusCode::PAYLOAD_TOO_LARGE,
                    &format!(
                        "the hand file is larger than {} bytes",
                        limits.max_body_bytes
                    ),
                );
            }
            Err(_) => {
                return failure(
                    StatusCode::REQUEST_TIMEOUT,
                    &format!("the hand file did not arrive within {seconds} s"),
                );
            }
        }
    } else {
        None
    };
    let request = match plan(want, command, query.as_deref(), hand, &headers, limits) {
        Ok(request) => request,
        Err(Refused(status, message)) => return failure(status, &message),
    };

    let heavy = if bounds::heavy(&request) {
        let Ok(permit) = app.heavy.clone().try_acquire_owned() else {
            return failure(
                StatusCode::SERVICE_UNAVAILABLE,
                &format!(
                    "the server is busy: {} heavy requests (synthesize, paper-check, atlas, orientation with a profile, a total-orientation workspace, singularity loci) are running; try again in a moment",
                    limits.max_heavy.max(1)
                ),
            );
        };
        Some(permit)
    } else {
        None
    };
    let Ok(Ok(slot)) = tokio::time::timeout_at(deadline, app.slots.clone().acquire_owned()).await
    else {
        return failure(
            StatusCode::SERVICE_UNAVAILABLE,
            &format!("the server is busy: no slot became free within {seconds} s; try again"),
        );
    };
    let executor = app.executor.clone();
    let max_answer = limits.max_answer_bytes;
    let cancel = Cancel::new();
    // However this request ends (answered, out of time, its client gone), its command stops.
    let _stop = StopOnDrop(cancel.clone());
    // The slots go with the work: a command that outlives its request keeps them until it stops.
    let task = tokio::task::spawn_blocking(move || {
        let result = respond(&*executor, &request, want, max_answer, &cancel);
        drop(slot);
        drop(heavy);
        result
    });
    match tokio::time::timeout_at(deadline, task).await {
        Err(_) => failure(
            StatusCode::SERVICE_UNAVAILABLE,
            &format!(
                "the request took longer than {seconds} s and was stopped: ask for less (a smaller grid, fewer fingers, narrower ranges)"
            ),
        ),
        Ok(Err(_)) => failure(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal error: the command stopped unexpectedly",
        ),
        Ok(Ok(Err(Error::BadInput(message)))) => failure(StatusCode::BAD_REQUEST, &message),
        Ok(Ok(Err(Error::Internal(message)))) => {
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

/// Sets its [`Cancel`] when dropped.
struct StopOnDrop(Cancel);

impl Drop for StopOnDrop {
    fn drop(&mut self) {
        self.0.cancel();
    }
}

/// Checks the request against the command's options and the limits, and builds it.
fn plan(
    want: Want,
    command: &str,
    query: Option<&str>,
    hand: Option<Bytes>,
    headers: &axum::http::HeaderMap,
    limits: &Limits,
) -> Result<Request, Refused> {
    let spec = handsynth_commands::command(command).map_err(|_| bad(unknown_command(command)))?;
    let query = query.unwrap_or("");
    if query.len() > limits.max_query_bytes {
        return Err(bad(format!(
            "the query is longer than {} bytes",
            limits.max_query_bytes
        )));
    }
    match want {
        Want::Svg | Want::View if !spec.draws => {
            return Err(bad(format!(
                "'{command}' draws no picture: use /api/{command}"
            )));
        }
        Want::Csv if !spec.tabulates => {
            return Err(bad(format!(
                "'{command}' writes no CSV: use /api/{command}"
            )));
        }
        _ => {}
    }
    let pairs = query::parse(query).map_err(bad)?;
    for (name, value) in &pairs {
        if name == "hand" && spec.takes_hand {
            return Err(bad(format!(
                "unknown option 'hand' for '{command}' (upload a hand file with POST, its TOML as the request body)"
            )));
        }
        if value.len() > limits.max_value_bytes {
            return Err(bad(format!(
                "invalid value for '--{name}': longer than {} bytes",
                limits.max_value_bytes
            )));
        }
    }
    let hand = match hand {
        None => None,
        Some(_) if !spec.takes_hand => {
            return Err(bad(format!(
                "'{command}' takes no hand file: send a GET request without a body"
            )));
        }
        Some(bytes) => Some(check_hand(&bytes, hand_name(headers), limits).map_err(bad)?),
    };
    let request =
        Request::from_query(command, &pairs, hand).map_err(|e| bad(e.message().to_owned()))?;
    bounds::check(&request, limits).map_err(bad)?;
    Ok(request)
}

/// `unknown command 'x': expected one of …`, naming what the web offers.
fn unknown_command(name: &str) -> String {
    let names: Vec<&str> = handsynth_commands::COMMANDS
        .iter()
        .map(|c| c.name)
        .collect();
    format!(
        "unknown command '{name}': expected one of {}",
        names.join(", ")
    )
}

/// An uploaded hand: UTF-8 TOML with at most `max_fingers` `[[finger]]` tables. Everything else
/// about it is the command layer's to check.
fn check_hand(text: &[u8], name: String, limits: &Limits) -> Result<HandFile, String> {
    let text = std::str::from_utf8(text).map_err(|_| "the hand file is not UTF-8".to_owned())?;
    let value: toml::Table = toml::from_str(text).map_err(|e| {
        // The command line's words (line, column, what is wrong), not TOML's report with its
        // excerpt of the file (fuzzing's F5: a 6 KB error for a 3 KB line).
        let file = HandFile {
            name: name.clone(),
            text: text.to_owned(),
        };
        let options = handsynth_commands::HandOptions {
            file: Some(file),
            ..Default::default()
        };
        match handsynth_commands::choose(&options) {
            Err(Error::BadInput(message)) => message,
            _ => format!("hand file '{name}': {}", e.message()),
        }
    })?;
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
    Ok(HandFile {
        name,
        text: text.to_owned(),
    })
}

/// The `{"answer": …, "svg": "…"}` of [`Want::View`].
#[derive(serde::Serialize)]
struct View<'a> {
    answer: &'a Answer,
    svg: String,
}

/// `the answer is/would be … bytes, more than …`: refused.
fn too_large(what: &str, bytes: u64, max_answer: usize) -> Error {
    Error::BadInput(format!(
        "the answer {what} {bytes} bytes, more than the web page's {max_answer}: narrow the query (or ask for --count)"
    ))
}

/// Runs the request and renders what `want` asks for: its content type and bytes. An answer
/// whose JSON is known to exceed `max_answer` is refused before it is computed.
fn respond(
    executor: &(dyn Fn(&Request, &Cancel) -> Result<Answer, Error> + Send + Sync),
    request: &Request,
    want: Want,
    max_answer: usize,
    cancel: &Cancel,
) -> Result<(&'static str, Vec<u8>), Error> {
    if want == Want::Json {
        let at_least = request.json_bytes_at_least()?;
        if at_least > max_answer as u64 {
            return Err(too_large("would be at least", at_least, max_answer));
        }
    }
    cancel.check()?;
    let answer = executor(request, cancel)?;
    cancel.check()?;
    let no_picture = || Error::Internal("the command drew no picture".to_owned());
    let (content_type, text) = match want {
        Want::Json => ("application/json", answer.render(Format::Json)?),
        Want::Svg => ("image/svg+xml", answer.svg().ok_or_else(no_picture)?),
        Want::Csv => (
            "text/csv; charset=utf-8",
            answer
                .table_csv()
                .ok_or_else(|| Error::Internal("the command has no table".to_owned()))?,
        ),
        Want::View => {
            let svg = answer.svg().ok_or_else(no_picture)?;
            let view = View {
                answer: &answer,
                svg,
            };
            (
                "application/json",
                serde_json::to_string(&view).map_err(|e| Error::Internal(e.to_string()))?,
            )
        }
    };
    if text.len() > max_answer {
        return Err(too_large("is", text.len() as u64, max_answer));
    }
    Ok((content_type, text.into_bytes()))
}
