//! End-to-end runs of `handsynth orientation`.

use crate::common;

use common::{handsynth, json};
use serde_json::Value;

const HAND: [&str; 7] = [
    "orientation",
    "--base-side",
    "1",
    "--links",
    "0.5,0.45",
    "--grasp-radius",
    "1.2",
];

#[test]
fn intervals_and_total_in_degrees() {
    let a = json(&HAND);
    let intervals = a["intervals_deg"].as_array().expect("intervals");
    assert_eq!(intervals.len(), 1);
    let (from, to) = (
        intervals[0][0].as_f64().expect("from"),
        intervals[0][1].as_f64().expect("to"),
    );
    assert!((from + to).abs() < 1e-9, "symmetric about 0: {from} {to}");
    let total = a["total_deg"].as_f64().expect("total");
    assert!((total - (to - from)).abs() < 1e-9);
    assert!(total > 100.0 && total < 105.0, "{total}");
    assert_eq!(a["profile"], Value::Null);
}

#[test]
fn profile_gives_the_area_at_n_orientations() {
    let mut args = HAND.to_vec();
    args.extend(["--profile", "36"]);
    let a = json(&args);
    let profile = a["profile"].as_array().expect("profile");
    assert_eq!(profile.len(), 36);
    // Area is positive exactly at the sampled φ inside the interval.
    let [from, to] = [0, 1].map(|k| a["intervals_deg"][0][k].as_f64().expect("end"));
    for p in profile {
        let (phi, area) = (
            p["phi_deg"].as_f64().expect("φ"),
            p["area"].as_f64().expect("a"),
        );
        assert_eq!(area > 0.0, from < phi && phi < to, "φ {phi}: area {area}");
    }
}

#[test]
fn pictures_are_written() {
    let dir = std::env::temp_dir().join(format!("handsynth-or-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (svg, png) = (dir.join("o.svg"), dir.join("o.png"));
    let (s, p) = (svg.display().to_string(), png.display().to_string());
    let mut args = HAND.to_vec();
    args.extend(["--svg", &s, "--png", &p]);
    assert!(handsynth(&args).status.success());
    assert!(
        std::fs::read_to_string(&svg)
            .expect("svg")
            .contains("<polyline")
    );
    assert_eq!(&std::fs::read(&png).expect("png")[..4], b"\x89PNG");
    std::fs::remove_dir_all(&dir).expect("clean up");
}

#[test]
fn text_fits_80_columns_and_bad_input_is_refused() {
    let out = handsynth(&HAND);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(text.lines().all(|l| l.chars().count() <= 80), "{text}");
    for bad in [
        &["orientation"][..],
        &["orientation", "--hand", "/nonexistent.toml"],
        &[
            "orientation",
            "--base-side",
            "1",
            "--links",
            "0.5,0.45",
            "--grasp-radius",
            "1.2",
            "--profile",
            "0",
        ],
        &[
            "orientation",
            "--base-side",
            "1",
            "--links",
            "0.5,-0.45",
            "--grasp-radius",
            "1.2",
        ],
    ] {
        let out = handsynth(bad);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{bad:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{bad:?}: {stderr}");
    }
}
