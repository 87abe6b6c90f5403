//! `optimize` end to end (issue 14, item 6): the issue's example, its JSON and picture, the
//! same design from other seeds, the atlas beside it, and every bad request refused in one line
//! with exit code 2.

use crate::common;

use common::{REPORT_HAND, handsynth, json};

/// The issue's example: the pose-space volume over the palm and the links' split at l1 + l2 =
/// 1, the object's circumradius 0.3 (over ±30°, a sixth of a full turn's work: the tests run the
/// unoptimised binary).
const EXAMPLE: [&str; 13] = [
    "optimize",
    "--metric",
    "volume",
    "--base-side",
    "0.5..2",
    "--links",
    "0.1..0.9,0.1..0.9",
    "--grasp-radius",
    "0.3",
    "--total-length",
    "1",
    "--starts=4",
    "--phi-range=-30..30",
];

#[test]
fn the_issue_s_example_answers_with_the_design_its_metric_and_the_atlas_beside() {
    let svg = std::env::temp_dir().join(format!("handsynth-optimize-{}.svg", std::process::id()));
    let svg = svg.display().to_string();
    let mut args = EXAMPLE.to_vec();
    args.extend(["--seed", "1", "--svg", &svg]);
    let a = json(&args);
    assert_eq!(a["metric"], "volume");
    assert_eq!(a["variables"], serde_json::json!(["base_side", "l1"]));
    let d = &a["design"];
    let (l1, l2) = (d["l1"].as_f64().expect("l1"), d["l2"].as_f64().expect("l2"));
    assert!((l1 + l2 - 1.0).abs() < 1e-12, "the total is kept: {d}");
    // Equal links win (for fixed l1 + l2 an annulus's area 4π·l1·l2 is greatest there).
    assert!((l1 - 0.5).abs() < 1e-3, "{d}");
    assert_eq!(d["l3"], 0.3);
    let value = a["value"].as_f64().expect("a value");
    let atlas = &a["atlas"];
    assert!(atlas["gap"].as_f64().expect("a gap") >= 0.0, "{atlas}");
    assert!(value >= atlas["value"].as_f64().expect("a value"));
    assert_eq!(a["runs"].as_array().expect("runs").len(), 4);
    assert!(a["evaluations"].as_u64().expect("a count") > 100);
    assert_eq!(a["phi_range_deg"], serde_json::json!([-30.0, 30.0]));
    let picture = std::fs::read_to_string(&svg).expect("the picture");
    assert_eq!(
        picture.matches(r#"class="start""#).count(),
        4,
        "a line a start"
    );
    // Another seed: the same design.
    let mut other = EXAMPLE.to_vec();
    other.extend(["--seed", "99"]);
    let b = json(&other);
    for key in ["base_side", "l1"] {
        let (x, y) = (
            a["design"][key].as_f64().expect("x"),
            b["design"][key].as_f64().expect("y"),
        );
        assert!((x - y).abs() < 1e-4, "{key}: {x} against {y}");
    }
    // The text names the best design and the ratios.
    let out = handsynth(&EXAMPLE);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("Best: volume = ") && text.contains("l2/l1 = "),
        "{text}"
    );
}

#[test]
fn bad_requests_are_refused_in_one_line() {
    let base = [
        "optimize",
        "--base-side",
        "0.5..2",
        "--links",
        "0.1..0.9,0.1..0.9",
        "--grasp-radius",
        "0.3",
    ];
    for (extra, says) in [
        (&["--phi-range", "-10..10"][..], "does not take a range"),
        (
            &["--metric", "volume", "--phi", "10"][..],
            "does not take an orientation",
        ),
        (&["--metric", "total-area"][..], "needs --phi-range"),
        (&["--actuated", "base"][..], "needs no actuation"),
        (&["--starts", "0"][..], "expected 1 to 64"),
        (&["--total-length", "5"][..], "cannot add up to it"),
    ] {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        let out = handsynth(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(says) && err.trim().lines().count() == 1,
            "{args:?}: {err}"
        );
    }
    let mut fixed = vec!["optimize"];
    fixed.extend(REPORT_HAND);
    let fixed = handsynth(&fixed);
    assert_eq!(fixed.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&fixed.stderr).contains("no dimension varies"));
    let three = handsynth(&[
        "optimize",
        "--base-side",
        "1",
        "--links",
        "0.6,0.4,0.2",
        "--grasp-radius",
        "0.1..0.3",
    ]);
    assert_eq!(three.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&three.stderr).contains("expected two"));
}

#[test]
fn a_hand_file_s_ranges_are_the_variables() {
    let dir = std::env::temp_dir().join(format!("handsynth-optimize-hand-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let path = dir.join("ranged.toml");
    std::fs::write(
        &path,
        "[[finger]]\nbase = [0.0, 0.0]\nlinks = [\"0.3..0.9\", 0.4]\ncontact = [-0.259807621135, -0.15]\n\n\
         [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.259807621135, -0.15]\n\n\
         [[finger]]\nbase = [0.5, 0.866025403784]\nlinks = [0.6, 0.4]\ncontact = [0.0, 0.3]\n",
    )
    .expect("written");
    let file = path.display().to_string();
    let a = json(&["optimize", "--hand", &file, "--starts", "2"]);
    assert_eq!(a["variables"], serde_json::json!(["finger[1].links[1]"]));
    assert!(a["design"].is_null());
    let toml = a["hand_toml"].as_str().expect("the best hand");
    let best = a["best"][0].as_f64().expect("a value");
    assert!(
        (0.3..=0.9).contains(&best) && toml.contains(&format!("{best}")),
        "{a}"
    );
    // The hand file and the symmetric hand's dimensions do not mix.
    let out = handsynth(&["optimize", "--hand", &file, "--base-side", "1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not both"));
    let _ = std::fs::remove_dir_all(&dir);
}
