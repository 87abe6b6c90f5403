//! End-to-end tests of every `handsynth` command in every output format: the built binary is
//! run with `assert_cmd`, its exit status and stderr are checked, each format is checked to be
//! well formed (JSON parses, CSV is rectangular with a header row, Markdown and LaTeX hold
//! tables), and the answers are checked against the numbers and field names of ARCHITECTURE.md (the JSON contract).

use assert_cmd::Command;
use serde_json::{Value, json};

/// The formats every command takes (ARCHITECTURE.md (the JSON contract)).
const FORMATS: [&str; 5] = ["text", "json", "csv", "md", "tex"];

/// Widest line the text layouts may print.
const TEXT_WIDTH: usize = 80;

/// Runs `handsynth --format FORMAT ARGS…`, checks that it succeeded quietly and returns stdout.
fn run(format: &str, args: &[&str]) -> String {
    let mut all = vec!["--format", format];
    all.extend(args);
    let output = crate::common::handsynth(&all);
    let stdout = String::from_utf8(output.stdout).expect("stdout is UTF-8");
    let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
    assert!(
        output.status.success(),
        "handsynth --format {format} {args:?} failed with {:?}\nstderr: {stderr}",
        output.status
    );
    assert!(
        stderr.is_empty(),
        "handsynth --format {format} {args:?} wrote to stderr: {stderr}"
    );
    assert!(
        !stdout.is_empty(),
        "handsynth --format {format} {args:?} printed nothing"
    );
    assert!(
        stdout.ends_with('\n'),
        "handsynth --format {format} {args:?}: output does not end with a newline"
    );
    stdout
}

/// Runs the command with `--format json` and parses what it prints.
fn run_json(args: &[&str]) -> Value {
    let stdout = run("json", args);
    serde_json::from_str(&stdout)
        .unwrap_or_else(|e| panic!("handsynth --format json {args:?}: not JSON ({e}):\n{stdout}"))
}

/// Splits one CSV record into its fields (RFC 4180 quoting, no embedded newlines).
fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', true) => quoted = false,
            ('"', false) if field.is_empty() => quoted = true,
            (',', false) => fields.push(std::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    assert!(!quoted, "unterminated quote in CSV line {line:?}");
    fields.push(field);
    fields
}

/// Parses CSV output: a header row and records with as many fields as the header.
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let header = csv_fields(lines.next().expect("CSV output has a header row"));
    let records: Vec<Vec<String>> = lines.map(csv_fields).collect();
    for (i, r) in records.iter().enumerate() {
        assert_eq!(
            r.len(),
            header.len(),
            "CSV record {} has {} fields, the header {}: {r:?}",
            i + 1,
            r.len(),
            header.len()
        );
    }
    (header, records)
}

/// Checks that `stdout` is well-formed output of `format`.
fn check_well_formed(format: &str, args: &[&str], stdout: &str) {
    match format {
        "json" => {
            serde_json::from_str::<Value>(stdout)
                .unwrap_or_else(|e| panic!("handsynth --format json {args:?}: not JSON ({e})"));
        }
        "csv" => {
            let (header, _) = parse_csv(stdout);
            assert!(
                header.iter().all(|h| !h.is_empty()),
                "handsynth --format csv {args:?}: empty header field in {header:?}"
            );
        }
        "md" => {
            assert!(
                stdout.lines().any(|l| l.starts_with("|---")),
                "handsynth --format md {args:?}: no Markdown table:\n{stdout}"
            );
            for l in stdout.lines().filter(|l| l.starts_with('|')) {
                assert!(l.ends_with('|'), "unclosed Markdown table row {l:?}");
            }
        }
        "tex" => {
            let begins = stdout.matches("\\begin{tabular}").count();
            let ends = stdout.matches("\\end{tabular}").count();
            assert!(
                begins > 0 && begins == ends,
                "handsynth --format tex {args:?}: {begins} \\begin{{tabular}}, {ends} \\end:\n{stdout}"
            );
        }
        "text" => {
            assert!(
                !stdout.contains('\t'),
                "handsynth {args:?}: text output holds a tab"
            );
        }
        other => unreachable!("no such format {other}"),
    }
}

/// One test per format for a command line: it succeeds and prints well-formed output.
macro_rules! every_format {
    ($($name:ident: [$($arg:expr),*];)*) => {
        $(
            mod $name {
                use super::*;
                const ARGS: &[&str] = &[$($arg),*];

                #[test]
                fn text() {
                    check_well_formed("text", ARGS, &run("text", ARGS));
                }
                #[test]
                fn json() {
                    check_well_formed("json", ARGS, &run("json", ARGS));
                }
                #[test]
                fn csv() {
                    check_well_formed("csv", ARGS, &run("csv", ARGS));
                }
                #[test]
                fn md() {
                    check_well_formed("md", ARGS, &run("md", ARGS));
                }
                #[test]
                fn tex() {
                    check_well_formed("tex", ARGS, &run("tex", ARGS));
                }
            }
        )*
    };
}

every_format! {
    contacts: ["contacts"];
    mobility_admissible: ["mobility", "--joints", "3,6,6", "--contact-dof", "0"];
    mobility_not_admissible: ["mobility", "--joints", "1,1,6", "--contact", "point-friction"];
    mobility_per_finger: ["mobility", "--joints", "3,5,3", "--contact-dof", "0,1,3"];
    mobility_planar: ["mobility", "--planar", "--joints", "2,2,2", "--contact", "point-friction"];
    synthesize_default: ["synthesize"];
    synthesize_count: ["synthesize", "--count"];
    synthesize_mixed: ["synthesize", "--mixed"];
    synthesize_planar: ["synthesize", "--planar"];
    synthesize_contact: ["synthesize", "--contact", "point-friction"];
    synthesize_explain: ["synthesize", "--explain"];
    mobility_generic: ["mobility", "--joints", "1,1,6", "--contact-dof", "3", "--generic"];
    synthesize_verify: ["synthesize", "--verify", "--mobility", "3", "--fingers", "3"];
    paper_check: ["paper-check"];
}

/// The field `name` of a JSON object, or a panic naming it.
fn field<'a>(value: &'a Value, name: &str) -> &'a Value {
    value
        .get(name)
        .unwrap_or_else(|| panic!("no field {name:?} in {value}"))
}

/// The array field `name` of a JSON object, or a panic naming it.
fn array<'a>(value: &'a Value, name: &str) -> &'a [Value] {
    field(value, name)
        .as_array()
        .unwrap_or_else(|| panic!("field {name:?} is not an array in {value}"))
}

// ---------------------------------------------------------------------------------------------
// contacts

#[test]
fn contacts_json_lists_table_1() {
    let answer = run_json(&["contacts"]);
    let contacts = array(&answer, "contacts");
    assert_eq!(contacts.len(), 7, "Table 1 has seven contacts");
    let point_friction = contacts
        .iter()
        .find(|c| c["name"] == "point-friction")
        .expect("point-friction is a contact");
    assert_eq!(point_friction["spatial_dof"], 3);
    assert_eq!(point_friction["planar_dof"], 1);
    assert_eq!(point_friction["friction"], true);
    let plane = contacts
        .iter()
        .find(|c| c["name"] == "plane")
        .expect("plane is a contact");
    assert_eq!(plane["spatial_dof"], 3);
    assert_eq!(plane["planar_dof"], Value::Null);
}

#[test]
fn contacts_csv_has_a_row_per_contact() {
    let (header, records) = parse_csv(&run("csv", &["contacts"]));
    assert_eq!(header[0], "contact");
    assert_eq!(records.len(), 7);
}

// ---------------------------------------------------------------------------------------------
// mobility

#[test]
fn mobility_of_an_admissible_hand() {
    let answer = run_json(&["mobility", "--joints", "3,6,6", "--contact-dof", "0"]);
    assert_eq!(answer["mobility"], 3);
    assert_eq!(answer["admissible"], true);
    assert_eq!(answer["violations"], json!([]));
    assert_eq!(answer["joints"], json!([3, 6, 6]));
    assert_eq!(answer["contact_dof"], json!([0, 0, 0]));
    assert_eq!(answer["space"], "spatial");
    let text = run(
        "text",
        &["mobility", "--joints", "3,6,6", "--contact-dof", "0"],
    );
    assert!(text.contains("Verdict: admissible"), "{text}");
}

#[test]
fn mobility_of_a_hand_that_fails_the_subchain_conditions() {
    let answer = run_json(&[
        "mobility",
        "--joints",
        "1,1,6",
        "--contact",
        "point-friction",
    ]);
    assert_eq!(answer["mobility"], 5);
    assert_eq!(answer["admissible"], false);
    assert_eq!(answer["contact_dof"], json!([3, 3, 3]));
    let violations: Vec<(Value, Value)> = array(&answer, "violations")
        .iter()
        .map(|v| (field(v, "fingers").clone(), field(v, "equation").clone()))
        .collect();
    assert_eq!(
        violations,
        vec![
            (json!([1]), json!("9")),
            (json!([2]), json!("9")),
            (json!([1, 2]), json!("6a")),
        ]
    );
    for v in array(&answer, "violations") {
        assert_eq!(v["holds"], false, "a violation holds: {v}");
    }
    let text = run(
        "text",
        &[
            "mobility",
            "--joints",
            "1,1,6",
            "--contact",
            "point-friction",
        ],
    );
    assert!(text.contains("NOT admissible"), "{text}");
}

#[test]
fn mobility_with_a_contact_dof_per_finger() {
    // (3,5,3) with f = (0,1,3): F = 6 + 11 − (6 + 5 + 3) = 3, admissible (it is listed by
    // `synthesize --mixed`).
    let answer = run_json(&["mobility", "--joints", "3,5,3", "--contact-dof", "0,1,3"]);
    assert_eq!(answer["mobility"], 3);
    assert_eq!(answer["admissible"], true);
    assert_eq!(answer["contact_dof"], json!([0, 1, 3]));
    // (3,6,6) with f = (0,1,3): F = 6 + 15 − 14 = 7, outside Eq. 3.
    let answer = run_json(&["mobility", "--joints", "3,6,6", "--contact-dof", "0,1,3"]);
    assert_eq!(answer["mobility"], 7);
    assert_eq!(answer["admissible"], false);
    assert_eq!(answer["contact_dof"], json!([0, 1, 3]));
    assert!(
        array(&answer, "violations")
            .iter()
            .any(|v| v["equation"] == "3"),
        "F = 7 must violate Eq. 3: {answer}"
    );
}

#[test]
fn mobility_of_the_planar_3rrr_hand() {
    let answer = run_json(&[
        "mobility",
        "--planar",
        "--joints",
        "2,2,2",
        "--contact",
        "point-friction",
    ]);
    assert_eq!(answer["mobility"], 3);
    assert_eq!(answer["admissible"], true);
    assert_eq!(answer["space"], "planar");
    assert_eq!(answer["contact_dof"], json!([1, 1, 1]));
}

#[test]
fn mobility_csv_lists_the_checks() {
    let (header, records) = parse_csv(&run(
        "csv",
        &[
            "mobility",
            "--joints",
            "1,1,6",
            "--contact",
            "point-friction",
        ],
    ));
    assert_eq!(
        header,
        ["equation", "condition", "value", "min", "max", "holds"]
    );
    // Grübler's mobility first (Eq. 2), then the eight conditions.
    assert_eq!(records.len(), 9);
    assert_eq!((records[0][0].as_str(), records[0][2].as_str()), ("2", "5"));
    assert_eq!(records.iter().filter(|r| r[5] == "NO").count(), 3);
}

// ---------------------------------------------------------------------------------------------
// synthesize

#[test]
fn synthesize_json_is_table_4() {
    let answer = run_json(&["synthesize"]);
    let structures = array(&answer, "structures");
    assert_eq!(structures.len(), 120);
    assert_eq!(answer["total"], 120);
    let first = &structures[0];
    // The field names of ARCHITECTURE.md (the JSON contract), spelled exactly.
    assert_eq!(field(first, "mobility"), &json!(3));
    assert_eq!(field(first, "fingers"), &json!(3));
    assert_eq!(field(first, "contact_dof"), &json!([0, 0, 0]));
    assert_eq!(field(first, "joints"), &json!([3, 6, 6]));
    for s in structures {
        let n = field(s, "fingers").as_u64().expect("fingers is a number");
        let per_finger =
            |name| u64::try_from(array(s, name).len()).expect("a finger count fits in u64");
        assert_eq!(per_finger("contact_dof"), n, "{s}");
        assert_eq!(per_finger("joints"), n, "{s}");
    }
}

#[test]
fn synthesize_count_totals_120() {
    let answer = run_json(&["synthesize", "--count"]);
    assert_eq!(answer["total"], 120);
    let cells = array(&answer, "cells");
    assert_eq!(cells.len(), 76);
    let sum: u64 = cells
        .iter()
        .map(|c| field(c, "count").as_u64().expect("count is a number"))
        .sum();
    assert_eq!(sum, 120);
}

#[test]
fn synthesize_mixed_lists_more_than_uniform() {
    let answer = run_json(&["synthesize", "--mixed"]);
    assert_eq!(answer["mixed"], true);
    let structures = array(&answer, "structures");
    assert_eq!(answer["total"], structures.len());
    assert!(structures.len() > 120, "{} structures", structures.len());
    assert!(
        structures.iter().any(|s| {
            let dofs = array(s, "contact_dof");
            dofs.windows(2).any(|w| w[0] != w[1])
        }),
        "no hand with mixed contacts"
    );
    // Counting agrees with listing.
    let counted = run_json(&["synthesize", "--mixed", "--count"]);
    assert_eq!(counted["total"], structures.len());
}

#[test]
fn synthesize_planar() {
    let answer = run_json(&["synthesize", "--planar"]);
    assert_eq!(answer["space"], "planar");
    let structures = array(&answer, "structures");
    for s in structures {
        assert_eq!(s["mobility"], 3, "a planar hand has F = 3: {s}");
    }
    let three_fingers: Vec<&Value> = structures.iter().filter(|s| s["fingers"] == 3).collect();
    assert_eq!(
        three_fingers,
        vec![
            &json!({"mobility": 3, "fingers": 3, "contact_dof": [0, 0, 0], "joints": [3, 3, 3]}),
            &json!({"mobility": 3, "fingers": 3, "contact_dof": [1, 1, 1], "joints": [2, 2, 2]}),
        ]
    );
}

#[test]
fn synthesize_one_contact_type() {
    let answer = run_json(&["synthesize", "--contact", "point-friction"]);
    let structures = array(&answer, "structures");
    assert_eq!(structures.len(), 24);
    for s in structures {
        assert!(
            array(s, "contact_dof").iter().all(|d| d == 3),
            "point-friction leaves f = 3: {s}"
        );
    }
}

#[test]
fn synthesize_explain() {
    let text = run("text", &["synthesize", "--explain"]);
    assert!(text.contains("closed form"), "{text}");
    assert!(
        text.lines()
            .any(|l| l.starts_with("Check: for this query the closed form gives the same")),
        "{text}"
    );
    assert!(!text.contains("Check FAILED"), "{text}");
    let answer = run_json(&["synthesize", "--explain"]);
    let explanation = field(&answer, "explanation")
        .as_str()
        .expect("explanation is a string");
    assert!(explanation.contains("closed form"), "{explanation}");
    assert!(
        explanation.contains("the closed form gives the same 120 structures"),
        "{explanation}"
    );
    // Without --explain the field is null.
    assert_eq!(run_json(&["synthesize"])["explanation"], Value::Null);
}

#[test]
fn synthesize_csv_has_a_header_and_a_row_per_structure() {
    let stdout = run("csv", &["synthesize"]);
    assert_eq!(stdout.lines().count(), 121);
    let (header, records) = parse_csv(&stdout);
    assert_eq!(header, ["mobility", "fingers", "contact_dof", "joints"]);
    assert_eq!(records[0], ["3", "3", "0,0,0", "3,6,6"]);
}

#[test]
fn synthesize_text_summary() {
    let text = run("text", &["synthesize"]);
    assert!(
        text.contains("(the report's Table 4, recomputed)"),
        "{text}"
    );
    assert!(text.contains("120 structures in 76 cells."), "{text}");
    let counted = run("text", &["synthesize", "--count"]);
    assert!(counted.contains("120 structures in 76 cells."), "{counted}");
}

// ---------------------------------------------------------------------------------------------
// paper-check

#[test]
fn paper_check_json_lists_six_differences_and_one_inconsistency() {
    let answer = run_json(&["paper-check"]);
    let differences = array(&answer, "differences");
    assert_eq!(differences.len(), 6);
    for d in differences {
        for name in [
            "table",
            "mobility",
            "fingers",
            "contact_dof",
            "joints",
            "kind",
        ] {
            field(d, name);
        }
        let kind = d["kind"].as_str().expect("kind is a string");
        assert!(
            ["missing_from_paper", "not_admissible"].contains(&kind),
            "unknown kind {kind}"
        );
    }
    // The example of ARCHITECTURE.md (the JSON contract) is the first difference.
    let first = &differences[0];
    assert_eq!(first["table"], 4);
    assert_eq!(first["mobility"], 5);
    assert_eq!(first["fingers"], 3);
    assert_eq!(first["contact_dof"], 3);
    assert_eq!(first["joints"], json!([2, 3, 3]));
    assert_eq!(first["kind"], "missing_from_paper");
    let kinds = |k| differences.iter().filter(|d| d["kind"] == k).count();
    assert_eq!(kinds("missing_from_paper"), 5);
    assert_eq!(kinds("not_admissible"), 1);
    assert_eq!(array(&answer, "inconsistencies").len(), 1);
}

#[test]
fn paper_check_csv_has_a_row_per_difference() {
    let stdout = run("csv", &["paper-check"]);
    assert_eq!(stdout.lines().count(), 7);
    let (header, _) = parse_csv(&stdout);
    assert_eq!(
        header[..6],
        [
            "table",
            "mobility",
            "fingers",
            "contact_dof",
            "joints",
            "kind"
        ]
    );
}

// ---------------------------------------------------------------------------------------------
// Text width

/// Every line of the text output of `args` is at most [`TEXT_WIDTH`] characters.
fn assert_fits(args: &[&str]) {
    let text = run("text", args);
    let wide: Vec<String> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.chars().count() > TEXT_WIDTH)
        .map(|(i, l)| format!("line {} ({} chars): {l}", i + 1, l.chars().count()))
        .collect();
    assert!(
        wide.is_empty(),
        "handsynth {args:?}: lines wider than {TEXT_WIDTH}:\n{}",
        wide.join("\n")
    );
}

#[test]
fn synthesize_text_fits_80_columns() {
    assert_fits(&["synthesize"]);
}

#[test]
fn paper_check_text_fits_80_columns() {
    assert_fits(&["paper-check"]);
}

#[test]
fn contacts_text_fits_80_columns() {
    assert_fits(&["contacts"]);
}

#[test]
fn mobility_text_fits_80_columns() {
    assert_fits(&["mobility", "--joints", "3,6,6", "--contact-dof", "0"]);
    assert_fits(&["mobility", "--joints", "3,5,3", "--contact-dof", "0,1,3"]);
}

#[test]
fn mobility_verdict_fits_80_columns() {
    assert_fits(&[
        "mobility",
        "--joints",
        "1,1,6",
        "--contact",
        "point-friction",
    ]);
}

#[test]
fn other_synthesize_text_fits_80_columns() {
    for args in [
        &["synthesize", "--count"][..],
        &["synthesize", "--planar"],
        &["synthesize", "--mixed"],
        &["synthesize", "--explain"],
    ] {
        assert_fits(args);
    }
}

// ---------------------------------------------------------------------------------------------
// Help and version

fn assert_prints(args: &[&str], expected: &str) {
    let output = Command::cargo_bin("handsynth")
        .expect("the handsynth binary is built for integration tests")
        .args(args)
        .output()
        .expect("handsynth runs");
    let stdout = String::from_utf8(output.stdout).expect("stdout is UTF-8");
    assert!(
        output.status.success(),
        "handsynth {args:?} failed with {:?}",
        output.status
    );
    assert!(
        stdout.contains(expected),
        "handsynth {args:?} does not print {expected:?}:\n{stdout}"
    );
    assert!(
        output.stderr.is_empty(),
        "handsynth {args:?} wrote to stderr"
    );
}

#[test]
fn help_exits_0() {
    assert_prints(&["--help"], "Usage: handsynth");
    assert_prints(&["-h"], "Usage: handsynth");
    assert_prints(&["help"], "Usage: handsynth");
}

#[test]
fn subcommand_help_exits_0() {
    assert_prints(&["synthesize", "--help"], "Usage: handsynth synthesize");
    assert_prints(&["mobility", "--help"], "Usage: handsynth mobility");
    assert_prints(&["help", "paper-check"], "Usage: handsynth paper-check");
}

#[test]
fn version_exits_0() {
    assert_prints(
        &["--version"],
        concat!("handsynth ", env!("CARGO_PKG_VERSION")),
    );
}

#[test]
fn every_format_is_accepted_before_or_after_the_command() {
    for format in FORMATS {
        let before = run(format, &["contacts"]);
        let after = Command::cargo_bin("handsynth")
            .expect("the handsynth binary is built for integration tests")
            .args(["contacts", "--format", format])
            .output()
            .expect("handsynth runs");
        assert!(after.status.success(), "contacts --format {format} failed");
        assert_eq!(
            String::from_utf8(after.stdout).expect("stdout is UTF-8"),
            before
        );
    }
}
