//! Orientation intervals against the symmetric hand's closed form, against dense sampling for
//! random hands, and on intervals far narrower than any sampling step.

mod common;

use std::f64::consts::{PI, TAU};

use common::Rng;
use handsynth_workspace::criteria::exact_rho_set;
use handsynth_workspace::{
    Outcome, PlanarFinger, PlanarHand, SymmetricHand, classify, feasible_orientations,
};

/// The feasible φ of the symmetric hand in closed form: ρ(φ) in the exact ρ set, with
/// ρ² = l3² + L²/3 − (2/√3)·l3·L·cos φ decreasing in cos φ.
fn closed_form(s: &SymmetricHand) -> Vec<[f64; 2]> {
    let (l, l3) = (s.base_side, s.grasp_radius);
    let k = l3 * l3 + l * l / 3.0;
    let m = 2.0 / 3f64.sqrt() * l3 * l;
    let mut out = Vec::new();
    for [lo, hi] in exact_rho_set(s.l1 + s.l2, (s.l1 - s.l2).abs()) {
        // cos φ ∈ [(k − hi²)/m, (k − lo²)/m]
        let (c_lo, c_hi) = ((k - hi * hi) / m, (k - lo * lo) / m);
        if c_lo > 1.0 || c_hi < -1.0 {
            continue;
        }
        let (a, b) = (c_hi.min(1.0).acos(), c_lo.max(-1.0).acos()); // a ≤ |φ| ≤ b
        if a == 0.0 {
            out.push([-b, b]);
        } else {
            out.push([-b, -a]);
            out.push([a, b]);
        }
    }
    out.sort_by(|x, y| x[0].total_cmp(&y[0]));
    out
}

fn symmetric(l1: f64, l2: f64, l3: f64) -> SymmetricHand {
    SymmetricHand {
        base_side: 1.0,
        l1,
        l2,
        grasp_radius: l3,
    }
}

#[test]
fn symmetric_hands_match_the_closed_form() {
    let mut checked = 0;
    for i in 1..=8 {
        for j in 1..=8 {
            for k in 0..=8 {
                let s = symmetric(0.15 * i as f64, 0.15 * j as f64, 0.12 * k as f64);
                let got = feasible_orientations(&s.hand().expect("valid")).expect("valid");
                let want = closed_form(&s);
                let total_want: f64 = want.iter().map(|[a, b]| b - a).sum();
                assert!(
                    (got.total - total_want).abs() < 1e-8,
                    "{s:?}: total {} vs {total_want}\n got {:?}\nwant {want:?}",
                    got.total,
                    got.intervals
                );
                // Every closed-form endpoint is an endpoint found (to 1e-9 rad), except ±π.
                for end in want
                    .iter()
                    .flatten()
                    .filter(|e| (e.abs() - PI).abs() > 1e-9)
                {
                    assert!(
                        got.intervals
                            .iter()
                            .flatten()
                            .any(|g| (g - end).abs() < 1e-9),
                        "{s:?}: endpoint {end} not found in {:?}",
                        got.intervals
                    );
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 576);
}

fn random_hand(rng: &mut Rng, fingers: usize) -> PlanarHand {
    PlanarHand {
        object: None,
        fingers: (0..fingers)
            .map(|_| PlanarFinger {
                base: [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
                links: vec![rng.range(0.2, 1.2), rng.range(0.2, 1.2)],
                contact: [rng.range(-0.6, 0.6), rng.range(-0.6, 0.6)],
                ..Default::default()
            })
            .collect(),
    }
}

#[test]
fn random_hands_agree_with_dense_sampling() {
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15);
    let samples = 720;
    for case in 0..24 {
        let hand = random_hand(&mut rng, 3 + case % 2);
        let set = feasible_orientations(&hand).expect("valid");
        let tol = hand.tolerance();
        for s in 0..samples {
            let phi = -PI + TAU * (s as f64 + 0.5) / samples as f64;
            let near_end = set
                .intervals
                .iter()
                .flatten()
                .any(|e| (e - phi).abs() < 1e-7);
            if near_end {
                continue;
            }
            let inside = set.intervals.iter().any(|[a, b]| *a <= phi && phi <= *b);
            let feasible = classify(&hand.annuli(phi), &tol).0 != Outcome::Empty;
            assert_eq!(
                inside, feasible,
                "case {case}, φ = {phi}: {:?}",
                set.intervals
            );
        }
        assert!(set.total >= 0.0 && set.total <= TAU + 1e-12);
    }
}

#[test]
fn an_interval_narrower_than_any_sampling_step_is_found() {
    // ρ(φ) is least at φ = 0; put that least value a hair under R = l1 + l2, so the object
    // can be held only for |φ| below about 1e-5 rad (and r small, so the holes do not matter).
    let (l1, l2) = (0.5, 0.45);
    let big_r = l1 + l2;
    let l3 = 1.0 / 3f64.sqrt() + big_r - 1e-10;
    let s = symmetric(l1, l2, l3);
    let set = feasible_orientations(&s.hand().expect("valid")).expect("valid");
    assert_eq!(set.intervals.len(), 1, "{:?}", set.intervals);
    let [a, b] = set.intervals[0];
    let want = closed_form(&s);
    assert_eq!(want.len(), 1);
    assert!(
        (a - want[0][0]).abs() < 1e-9 && (b - want[0][1]).abs() < 1e-9,
        "{set:?} vs {want:?}"
    );
    assert!(b - a < 1e-4 && b - a > 0.0, "width {}", b - a);
    // And a design with no feasible orientation at all.
    let none = symmetric(l1, l2, l3 + 1e-6);
    let empty = feasible_orientations(&none.hand().expect("valid")).expect("valid");
    assert!(empty.intervals.is_empty(), "{:?}", empty.intervals);
}

#[test]
fn a_hand_feasible_at_a_single_orientation_gives_a_zero_width_interval() {
    // ρ(0) = R exactly: at φ = 0 the outer circles meet in one point, at any other φ not.
    let (l1, l2) = (0.4, 0.2);
    let s = symmetric(l1, l2, 1.0 / 3f64.sqrt() + l1 + l2);
    let set = feasible_orientations(&s.hand().expect("valid")).expect("valid");
    assert!(set.total < 1e-6, "{set:?}");
    assert!(
        set.intervals
            .iter()
            .all(|[a, b]| a.abs() < 1e-6 && b.abs() < 1e-6),
        "{set:?}"
    );
}

/// Issue 12: near tangency `workspace` said "point" at orientations `orientation` leaves out
/// (a narrow interval of ±1.5e-5 rad, and φ = 3e-5, 5e-5, 1e-4 rad answered "point"). One
/// policy: the workspace at φ is not empty exactly where φ is in the intervals.
#[test]
fn the_workspace_is_not_empty_exactly_at_the_orientations_given() {
    let (l1, l2) = (0.5, 0.45);
    let big_r = l1 + l2;
    for delta in [-1e-8, -3e-9, -1e-9, 0.0, 1e-12, 1e-10, 1e-9, 3e-9, 1e-8] {
        let s = symmetric(l1, l2, 1.0 / 3f64.sqrt() + big_r - delta);
        let hand = s.hand().expect("valid");
        let set = feasible_orientations(&hand).expect("valid");
        let mut phis: Vec<f64> = (-200..=200).map(|k| f64::from(k) * 5e-6).collect();
        for &[a, b] in &set.intervals {
            for e in [a, b] {
                phis.extend([e - 1e-9, e - 1e-11, e + 1e-11, e + 1e-9]);
            }
        }
        phis.extend([3e-5, 5e-5, 1e-4]);
        for phi in phis {
            let inside = set
                .intervals
                .iter()
                .any(|&[a, b]| a - 1e-12 <= phi && phi <= b + 1e-12);
            let w = handsynth_workspace::constant_orientation(&hand, phi).expect("valid");
            assert_eq!(
                w.outcome != Outcome::Empty,
                inside,
                "δ {delta}, φ {phi}: {:?} vs {:?}",
                w.outcome,
                set.intervals
            );
        }
    }
}
