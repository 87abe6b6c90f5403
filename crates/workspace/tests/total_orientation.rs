//! The total-orientation workspace against independent answers: the intersection of many
//! constant-orientation regions (sandwiched by a bound on what lies between the samples), point
//! membership by dense sampling of φ, a full turn's annuli, and a zero-length range.

mod common;

use std::f64::consts::{PI, TAU};

use common::Rng;
use handsynth_workspace::region::{Membership, trace_with};
use handsynth_workspace::total::{SweptAnnulus, SweptMembership, swept_circle_ref, swept_circles};
use handsynth_workspace::workspace::classify_traced;
use handsynth_workspace::{
    Annulus, Outcome, PlanarFinger, PlanarHand, Point, SymmetricHand, classify,
    constant_orientation, total_orientation,
};

/// A three-finger hand that usually has a workspace: bases near a unit triangle, long links,
/// contacts within 0.4 of `P`.
fn random_hand(rng: &mut Rng) -> PlanarHand {
    let bases = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.866]];
    PlanarHand {
        object: None,
        fingers: bases
            .iter()
            .map(|b| {
                let (rho, angle) = (rng.range(0.05, 0.4), rng.range(-PI, PI));
                PlanarFinger {
                    base: [b[0] + rng.range(-0.1, 0.1), b[1] + rng.range(-0.1, 0.1)],
                    links: vec![rng.range(0.3, 0.9), rng.range(0.2, 0.8)],
                    contact: [rho * angle.cos(), rho * angle.sin()],
                    ..Default::default()
                }
            })
            .collect(),
    }
}

/// Area of the total-orientation workspace of hand-swept annuli with outer radii grown by
/// `grow` and inner radii shrunk by `shrink`.
fn swept_area(swept: &[SweptAnnulus], grow: f64, shrink: f64, hand: &PlanarHand) -> f64 {
    let swept: Vec<SweptAnnulus> = swept
        .iter()
        .map(|s| SweptAnnulus {
            outer: s.outer + grow,
            inner: (s.inner - shrink).max(0.0),
            ..*s
        })
        .collect();
    let tol = hand.tolerance();
    let (circles, tangencies) = swept_circles(&swept, &tol);
    let m = SweptMembership { swept: &swept, tol };
    let region = trace_with(&circles, &tangencies, &m, &tol);
    classify_traced(region, &circles, &m, &tol).1.area
}

/// The intersection of the annuli at `k` orientations evenly spread over `[a, b]`, exactly.
fn sampled_area(hand: &PlanarHand, a: f64, b: f64, k: usize) -> f64 {
    let annuli: Vec<Annulus> = (0..k)
        .flat_map(|j| hand.annuli(a + (b - a) * j as f64 / (k - 1) as f64))
        .collect();
    classify(&annuli, &hand.tolerance()).1.area
}

/// Between two samples `h` apart where `|P − C(φ)|² ≤ R²`, it exceeds `R²` by at most
/// `h²·max g''/8` with `g'' = 2dρ cos(·) ≤ 2dρ` (and dually for the inner radius): so the
/// sampled intersection lies in the exact workspace of radii `√(R² + h²dρ/4)` and
/// `√(r² − h²dρ/4)`, with `d` at most the farthest the region reaches from a base.
fn sampling_slack(hand: &PlanarHand, swept: &[SweptAnnulus], h: f64) -> (f64, f64) {
    let d_max = swept
        .iter()
        .map(|s| s.outer + 2.0 * s.rho)
        .fold(0.0, f64::max);
    let rho_max = swept.iter().map(|s| s.rho).fold(0.0, f64::max);
    let e = h * h * d_max * rho_max / 4.0;
    let grow = swept
        .iter()
        .map(|s| (s.outer * s.outer + e).sqrt() - s.outer)
        .fold(0.0, f64::max);
    let shrink = swept
        .iter()
        .map(|s| s.inner - (s.inner * s.inner - e).max(0.0).sqrt())
        .fold(0.0, f64::max);
    let _ = hand;
    (grow, shrink)
}

#[test]
fn the_exact_region_is_sandwiched_by_many_constant_orientation_regions() {
    let mut rng = Rng::new(7);
    let mut checked = 0;
    for case in 0..24 {
        let hand = random_hand(&mut rng);
        let a = rng.range(-PI, PI);
        let b = a + rng.range(0.05, 1.2);
        let exact = total_orientation(&hand, a, b).expect("valid");
        let mut previous = f64::INFINITY;
        let mut excess = Vec::new();
        // 9, 17, 33 samples: each set holds the one before, so the areas shrink towards the
        // exact one.
        for k in [9, 17, 33] {
            let sampled = sampled_area(&hand, a, b, k);
            let (grow, shrink) = sampling_slack(&hand, &exact.swept, (b - a) / (k - 1) as f64);
            let upper = swept_area(&exact.swept, grow, shrink, &hand);
            let slack = 1e-9;
            assert!(
                exact.region.area <= sampled + slack,
                "case {case}, k {k}: exact {} > sampled {sampled}",
                exact.region.area
            );
            assert!(
                sampled <= upper + slack,
                "case {case}, k {k}: sampled {sampled} > bound {upper} (grow {grow}, shrink {shrink})"
            );
            assert!(
                sampled <= previous + slack,
                "case {case}: more samples, more area"
            );
            previous = sampled;
            excess.push(sampled - exact.region.area);
        }
        // In these 24 cases the excess falls with the square of the step: a quarter of the
        // step, a sixteenth of the excess (a sixth allowed). A region off by a constant would
        // not converge so. This is not a law for every hand: where the critical orientation
        // sits near an early sample the excess falls in jumps (one case of another generator:
        // 7.1e-7 at 9 and 17 samples, 6.7e-7 at 33, 1.3e-7 at 65, 3.3e-8 at 129); only the
        // sandwich above is a bound.
        assert!(
            excess[2] <= excess[0] / 6.0 + 1e-12,
            "case {case}: excess {excess:?} does not converge quadratically"
        );
        if exact.outcome == Outcome::Region {
            checked += 1;
        }
    }
    assert!(checked >= 8, "only {checked} cases had a region");
}

#[test]
fn membership_agrees_with_dense_sampling_of_the_orientations() {
    let mut rng = Rng::new(11);
    let (mut inside, mut outside) = (0, 0);
    for _ in 0..12 {
        let hand = random_hand(&mut rng);
        let a = rng.range(-PI, PI);
        let b = a + rng.range(0.0, 2.0);
        let total = total_orientation(&hand, a, b).expect("valid");
        let m = SweptMembership {
            swept: &total.swept,
            tol: total.tolerance,
        };
        const STEPS: usize = 4000;
        for _ in 0..200 {
            let p = Point::new(rng.range(-0.5, 1.5), rng.range(-0.6, 1.4));
            // The least margin over the sampled orientations of every finger's annulus.
            let margin = (0..=STEPS)
                .flat_map(|j| hand.annuli(a + (b - a) * j as f64 / STEPS as f64))
                .map(|an| {
                    let d = p.distance(an.center);
                    let inner = if an.inner > 0.0 {
                        d - an.inner
                    } else {
                        f64::INFINITY
                    };
                    (an.outer - d).min(inner)
                })
                .fold(f64::INFINITY, f64::min);
            // Between samples the distances move by at most ρ·step: trust margins beyond it.
            let step = (b - a) / STEPS as f64 * 0.5;
            if margin > step {
                assert!(m.contains(p), "{p:?} is in every sampled annulus");
                inside += 1;
            } else if margin < 0.0 {
                assert!(!m.contains(p), "{p:?} leaves an annulus at a sample");
                outside += 1;
            }
        }
    }
    assert!(inside > 100 && outside > 100, "{inside} in, {outside} out");
}

#[test]
fn the_distance_range_to_the_arc_of_centres_is_its_extremes() {
    let mut rng = Rng::new(3);
    for _ in 0..2000 {
        let s = SweptAnnulus {
            base: Point::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)),
            rho: rng.range(0.0, 1.0),
            start: rng.range(0.0, TAU),
            sweep: rng.range(0.0, TAU),
            outer: 1.0,
            inner: 0.5,
        };
        let p = Point::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
        let (far, near) = s.distance_range(p);
        let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
        for j in 0..=20_000 {
            let c = s.base + Point::unit(s.start + s.sweep * j as f64 / 20_000.0) * s.rho;
            let d = p.distance(c);
            hi = hi.max(d);
            lo = lo.min(d);
        }
        // Sampling can only miss the extremes, by at most ρ·(half a step).
        let slack = s.rho * s.sweep / 20_000.0 + 1e-12;
        assert!(far >= hi - 1e-12 && far <= hi + slack, "{s:?} {p:?}: far");
        assert!(
            near <= lo + 1e-12 && near >= lo - slack,
            "{s:?} {p:?}: near"
        );
    }
}

#[test]
fn a_zero_length_range_is_the_constant_orientation_workspace() {
    let mut rng = Rng::new(5);
    for _ in 0..30 {
        let hand = random_hand(&mut rng);
        let phi = rng.range(-PI, PI);
        let total = total_orientation(&hand, phi, phi).expect("valid");
        let constant = constant_orientation(&hand, phi).expect("valid");
        assert_eq!(total.outcome, constant.outcome);
        let scale = constant.region.area.max(1e-12);
        assert!(
            (total.region.area - constant.region.area).abs() <= 1e-9 * scale.max(1.0),
            "{} vs {}",
            total.region.area,
            constant.region.area
        );
    }
}

#[test]
fn a_tiny_range_is_close_to_the_constant_orientation_workspace() {
    let mut rng = Rng::new(9);
    for _ in 0..20 {
        let hand = random_hand(&mut rng);
        let phi = rng.range(-PI, PI);
        let constant = constant_orientation(&hand, phi).expect("valid").region;
        let total = total_orientation(&hand, phi, phi + 1e-6)
            .expect("valid")
            .region;
        assert!(total.area <= constant.area + 1e-12);
        // Each boundary point moves by at most ρ·1e-6.
        assert!(
            constant.area - total.area <= constant.perimeter * 0.4e-6 * 1.01 + 1e-12,
            "{} vs {}",
            total.area,
            constant.area
        );
    }
}

#[test]
fn a_full_turn_leaves_annuli_about_the_bases() {
    // Contacts no farther from P than the inner radius: the near disk d ≤ ρ − r is empty, so
    // each finger leaves the annulus ρ + r ≤ d ≤ R − ρ about its base.
    let hand = PlanarHand {
        object: None,
        fingers: vec![
            PlanarFinger {
                base: [0.0, 0.0],
                links: vec![1.0, 0.7],
                contact: [0.2, 0.1],
                ..Default::default()
            },
            PlanarFinger {
                base: [1.0, 0.0],
                links: vec![0.9, 0.6],
                contact: [-0.1, 0.25],
                ..Default::default()
            },
            PlanarFinger {
                base: [0.5, 0.8],
                links: vec![0.8, 0.55],
                contact: [0.0, -0.2],
                ..Default::default()
            },
        ],
    };
    let annuli: Vec<Annulus> = hand
        .fingers
        .iter()
        .map(|f| {
            let rho = f.contact_vector().norm();
            assert!(rho <= f.inner_radius());
            Annulus {
                center: f.base_point(),
                outer: f.outer_radius() - rho,
                inner: f.inner_radius() + rho,
            }
        })
        .collect();
    let want = classify(&annuli, &hand.tolerance()).1.area;
    for (a, b) in [(0.0, TAU), (-1.0, 7.0), (3.0, 3.0 + 4.0 * PI)] {
        let total = total_orientation(&hand, a, b).expect("valid");
        assert!(total.full_turn);
        assert!(
            (total.region.area - want).abs() < 1e-12,
            "{} vs {want}",
            total.region.area
        );
    }
    assert!(want > 0.1);
}

#[test]
fn a_full_turn_with_a_far_contact_keeps_the_disk_near_the_base() {
    // ρ > r: the finger also reaches every orientation from within ρ − r of its base.
    let hand = PlanarHand {
        object: None,
        fingers: vec![
            PlanarFinger {
                base: [0.0, 0.0],
                links: vec![1.0, 1.0],
                contact: [0.5, 0.0],
                ..Default::default()
            },
            PlanarFinger {
                base: [0.0, 0.0],
                links: vec![1.0, 1.0],
                contact: [0.0, 0.5],
                ..Default::default()
            },
        ],
    };
    // Both fingers: d ≤ 2 − 0.5 and (d ≥ 0.5 or d ≤ 0.5): every d ≤ 1.5.
    let total = total_orientation(&hand, 0.0, TAU).expect("valid");
    assert!((total.region.area - PI * 1.5 * 1.5).abs() < 1e-9);
    let with_inner = PlanarHand {
        object: None,
        fingers: hand
            .fingers
            .iter()
            .map(|f| PlanarFinger {
                links: vec![1.2, 0.9],
                ..f.clone()
            })
            .collect(),
    };
    // R = 2.1, r = 0.3, ρ = 0.5: d ≤ 1.6 and (d ≥ 0.8 or d ≤ 0.2).
    let total = total_orientation(&with_inner, -PI, PI).expect("valid");
    let want = PI * (1.6f64.powi(2) - 0.8f64.powi(2) + 0.2f64.powi(2));
    assert!(
        (total.region.area - want).abs() < 1e-9,
        "{} vs {want}",
        total.region.area
    );
}

#[test]
fn growing_the_range_shrinks_the_region_and_every_orientation_holds_the_witness() {
    let s = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    };
    let hand = s.hand().expect("valid");
    let mut previous = f64::INFINITY;
    for half in [0.0, 5.0, 10.0, 20.0, 40.0, 80.0f64] {
        let (a, b) = ((20.0 - half).to_radians(), (20.0 + half).to_radians());
        let total = total_orientation(&hand, a, b).expect("valid");
        assert!(total.region.area <= previous + 1e-12);
        previous = total.region.area;
        if let Some([start, end]) = &total.witness {
            assert_eq!(start.point, end.point);
            let p = start.point;
            for j in 0..=1000 {
                let phi = a + (b - a) * j as f64 / 1000.0;
                for an in hand.annuli(phi) {
                    let d = p.distance(an.center);
                    assert!(d <= an.outer + 1e-9 && d >= an.inner - 1e-9);
                }
            }
        }
        for arc in &total.region.arcs {
            let (finger, _) = swept_circle_ref(arc.index);
            assert!((1..=3).contains(&finger));
        }
    }
}

#[test]
fn bad_ranges_are_refused() {
    let hand = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    }
    .hand()
    .expect("valid");
    assert!(total_orientation(&hand, 1.0, 0.5).is_err());
    assert!(total_orientation(&hand, f64::NAN, 0.5).is_err());
    assert!(total_orientation(&hand, 0.0, f64::INFINITY).is_err());
}

#[test]
fn moving_and_turning_the_hand_moves_the_region_and_shifts_the_range() {
    let mut rng = Rng::new(13);
    for _ in 0..30 {
        let hand = random_hand(&mut rng);
        let (a, b) = {
            let a = rng.range(-PI, PI);
            (a, a + rng.range(0.0, 1.5))
        };
        let (psi, shift) = (
            rng.range(-PI, PI),
            Point::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)),
        );
        // C_i(φ) = E_i − R(φ)p_i: turning the bases by ψ turns C_i(φ + ψ) with them.
        let moved = PlanarHand {
            object: None,
            fingers: hand
                .fingers
                .iter()
                .map(|f| {
                    let e = f.base_point().rotated(psi) + shift;
                    PlanarFinger {
                        base: [e.x, e.y],
                        ..f.clone()
                    }
                })
                .collect(),
        };
        let here = total_orientation(&hand, a, b).expect("valid");
        let there = total_orientation(&moved, a + psi, b + psi).expect("valid");
        assert_eq!(here.outcome, there.outcome);
        let scale = moved.tolerance().scale;
        assert!(
            (here.region.area - there.region.area).abs() <= 1e-9 * scale * scale,
            "{} vs {}",
            here.region.area,
            there.region.area
        );
    }
}

#[test]
fn a_contact_at_p_and_equal_links_are_handled() {
    // Finger 1 touches the object at P itself: its annulus does not move as the object turns.
    // Finger 2 has equal links: no inner circle.
    let hand = PlanarHand {
        object: None,
        fingers: vec![
            PlanarFinger {
                base: [0.0, 0.0],
                links: vec![0.8, 0.5],
                contact: [0.0, 0.0],
                ..Default::default()
            },
            PlanarFinger {
                base: [1.0, 0.0],
                links: vec![0.6, 0.6],
                contact: [0.2, 0.0],
                ..Default::default()
            },
        ],
    };
    let total = total_orientation(&hand, 0.0, TAU).expect("valid");
    // Finger 1: 0.3 ≤ d ≤ 1.3 about (0, 0). Finger 2 over a full turn: d ≤ 1.0 about (1, 0)
    // (and d ≥ 0.2 + 0 or d ≤ 0.2 − 0: every d).
    let want = classify(
        &[
            Annulus {
                center: Point::new(0.0, 0.0),
                outer: 1.3,
                inner: 0.3,
            },
            Annulus {
                center: Point::new(1.0, 0.0),
                outer: 1.0,
                inner: 0.0,
            },
        ],
        &hand.tolerance(),
    )
    .1
    .area;
    assert!(
        (total.region.area - want).abs() < 1e-9,
        "{} vs {want}",
        total.region.area
    );
}

#[test]
fn an_empty_workspace_names_the_fingers_that_rule_it_out() {
    // Finger 2's contact is farther from P than its reach can swing round: alone it cannot
    // follow a half turn (no point is within R = 1 of both ends of an arc of radius 1.5).
    let hand = PlanarHand {
        object: None,
        fingers: vec![
            PlanarFinger {
                base: [0.0, 0.0],
                links: vec![1.0, 0.8],
                contact: [0.1, 0.0],
                ..Default::default()
            },
            PlanarFinger {
                base: [1.0, 0.0],
                links: vec![0.6, 0.4],
                contact: [1.5, 0.0],
                ..Default::default()
            },
        ],
    };
    let total = total_orientation(&hand, 0.0, PI).expect("valid");
    assert_eq!(total.outcome, Outcome::Empty);
    let why = total.ruled_out_by.expect("a reason");
    assert_eq!(why.fingers, vec![2]);
    // The same hand over a short range has a workspace, and no reason is given.
    let short = total_orientation(&hand, 0.0, 0.1).expect("valid");
    assert_eq!(short.outcome, Outcome::Region);
    assert!(short.ruled_out_by.is_none());
}

/// Issue 12: over a range of about 1e-6° the region came out larger than the
/// constant-orientation workspace at the range's start (its boundary arcs failed to close). A
/// sub-range's workspace holds the range's, so its area is never smaller, and a range's
/// workspace lies in the one at each orientation of the range; checked on random hands with
/// ranges from a full turn down to 1e-10 rad.
#[test]
fn a_sub_range_never_has_the_smaller_workspace() {
    let mut rng = Rng::new(0x5eed_0012);
    let mut regions = 0;
    for case in 0..60 {
        let hand = random_hand(&mut rng);
        let a = rng.range(-PI, PI);
        let width = [1.0, 0.3, 1e-2, 1e-5, 1.7e-8, 1e-10][case % 6];
        let b = a + width;
        let (c, d) = {
            let (x, y) = (rng.range(a, b), rng.range(a, b));
            (x.min(y), x.max(y))
        };
        let range = total_orientation(&hand, a, b).expect("valid");
        let slack = range.tolerance.area;
        for (what, sub) in [
            (
                "sub-range",
                total_orientation(&hand, c, d).expect("valid").region.area,
            ),
            (
                "start",
                constant_orientation(&hand, a).expect("valid").region.area,
            ),
            (
                "end",
                constant_orientation(&hand, b).expect("valid").region.area,
            ),
            (
                "zero range",
                total_orientation(&hand, c, c).expect("valid").region.area,
            ),
        ] {
            assert!(
                sub >= range.region.area - slack,
                "case {case}, [{a}, {b}] ⊇ {what} [{c}, {d}]: area {} above {sub} ({hand:?})",
                range.region.area
            );
        }
        if range.outcome != Outcome::Empty {
            let sub = total_orientation(&hand, c, d).expect("valid");
            assert_ne!(sub.outcome, Outcome::Empty, "case {case}");
        }
        regions += usize::from(range.outcome == Outcome::Region);
    }
    assert!(regions >= 20, "only {regions} cases had a region");
}

/// Fuzzing's finding F3 (fuzz/RESULTS.md): a range's workspace larger than a sub-range's, by
/// 6900 tolerances (a contact 1.6 tolerances from P, whose base circle and end circle are
/// tangent by construction and were both traced) and by 5 (a range of 1.5e-7 rad).
#[test]
fn fuzzing_finding_f3_a_range_never_beats_its_sub_ranges() {
    let f = |base: [f64; 2], l: f64, contact: [f64; 2]| PlanarFinger {
        base,
        links: vec![l, l],
        contact,
        ..Default::default()
    };
    let small_contact = PlanarHand {
        object: None,
        fingers: vec![
            f(
                [-1000.0, 1847.0588235294115],
                951.5686274509803,
                [-7.916241886074711e-6, -9.694600287057601e-22],
            ),
            f(
                [1847.0588235294115, 1847.0588235294115],
                951.5686274509803,
                [-450.37383618958444, 149.4087068867234],
            ),
        ],
    };
    let tiny_range = PlanarHand {
        object: None,
        fingers: vec![
            f(
                [0.0001, 0.0001],
                0.001,
                [0.00025559947417695905, 0.00013322347231456072],
            ),
            f(
                [0.001015295410136528, 1.529411764705882e-5],
                0.001,
                [-0.0005, 6.123233995736766e-20],
            ),
        ],
    };
    for (hand, a, b, c, d) in [
        (
            &small_contact,
            2.821184288980721,
            2.8212797868100394,
            2.821184288980721,
            2.821184288980721,
        ),
        (
            &tiny_range,
            0.48047887643137965,
            0.48047903068497455,
            0.48047887643137965,
            0.4804788767471099,
        ),
        (&small_contact, 0.5, 3.5, 1.0, 1.2),
        (&small_contact, 0.5, 6.0, 0.5, 0.5),
    ] {
        let range = total_orientation(hand, a, b).expect("valid");
        let sub = total_orientation(hand, c, d).expect("valid");
        let start = constant_orientation(hand, a).expect("valid");
        for (what, area) in [("sub-range", sub.region.area), ("start", start.region.area)] {
            assert!(
                range.region.area <= area + range.tolerance.area,
                "{what}: range {} above {area} (tol.area {})",
                range.region.area,
                range.tolerance.area
            );
        }
    }
}

/// Fuzzing's findings F3 (its rest: a range of 1.3e-7 rad where a finger's hole of 6.6
/// tolerances kept the short-range rule off; 21 tolerances of area), F8 (two fingers whose
/// circles are 13 tolerances apart; 7 tolerances) and F10 (a zero-length range answered Point
/// where the constant-orientation workspace at its one orientation is Empty), fuzz/RESULTS.md.
#[test]
fn fuzzing_findings_f3_f8_f10_a_range_never_beats_its_sub_ranges() {
    let f = |base: [f64; 2], links: &[f64], contact: [f64; 2]| PlanarFinger {
        base,
        links: links.to_vec(),
        contact,
        ..Default::default()
    };
    let small_hole = PlanarHand {
        object: None,
        fingers: vec![
            f(
                [3.4117647058823533, 3.4117265589096863],
                &[89.94117647058823, 42.44117241176804],
                [-6.936359175192369, 5.442251035757737],
            ),
            f(
                [90.0, 9.999694828875292],
                &[62.37254901960784, 62.37254901960784],
                [36.71025250635859, 9.20949291273299],
            ),
            f(
                [46.98039215686274, 83.58039215686274],
                &[38.15686418282726, 38.15686274509804],
                [39.71334094738662, 30.378455372132162],
            ),
        ],
    };
    let twin = |contact: [f64; 2]| {
        f(
            [18.470588235294116, 18.470588235294116],
            &[9.515686274509804, 9.515686274509804],
            contact,
        )
    };
    let near_twins = PlanarHand {
        object: None,
        fingers: vec![
            twin([-4.5037382635381205, 1.4940873653542437]),
            twin([-4.503738361895844, 1.4940870688672339]),
        ],
    };
    let touching = PlanarHand {
        object: None,
        fingers: vec![
            f(
                [-1.0, 2.0],
                &[1.0, 1.0],
                [-0.4999999999999755, 1.5653223434680773e-7],
            ),
            f(
                [-0.4140625005620677, 2.0],
                &[1.0, 0.9999995470046996],
                [-0.5, 6.123233995736766e-17],
            ),
            f(
                [2.0, 2.0],
                &[1.0],
                [-0.4999999962746749, -1.8652205380600525e-7],
            ),
            f(
                [2.0, 1.9999552965164082],
                &[1.0, 1.0],
                [-0.5, 6.123233995736766e-17],
            ),
        ],
    };
    let rank = |o: Outcome| match o {
        Outcome::Empty => 0,
        Outcome::Point => 1,
        Outcome::Curve => 2,
        Outcome::Region => 3,
    };
    for (what, hand, a, b, c, d) in [
        (
            "F3",
            &small_hole,
            -0.948637781672212,
            -0.9486376514725029,
            -0.948637781672212,
            -0.948637781672212,
        ),
        (
            "F8",
            &near_twins,
            2.8212734026355397,
            9.099932209144807,
            2.8212734026355397,
            9.099544106135225,
        ),
        (
            "F10",
            &touching,
            -3.141496781253446,
            -3.141496781253446,
            -3.141496781253446,
            -3.141496781253446,
        ),
    ] {
        let range = total_orientation(hand, a, b).expect("valid");
        let sub = total_orientation(hand, c, d).expect("valid");
        let at_c = constant_orientation(hand, c).expect("valid");
        for (of, outcome, area) in [
            ("sub-range", sub.outcome, sub.region.area),
            ("constant", at_c.outcome, at_c.region.area),
        ] {
            assert!(
                range.region.area <= area + range.tolerance.area,
                "{what}, {of}: range {} above {area} (tol.area {})",
                range.region.area,
                range.tolerance.area
            );
            assert!(
                rank(range.outcome) <= rank(outcome),
                "{what}, {of}: range {:?}, {of} {outcome:?}",
                range.outcome
            );
        }
    }
}

/// Fuzzing's F13 (fuzz/RESULTS.md): over a turn 9e-9 rad short of full, a finger's hole is a
/// loop of its circle `ρ + r` closed by end-circle pieces 3.5 tolerances long; with one of
/// them missing, the first spur rule dropped the whole loop as leading nowhere, and the range's
/// workspace lost the hole (3.4 times its sub-range's area). A lone arc is a gap, not a copy.
#[test]
fn fuzzing_finding_f13_a_hole_is_never_dropped_as_a_spur() {
    let f = |base: [f64; 2], links: [f64; 2], contact: [f64; 2]| PlanarFinger {
        base,
        links: links.to_vec(),
        contact,
        ..Default::default()
    };
    let twin = f(
        [4.70588235294116e-5, 4.70588235294116e-5],
        [0.0003815686274509804, 0.0003815686274509804],
        [0.00010170267314715946, -0.00014181057061963463],
    );
    let hand = PlanarHand {
        object: None,
        fingers: vec![
            twin.clone(),
            twin,
            f(
                [4.7058827720363186e-5, 4.70588235294116e-5],
                [0.0003815686274509804, 0.0007055407477788489],
                [0.00010170288558326694, -0.0001418104182660119],
            ),
        ],
    };
    let (a, b) = (-3.1389317665239753, 3.144253531958867);
    let range = total_orientation(&hand, a, b).expect("valid");
    let sub = total_orientation(&hand, a, 2.113474246696586).expect("valid");
    let slack = range.tolerance.length * range.region.perimeter.max(sub.region.perimeter);
    assert!(
        range.region.area <= sub.region.area + slack.max(range.tolerance.area),
        "range {} above its sub-range's {}",
        range.region.area,
        sub.region.area
    );
    // The full turn's closed form: finger 1's disk d ≤ R − ρ less finger 3's hole d < ρ + r.
    let full = total_orientation(&hand, a, a + 7.0).expect("valid");
    assert!(
        (range.region.area - full.region.area).abs() <= 1e-3 * full.region.area,
        "range {} against the full turn's {}",
        range.region.area,
        full.region.area
    );
}
