//! `handsynth report`, end to end: one self-contained, well-formed HTML page with every
//! section of the research report and every difference from its printed tables; the Markdown
//! form with the SVG files it links to; bad input refused in one line, leaving no file behind.

use crate::common;

use std::path::{Path, PathBuf};

use common::handsynth;
use handsynth_synthesis::paper;

/// The headings the page must have, one a section of the research report.
const SECTIONS: [&str; 15] = [
    "About this page",
    "Table 1. Contact geometry and degree of freedom",
    "Constraint conditions and the two examples",
    "Table 2. Structures for F = 3, n = 3",
    "Table 3. Structures for F = 6, n = 4",
    "Table 4. Admissible structures of multi-finger hands, 3 ≤ F ≤ 6, 3 ≤ n ≤ 6",
    "Real hands through the report's conditions",
    "The admissible set in closed form",
    "Workspace of the three-fingered planar hand (Fig. 2)",
    "Orientation workspace",
    "Beyond the report: real fingers (joint limits and the object's shape)",
    "Design charts: the report's Eq. 20, 24 and 25 beside the exact sets",
    "Choosing the dimensions",
    "Counterexamples to the report's workspace criteria",
    "Conclusions, recomputed",
];

/// A fresh, empty folder for one test, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!(
            "handsynth-report-test-{}-{name}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        TempDir(dir)
    }

    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("readable folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Runs the command, which must succeed, and returns its one line of stdout.
fn run_ok(args: &[&str]) -> String {
    let out = handsynth(args);
    assert!(out.status.success(), "{args:?}: {out:?}");
    let stdout = String::from_utf8(out.stdout).expect("UTF-8");
    assert_eq!(stdout.lines().count(), 1, "one line: {stdout}");
    stdout
}

/// Escaped as the page escapes text.
fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

fn tuple(joints: &[u32]) -> String {
    format!(
        "({})",
        joints
            .iter()
            .map(u32::to_string)
            .collect::<Vec<_>>()
            .join(",")
    )
}

/// `text` without the SVG namespace declarations, the only URLs the page may hold.
fn without_namespaces(text: &str) -> String {
    text.replace("xmlns=\"http://www.w3.org/2000/svg\"", "")
        .replace("xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "")
}

fn parse(text: &str) -> roxmltree::Document<'_> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    roxmltree::Document::parse_with_options(text, options)
        .unwrap_or_else(|e| panic!("not well-formed: {e}"))
}

#[test]
fn html_report_is_one_self_contained_page_with_every_section_and_difference() {
    let tmp = TempDir::new("html");
    let out_dir = tmp.path().join("nested").join("report");
    let out = out_dir.to_str().expect("UTF-8 path");
    let line = run_ok(&["report", "--out", out]);
    let page_path = out_dir.join("index.html");
    assert!(
        line == format!(
            "wrote {} (15 sections, 11 pictures inline): open it in a browser\n",
            page_path.display()
        ),
        "{line}"
    );
    assert_eq!(files_in(&out_dir), ["index.html"], "one file, no leftovers");

    let page = std::fs::read_to_string(&page_path).expect("the page");
    assert!(page.starts_with("<!DOCTYPE html>"));
    // Nothing fetched: no URL but the SVG namespace, no script, no external style or image.
    let bare = without_namespaces(&page);
    for banned in [
        "http://", "https://", "<script", "<link", "<img", "src=", "@import",
    ] {
        assert!(!bare.contains(banned), "the page holds {banned:?}");
    }

    // Well-formed as a whole, every inline picture too; ids unique across the page.
    let doc = parse(&page);
    let headings: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("h2"))
        .map(|n| n.text().unwrap_or_default().to_owned())
        .collect();
    assert_eq!(headings, SECTIONS);
    let svgs: Vec<_> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "svg")
        .collect();
    assert_eq!(
        svgs.len(),
        11,
        "4 workspaces, profile, the real hand, 3 charts, the optimisation, counterexample"
    );
    for svg in &svgs {
        assert_eq!(
            svg.tag_name().namespace(),
            Some("http://www.w3.org/2000/svg")
        );
        assert!(
            svg.parent_element()
                .is_some_and(|p| p.has_tag_name("figure"))
        );
    }
    let mut ids: Vec<&str> = doc
        .descendants()
        .filter_map(|n| n.attribute("id"))
        .collect();
    let total = ids.len();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), total, "an id is used twice");
    for reference in page.split("url(#").skip(1) {
        let id = reference.split(')').next().unwrap_or_default();
        assert!(ids.contains(&id), "url(#{id}) points nowhere");
    }

    // Every difference from the report's printed tables, with its reason, highlighted.
    let check = paper::check_all();
    assert!(check.differences().count() > 0);
    for d in check.differences() {
        let item = doc
            .descendants()
            .filter(|n| n.has_tag_name("li"))
            .find(|n| {
                let text = n.text().unwrap_or_default();
                text.contains(&tuple(&d.joints))
                    && text.contains(&d.reason)
                    && text.contains(&format!(
                        "F = {}, n = {}, f = {}",
                        d.mobility, d.fingers, d.contact_dof
                    ))
            })
            .unwrap_or_else(|| panic!("difference not on the page: {d:?}"));
        assert_eq!(item.attribute("class"), Some("diff"), "{d:?}");
    }
    for i in &check.inconsistencies {
        assert!(
            page.contains(&format!(
                "{} is listed in Table {} and absent from Table {}",
                tuple(&i.joints),
                i.listed_in,
                i.absent_from
            )),
            "{i:?}"
        );
    }
    assert!(page.contains(&html_escape(handsynth_workspace::criteria::EQ19A_TYPO)));
    // The counterexample to Eq. 23a (ARCHITECTURE.md), and the survey counts.
    assert!(page.contains("L = 1, l1 = 1.25, l2 = 0.75, l3 = 1/√3 + 0.1"));
    assert!(page.contains("area 10.48"));
    assert!(
        page.contains("<td class=\"diff\">23660</td>"),
        "highlighted count"
    );
}

#[test]
fn markdown_report_writes_the_svg_files_it_links_to() {
    let tmp = TempDir::new("md");
    let out = tmp.path().to_str().expect("UTF-8 path");
    let line = run_ok(&["report", "--out", out, "--format", "md"]);
    assert!(
        line.contains("index.md and 11 SVG files beside it"),
        "{line}"
    );
    let text = std::fs::read_to_string(tmp.path().join("index.md")).expect("index.md");
    for s in SECTIONS {
        let heading = format!("## {}", s.replace('|', "\\|"));
        assert!(text.contains(&heading), "no heading {heading:?}");
    }
    let links: Vec<&str> = text
        .split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .filter(|target| target.ends_with(".svg"))
        .collect();
    assert_eq!(links.len(), 11, "{links:?}");
    let mut expected: Vec<String> = links.iter().map(|l| (*l).to_owned()).collect();
    expected.push("index.md".to_owned());
    expected.sort();
    assert_eq!(
        files_in(tmp.path()),
        expected,
        "the linked files and the page"
    );
    for link in links {
        assert!(!link.contains('/'), "relative, beside the page: {link}");
        let svg = std::fs::read_to_string(tmp.path().join(link)).expect("linked file");
        let doc = parse(&svg);
        assert_eq!(doc.root_element().tag_name().name(), "svg", "{link}");
    }
    assert!(!without_namespaces(&text).contains("http"));
}

#[test]
fn a_hand_file_gets_the_sections_that_apply_to_it() {
    let tmp = TempDir::new("handfile");
    let hand = tmp.path().join("hand.toml");
    std::fs::write(
        &hand,
        "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [-0.2, 0.0]\n\
         [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.2, 0.0]\n",
    )
    .expect("hand file");
    let out_dir = tmp.path().join("out");
    run_ok(&[
        "report",
        "--hand",
        hand.to_str().expect("UTF-8"),
        "--out",
        out_dir.to_str().expect("UTF-8"),
    ]);
    let page = std::fs::read_to_string(out_dir.join("index.html")).expect("the page");
    parse(&page);
    assert!(page.contains("hand from"));
    assert!(page.contains("the hand from the file is not one"));
}

/// Issue 11: a hand of four fingers is worded as one, not as the report's three-fingered hand.
#[test]
fn a_four_finger_hand_is_worded_for_its_fingers() {
    let tmp = TempDir::new("four");
    let hand = tmp.path().join("four.toml");
    let finger = |x: f64, y: f64, cx: f64, cy: f64| {
        format!(
            "[[finger]]\nbase = [{x:?}, {y:?}]\nlinks = [0.6, 0.4]\ncontact = [{cx:?}, {cy:?}]\n"
        )
    };
    let text = [
        finger(0.0, 0.0, -0.1, -0.1),
        finger(1.0, 0.0, 0.1, -0.1),
        finger(1.0, 1.0, 0.1, 0.1),
        finger(0.0, 1.0, -0.1, 0.1),
    ]
    .concat();
    std::fs::write(&hand, text).expect("hand file");
    let out_dir = tmp.path().join("out");
    run_ok(&[
        "report",
        "--hand",
        hand.to_str().expect("UTF-8"),
        "--out",
        out_dir.to_str().expect("UTF-8"),
    ]);
    let page = std::fs::read_to_string(out_dir.join("index.html")).expect("the page");
    parse(&page);
    assert!(
        page.contains("Workspace of the four-fingered planar hand"),
        "{page}"
    );
    assert!(page.contains("intersection of the four annuli"));
    assert!(!page.contains("Workspace of the three-fingered"));
}

/// Refused as bad input: exit code 2, one line on stderr naming `name`, nothing on stdout.
fn assert_refused(args: &[&str], name: &str) {
    let out = handsynth(args);
    let stderr = String::from_utf8(out.stderr).expect("UTF-8");
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}");
    assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    assert!(
        stderr.starts_with("error: ") && stderr.contains(name),
        "{args:?}: {stderr}"
    );
}

#[test]
fn bad_input_is_refused_in_one_line_and_writes_nothing() {
    let tmp = TempDir::new("bad");
    let fresh = tmp.path().join("fresh");
    let fresh_s = fresh.to_str().expect("UTF-8");
    assert_refused(&["report", "--out", fresh_s, "--links", "0.6"], "--links");
    assert_refused(&["report", "--out", fresh_s, "--links", "0.6,x"], "--links");
    assert_refused(
        &["report", "--out", fresh_s, "--grasp-radius", "-1"],
        "--grasp-radius",
    );
    assert_refused(
        &["report", "--out", fresh_s, "--format", "json"],
        "--format",
    );
    assert_refused(&["report", "--out", fresh_s, "--format", "csv"], "--format");
    assert!(!fresh.exists(), "a refused run creates nothing");

    // A folder that cannot be made: its parent is a file.
    let file = tmp.path().join("a-file");
    std::fs::write(&file, "x").expect("file");
    let under = file.join("report");
    assert_refused(
        &["report", "--out", under.to_str().expect("UTF-8")],
        "--out",
    );
    assert_refused(&["report", "--out", file.to_str().expect("UTF-8")], "--out");
    assert_eq!(std::fs::read_to_string(&file).expect("file"), "x");

    // A page from an earlier run is left whole when a later run is refused.
    let kept = tmp.path().join("kept");
    std::fs::create_dir_all(&kept).expect("dir");
    std::fs::write(kept.join("index.html"), "earlier").expect("page");
    let kept_s = kept.to_str().expect("UTF-8");
    assert_refused(
        &["report", "--out", kept_s, "--base-side", "0"],
        "--base-side",
    );
    assert_eq!(files_in(&kept), ["index.html"]);
    assert_eq!(
        std::fs::read_to_string(kept.join("index.html")).expect("page"),
        "earlier"
    );
}
