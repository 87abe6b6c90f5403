//! The optimiser against fine atlases over the same spaces, across seeds, and on problems whose
//! answer is known.

use std::sync::atomic::AtomicBool;

use handsynth_actuation::Actuated;
use handsynth_design::{
    DesignError, DesignSpace, Dimension, Metric, Objective, Settings, optimize,
};
use handsynth_workspace::SymmetricHand;

static NEVER: AtomicBool = AtomicBool::new(false);

/// The defaults, with a smaller atlas beside (the tests run unoptimised).
fn settings() -> Settings {
    Settings {
        atlas_designs: 100,
        ..Settings::default()
    }
}

/// The metric at φ = 0; the volume over ±60° (a third of the work of a full turn: the tests
/// run unoptimised).
fn objective(metric: Metric) -> Objective {
    Objective {
        metric,
        phi: 0.0,
        phi_range: (metric == Metric::Volume).then(|| (-60f64.to_radians(), 60f64.to_radians())),
        actuated: Actuated::Base,
    }
}

/// The example space: the palm from 0.5 to 2, the links from 0.1 to 0.9 adding up to 1,
/// the object's circumradius 0.3.
fn palm_and_ratio() -> DesignSpace {
    DesignSpace {
        base_side: Dimension::Between(0.5, 2.0),
        l1: Dimension::Between(0.1, 0.9),
        l2: Dimension::Between(0.1, 0.9),
        grasp_radius: Dimension::Fixed(0.3),
        total_length: Some(1.0),
    }
}

/// The best value of a `k × k` atlas over the palm and l1 (l2 = 1 − l1).
fn fine_atlas(objective: &Objective, k: usize) -> (f64, SymmetricHand) {
    let mut best = (f64::NEG_INFINITY, None);
    for i in 0..k {
        for j in 0..k {
            let hand = SymmetricHand {
                base_side: 0.5 + 1.5 * i as f64 / (k - 1) as f64,
                l1: 0.1 + 0.8 * j as f64 / (k - 1) as f64,
                l2: 0.0,
                grasp_radius: 0.3,
            };
            let hand = SymmetricHand {
                l2: 1.0 - hand.l1,
                ..hand
            };
            let v = objective.value(&hand);
            if v > best.0 {
                best = (v, Some(hand));
            }
        }
    }
    (best.0, best.1.expect("a design"))
}

#[test]
fn the_optimum_is_at_least_the_best_cell_of_a_fine_atlas() {
    for metric in [Metric::Volume, Metric::Area] {
        let objective = objective(metric);
        let found = optimize(&palm_and_ratio(), &objective, &settings(), &|_| {}, &NEVER)
            .expect("an optimum");
        let (atlas, cell) = fine_atlas(&objective, 41);
        assert!(
            found.value >= atlas - 1e-9 * atlas.abs(),
            "{metric:?}: {} at L = {}, l1 = {} against the atlas's {atlas} at {cell:?}",
            found.value,
            found.base_side,
            found.l1
        );
        assert!(
            (found.l1 + found.l2 - 1.0).abs() < 1e-12,
            "the total is kept"
        );
        assert!(found.atlas.gap >= -1e-9, "{:?}", found.atlas);
    }
}

#[test]
fn different_seeds_find_the_same_design() {
    let objective = objective(Metric::Volume);
    let designs: Vec<[f64; 3]> = [1u64, 7, 12345]
        .iter()
        .map(|&seed| {
            let o = optimize(
                &palm_and_ratio(),
                &objective,
                &Settings { seed, ..settings() },
                &|_| {},
                &NEVER,
            )
            .expect("an optimum");
            [o.base_side, o.l1, o.value]
        })
        .collect();
    for d in &designs[1..] {
        assert!(
            (d[0] - designs[0][0]).abs() < 1e-4 && (d[1] - designs[0][1]).abs() < 1e-4,
            "{designs:?}"
        );
        assert!(
            (d[2] - designs[0][2]).abs() < 1e-9 * designs[0][2],
            "{designs:?}"
        );
    }
}

#[test]
fn without_a_fixed_length_the_longest_links_win_the_area() {
    // The atlas's old answer: area grows with reach, so the best is the corner of longest links.
    let space = DesignSpace {
        base_side: Dimension::Fixed(1.0),
        l1: Dimension::Between(0.2, 0.8),
        l2: Dimension::Between(0.2, 0.8),
        grasp_radius: Dimension::Fixed(0.3),
        total_length: None,
    };
    let o = optimize(
        &space,
        &objective(Metric::Area),
        &settings(),
        &|_| {},
        &NEVER,
    )
    .expect("an optimum");
    assert!(o.l1 > 0.8 - 1e-6 && o.l2 > 0.8 - 1e-6, "{o:?}");
}

#[test]
fn bad_spaces_are_refused() {
    let fixed = DesignSpace {
        base_side: Dimension::Fixed(1.0),
        l1: Dimension::Fixed(0.6),
        l2: Dimension::Fixed(0.4),
        grasp_radius: Dimension::Fixed(0.3),
        total_length: None,
    };
    let run = |s: &DesignSpace| optimize(s, &objective(Metric::Area), &settings(), &|_| {}, &NEVER);
    assert!(matches!(run(&fixed), Err(DesignError::NoVariable)));
    let short = DesignSpace {
        total_length: Some(3.0),
        ..palm_and_ratio()
    };
    assert!(matches!(run(&short), Err(DesignError::Total { .. })));
    let reversed = DesignSpace {
        base_side: Dimension::Between(2.0, 0.5),
        ..palm_and_ratio()
    };
    assert!(matches!(run(&reversed), Err(DesignError::Reversed { .. })));
    let total = optimize(
        &palm_and_ratio(),
        &objective(Metric::TotalArea),
        &settings(),
        &|_| {},
        &NEVER,
    );
    assert!(matches!(total, Err(DesignError::Objective(_))), "{total:?}");
}
