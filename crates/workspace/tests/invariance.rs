//! Answers that must not depend on where the hand sits, how large it is, or how many whole
//! turns an angle carries (issue 12: a hand moved to (3e8, −1.5e8) lost 15 % of its area, one
//! scaled by 1e-90 got another orientation range, and `--phi 1e20` another orientation).

use handsynth_workspace::{
    Outcome, PlanarHand, Point, SymmetricHand, constant_orientation, degrees_to_radians,
    feasible_orientations, total_orientation,
};

/// The README's symmetric hand held over ±51.06°, its third finger's contact moved so it is not
/// symmetric.
fn hand() -> PlanarHand {
    let mut h = SymmetricHand {
        base_side: 1.0,
        l1: 0.5,
        l2: 0.45,
        grasp_radius: 1.2,
    }
    .hand()
    .expect("valid");
    h.fingers[2].contact[0] += 0.05;
    h
}

/// `hand` scaled by `s` about the origin, then moved by `t`.
fn moved(hand: &PlanarHand, s: f64, t: [f64; 2]) -> PlanarHand {
    let mut out = hand.clone();
    for f in &mut out.fingers {
        f.base = [s * f.base[0] + t[0], s * f.base[1] + t[1]];
        f.contact = f.contact.map(|v| s * v);
        for l in &mut f.links {
            *l *= s;
        }
    }
    out
}

fn same_intervals(a: &[[f64; 2]], b: &[[f64; 2]], slack: f64) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x[0] - y[0]).abs() <= slack && (x[1] - y[1]).abs() <= slack)
}

#[test]
fn a_hand_scaled_by_any_power_answers_the_same() {
    let h = hand();
    let want = feasible_orientations(&h).expect("valid");
    assert!(!want.intervals.is_empty() && want.total < 6.0, "{want:?}");
    for s in [1e-90, 1e-30, 3.7e-5, 1e5, 1e40, 1e90] {
        let big = moved(&h, s, [0.0, 0.0]);
        let got = feasible_orientations(&big).expect("valid");
        assert!(
            same_intervals(&got.intervals, &want.intervals, 1e-9),
            "scale {s}: {got:?} vs {want:?}"
        );
        for phi in [0.0, 0.3, -1.0] {
            let (w0, w) = (
                constant_orientation(&h, phi).expect("valid"),
                constant_orientation(&big, phi).expect("valid"),
            );
            assert_eq!(w.outcome, w0.outcome, "scale {s}, φ {phi}");
            let area = w.region.area / (s * s);
            assert!(
                (area - w0.region.area).abs() <= 1e-9 * w0.region.area.max(1e-12),
                "scale {s}: {area} vs {}",
                w0.region.area
            );
            // orientation and workspace agree
            let inside = got.intervals.iter().any(|&[a, b]| a <= phi && phi <= b);
            assert_eq!(inside, w.outcome != Outcome::Empty, "scale {s}, φ {phi}");
        }
    }
}

#[test]
fn a_hand_moved_far_from_the_origin_answers_the_same() {
    let h = hand();
    let want = feasible_orientations(&h).expect("valid");
    for t in [[3e8, -1.5e8], [1e9, 0.0], [-2.5e12, 7e11]] {
        let far = moved(&h, 1.0, t);
        // The input itself is rounded: at 1e12 a coordinate is good to about 1e-4.
        let rounding = 4.0 * f64::EPSILON * t[0].abs().max(t[1].abs());
        let got = feasible_orientations(&far).expect("valid");
        assert!(
            same_intervals(&got.intervals, &want.intervals, 1e3 * rounding.max(1e-12)),
            "{t:?}: {got:?} vs {want:?}"
        );
        for phi in [0.0, 0.3, -1.0] {
            let w0 = constant_orientation(&h, phi).expect("valid");
            let w = constant_orientation(&far, phi).expect("valid");
            assert_eq!(w.outcome, w0.outcome, "{t:?}, φ {phi}");
            let relative = (w.region.area - w0.region.area).abs() / w0.region.area.max(1e-12);
            assert!(
                relative <= 1e3 * rounding.max(1e-12),
                "{t:?}, φ {phi}: area {} vs {} ({relative})",
                w.region.area,
                w0.region.area
            );
            if let (Some(a), Some(b)) = (&w.witness, &w0.witness) {
                let back = a.point - Point::new(t[0], t[1]);
                // The witness is any point of the region: it is in the region moved.
                assert!(
                    w0.outcome != Outcome::Region || back.distance(b.point) < 10.0,
                    "{back:?}"
                );
            }
            // The tolerance is the hand's own, not grown with its distance from the origin.
            assert!(w.tolerance.length <= 1e-8, "{t:?}: {:?}", w.tolerance);
        }
        let (a, b) = (0.1, 0.4);
        let (t0, t1) = (
            total_orientation(&h, a, b).expect("valid"),
            total_orientation(&far, a, b).expect("valid"),
        );
        assert_eq!(t1.outcome, t0.outcome);
        assert!(
            (t1.region.area - t0.region.area).abs()
                <= 1e3 * rounding.max(1e-12) * t0.region.area.max(1e-12),
            "{t:?}: total {} vs {}",
            t1.region.area,
            t0.region.area
        );
    }
}

#[test]
fn degrees_carry_whole_turns_exactly() {
    let h = hand();
    // 1e20 is 280 modulo 360, exactly.
    let (a, b) = (
        constant_orientation(&h, degrees_to_radians(1e20)).expect("valid"),
        constant_orientation(&h, 280f64.to_radians()).expect("valid"),
    );
    assert_eq!(a.region.area, b.region.area);
    assert_eq!(a.outcome, b.outcome);
}
