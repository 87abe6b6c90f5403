//! The constant-orientation workspace, one test per geometric case, degenerate ones included.

use std::f64::consts::{PI, TAU};

use handsynth_workspace::criteria::{best_clearance, exact_nonempty, report_eq20_holds};
use handsynth_workspace::{
    Outcome, PlanarFinger, PlanarHand, Point, SymmetricHand, constant_orientation, forward,
};

fn symmetric(l: f64, l1: f64, l2: f64, l3: f64) -> SymmetricHand {
    SymmetricHand {
        base_side: l,
        l1,
        l2,
        grasp_radius: l3,
    }
}

fn hand(fingers: &[([f64; 2], &[f64], [f64; 2])]) -> PlanarHand {
    PlanarHand {
        object: None,
        fingers: fingers
            .iter()
            .map(|(base, links, contact)| PlanarFinger {
                base: *base,
                links: links.to_vec(),
                contact: *contact,
                ..Default::default()
            })
            .collect(),
    }
}

/// Every witness configuration puts every tip on its contact point.
fn assert_witness_reaches(h: &PlanarHand, phi: f64) {
    let w = constant_orientation(h, phi).expect("valid hand");
    let witness = w.witness.expect("a non-empty workspace has a witness");
    for (f, pose) in h.fingers.iter().zip(&witness.fingers) {
        assert!(pose.tip.distance(f.tip_target(witness.point, phi)) < 1e-12);
        for c in &pose.configurations {
            let tip = *forward(f, c).last().expect("tip");
            assert!(tip.distance(pose.tip) < 1e-9, "{tip:?} vs {:?}", pose.tip);
        }
    }
}

#[test]
fn design_notes_counterexample_has_area_about_ten_and_a_half() {
    // L = 1, l1 = 1.25, l2 = 0.75, l3 = 1/√3 + 0.1, φ = 0: the report's Eq. 23a says no.
    let s = symmetric(1.0, 1.25, 0.75, 1.0 / 3f64.sqrt() + 0.1);
    let h = s.hand().expect("valid");
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Region);
    assert!((w.region.area - 10.5).abs() < 0.1, "area {}", w.region.area);
    assert!(!report_eq20_holds(&s, 0.0));
    assert_witness_reaches(&h, 0.0);
}

#[test]
fn the_issue_example_l3_0_6774() {
    let s = symmetric(1.0, 1.25, 0.75, 0.6774);
    let w = constant_orientation(&s.hand().expect("valid"), 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Region);
    assert!(w.region.area > 10.0);
    assert!(!report_eq20_holds(&s, 0.0));
}

#[test]
fn coincident_centres_give_the_whole_annulus() {
    // l3 = L/√3 at φ = 0: all three centres at the base triangle's centre.
    let (l1, l2) = (0.7, 0.4);
    let h = symmetric(1.0, l1, l2, 1.0 / 3f64.sqrt())
        .hand()
        .expect("valid");
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Region);
    let annulus = PI * ((l1 + l2) * (l1 + l2) - (l1 - l2) * (l1 - l2));
    assert!(
        (w.region.area - annulus).abs() < 1e-9 * annulus,
        "{} vs {annulus}",
        w.region.area
    );
    assert_eq!(
        w.region.arcs.len(),
        2,
        "one outer and one inner circle, whole"
    );
    assert_witness_reaches(&h, 0.0);
}

#[test]
fn equal_links_leave_no_hole() {
    let h = symmetric(1.0, 0.5, 0.5, 0.2).hand().expect("valid");
    let w = constant_orientation(&h, 0.3).expect("valid");
    assert_eq!(w.outcome, Outcome::Region);
    assert!(
        w.region.arcs.iter().all(|a| a.sweep > 0.0),
        "only outer arcs"
    );
    assert!(w.annuli.iter().all(|a| a.inner == 0.0));
}

#[test]
fn tangent_outer_circles_meet_in_a_point() {
    // Two fingers whose reach disks touch from outside.
    let h = hand(&[
        ([0.0, 0.0], &[0.6, 0.4], [0.0, 0.0]),
        ([3.0, 0.0], &[1.2, 0.8], [0.0, 0.0]),
    ]);
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Point);
    let p = w.witness.expect("witness").point;
    assert!(p.distance(Point::new(1.0, 0.0)) < 1e-9);
    assert_eq!(w.region.area, 0.0);
}

#[test]
fn tangent_inner_and_outer_circles_meet_in_a_point() {
    // Finger 2's reach disk touches finger 1's hole from inside.
    let h = hand(&[
        ([0.0, 0.0], &[2.0, 1.0], [0.0, 0.0]),
        ([0.5, 0.0], &[0.3, 0.2], [0.0, 0.0]),
    ]);
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Point);
    assert!(
        w.witness
            .expect("witness")
            .point
            .distance(Point::new(1.0, 0.0))
            < 1e-9
    );
}

#[test]
fn region_shrinking_to_a_point() {
    // Symmetric hand with ρ = R: the three outer circles pass through the centre only.
    let (l1, l2) = (0.4, 0.2);
    let l3 = 1.0 / 3f64.sqrt() + (l1 + l2);
    let s = symmetric(1.0, l1, l2, l3);
    assert!((s.centre_circumradius(0.0) - (l1 + l2)).abs() < 1e-12);
    let w = constant_orientation(&s.hand().expect("valid"), 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Point, "{:?}", w.region.area);
    let centre = Point::new(0.5, 0.5 / 3f64.sqrt());
    assert!(w.witness.expect("witness").point.distance(centre) < 1e-6);
    // A little less: a small region; a little more: nothing.
    let smaller = symmetric(1.0, l1, l2, l3 - 1e-3).hand().expect("valid");
    assert_eq!(
        constant_orientation(&smaller, 0.0).expect("valid").outcome,
        Outcome::Region
    );
    let larger = symmetric(1.0, l1, l2, l3 + 1e-3).hand().expect("valid");
    assert_eq!(
        constant_orientation(&larger, 0.0).expect("valid").outcome,
        Outcome::Empty
    );
}

#[test]
fn a_finger_that_cannot_reach_rules_the_workspace_out() {
    let h = hand(&[
        ([0.0, 0.0], &[0.6, 0.4], [0.0, 0.0]),
        ([1.0, 0.0], &[0.6, 0.4], [0.0, 0.0]),
        ([9.0, 0.0], &[0.6, 0.4], [0.0, 0.0]),
    ]);
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Empty);
    assert!(w.witness.is_none());
    let why = w.ruled_out_by.expect("a reason");
    assert_eq!(why.fingers, [1, 3]);
    assert!(why.reason.contains("outer circles"), "{}", why.reason);
}

#[test]
fn a_reach_inside_another_fingers_hole_is_named() {
    let h = hand(&[
        ([0.0, 0.0], &[3.0, 1.0], [0.0, 0.0]),
        ([0.2, 0.0], &[0.5, 0.4], [0.0, 0.0]),
    ]);
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Empty);
    let why = w.ruled_out_by.expect("a reason");
    assert!(
        why.reason.contains("inside finger 1's inner circle"),
        "{}",
        why.reason
    );
}

#[test]
fn annuli_meeting_only_far_from_the_centre_triangle() {
    // Big holes: the centre of C1C2C3 is in every hole, yet the annuli share regions far out.
    let s = symmetric(1.0, 2.0, 1.1, 1.0 / 3f64.sqrt() + 0.05);
    let rho = s.centre_circumradius(0.0);
    assert!(rho < 0.9, "the centre lies in every hole");
    assert!(!report_eq20_holds(&s, 0.0));
    let h = s.hand().expect("valid");
    let w = constant_orientation(&h, 0.0).expect("valid");
    assert_eq!(w.outcome, Outcome::Region);
    let witness = w.witness.as_ref().expect("witness").point;
    let centre = Point::new(0.5, 0.5 / 3f64.sqrt());
    assert!(witness.distance(centre) > 0.9);
    assert_witness_reaches(&h, 0.0);
}

#[test]
fn area_never_exceeds_the_smallest_annulus_and_is_rotation_invariant() {
    let h = hand(&[
        ([0.0, 0.0], &[0.8, 0.5], [0.1, 0.2]),
        ([1.2, 0.1], &[0.9, 0.3], [-0.2, 0.1]),
        ([0.4, 1.1], &[0.7, 0.6], [0.0, -0.25]),
    ]);
    let w = constant_orientation(&h, 0.4).expect("valid");
    assert_eq!(w.outcome, Outcome::Region);
    let smallest = w
        .annuli
        .iter()
        .map(|a| a.area())
        .fold(f64::INFINITY, f64::min);
    assert!(w.region.area <= smallest);
    // Turn the whole hand (bases, and the object with it) by α: same area at φ + α.
    let alpha = 0.7;
    let turned = PlanarHand {
        object: None,
        fingers: h
            .fingers
            .iter()
            .map(|f| {
                let b = Point::new(f.base[0], f.base[1]).rotated(alpha);
                PlanarFinger {
                    base: [b.x, b.y],
                    ..f.clone()
                }
            })
            .collect(),
    };
    let w2 = constant_orientation(&turned, 0.4 + alpha).expect("valid");
    assert!((w.region.area - w2.region.area).abs() < 1e-12 * w.region.area.max(1.0));
    assert_witness_reaches(&h, 0.4);
}

#[test]
fn closed_form_matches_the_engine_on_a_grid() {
    let mut checked = 0;
    let mut disagreements = Vec::new();
    for i in 0..12 {
        for j in 0..12 {
            let (l1, l2) = (0.1 + 0.18 * i as f64, 0.1 + 0.18 * j as f64);
            for k in 0..15 {
                let l3 = 0.05 * k as f64 * (l1 + l2 + 0.6);
                for phi in [0.0, 0.5, PI / 2.0, 2.0, PI, -1.0] {
                    let s = symmetric(1.0, l1, l2, l3);
                    let w = constant_orientation(&s.hand().expect("valid"), phi).expect("valid");
                    let engine = w.outcome != Outcome::Empty;
                    // Skip designs on the boundary of the closed form (within 1e-7 in ρ).
                    let (big_r, r) = (l1 + l2, (l1 - l2).abs());
                    let rho = s.centre_circumradius(phi);
                    let margin = (big_r - rho)
                        .abs()
                        .min((best_clearance(rho, big_r) - r).abs());
                    if margin < 1e-7 {
                        continue;
                    }
                    checked += 1;
                    if engine != exact_nonempty(&s, phi) {
                        disagreements.push((l1, l2, l3, phi, engine));
                    }
                }
            }
        }
    }
    assert!(checked > 10_000, "{checked}");
    assert!(
        disagreements.is_empty(),
        "{} of {checked}: {:?}",
        disagreements.len(),
        &disagreements[..disagreements.len().min(5)]
    );
}

#[test]
fn report_criterion_is_sufficient_never_wrong_the_other_way() {
    for i in 0..20 {
        for k in 0..40 {
            let (l1, l2) = (0.2 + 0.1 * i as f64, 0.45);
            let l3 = 0.04 * k as f64;
            let phi = TAU * k as f64 / 40.0;
            let s = symmetric(1.0, l1, l2, l3);
            if report_eq20_holds(&s, phi) {
                let w = constant_orientation(&s.hand().expect("valid"), phi).expect("valid");
                assert_ne!(w.outcome, Outcome::Empty, "{l1} {l3} {phi}");
            }
        }
    }
}
