//! Helpers shared by the end-to-end test files: run the built binary, or run it for JSON.

// Each test file is its own crate and uses only some of these.
#![allow(dead_code)]

use assert_cmd::Command;
use serde_json::Value;

/// Runs `handsynth` with `args` and returns what it did.
pub(crate) fn handsynth(args: &[&str]) -> std::process::Output {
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
