//! The workspace pictures parse as SVG, carry what a reader needs, and rasterise.

use handsynth_render::{svg_to_png, workspace_svg};
use handsynth_workspace::{
    Outcome, PlanarFinger, PlanarHand, SymmetricHand, Workspace, constant_orientation,
};
use resvg::usvg;

/// The report's counter-example: the seed's Eq. 23a calls it infeasible, the exact region has
/// area ≈ 10.5.
fn symmetric() -> (PlanarHand, Workspace) {
    let hand = SymmetricHand {
        base_side: 1.0,
        l1: 1.25,
        l2: 0.75,
        grasp_radius: 0.6774,
    }
    .hand()
    .expect("valid hand");
    let ws = constant_orientation(&hand, 0.0).expect("valid φ");
    (hand, ws)
}

fn two_fingers(gap: f64) -> (PlanarHand, Workspace) {
    let finger = |x: f64| PlanarFinger {
        base: [x, 0.0],
        links: vec![0.6, 0.4],
        contact: [0.0, 0.0],
        ..Default::default()
    };
    let hand = PlanarHand {
        object: None,
        fingers: vec![finger(0.0), finger(gap)],
    };
    let ws = constant_orientation(&hand, 0.0).expect("valid φ");
    (hand, ws)
}

/// Outer circles of radius 1 two apart: they touch at one point.
fn point_case() -> (PlanarHand, Workspace) {
    two_fingers(2.0)
}

/// Outer circles of radius 1 three apart: nothing in common.
fn empty_case() -> (PlanarHand, Workspace) {
    two_fingers(3.0)
}

fn parses(svg: &str) {
    let tree = usvg::Tree::from_str(svg, &usvg::Options::default()).expect("valid SVG");
    assert!(tree.size().width() > 0.0 && tree.size().height() > 0.0);
}

fn png_size(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let be = |i: usize| u32::from_be_bytes([png[i], png[i + 1], png[i + 2], png[i + 3]]);
    (be(16), be(20))
}

#[test]
fn region_picture_has_title_legend_and_arcs() {
    let (hand, ws) = symmetric();
    assert_eq!(ws.outcome, Outcome::Region);
    let svg = workspace_svg(&hand, &ws, "Symmetric hand <L = 1> & φ = 0°");
    parses(&svg);
    assert!(svg.contains("Symmetric hand &lt;L = 1&gt; &amp; φ = 0°"));
    for label in [
        "Legend",
        "workspace of P",
        "outer circle",
        "inner circle",
        "finger",
        "object",
        "E1",
        "E3",
        "C2",
        "B1",
        "area = 10.",
        "scale:",
    ] {
        assert!(svg.contains(label), "missing {label:?}");
    }
    let path = svg
        .lines()
        .find(|l| l.starts_with("<path d=\"M"))
        .expect("a region path");
    assert!(path.contains(" A"), "the region is drawn with arcs: {path}");
    assert!(svg.contains("DejaVu Sans, Arial"));
}

#[test]
fn point_and_empty_pictures_say_so() {
    let (hand, ws) = point_case();
    assert_eq!(ws.outcome, Outcome::Point);
    let svg = workspace_svg(&hand, &ws, "touching");
    parses(&svg);
    assert!(svg.contains("workspace: one point") && svg.contains("a single point"));

    let (hand, ws) = empty_case();
    assert_eq!(ws.outcome, Outcome::Empty);
    let svg = workspace_svg(&hand, &ws, "too far apart");
    parses(&svg);
    assert!(svg.contains("workspace empty"));
    assert!(svg.contains("ruled out by fingers 1, 2"));
    assert!(svg.contains("outer circles"), "the reason is shown");
}

/// Rasterising (and PNG encoding) is slow in unoptimised test builds, so one PNG is made; the
/// other outcomes' documents are checked for the same size.
#[test]
fn png_has_the_pictures_size() {
    let (hand, ws) = symmetric();
    let png = svg_to_png(&workspace_svg(&hand, &ws, "size")).expect("renders");
    assert_eq!(png_size(&png), (800, 640));
    for (hand, ws) in [point_case(), empty_case()] {
        let svg = workspace_svg(&hand, &ws, "size");
        let tree = usvg::Tree::from_str(&svg, &usvg::Options::default()).expect("valid SVG");
        assert_eq!((tree.size().width(), tree.size().height()), (800.0, 640.0));
    }
}

#[test]
fn odd_input_gives_valid_svg() {
    let (hand, mut ws) = symmetric();
    ws.annuli[0].center.x = f64::NAN;
    ws.annuli[1].outer = f64::INFINITY;
    ws.region.arcs[0].sweep = f64::NAN;
    if let Some(w) = ws.witness.as_mut() {
        w.fingers[0].finger = 99;
    }
    let title = "\u{0}bad\u{7} <title> ".repeat(40);
    let svg = workspace_svg(&hand, &ws, &title);
    parses(&svg);
    assert!(!svg.contains("NaN") && !svg.contains("inf"));
    let empty = PlanarHand {
        object: None,
        fingers: vec![],
    };
    let svg = workspace_svg(&empty, &ws, "");
    parses(&svg);
}

/// The `id`s a document defines, and the ids its `url(#…)` and `href="#…"` refer to.
fn ids_and_references(svg: &str) -> (Vec<String>, Vec<String>) {
    let after = |marker: &str, end: char| -> Vec<String> {
        svg.split(marker)
            .skip(1)
            .filter_map(|rest| rest.split(end).next())
            .map(str::to_owned)
            .collect()
    };
    let ids = after(" id=\"", '"');
    let mut refs = after("url(#", ')');
    refs.extend(after("href=\"#", '"'));
    (ids, refs)
}

/// Every picture drawn twice with different id prefixes: the two documents share no id, every
/// reference points at an id of its own document, and the default options give the document
/// of the function without `_with`.
#[test]
fn pictures_with_different_id_prefixes_share_no_id() {
    use handsynth_render::{
        HeatMap, ReachAxis, SvgOptions, heatmap_svg, heatmap_svg_with, phi_chart_svg,
        phi_chart_svg_with, profile_svg, profile_svg_with, reach_chart_svg, reach_chart_svg_with,
        total_workspace_svg, total_workspace_svg_with, workspace_svg_with,
    };
    let (hand, ws) = symmetric();
    let total = handsynth_workspace::total_orientation(&hand, 0.0, 0.3).expect("valid range");
    let values = [0.0, 1.0, 2.0, 3.0];
    let map = HeatMap {
        values: &values,
        columns: 2,
        rows: 2,
        x_range: [0.1, 1.5],
        y_range: [0.2, 1.0],
        x_label: "l1",
        y_label: "l2",
        metric_label: "area",
        zero_label: Some("empty workspace"),
        best: Some([1.5, 1.0, 3.0]),
        best_note: "",
        title: "atlas",
        subtitle: "",
    };
    let profile = [(-180.0, 0.5), (0.0, 1.0), (180.0, 0.5)];
    let draw = |options: &SvgOptions| {
        vec![
            workspace_svg_with(&hand, &ws, "w", options),
            total_workspace_svg_with(&hand, &total, "t", options),
            phi_chart_svg_with(1.0, 1.25, 0.75, "phi", options),
            reach_chart_svg_with(
                1.0,
                &[0.0, 1.0],
                ReachAxis::Sum,
                Some([1.25, 0.75]),
                "r",
                options,
            ),
            heatmap_svg_with(&map, options),
            profile_svg_with(&profile, &[[-90.0, 90.0]], "p", options),
        ]
    };
    let defaults = vec![
        workspace_svg(&hand, &ws, "w"),
        total_workspace_svg(&hand, &total, "t"),
        phi_chart_svg(1.0, 1.25, 0.75, "phi"),
        reach_chart_svg(1.0, &[0.0, 1.0], ReachAxis::Sum, Some([1.25, 0.75]), "r"),
        heatmap_svg(&map),
        profile_svg(&profile, &[[-90.0, 90.0]], "p"),
    ];
    assert_eq!(draw(&SvgOptions::default()), defaults);

    let first = draw(&SvgOptions::with_id_prefix("fig1"));
    let second = draw(&SvgOptions::with_id_prefix("fig2"));
    let mut all_first = Vec::new();
    let mut all_second = Vec::new();
    for (a, b) in first.iter().zip(&second) {
        parses(a);
        for (svg, prefix, all) in [(a, "fig1-", &mut all_first), (b, "fig2-", &mut all_second)] {
            let (ids, refs) = ids_and_references(svg);
            for id in &ids {
                assert!(
                    id.starts_with(prefix),
                    "{id} in a picture prefixed {prefix}"
                );
            }
            for r in &refs {
                assert!(ids.contains(r), "#{r} refers to no id of its document");
            }
            all.extend(ids);
        }
    }
    // The pictures that have ids (the plot's clip path, the hatch, the colour bar).
    assert!(all_first.len() >= 6, "{all_first:?}");
    for id in &all_first {
        assert!(!all_second.contains(id), "{id} is in both");
    }
}
