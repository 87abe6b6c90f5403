//! `handsynth serve`: the local web page ([`handsynth_web`]), answering every request through
//! the command layer, so that the page and the API show exactly what the commands print.

use std::sync::{Mutex, PoisonError};

use handsynth_web::Limits;

use crate::BadInput;
use crate::args::ServeArgs;

/// Serves the page on `--addr` until Ctrl-C.
pub(crate) fn run(args: &ServeArgs) -> anyhow::Result<String> {
    let listener = std::net::TcpListener::bind(args.addr).map_err(|e| {
        BadInput(format!(
            "invalid value '{}' for '--addr': cannot listen there: {e}",
            args.addr
        ))
    })?;
    let addr = listener.local_addr()?;
    let (stop, stopped) = std::sync::mpsc::channel();
    let stop = Mutex::new(stop);
    ctrlc::set_handler(move || {
        let _ = stop.lock().unwrap_or_else(PoisonError::into_inner).send(());
    })?;
    println!("handsynth: serving on http://{addr}/ (Ctrl-C to stop)");
    handsynth_web::serve_blocking(listener, Limits::default(), stopped)?;
    Ok("handsynth: stopped\n".to_owned())
}
