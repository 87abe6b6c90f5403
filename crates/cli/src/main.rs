//! `handsynth`: structural synthesis and workspace analysis of multi-fingered hands.
//!
//! This crate is glue: it parses arguments ([`args`]), turns them into requests of the command
//! layer ([`handsynth_commands`], in [`run`]), prints the answers and writes the files they
//! name ([`files`]), with progress on a terminal ([`progress`]). `report` and `serve` are its
//! own commands: the report ([`handsynth_report`]) is a folder of files, `serve` the web page
//! ([`handsynth_web`]). Nothing here is needed by a library user.

mod args;
mod atlas;
mod export;
mod files;
mod progress;
mod report_command;
mod run;
mod serve;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

use crate::args::Cli;

/// A value the user gave that makes no sense: reported in one line, exit code 2.
#[derive(Debug)]
pub(crate) struct BadInput(pub(crate) String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// `invalid value 'VALUE' for 'FLAG': WHY`, clap's wording, for values checked after parsing.
pub(crate) fn bad_value(
    flag: &str,
    value: impl std::fmt::Display,
    why: impl std::fmt::Display,
) -> anyhow::Error {
    BadInput(format!("invalid value '{value}' for '{flag}': {why}")).into()
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) => return clap_failure(&err),
    };
    let text = match run::run(&cli) {
        Ok(text) => text,
        Err(err) => {
            eprintln!("error: {}", error_line(&err));
            return ExitCode::from(if is_bad_input(&err) { 2 } else { 1 });
        }
    };
    // The whole answer is built before anything is written: an error never leaves half an
    // output behind. A closed pipe (`handsynth synthesize | head`) is not an error.
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: writing the output: {e}");
            ExitCode::from(1)
        }
    }
}

/// Whether a command's failure is the user's input (exit code 2) rather than anything else (1).
pub(crate) fn is_bad_input(err: &anyhow::Error) -> bool {
    err.downcast_ref::<BadInput>().is_some()
        || err.downcast_ref::<handsynth_synthesis::Error>().is_some()
        || err
            .downcast_ref::<handsynth_commands::Error>()
            .is_some_and(handsynth_commands::Error::is_bad_input)
}

/// A command's failure in one line, without the `error: ` prefix.
pub(crate) fn error_line(err: &anyhow::Error) -> String {
    // (Made readable first: a newline inside a quoted value is escaped, not folded.)
    one_line(&handsynth_commands::readable(&format!("{err:#}")))
}

/// Help and version go to stdout with exit code 0 (a closed pipe is not an error); a missing
/// subcommand prints the help to stderr with exit code 2; every other parse error becomes one
/// line on stderr with exit code 2.
fn clap_failure(err: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match err.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            let _ = write!(std::io::stdout(), "{}", err.render());
            ExitCode::SUCCESS
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = write!(std::io::stderr(), "{}", err.render());
            ExitCode::from(2)
        }
        _ => {
            eprintln!("error: {}", clap_line(err));
            ExitCode::from(2)
        }
    }
}

/// A parse error in one line, without the `error: ` prefix and the usage.
pub(crate) fn clap_line(err: &clap::Error) -> String {
    if let Some(line) = choice_line(err).or_else(|| value_line(err)) {
        return handsynth_commands::readable(&line);
    }
    let rendered = err.render().to_string();
    let message = rendered
        .split("\nUsage:")
        .next()
        .unwrap_or(&rendered)
        .trim_start_matches("error: ");
    let mut line = handsynth_commands::readable(&strip_value_names(&one_line(message)));
    if err.kind() == clap::error::ErrorKind::MissingRequiredArgument {
        line = strip_bare_value_names(&line);
    }
    if err.kind() == clap::error::ErrorKind::InvalidSubcommand {
        let names: Vec<String> = <Cli as clap::CommandFactory>::command()
            .get_subcommands()
            .map(|c| c.get_name().to_owned())
            .collect();
        line.push_str(&format!(": expected one of {}", names.join(", ")));
    }
    line
}

/// A value that is none of an option's choices, in the command layer's words (the web's and
/// Python's), not clap's `[possible values: …]`.
fn choice_line(err: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if err.kind() != ErrorKind::InvalidValue {
        return None;
    }
    let (
        Some(ContextValue::String(arg)),
        Some(ContextValue::String(value)),
        Some(ContextValue::Strings(valid)),
    ) = (
        err.get(ContextKind::InvalidArg),
        err.get(ContextKind::InvalidValue),
        err.get(ContextKind::ValidValue),
    )
    else {
        return None;
    };
    let flag = arg.split(" <").next().unwrap_or(arg);
    Some(format!(
        "invalid value '{value}' for '{flag}': '{value}' is not known: expected one of {}",
        valid.join(", ")
    ))
}

/// A value our parser refused, rebuilt from the error's parts (its rendering would fold a
/// newline in the value onto the line): `invalid value 'VALUE' for 'FLAG': WHY`.
fn value_line(err: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if err.kind() != ErrorKind::ValueValidation {
        return None;
    }
    let (Some(ContextValue::String(arg)), Some(ContextValue::String(value)), Some(why)) = (
        err.get(ContextKind::InvalidArg),
        err.get(ContextKind::InvalidValue),
        std::error::Error::source(err),
    ) else {
        return None;
    };
    let flag = arg.split(" <").next().unwrap_or(arg);
    Some(format!("invalid value '{value}' for '{flag}': {why}"))
}

/// `--joints <LIST> <--contact-dof <LIST>|--contact <NAME>>` → `--joints <--contact-dof|--contact>`:
/// the value names of a list of missing options, unquoted.
fn strip_bare_value_names(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(start) = rest.find(" <") {
        out.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        match after.find('>') {
            // A value name (`<LIST>`), not a group (`<--a|--b>`).
            Some(end) if !after.starts_with('-') => rest = &after[end + 1..],
            _ => {
                out.push_str(" <");
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// `'--mobility <RANGE>'` → `'--mobility'`, so that every message names a flag the same way.
fn strip_value_names(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(start) = rest.find("'--") {
        let (before, flag) = rest.split_at(start);
        out.push_str(before);
        match flag[1..].find('\'') {
            Some(end) => {
                let quoted = &flag[1..=end];
                let name = quoted.split(" <").next().unwrap_or(quoted);
                out.push('\'');
                out.push_str(name);
                out.push('\'');
                rest = &flag[end + 2..];
            }
            None => {
                out.push_str(flag);
                rest = "";
            }
        }
    }
    out.push_str(rest);
    out
}

/// Folds a message onto one line: its non-empty lines joined by spaces.
fn one_line(message: &str) -> String {
    message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("For more information"))
        .collect::<Vec<_>>()
        .join(" ")
}
