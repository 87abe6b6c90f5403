//! The generic check against what the structure predicts, over the report's ranges.
//!
//! The prediction, worked out by hand: finger `i` reaches a subspace of object twists of
//! dimension `r_i = min(λ, N_i + f_i)` and moves on its own `max(0, N_i + f_i − λ)` ways; on
//! generic geometry those subspaces meet in `max(0, λ − Σ (λ − r_i))` dimensions, the object's
//! mobility. So Davies failing on a subset of size `n − 1` (some `N_i + f_i > λ`) shows as
//! internal mobility, and failing on a single finger (`N_i + f_i < F`) as an object that moves
//! fewer than `F` ways.

use handsynth_screw::{ModelFinger, Options, generic_check, generic_check_model};
use handsynth_synthesis::{ContactType, Finger, Query, Space, for_each_structure};

/// (total, object, internal) that generic geometry must give.
fn predicted(space: Space, fingers: &[Finger]) -> (u32, u32, u32) {
    let lambda = i64::from(space.lambda());
    let sums = fingers
        .iter()
        .map(|f| i64::from(f.joints) + i64::from(f.contact_dof));
    let internal: i64 = sums.clone().map(|s| (s - lambda).max(0)).sum();
    let deficit: i64 = sums.map(|s| (lambda - s).max(0)).sum();
    let object = (lambda - deficit).max(0);
    ((internal + object) as u32, object as u32, internal as u32)
}

fn all_verify(query: &Query, options: &Options) -> (u64, u32) {
    let mut checked = 0;
    let mut redraws = 0;
    for_each_structure(query, |f, fingers| {
        let r = generic_check(query.space, fingers, options).expect("check runs");
        assert!(
            r.agrees,
            "{:?} F = {f}: {:?} {:?}",
            fingers,
            (r.total, r.object, r.internal),
            r.reasons
        );
        assert!(r.reasons.is_empty());
        checked += 1;
        redraws += r.redraws;
    })
    .expect("the report's query runs");
    (checked, redraws)
}

fn one_trial() -> Options {
    Options {
        trials: 1,
        ..Options::default()
    }
}

#[test]
fn every_admissible_structure_of_the_reports_ranges_verifies() {
    for space in [Space::Spatial, Space::Planar] {
        let (n, _) = all_verify(&Query::report(space), &Options::default());
        assert!(n > 0);
    }
    let (planar_mixed, _) = all_verify(
        &Query {
            mixed: true,
            ..Query::report(Space::Planar)
        },
        &Options::default(),
    );
    assert_eq!(planar_mixed, 73);
}

#[test]
fn every_admissible_mixed_spatial_structure_verifies() {
    let (n, _) = all_verify(
        &Query {
            mixed: true,
            ..Query::report(Space::Spatial)
        },
        &one_trial(),
    );
    assert_eq!(n, 16_575);
}

#[test]
fn the_116_hand_with_point_contacts_holds_the_object_loosely_and_spins_a_finger() {
    // Davies fails for finger 1 alone (N + f = 4 < F = 5) and for fingers {1, 2}
    // (6 − 2 − 2 = 2 < 5): the object moves 2 ways, finger 3 (N + f = 9) 3 ways on its own.
    let fingers = [1, 1, 6].map(|n| Finger::new(n, 3));
    let r = generic_check(Space::Spatial, &fingers, &Options::default()).expect("runs");
    assert_eq!((r.grubler, r.total, r.object, r.internal), (5, 5, 2, 3));
    assert!(!r.agrees && r.consistent);
    assert_eq!(r.fingers[2].self_motion, 3);
    assert_eq!(r.fingers[0].object_freedoms, 4);
    let text = r.reasons.join("\n");
    assert!(text.contains("finger 3 moves on its own with the object held: internal mobility 3"));
    assert!(text.contains("the object can move only 2 ways, not F = 5"));
    assert!(text.contains("finger 1 alone lets the object move only 4 ways"));
}

#[test]
fn inadmissible_structures_show_the_predicted_mobilities() {
    // Every structure with 3..=4 fingers of 1..=7 joints and one contact freedom, in both
    // spaces: generic geometry gives exactly the prediction, and agrees exactly when
    // Davies' condition holds (with F > 0 and no finger over λ).
    for space in [Space::Spatial, Space::Planar] {
        for f in 0..=space.max_contact_dof() {
            for n in 3..=4usize {
                let mut joints = vec![1u32; n];
                loop {
                    let fingers: Vec<Finger> = joints.iter().map(|&j| Finger::new(j, f)).collect();
                    let r = generic_check(space, &fingers, &one_trial()).expect("runs");
                    assert_eq!(
                        (r.total, r.object, r.internal),
                        predicted(space, &fingers),
                        "{space:?} {joints:?} f = {f}"
                    );
                    let davies = handsynth_synthesis::davies_holds(space, &fingers);
                    if r.grubler > 0 {
                        assert_eq!(r.agrees, davies, "{space:?} {joints:?} f = {f}");
                    }
                    // Next non-decreasing tuple of 1..=7.
                    let Some(i) = (0..n).rev().find(|&i| joints[i] < 7) else {
                        break;
                    };
                    let v = joints[i] + 1;
                    joints[i..].iter_mut().for_each(|j| *j = v);
                }
            }
        }
    }
}

#[test]
fn a_planar_three_rrr_hand_has_three_object_freedoms() {
    // The report's planar hand: two links a finger, point contacts with friction (revolutes).
    let fingers = [Finger::new(2, 1); 3];
    let r = generic_check(Space::Planar, &fingers, &Options::default()).expect("runs");
    assert_eq!((r.grubler, r.total, r.object, r.internal), (3, 3, 3, 0));
    assert!(r.agrees);
    // A planar (1, 1, 3) hand: F = 2 but the object moves once, finger 3 once on its own.
    let fingers = [1, 1, 3].map(|n| Finger::new(n, 1));
    let r = generic_check(Space::Planar, &fingers, &Options::default()).expect("runs");
    assert_eq!((r.grubler, r.total, r.object, r.internal), (2, 2, 1, 1));
}

#[test]
fn the_same_freedom_with_another_contact_gives_the_same_numbers() {
    // f = 3 in space by a frictionless plane instead of a spherical pair; f = 1 in the plane
    // by an edge sliding on an edge instead of a revolute.
    for (space, contact, joints) in [
        (Space::Spatial, ContactType::Plane, [3, 6, 6]),
        (Space::Spatial, ContactType::Plane, [1, 1, 6]),
        (Space::Planar, ContactType::Line, [2, 2, 2]),
        (Space::Planar, ContactType::Line, [1, 1, 3]),
    ] {
        let f = contact.dof(space).expect("meaningful here");
        let plain = joints.map(|n| Finger::new(n, f));
        let model = joints.map(|n| ModelFinger { joints: n, contact });
        let a = generic_check(space, &plain, &Options::default()).expect("runs");
        let b = generic_check_model(space, &model, &Options::default()).expect("runs");
        assert_eq!(
            (a.total, a.object, a.internal),
            (b.total, b.object, b.internal),
            "{contact} {joints:?}"
        );
    }
}

#[test]
fn results_do_not_depend_on_the_seed() {
    // Spatial Table 4 under five seeds: the same three numbers every time, and the
    // singular values stay well clear of the threshold.
    let query = Query::report(Space::Spatial);
    let mut redraws = 0;
    for seed in [0, 1, 2, 12345, u64::MAX] {
        let options = Options {
            seed,
            trials: 2,
            ..Options::default()
        };
        let (n, r) = all_verify(&query, &options);
        assert_eq!(n, 120);
        redraws += r;
    }
    // Degenerate draws are rare: the grey zone is 6 decades wide around 1e-9.
    assert!(redraws < 10, "{redraws} redraws");
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let fingers = [Finger::new(2, 1); 3];
    let zero = Options {
        trials: 0,
        ..Options::default()
    };
    assert!(generic_check(Space::Planar, &fingers, &zero).is_err());
    assert!(generic_check(Space::Planar, &[], &Options::default()).is_err());
    assert!(generic_check(Space::Planar, &[Finger::new(2, 3)], &Options::default()).is_err());
    let huge = [Finger::new(1000, 0)];
    assert!(matches!(
        generic_check(Space::Spatial, &huge, &Options::default()),
        Err(handsynth_screw::Error::TooLarge { .. })
    ));
    // A finger without joints or contact freedom: a zero-width block, still fine.
    let r =
        generic_check(Space::Spatial, &[Finger::new(0, 0); 3], &Options::default()).expect("runs");
    assert_eq!((r.total, r.object, r.internal), (0, 0, 0));
}

proptest::proptest! {
    // A fixed seed: a run is reproducible (a random one found the two-ball exception below).
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: 64,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x5343_5245_5753),
        ..Default::default()
    })]

    /// Any structure of up to five fingers, any seed: generic geometry gives the prediction.
    #[test]
    fn any_structure_any_seed_gives_the_prediction(
        planar: bool,
        fingers in proptest::collection::vec((0u32..8, 0u32..6), 1..=5),
        seed: u64,
    ) {
        let space = if planar { Space::Planar } else { Space::Spatial };
        let fingers: Vec<Finger> = fingers
            .iter()
            .map(|&(n, f)| Finger::new(n, f % (space.max_contact_dof() + 1)))
            .collect();
        // Two fingers that are each a ball joint (no joint, a point contact with friction: every
        // rotation about its contact and nothing else) leave the object the rotation about the
        // line through the two contacts, on any geometry: a structural exception the counting
        // of `predicted` cannot see (`two_balls_leave_the_line_through_them`).
        let balls = fingers.iter().filter(|f| f.joints == 0 && f.contact_dof == 3).count();
        proptest::prop_assume!(space == Space::Planar || balls < 2);
        let options = Options { seed, trials: 1, ..Options::default() };
        let r = generic_check(space, &fingers, &options).expect("runs");
        proptest::prop_assert_eq!((r.total, r.object, r.internal), predicted(space, &fingers));
    }
}

/// The exception the property leaves out: two ball-joint fingers hold the object but for the
/// rotation about the line through their contacts, where Grübler counts 6 − 3 − 3 = 0.
#[test]
fn two_balls_leave_the_line_through_them() {
    for seed in 0..5 {
        let options = Options {
            seed,
            trials: 1,
            ..Options::default()
        };
        let r = generic_check(Space::Spatial, &[Finger::new(0, 3); 2], &options).expect("runs");
        assert_eq!((r.grubler, r.total, r.object, r.internal), (0, 1, 1, 0));
        // A third ball off that line takes it away.
        let r = generic_check(Space::Spatial, &[Finger::new(0, 3); 3], &options).expect("runs");
        assert_eq!((r.total, r.object), (0, 0));
    }
}

/// A real hand's couplings as rate constraints: each rigid coupling one freedom fewer, within a
/// finger or across two (the Barrett hand's spread).
#[test]
fn rate_constraints_take_one_freedom_each() {
    use handsynth_screw::{RateConstraint, generic_check_constrained};
    let point = ContactType::PointFriction;
    let fingers = [3, 3, 2].map(|joints| ModelFinger {
        joints,
        contact: point,
    });
    let options = Options::default();
    let free = generic_check_constrained(Space::Spatial, &fingers, &[], &options).expect("checks");
    assert_eq!((free.grubler, free.total, free.object), (5, 5, 5));
    let c = |from, to, ratio| RateConstraint { from, to, ratio };
    let barrett = [
        c((0, 0), (1, 0), 1.0),
        c((0, 1), (0, 2), 4.0 / 3.0),
        c((1, 1), (1, 2), 4.0 / 3.0),
        c((2, 0), (2, 1), 4.0 / 3.0),
    ];
    let coupled =
        generic_check_constrained(Space::Spatial, &fingers, &barrett, &options).expect("checks");
    assert_eq!(
        (
            coupled.grubler,
            coupled.total,
            coupled.object,
            coupled.internal
        ),
        (1, 1, 1, 0)
    );
    assert!(coupled.agrees, "{:?}", coupled.reasons);
    // A constraint on a joint the hand lacks is refused.
    let wrong = [c((2, 0), (2, 2), 1.0)];
    assert!(generic_check_constrained(Space::Spatial, &fingers, &wrong, &options).is_err());
}
