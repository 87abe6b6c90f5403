//! Helpers shared by the end-to-end test modules: run the built binary, or run it for JSON.

use std::collections::HashMap;
use std::process::Output;
use std::sync::{Arc, Mutex, OnceLock, PoisonError};

use assert_cmd::Command;
use serde_json::Value;

/// The report's symmetric hand, `L = 1, l1 = 0.6, l2 = 0.4, l3 = 0.3`, as flags.
pub(crate) const REPORT_HAND: [&str; 6] = [
    "--base-side",
    "1",
    "--links",
    "0.6,0.4",
    "--grasp-radius",
    "0.3",
];

/// Runs `handsynth` with `args` and returns what it did.
///
/// `paper-check` (which takes seconds: it checks 16,779 structures by screw theory) is pure and
/// writes no file, so it is run once a format and its output shared by every test that asks
/// for it (`commands::every_format_is_accepted_before_or_after_the_command` checks that where
/// `--format` stands changes nothing); every other command runs afresh.
pub(crate) fn handsynth(args: &[&str]) -> Output {
    // `paper-check` with at most a `--format`, wherever it stands: one run a format.
    let format = match args {
        ["paper-check"] => Some("text"),
        ["paper-check", "--format", f] | ["--format", f, "paper-check"] => Some(*f),
        _ => None,
    };
    let Some(format) = format else {
        return run(args);
    };
    static RUNS: OnceLock<Mutex<HashMap<String, Arc<OnceLock<Output>>>>> = OnceLock::new();
    let once = {
        let mut runs = RUNS
            .get_or_init(Mutex::default)
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        Arc::clone(runs.entry(format.to_owned()).or_default())
    };
    // (Outside the lock: other formats run meanwhile; the same one waits for this run.)
    once.get_or_init(|| run(&["paper-check", "--format", format]))
        .clone()
}

/// Runs the built binary with `args`.
fn run(args: &[&str]) -> Output {
    Command::cargo_bin("handsynth")
        .expect("the binary is built")
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs `handsynth ARGS --format json`, which must succeed, and parses its answer.
pub(crate) fn json(args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    let out = handsynth(&all);
    assert!(out.status.success(), "{args:?}: {out:?}");
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}
