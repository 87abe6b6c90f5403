//! `handsynth serve`: the local web page ([`handsynth_web`]), answering every request by running
//! the same command line the user could type, so that the page and the API show exactly what
//! the commands print.

use std::sync::{Arc, Mutex, PoisonError};

use clap::Parser;
use handsynth_web::{ApiError, Limits, Runner};

use crate::BadInput;
use crate::args::{Cli, Command, ServeArgs};

/// The runner the web crate calls: parses `argv` as the command line does and runs it.
/// Bad input (a parse error, or what exits with code 2) is [`ApiError::BadInput`].
pub(crate) fn runner() -> Runner {
    Arc::new(|argv: Vec<String>| {
        let cli = Cli::try_parse_from(std::iter::once("handsynth".to_owned()).chain(argv))
            .map_err(|e| ApiError::BadInput(crate::clap_line(&e)))?;
        if matches!(cli.command, Command::Serve(_) | Command::Report(_)) {
            return Err(ApiError::BadInput(
                "this command is not offered on the web".to_owned(),
            ));
        }
        super::run(&cli).map_err(|err| {
            let line = crate::error_line(&err);
            if crate::is_bad_input(&err) {
                ApiError::BadInput(line)
            } else {
                ApiError::Internal(line)
            }
        })
    })
}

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
    // Installed before any command runs, so that `atlas` (which wants Ctrl-C for itself in a
    // run of its own) cannot take it over.
    let stop = Mutex::new(stop);
    ctrlc::set_handler(move || {
        let _ = stop.lock().unwrap_or_else(PoisonError::into_inner).send(());
    })?;
    println!("handsynth: serving on http://{addr}/ (Ctrl-C to stop)");
    handsynth_web::serve_blocking(listener, runner(), Limits::default(), stopped)?;
    Ok("handsynth: stopped\n".to_owned())
}
