//! Snapshots of what `handsynth` prints, so that any change to the tables a user reads is seen
//! in review: the text of every command (Table 1, the recomputed Table 4, its counts, the
//! planar structures, the closed-form explanation, the paper check, one mobility verdict) and
//! the Markdown and LaTeX of one synthesis. Snapshots live in `tests/cli/snapshots/`; after an
//! intended change, review them with `cargo insta review` (or regenerate with
//! `INSTA_UPDATE=always`).

/// Runs `handsynth ARGS…`, checks that it succeeded without a word on stderr, returns stdout.
fn stdout_of(args: &[&str]) -> String {
    let output = crate::common::handsynth(args);
    let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
    assert!(
        output.status.success(),
        "handsynth {args:?} failed with {:?}: {stderr}",
        output.status
    );
    assert!(
        stderr.is_empty(),
        "handsynth {args:?} wrote to stderr: {stderr}"
    );
    String::from_utf8(output.stdout).expect("stdout is UTF-8")
}

#[test]
fn contacts_text() {
    insta::assert_snapshot!("contacts_text", stdout_of(&["contacts"]));
}

#[test]
fn synthesize_table_4_text() {
    let text = stdout_of(&["synthesize"]);
    assert!(text.contains("120 structures in 76 cells."), "{text}");
    insta::assert_snapshot!("synthesize_table_4_text", text);
}

#[test]
fn synthesize_count_text() {
    insta::assert_snapshot!(
        "synthesize_count_text",
        stdout_of(&["synthesize", "--count"])
    );
}

#[test]
fn synthesize_planar_text() {
    insta::assert_snapshot!(
        "synthesize_planar_text",
        stdout_of(&["synthesize", "--planar"])
    );
}

#[test]
fn synthesize_explain_text() {
    insta::assert_snapshot!(
        "synthesize_explain_text",
        stdout_of(&[
            "synthesize",
            "--explain",
            "--mobility",
            "3",
            "--fingers",
            "3"
        ])
    );
}

#[test]
fn paper_check_text() {
    insta::assert_snapshot!("paper_check_text", stdout_of(&["paper-check"]));
}

#[test]
fn mobility_not_admissible_text() {
    insta::assert_snapshot!(
        "mobility_not_admissible_text",
        stdout_of(&[
            "mobility",
            "--joints",
            "1,1,6",
            "--contact",
            "point-friction"
        ])
    );
}

#[test]
fn synthesize_f3_n3_md() {
    insta::assert_snapshot!(
        "synthesize_f3_n3_md",
        stdout_of(&[
            "--format",
            "md",
            "synthesize",
            "--mobility",
            "3",
            "--fingers",
            "3"
        ])
    );
}

#[test]
fn synthesize_f3_n3_tex() {
    insta::assert_snapshot!(
        "synthesize_f3_n3_tex",
        stdout_of(&[
            "--format",
            "tex",
            "synthesize",
            "--mobility",
            "3",
            "--fingers",
            "3"
        ])
    );
}
