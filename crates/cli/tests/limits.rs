//! Hand files with joint and contact limits, end to end (issue 13): the workspace and the
//! orientations within the limits, the poses marked, and every bad limit refused in one line
//! with exit code 2.

mod common;

use common::{handsynth, json};

/// The README's example hand (`examples/limited-hand.toml`).
fn example() -> String {
    format!(
        "{}/../../examples/limited-hand.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// `text` written to a temporary hand file named for `name`; its path.
fn hand_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("handsynth-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).expect("hand file written");
    path.display().to_string()
}

/// The example hand without its limits.
fn without_limits() -> String {
    let text = std::fs::read_to_string(example()).expect("the example hand");
    let free: String = text
        .lines()
        .filter(|l| !l.contains("limits_deg"))
        .map(|l| format!("{l}\n"))
        .collect();
    hand_file("free", &free)
}

#[test]
fn the_workspace_keeps_within_the_limits_and_says_which_poses_do() {
    let hand = example();
    let limited = json(&["workspace", "--hand", &hand, "--phi", "120"]);
    let free = json(&["workspace", "--hand", &without_limits(), "--phi", "120"]);
    assert_eq!(limited["outcome"], "region");
    let (a, b) = (
        limited["area"].as_f64().expect("area"),
        free["area"].as_f64().expect("area"),
    );
    assert!(0.0 < a && a < b, "with limits {a}, without {b}");
    let arcs = limited["arcs"].as_array().expect("arcs");
    assert!(arcs.iter().all(|arc| arc["limit"].is_string()), "{arcs:?}");
    assert!(
        arcs.iter()
            .any(|arc| arc["limit"] != "stretched" && arc["limit"] != "folded"),
        "a limit bounds the region: {arcs:?}"
    );
    assert!(free["arcs"][0].get("limit").is_none());
    for finger in limited["witness"]["fingers"].as_array().expect("fingers") {
        let within = finger["within_limits"].as_array().expect("marked");
        assert!(within.iter().any(|w| w == true), "{finger}");
    }
    let text = handsynth(&["workspace", "--hand", &hand, "--phi", "120"]);
    let text = String::from_utf8(text.stdout).expect("UTF-8");
    assert!(
        text.contains("(within limits)") && text.contains("θ1 at its start"),
        "{text}"
    );
}

#[test]
fn the_orientations_are_no_longer_the_whole_turn() {
    let limited = json(&["orientation", "--hand", &example()]);
    let free = json(&["orientation", "--hand", &without_limits()]);
    let (a, b) = (
        limited["total_deg"].as_f64().expect("total"),
        free["total_deg"].as_f64().expect("total"),
    );
    assert!(
        0.0 < a && a < b && a < 360.0,
        "with limits {a}°, without {b}°"
    );
}

#[test]
fn bad_limits_are_refused_in_one_line() {
    let base = "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.45]\ncontact = [-0.15, -0.09]\n\n\
                [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.45]\ncontact = [0.15, -0.09]\n";
    let cases: &[(&str, &str, &[&str])] = &[
        (
            "reversed",
            "joint_limits_deg = [[10.0, 0.0], [0.0, 90.0]]",
            &["joint_limits_deg[0]", "[10, 0]", "lo ≤ hi"],
        ),
        (
            "wider_than_a_turn",
            "joint_limits_deg = [[0.0, 400.0], [0.0, 90.0]]",
            &["joint_limits_deg[0]", "at most 360° wide"],
        ),
        (
            "one_too_few",
            "joint_limits_deg = [[0.0, 90.0]]",
            &["finger 2", "1 interval", "expected 2"],
        ),
        (
            "three_numbers",
            "joint_limits_deg = [[0.0, 90.0, 5.0], [0.0, 90.0]]",
            &["line 10", "[lo, hi] of two numbers"],
        ),
        (
            "not_numbers",
            "contact_limits_deg = [\"a\", 2.0]",
            &["line 10", "invalid type"],
        ),
        (
            "not_finite",
            "contact_limits_deg = [nan, 2.0]",
            &["contact_limits_deg", "finite"],
        ),
    ];
    for (name, line, names) in cases {
        let file = hand_file(name, &format!("{base}{line}\n"));
        let out = handsynth(&["workspace", "--hand", &file, "--phi", "0"]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
        assert!(out.stdout.is_empty(), "{name}");
        assert_eq!(stderr.lines().count(), 1, "{name}: {stderr}");
        for n in *names {
            assert!(stderr.contains(n), "{name}: {n:?} not in {stderr}");
        }
    }
    // Limits on a finger of three links, and a range of orientations: refused, saying why.
    let three = hand_file(
        "three_links",
        "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.3, 0.3, 0.3]\ncontact = [0.0, 0.0]\n\
         joint_limits_deg = [[0.0, 90.0], [0.0, 90.0], [0.0, 90.0]]\n\n\
         [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.45]\ncontact = [0.0, 0.0]\n",
    );
    for (args, names) in [
        (
            vec!["workspace", "--hand", three.as_str(), "--phi", "0"],
            &[
                "line 1",
                "finger 1 has 3 link(s) in a hand with limits",
                "two links",
            ][..],
        ),
        (
            vec![
                "workspace",
                "--hand",
                example().leak(),
                "--phi-range",
                "0..10",
            ],
            &["limits", "--phi"][..],
        ),
    ] {
        let out = handsynth(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        for n in names {
            assert!(stderr.contains(n), "{n:?} not in {stderr}");
        }
    }
}
