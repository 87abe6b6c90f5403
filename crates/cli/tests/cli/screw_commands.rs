//! End-to-end runs of the screw-theory check: `mobility --generic`, `synthesize --verify`, the
//! generic section of `paper-check`, and the bad input they refuse.

use crate::common;

use common::{handsynth, json};
use serde_json::Value;

fn text(args: &[&str]) -> String {
    let out = handsynth(args);
    assert!(out.status.success(), "{args:?}: {out:?}");
    assert!(out.stderr.is_empty(), "{args:?} wrote to stderr: {out:?}");
    String::from_utf8(out.stdout).expect("utf-8")
}

fn numbers(g: &Value) -> (i64, i64, i64, bool) {
    let n = |k: &str| g[k].as_i64().unwrap_or_else(|| panic!("no {k} in {g}"));
    let agrees = g["agrees"]
        .as_bool()
        .unwrap_or_else(|| panic!("no agrees in {g}"));
    (n("total"), n("object"), n("internal"), agrees)
}

/// `handsynth ARGS` exits 2 with one line on stderr naming every string of `names`.
fn assert_refused(args: &[&str], names: &[&str]) {
    let out = handsynth(args);
    let stderr = String::from_utf8(out.stderr).expect("utf-8");
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    for name in names {
        assert!(
            stderr.contains(name),
            "{args:?}: {stderr} does not name {name}"
        );
    }
}

#[test]
fn mobility_generic_shows_where_the_116_hand_parts_ways_with_grubler() {
    let t = text(&[
        "mobility",
        "--joints",
        "1,1,6",
        "--contact-dof",
        "3",
        "--generic",
    ]);
    assert!(
        t.contains("Grübler F = 5; generic total 5, object 2, internal 3: they DISAGREE"),
        "{t}"
    );
    assert!(t.contains("finger 3 moves on its own with the object held: internal mobility 3"));
    assert!(t.contains("the object can move only 2 ways, not F = 5"));
    assert!(t.contains("Rank threshold: σ < 1e-9 · σ_max"));
    // One row a trial: 3 by default.
    assert_eq!(
        t.lines()
            .filter(|l| l.starts_with(['1', '2', '3']) && l.contains("  5  "))
            .count(),
        3,
        "{t}"
    );
    assert!(t.lines().all(|l| l.chars().count() <= 80), "{t}");

    let a = json(&[
        "mobility",
        "--joints",
        "1,1,6",
        "--contact-dof",
        "3",
        "--generic",
        "--trials",
        "5",
    ]);
    assert_eq!(a["mobility"], 5);
    let g = &a["generic"];
    assert_eq!(numbers(g), (5, 2, 3, false));
    assert_eq!(g["grubler"], 5);
    assert_eq!(g["trials"].as_array().map(Vec::len), Some(5));
    assert_eq!(g["redraws"], 0);
    assert!(g["reasons"].as_array().is_some_and(|r| !r.is_empty()));
}

#[test]
fn mobility_generic_agrees_for_an_admissible_hand_and_honours_the_contact() {
    let a = json(&[
        "mobility",
        "--joints",
        "3,6,6",
        "--contact-dof",
        "0",
        "--generic",
    ]);
    assert_eq!(numbers(&a["generic"]), (3, 3, 0, true));
    assert_eq!(a["generic"]["reasons"], serde_json::json!([]));
    // f = 3 by a frictionless plane: the same numbers, the model says which contact it used.
    let a = json(&[
        "mobility",
        "--joints",
        "2,3,3",
        "--contact",
        "plane",
        "--generic",
    ]);
    assert_eq!(
        a["generic"]["contacts"],
        serde_json::json!(["plane", "plane", "plane"])
    );
    assert_eq!(numbers(&a["generic"]), (5, 5, 0, true));
    let a = json(&[
        "mobility",
        "--planar",
        "--joints",
        "2,2,2",
        "--contact-dof",
        "1",
        "--generic",
    ]);
    assert_eq!(numbers(&a["generic"]), (3, 3, 0, true));
    // Without --generic the answer has no "generic" key.
    let a = json(&["mobility", "--joints", "3,6,6", "--contact-dof", "0"]);
    assert!(a.get("generic").is_none());
}

#[test]
fn the_seed_changes_the_draws_not_the_numbers() {
    let args = [
        "mobility",
        "--joints",
        "1,1,6",
        "--contact-dof",
        "3",
        "--generic",
    ];
    let a = json(&[&args[..], &["--seed", "1"]].concat());
    let b = json(&[&args[..], &["--seed", "99"]].concat());
    assert_eq!(numbers(&a["generic"]), numbers(&b["generic"]));
    assert_ne!(a["generic"]["trials"], b["generic"]["trials"]);
    // The same seed gives the same answer, singular values and all.
    assert_eq!(a, json(&[&args[..], &["--seed", "1"]].concat()));
}

#[test]
fn synthesize_verify_checks_every_structure_of_table_4() {
    let a = json(&["synthesize", "--verify"]);
    let rows = a["structures"].as_array().expect("structures");
    assert_eq!(rows.len(), 120);
    for r in rows {
        let g = &r["generic"];
        let f = r["mobility"].as_i64().expect("mobility");
        assert_eq!(numbers(g), (f, f, 0, true), "{r}");
    }
    let t = text(&["synthesize", "--verify"]);
    assert!(t.contains("all 120 agree"), "{t}");
    assert!(t.contains("3  3  0  (3,6,6)"), "{t}");
    assert!(t.lines().all(|l| l.chars().count() <= 80), "{t}");
    let csv = text(&["synthesize", "--verify", "--planar", "--format", "csv"]);
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some(
            "mobility,fingers,contact_dof,joints,generic_total,generic_object,generic_internal,generic_agrees"
        )
    );
    assert_eq!(lines.count(), 11);
    assert!(!csv.contains("false"), "{csv}");
}

#[test]
fn synthesize_verify_mixed_planar_all_agree() {
    let a = json(&[
        "synthesize",
        "--verify",
        "--planar",
        "--mixed",
        "--trials",
        "2",
        "--seed",
        "7",
    ]);
    let rows = a["structures"].as_array().expect("structures");
    assert_eq!(rows.len(), 73);
    assert!(rows.iter().all(|r| r["generic"]["agrees"] == true));
    assert!(rows.iter().all(|r| r["generic"]["seed"] == 7));
}

#[test]
fn paper_check_states_the_generic_result_over_the_reports_ranges() {
    let a = json(&["paper-check"]);
    let g = &a["generic"];
    assert_eq!(g["all_agree"], true);
    let ranges = g["ranges"].as_array().expect("ranges");
    let sizes: Vec<(String, bool, i64, i64)> = ranges
        .iter()
        .map(|r| {
            (
                r["space"].as_str().unwrap_or_default().to_owned(),
                r["mixed"].as_bool().unwrap_or_default(),
                r["structures"].as_i64().unwrap_or_default(),
                r["agree"].as_i64().unwrap_or_default(),
            )
        })
        .collect();
    assert_eq!(
        sizes,
        [
            ("spatial".to_owned(), false, 120, 120),
            ("spatial".to_owned(), true, 16575, 16575),
            ("planar".to_owned(), false, 11, 11),
            ("planar".to_owned(), true, 73, 73),
        ]
    );
    assert_eq!(numbers(&g["contrast"]), (5, 2, 3, false));
    let t = text(&["paper-check"]);
    assert!(t.contains("The report's ranges on generic geometry"), "{t}");
    assert!(t.contains("All 16779 admissible structures agree"), "{t}");
}

#[test]
fn bad_generic_input_is_refused_in_one_line() {
    let m = ["mobility", "--joints", "3,6,6", "--contact-dof", "0"];
    assert_refused(
        &[&m[..], &["--generic", "--trials", "0"]].concat(),
        &["--trials", "0", "1 to 1000"],
    );
    assert_refused(
        &[&m[..], &["--generic", "--trials", "1001"]].concat(),
        &["--trials", "1001"],
    );
    assert_refused(
        &[&m[..], &["--generic", "--trials", "x"]].concat(),
        &["--trials", "'x'"],
    );
    assert_refused(
        &[&m[..], &["--generic", "--seed", "-1"]].concat(),
        &["--seed", "-1"],
    );
    assert_refused(
        &[&m[..], &["--trials", "3"]].concat(),
        &["'3'", "--trials", "add --generic"],
    );
    assert_refused(
        &[&m[..], &["--seed", "3"]].concat(),
        &["'3'", "--seed", "add --generic"],
    );
    assert_refused(
        &["synthesize", "--trials", "3"],
        &["'3'", "--trials", "add --verify"],
    );
    assert_refused(
        &["synthesize", "--count", "--seed", "2"],
        &["'2'", "--seed", "add --verify"],
    );
    assert_refused(
        &["synthesize", "--verify", "--count"],
        &["--verify", "--count"],
    );
    assert_refused(
        &["synthesize", "--verify", "--trials", "0"],
        &["--trials", "0"],
    );
    // Too much work: refused before any is done, naming the bound.
    assert_refused(
        &["synthesize", "--verify", "--mixed", "--trials", "7"],
        &["--verify", "16575 structures", "100000"],
    );
    assert_refused(
        &[
            "synthesize",
            "--verify",
            "--mixed",
            "--fingers",
            "1..8",
            "--trials",
            "1",
        ],
        &["--verify", "72015 structures", "20000"],
    );
    // A system too large for the check names --joints.
    assert_refused(
        &[
            "mobility",
            "--joints",
            "1000",
            "--contact-dof",
            "0",
            "--generic",
        ],
        &["--joints", "600"],
    );
}
