//! End-to-end runs of `workspace --phi-range`: the total-orientation workspace.

use crate::common;

use common::{handsynth, json};

const HAND: [&str; 7] = [
    "workspace",
    "--base-side",
    "1",
    "--links",
    "0.6,0.4",
    "--grasp-radius",
    "0.3",
];

fn with<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut all = HAND.to_vec();
    all.extend_from_slice(extra);
    all
}

fn area(args: &[&str]) -> f64 {
    json(args)["area"].as_f64().expect("area")
}

#[test]
fn a_range_gives_a_smaller_region_with_named_circles_and_a_witness_at_both_ends() {
    let a = json(&with(&["--phi-range", "0..40"]));
    assert_eq!(a["outcome"], "region");
    assert_eq!(a["full_turn"], false);
    assert_eq!(a["phi_range_deg"], serde_json::json!([0.0, 40.0]));
    let total = a["area"].as_f64().expect("area");
    for phi in ["0", "20", "40"] {
        let constant = area(&with(&["--phi", phi]));
        assert!(total < constant, "{total} vs {constant} at {phi}");
    }
    let arcs = a["arcs"].as_array().expect("arcs");
    assert!(!arcs.is_empty());
    for arc in arcs {
        for key in [
            "center",
            "radius",
            "start_deg",
            "end_deg",
            "side",
            "finger",
            "circle",
        ] {
            assert!(arc.get(key).is_some(), "{key} in {arc}");
        }
    }
    // The region's boundary uses circles about the bases as well as the end circles.
    assert!(arcs.iter().any(|a| a["circle"] == "inner_about_base_far"));
    assert!(arcs.iter().any(|a| a["circle"] == "outer_at_end"));
    let witness = &a["witness"];
    assert_eq!(witness["at_start"].as_array().map(Vec::len), Some(3));
    assert_eq!(witness["at_end"].as_array().map(Vec::len), Some(3));
    assert_eq!(a["swept"].as_array().map(Vec::len), Some(3));
}

#[test]
fn a_zero_range_is_the_constant_orientation_workspace_and_a_full_turn_is_one() {
    let zero = area(&with(&["--phi-range", "20..20"]));
    let constant = area(&with(&["--phi", "20"]));
    assert!((zero - constant).abs() < 1e-9, "{zero} vs {constant}");
    let full = json(&with(&["--phi-range", "-180..180"]));
    assert_eq!(full["full_turn"], true);
    let more = json(&with(&["--phi-range", "0..720"]));
    let (f, m) = (
        full["area"].as_f64().expect("area"),
        more["area"].as_f64().expect("area"),
    );
    assert!((f - m).abs() < 1e-12, "{f} vs {m}");
}

#[test]
fn text_csv_and_pictures() {
    let out = handsynth(&with(&["--phi-range", "-10..10"]));
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(
        text.starts_with("Total-orientation workspace of P for φ in [−10°, 10°]"),
        "{text}"
    );
    assert!(text.contains("held at every φ of the range"));
    assert!(text.lines().all(|l| l.chars().count() <= 80), "{text}");
    let csv = handsynth(&with(&["--phi-range", "-10..10", "--format", "csv"]));
    assert!(csv.status.success());
    // One value a cell (issue 11): the centre as two numbers, angles without units.
    assert!(
        String::from_utf8_lossy(&csv.stdout)
            .starts_with("finger,circle,cx,cy,radius,from_deg,to_deg\n")
    );

    let dir = std::env::temp_dir().join(format!("handsynth-total-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (svg, png) = (dir.join("total.svg"), dir.join("total.png"));
    let (svg_s, png_s) = (svg.display().to_string(), png.display().to_string());
    let out = handsynth(&with(&[
        "--phi-range",
        "0..40",
        "--svg",
        &svg_s,
        "--png",
        &png_s,
    ]));
    assert!(out.status.success(), "{out:?}");
    let drawn = std::fs::read_to_string(&svg).expect("svg written");
    assert!(drawn.contains("every φ in [0°, 40°]"));
    assert!(drawn.trim_end().ends_with("</svg>"));
    assert_eq!(&std::fs::read(&png).expect("png written")[1..4], b"PNG");
    std::fs::remove_dir_all(&dir).expect("clean up");
}

#[test]
fn bad_ranges_get_one_line_and_exit_2() {
    for (args, says) in [
        (vec!["--phi-range", "40..0"], "empty range 40..0"),
        (vec!["--phi-range", "0..x"], "'x' is not a number"),
        (vec!["--phi-range", "15"], "not a range"),
        (vec!["--phi-range", "0..10", "--phi", "5"], "--phi"),
    ] {
        let out = handsynth(&with(&args));
        assert_eq!(out.status.code(), Some(2), "{args:?}: {out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn an_empty_range_workspace_says_why() {
    let a = json(&[
        "workspace",
        "--base-side",
        "1",
        "--links",
        "0.6,0.4",
        "--grasp-radius",
        "0.5",
        "--phi-range",
        "0..180",
    ]);
    assert_eq!(a["outcome"], "empty");
    assert_eq!(a["empty"], true);
    assert_eq!(a["ruled_out_by"]["fingers"], serde_json::json!([1, 2]));
    assert!(a["witness"].is_null());
}
