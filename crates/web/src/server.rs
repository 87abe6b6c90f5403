//! The router over TCP: an accept loop of its own (hyper's HTTP/1 connection, as `axum::serve`
//! uses), because the server must bound what a client can hold, which `axum::serve` does not:
//!
//! - **connections**: at most [`Limits::max_connections`] at once; the next client waits in the
//!   listener's queue until one closes (so the server never runs out of file descriptors);
//! - **a request's head** must arrive within [`Limits::header_timeout`], counted from the
//!   connection's start or its previous answer, so a client that stops halfway through its
//!   headers, or a kept-alive connection left idle, is closed then;
//! - **an answer's bytes** must be taken by the client: a write that makes no progress for
//!   [`Limits::idle_timeout`] closes the connection;
//! - **shutdown**: the listener closes at once, idle connections close, requests in flight get
//!   [`Limits::shutdown_grace`] to finish; then every connection still open is dropped (its
//!   running command told to stop), stalled or not.
//!
//! A request's body and its work are bounded by [`Limits::timeout`] in the handler.

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use tokio::net::TcpListener;
use tokio::sync::Semaphore;
use tokio::task::JoinSet;
use tokio_io_timeout::TimeoutStream;

use crate::Limits;

/// How long the accept loop waits after a failed accept (out of file descriptors, a connection
/// reset before it was taken) before it tries again: long enough not to spin, short enough
/// that a waiting client does not notice.
const ACCEPT_RETRY: Duration = Duration::from_millis(50);

/// The most connections [`Limits::default`] allows: far above what one person's browser opens,
/// and below the usual descriptor limit of 1024.
pub(crate) const MAX_CONNECTIONS: usize = 512;

/// [`MAX_CONNECTIONS`], or half the process's file-descriptor limit if that is lower (the
/// other half is for the listener, the runtime and whatever a command opens).
pub(crate) fn default_max_connections() -> usize {
    let limit = descriptor_limit().map_or(MAX_CONNECTIONS as u64, |n| n / 2);
    usize::try_from(limit).map_or(MAX_CONNECTIONS, |n| n.clamp(1, MAX_CONNECTIONS))
}

/// The soft limit on open file descriptors, where the system tells it.
#[cfg(unix)]
fn descriptor_limit() -> Option<u64> {
    rustix::process::getrlimit(rustix::process::Resource::Nofile).current
}

#[cfg(not(unix))]
fn descriptor_limit() -> Option<u64> {
    None
}

/// Serves `router` on `listener` within `limits` (see the module's docs) until `shutdown`
/// completes, then stops within [`Limits::shutdown_grace`].
pub(crate) async fn serve_router(
    listener: TcpListener,
    router: Router,
    limits: &Limits,
    shutdown: impl Future<Output = ()>,
) -> std::io::Result<()> {
    let connections = Arc::new(Semaphore::new(limits.max_connections.max(1)));
    let graceful = GracefulShutdown::new();
    let mut http = hyper::server::conn::http1::Builder::new();
    http.timer(TokioTimer::new())
        .header_read_timeout(limits.header_timeout);
    let mut open = JoinSet::new();
    tokio::pin!(shutdown);
    loop {
        while open.try_join_next().is_some() {}
        let permit = tokio::select! {
            () = &mut shutdown => break,
            permit = connections.clone().acquire_owned() => match permit {
                Ok(permit) => permit,
                Err(_) => break,
            },
        };
        let stream = tokio::select! {
            () = &mut shutdown => break,
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => stream,
                Err(_) => {
                    drop(permit);
                    tokio::time::sleep(ACCEPT_RETRY).await;
                    continue;
                }
            },
        };
        let _ = stream.set_nodelay(true);
        let mut stream = TimeoutStream::new(stream);
        stream.set_write_timeout(Some(limits.idle_timeout));
        let connection = http.serve_connection(
            TokioIo::new(Box::pin(stream)),
            TowerToHyperService::new(router.clone()),
        );
        let connection = graceful.watch(connection);
        open.spawn(async move {
            let _ = connection.await;
            drop(permit);
        });
    }
    drop(listener);
    let _ = tokio::time::timeout(limits.shutdown_grace, graceful.shutdown()).await;
    // What is still open is stalled or still working: drop it (a dropped request tells its
    // command to stop).
    open.shutdown().await;
    Ok(())
}
