//! Wrong answers found by the property and oracle tests, each with the answer it should give.
//! All but the last were wrong before commit 563dc1a; the last (a near-internal tangency that
//! really crosses twice) until `intersect` stopped merging real crossings.

use std::f64::consts::PI;

use handsynth_workspace::{
    Outcome, PlanarFinger, PlanarHand, SymmetricHand, Workspace, constant_orientation,
};

fn finger(base: [f64; 2], links: &[f64]) -> PlanarFinger {
    PlanarFinger {
        base,
        links: links.to_vec(),
        contact: [0.0, 0.0],
        ..Default::default()
    }
}

fn two_or_more(fingers: Vec<PlanarFinger>) -> PlanarHand {
    PlanarHand {
        object: None,
        fingers,
    }
}

fn at(hand: &PlanarHand, phi: f64) -> Workspace {
    constant_orientation(hand, phi).expect("a valid hand")
}

fn symmetric(l3: f64) -> PlanarHand {
    SymmetricHand {
        base_side: 1.0,
        l1: 0.7,
        l2: 0.4,
        grasp_radius: l3,
    }
    .hand()
    .expect("valid lengths")
}

#[test]
fn the_reports_hand_just_off_coincident_centres() {
    // l3 = L/√3 at φ = 0 puts the three centres together: the area is the annulus,
    // π(1.1² − 0.3²) ≈ 3.5186. Moving l3 or φ by 2e-9 moves the centres ~3.5e-9 apart (just
    // over tol.length ≈ 2.7e-9) and must change the area by ~1e-8; the engine reported 7.04
    // and 10.56, with boundaries that did not close.
    let annulus = PI * (1.1f64.powi(2) - 0.3f64.powi(2));
    let k = 1.0 / 3f64.sqrt();
    for (l3, phi) in [
        (k, 0.0),
        (k + 2e-9, 0.0),
        (k - 3e-9, 0.0),
        (k, 3e-9),
        (k, 5e-9),
    ] {
        let w = at(&symmetric(l3), phi);
        assert!(
            (w.region.area - annulus).abs() < 1e-6,
            "l3 = L/√3 {:+e}, φ = {phi:e}: area {} (expected ≈ {annulus}), {} arcs",
            l3 - k,
            w.region.area,
            w.region.arcs.len()
        );
    }
}

#[test]
fn three_nearly_coincident_disks() {
    // Three reach disks of radius 1.4 whose centres are 2e-9 apart: area ≈ π·1.4² = 6.1575.
    // The engine reported 9.236 (7 arcs); with the centres 3e-9 apart, 7.697.
    for d in [2e-9, 3e-9] {
        let hand = two_or_more(vec![
            finger([0.0, 0.0], &[0.7, 0.7]),
            finger([d, 0.0], &[0.7, 0.7]),
            finger([0.0, d], &[0.7, 0.7]),
        ]);
        let w = at(&hand, 0.0);
        let disk = PI * 1.4 * 1.4;
        assert!(
            (w.region.area - disk).abs() < 1e-6,
            "d = {d:e}: area {} (expected ≈ {disk})",
            w.region.area
        );
    }
}

#[test]
fn a_hole_close_to_the_disk_boundary() {
    // Finger 2's reach disk (radius 2 about (1 − 1e-8, 0)) holds finger 1's hole (radius 1
    // about the origin) 1e-8 inside its edge, and lies inside finger 1's outer circle
    // (radius 3): the workspace is the disk minus the hole, area 4π − π = 3π. The engine
    // traced exactly that (area 3π), found no interior point from the arcs' middles, both of
    // which are 1e-8 from the other circle, and reported Outcome::Point with area 0.
    for e in [5e-9, 1e-8] {
        let hand = two_or_more(vec![
            finger([0.0, 0.0], &[2.0, 1.0]),
            finger([1.0 - e, 0.0], &[1.0, 1.0]),
        ]);
        let w = at(&hand, 0.0);
        assert_eq!(w.outcome, Outcome::Region, "e = {e:e}");
        assert!((w.region.area - 3.0 * PI).abs() < 1e-6, "e = {e:e}");
    }
}

#[test]
fn a_one_link_finger_inside_another_annulus() {
    // A one-link finger (valid input) reaches exactly the circle of radius 2 about (0.1, 0),
    // which lies inside finger 1's annulus 1 ≤ |P| ≤ 3: every point of it is in the
    // workspace (inverse kinematics agrees, e.g. at (2.1, 0)). The engine said Empty, "the
    // annuli of fingers 1 and 2 have no common point".
    let hand = two_or_more(vec![
        finger([0.0, 0.0], &[2.0, 1.0]),
        finger([0.1, 0.0], &[2.0]),
    ]);
    let w = at(&hand, 0.0);
    assert_ne!(w.outcome, Outcome::Empty, "{:?}", w.ruled_out_by);
    assert!(w.witness.is_some());
    // And it is a curve (it was called "a single point", its bounding box one point): the
    // whole circle, of length 4π, box (−1.9, −2)..(2.1, 2).
    assert_eq!(w.outcome, Outcome::Curve);
    assert!(
        (w.region.perimeter - 4.0 * PI).abs() < 1e-12,
        "{}",
        w.region.perimeter
    );
    assert_eq!(w.region.area, 0.0);
    let b = w.region.bbox.expect("a box");
    for (got, want) in b.iter().zip([-1.9, -2.0, 2.1, 2.0]) {
        assert!((got - want).abs() < 1e-12, "{b:?}");
    }
}

#[test]
fn a_one_link_finger_crossing_another_annulus_is_an_arc() {
    // Finger 2 reaches only the unit circle about (1, 0); finger 1 the disk |P| ≤ 1. They
    // share the arc of the circle inside the disk: from 120° to 240° about (1, 0), of length
    // 2π/3, its box x 0 .. 0.5, y −√3/2 .. √3/2.
    let hand = two_or_more(vec![
        finger([0.0, 0.0], &[0.5, 0.5]),
        finger([1.0, 0.0], &[1.0]),
    ]);
    let w = at(&hand, 0.0);
    assert_eq!(w.outcome, Outcome::Curve, "{:?}", w.region);
    assert!(
        (w.region.perimeter - 2.0 * PI / 3.0).abs() < 1e-9,
        "{}",
        w.region.perimeter
    );
    let b = w.region.bbox.expect("a box");
    let h = 3f64.sqrt() / 2.0;
    for (got, want) in b.iter().zip([0.0, -h, 0.5, h]) {
        assert!((got - want).abs() < 1e-9, "{b:?}");
    }
    let p = w.witness.expect("a witness").point;
    assert!((p.distance(handsynth_workspace::Point::new(1.0, 0.0)) - 1.0).abs() < 1e-9);
    assert!(p.norm() <= 1.0 + 1e-9, "{p:?}");
}

#[test]
fn annuli_touching_along_a_whole_circle() {
    // Finger 1 reaches 1 ≤ |P| ≤ 2, finger 2 reaches 2 ≤ |P| ≤ 3 (same centre): they share
    // the circle |P| = 2. The engine said Empty.
    let hand = two_or_more(vec![
        finger([0.0, 0.0], &[1.5, 0.5]),
        finger([0.0, 0.0], &[2.5, 0.5]),
    ]);
    let w = at(&hand, 0.0);
    // A curve, the whole circle (issue 12: it was "a point"; it is a curve of length 4π).
    assert_eq!(w.outcome, Outcome::Curve, "{:?}", w.ruled_out_by);
    assert!((w.region.perimeter - 4.0 * PI).abs() < 1e-9);
    let p = w.witness.expect("a witness").point;
    assert!((p.norm() - 2.0).abs() < 1e-9);
}

#[test]
fn a_thin_lens_is_a_region() {
    // Two reach disks of radius 1 overlapping by a lens 3e-6 wide (1000× tol.length = 3e-9)
    // of area ≈ 6.9e-9: points 1e-6 inside both disks exist, yet the area fell under
    // tol.area = 9e-9 and the outcome was Point, with no boundary.
    let hand = two_or_more(vec![
        finger([0.0, 0.0], &[0.5, 0.5]),
        finger([2.0 - 3e-6, 0.0], &[0.5, 0.5]),
    ]);
    let w = at(&hand, 0.0);
    assert_eq!(w.outcome, Outcome::Region, "area {}", w.region.area);
}

mod perturbed {
    //! The general form of the first three: degenerate hands moved by a few tolerances.

    use super::*;
    use proptest::prelude::*;
    use proptest::test_runner::RngSeed;

    fn cases() -> Vec<(PlanarHand, f64)> {
        vec![
            (symmetric(1.0 / 3f64.sqrt()), 0.0),
            (
                two_or_more(vec![
                    finger([0.0, 0.0], &[1.1, 0.4]),
                    finger([0.0, 0.0], &[1.1, 0.4]),
                    finger([0.0, 0.0], &[1.1, 0.4]),
                ]),
                0.0,
            ),
            (
                two_or_more(vec![
                    finger([0.0, 0.0], &[2.0, 1.0]),
                    finger([1.0, 0.0], &[1.0, 1.0]),
                ]),
                0.0,
            ),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 256,
            rng_seed: RngSeed::Fixed(7),
            failure_persistence: None,
            ..ProptestConfig::default()
        })]

        #[test]
        fn area_is_continuous_near_degenerate_hands(
            which in 0usize..3,
            exponent in -12.0f64..-6.0,
            moves in prop::collection::vec((0.0f64..1.0, 0.0..std::f64::consts::TAU), 3),
        ) {
            let (hand, phi) = &cases()[which];
            let eps = 10f64.powf(exponent);
            let mut moved = hand.clone();
            for (f, (r, theta)) in moved.fingers.iter_mut().zip(&moves) {
                f.base[0] += eps * r * theta.cos();
                f.base[1] += eps * r * theta.sin();
            }
            let (a, b) = (at(hand, *phi), at(&moved, *phi));
            // Moving the circles by at most eps moves the area by at most perimeter·eps.
            let allowed = 2.0 * a.region.perimeter * eps + a.tolerance.area;
            prop_assert!(
                (a.region.area - b.region.area).abs() <= allowed,
                "moved by {:e}: area {} → {} ({:?} → {:?})",
                eps, a.region.area, b.region.area, a.outcome, b.outcome
            );
        }
    }
}

#[test]
fn three_nearly_coincident_annuli_with_slightly_different_radii() {
    // Three copies of the annulus 0.3 ≤ |P| ≤ 1.1, centres ~1.4e-9 apart (tol.length ≈ 1.1e-9)
    // and radii changed by 5e-10 and 7e-10: area π(1.1² − 0.3²) ≈ 3.5186 to within ~1e-8 (the
    // polygon oracle's lower bound is 3.51858). The engine reports 3.40168 from four arcs
    // whose outer ones sweep 6.10 rad and inner ones 6.46 rad — an open boundary. Outer
    // circles of fingers 1 and 2 have d ≈ 1.41e-9 and |R1 − R2| = 5e-10: `intersect` calls
    // them internally tangent (d ≤ gap + tol.length) though they cross twice, and the
    // piece midpoints, now decided exactly, disagree with that single split.
    let hand = two_or_more(vec![
        finger([0.0, 0.0], &[0.7, 0.4]),
        finger([1e-9, 1e-9], &[0.7 - 5e-10, 0.4]),
        finger([-5e-10, 1.5e-9], &[0.7 + 7e-10, 0.4]),
    ]);
    let w = at(&hand, 0.0);
    let annulus = PI * (1.1f64.powi(2) - 0.3f64.powi(2));
    assert!(
        (w.region.area - annulus).abs() < 1e-6,
        "area {} (expected ≈ {annulus}), sweeps {:?}",
        w.region.area,
        w.region.arcs.iter().map(|a| a.sweep).collect::<Vec<_>>()
    );
}

#[test]
fn coincident_centres_moved_by_a_few_tolerances() {
    // Found by `degenerate_hands_moved_by_a_few_tolerances`: the symmetric hand with its three
    // centres together, two bases moved by ~2.4e-9 and one first link shortened by 3e-9. Two of
    // the outer circles were grouped as one curve but still tested with their own geometry,
    // and the area came out 3.5962 instead of ≈ 3.5186. The engine now snaps each group.
    let mut hand = symmetric(1.0 / 3f64.sqrt());
    let eps = 10f64.powf(-8.479284879225679);
    let moves = [
        (0.7368204399531493, 0.0, 0.0),
        (0.0, 0.0, 0.0),
        (0.7392731292923151, 2.4808032482881934, -0.908358358426674),
    ];
    for (f, (r, theta, dl)) in hand.fingers.iter_mut().zip(moves) {
        f.base[0] += eps * r * f64::cos(theta);
        f.base[1] += eps * r * f64::sin(theta);
        f.links[0] += eps * dl;
    }
    let w = at(&hand, 0.0);
    let annulus = PI * (1.1f64.powi(2) - 0.3f64.powi(2));
    assert!(
        (w.region.area - annulus).abs() < 1e-6,
        "area {}",
        w.region.area
    );
}

#[test]
fn a_shared_outer_circle_moved_apart_closes_its_boundary_to_the_tolerance() {
    // Found by a 20,000-case run of `degenerate_hands_moved_by_a_few_tolerances` (seed 11):
    // fingers 1 and 2 share an outer circle, moved ~3e-9 apart (beyond the tolerance, so two
    // circles). Where they and finger 3's outer circle meet, splits of one circle closer than
    // the tolerance merge, so two arcs meet only to within it: the winding number seen from a
    // point 2e-4 from that vertex was off by 1e-6 (= the 1.5e-9 gap seen from 2e-4). Not a
    // wrong answer: the property now allows what the tolerance allows. Pinned here: the gap
    // between consecutive arcs is within the tolerance, and the area is the unmoved one's to
    // perimeter × perturbation.
    let hand = |eps: f64| {
        let moves: [(f64, f64, f64); 3] = [
            (0.05814456728729, 4.801461432063755, 0.31107964655140835),
            (0.7581046676925334, 0.9628506402974899, -0.5428503009846088),
            (0.0, 0.0, 0.0),
        ];
        let mut h = two_or_more(vec![
            finger([0.0, 0.0], &[1.1, 0.4]),
            finger([0.0, 0.0], &[0.9, 0.6]),
            finger([0.5, 0.0], &[0.9, 0.6]),
        ]);
        for (f, (r, theta, dl)) in h.fingers.iter_mut().zip(moves) {
            f.base[0] += eps * r * theta.cos();
            f.base[1] += eps * r * theta.sin();
            f.links[0] += eps * dl;
        }
        h
    };
    let eps = 10f64.powf(-8.430042220866476);
    let (before, after) = (at(&hand(0.0), 0.0), at(&hand(eps), 0.0));
    assert_eq!(after.outcome, Outcome::Region);
    assert!(
        (before.region.area - after.region.area).abs()
            <= 4.0 * (before.region.perimeter + after.region.perimeter) * eps,
        "{} vs {}",
        before.region.area,
        after.region.area
    );
    let arcs = &after.region.arcs;
    for a in arcs {
        let end = a.point_at(1.0);
        let gap = arcs
            .iter()
            .map(|b| b.point_at(0.0).distance(end))
            .fold(f64::INFINITY, f64::min);
        assert!(
            gap <= after.tolerance.length,
            "arc {a:?} ends {gap} from any start"
        );
    }
}

#[test]
fn an_annulus_inside_another_and_touching_its_outer_circle_is_counted_once() {
    // Found by fuzzing `hand_file` (2026-12-24): finger 2's annulus (0.4 to 0.6 about
    // (0.1, 0)) lies inside finger 1's (0.2 to 1.4 about (0.9, 0)), touching its outer circle
    // at (−0.5, 0) and its inner one at (0.7, 0). The outer circles cross, computed, at two
    // points 3.3e-8 apart; the pieces of both between them were accepted, and Green's sum
    // counted the stretch twice: 2.3e-8 above the annulus's area. The core now counts the
    // lens once (`arrangement::lens_partner`), in the engine and the kernel alike.
    let mut hand = two_or_more(vec![
        finger([1.0, 0.0], &[0.6, 0.8]),
        finger([0.0, 0.0], &[0.1, 0.5]),
    ]);
    hand.fingers[0].contact = [0.1, 0.0];
    hand.fingers[1].contact = [-0.1, 0.0];
    let w = at(&hand, 0.0);
    let annulus = PI * (0.6f64.powi(2) - 0.4f64.powi(2));
    assert!(
        (w.region.area - annulus).abs() <= w.tolerance.area,
        "area {} against the annulus's {annulus}",
        w.region.area
    );
    let kernel =
        handsynth_workspace::kernel::intersection_area(&hand.annuli(0.0), &hand.tolerance());
    assert!(
        (kernel - w.region.area).abs() <= 1e-12,
        "kernel {kernel}, engine {}",
        w.region.area
    );
}
