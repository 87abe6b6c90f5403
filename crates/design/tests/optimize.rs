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

/// The issue's example space: the palm from 0.5 to 2, the links from 0.1 to 0.9 adding up to 1,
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

/// The report's hand written out, finger 1's proximal link and finger 3's base height ranges.
const RANGED_HAND: &str = r#"
[[finger]]
base = [0.0, 0.0]
links = ["0.3..0.9", 0.4]
contact = [-0.259807621135, -0.15]

[[finger]]
base = [1.0, 0.0]
links = [0.6, 0.4]
contact = [0.259807621135, -0.15]

[[finger]]
base = [0.5, "0.5..1.2"]
links = [0.6, 0.4]
contact = [0.0, 0.3]
"#;

#[test]
fn a_hand_file_s_ranges_are_variables_and_its_optimum_beats_a_fine_scan() {
    use handsynth_design::{HandSpace, optimize_hand};
    use handsynth_workspace::{PlanarHand, constant_orientation};
    let space = HandSpace::parse(RANGED_HAND).expect("a space");
    let names: Vec<String> = space.variables().into_iter().map(|v| v.0).collect();
    assert_eq!(names, ["finger[1].links[1]", "finger[3].base[2]"]);
    let objective = objective(Metric::Area);
    let found =
        optimize_hand(&space, &objective, &settings(), &|_| {}, &NEVER).expect("an optimum");
    // The best hand file parses, and has the value found (the exact engine's area).
    let best = PlanarHand::from_toml(&found.hand_toml).expect("a hand file");
    let area = constant_orientation(&best, 0.0)
        .expect("a workspace")
        .region
        .area;
    assert!(
        (area - found.value).abs() <= 1e-12 * area,
        "{area} against {}",
        found.value
    );
    // A 41 × 41 scan of the same two numbers, by the test's own substitution.
    let mut scan = f64::NEG_INFINITY;
    for i in 0..41 {
        for j in 0..41 {
            let (l1, y) = (0.3 + 0.6 * i as f64 / 40.0, 0.5 + 0.7 * j as f64 / 40.0);
            let text = RANGED_HAND
                .replace("\"0.3..0.9\"", &format!("{l1:?}"))
                .replace("\"0.5..1.2\"", &format!("{y:?}"));
            let hand = PlanarHand::from_toml(&text).expect("a hand");
            let w = constant_orientation(&hand, 0.0).expect("a workspace");
            scan = scan.max(w.region.area);
        }
    }
    assert!(
        found.value >= scan - 1e-9 * scan,
        "{} against the scan's {scan}",
        found.value
    );
}

#[test]
fn bad_ranges_in_a_hand_file_are_refused_with_what_is_wrong() {
    use handsynth_design::HandSpace;
    let refused = |text: &str, says: &str| {
        let e = HandSpace::parse(text).expect_err("refused").to_string();
        assert!(e.contains(says), "{e}");
    };
    refused(
        &RANGED_HAND
            .replace("\"0.3..0.9\"", "0.6")
            .replace("\"0.5..1.2\"", "0.866"),
        "no range",
    );
    refused(
        &RANGED_HAND.replace("0.3..0.9", "0.9..0.3"),
        "lower bound first",
    );
    refused(&RANGED_HAND.replace("0.3..0.9", "0.3..x"), "two numbers");
    refused(&RANGED_HAND.replace("0.3..0.9", "-0.5..0.9"), "lower ends");
    refused("[[finger]\nbase = 1", "not TOML");
}
