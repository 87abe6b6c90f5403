//! Bad input to `handsynth`: every value a user can mistype must be refused with exit code 2,
//! one line on stderr that starts with `error: ` and names the value, nothing on stdout, and
//! never a panic (ARCHITECTURE.md, the JSON and CSV contract). Also: a closed stdout pipe (`handsynth synthesize | head -1`)
//! is not an error.

use std::io::{BufRead, BufReader};
use std::process::{Output, Stdio};

use assert_cmd::cargo::CommandCargoExt;

/// One command line that must be refused as bad input, and what the refusal must say.
struct Refusal {
    /// What the row is about, for failure messages.
    name: &'static str,
    /// The arguments after `handsynth`.
    args: &'static [&'static str],
    /// Strings the one line on stderr must each contain.
    names: &'static [&'static str],
    /// The exit code.
    code: i32,
}

/// The exit code of bad input.
const BAD_INPUT: i32 = 2;

/// A row of [`REFUSED`]: `args` refused with exit code [`BAD_INPUT`] and a message containing
/// every string of `names`.
const fn refused(
    name: &'static str,
    args: &'static [&'static str],
    names: &'static [&'static str],
) -> Refusal {
    Refusal {
        name,
        args,
        names,
        code: BAD_INPUT,
    }
}

/// Command lines refused as bad input, quickly (each in well under a second in a debug build,
/// but for `listing_over_the_cap`).
const REFUSED: &[Refusal] = &[
    // synthesize: ranges
    refused(
        "mobility_not_a_number",
        &["synthesize", "--mobility", "x"],
        &["'x'", "--mobility"],
    ),
    refused(
        "mobility_empty_range",
        &["synthesize", "--mobility", "6..3"],
        &["6..3", "--mobility"],
    ),
    refused(
        "mobility_negative",
        &["synthesize", "--mobility", "-1..3"],
        &["-1..3", "negative", "--mobility"],
    ),
    refused(
        "mobility_empty",
        &["synthesize", "--mobility", ""],
        &["''", "got nothing", "--mobility"],
    ),
    refused(
        "mobility_overflows_u32",
        &["synthesize", "--mobility", "99999999999"],
        &["99999999999", "too large", "--mobility"],
    ),
    refused(
        "mobility_above_the_library_cap",
        &["synthesize", "--mobility", "4294967295"],
        &["4294967295", "--mobility", "10000"],
    ),
    refused(
        "no_fingers",
        &["synthesize", "--fingers", "0"],
        &["'0'", "--fingers"],
    ),
    refused(
        "finger_range_from_zero",
        &["synthesize", "--fingers", "0..3"],
        &["0..3", "--fingers"],
    ),
    refused(
        "too_many_fingers",
        &["synthesize", "--fingers", "3..2000"],
        &["3..2000", "--fingers", "1000"],
    ),
    refused(
        "max_joints_zero",
        &["synthesize", "--max-joints", "0"],
        &["'0'", "--max-joints", "--min-joints"],
    ),
    refused(
        "max_joints_below_min_joints",
        &["synthesize", "--min-joints", "7", "--max-joints", "3"],
        &["'3'", "--max-joints", "(7)"],
    ),
    // synthesize: contacts
    refused(
        "unknown_contact",
        &["synthesize", "--contact", "pointy"],
        &["pointy", "--contact", "point-friction"],
    ),
    refused(
        "plane_contact_in_the_plane",
        &["synthesize", "--planar", "--contact", "plane"],
        &["'plane'", "--contact", "planar"],
    ),
    refused(
        "soft_finger_in_the_plane",
        &["synthesize", "--planar", "--contact", "soft-finger"],
        &["soft-finger", "--contact", "planar"],
    ),
    refused(
        "planar_contact_dof_out_of_range",
        &["synthesize", "--planar", "--contact-dof", "0..3"],
        &["0..3", "--contact-dof", "0..2"],
    ),
    refused(
        "spatial_contact_dof_out_of_range",
        &["synthesize", "--contact-dof", "9"],
        &["'9'", "--contact-dof", "0..5"],
    ),
    refused(
        "contact_dof_and_contact_conflict",
        &["synthesize", "--contact-dof", "0", "--contact", "point"],
        &["--contact-dof", "'--contact'"],
    ),
    // Global
    refused(
        "unknown_format",
        &["--format", "yaml", "synthesize"],
        &["'yaml'", "--format", "json"],
    ),
    refused("unknown_subcommand", &["frobnicate"], &["'frobnicate'"]),
    refused(
        "unknown_option",
        &["synthesize", "--fingerz", "3"],
        &["--fingerz"],
    ),
    // mobility
    refused(
        "mobility_without_a_contact",
        &["mobility", "--joints", "3,6,6"],
        &["--contact-dof", "--contact"],
    ),
    refused(
        "mobility_without_joints",
        &["mobility", "--contact-dof", "0"],
        &["--joints"],
    ),
    refused(
        "contact_dof_list_of_the_wrong_length",
        &["mobility", "--joints", "3,6,6", "--contact-dof", "0,1"],
        &["'0,1'", "--contact-dof", "3"],
    ),
    refused(
        "empty_joint_list",
        &["mobility", "--joints", "", "--contact-dof", "0"],
        &["''", "--joints", "got nothing"],
    ),
    refused(
        "joint_list_with_a_word",
        &["mobility", "--joints", "3,x", "--contact-dof", "0"],
        &["3,x", "'x'", "--joints"],
    ),
    refused(
        "joint_list_with_a_trailing_comma",
        &["mobility", "--joints", "3,6,6,", "--contact-dof", "0"],
        &["3,6,6,", "--joints"],
    ),
    refused(
        "mobility_contact_dof_out_of_range",
        &["mobility", "--joints", "3,6,6", "--contact-dof", "6"],
        &["'6'", "--contact-dof", "0..5"],
    ),
    refused(
        "mobility_unknown_contact",
        &["mobility", "--joints", "3,6,6", "--contact", "nope"],
        &["'nope'", "--contact"],
    ),
    // Queries too large to answer: a listing over the 1,000,000 cap, small enough to be
    // refused in about a second in a debug build (it has 1,246,487 structures).
    refused(
        "listing_over_the_cap",
        &[
            "synthesize",
            "--mobility",
            "0..6",
            "--fingers",
            "11",
            "--mixed",
        ],
        &["1246487", "1000000", "count them instead"],
    ),
];

/// Refusals too slow for a debug build, run by `slow_refusals` (ignored by default).
const SLOW_REFUSED: &[Refusal] = &[
    // The listing of the brief: 4,801,547 structures. About 6 s in a debug build (under a
    // second in release); `listing_over_the_cap` checks the same error faster.
    refused(
        "listing_far_over_the_cap",
        &[
            "synthesize",
            "--mobility",
            "0..12",
            "--fingers",
            "1..12",
            "--mixed",
        ],
        &["4801547", "1000000"],
    ),
    // A count over the search's node budget. Any query that exceeds the budget visits 40
    // million nodes first, which takes about 15 s in a debug build (1.4 s in release), so
    // there is no faster query for this error.
    refused(
        "count_over_the_node_budget",
        &["synthesize", "--fingers", "1..200", "--mixed", "--count"],
        &["40000000 nodes", "narrow"],
    ),
];

/// Whether `handsynth` refused `row.args` as bad input: exit code `row.code`, empty stdout,
/// and exactly one line on stderr, `error: …`, containing every string of `row.names`;
/// never a panic. `Err` says what was wrong, naming the row.
fn check_refused(row: &Refusal, output: &Output) -> Result<(), String> {
    let Refusal { name, args, .. } = row;
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    let fail = |what: String| Err(format!("{name}: handsynth {args:?} {}", what.trim_end()));
    if std::str::from_utf8(&output.stdout).is_err() {
        return fail(format!("printed stdout that is not UTF-8:\n{stdout}"));
    }
    if std::str::from_utf8(&output.stderr).is_err() {
        return fail(format!("printed stderr that is not UTF-8:\n{stderr}"));
    }
    if stderr.contains("panicked") || stdout.contains("panicked") {
        return fail(format!("panicked:\n{stderr}"));
    }
    if output.status.code() != Some(row.code) {
        return fail(format!(
            "exited with {:?}, not code {}; stderr: {stderr}",
            output.status, row.code
        ));
    }
    if !stdout.is_empty() {
        return fail(format!("printed on stdout:\n{stdout}"));
    }
    if !(stderr.ends_with('\n') && stderr.lines().count() == 1) {
        return fail(format!(
            "wrote stderr that is not exactly one line:\n{stderr}"
        ));
    }
    if !stderr.starts_with("error: ") {
        return fail(format!(
            "wrote stderr that does not start with 'error: ': {stderr}"
        ));
    }
    for n in row.names {
        if !stderr.contains(n) {
            return fail(format!(
                "wrote a message that does not name {n:?}: {stderr}"
            ));
        }
    }
    Ok(())
}

/// Runs every row's command line (all at once: each is a process of its own), checks each
/// with [`check_refused`], and fails naming every row that was not refused as it should be.
fn assert_all_refused(rows: &[Refusal]) {
    let children: Vec<_> = rows
        .iter()
        .map(|row| {
            std::process::Command::cargo_bin("handsynth")
                .expect("the handsynth binary is built for integration tests")
                .args(row.args)
                .stdin(Stdio::null())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .expect("handsynth starts")
        })
        .collect();
    let failures: Vec<String> = rows
        .iter()
        .zip(children)
        .filter_map(|(row, child)| {
            let output = child.wait_with_output().expect("handsynth finishes");
            check_refused(row, &output).err()
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} command lines were not refused as bad input:\n{}",
        failures.len(),
        rows.len(),
        failures.join("\n")
    );
}

#[test]
fn bad_input_is_refused_with_one_line() {
    assert_all_refused(REFUSED);
}

/// Run it with `cargo test --release -p handsynth-cli -- --ignored`.
#[test]
#[ignore = "slow in a debug build (about 6 s and 15 s): every query over the node budget \
            visits 40 million nodes first; listing_over_the_cap checks the cap faster"]
fn slow_refusals() {
    assert_all_refused(SLOW_REFUSED);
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
