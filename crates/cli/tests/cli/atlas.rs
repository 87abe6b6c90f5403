//! `handsynth atlas`: the CSV (header, one row a design, full precision, the library's values),
//! the same output whatever the number of threads, the heat map, no temporary file left behind
//! (also after Ctrl-C), and bad input refused with exit code 2 before any work.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use handsynth_workspace::{SymmetricHand, constant_orientation, feasible_orientations, kernel};

/// A fresh, empty folder for one test.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("atlas-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("creates the test folder");
    dir
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("lists the folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn handsynth() -> Command {
    Command::cargo_bin("handsynth").expect("the handsynth binary is built for integration tests")
}

/// The base of every run: L = 1, l3 = 0.3, l1 and l2 from 0.1 to 1.5.
const HAND: [&str; 8] = [
    "atlas",
    "--base-side",
    "1",
    "--grasp-radius",
    "0.3",
    "--l1",
    "0.1..1.5",
    "--l2",
];

/// Runs the atlas with `extra` arguments after `--l2 0.1..1.5`; returns stdout.
fn atlas(extra: &[&str], threads: Option<usize>) -> String {
    let mut cmd = handsynth();
    cmd.args(HAND).arg("0.1..1.5").args(extra);
    if let Some(t) = threads {
        cmd.env("RAYON_NUM_THREADS", t.to_string());
    }
    let out = cmd.output().expect("handsynth runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "atlas {extra:?} failed: {stderr}");
    assert!(stderr.is_empty(), "stderr is not clean: {stderr}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

/// The rows of a CSV after its header, as numbers.
fn rows(csv: &str) -> Vec<[f64; 3]> {
    csv.lines()
        .skip(1)
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .map(|c| c.parse().expect("a number"))
                .collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

/// `v` to at most nine decimals, trailing zeros dropped, as the text writes it.
fn fmt9(v: f64) -> String {
    let s = format!("{v:.9}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

fn hand(l1: f64, l2: f64) -> SymmetricHand {
    SymmetricHand {
        base_side: 1.0,
        l1,
        l2,
        grasp_radius: 0.3,
    }
}

#[test]
fn the_csv_has_a_row_a_design_with_the_librarys_area() {
    let dir = folder("csv");
    let csv = dir.join("a.csv");
    let n = 5;
    atlas(
        &[
            "--grid",
            &n.to_string(),
            "--phi",
            "10",
            "--csv",
            csv.to_str().expect("UTF-8 path"),
        ],
        None,
    );
    let text = std::fs::read_to_string(&csv).expect("the CSV is written");
    assert!(text.starts_with("l1,l2,area\n"), "{text}");
    let rows = rows(&text);
    assert_eq!(rows.len(), n * n);
    // l1 outer, l2 inner, both ascending, ends included.
    let axis: Vec<f64> = (0..n).map(|i| 0.1 + 1.4 * i as f64 / 4.0).collect();
    for (k, [l1, l2, area]) in rows.iter().copied().enumerate() {
        assert!((l1 - axis[k / n]).abs() < 1e-15, "row {k}: l1 {l1}");
        assert!((l2 - axis[k % n]).abs() < 1e-15, "row {k}: l2 {l2}");
        // Full precision: the value read back is the library's value, bit for bit.
        let phi = 10f64.to_radians();
        assert_eq!(area, kernel::symmetric_area(&hand(l1, l2), phi), "row {k}");
        let exact = constant_orientation(&hand(l1, l2).hand().expect("valid"), phi)
            .expect("valid")
            .region
            .area;
        assert!((area - exact).abs() <= 1e-9 * exact.max(1.0), "row {k}");
    }
    assert_eq!(rows[0][..2], [0.1, 0.1]);
    assert_eq!(rows[n * n - 1][..2], [1.5, 1.5]);
    assert!(rows.iter().any(|r| r[2] == 0.0) && rows.iter().any(|r| r[2] > 1.0));
    assert_eq!(names(&dir), ["a.csv"], "no temporary file is left");
}

#[test]
fn the_output_is_the_same_whatever_the_thread_count() {
    let dir = folder("threads");
    let mut csvs = Vec::new();
    let mut bests = Vec::new();
    for threads in [1, 2, 3] {
        let csv = dir.join(format!("t{threads}.csv"));
        let json = atlas(
            &[
                "--grid",
                "37",
                "--csv",
                csv.to_str().expect("UTF-8 path"),
                "--format",
                "json",
            ],
            Some(threads),
        );
        let v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
        assert_eq!(v["threads"], threads);
        bests.push(v["best"].clone());
        csvs.push(std::fs::read(&csv).expect("written"));
    }
    assert!(csvs.windows(2).all(|w| w[0] == w[1]), "CSVs differ");
    assert!(bests.windows(2).all(|w| w[0] == w[1]), "{bests:?}");
    assert_eq!(rows(&String::from_utf8_lossy(&csvs[0])).len(), 37 * 37);
}

#[test]
fn json_and_text_report_the_best_design_and_the_files() {
    let dir = folder("report");
    let csv = dir.join("a.csv");
    let png = dir.join("a.png");
    let svg = dir.join("a.svg");
    let args = [
        "--grid",
        "9",
        "--csv",
        csv.to_str().expect("UTF-8"),
        "--png",
        png.to_str().expect("UTF-8"),
        "--svg",
        svg.to_str().expect("UTF-8"),
    ];
    let json = atlas(&[&args[..], &["--format", "json"]].concat(), None);
    let v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    assert_eq!(v["metric"], "area");
    assert_eq!(v["grid"], 9);
    assert_eq!(v["designs"], 81);
    assert_eq!(v["phi_deg"], 0.0);
    assert_eq!(v["files"]["png"], png.to_str().expect("UTF-8"));
    // The best design is the largest value of the CSV.
    let rows = rows(&std::fs::read_to_string(&csv).expect("written"));
    let max = rows.iter().map(|r| r[2]).fold(0.0, f64::max);
    assert_eq!(v["best"]["value"], max);
    let best = rows.iter().find(|r| r[2] == max).expect("a best row");
    assert_eq!(
        (v["best"]["l1"].clone(), v["best"]["l2"].clone()),
        (best[0].into(), best[1].into())
    );
    assert!(v["designs_per_second"].as_f64().expect("a number") > 0.0);

    let text = atlas(&args, None);
    assert!(text.contains("Grid:   9 × 9 = 81 designs"), "{text}");
    assert!(
        text.contains(&format!("Best:   area = {}\n", fmt9(max)))
            && text.contains(&format!("at l1 = {}, l2 = {}\n", best[0], best[1])),
        "{text}"
    );
    assert!(text.contains("designs/s"), "{text}");
    assert!(
        text.contains(&format!("Wrote:  {} (CSV", csv.display()))
            && text.contains(&format!("{} (heat map, PNG)", png.display())),
        "{text}"
    );
    // Every line but those naming files keeps to 80 columns.
    assert!(
        text.lines()
            .filter(|l| !l.contains(dir.to_str().expect("UTF-8")))
            .all(|l| l.chars().count() <= 80),
        "{text}"
    );

    let bytes = std::fs::read(&png).expect("PNG written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    assert_eq!((be(16), be(20)), (820, 680));
    let svg_text = std::fs::read_to_string(&svg).expect("SVG written");
    assert!(svg_text.starts_with("<svg") && svg_text.contains("data:image/png;base64,"));
    assert!(svg_text.contains("Best design (ringed)"));
    assert_eq!(
        names(&dir),
        ["a.csv", "a.png", "a.svg"],
        "no temporary file is left"
    );
}

#[test]
fn the_orientation_metric_is_the_librarys_total_in_degrees() {
    let dir = folder("orientation");
    let csv = dir.join("o.csv");
    atlas(
        &[
            "--grid",
            "3",
            "--metric",
            "orientation",
            "--csv",
            csv.to_str().expect("UTF-8"),
        ],
        None,
    );
    let text = std::fs::read_to_string(&csv).expect("written");
    assert!(text.starts_with("l1,l2,orientation_deg\n"), "{text}");
    let rows = rows(&text);
    assert_eq!(rows.len(), 9);
    for [l1, l2, deg] in rows {
        let total = feasible_orientations(&hand(l1, l2).hand().expect("valid"))
            .expect("valid")
            .total;
        assert_eq!(deg, total.to_degrees(), "l1 {l1}, l2 {l2}");
    }
}

/// Refused with exit code 2, one line on stderr naming `names`, nothing written.
fn refused(args: &[&str], names_: &[&str]) {
    let dir = folder("refused");
    let out = handsynth()
        .current_dir(&dir)
        .args(args)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}");
    assert!(
        stderr.starts_with("error: ") && stderr.lines().count() == 1,
        "{args:?}: {stderr}"
    );
    for name in names_ {
        assert!(stderr.contains(name), "{args:?}: {stderr} lacks {name}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(names(&dir).is_empty(), "{args:?} wrote {:?}", names(&dir));
}

#[test]
fn bad_input_is_refused_before_any_work() {
    let base = |l1: &'static str, l2: &'static str, grid: &'static str| {
        vec![
            "atlas",
            "--base-side",
            "1",
            "--grasp-radius",
            "0.3",
            "--l1",
            l1,
            "--l2",
            l2,
            "--grid",
            grid,
            "--csv",
            "a.csv",
        ]
    };
    refused(&base("0.1..1.5", "0.1..1.5", "0"), &["--grid", "1 to 4000"]);
    // The far corner of the grid too, not only the first design.
    refused(
        &base("0.1..1e200", "0.1..1.5", "3"),
        &["l1 = 1e200", "1e-100 to 1e100"],
    );
    refused(&base("0.1..1.5", "0.1..1.5", "4001"), &["--grid", "4001"]);
    refused(&base("0.1..1.5", "0.1..1.5", "-3"), &["--grid", "negative"]);
    refused(
        &base("1.5..0.1", "0.1..1.5", "3"),
        &["--l1", "empty range 1.5..0.1"],
    );
    refused(
        &base("0.1..1.5", "-1..1.5", "3"),
        &["--l2", "-1 is negative"],
    );
    refused(
        &base("0.1..x", "0.1..1.5", "3"),
        &["--l1", "'x' is not a number"],
    );
    refused(&base("", "0.1..1.5", "3"), &["--l1", "got nothing"]);
    refused(&base("0.1", "0.1..1.5", "3"), &["--l1", "not a range"]);
    refused(&base("0..1.5", "0.1..1.5", "3"), &["--l1", "positive"]);
    let mut no_folder = base("0.1..1.5", "0.1..1.5", "3");
    *no_folder.last_mut().expect("a path") = "no/such/folder/a.csv";
    refused(&no_folder, &["--csv", "does not exist"]);
    let mut png_folder = base("0.1..1.5", "0.1..1.5", "3");
    png_folder.extend(["--png", "missing/a.png"]);
    refused(&png_folder, &["--png", "does not exist"]);
    let mut same = base("0.1..1.5", "0.1..1.5", "3");
    same.extend(["--png", "a.csv"]);
    refused(&same, &["--png", "same file"]);
    let mut is_dir = base("0.1..1.5", "0.1..1.5", "3");
    *is_dir.last_mut().expect("a path") = ".";
    refused(&is_dir, &["--csv", "folder"]);
    let mut phi = base("0.1..1.5", "0.1..1.5", "3");
    phi.extend(["--metric", "orientation", "--phi", "10"]);
    refused(&phi, &["--phi", "area only"]);
    let mut metric = base("0.1..1.5", "0.1..1.5", "3");
    metric.extend(["--metric", "volume"]);
    refused(&metric, &["--metric", "volume"]);
    let mut side = base("0.1..1.5", "0.1..1.5", "3");
    side[2] = "0";
    refused(&side, &["--base-side", "positive"]);
}

/// Ctrl-C in the middle of a run: exit code 130, and neither the target nor a temporary file.
/// SIGTERM and SIGHUP are handled the same way (issue 12: SIGTERM left a temporary file).
#[cfg(unix)]
#[test]
fn ctrl_c_leaves_no_file() {
    for signal in ["INT", "TERM", "HUP"] {
        let dir = folder(&format!("interrupt-{signal}"));
        let csv = dir.join("big.csv");
        let png = dir.join("big.png");
        let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("handsynth"))
            .args(HAND)
            .args(["0.1..1.5", "--grid", "4000", "--csv"])
            .arg(&csv)
            .arg("--png")
            .arg(&png)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("starts");
        std::thread::sleep(std::time::Duration::from_millis(1500));
        let status = std::process::Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .expect("kill runs");
        assert!(status.success());
        let out = child.wait_with_output().expect("ends");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(130), "SIG{signal}: {stderr}");
        assert!(
            stderr.contains("interrupted: no file written"),
            "SIG{signal}: {stderr}"
        );
        assert!(names(&dir).is_empty(), "SIG{signal} left {:?}", names(&dir));
    }
}

/// Issue 11: an atlas needs no CSV file (a picture alone, or the summary alone), and `--csv -`
/// writes the table to standard output in place of the summary.
#[test]
fn the_table_is_optional_and_can_go_to_standard_output() {
    let dir = folder("optional-csv");
    let args = [
        "atlas",
        "--base-side",
        "1",
        "--grasp-radius",
        "0.3",
        "--l1",
        "0.1..1.5",
        "--l2",
        "0.1..1.5",
        "--grid",
        "3",
    ];
    let out = handsynth()
        .current_dir(&dir)
        .args(args)
        .args(["--svg", "a.svg"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Wrote:  a.svg (heat map, SVG)"), "{text}");
    assert_eq!(names(&dir), ["a.svg"]);
    let out = handsynth()
        .current_dir(&dir)
        .args(args)
        .args(["--csv", "-"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("l1,l2,area\n"), "{text}");
    assert_eq!(text.lines().count(), 10, "{text}");
}

#[test]
fn the_proportions_axes_trade_the_links_split_and_the_palm_at_a_fixed_length() {
    // l1 + l2 = 1, l3 = 0.3; l2/l1 from 0.5 to 2, L/l3 from 1 to 3, a 31 × 31 grid.
    let dir = folder("proportions");
    let csv = dir.join("p.csv");
    let mut cmd = handsynth();
    cmd.args([
        "atlas",
        "--total-length",
        "1",
        "--ratio",
        "0.5..2",
        "--palm",
        "1..3",
        "--grasp-radius",
        "0.3",
        "--grid",
        "31",
        "--format",
        "json",
        "--csv",
    ])
    .arg(&csv);
    let out = cmd.output().expect("runs");
    assert!(out.status.success(), "{out:?}");
    let a: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(a["ratio"], serde_json::json!([0.5, 2.0]));
    assert_eq!(a["palm"], serde_json::json!([1.0, 3.0]));
    assert!(a["base_side"].is_null() && a.get("l1").is_none());
    let text = std::fs::read_to_string(&csv).expect("the CSV");
    assert!(
        text.starts_with("l2_over_l1,palm_over_object,area\n"),
        "{text:.80}"
    );
    // Every row is the library's area of the design it names.
    for [r, p, area] in rows(&text).into_iter().step_by(37) {
        let design = SymmetricHand {
            base_side: p * 0.3,
            l1: 1.0 / (1.0 + r),
            l2: r / (1.0 + r),
            grasp_radius: 0.3,
        };
        assert_eq!(area, kernel::symmetric_area(&design, 0.0), "{r}, {p}");
    }
    // The area at φ = 0 is greatest where the links are equal (4π·l1·l2 at a fixed sum) and
    // the three annuli coincide (L = √3·l3): the best cell is the grid's nearest to both.
    let best = &a["best"];
    let (r, p) = (
        best["l2_over_l1"].as_f64().expect("r"),
        best["palm_over_object"].as_f64().expect("p"),
    );
    assert!(
        (r - 1.0).abs() <= 0.05 && (p - 3f64.sqrt()).abs() <= 0.067,
        "{best}"
    );
    let (l1, l2) = (
        best["l1"].as_f64().expect("l1"),
        best["l2"].as_f64().expect("l2"),
    );
    assert!(
        (l1 + l2 - 1.0).abs() < 1e-12 && (l2 / l1 - r).abs() < 1e-12,
        "{best}"
    );
    // The two kinds of axes do not mix, and each needs all three of its options.
    refused(
        &[
            "atlas",
            "--total-length",
            "1",
            "--l1",
            "0.1..1",
            "--ratio",
            "0.5..2",
            "--palm",
            "1..3",
            "--grasp-radius",
            "0.3",
            "--grid",
            "3",
        ],
        &["two kinds of axes"],
    );
    refused(
        &[
            "atlas",
            "--total-length",
            "1",
            "--ratio",
            "0.5..2",
            "--grasp-radius",
            "0.3",
            "--grid",
            "3",
        ],
        &["missing --palm"],
    );
    refused(
        &[
            "atlas",
            "--total-length",
            "1",
            "--ratio",
            "0..2",
            "--palm",
            "1..3",
            "--grasp-radius",
            "0.3",
            "--grid",
            "3",
        ],
        &["--ratio", "A > 0"],
    );
    refused(
        &[
            "atlas",
            "--total-length",
            "1",
            "--ratio",
            "0.5..2",
            "--palm",
            "1..3",
            "--grasp-radius",
            "0",
            "--grid",
            "3",
        ],
        &["--grasp-radius", "positive l3"],
    );
}
