//! End-to-end runs of `workspace`, `criteria` and the workspace part of `paper-check`.

use crate::common;

use common::{handsynth, json};
use serde_json::Value;

const ISSUE_EXAMPLE: [&str; 9] = [
    "workspace",
    "--base-side",
    "1",
    "--links",
    "1.25,0.75",
    "--grasp-radius",
    "0.6774",
    "--phi",
    "0",
];

#[test]
fn the_issue_example_is_a_region_the_report_calls_infeasible() {
    let a = json(&ISSUE_EXAMPLE);
    assert_eq!(a["outcome"], "region");
    assert_eq!(a["empty"], false);
    let area = a["area"].as_f64().expect("area");
    assert!(area > 10.0, "{area}");
    assert_eq!(a["report_criterion"]["eq20_holds"], false);
    assert_eq!(a["report_criterion"]["exact_nonempty"], true);
    let arcs = a["arcs"].as_array().expect("arcs");
    assert_eq!(arcs.len(), 6);
    for arc in arcs {
        for key in ["center", "radius", "start_deg", "end_deg", "side", "finger"] {
            assert!(arc.get(key).is_some(), "{key} in {arc}");
        }
        assert!(arc["side"] == "outer" || arc["side"] == "inner");
    }
    assert_eq!(a["bbox"].as_array().map(Vec::len), Some(4));
    let witness = &a["witness"];
    assert_eq!(witness["fingers"].as_array().map(Vec::len), Some(3));
}

#[test]
fn svg_and_png_are_written_whole() {
    let dir = std::env::temp_dir().join(format!("handsynth-ws-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (svg, png) = (dir.join("w.svg"), dir.join("w.png"));
    let mut args = ISSUE_EXAMPLE.to_vec();
    let (svg_s, png_s) = (svg.display().to_string(), png.display().to_string());
    args.extend(["--svg", &svg_s, "--png", &png_s]);
    let out = handsynth(&args);
    assert!(out.status.success(), "{out:?}");
    let text = std::fs::read_to_string(&svg).expect("svg written");
    assert!(
        text.starts_with("<svg") || text.starts_with("<?xml"),
        "{}",
        &text[..80]
    );
    assert!(text.contains("Workspace of P"));
    let bytes = std::fs::read(&png).expect("png written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    // No temporary files are left beside them.
    let left: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(left.len(), 2, "{left:?}");
    std::fs::remove_dir_all(&dir).expect("clean up");
}

#[test]
fn a_hand_file_works_and_an_empty_workspace_says_why() {
    let dir = std::env::temp_dir().join(format!("handsynth-hand-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("hand.toml");
    std::fs::write(
        &file,
        "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.0, 0.0]\n\
         [[finger]]\nbase = [5.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.0, 0.0]\n",
    )
    .expect("write hand");
    let path = file.display().to_string();
    let a = json(&["workspace", "--hand", &path]);
    assert_eq!(a["outcome"], "empty");
    assert_eq!(a["witness"], Value::Null);
    assert_eq!(a["ruled_out_by"]["fingers"], serde_json::json!([1, 2]));
    assert_eq!(a["report_criterion"], Value::Null);
    std::fs::remove_dir_all(&dir).expect("clean up");
}

#[test]
fn criteria_gives_both_ranges_and_the_engine_agrees() {
    let a = json(&["criteria", "--base-side", "1", "--links", "0.6,0.4"]);
    for side in ["phi0", "phipi"] {
        for key in ["seed", "exact"] {
            let ranges = a[side][key].as_array().expect("ranges");
            assert!(!ranges.is_empty());
            for r in ranges {
                let pair = r.as_array().expect("[a, b]");
                assert_eq!(pair.len(), 2);
                assert!(pair[0].as_f64() <= pair[1].as_f64());
            }
        }
        assert_eq!(a[side]["engine_confirms"], true, "{side}");
        assert_eq!(a[side]["wrongly_admitted_by_seed"], serde_json::json!([]));
    }
    // φ = 0: the report misses l3 in [L/√3 − |l1 − l2|, L/√3 + |l1 − l2|].
    let missed = &a["phi0"]["missed_by_seed"][0];
    let k = 1.0 / 3f64.sqrt();
    assert!((missed[0].as_f64().expect("a") - (k - 0.2)).abs() < 1e-12);
    assert!((missed[1].as_f64().expect("b") - (k + 0.2)).abs() < 1e-12);
    assert!(a["typo"].as_str().expect("typo").contains("19a"));
}

#[test]
fn paper_check_surveys_the_workspace_criteria() {
    let a = json(&["paper-check"]);
    let criteria = a["workspace"]["criteria"].as_array().expect("criteria");
    assert_eq!(criteria.len(), 3);
    for c in criteria {
        assert_eq!(c["wrongly_admitted_by_report"], 0, "{c}");
        assert!(c["missed_by_report"].as_u64().expect("count") > 0, "{c}");
        assert!(!c["worst"].as_array().expect("worst").is_empty());
    }
    assert_eq!(a["workspace"]["eq24c"]["outcome"], "region");
    let text = String::from_utf8(handsynth(&["paper-check"]).stdout).expect("utf-8");
    assert!(text.contains("Eq. 19a") && text.contains("typo for ≥"));
    assert!(text.lines().all(|l| l.chars().count() <= 80), "80 columns");
}

#[test]
fn workspace_text_fits_80_columns() {
    let out = handsynth(&ISSUE_EXAMPLE);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    for line in text.lines() {
        assert!(line.chars().count() <= 80, "{line}");
    }
    let out = handsynth(&["criteria", "--base-side", "1", "--links", "0.6,0.4"]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(text.lines().all(|l| l.chars().count() <= 80), "{text}");
}

#[test]
fn bad_workspace_input_gets_one_line_and_exit_2() {
    let cases: &[&[&str]] = &[
        &["workspace"],
        &[
            "workspace",
            "--base-side",
            "-1",
            "--links",
            "0.6,0.4",
            "--grasp-radius",
            "0.3",
        ],
        &[
            "workspace",
            "--base-side",
            "0",
            "--links",
            "0.6,0.4",
            "--grasp-radius",
            "0.3",
        ],
        &[
            "workspace",
            "--base-side",
            "1",
            "--links",
            "0.6,nan",
            "--grasp-radius",
            "0.3",
        ],
        &[
            "workspace",
            "--base-side",
            "1",
            "--links",
            "0.6",
            "--grasp-radius",
            "0.3",
        ],
        &[
            "workspace",
            "--base-side",
            "1",
            "--links",
            "0.6,0.4",
            "--grasp-radius",
            "0.3",
            "--phi",
            "abc",
        ],
        &[
            "workspace",
            "--base-side",
            "1",
            "--links",
            "0.6,0.4",
            "--grasp-radius",
            "0.3",
            "--phi",
            "inf",
        ],
        &["workspace", "--hand", "/nonexistent/hand.toml"],
        &[
            "workspace",
            "--base-side",
            "1",
            "--links",
            "0.6,0.4",
            "--grasp-radius",
            "0.3",
            "--svg",
            "/nonexistent/x.svg",
        ],
        &["criteria", "--base-side", "1", "--links", "0,0.4"],
        &["criteria", "--base-side", "1"],
    ];
    for args in cases {
        let out = handsynth(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

/// Issue 12: hand files that must be refused (they were accepted), and answers that must not
/// change when the hand is moved far away, with a huge `--phi`, or with a one-link finger.
#[test]
fn hand_files_are_strict_and_answers_do_not_depend_on_where_the_hand_is() {
    let dir = std::env::temp_dir().join(format!("handsynth-strict-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let finger = |base: [f64; 2], extra: &str| {
        format!(
            "[[finger]]\nbase = [{:?}, {:?}]\nlinks = [0.6, 0.4]\ncontact = [0.1, -0.2]\n{extra}",
            base[0], base[1]
        )
    };
    let hand = |at: [f64; 2], extra: &str| {
        [[0.0, 0.0], [1.0, 0.0], [0.5, 0.8]]
            .iter()
            .enumerate()
            .map(|(i, b)| {
                finger(
                    [b[0] + at[0], b[1] + at[1]],
                    if i == 1 { extra } else { "" },
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("write hand");
        path.display().to_string()
    };
    let refused = [
        (
            "linkz.toml",
            hand([0.0, 0.0], "linkz = [1.0]\n"),
            "unknown field `linkz`",
        ),
        (
            "base3.toml",
            hand([0.0, 0.0], "").replacen("base = [1.0, 0.0]", "base = [1.0, 0.0, 1.0]", 1),
            "invalid length 3",
        ),
        (
            "junk.toml",
            hand([0.0, 0.0], "").replacen(
                "contact = [0.1, -0.2]",
                "contact = [0.1, -0.2, \"junk\", [1]]",
                1,
            ),
            "\"junk\"",
        ),
        (
            "many.toml",
            (0..17)
                .map(|i| finger([f64::from(i), 0.0], ""))
                .collect::<Vec<_>>()
                .join("\n"),
            "a hand has 17 fingers: expected at most 16",
        ),
    ];
    for (name, text, says) in refused {
        let out = handsynth(&["workspace", "--hand", &write(name, &text)]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{name}: {stderr}");
        assert!(stderr.contains(says), "{name}: {stderr}");
    }

    let near = write("near.toml", &hand([0.0, 0.0], ""));
    let far = write("far.toml", &hand([3e8, -1.5e8], ""));
    let (a, b) = (
        json(&["workspace", "--hand", &near, "--phi", "20"]),
        json(&["workspace", "--hand", &far, "--phi", "20"]),
    );
    assert_eq!(a["outcome"], "region");
    assert_eq!(b["outcome"], a["outcome"]);
    let (area_a, area_b) = (
        a["area"].as_f64().expect("area"),
        b["area"].as_f64().expect("area"),
    );
    assert!(
        (area_a - area_b).abs() <= 1e-6 * area_a,
        "{area_a} vs {area_b}"
    );
    // 1e20° is 280° exactly.
    let (c, d) = (
        json(&["workspace", "--hand", &near, "--phi", "1e20"]),
        json(&["workspace", "--hand", &near, "--phi", "280"]),
    );
    assert_eq!(c["area"], d["area"]);
    // A one-link finger: a curve, with its length and box.
    let curve = write(
        "curve.toml",
        "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.5, 0.5]\ncontact = [0.0, 0.0]\n\
         [[finger]]\nbase = [1.0, 0.0]\nlinks = [1.0]\ncontact = [0.0, 0.0]\n",
    );
    let e = json(&["workspace", "--hand", &curve]);
    assert_eq!(e["outcome"], "curve");
    let length = e["perimeter"].as_f64().expect("length");
    assert!(
        (length - 2.0 * std::f64::consts::PI / 3.0).abs() < 1e-9,
        "{length}"
    );
    assert_eq!(
        e["bbox"][2].as_f64().map(|x| (x - 0.5).abs() < 1e-9),
        Some(true),
        "{}",
        e["bbox"]
    );
    let text = handsynth(&["workspace", "--hand", &curve]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(
        text.contains("Outcome: a curve of length 2.09439"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).expect("clean up");
}
