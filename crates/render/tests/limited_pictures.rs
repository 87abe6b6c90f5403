//! The workspace picture of a hand with limits or an object (issue 13, item 4): the pose in
//! the interference check's elbow modes, the object's outline, the limits as sectors, the elbow
//! modes labelled, the collisions marked and said, and a zoomed inset for a tiny region; and
//! the picture of a hand with neither unchanged.

use handsynth_render::{SvgOptions, total_workspace_svg, workspace_svg, workspace_svg_with};
use handsynth_workspace::object::ObjectShape;
use handsynth_workspace::{
    Outcome, PlanarFinger, PlanarHand, SymmetricHand, Workspace, constant_orientation,
    total_orientation,
};
use resvg::usvg;

fn parses(svg: &str) {
    usvg::Tree::from_str(svg, &usvg::Options::default()).expect("valid SVG");
    assert!(
        !svg.contains("NaN") && !svg.contains("inf"),
        "non-finite numbers"
    );
}

/// `examples/limited-hand.toml`: three two-link fingers with human-like limits holding a small
/// triangle, written out here so that the test does not move with the example.
fn limited_hand(outline: bool) -> PlanarHand {
    let finger = |base: [f64; 2], contact: [f64; 2], joints: [[f64; 2]; 2]| PlanarFinger {
        base,
        links: vec![0.6, 0.45],
        contact,
        joint_limits_deg: Some(joints.to_vec()),
        ..Default::default()
    };
    let mut third = finger([0.5, 0.87], [0.0, 0.17], [[190.0, 350.0], [-30.0, 120.0]]);
    third.contact_limits_deg = Some([30.0, 150.0]);
    PlanarHand {
        fingers: vec![
            finger([0.0, 0.0], [-0.15, -0.09], [[0.0, 110.0], [0.0, 120.0]]),
            finger([1.0, 0.0], [0.15, -0.09], [[70.0, 180.0], [-120.0, 0.0]]),
            third,
        ],
        object: outline.then(|| ObjectShape {
            outline: vec![[-0.15, -0.09], [0.15, -0.09], [0.0, 0.17]],
        }),
    }
}

/// At φ = 120° the limited hand has a small region (area ≈ 0.0067, under 1 % of the plot).
fn limited_case(outline: bool) -> (PlanarHand, Workspace) {
    let hand = limited_hand(outline);
    let ws = constant_orientation(&hand, 120f64.to_radians()).expect("valid φ");
    assert_eq!(ws.outcome, Outcome::Region);
    assert!(ws.limited);
    (hand, ws)
}

/// The report's symmetric hand (its region of area ≈ 10.5 fills much of the plot), each elbow
/// limited to `θ2 ∈ [0°, 180°]`: elbow b, which reaches every point the free finger does.
fn large_limited_case() -> (PlanarHand, Workspace) {
    let mut hand = symmetric_hand();
    for f in &mut hand.fingers {
        f.joint_limits_deg = Some(vec![[-180.0, 180.0], [0.0, 180.0]]);
    }
    let ws = constant_orientation(&hand, 0.0).expect("valid φ");
    assert_eq!(ws.outcome, Outcome::Region);
    assert!(ws.limited);
    (hand, ws)
}

fn symmetric_hand() -> PlanarHand {
    SymmetricHand {
        base_side: 1.0,
        l1: 1.25,
        l2: 0.75,
        grasp_radius: 0.6774,
    }
    .hand()
    .expect("valid hand")
}

/// Three fingers whose reach (0.6 about each base, bases a unit triangle apart, circumradius
/// 0.577) barely overlaps, with an elbow limit that keeps every point reachable.
fn tiny_limited_case() -> (PlanarHand, Workspace) {
    let mut hand = SymmetricHand {
        base_side: 1.0,
        l1: 0.35,
        l2: 0.25,
        grasp_radius: 0.02,
    }
    .hand()
    .expect("valid hand");
    for f in &mut hand.fingers {
        f.joint_limits_deg = Some(vec![[-180.0, 180.0], [0.0, 180.0]]);
    }
    let ws = constant_orientation(&hand, 0.0).expect("valid φ");
    assert_eq!(ws.outcome, Outcome::Region);
    (hand, ws)
}

fn count(svg: &str, class: &str) -> usize {
    svg.matches(&format!(r#"class="{class}""#)).count()
}

/// The lines of `svg` that carry `class`.
fn lines_of<'a>(svg: &'a str, class: &str) -> Vec<&'a str> {
    let marker = format!(r#"class="{class}""#);
    svg.lines().filter(|l| l.contains(&marker)).collect()
}

/// The text content of a `<text …>content</text>` line.
fn text_of(line: &str) -> &str {
    let start = line.find('>').map_or(0, |i| i + 1);
    let end = line.rfind("</text>").unwrap_or(line.len());
    &line[start..end]
}

/// A number attribute `name="…"` of an element line.
fn attr(line: &str, name: &str) -> f64 {
    let key = format!(r#" {name}=""#);
    let start = line.find(&key).expect("the attribute") + key.len();
    let rest = &line[start..];
    rest[..rest.find('"').expect("closed")]
        .parse()
        .expect("a number")
}

#[test]
fn a_limited_hand_with_an_outline_shows_outline_sectors_modes_and_collisions() {
    let (hand, ws) = limited_case(true);
    let svg = workspace_svg(&hand, &ws, "limited, with an outline");
    parses(&svg);

    // The outline, a closed polygon of its three vertices (the legend's sample is the other).
    let outlines = lines_of(&svg, "object-outline");
    assert_eq!(outlines.len(), 2, "{outlines:?}");
    let plot = outlines[0];
    assert!(plot.starts_with("<polygon points=\""), "{plot}");
    let points = plot.split('"').nth(1).expect("points");
    assert_eq!(points.split(' ').count(), 3, "{plot}");

    // Every joint here is limited (the outline limits each contact): three sectors a finger.
    assert_eq!(count(&svg, "limit-sector"), 9, "sectors");
    assert!(svg.contains("joint limits (allowed)"));

    // The elbow modes: one letter a finger, the interference check's choice.
    let interference = ws
        .witness
        .as_ref()
        .and_then(|w| w.interference.as_ref())
        .expect("interference is checked for a hand with limits");
    let letters: Vec<&str> = lines_of(&svg, "elbow-mode")
        .into_iter()
        .map(text_of)
        .collect();
    let expected: Vec<&str> = interference
        .modes
        .iter()
        .map(|&m| if m == 0 { "a" } else { "b" })
        .collect();
    assert_eq!(letters, expected);
    assert!(svg.contains("a: θ2 ≤ 0,  b: θ2 ≥ 0"), "the convention said");

    // The collisions: each link in one marked, and said in the panel.
    let n = interference.collisions.len();
    assert!(n > 0, "this pose collides: {interference:?}");
    let mut links: Vec<(usize, usize)> = Vec::new();
    for c in &interference.collisions {
        links.push((c.link.finger, c.link.link));
        if let handsynth_workspace::interference::Obstacle::Link(l) = c.with {
            links.push((l.finger, l.link));
        }
    }
    links.sort_unstable();
    links.dedup();
    // The marks, and the legend's sample.
    assert_eq!(count(&svg, "collision"), links.len() + 1);
    assert!(svg.contains(&format!("{n} collision")), "the count said");
    assert!(svg.contains("(checked at the pose shown, not") && svg.contains("over the region)"));
    if let Some(s) = &interference.search {
        let said = if s.found {
            "the deepest pose collides".to_owned()
        } else {
            format!("no free pose in {} point", s.points)
        };
        assert!(svg.contains(&said), "the search said: {said}");
    }
}

/// Without an outline, the object is the polygon of the contacts as before, and only the
/// limited joints get a sector (fingers 1 and 2: θ1 and θ2; finger 3 also ψ).
#[test]
fn a_limited_hand_without_an_outline_keeps_the_contact_polygon() {
    let (hand, ws) = limited_case(false);
    let svg = workspace_svg(&hand, &ws, "limited");
    parses(&svg);
    assert_eq!(count(&svg, "object-outline"), 0);
    assert!(svg.contains("object, contacts Bi"));
    assert_eq!(count(&svg, "limit-sector"), 2 + 2 + 3);
    assert_eq!(count(&svg, "elbow-mode"), 3);
}

/// The modes drawn are the interference check's when it gives them, not the first within the
/// limits: flipping them flips the letters (and the pose).
#[test]
fn the_pose_follows_the_interference_modes() {
    let (hand, mut ws) = limited_case(false);
    let before = workspace_svg(&hand, &ws, "modes");
    let i = ws
        .witness
        .as_mut()
        .and_then(|w| w.interference.as_mut())
        .expect("interference");
    for m in &mut i.modes {
        *m = 1 - *m;
    }
    let flipped: Vec<&str> = i
        .modes
        .iter()
        .map(|&m| if m == 0 { "a" } else { "b" })
        .collect();
    let after = workspace_svg(&hand, &ws, "modes");
    parses(&after);
    let letters: Vec<&str> = lines_of(&after, "elbow-mode")
        .into_iter()
        .map(text_of)
        .collect();
    assert_eq!(letters, flipped);
    assert_ne!(before, after);
}

/// The inset of the tiny region: a box that covers neither the region's mark nor leaves the
/// plot, with its zoom and scale; none for a region that fills the plot.
#[test]
fn a_tiny_region_gets_an_inset_and_a_large_one_does_not() {
    for (name, (hand, ws)) in [
        ("limited", limited_case(true)),
        ("tiny", tiny_limited_case()),
    ] {
        let svg = workspace_svg(&hand, &ws, name);
        parses(&svg);
        let inset = lines_of(&svg, "zoom-inset");
        assert_eq!(inset.len(), 1, "{name}: one inset");
        let (x, y, w, h) = (
            attr(inset[0], "x"),
            attr(inset[0], "y"),
            attr(inset[0], "width"),
            attr(inset[0], "height"),
        );
        // Inside the plot (64..580 both ways).
        assert!(
            x >= 64.0 && y >= 60.0 && x + w <= 580.0 && y + h <= 576.0,
            "{name}"
        );
        let mark = lines_of(&svg, "zoom-mark")
            .into_iter()
            .find(|l| l.starts_with("<rect"))
            .expect("the mark");
        let (mx, my) = (attr(mark, "x"), attr(mark, "y"));
        let (mw, mh) = (attr(mark, "width"), attr(mark, "height"));
        let apart = mx + mw < x || x + w < mx || my + mh < y || y + h < my;
        assert!(apart, "{name}: the inset covers the region");
        assert!(svg.contains("zoom ×"), "{name}: the zoom said");
        // The inset's own clip path.
        assert!(svg.contains(r#"<clipPath id="zoom-inset">"#), "{name}");
    }
    let (hand, ws) = large_limited_case();
    let svg = workspace_svg(&hand, &ws, "large");
    parses(&svg);
    assert!(ws.region.area > 5.0, "the region fills the plot");
    assert_eq!(count(&svg, "zoom-inset"), 0);
    assert_eq!(count(&svg, "zoom-mark"), 0);
    // Its limits still drawn: θ2 at each elbow (θ1's is a full turn: no limit).
    assert_eq!(count(&svg, "limit-sector"), 3);
}

/// Ids with a prefix: the inset's clip path takes it like the plot's.
#[test]
fn the_inset_clip_path_takes_the_id_prefix() {
    let (hand, ws) = limited_case(true);
    let svg = workspace_svg_with(&hand, &ws, "ids", &SvgOptions::with_id_prefix("fig3"));
    parses(&svg);
    assert!(svg.contains(r#"<clipPath id="fig3-zoom-inset">"#));
    assert!(svg.contains(r#"clip-path="url(#fig3-zoom-inset)""#));
}

/// A hand without limits or an object is drawn byte for byte as before this picture learnt
/// them: the document of the report's symmetric hand at φ = 0 is the one kept in
/// `tests/golden/` (made before the change), and no picture of such a hand has an element of
/// the new kinds (the new elements carry a `class`; the old ones none).
///
/// If the picture of every hand is changed on purpose, write the new document there
/// (`workspace_svg(&hand, &ws, "t")`) and say why in the commit.
#[test]
fn a_hand_without_limits_is_drawn_as_before() {
    let hand = symmetric_hand();
    let ws = constant_orientation(&hand, 0.0).expect("valid φ");
    assert!(!ws.limited);
    let golden = include_str!("golden/symmetric-phi0.svg");
    assert!(
        workspace_svg(&hand, &ws, "t") == golden,
        "the symmetric hand's picture changed (see this test's page)"
    );

    let finger = |x: f64| PlanarFinger {
        base: [x, 0.0],
        links: vec![0.6, 0.4],
        contact: [0.0, 0.0],
        ..Default::default()
    };
    let two = |gap: f64| PlanarHand {
        object: None,
        fingers: vec![finger(0.0), finger(gap)],
    };
    let tiny = SymmetricHand {
        base_side: 1.0,
        l1: 0.35,
        l2: 0.25,
        grasp_radius: 0.02,
    }
    .hand()
    .expect("valid hand");
    let mut pictures = Vec::new();
    for phi in [0.0, 0.8, 2.1] {
        pictures.push(workspace_svg(
            &hand,
            &constant_orientation(&hand, phi).expect("valid φ"),
            "p",
        ));
    }
    for gap in [1.0, 2.0, 3.0] {
        let h = two(gap);
        pictures.push(workspace_svg(
            &h,
            &constant_orientation(&h, 0.0).expect("valid φ"),
            "p",
        ));
    }
    // A tiny region of a hand without limits keeps its ring, and gets no inset.
    let small = workspace_svg(
        &tiny,
        &constant_orientation(&tiny, 0.0).expect("valid φ"),
        "p",
    );
    assert!(small.contains("(small at this scale: ringed)"));
    pictures.push(small);
    pictures.push(total_workspace_svg(
        &hand,
        &total_orientation(&hand, 0.0, 0.3).expect("valid range"),
        "p",
    ));
    for svg in &pictures {
        parses(svg);
        assert!(
            !svg.contains("class="),
            "a new element for a hand without limits"
        );
        assert!(!svg.contains("elbow mode") && !svg.contains("joint limits"));
    }
}

/// Odd data (modes and collisions that name nothing, an outline with a non-finite vertex or
/// none, poses without angles) still give a well-formed document.
#[test]
fn odd_limited_input_gives_valid_svg() {
    use handsynth_workspace::interference::{Collision, LinkRef, Obstacle};
    let (hand, ws) = limited_case(true);

    let mut odd = ws.clone();
    if let Some(w) = odd.witness.as_mut() {
        if let Some(i) = w.interference.as_mut() {
            i.modes = vec![7, usize::MAX];
            let nowhere = LinkRef { finger: 0, link: 0 };
            i.collisions.push(Collision {
                link: nowhere,
                with: Obstacle::Link(LinkRef {
                    finger: 99,
                    link: usize::MAX,
                }),
                depth: f64::NAN,
            });
            i.collisions.push(Collision {
                link: LinkRef { finger: 1, link: 9 },
                with: Obstacle::Object,
                depth: f64::INFINITY,
            });
        }
        w.fingers[1].configurations[0].joint_angles.clear();
        w.fingers[2].configurations[1].joint_angles = vec![f64::NAN, f64::INFINITY];
        w.fingers[0].finger = 99;
    }
    parses(&workspace_svg(&hand, &odd, "odd"));
    // A non-finite P and area: the panel writes them as they are ("NaN"), the drawing leaves
    // out what it cannot place.
    if let Some(w) = odd.witness.as_mut() {
        w.point.x = f64::NAN;
    }
    odd.region.area = f64::NAN;
    let svg = workspace_svg(&hand, &odd, "odd");
    usvg::Tree::from_str(&svg, &usvg::Options::default()).expect("valid SVG");
    for line in svg.lines().filter(|l| !l.starts_with("<text")) {
        assert!(!line.contains("NaN") && !line.contains("inf"), "{line}");
    }

    let mut tiny_area = ws.clone();
    tiny_area.region.bbox = Some([0.0, 0.0, 0.0, 0.0]);
    tiny_area.region.area = 0.0;
    parses(&workspace_svg(&hand, &tiny_area, "a point-sized box"));
    let mut bad_box = ws.clone();
    bad_box.region.bbox = Some([f64::NAN, 0.0, f64::INFINITY, 1.0]);
    parses(&workspace_svg(&hand, &bad_box, "a box that is not"));

    for outline in [
        vec![],
        vec![[0.0, 0.0]],
        vec![
            [0.0, 0.0],
            [f64::NAN, 1.0],
            [1.0, f64::INFINITY],
            [1e300, -1e300],
        ],
    ] {
        let mut bad = hand.clone();
        bad.object = Some(ObjectShape { outline });
        parses(&workspace_svg(&bad, &ws, "a bad outline"));
    }
    let mut bad_limits = hand.clone();
    bad_limits.fingers[0].joint_limits_deg = Some(vec![]);
    bad_limits.fingers[1].joint_limits_deg = Some(vec![[f64::NAN, 1.0], [0.0, f64::INFINITY]]);
    bad_limits.fingers[2].contact_limits_deg = Some([10.0, -10.0]);
    parses(&workspace_svg(&bad_limits, &ws, "bad limits"));
    let empty = PlanarHand {
        object: hand.object.clone(),
        fingers: vec![],
    };
    parses(&workspace_svg(&empty, &ws, "no fingers"));
}
