//! Bad input to `handsynth`: every value a user can mistype must be refused with exit code 2,
//! one line on stderr that starts with `error: ` and names the value, nothing on stdout, and
//! never a panic (DESIGN.md §3). Also: a closed stdout pipe (`handsynth synthesize | head -1`)
//! is not an error.

use std::io::{BufRead, BufReader};
use std::process::Stdio;

use assert_cmd::Command;
use assert_cmd::cargo::CommandCargoExt;

/// Runs `handsynth ARGS…` and checks that it refused them as bad input: exit code 2, empty
/// stdout, and exactly one line on stderr, `error: …`, containing every string of `names`.
fn assert_refused(args: &[&str], names: &[&str]) {
    let output = Command::cargo_bin("handsynth")
        .expect("the handsynth binary is built for integration tests")
        .args(args)
        .output()
        .expect("handsynth runs");
    let stdout = String::from_utf8(output.stdout).expect("stdout is UTF-8");
    let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
    assert!(
        !stderr.contains("panicked") && !stdout.contains("panicked"),
        "handsynth {args:?} panicked:\n{stderr}"
    );
    assert_eq!(
        output.status.code(),
        Some(2),
        "handsynth {args:?}: exit status {:?}, stderr: {stderr}",
        output.status
    );
    assert!(
        stdout.is_empty(),
        "handsynth {args:?} printed on stdout:\n{stdout}"
    );
    assert!(
        stderr.ends_with('\n') && stderr.lines().count() == 1,
        "handsynth {args:?}: stderr is not exactly one line:\n{stderr}"
    );
    assert!(
        stderr.starts_with("error: "),
        "handsynth {args:?}: stderr does not start with 'error: ': {stderr}"
    );
    for name in names {
        assert!(
            stderr.contains(name),
            "handsynth {args:?}: the message does not name {name:?}: {stderr}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// synthesize: ranges

#[test]
fn mobility_not_a_number() {
    assert_refused(&["synthesize", "--mobility", "x"], &["'x'", "--mobility"]);
}

#[test]
fn mobility_empty_range() {
    assert_refused(
        &["synthesize", "--mobility", "6..3"],
        &["6..3", "--mobility"],
    );
}

#[test]
fn mobility_negative() {
    assert_refused(
        &["synthesize", "--mobility", "-1..3"],
        &["-1..3", "negative", "--mobility"],
    );
}

#[test]
fn mobility_empty() {
    assert_refused(
        &["synthesize", "--mobility", ""],
        &["''", "got nothing", "--mobility"],
    );
}

#[test]
fn mobility_overflows_u32() {
    assert_refused(
        &["synthesize", "--mobility", "99999999999"],
        &["99999999999", "too large", "--mobility"],
    );
}

#[test]
fn mobility_above_the_library_cap() {
    assert_refused(
        &["synthesize", "--mobility", "4294967295"],
        &["4294967295", "--mobility", "10000"],
    );
}

#[test]
fn no_fingers() {
    assert_refused(&["synthesize", "--fingers", "0"], &["'0'", "--fingers"]);
}

#[test]
fn finger_range_from_zero() {
    assert_refused(&["synthesize", "--fingers", "0..3"], &["0..3", "--fingers"]);
}

#[test]
fn too_many_fingers() {
    assert_refused(
        &["synthesize", "--fingers", "3..2000"],
        &["3..2000", "--fingers", "1000"],
    );
}

#[test]
fn max_joints_zero() {
    assert_refused(
        &["synthesize", "--max-joints", "0"],
        &["'0'", "--max-joints", "--min-joints"],
    );
}

#[test]
fn max_joints_below_min_joints() {
    assert_refused(
        &["synthesize", "--min-joints", "7", "--max-joints", "3"],
        &["'3'", "--max-joints", "(7)"],
    );
}

// ---------------------------------------------------------------------------------------------
// synthesize: contacts

#[test]
fn unknown_contact() {
    assert_refused(
        &["synthesize", "--contact", "pointy"],
        &["pointy", "--contact", "point-friction"],
    );
}

#[test]
fn plane_contact_in_the_plane() {
    assert_refused(
        &["synthesize", "--planar", "--contact", "plane"],
        &["'plane'", "--contact", "planar"],
    );
}

#[test]
fn soft_finger_in_the_plane() {
    assert_refused(
        &["synthesize", "--planar", "--contact", "soft-finger"],
        &["soft-finger", "--contact", "planar"],
    );
}

#[test]
fn planar_contact_dof_out_of_range() {
    assert_refused(
        &["synthesize", "--planar", "--contact-dof", "0..3"],
        &["0..3", "--contact-dof", "0..2"],
    );
}

#[test]
fn spatial_contact_dof_out_of_range() {
    assert_refused(
        &["synthesize", "--contact-dof", "9"],
        &["'9'", "--contact-dof", "0..5"],
    );
}

#[test]
fn contact_dof_and_contact_conflict() {
    assert_refused(
        &["synthesize", "--contact-dof", "0", "--contact", "point"],
        &["--contact-dof", "'--contact'"],
    );
}

// ---------------------------------------------------------------------------------------------
// Global

#[test]
fn unknown_format() {
    assert_refused(
        &["--format", "yaml", "synthesize"],
        &["'yaml'", "--format", "json"],
    );
}

#[test]
fn unknown_subcommand() {
    assert_refused(&["frobnicate"], &["'frobnicate'"]);
}

#[test]
fn unknown_option() {
    assert_refused(&["synthesize", "--fingerz", "3"], &["--fingerz"]);
}

// ---------------------------------------------------------------------------------------------
// mobility

#[test]
fn mobility_without_a_contact() {
    assert_refused(
        &["mobility", "--joints", "3,6,6"],
        &["--contact-dof", "--contact"],
    );
}

#[test]
fn mobility_without_joints() {
    assert_refused(&["mobility", "--contact-dof", "0"], &["--joints"]);
}

#[test]
fn contact_dof_list_of_the_wrong_length() {
    assert_refused(
        &["mobility", "--joints", "3,6,6", "--contact-dof", "0,1"],
        &["'0,1'", "--contact-dof", "3"],
    );
}

#[test]
fn empty_joint_list() {
    assert_refused(
        &["mobility", "--joints", "", "--contact-dof", "0"],
        &["''", "--joints", "got nothing"],
    );
}

#[test]
fn joint_list_with_a_word() {
    assert_refused(
        &["mobility", "--joints", "3,x", "--contact-dof", "0"],
        &["3,x", "'x'", "--joints"],
    );
}

#[test]
fn joint_list_with_a_trailing_comma() {
    assert_refused(
        &["mobility", "--joints", "3,6,6,", "--contact-dof", "0"],
        &["3,6,6,", "--joints"],
    );
}

#[test]
fn mobility_contact_dof_out_of_range() {
    assert_refused(
        &["mobility", "--joints", "3,6,6", "--contact-dof", "6"],
        &["'6'", "--contact-dof", "0..5"],
    );
}

#[test]
fn mobility_unknown_contact() {
    assert_refused(
        &["mobility", "--joints", "3,6,6", "--contact", "nope"],
        &["'nope'", "--contact"],
    );
}

// ---------------------------------------------------------------------------------------------
// Queries too large to answer

/// A listing over the 1,000,000 cap, small enough to be refused in about a second in a debug
/// build: it has 1,246,487 structures.
#[test]
fn listing_over_the_cap() {
    assert_refused(
        &[
            "synthesize",
            "--mobility",
            "0..6",
            "--fingers",
            "11",
            "--mixed",
        ],
        &["1246487", "1000000", "count them instead"],
    );
}

/// The listing of the brief: 4,801,547 structures. It takes about 6 s in a debug build (under
/// a second in release), so it is ignored by default; `listing_over_the_cap` checks the same
/// error faster. Run it with `cargo test --release -p handsynth-cli -- --ignored`.
#[test]
#[ignore = "slow in a debug build (about 6 s); listing_over_the_cap checks the same error"]
fn listing_far_over_the_cap() {
    assert_refused(
        &[
            "synthesize",
            "--mobility",
            "0..12",
            "--fingers",
            "1..12",
            "--mixed",
        ],
        &["4801547", "1000000"],
    );
}

/// A count over the search's node budget. Any query that exceeds the budget visits 40 million
/// nodes first, which takes about 15 s in a debug build (1.4 s in release), so there is no
/// faster query for this error: ignored by default. Run it with
/// `cargo test --release -p handsynth-cli -- --ignored`.
#[test]
#[ignore = "slow in a debug build (about 15 s): every query over the node budget visits 40 \
            million nodes first"]
fn count_over_the_node_budget() {
    assert_refused(
        &["synthesize", "--fingers", "1..200", "--mixed", "--count"],
        &["40000000 nodes", "narrow"],
    );
}

// ---------------------------------------------------------------------------------------------
// A closed pipe is not an error

/// `handsynth ARGS… | head -1`: reads the first line, closes the pipe, and checks that the
/// binary exits 0 without a word on stderr.
fn assert_quiet_when_the_reader_leaves(args: &[&str]) {
    let mut child = std::process::Command::cargo_bin("handsynth")
        .expect("the handsynth binary is built for integration tests")
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("handsynth starts");
    let stdout = child.stdout.take().expect("stdout is piped");
    let mut first = String::new();
    BufReader::new(stdout)
        .read_line(&mut first)
        .expect("the first line can be read");
    // The reader (and with it the pipe's read end) is dropped here.
    assert!(!first.is_empty(), "handsynth {args:?} printed nothing");
    let output = child.wait_with_output().expect("handsynth finishes");
    let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
    assert!(
        !stderr.contains("panicked"),
        "handsynth {args:?} panicked on a closed pipe:\n{stderr}"
    );
    assert!(
        stderr.is_empty(),
        "handsynth {args:?} complained about a closed pipe: {stderr}"
    );
    assert!(
        output.status.success(),
        "handsynth {args:?} on a closed pipe: {:?}",
        output.status
    );
}

#[test]
fn closed_pipe_after_one_line() {
    // 3.8 MB of JSON: far more than a pipe buffers, so the write meets the closed pipe.
    assert_quiet_when_the_reader_leaves(&["--format", "json", "synthesize", "--mixed"]);
    assert_quiet_when_the_reader_leaves(&["synthesize"]);
}

/// Starts `handsynth ARGS…` with its stdout pipe closed at once, before it can write: every
/// write it makes meets a closed pipe.
fn run_into_a_closed_pipe(args: &[&str]) -> std::process::Output {
    let mut child = std::process::Command::cargo_bin("handsynth")
        .expect("the handsynth binary is built for integration tests")
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("handsynth starts");
    drop(child.stdout.take());
    child.wait_with_output().expect("handsynth finishes")
}

#[test]
fn closed_pipe_before_any_output() {
    let output = run_into_a_closed_pipe(&["synthesize"]);
    let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
    assert!(stderr.is_empty(), "stderr: {stderr}");
    assert!(output.status.success(), "{:?}", output.status);
}

/// Help is written with `print!`, which panics on a closed pipe: `handsynth --help | head -1`
/// prints "failed printing to stdout: Broken pipe" and a backtrace, and exits 101.
#[test]
fn closed_pipe_on_help() {
    for args in [&["--help"][..], &["synthesize", "--help"], &["--version"]] {
        let output = run_into_a_closed_pipe(args);
        let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
        assert!(
            !stderr.contains("panicked"),
            "handsynth {args:?} panicked on a closed pipe:\n{stderr}"
        );
        assert!(output.status.success(), "{args:?}: {:?}", output.status);
    }
}
