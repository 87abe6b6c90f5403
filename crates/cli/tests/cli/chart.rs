//! End-to-end runs of `handsynth chart`: the files it writes, what it prints, and the bad input
//! it refuses.

use std::path::{Path, PathBuf};

use crate::common;

use common::handsynth;
use serde_json::Value;

/// A fresh, empty folder for one test.
fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("handsynth-chart-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Runs the command, expects success with nothing on stderr, returns stdout.
fn ok(args: &[&str]) -> String {
    let out = handsynth(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?}: {stderr}");
    assert!(stderr.is_empty(), "{args:?} wrote to stderr: {stderr}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

/// Expects exit code 2, nothing on stdout and one line `error: …` naming every one of `names`.
fn refused(args: &[&str], names: &[&str]) {
    let out = handsynth(args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stdout.is_empty(), "{args:?} printed: {stdout}");
    assert!(
        stderr.starts_with("error: ") && stderr.ends_with('\n') && stderr.lines().count() == 1,
        "{args:?}: not one error line: {stderr}"
    );
    for name in names {
        assert!(stderr.contains(name), "{args:?}: {name:?} not in {stderr}");
    }
}

fn check_svg(path: &Path, title: &str) {
    let text = std::fs::read_to_string(path).expect("svg written");
    assert!(text.starts_with("<svg"), "{}", &text[..80.min(text.len())]);
    assert!(text.contains(title), "no {title:?} in the SVG");
    assert!(text.contains("Legend"));
    // It is a document the rasteriser accepts.
    let png = handsynth_render::svg_to_png(&text).expect("the SVG parses and renders");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

fn check_png(path: &Path) {
    let bytes = std::fs::read(path).expect("png written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    assert_eq!((be(16), be(20)), (960, 640));
}

#[test]
fn the_phi_chart_is_written_whole_and_its_numbers_are_the_criteria() {
    let dir = temp_dir("phi");
    let (svg, png) = (dir.join("phi.svg"), dir.join("phi.png"));
    let (svg_s, png_s) = (svg.display().to_string(), png.display().to_string());
    let design = ["--base-side", "1", "--links", "1.25,0.75"];
    let mut args = vec!["chart"];
    args.extend(design);
    args.extend(["--svg", &svg_s, "--png", &png_s]);
    let text = ok(&args);
    check_svg(&svg, "l3 against φ");
    check_png(&png);
    assert_eq!(
        entries(&dir),
        ["phi.png", "phi.svg"],
        "temporary files left"
    );
    assert!(text.contains(&svg_s) && text.contains(&png_s), "{text}");
    assert!(text.contains("φ = 0, the report's Eq. 24"), "{text}");
    assert!(
        text.contains("designs the report misses: [0.07735, 1.07735]"),
        "{text}"
    );
    assert!(
        text.lines()
            .all(|l| l.chars().count() <= 80 || l.contains(&svg_s) || l.contains(&png_s)),
        "{text}"
    );

    // JSON: the same ranges as `handsynth criteria`.
    args.extend(["--format", "json"]);
    let a: Value = serde_json::from_str(&ok(&args)).expect("JSON");
    let mut criteria = vec!["criteria"];
    criteria.extend(design);
    criteria.extend(["--format", "json"]);
    let c: Value = serde_json::from_str(&ok(&criteria)).expect("JSON");
    assert_eq!(a["chart"], "phi");
    for side in ["phi0", "phipi"] {
        for key in [
            "seed",
            "exact",
            "missed_by_seed",
            "wrongly_admitted_by_seed",
        ] {
            assert_eq!(a[side][key], c[side][key], "{side}.{key}");
        }
    }
    let files = a["files"].as_array().expect("files");
    assert_eq!(files.len(), 2);
    assert_eq!(files[0]["format"], "svg");
    assert_eq!(files[1]["format"], "png");
    assert_eq!(files[1]["path"], png_s.as_str());
    assert_eq!(files[1]["size_px"], serde_json::json!([960, 640]));
    std::fs::remove_dir_all(&dir).expect("clean up");
}

#[test]
fn reach_charts_mark_the_design_on_every_curve() {
    let dir = temp_dir("reach");
    let png = dir.join("sum.png");
    let png_s = png.display().to_string();
    let a: Value = serde_json::from_str(&ok(&[
        "chart",
        "--base-side",
        "1",
        "--links",
        "1.25,0.75",
        "--x",
        "reach",
        "--png",
        &png_s,
        "--format",
        "json",
    ]))
    .expect("JSON");
    check_png(&png);
    assert_eq!(a["chart"], "reach");
    assert_eq!(a["x_axis"], "l1 + l2");
    assert_eq!(a["design_x"], 2.0);
    let curves = a["curves"].as_array().expect("curves");
    let phis: Vec<f64> = curves
        .iter()
        .map(|c| c["phi_deg"].as_f64().expect("φ"))
        .collect();
    assert_eq!(phis, [0.0, 60.0, 90.0, 120.0, 180.0]);
    // φ = 0: l1 + l2 = 2 meets the line l3 = L/√3 + (l1 + l2) (Eq. 24a's top end).
    let k = 1.0 / 3f64.sqrt();
    let meets = curves[0]["design_meets_at_l3"].as_array().expect("list");
    assert_eq!(meets.len(), 1);
    assert!((meets[0].as_f64().expect("l3") - (k + 2.0)).abs() < 1e-12);
    // φ = π: at l3 = (l1 + l2) − L/√3 (Eq. 25's top end).
    let meets = curves[4]["design_meets_at_l3"].as_array().expect("list");
    assert!((meets[0].as_f64().expect("l3") - (2.0 - k)).abs() < 1e-12);
    for c in curves {
        assert!(!c["exact"].as_array().expect("exact").is_empty());
    }

    // The difference chart, custom orientations, SVG only.
    let svg = dir.join("diff.svg");
    let svg_s = svg.display().to_string();
    let text = ok(&[
        "chart",
        "--base-side",
        "1",
        "--links",
        "1.25,0.75",
        "--x",
        "difference",
        "--phis",
        "-45,0,45,180",
        "--svg",
        &svg_s,
    ]);
    check_svg(&svg, "l3 against |l1 − l2|");
    assert!(text.contains("φ = −45°: the design line"), "{text}");
    // |l1 − l2| = 0.5 meets the φ = 0 lines at L/√3 ∓ 0.5 (Eq. 23a's ends).
    assert!(
        text.contains("φ = 0°: the design line meets the curve at l3 = 0.07735, 1.07735"),
        "{text}"
    );
    assert!(
        text.lines()
            .all(|l| l.chars().count() <= 80 || l.contains(&svg_s)),
        "{text}"
    );
    assert_eq!(entries(&dir), ["diff.svg", "sum.png"]);

    // `sum` is another name of `reach`; the table formats work.
    let csv = ok(&[
        "chart",
        "--base-side",
        "1",
        "--links",
        "0.6,0.4",
        "--x",
        "sum",
        "--svg",
        &svg_s,
        "--format",
        "csv",
    ]);
    // One interval a row (issue 11): every curve's ranges, all five default orientations.
    assert!(csv.starts_with("phi_deg,kind,lo,hi\n"), "{csv}");
    let mut phis: Vec<&str> = csv
        .lines()
        .skip(1)
        .filter_map(|l| l.split(',').next())
        .collect();
    phis.dedup();
    assert_eq!(phis, ["0", "60", "90", "120", "180"], "{csv}");
    std::fs::remove_dir_all(&dir).expect("clean up");
}

#[test]
fn bad_input_is_refused_in_one_line_and_nothing_is_written() {
    let dir = temp_dir("bad");
    let svg = dir.join("c.svg").display().to_string();
    let base = ["chart", "--base-side", "1", "--links", "0.6,0.4"];
    let with = |extra: &[&'static str]| -> Vec<String> {
        base.iter().chain(extra).map(|s| (*s).to_owned()).collect()
    };
    let run = |args: Vec<String>, names: &[&str]| {
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(&refs, names);
    };

    // No output file.
    run(with(&[]), &["--svg", "--png"]);
    // A bad axis.
    let mut a = with(&["--x", "theta", "--svg"]);
    a.push(svg.clone());
    run(a, &["theta", "--x"]);
    // Negative, zero and too many links; a bad base side.
    for (links, names) in [
        ("-0.6,0.4", &["-0.6", "--links"][..]),
        ("0.6,0", &["--links"][..]),
        ("0.6,0.4,0.2", &["--links", "two lengths"][..]),
    ] {
        run(
            vec![
                "chart".into(),
                "--base-side".into(),
                "1".into(),
                "--links".into(),
                links.into(),
                "--svg".into(),
                svg.clone(),
            ],
            names,
        );
    }
    run(
        vec![
            "chart".into(),
            "--base-side".into(),
            "0".into(),
            "--links".into(),
            "0.6,0.4".into(),
            "--svg".into(),
            svg.clone(),
        ],
        &["--base-side"],
    );
    // --phis on a φ chart, too many, not a number.
    let mut a = with(&["--phis", "0,90", "--svg"]);
    a.push(svg.clone());
    run(a, &["--phis", "--x reach"]);
    let mut a = with(&[
        "--x",
        "reach",
        "--phis",
        "0,1,2,3,4,5,6,7,8,9,10,11,12",
        "--svg",
    ]);
    a.push(svg.clone());
    run(a, &["--phis", "at most 12"]);
    let mut a = with(&["--x", "reach", "--phis", "0,ninety", "--svg"]);
    a.push(svg.clone());
    run(a, &["ninety", "--phis"]);
    // A folder that does not exist: refused before anything is written, the SVG included.
    let missing = dir
        .join("no-such-folder")
        .join("c.png")
        .display()
        .to_string();
    let mut a = with(&["--svg"]);
    a.extend([svg.clone(), "--png".into(), missing.clone()]);
    run(a, &["--png", "does not exist"]);
    assert!(entries(&dir).is_empty(), "{:?}", entries(&dir));
    std::fs::remove_dir_all(&dir).expect("clean up");
}
