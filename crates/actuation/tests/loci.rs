//! The Type II loci against independent computations: the lines of the fingers' forces from
//! the workspace crate's own inverse kinematics, the determinant's sign across the curves and
//! on a finer grid, and the symmetric hand's concurrency at its centre, derived by symmetry.

use handsynth_actuation::{
    Actuated, ActuationError, GRID, Loci, Mode, Scheme, singularity_value, trace_loci,
};
use handsynth_workspace::limits::limited_fingers;
use handsynth_workspace::object::segment_distance;
use handsynth_workspace::{
    PlanarHand, Point, SymmetricHand, SymmetricLimits, constant_orientation, forward, inverse,
};

/// The report's symmetric hand.
fn report_hand() -> PlanarHand {
    SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    }
    .hand()
    .expect("valid")
}

/// A grid coarse enough for a debug build.
const TEST_GRID: usize = 64;

fn loci(hand: &PlanarHand, phi: f64, actuated: Actuated, only: &[Mode]) -> Loci {
    let w = constant_orientation(hand, phi).expect("a workspace");
    trace_loci(
        hand,
        phi,
        &Scheme::uniform(actuated, hand.fingers.len()),
        w.region.bbox,
        TEST_GRID,
        Some(only),
    )
    .expect("three actuators")
}

/// The line of finger `i`'s force (through `from` along `dir`) at the object's pose, from the
/// workspace crate's inverse kinematics in `mode`; `None` out of reach.
fn force_line(
    hand: &PlanarHand,
    i: usize,
    p: Point,
    phi: f64,
    mode: i8,
    actuated: Actuated,
) -> Option<(Point, Point)> {
    let finger = &hand.fingers[i];
    let tip = p + finger.contact_vector().rotated(phi);
    let configs = inverse(finger, tip, &hand.tolerance())?;
    let config = configs
        .iter()
        .find(|c| (c.joint_angles[1] > 0.0) == (mode > 0))?;
    let joints = forward(finger, config);
    let (e, a) = (joints[0], joints[1]);
    Some(match actuated {
        Actuated::Base => (a, tip - a),
        _ => (e, tip - e),
    })
}

/// How far the three lines are from meeting in a point: the distance of line 3 from where
/// lines 1 and 2 cross, over the hand's size, signed by the side of line 3 it lies on (0 for
/// concurrent lines; parallel ones, 0 too).
fn non_concurrency(lines: [(Point, Point); 3], size: f64) -> f64 {
    let cross = |a: Point, b: Point| a.x * b.y - a.y * b.x;
    let [(q1, d1), (q2, d2), (q3, d3)] = lines;
    let den = cross(d1, d2);
    if den.abs() < 1e-12 * d1.norm() * d2.norm() {
        // Lines 1 and 2 parallel: singular if line 3 is parallel too.
        return cross(d1, d3) / (d1.norm() * d3.norm());
    }
    let t = cross(q2 - q1, d2) / den;
    let x = q1 + d1 * t;
    cross(x - q3, d3) / d3.norm() / size
}

/// The sign changes of `value` between neighbours of an `n × n` lattice over `bbox` (both
/// defined), and how many of them, at the middle of the two, `near` rejects.
fn sign_changes(
    bbox: [f64; 4],
    n: usize,
    value: impl Fn(Point) -> Option<f64>,
    near: impl Fn(Point) -> bool,
) -> (usize, usize) {
    let step = (
        (bbox[2] - bbox[0]) / n as f64,
        (bbox[3] - bbox[1]) / n as f64,
    );
    let at = |i: usize, j: usize| {
        let p = Point::new(bbox[0] + i as f64 * step.0, bbox[1] + j as f64 * step.1);
        (p, value(p))
    };
    let (mut changes, mut far) = (0, 0);
    for i in 0..n {
        for j in 0..n {
            let (p, g) = at(i, j);
            for (q, h) in [at(i + 1, j), at(i, j + 1)] {
                if let (Some(g), Some(h)) = (g, h)
                    && (g > 0.0) != (h > 0.0)
                {
                    changes += 1;
                    far += usize::from(!near((p + q) * 0.5));
                }
            }
        }
    }
    (changes, far)
}

/// Whether `p` lies within `within` of a segment of `curves`.
fn near_curves(curves: &[Vec<Point>], p: Point, within: f64) -> bool {
    curves.iter().any(|c| {
        c.windows(2)
            .any(|w| segment_distance(p, w[0], w[1]) <= within)
    })
}

/// The distance from `p` to the edge of the hand's workspace at `phi`.
fn near_edge(hand: &PlanarHand, phi: f64, p: Point) -> f64 {
    constant_orientation(hand, phi)
        .expect("a workspace")
        .region
        .distance_to_boundary(p)
}

#[test]
fn every_vertex_is_where_the_three_forces_meet() {
    let hand = report_hand();
    let phi = 20f64.to_radians();
    let size = hand.tolerance().scale;
    for actuated in [Actuated::Base, Actuated::Elbow] {
        let modes = [vec![1, 1, 1], vec![-1, 1, -1]];
        let loci = loci(&hand, phi, actuated, &modes);
        let (mut checked, mut ends) = (0, 0);
        for m in &loci.modes {
            for curve in &m.curves {
                for (k, p) in curve.iter().enumerate() {
                    let lines_at = |q: Point| -> Option<[(Point, Point); 3]> {
                        let lines: Vec<_> = (0..3)
                            .filter_map(|i| force_line(&hand, i, q, phi, m.mode[i], actuated))
                            .collect();
                        lines.try_into().ok()
                    };
                    let lines = lines_at(*p).expect("every finger reaches");
                    let off = non_concurrency(lines, size).abs();
                    if off >= 1e-7 {
                        // Near a stretched or folded finger the lines turn fast with the
                        // object: there, the lines' signed offset must change sign within
                        // 1e-9 of the hand's size across the curve (nearer, within 1e-9 of the
                        // edge: both sides in the workspace), or the vertex be a curve's end on
                        // the edge to within 1e-9.
                        let (a, b) = (
                            curve[k.saturating_sub(1)],
                            curve[(k + 1).min(curve.len() - 1)],
                        );
                        let t = b - a;
                        let n = Point::new(-t.y, t.x) * (1e-9 * size / t.norm());
                        let side = |q: Point| lines_at(q).map(|l| non_concurrency(l, size) > 0.0);
                        let (mut left, mut right) = (side(*p + n), side(*p - n));
                        let mut by = 1.0;
                        while (left.is_none() || right.is_none()) && by > 1e-3 {
                            by *= 0.5;
                            (left, right) = (side(*p + n * by), side(*p - n * by));
                        }
                        let crossed = left.is_some() && right.is_some() && left != right;
                        let end = (k == 0 || k + 1 == curve.len())
                            && near_edge(&hand, phi, *p) < 1e-9 * size;
                        assert!(
                            crossed || end,
                            "{actuated:?} {:?} at {p:?} (vertex {k} of {}): {off}, no sign change within 1e-9",
                            m.mode,
                            curve.len()
                        );
                        ends += usize::from(!crossed);
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked > 50, "{actuated:?}: {checked} vertices");
        assert!(
            ends * 10 < checked,
            "{actuated:?}: {ends} ends of {checked} vertices"
        );
    }
}

#[test]
fn the_determinant_changes_sign_across_every_curve() {
    let hand = report_hand();
    let phi = 20f64.to_radians();
    let scheme = Scheme::uniform(Actuated::Base, 3);
    let by = 1e-4 * hand.tolerance().scale;
    let loci = loci(&hand, phi, Actuated::Base, &[vec![1, 1, 1], vec![1, -1, 1]]);
    let (mut across, mut tried) = (0, 0);
    for m in &loci.modes {
        for curve in &m.curves {
            for w in curve.windows(3) {
                let t = w[2] - w[0];
                let n = Point::new(-t.y, t.x) * (1.0 / t.norm());
                let g = |q: Point| singularity_value(&hand, phi, &scheme, q, &m.mode);
                if let (Some(a), Some(b)) = (g(w[1] + n * by), g(w[1] - n * by)) {
                    tried += 1;
                    across += usize::from((a > 0.0) != (b > 0.0));
                }
            }
        }
    }
    // Every vertex but where a curve turns sharply within 1e-4 of the hand's size.
    assert!(
        tried > 50 && across * 100 >= tried * 98,
        "{across} of {tried}"
    );
}

#[test]
fn every_sign_change_on_a_finer_grid_lies_near_a_traced_curve() {
    let hand = report_hand();
    let phi = 20f64.to_radians();
    let scheme = Scheme::uniform(Actuated::Base, 3);
    let mode = vec![1, 1, 1];
    let loci = loci(&hand, phi, Actuated::Base, std::slice::from_ref(&mode));
    let curves = &loci.modes[0].curves;
    let bbox = constant_orientation(&hand, phi)
        .expect("a workspace")
        .region
        .bbox
        .expect("a region");
    // Within one cell of a drawn segment (the farthest, 2026-12-24: 0.22 cells); since the
    // curves are followed to the workspace's edge, none excepted.
    let (changes, far) = sign_changes(
        bbox,
        3 * TEST_GRID,
        |p| singularity_value(&hand, phi, &scheme, p, &mode),
        |p| near_curves(curves, p, loci.resolution),
    );
    assert!(changes > 100, "{changes} sign changes");
    assert_eq!(
        far, 0,
        "{far} of {changes} sign changes farther than a cell from the curves"
    );
}

/// The loci of `hand` at 20° in `modes` under `scheme`, at the default grid (at a coarser one
/// the short curves of limited hands are not seen), checked: in each mode at most `cells`
/// cells counted at the edge or drawn across it, none unresolved, a branch not drawn spanning
/// at most `extent` cells; and every sign change of `g` on a finer grid inside the mode's
/// limited workspace (every finger reaching within its limits, by the workspace crate's test)
/// lies within a cell of a drawn segment or two cells of the workspace's edge.
fn check_limited_loci(
    hand: &PlanarHand,
    scheme: &Scheme,
    modes: &[Mode],
    cells: usize,
    extent: f64,
) {
    let phi = 20f64.to_radians();
    let w = constant_orientation(hand, phi).expect("a workspace");
    let bbox = w.region.bbox.expect("a region");
    let loci = trace_loci(hand, phi, scheme, Some(bbox), GRID, Some(modes)).expect("loci");
    let fingers = limited_fingers(hand, phi).expect("valid");
    let (mut changes, mut far, mut curves) = (0, 0, 0);
    for m in &loci.modes {
        assert!(
            m.edge + m.edge_traced <= cells && m.unresolved == 0,
            "{:?}: {} at the edge, {} drawn across it, {} unresolved",
            m.mode,
            m.edge,
            m.edge_traced,
            m.unresolved
        );
        assert!(
            m.missed_extent <= extent * loci.resolution,
            "{:?}: {}",
            m.mode,
            m.missed_extent
        );
        curves += m.curves.len();
        let inside = |p: Point| {
            fingers
                .iter()
                .zip(&m.mode)
                .all(|(f, &s)| f.reaches_in_mode(p, s))
        };
        let (c, f) = sign_changes(
            bbox,
            3 * TEST_GRID,
            |p| singularity_value(hand, phi, scheme, p, &m.mode).filter(|_| inside(p)),
            |p| {
                near_curves(&m.curves, p, loci.resolution)
                    || w.region.distance_to_boundary(p) <= 2.0 * loci.resolution
            },
        );
        changes += c;
        far += f;
    }
    assert!(curves >= 1, "no curve traced");
    assert_eq!(
        far, 0,
        "{far} of {changes} sign changes far from the curves"
    );
}

/// With every joint and contact limit set (the README's hand): the cells wholly outside the
/// limits (the quadtree, bounding `g` without them, leaves many there) are cleared by the
/// mode's traced workspace, and those across a limit's edge in sub-cells (before: 774–959
/// cells at the edge a mode; now 0–1, a branch not drawn spanning at most 1.4 cells).
#[test]
fn with_every_limit_the_cells_left_are_few_and_every_sign_change_is_near_a_curve() {
    let hand = SymmetricLimits {
        joints: Some([[-60.0, 120.0], [-170.0, 170.0]]),
        contact: Some([120.0, 300.0]),
        triangle: false,
    }
    .apply(report_hand())
    .expect("valid limits");
    // The three modes with a curve, and one without (the eight take twice as long in a debug
    // build, and the other four are like the last).
    let modes = [
        vec![1, -1, -1],
        vec![-1, 1, -1],
        vec![-1, -1, 1],
        vec![1, 1, 1],
    ];
    check_limited_loci(&hand, &Scheme::uniform(Actuated::Base, 3), &modes, 2, 2.5);
}

/// One finger limited, the others not, driven base, elbow, base: a cell across an unlimited
/// finger's reach circle holds one curve in that finger's joints' coordinates, which counts
/// where no limit's edge comes near, and a cell across a limit's edge is bounded in sub-cells
/// (before: 24–68 cells a mode drawn across the edge, a branch not drawn spanning up to 42
/// cells; now 1–3 drawn across, 1–7 at the edge, and 5.4 cells).
#[test]
fn with_one_finger_limited_the_cells_across_the_other_reaches_are_certified() {
    let hand = PlanarHand::from_toml(
        r#"
[[finger]]
base = [0.0, 0.0]
links = [0.6, 0.4]
contact = [-0.15, -0.087]
joint_limits_deg = [[-60.0, 120.0], [-170.0, 170.0]]
contact_limits_deg = [120.0, 300.0]
actuated = ["base"]
[[finger]]
base = [1.0, 0.0]
links = [0.6, 0.4]
contact = [0.15, -0.087]
actuated = ["elbow"]
[[finger]]
base = [0.5, 0.866]
links = [0.6, 0.4]
contact = [0.0, 0.173]
actuated = ["base"]
"#,
    )
    .expect("a valid hand");
    let scheme = Scheme::of_hand(&hand).expect("an actuation");
    let modes = [vec![1, 1, 1], vec![-1, 1, 1], vec![-1, -1, -1]];
    check_limited_loci(&hand, &scheme, &modes, 12, 6.5);
}

/// The symmetric hand with its object at the centre `O` of the base triangle is symmetric
/// under a third of a turn, and so are its three distal links: they are concurrent exactly
/// when each passes through `O` (three lines turned by 120° about `O` meet in a point only
/// there, or form a triangle). Find the orientation at which finger 1's distal link is radial
/// by bisection on its own geometry, then check that the determinant vanishes there and that
/// the traced locus passes through `O`.
#[test]
fn the_symmetric_hand_is_singular_where_its_distal_links_are_radial() {
    let hand = report_hand();
    let centre = hand
        .fingers
        .iter()
        .fold(Point::new(0.0, 0.0), |s, f| s + f.base_point())
        * (1.0 / 3.0);
    let mode = vec![1, 1, 1];
    let size = hand.tolerance().scale;
    // The distance of O from finger 1's distal line, signed.
    let radial = |phi: f64| {
        force_line(&hand, 0, centre, phi, 1, Actuated::Base).map(|(a, d)| {
            let v = centre - a;
            (v.x * d.y - v.y * d.x) / d.norm()
        })
    };
    let mut found = None;
    let steps = 720;
    for k in 0..steps {
        let (a, b) = (
            k as f64 * std::f64::consts::TAU / steps as f64,
            (k + 1) as f64 * std::f64::consts::TAU / steps as f64,
        );
        if let (Some(fa), Some(fb)) = (radial(a), radial(b))
            && (fa > 0.0) != (fb > 0.0)
            && (fa - fb).abs() < 0.1 * size
        {
            let (mut lo, mut hi, flo) = (a, b, fa);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                match radial(mid) {
                    Some(f) if (f > 0.0) == (flo > 0.0) => lo = mid,
                    _ => hi = mid,
                }
            }
            found = Some(0.5 * (lo + hi));
            break;
        }
    }
    let phi = found.expect("an orientation with finger 1's distal link radial");
    let lines: Vec<_> = (0..3)
        .filter_map(|i| force_line(&hand, i, centre, phi, 1, Actuated::Base))
        .collect();
    let lines: [(Point, Point); 3] = lines.try_into().expect("every finger reaches O");
    assert!(
        non_concurrency(lines, size).abs() < 1e-9,
        "the three distal links meet at O"
    );
    let scheme = Scheme::uniform(Actuated::Base, 3);
    let g = singularity_value(&hand, phi, &scheme, centre, &mode).expect("reached");
    let rows =
        handsynth_actuation::wrench_rows(&hand, phi, &scheme, centre, &mode).expect("reached");
    let norm: f64 = rows
        .iter()
        .map(|r| r.iter().map(|x| x * x).sum::<f64>().sqrt())
        .product();
    assert!(g.abs() < 1e-9 * norm, "g(O) = {g}, against {norm}");
    let loci = loci(&hand, phi, Actuated::Base, &[mode]);
    let nearest = loci.modes[0]
        .curves
        .iter()
        .flatten()
        .map(|v| v.distance(centre))
        .fold(f64::INFINITY, f64::min);
    assert!(
        nearest <= loci.resolution,
        "the locus passes {nearest} from O"
    );
}

#[test]
fn redundant_and_under_actuated_schemes_are_said_so() {
    let hand = report_hand();
    let bbox = constant_orientation(&hand, 0.0)
        .expect("a workspace")
        .region
        .bbox;
    let all = Scheme::uniform(Actuated::Both, 3);
    let loci = trace_loci(&hand, 0.0, &all, bbox, TEST_GRID, None).expect("redundant is fine");
    assert!(loci.redundant && loci.modes.is_empty());
    let two = Scheme {
        fingers: vec![Actuated::Base, Actuated::Base, Actuated::None],
    };
    assert_eq!(
        trace_loci(&hand, 0.0, &two, bbox, TEST_GRID, None).expect_err("two actuators"),
        ActuationError::UnderActuated { actuators: 2 }
    );
    let four = Scheme::uniform(Actuated::Base, 4);
    assert!(matches!(
        trace_loci(&hand, 0.0, &four, bbox, TEST_GRID, None),
        Err(ActuationError::FingerCount {
            given: 4,
            fingers: 3
        })
    ));
}

#[test]
fn the_loci_are_the_same_on_one_thread_and_on_all() {
    // The quadtree's larger nodes and the leaves' bounds run on all cores; the curves must not
    // depend on it.
    let hand = report_hand();
    let phi = 20f64.to_radians();
    let w = constant_orientation(&hand, phi).expect("a workspace");
    let scheme = Scheme::uniform(Actuated::Base, 3);
    let trace = || {
        trace_loci(
            &hand,
            phi,
            &scheme,
            w.region.bbox,
            128,
            Some(&[vec![1, -1, 1]]),
        )
        .expect("three actuators")
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a pool")
        .install(trace);
    let all = trace();
    let (a, b) = (&one.modes[0], &all.modes[0]);
    assert_eq!(a.unresolved, b.unresolved);
    assert_eq!(a.uncertain, b.uncertain);
    assert_eq!(a.edge_cells, b.edge_cells);
    assert_eq!(a.curves, b.curves);
}
