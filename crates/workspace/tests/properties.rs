//! Property tests of the constant-orientation workspace (ARCHITECTURE.md, tests by layer): invariance under
//! moving, turning and renumbering the hand; the area bounded by the smallest annulus and
//! growing with a finger's reach; witnesses and sampled points checked by kinematics; and the
//! traced boundary checked on its own — a point-in-region test from the oriented arcs alone
//! (their winding number) must agree with membership in the annuli. Also the tolerance policy,
//! the perimeter and the bounding box.
//!
//! Case counts are bounded so that the file runs in a few seconds in debug mode. The runs are
//! reproducible: the seed is fixed unless `PROPTEST_RNG_SEED` is set; `PROPTEST_CASES` asks for
//! a longer run.

mod common;

use std::f64::consts::{PI, TAU};

use common::Rng;
use handsynth_workspace::{
    Annulus, Arc, Outcome, PlanarFinger, PlanarHand, Point, SymmetricHand, Tolerance, Workspace,
    classify, constant_orientation, forward, inverse,
};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// `cases` cases and a fixed seed, unless the environment sets `PROPTEST_CASES` or
/// `PROPTEST_RNG_SEED` (for longer or different runs).
fn config(cases: u32) -> ProptestConfig {
    let mut c = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        c.rng_seed = RngSeed::Fixed(0x4841_4e44_5359_4e54);
    }
    c
}

/// One finger's random parameters.
#[derive(Debug, Clone)]
struct FingerSpec {
    links: Vec<f64>,
    contact: (f64, f64),
    /// Direction from the tip target at `P₀` to the base (anchored hands).
    direction: f64,
    /// Where between inner and outer reach the base sits from that tip (anchored hands).
    reach: f64,
    /// The base of a free hand.
    free_base: (f64, f64),
}

fn finger_spec() -> impl Strategy<Value = FingerSpec> {
    (
        prop::collection::vec(0.15f64..1.2, 2..=3),
        (-0.4f64..0.4, -0.4f64..0.4),
        0.0..TAU,
        prop_oneof![3 => 0.02f64..0.98, 1 => 0.0005f64..0.01, 1 => 0.99f64..0.9995],
        (-2.0f64..2.0, -2.0f64..2.0),
    )
        .prop_map(|(links, contact, direction, reach, free_base)| FingerSpec {
            links,
            contact,
            direction,
            reach,
            free_base,
        })
}

fn reach(links: &[f64]) -> (f64, f64) {
    let sum: f64 = links.iter().sum();
    let longest = links.iter().copied().fold(0.0, f64::max);
    ((2.0 * longest - sum).max(0.0), sum)
}

/// A random hand of 2–4 fingers with 2–3 links each and the orientation φ. Most are anchored:
/// the bases are placed so that a random `P₀` is strictly inside every finger's reach at φ
/// (non-empty workspaces; small ones when `P₀` is put close to several reach limits); the rest
/// have free bases.
fn hands() -> impl Strategy<Value = (PlanarHand, f64)> {
    (
        prop::collection::vec(finger_spec(), 2..=4),
        prop::bool::weighted(0.8),
        (-0.5f64..0.5, -0.5f64..0.5),
        -PI..PI,
    )
        .prop_map(|(specs, anchored, p0, phi)| {
            let p0 = Point::new(p0.0, p0.1);
            let fingers = specs
                .into_iter()
                .map(|s| {
                    let contact = Point::new(s.contact.0, s.contact.1);
                    let base = if anchored {
                        let (inner, outer) = reach(&s.links);
                        let tip = p0 + contact.rotated(phi);
                        tip + Point::unit(s.direction) * (inner + s.reach * (outer - inner))
                    } else {
                        Point::new(s.free_base.0, s.free_base.1)
                    };
                    PlanarFinger {
                        base: [base.x, base.y],
                        links: s.links,
                        contact: [contact.x, contact.y],
                        ..Default::default()
                    }
                })
                .collect();
            (
                PlanarHand {
                    object: None,
                    fingers,
                },
                phi,
            )
        })
}

fn workspace(hand: &PlanarHand, phi: f64) -> Workspace {
    constant_orientation(hand, phi).expect("a valid hand")
}

/// `a ≈ b` to `rel` relative, with an absolute floor for areas near zero.
fn close(a: f64, b: f64, rel: f64, floor: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) + floor
}

fn moved(hand: &PlanarHand, map: impl Fn(Point) -> Point) -> PlanarHand {
    PlanarHand {
        object: None,
        fingers: hand
            .fingers
            .iter()
            .map(|f| {
                let b = map(f.base_point());
                PlanarFinger {
                    base: [b.x, b.y],
                    ..f.clone()
                }
            })
            .collect(),
    }
}

/// The signed margins of `p` in every annulus: `outer − d`, and `d − inner` where there is a
/// hole. `p` is in the workspace iff all are ≥ 0.
fn margins(annuli: &[Annulus], p: Point) -> Vec<f64> {
    let mut m = Vec::with_capacity(2 * annuli.len());
    for a in annuli {
        let d = p.distance(a.center);
        m.push(a.outer - d);
        if a.inner > 0.0 {
            m.push(d - a.inner);
        }
    }
    m
}

/// `x` brought into `[lo, lo + 2π)`.
fn into_window(x: f64, lo: f64) -> f64 {
    lo + (x - lo).rem_euclid(TAU)
}

/// How far the direction from `q` turns, continuously, along `arc`: exact for `q` off the
/// arc's circle. From outside the circle every direction to it lies in an open half-plane, so
/// the turn is in (−π, π). From inside, it turns with the arc and (a harmonic function of
/// `q`, between its boundary values σ/2 and σ/2 + π) lies in `[σ/2, σ/2 + π]`, σ = |sweep|.
/// In both cases a window of width 2π with π/2 to spare picks the one representative.
fn turn(arc: &Arc, q: Point) -> f64 {
    let (a, b) = (arc.point_at(0.0) - q, arc.point_at(1.0) - q);
    let raw = b.angle() - a.angle();
    if q.distance(arc.circle.center) > arc.circle.radius {
        into_window(raw, -PI)
    } else {
        let sigma = arc.sweep.abs();
        let sign = arc.sweep.signum();
        sign * into_window(sign * raw, 0.5 * sigma - 0.5 * PI)
    }
}

/// The winding number of the traced boundary about `q`: 1 inside the region, 0 outside, if
/// the arcs are right.
fn winding(arcs: &[Arc], q: Point) -> f64 {
    arcs.iter().map(|a| turn(a, q)).sum::<f64>() / TAU
}

/// `b` grown by `k` of its size and `pad` on every side.
fn grown(b: [f64; 4], k: f64, pad: f64) -> [f64; 4] {
    let (dx, dy) = (k * (b[2] - b[0]) + pad, k * (b[3] - b[1]) + pad);
    [b[0] - dx, b[1] - dy, b[2] + dx, b[3] + dy]
}

/// Sample points for one workspace: uniform in the box every outer disk lies in, uniform in
/// the region's box, on both sides of every arc at several distances, and around every
/// vertex of the arrangement.
fn sample_points(w: &Workspace, scale: f64, seed: u64) -> Vec<Point> {
    let mut rng = Rng::new(seed);
    let mut common = [
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    ];
    for a in &w.annuli {
        common[0] = common[0].max(a.center.x - a.outer);
        common[1] = common[1].max(a.center.y - a.outer);
        common[2] = common[2].min(a.center.x + a.outer);
        common[3] = common[3].min(a.center.y + a.outer);
    }
    if common[0] > common[2] || common[1] > common[3] {
        let a = &w.annuli[0];
        common = [
            a.center.x - a.outer,
            a.center.y - a.outer,
            a.center.x + a.outer,
            a.center.y + a.outer,
        ];
    }
    let mut points: Vec<Point> = (0..120).map(|_| rng.in_box(common)).collect();
    if let Some(b) = w.region.bbox {
        let b = grown(b, 0.05, 1e-3 * scale);
        points.extend((0..120).map(|_| rng.in_box(b)));
    }
    for arc in &w.region.arcs {
        for t in [0.03, 0.21, 0.5, 0.77, 0.97] {
            let on = arc.point_at(t);
            let outward = (on - arc.circle.center) * (1.0 / arc.circle.radius);
            for off in [1e-2, 1e-4, 1e-6] {
                points.push(on + outward * (off * scale));
                points.push(on - outward * (off * scale));
            }
        }
    }
    for &v in &w.region.vertices {
        for k in 0..12 {
            let dir = Point::unit(TAU * (k as f64 + 0.37) / 12.0);
            points.push(v + dir * (1e-4 * scale));
            points.push(v + dir * (3e-3 * scale));
        }
    }
    if let Some(wit) = &w.witness {
        points.push(wit.point);
    }
    points
}

/// Each arc end is some arc's start: the ends and the starts agree as multisets of points.
fn assert_closed(arcs: &[Arc], gap: f64) -> Result<(), TestCaseError> {
    for arc in arcs {
        let e = arc.point_at(1.0);
        let ends = arcs
            .iter()
            .filter(|a| a.point_at(1.0).distance(e) <= gap)
            .count();
        let starts = arcs
            .iter()
            .filter(|a| a.point_at(0.0).distance(e) <= gap)
            .count();
        prop_assert_eq!(ends, starts, "the boundary is not closed at {:?}", e);
    }
    Ok(())
}

/// Three independent answers to "is P in the workspace?" at many sample points: the annuli
/// (margins), the fingers (inverse kinematics of every tip at `P + R(φ)p_i`, and forward
/// kinematics of the answer) and the traced boundary alone (winding number of the oriented
/// arcs about P). Points within `1e-7·scale` of a circle are skipped. Returns how many sample
/// points were inside and outside.
fn three_ways(hand: &PlanarHand, phi: f64, seed: u64) -> Result<(usize, usize), TestCaseError> {
    let w = workspace(hand, phi);
    let scale = hand.scale();
    let gap = 1e-7 * scale;
    let tol = w.tolerance;
    let (mut inside, mut outside) = (0usize, 0usize);
    for p in sample_points(&w, scale, seed) {
        let m = margins(&w.annuli, p);
        if m.iter().any(|x| x.abs() <= gap) {
            continue;
        }
        let member = m.iter().all(|&x| x > 0.0);
        let mut reached = true;
        for f in &hand.fingers {
            let target = f.tip_target(p, phi);
            match inverse(f, target, &tol) {
                Some(modes) => {
                    for c in &modes {
                        let tip = *forward(f, c).last().expect("a tip");
                        prop_assert!(
                            tip.distance(target) <= 1e-9 * scale,
                            "IK put the tip at {:?}, not {:?}",
                            tip,
                            target
                        );
                    }
                }
                None => reached = false,
            }
        }
        prop_assert_eq!(
            reached,
            member,
            "kinematics vs annuli at {:?}, margins {:?}",
            p,
            m
        );
        let wn = winding(&w.region.arcs, p);
        let k = wn.round();
        // The engine merges splits of a circle closer than the tolerance, so consecutive arcs
        // may meet only to within `tol.length` (a vertex of the arrangement moved by that
        // much, never a crossing lost). Seen from `p`, each such joint is a gap of at most
        // `tol.length / d` radians, `d` the distance to the nearest arc end.
        let nearest_end = w
            .region
            .arcs
            .iter()
            .flat_map(|a| [a.point_at(0.0), a.point_at(1.0)])
            .map(|e| e.distance(p))
            .fold(f64::INFINITY, f64::min);
        let joints = w.region.arcs.len() as f64;
        let open = joints * tol.length / (TAU * nearest_end);
        prop_assert!(
            (wn - k).abs() < 1e-9 + open,
            "winding number {} about {:?} is not an integer: the boundary is open by more \
             than the tolerance ({} allowed)",
            wn,
            p,
            1e-9 + open
        );
        prop_assert!(k == 0.0 || k == 1.0, "winding number {} about {:?}", k, p);
        prop_assert_eq!(
            k == 1.0,
            member,
            "the traced arcs say {} at {:?}, the annuli {} (margins {:?}, outcome {:?}, {} arcs)",
            k,
            p,
            member,
            m,
            w.outcome,
            w.region.arcs.len()
        );
        if member {
            inside += 1;
        } else {
            outside += 1;
        }
    }
    prop_assert!(outside > 0);
    if w.outcome == Outcome::Region && w.region.area > 1e-4 * scale * scale {
        prop_assert!(
            inside > 0,
            "no sample landed in a region of area {}",
            w.region.area
        );
    }
    Ok((inside, outside))
}

/// The traced arcs of `w` on their own: closed, on the circles they name, oriented outer
/// counter-clockwise and inner clockwise, inside the closed workspace all along, with the
/// region on their left, and an area that does not depend on Green's origin.
fn well_formed(w: &Workspace, scale: f64) -> Result<(), TestCaseError> {
    let gap = 1e-7 * scale;
    let arcs = &w.region.arcs;
    if w.outcome == Outcome::Curve {
        // A curve's arcs are its pieces: no area, no closed boundary.
        prop_assert!(!arcs.is_empty());
        prop_assert_eq!(w.region.area, 0.0);
        return Ok(());
    }
    if w.outcome != Outcome::Region {
        prop_assert!(arcs.is_empty());
        prop_assert_eq!(w.region.area, 0.0);
        return Ok(());
    }
    prop_assert!(!arcs.is_empty());
    assert_closed(arcs, gap)?;
    for arc in arcs {
        prop_assert!((0.0..TAU).contains(&arc.start), "start {}", arc.start);
        prop_assert!(arc.sweep != 0.0 && arc.sweep.abs() <= TAU * (1.0 + 1e-15));
        let named = if arc.index % 2 == 0 {
            w.annuli[arc.index / 2].outer_circle()
        } else {
            w.annuli[arc.index / 2].inner_circle()
        };
        prop_assert_eq!(arc.circle, named);
        prop_assert_eq!(
            arc.index % 2 == 0,
            arc.sweep > 0.0,
            "outer circles counter-clockwise, inner ones clockwise"
        );
        for i in 0..=16 {
            let p = arc.point_at(i as f64 / 16.0);
            let m = margins(&w.annuli, p);
            prop_assert!(m.iter().all(|&x| x >= -1e-8 * scale), "{:?} at {:?}", m, p);
        }
        // Just left of the middle is in, just right is out: step off the arc by less than
        // the distance to any circle the middle is not on (those it is on, its own and any
        // coinciding with it, are within the tolerance) and less than the arc's radius.
        let mid = arc.point_at(0.5);
        let outward = (mid - arc.circle.center) * (1.0 / arc.circle.radius);
        let left = if arc.sweep > 0.0 { -outward } else { outward };
        let tol = w.tolerance;
        let clear = w
            .annuli
            .iter()
            .flat_map(|a| [a.outer_circle(), a.inner_circle()])
            .filter(|c| {
                let same = tol.same_length(c.radius, arc.circle.radius)
                    && c.center.distance(arc.circle.center) <= tol.length;
                c.radius > 0.0 && !same
            })
            .map(|c| (mid.distance(c.center) - c.radius).abs())
            .fold(f64::INFINITY, f64::min);
        let step = (1e-6 * scale).min(0.5 * clear).min(0.5 * arc.circle.radius);
        if step > 2.0 * gap {
            for (p, want) in [(mid + left * step, true), (mid - left * step, false)] {
                let m = margins(&w.annuli, p);
                prop_assert_eq!(
                    m.iter().all(|&x| x > 0.0),
                    want,
                    "{:?} beside the middle of {:?}",
                    m,
                    arc
                );
            }
        }
    }
    // Green's theorem over a closed boundary does not depend on the origin.
    let far = Point::new(7.3, -4.1);
    let again: f64 = arcs.iter().map(|a| a.green_term(far)).sum();
    prop_assert!(
        close(again, w.region.area, 1e-9, 1e-12 * scale * scale),
        "{} from the far origin, {} reported",
        again,
        w.region.area
    );
    Ok(())
}

proptest! {
    #![proptest_config(config(160))]

    #[test]
    fn area_is_invariant_under_translation(
        (hand, phi) in hands(),
        v in (-3.0f64..3.0, -3.0f64..3.0),
    ) {
        let v = Point::new(v.0, v.1);
        let a = workspace(&hand, phi);
        let b = workspace(&moved(&hand, |p| p + v), phi);
        let s2 = hand.scale().powi(2);
        prop_assert_eq!(a.outcome, b.outcome);
        prop_assert!(close(a.region.area, b.region.area, 1e-9, 1e-13 * s2),
            "{} vs {}", a.region.area, b.region.area);
        prop_assert!(close(a.region.perimeter, b.region.perimeter, 1e-9, 0.0));
        prop_assert_eq!(a.region.arcs.len(), b.region.arcs.len());
    }

    #[test]
    fn area_is_invariant_under_rotation((hand, phi) in hands(), alpha in -PI..PI) {
        let a = workspace(&hand, phi);
        let b = workspace(&moved(&hand, |p| p.rotated(alpha)), phi + alpha);
        let s2 = hand.scale().powi(2);
        prop_assert_eq!(a.outcome, b.outcome);
        prop_assert!(close(a.region.area, b.region.area, 1e-9, 1e-13 * s2),
            "{} vs {}", a.region.area, b.region.area);
        prop_assert!(close(a.region.perimeter, b.region.perimeter, 1e-9, 0.0));
        prop_assert_eq!(a.region.arcs.len(), b.region.arcs.len());
        // The region turns with the hand: the boxes' centres map to each other if the box is
        // not degenerate, and the witness of one is in the other.
        if let Some(wit) = &a.witness {
            let turned = wit.point.rotated(alpha);
            let m = margins(&b.annuli, turned);
            prop_assert!(m.iter().all(|&x| x >= -1e-9 * hand.scale()), "{:?}", m);
        }
    }

    #[test]
    fn area_is_invariant_under_renumbering_the_fingers(
        (hand, phi) in hands(),
        keys in prop::collection::vec(any::<u32>(), 4),
    ) {
        let mut order: Vec<usize> = (0..hand.fingers.len()).collect();
        order.sort_by_key(|&i| keys[i]);
        let shuffled = PlanarHand { object: None,
            fingers: order.iter().map(|&i| hand.fingers[i].clone()).collect(),
        };
        let a = workspace(&hand, phi);
        let b = workspace(&shuffled, phi);
        let s2 = hand.scale().powi(2);
        prop_assert_eq!(a.outcome, b.outcome);
        prop_assert!(close(a.region.area, b.region.area, 1e-9, 1e-13 * s2),
            "{} vs {}", a.region.area, b.region.area);
        prop_assert!(close(a.region.perimeter, b.region.perimeter, 1e-9, 0.0));
    }

    #[test]
    fn symmetric_hand_area_is_even_in_phi(
        l in 0.5f64..2.0,
        k1 in 0.1f64..1.5,
        k2 in 0.1f64..1.5,
        t in 0.0f64..1.0,
        phi in -PI..PI,
    ) {
        // Mirroring about the base triangle's vertical axis swaps fingers 1 and 2 and φ ↔ −φ.
        let (l1, l2) = (k1 * l, k2 * l);
        let s = SymmetricHand { base_side: l, l1, l2, grasp_radius: t * (l / 3f64.sqrt() + l1 + l2) };
        let hand = s.hand().expect("valid lengths");
        let (a, b) = (workspace(&hand, phi), workspace(&hand, -phi));
        prop_assert_eq!(a.outcome, b.outcome);
        prop_assert!(close(a.region.area, b.region.area, 1e-9, 1e-13 * hand.scale().powi(2)));
    }

    #[test]
    fn area_never_exceeds_the_smallest_annulus((hand, phi) in hands()) {
        let w = workspace(&hand, phi);
        let smallest = w.annuli.iter().map(Annulus::area).fold(f64::INFINITY, f64::min);
        prop_assert!(w.region.area <= smallest * (1.0 + 1e-9),
            "area {} > smallest annulus {}", w.region.area, smallest);
        prop_assert!(w.region.area >= 0.0);
    }

    #[test]
    fn area_grows_with_a_fingers_outer_reach(
        (hand, phi) in hands(),
        which in any::<prop::sample::Index>(),
        link in any::<prop::sample::Index>(),
        grow in 0.01f64..1.0,
    ) {
        // Lengthen a link that is not the longest, by a fraction of the gap to the longest:
        // Σl grows, max l does not, so the outer radius grows and the inner one does not — the
        // annulus only gains points.
        let k = which.index(hand.fingers.len());
        let f = &hand.fingers[k];
        let longest = f.links.iter().copied().fold(0.0, f64::max);
        let shorter: Vec<usize> = (0..f.links.len()).filter(|&j| f.links[j] < longest).collect();
        prop_assume!(!shorter.is_empty());
        let j = shorter[link.index(shorter.len())];
        let mut bigger = hand.clone();
        bigger.fingers[k].links[j] += grow * (longest - f.links[j]);
        let g = &bigger.fingers[k];
        prop_assert!(g.outer_radius() > f.outer_radius());
        prop_assert!(g.inner_radius() <= f.inner_radius());

        let a = workspace(&hand, phi);
        let b = workspace(&bigger, phi);
        let s2 = hand.scale().powi(2);
        prop_assert!(b.region.area >= a.region.area * (1.0 - 1e-9) - 1e-13 * s2,
            "area fell from {} to {}", a.region.area, b.region.area);
        prop_assert!(a.outcome == Outcome::Empty || b.outcome != Outcome::Empty);
        if a.outcome == Outcome::Region {
            prop_assert_eq!(b.outcome, Outcome::Region);
        }
        // Strictly, when that finger's outer circle bounds the region.
        let outer_length: f64 = a.region.arcs.iter()
            .filter(|arc| arc.index == 2 * k)
            .map(Arc::length)
            .sum();
        if outer_length > 1e-3 * hand.scale() {
            prop_assert!(b.region.area > a.region.area,
                "outer arc of length {} pushed out, area {} → {}",
                outer_length, a.region.area, b.region.area);
        }
    }

    #[test]
    fn area_grows_when_an_annulus_grows(
        (hand, phi) in hands(),
        which in any::<prop::sample::Index>(),
        outer_gain in 0.0f64..0.3,
        inner_loss in 0.0f64..1.0,
    ) {
        // The same at the level of annuli, with one tolerance for both.
        let tol = hand.tolerance();
        let annuli = hand.annuli(phi);
        let k = which.index(annuli.len());
        let mut bigger = annuli.clone();
        bigger[k].outer *= 1.0 + outer_gain;
        bigger[k].inner *= 1.0 - inner_loss;
        let (oa, ra, _) = classify(&annuli, &tol);
        let (ob, rb, _) = classify(&bigger, &tol);
        prop_assert!(rb.area >= ra.area * (1.0 - 1e-9) - tol.area,
            "area fell from {} to {}", ra.area, rb.area);
        prop_assert!(oa == Outcome::Empty || ob != Outcome::Empty);
    }

    #[test]
    fn witnesses_are_reached_by_every_finger((hand, phi) in hands()) {
        let w = workspace(&hand, phi);
        let scale = hand.scale();
        match (&w.outcome, &w.witness) {
            (Outcome::Empty, None) => {
                // The fingers named are enough to rule it out on their own.
                let why = w.ruled_out_by.as_ref().expect("an empty workspace says why");
                let sub: Vec<Annulus> = why.fingers.iter().map(|&f| w.annuli[f - 1]).collect();
                prop_assert_eq!(classify(&sub, &w.tolerance).0, Outcome::Empty, "{:?}", why);
            }
            (Outcome::Empty, Some(_)) => prop_assert!(false, "an empty workspace with a witness"),
            (_, None) => prop_assert!(false, "{:?} without a witness", w.outcome),
            (_, Some(wit)) => {
                prop_assert_eq!(wit.fingers.len(), hand.fingers.len());
                let m = margins(&w.annuli, wit.point);
                prop_assert!(m.iter().all(|&x| x >= -w.tolerance.length), "{:?}", m);
                for (i, (f, pose)) in hand.fingers.iter().zip(&wit.fingers).enumerate() {
                    prop_assert_eq!(pose.finger, i + 1);
                    prop_assert!(pose.tip.distance(f.tip_target(wit.point, phi)) <= 1e-12 * scale);
                    for c in &pose.configurations {
                        prop_assert_eq!(c.joint_angles.len(), f.links.len());
                        let joints = forward(f, c);
                        let tip = *joints.last().expect("a tip");
                        prop_assert!(tip.distance(pose.tip) <= 1e-9 * scale,
                            "finger {} tip {:?}, contact {:?}", i + 1, tip, pose.tip);
                        for (pair, l) in joints.windows(2).zip(&f.links) {
                            prop_assert!((pair[0].distance(pair[1]) - l).abs() <= 1e-12 * scale);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn sampled_points_agree_three_ways(
        (hand, phi) in hands(),
        seed in any::<u64>(),
    ) {
        three_ways(&hand, phi, seed)?;
    }

    #[test]
    fn traced_arcs_are_well_formed((hand, phi) in hands()) {
        well_formed(&workspace(&hand, phi), hand.scale())?;
    }

    #[test]
    fn perimeter_is_the_sum_of_arc_lengths((hand, phi) in hands()) {
        let w = workspace(&hand, phi);
        let sum: f64 = w.region.arcs.iter().map(|a| a.sweep.abs() * a.circle.radius).sum();
        prop_assert!(close(w.region.perimeter, sum, 1e-12, 0.0),
            "{} vs {}", w.region.perimeter, sum);
        prop_assert_eq!(w.region.perimeter == 0.0, w.region.arcs.is_empty());
    }

    #[test]
    fn bbox_holds_every_arc_point_and_is_tight((hand, phi) in hands()) {
        const STEPS: usize = 64;
        let w = workspace(&hand, phi);
        let scale = hand.scale();
        let slack = 1e-12 * scale;
        let Some(bbox) = w.region.bbox else {
            prop_assert!(w.region.arcs.is_empty());
            return Ok(());
        };
        if w.outcome == Outcome::Point {
            let wit = w.witness.as_ref().expect("a point has a witness").point;
            prop_assert_eq!(bbox, [wit.x, wit.y, wit.x, wit.y]);
            return Ok(());
        }
        let within = |b: [f64; 4], p: Point| {
            p.x >= b[0] - slack && p.x <= b[2] + slack && p.y >= b[1] - slack && p.y <= b[3] + slack
        };
        let mut seen = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        let mut sag: f64 = 0.0;
        for arc in &w.region.arcs {
            let own = arc.bbox();
            let mut own_seen = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
            for i in 0..=STEPS {
                let p = arc.point_at(i as f64 / STEPS as f64);
                prop_assert!(within(bbox, p), "{:?} outside the region's box {:?}", p, bbox);
                prop_assert!(within(own, p), "{:?} outside its arc's box {:?}", p, own);
                for s in [&mut seen, &mut own_seen] {
                    s[0] = s[0].min(p.x);
                    s[1] = s[1].min(p.y);
                    s[2] = s[2].max(p.x);
                    s[3] = s[3].max(p.y);
                }
            }
            // Sampling misses an extreme by at most the sagitta of one step.
            let step = arc.sweep.abs() / STEPS as f64;
            let own_sag = arc.circle.radius * (1.0 - (0.5 * step).cos());
            for (b, s) in own.iter().zip(own_seen) {
                prop_assert!((b - s).abs() <= own_sag + slack, "arc box {:?} vs seen {:?}", own, own_seen);
            }
            sag = sag.max(own_sag);
        }
        for (b, s) in bbox.iter().zip(seen) {
            prop_assert!((b - s).abs() <= sag + slack, "box {:?} vs seen {:?}", bbox, seen);
        }
    }
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn tolerance_scales_with_the_problem(exponent in -6.0f64..6.0, x in -10.0f64..10.0) {
        let scale = 10f64.powf(exponent);
        let t = Tolerance::for_scale(scale);
        prop_assert_eq!(t.scale, scale);
        prop_assert_eq!(t.length, Tolerance::RELATIVE * scale);
        prop_assert_eq!(t.angle, Tolerance::RELATIVE);
        prop_assert_eq!(t.area, Tolerance::RELATIVE * scale * scale);
        let a = x * scale;
        prop_assert!(t.same_length(a, a));
        prop_assert!(t.same_length(a, a + 0.5 * t.length));
        prop_assert!(t.same_length(a + 0.5 * t.length, a));
        prop_assert!(!t.same_length(a, a + 2.0 * t.length));
        prop_assert!(!t.same_length(a - 2.0 * t.length, a));
    }

    #[test]
    fn a_hands_tolerance_follows_its_scale((hand, phi) in hands(), k in 0.1f64..10.0) {
        // Scaling every length by k scales the tolerance by k, and the area by k².
        let scaled = PlanarHand { object: None,
            fingers: hand.fingers.iter().map(|f| PlanarFinger {
                base: [f.base[0] * k, f.base[1] * k],
                links: f.links.iter().map(|l| l * k).collect(),
                contact: [f.contact[0] * k, f.contact[1] * k],
                ..Default::default()
            }).collect(),
        };
        let (t, u) = (hand.tolerance(), scaled.tolerance());
        prop_assert!(close(u.scale, k * t.scale, 1e-12, 0.0));
        prop_assert!(close(u.length, k * t.length, 1e-12, 0.0));
        prop_assert!(close(u.area, k * k * t.area, 1e-12, 0.0));
        let (a, b) = (workspace(&hand, phi), workspace(&scaled, phi));
        prop_assert_eq!(a.outcome, b.outcome);
        prop_assert!(close(b.region.area, k * k * a.region.area, 1e-9, 1e-13 * u.scale * u.scale));
    }
}

#[test]
fn tolerance_falls_back_to_unit_scale() {
    for bad in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            Tolerance::for_scale(bad),
            Tolerance::for_scale(1.0),
            "scale {bad}"
        );
    }
    let t = Tolerance::for_scale(1.0);
    assert_eq!(
        (t.scale, t.length, t.angle, t.area),
        (1.0, 1e-9, 1e-9, 1e-9)
    );
}

#[test]
fn the_winding_number_knows_a_plain_annulus() {
    // The oracle of the boundary tests, on a case worked by hand: one annulus (two equal
    // fingers) is an outer circle counter-clockwise and an inner one clockwise.
    let f = PlanarFinger {
        base: [0.2, 0.1],
        links: vec![0.9, 0.4],
        contact: [0.0, 0.0],
        ..Default::default()
    };
    let hand = PlanarHand {
        object: None,
        fingers: vec![f.clone(), f],
    };
    let w = workspace(&hand, 0.0);
    assert_eq!(w.region.arcs.len(), 2);
    let c = Point::new(0.2, 0.1);
    for (r, want) in [
        (0.0, 0.0),
        (0.3, 0.0),
        (0.6, 1.0),
        (1.2, 1.0),
        (1.4, 0.0),
        (5.0, 0.0),
    ] {
        for k in 0..7 {
            let q = c + Point::unit(k as f64) * r;
            let wn = winding(&w.region.arcs, q);
            assert!((wn - want).abs() < 1e-12, "r {r}: winding {wn}");
        }
    }
}

fn finger(base: [f64; 2], links: &[f64], contact: [f64; 2]) -> PlanarFinger {
    PlanarFinger {
        base,
        links: links.to_vec(),
        contact,
        ..Default::default()
    }
}

fn symmetric(l: f64, l1: f64, l2: f64, l3: f64) -> PlanarHand {
    SymmetricHand {
        base_side: l,
        l1,
        l2,
        grasp_radius: l3,
    }
    .hand()
    .expect("valid lengths")
}

/// The degenerate hands of [`degenerate_regions_pass_the_same_checks`], with their φ.
fn degenerate_hands() -> Vec<(&'static str, PlanarHand, f64, Option<f64>)> {
    let k = 1.0 / 3f64.sqrt();
    let cases: Vec<(&str, PlanarHand, f64, Option<f64>)> = vec![
        (
            "coincident centres",
            symmetric(1.0, 0.7, 0.4, k),
            0.0,
            Some(PI * (1.1f64.powi(2) - 0.3f64.powi(2))),
        ),
        (
            "equal links, no hole",
            symmetric(1.0, 0.5, 0.5, 0.2),
            0.3,
            None,
        ),
        (
            "the counterexample to Eq. 23a",
            symmetric(1.0, 1.25, 0.75, k + 0.1),
            0.0,
            None,
        ),
        ("big holes", symmetric(1.0, 2.0, 1.1, k + 0.05), 0.0, None),
        (
            "nearly a point",
            symmetric(1.0, 0.4, 0.2, k + 0.6 - 1e-3),
            0.0,
            None,
        ),
        (
            "a disk with a hole",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[1.25, 0.75], [0.0, 0.0]),
                    finger([0.1, 0.0], &[0.75, 0.75], [0.0, 0.0]),
                ],
            },
            0.0,
            Some(PI * (1.5f64.powi(2) - 0.5f64.powi(2))),
        ),
        (
            "a crescent pinched where a disk touches a hole",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[2.0, 1.0], [0.0, 0.0]),
                    finger([1.0, 0.0], &[1.0, 1.0], [0.0, 0.0]),
                ],
            },
            0.0,
            Some(3.0 * PI),
        ),
        (
            "two components",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[1.1, 0.1], [0.0, 0.0]),
                    finger([1.5, 0.0], &[1.1, 0.1], [0.0, 0.0]),
                ],
            },
            0.0,
            None,
        ),
        (
            "one outer circle shared, inner circles different",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[1.1, 0.4], [0.0, 0.0]),
                    finger([0.0, 0.0], &[0.9, 0.6], [0.0, 0.0]),
                    finger([0.5, 0.0], &[0.9, 0.6], [0.0, 0.0]),
                ],
            },
            0.0,
            None,
        ),
        (
            "touching from outside",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[0.6, 0.4], [0.0, 0.0]),
                    finger([3.0, 0.0], &[1.2, 0.8], [0.0, 0.0]),
                ],
            },
            0.0,
            Some(0.0),
        ),
        (
            "touching a hole from inside",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[2.0, 1.0], [0.0, 0.0]),
                    finger([0.5, 0.0], &[0.3, 0.2], [0.0, 0.0]),
                ],
            },
            0.0,
            Some(0.0),
        ),
        (
            "three links with contacts, turned",
            PlanarHand {
                object: None,
                fingers: vec![
                    finger([0.0, 0.0], &[0.5, 0.9, 0.3], [0.1, 0.2]),
                    finger([1.2, 0.1], &[0.9, 0.3, 0.4], [-0.2, 0.1]),
                    finger([0.4, 1.1], &[0.7, 0.6, 0.2], [0.0, -0.25]),
                ],
            },
            0.4,
            None,
        ),
    ];
    cases
}

#[test]
fn degenerate_regions_pass_the_same_checks() {
    // Coincident and tangent circles, full-circle arcs, holes, two components, a pinch: the
    // cases random hands never produce, through the same three-way and boundary checks, with
    // the area where it is known in closed form.
    let cases = degenerate_hands();
    for (name, hand, phi, area) in cases {
        let w = workspace(&hand, phi);
        let scale = hand.scale();
        if let Some(a) = area {
            assert!(
                (w.region.area - a).abs() <= 1e-9 * scale * scale,
                "{name}: area {} vs {a}",
                w.region.area
            );
        }
        if let Err(e) = well_formed(&w, scale) {
            panic!("{name}: {e}");
        }
        for seed in 1..=4 {
            if let Err(e) = three_ways(&hand, phi, seed) {
                panic!("{name}: {e}");
            }
        }
    }
}

proptest! {
    #![proptest_config(config(192))]

    #[test]
    fn degenerate_hands_moved_by_a_few_tolerances(
        which in any::<prop::sample::Index>(),
        exponent in -12.0f64..-5.0,
        moves in prop::collection::vec((0.0f64..1.0, 0.0..TAU, -1.0f64..1.0), 3),
        seed in any::<u64>(),
    ) {
        // Each degenerate hand with every base moved, and every first link changed, by up to
        // eps: the area moves by at most about perimeter·eps, and the boundary and the sample
        // points pass the same checks as everywhere else.
        let cases = degenerate_hands();
        let (name, hand, phi, _) = &cases[which.index(cases.len())];
        let eps = 10f64.powf(exponent);
        let mut moved = hand.clone();
        for (f, (r, theta, dl)) in moved.fingers.iter_mut().zip(&moves) {
            f.base[0] += eps * r * theta.cos();
            f.base[1] += eps * r * theta.sin();
            f.links[0] += eps * dl;
        }
        let (a, b) = (workspace(hand, *phi), workspace(&moved, *phi));
        let scale = hand.scale();
        let allowed = 4.0 * (a.region.perimeter + b.region.perimeter) * eps + 1e-9 * scale * scale;
        prop_assert!(
            (a.region.area - b.region.area).abs() <= allowed,
            "{}: moved by {:e}, area {} → {} ({:?} → {:?})",
            name, eps, a.region.area, b.region.area, a.outcome, b.outcome
        );
        well_formed(&b, moved.scale())?;
        three_ways(&moved, *phi, seed)?;
    }
}
