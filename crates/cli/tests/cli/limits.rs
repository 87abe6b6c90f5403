//! Hand files with joint and contact limits, end to end (issue 13): the workspace and the
//! orientations within the limits, the poses marked, and every bad limit refused in one line
//! with exit code 2.

use crate::common;

use common::{handsynth, json};

/// A hand with limits whose poses collide (`examples/limited-hand.toml`).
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

/// The report's hand as a hand file, with finger i's θ1 and ψ limits turned by (i − 1)·120°
/// and the grasp triangle as the outline, written out here from the model.
fn symmetric_file(theta1: [f64; 2], theta2: [f64; 2], psi: [f64; 2]) -> String {
    let (l, l3) = (1.0f64, 0.3f64);
    let bases = [[0.0, 0.0], [l, 0.0], [l / 2.0, 3f64.sqrt() / 2.0 * l]];
    let centre = [l / 2.0, l / (2.0 * 3f64.sqrt())];
    let mut text = String::new();
    let mut outline = Vec::new();
    for (i, b) in bases.iter().enumerate() {
        let a = (centre[1] - b[1]).atan2(centre[0] - b[0]);
        let contact = [-l3 * a.cos(), -l3 * a.sin()];
        outline.push(format!("[{:?}, {:?}]", contact[0], contact[1]));
        let t = 120.0 * i as f64;
        text.push_str(&format!(
            "[[finger]]\nbase = [{:?}, {:?}]\nlinks = [0.6, 0.4]\ncontact = [{:?}, {:?}]\n\
             joint_limits_deg = [[{:?}, {:?}], [{:?}, {:?}]]\ncontact_limits_deg = [{:?}, {:?}]\n\n",
            b[0],
            b[1],
            contact[0],
            contact[1],
            theta1[0] + t,
            theta1[1] + t,
            theta2[0],
            theta2[1],
            psi[0] + t,
            psi[1] + t
        ));
    }
    text.push_str(&format!("[object]\noutline = [{}]\n", outline.join(", ")));
    hand_file("symmetric", &text)
}

#[test]
fn the_symmetric_hands_limits_turn_with_each_finger() {
    let flags = [
        "--base-side",
        "1",
        "--links",
        "0.6,0.4",
        "--grasp-radius",
        "0.3",
        "--joint-limits=-60..120,-170..170",
        "--contact-limits",
        "120..300",
        "--object",
        "triangle",
    ];
    let file = symmetric_file([-60.0, 120.0], [-170.0, 170.0], [120.0, 300.0]);
    for phi in ["0", "10", "-25"] {
        let mut args = vec!["workspace", "--phi", phi];
        args.extend(flags);
        let by_flags = json(&args);
        let by_file = json(&["workspace", "--hand", &file, "--phi", phi]);
        assert_eq!(by_flags["outcome"], by_file["outcome"], "φ = {phi}");
        let (a, b) = (
            by_flags["area"].as_f64().expect("area"),
            by_file["area"].as_f64().expect("area"),
        );
        assert!((a - b).abs() <= 1e-12, "φ = {phi}: flags {a}, file {b}");
        assert!(
            by_flags["report_criterion"].is_null(),
            "the report's criterion is for free fingers"
        );
    }
    let mut args = vec!["orientation"];
    args.extend(flags);
    let total = json(&args)["total_deg"].as_f64().expect("total");
    assert!(0.0 < total && total < 359.0, "{total}");
    // The outline narrows it.
    let free = json(&args[..args.len() - 2])["total_deg"]
        .as_f64()
        .expect("total");
    assert!(total <= free + 1e-9, "outline {total}, without {free}");
}

#[test]
fn bad_symmetric_limits_and_outlines_are_refused_in_one_line() {
    let hand = ["--base-side", "1", "--links", "0.6,0.4"];
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--grasp-radius", "0.3", "--joint-limits", "0..90"],
            &["'--joint-limits'", "two ranges"],
        ),
        (
            &["--grasp-radius", "0.3", "--joint-limits", "0..400,0..90"],
            &["'--joint-limits'", "360"],
        ),
        (
            &["--grasp-radius", "0.3", "--contact-limits", "90..10"],
            &["--contact-limits", "A ≤ B"],
        ),
        (
            &["--grasp-radius", "0", "--object", "triangle"],
            &["'--object'", "grasp-radius"],
        ),
        (
            &["--grasp-radius", "0.3", "--object", "square"],
            &["square", "triangle"],
        ),
        (
            &[
                "--grasp-radius",
                "0.3",
                "--contact-limits=10..20",
                "--object",
                "triangle",
            ],
            &["contact_limits_deg", "no direction"],
        ),
    ];
    for (extra, names) in cases {
        let mut args = vec!["workspace"];
        args.extend(hand);
        args.extend(*extra);
        let out = handsynth(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{extra:?}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{extra:?}: {stderr}");
        for n in *names {
            assert!(stderr.contains(n), "{extra:?}: {n:?} not in {stderr}");
        }
    }
    // Outlines that are not simple polygons, or miss a contact.
    let base = "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.45]\ncontact = [-0.1, 0.0]\n\n\
                [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.45]\ncontact = [0.1, 0.0]\n\n[object]\n";
    for (name, outline, names) in [
        (
            "bow_tie",
            "outline = [[-0.1, 0.0], [0.1, 0.1], [0.1, 0.0], [-0.1, 0.1]]",
            &["line 11", "edges 1 and 3 meet"][..],
        ),
        (
            "two_vertices",
            "outline = [[-0.1, 0.0], [0.1, 0.0]]",
            &["has 2 vertices"],
        ),
        (
            "off_contact",
            "outline = [[-0.1, 0.0], [0.1, 0.1], [0.0, 0.2]]",
            &["line 6", "finger 2 contact", "from the object's outline"],
        ),
    ] {
        let file = hand_file(name, &format!("{base}{outline}\n"));
        let out = handsynth(&["workspace", "--hand", &file]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
        for n in names {
            assert!(stderr.contains(n), "{name}: {n:?} not in {stderr}");
        }
    }
}

/// The atlas with limits: each design's value is `workspace`'s area (or `orientation`'s total)
/// for that design with the same flags.
#[test]
fn the_atlas_takes_limits_design_by_design() {
    let real = [
        "--joint-limits=-60..120,-170..170",
        "--contact-limits",
        "120..300",
        "--object",
        "triangle",
    ];
    let mut args = vec![
        "atlas",
        "--base-side",
        "1",
        "--grasp-radius",
        "0.3",
        "--l1",
        "0.4..0.8",
        "--l2",
        "0.3..0.5",
        "--grid",
        "3",
        "--phi",
        "20",
        "--csv",
        "-",
    ];
    args.extend(real);
    let out = handsynth(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8(out.stdout).expect("utf-8");
    let mut nonzero = 0;
    for row in csv.lines().skip(1) {
        let v: Vec<&str> = row.split(',').collect();
        let links = format!("{},{}", v[0], v[1]);
        let mut w = vec![
            "workspace",
            "--base-side",
            "1",
            "--grasp-radius",
            "0.3",
            "--links",
            &links,
            "--phi",
            "20",
        ];
        w.extend(real);
        let area = json(&w)["area"].as_f64().expect("area");
        let value: f64 = v[2].parse().expect("a number");
        assert!(
            (value - area).abs() <= 1e-12 * area.max(1.0),
            "{row}: workspace says {area}"
        );
        nonzero += usize::from(value > 0.0);
    }
    assert!(nonzero >= 3, "{csv}");
    let json_answer = {
        let mut a = args[..args.len() - 7].to_vec();
        a.extend(real);
        json(&a)
    };
    assert!(
        json_answer["limits"]
            .as_str()
            .is_some_and(|s| s.contains("joint limits")),
        "{json_answer}"
    );
}
