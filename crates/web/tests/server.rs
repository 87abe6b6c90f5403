//! The server over TCP, with short bounds: what a client can hold (connections, a stalled head,
//! an idle connection), how it stops, how heavy requests are kept from the light ones, and that
//! a request answered 503 stops its command. Every wait is bounded by a read timeout, so a
//! regression fails instead of hanging.

use std::io::{ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use handsynth_commands::{Answer, Cancel, Error, Request};
use handsynth_web::{CancellableExecutor, Limits, router, router_cancellable, serve_router};
use tokio::sync::oneshot;

/// How long a test waits for what should happen, at most: far above every bound set here.
const PATIENCE: Duration = Duration::from_secs(5);

/// Bounds short enough for a test.
fn short() -> Limits {
    Limits {
        header_timeout: Duration::from_millis(300),
        idle_timeout: Duration::from_millis(300),
        shutdown_grace: Duration::from_millis(200),
        ..Limits::default()
    }
}

/// A server on a free loopback port, on a runtime of its own; stopped when dropped.
struct Server {
    addr: SocketAddr,
    stop: Option<oneshot::Sender<()>>,
    done: std::sync::mpsc::Receiver<()>,
    runtime: Option<tokio::runtime::Runtime>,
}

impl Server {
    fn start(router: axum::Router, limits: Limits) -> Server {
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .build()
            .expect("a runtime");
        let listener = runtime
            .block_on(tokio::net::TcpListener::bind("127.0.0.1:0"))
            .expect("a free port");
        let addr = listener.local_addr().expect("an address");
        let (stop, stopped) = oneshot::channel::<()>();
        let (finished, done) = std::sync::mpsc::channel();
        runtime.spawn(async move {
            let stopped = async move {
                let _ = stopped.await;
            };
            serve_router(listener, router, &limits, stopped)
                .await
                .expect("served");
            let _ = finished.send(());
        });
        Server {
            addr,
            stop: Some(stop),
            done,
            runtime: Some(runtime),
        }
    }

    fn connect(&self) -> TcpStream {
        let stream = TcpStream::connect(self.addr).expect("connects");
        stream.set_read_timeout(Some(PATIENCE)).expect("a timeout");
        stream
    }

    /// Tells it to stop; how long until it has.
    fn stop(&mut self) -> Duration {
        let started = Instant::now();
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        self.done.recv_timeout(PATIENCE).expect("the server stops");
        started.elapsed()
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(runtime) = self.runtime.take() {
            runtime.shutdown_timeout(Duration::from_millis(100));
        }
    }
}

/// Sends a whole GET on `stream` (kept alive) and reads its answer: the status and the body.
fn get_on(stream: &mut TcpStream, target: &str) -> (u16, String) {
    write!(stream, "GET {target} HTTP/1.1\r\nHost: test\r\n\r\n").expect("sent");
    let mut head = Vec::new();
    let mut byte = [0u8; 1];
    while !head.ends_with(b"\r\n\r\n") {
        let n = stream.read(&mut byte).expect("an answer in time");
        assert_eq!(n, 1, "the connection closed before the answer's head");
        head.push(byte[0]);
    }
    let head = String::from_utf8(head).expect("UTF-8");
    let status = head
        .split(' ')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .expect("a status");
    let length: usize = head
        .lines()
        .find_map(|l| {
            let (name, value) = l.split_once(':')?;
            name.eq_ignore_ascii_case("content-length")
                .then(|| value.trim().parse().ok())?
        })
        .expect("a content length");
    let mut body = vec![0u8; length];
    stream.read_exact(&mut body).expect("the body");
    (status, String::from_utf8(body).expect("UTF-8"))
}

/// Waits until the server closes `stream`: how long that took (panics if it does not within
/// [`PATIENCE`]).
fn closed_after(stream: &mut TcpStream, since: Instant) -> Duration {
    let mut rest = Vec::new();
    match stream.read_to_end(&mut rest) {
        Ok(_) => {}
        Err(e) if e.kind() == ErrorKind::ConnectionReset => {}
        Err(e) => panic!("the server did not close the connection: {e}"),
    }
    since.elapsed()
}

fn error_of(body: &str) -> String {
    let v: serde_json::Value = serde_json::from_str(body).expect("JSON error");
    v["error"].as_str().expect("an error message").to_owned()
}

#[test]
fn a_client_that_stops_halfway_through_its_headers_is_closed_at_the_header_timeout() {
    let server = Server::start(router(short()), short());
    let mut stalled = server.connect();
    let started = Instant::now();
    stalled
        .write_all(b"GET /api/contacts HTTP/1.1\r\nHost: te")
        .expect("sent");
    let waited = closed_after(&mut stalled, started);
    assert!(waited >= Duration::from_millis(250), "{waited:?}");
    assert!(waited < Duration::from_secs(2), "{waited:?}");
    // Others are answered all along.
    let (status, _) = get_on(&mut server.connect(), "/api/contacts");
    assert_eq!(status, 200);
}

#[test]
fn a_kept_alive_connection_left_idle_is_closed() {
    let server = Server::start(router(short()), short());
    let mut client = server.connect();
    let (status, _) = get_on(&mut client, "/api/contacts");
    assert_eq!(status, 200);
    // A second request on the same connection is answered too: it is kept alive...
    let (status, _) = get_on(&mut client, "/api/contacts");
    assert_eq!(status, 200);
    // ... until it has been idle for the header timeout.
    let waited = closed_after(&mut client, Instant::now());
    assert!(waited < Duration::from_secs(2), "{waited:?}");
}

#[test]
fn shutdown_does_not_wait_for_stalled_clients() {
    let limits = Limits {
        header_timeout: Duration::from_secs(60),
        ..short()
    };
    let mut server = Server::start(router(limits.clone()), limits);
    let mut stalled = server.connect();
    stalled.write_all(b"GET / HTTP/1.1\r\nHo").expect("sent");
    let mut idle = server.connect();
    let (status, _) = get_on(&mut idle, "/api/contacts");
    assert_eq!(status, 200);
    let took = server.stop();
    assert!(took < Duration::from_secs(2), "{took:?}");
    let waited = closed_after(&mut stalled, Instant::now());
    assert!(waited < Duration::from_secs(1), "{waited:?}");
}

#[test]
fn connections_are_capped_and_the_next_client_waits_for_a_free_one() {
    let limits = Limits {
        max_connections: 2,
        header_timeout: Duration::from_secs(60),
        ..short()
    };
    let server = Server::start(router(limits.clone()), limits);
    let mut first = server.connect();
    first.write_all(b"GET / HTTP/1.1\r\nHo").expect("sent");
    let mut second = server.connect();
    second.write_all(b"GET / HTTP/1.1\r\nHo").expect("sent");
    // Give the server time to take both.
    std::thread::sleep(Duration::from_millis(100));
    let mut third = server.connect();
    third
        .set_read_timeout(Some(Duration::from_millis(300)))
        .expect("a timeout");
    third
        .write_all(b"GET /api/contacts HTTP/1.1\r\nHost: test\r\nConnection: close\r\n\r\n")
        .expect("queued");
    let mut byte = [0u8; 1];
    let waiting = third.read(&mut byte);
    assert!(
        waiting
            .as_ref()
            .is_err_and(|e| matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut)),
        "a third connection was served past the cap of 2: {waiting:?}"
    );
    // Once one closes, the waiting client is served.
    drop(first);
    third.set_read_timeout(Some(PATIENCE)).expect("a timeout");
    let mut answer = Vec::new();
    third
        .read_to_end(&mut answer)
        .expect("the answer, then the end");
    let answer = String::from_utf8_lossy(&answer);
    assert!(answer.starts_with("HTTP/1.1 200"), "{answer}");
    drop(second);
}

/// A stand-in whose `synthesize` works until it is told to stop (counting the commands
/// running and the ones that stopped), and answers everything else with the command layer.
fn stoppable() -> (CancellableExecutor, Arc<AtomicUsize>, Arc<AtomicBool>) {
    let running = Arc::new(AtomicUsize::new(0));
    let stopped = Arc::new(AtomicBool::new(false));
    let (r, s) = (running.clone(), stopped.clone());
    let executor: CancellableExecutor = Arc::new(
        move |request: &Request, cancel: &Cancel| -> Result<Answer, Error> {
            if let Request::Synthesize(_) = request {
                r.fetch_add(1, Ordering::SeqCst);
                let started = Instant::now();
                while !cancel.is_cancelled() && started.elapsed() < PATIENCE {
                    std::thread::sleep(Duration::from_millis(5));
                }
                r.fetch_sub(1, Ordering::SeqCst);
                s.store(cancel.is_cancelled(), Ordering::SeqCst);
                cancel.check()?;
            }
            handsynth_commands::run_cancellable(request, cancel)
        },
    );
    (executor, running, stopped)
}

#[test]
fn a_request_answered_503_stops_its_command_and_frees_its_slot() {
    let (executor, running, stopped) = stoppable();
    let limits = Limits {
        timeout: Duration::from_millis(200),
        max_concurrent: 1,
        ..short()
    };
    let server = Server::start(router_cancellable(executor, limits.clone()), limits);
    let (status, body) = get_on(&mut server.connect(), "/api/synthesize");
    assert_eq!(status, 503, "{body}");
    assert!(error_of(&body).contains("took longer than"), "{body}");
    let started = Instant::now();
    while running.load(Ordering::SeqCst) > 0 && started.elapsed() < PATIENCE {
        std::thread::sleep(Duration::from_millis(5));
    }
    assert!(started.elapsed() < Duration::from_secs(1), "still running");
    assert!(
        stopped.load(Ordering::SeqCst),
        "it ran out its time instead"
    );
    // Its slot (the only one) is free again.
    let (status, body) = get_on(&mut server.connect(), "/api/contacts");
    assert_eq!(status, 200, "{body}");
}

#[test]
fn heavy_requests_cannot_take_the_slots_of_light_ones() {
    let (executor, running, _) = stoppable();
    let limits = Limits {
        timeout: Duration::from_secs(2),
        max_concurrent: 2,
        max_heavy: 1,
        ..short()
    };
    let server = Server::start(router_cancellable(executor, limits.clone()), limits);
    // One heavy request running...
    let mut heavy = server.connect();
    heavy
        .write_all(b"GET /api/synthesize HTTP/1.1\r\nHost: test\r\n\r\n")
        .expect("sent");
    let started = Instant::now();
    while running.load(Ordering::SeqCst) == 0 && started.elapsed() < PATIENCE {
        std::thread::sleep(Duration::from_millis(5));
    }
    // ... a second is refused at once, not after the timeout...
    let asked = Instant::now();
    let (status, body) = get_on(&mut server.connect(), "/api/synthesize?fingers=3");
    assert_eq!(status, 503, "{body}");
    assert!(error_of(&body).contains("heavy requests"), "{body}");
    assert!(
        asked.elapsed() < Duration::from_secs(1),
        "{:?}",
        asked.elapsed()
    );
    // ... and a light one is answered.
    let (status, body) = get_on(&mut server.connect(), "/api/contacts");
    assert_eq!(status, 200, "{body}");
    assert_eq!(running.load(Ordering::SeqCst), 1);
}

#[test]
fn a_body_that_stops_arriving_is_answered_408() {
    let limits = Limits {
        timeout: Duration::from_millis(200),
        ..short()
    };
    let server = Server::start(router(limits.clone()), limits);
    let mut client = server.connect();
    client
        .write_all(
            b"POST /api/workspace HTTP/1.1\r\nHost: test\r\nContent-Length: 100\r\n\r\n[[finger]]",
        )
        .expect("sent");
    let started = Instant::now();
    let mut answer = Vec::new();
    let mut byte = [0u8; 1];
    while !answer.ends_with(b"\r\n\r\n") {
        let n = client.read(&mut byte).expect("an answer in time");
        assert_eq!(n, 1, "closed without an answer");
        answer.push(byte[0]);
    }
    let head = String::from_utf8_lossy(&answer);
    assert!(head.starts_with("HTTP/1.1 408"), "{head}");
    assert!(started.elapsed() < Duration::from_secs(2));
}

#[test]
fn a_synthesis_whose_answer_would_be_too_large_is_refused_before_it_runs() {
    let calls = Arc::new(AtomicUsize::new(0));
    let seen = calls.clone();
    let executor: CancellableExecutor = Arc::new(move |request: &Request, cancel: &Cancel| {
        seen.fetch_add(1, Ordering::SeqCst);
        handsynth_commands::run_cancellable(request, cancel)
    });
    // Its answer is 172 kB.
    let limits = Limits {
        max_answer_bytes: 100_000,
        ..short()
    };
    let server = Server::start(router_cancellable(executor, limits.clone()), limits);
    let (status, body) = get_on(
        &mut server.connect(),
        "/api/synthesize?fingers=1..8&mobility=0..12&min-joints=0&max-joints=12",
    );
    assert_eq!(status, 400, "{body}");
    let message = error_of(&body);
    assert!(
        message.contains("would be at least") && message.contains("narrow the query"),
        "{message}"
    );
    assert_eq!(calls.load(Ordering::SeqCst), 0, "it ran");
    let (status, body) = get_on(&mut server.connect(), "/api/synthesize?fingers=3..4");
    assert_eq!(status, 200, "{body}");
    assert_eq!(calls.load(Ordering::SeqCst), 1);
}

/// A client that asks for a large answer and never reads it is dropped once a write has made
/// no progress for `idle_timeout`: with one connection allowed, the next client is then
/// served (without the write timeout it would wait for ever).
#[test]
fn a_client_that_stops_reading_its_answer_is_dropped_at_the_write_timeout() {
    let limits = Limits {
        max_connections: 1,
        ..short()
    };
    // 64 MiB: far more than the loopback's socket buffers hold.
    let big = axum::Router::new()
        .route(
            "/big",
            axum::routing::get(|| async { vec![b'x'; 64 << 20] }),
        )
        .route("/small", axum::routing::get(|| async { "ok" }));
    let server = Server::start(big, limits);
    let mut stalled = server.connect();
    stalled
        .write_all(b"GET /big HTTP/1.1\r\nHost: test\r\n\r\n")
        .expect("sent");
    // Let the server fill the buffers and stall.
    std::thread::sleep(Duration::from_millis(200));
    let started = Instant::now();
    let mut next = server.connect();
    let (status, body) = get_on(&mut next, "/small");
    assert_eq!((status, body.as_str()), (200, "ok"));
    let waited = started.elapsed();
    assert!(
        waited < Duration::from_secs(3),
        "the next client waited {waited:?}"
    );
    drop(stalled);
}
