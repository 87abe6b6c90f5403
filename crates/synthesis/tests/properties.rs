//! Property tests of the synthesis library: what `enumerate` returns is admissible by `assess`
//! and `is_admissible`; the O(n) Davies test agrees with the test over every subset; Eq. 2 is
//! Eq. 1 simplified; `assess` does not depend on the order of the fingers; the least proper
//! subchain surplus is the least sorted prefix sum.

use handsynth_synthesis::admissibility::least_proper_subchain_surplus;
use handsynth_synthesis::mobility::mobility_eq1;
use handsynth_synthesis::{
    Assessment, Condition, Finger, IntRange, Limits, Query, Space, assess, davies_holds,
    davies_holds_all_subsets, enumerate, is_admissible, mobility,
};
use proptest::prelude::*;

fn space() -> impl Strategy<Value = Space> {
    prop_oneof![Just(Space::Spatial), Just(Space::Planar)]
}

/// `min..=max` with `lo ≤ min ≤ max ≤ hi`.
fn int_range(lo: u32, hi: u32) -> impl Strategy<Value = IntRange> {
    (lo..=hi, lo..=hi).prop_map(|(a, b)| {
        IntRange::new("test", a.min(b), a.max(b)).expect("ordered by construction")
    })
}

/// Up to ten fingers, each with any contact freedom of `space`: either any joint count up to
/// twelve, or within a few joints of `λ − f` (where admissible hands live, so that both verdicts
/// occur often).
fn fingers(space: Space) -> impl Strategy<Value = Vec<Finger>> {
    let lambda = space.lambda();
    let top = space.max_contact_dof();
    let any = (0u32..=12, 0..=top).prop_map(|(joints, f)| Finger::new(joints, f));
    let near = (-2i64..=3, 0..=top).prop_map(move |(deficit, f)| {
        let joints = (i64::from(lambda - f) - deficit).clamp(0, 12);
        Finger::new(u32::try_from(joints).expect("clamped to 0..=12"), f)
    });
    prop_oneof![
        prop::collection::vec(any, 0..=10),
        prop::collection::vec(near, 0..=10),
    ]
}

fn space_and_fingers() -> impl Strategy<Value = (Space, Vec<Finger>)> {
    space().prop_flat_map(|s| (Just(s), fingers(s)))
}

/// Any limits, the joint range possibly bounded above.
fn limits() -> impl Strategy<Value = Limits> {
    (
        int_range(0, 12),
        int_range(0, 10),
        0u32..=3,
        prop::option::of(0u32..=8),
    )
        .prop_map(|(mobility, fingers, min_joints, extra)| Limits {
            mobility,
            fingers,
            min_joints,
            max_joints: extra.map(|e| min_joints + e),
        })
}

/// A small valid query: `0 ≤ F ≤ 8`, `1 ≤ n ≤ 5`, any contacts of the space, uniform or mixed.
fn query() -> impl Strategy<Value = Query> {
    space().prop_flat_map(|space| {
        (
            int_range(0, 8),
            int_range(1, 5),
            int_range(0, space.max_contact_dof()),
            any::<bool>(),
            0u32..=2,
            prop::option::of(0u32..=6),
        )
            .prop_map(
                move |(mobility, fingers, contact_dofs, mixed, min_joints, extra)| Query {
                    space,
                    limits: Limits {
                        mobility,
                        fingers,
                        min_joints,
                        max_joints: extra.map(|e| min_joints + e),
                    },
                    contact_dofs,
                    mixed,
                },
            )
    })
}

/// A check without finger names: `(what, value, min, max, holds)`.
type OrderFreeCheck = (String, i64, Option<i64>, Option<i64>, bool);

/// What of an assessment does not depend on the order of the fingers: the verdict, the
/// mobility, and every check with its numbers, subchains by size rather than by finger names.
fn order_free(a: &Assessment) -> (bool, i64, Vec<OrderFreeCheck>) {
    let mut checks: Vec<_> = a
        .checks
        .iter()
        .map(|c| {
            let (what, value) = match &c.condition {
                Condition::Subchain { fingers } => {
                    (format!("subchain of {}", fingers.len()), c.value)
                }
                Condition::JointRange { fingers } => {
                    (format!("joint range, {} outside", fingers.len()), c.value)
                }
                other => (format!("{other:?}"), c.value),
            };
            (what, value, c.min, c.max, c.holds)
        })
        .collect();
    checks.sort();
    (a.admissible(), a.mobility, checks)
}

proptest! {
    // A fixed seed: every run checks the same cases (a random one made CI depend on luck).
    #![proptest_config(ProptestConfig {
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x5359_4e54_4845),
        ..ProptestConfig::with_cases(256)
    })]

    #[test]
    fn every_enumerated_structure_is_admissible(query in query()) {
        let structures = enumerate(&query).expect("the strategy builds valid queries");
        for s in &structures {
            let a = assess(query.space, &s.fingers, &query.limits);
            prop_assert!(a.admissible(), "{:?}: {:#?}", s, a.violations().collect::<Vec<_>>());
            prop_assert!(is_admissible(query.space, &s.fingers, &query.limits), "{:?}", s);
            prop_assert_eq!(a.mobility, i64::from(s.mobility));
            prop_assert_eq!(mobility(query.space, &s.fingers), i64::from(s.mobility));
            prop_assert!(query.limits.mobility.contains(s.mobility.into()));
            prop_assert!(query.limits.fingers.contains(s.fingers.len() as i64));
            prop_assert!(s.fingers.iter().all(|f| query.contact_dofs.contains(f.contact_dof.into())));
            if !query.mixed {
                prop_assert!(s.fingers.iter().all(|f| f.contact_dof == s.fingers[0].contact_dof));
            }
            prop_assert!(s.fingers.is_sorted(), "not canonical: {:?}", s);
        }
        // Sorted as documented, each structure once.
        prop_assert!(structures.windows(2).all(|w| w[0].sort_key() < w[1].sort_key()));
    }

    #[test]
    fn fast_davies_agrees_with_every_subset((space, fingers) in space_and_fingers()) {
        let by_definition = davies_holds_all_subsets(space, &fingers)
            .expect("at most ten fingers");
        prop_assert_eq!(davies_holds(space, &fingers), by_definition, "{:?}", fingers);
        // And with the subchain checks `assess` reports.
        let a = assess(space, &fingers, &Limits::default());
        let subchains_hold = a
            .checks
            .iter()
            .filter(|c| matches!(c.condition, Condition::Subchain { .. }))
            .all(|c| c.holds);
        prop_assert_eq!(subchains_hold, by_definition, "{:?}", fingers);
    }

    #[test]
    fn eq2_is_eq1_simplified((space, fingers) in space_and_fingers()) {
        prop_assert_eq!(mobility(space, &fingers), mobility_eq1(space, &fingers));
    }

    #[test]
    fn is_admissible_is_the_verdict_of_assess(
        (space, fingers) in space_and_fingers(),
        limits in limits(),
    ) {
        prop_assert_eq!(
            is_admissible(space, &fingers, &limits),
            assess(space, &fingers, &limits).admissible()
        );
    }

    #[test]
    fn assess_does_not_depend_on_finger_order(
        (space, fingers, shuffled) in space_and_fingers()
            .prop_flat_map(|(s, f)| (Just(s), Just(f.clone()), Just(f).prop_shuffle())),
        limits in limits(),
    ) {
        let a = assess(space, &fingers, &limits);
        let b = assess(space, &shuffled, &limits);
        prop_assert_eq!(order_free(&a), order_free(&b), "{:?} vs {:?}", fingers, shuffled);
        prop_assert_eq!(
            is_admissible(space, &fingers, &limits),
            is_admissible(space, &shuffled, &limits)
        );
    }

    #[test]
    fn least_proper_subchain_is_the_least_sorted_prefix(
        surpluses in prop::collection::vec(-20i64..=20, 0..=10),
    ) {
        let mut sorted = surpluses.clone();
        sorted.sort_unstable();
        let expected = (1..sorted.len())
            .map(|k| sorted[..k].iter().sum::<i64>())
            .min();
        prop_assert_eq!(least_proper_subchain_surplus(surpluses.iter().copied()), expected);
    }
}

#[test]
fn fingers_outside_both_ends_of_the_joint_range_fail_in_any_order() {
    // Regression, found by `assess_does_not_depend_on_finger_order`: the joint-range check
    // showed the fewest joints for one order and the most for the other. A finger below the
    // minimum is now reported first, whatever the order.
    let limits = Limits {
        min_joints: 1,
        max_joints: Some(1),
        ..Limits::default()
    };
    let a = [Finger::new(0, 0), Finger::new(6, 0)];
    let b = [a[1], a[0]];
    for fingers in [&a, &b] {
        let assessment = assess(Space::Spatial, fingers, &limits);
        let range = assessment
            .checks
            .iter()
            .find(|c| matches!(c.condition, Condition::JointRange { .. }))
            .expect("a hand with fingers has a joint-range check");
        assert!(!range.holds, "{range:?}");
        assert_eq!(range.value, 0, "{range:?}");
        assert_eq!(
            range.condition,
            Condition::JointRange {
                fingers: vec![1, 2]
            }
        );
        assert!(!is_admissible(Space::Spatial, fingers, &limits));
    }
}
