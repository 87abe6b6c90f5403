//! `optimize`'s target (issue 14): a 4-variable optimisation in under 2 s — the pose-space
//! volume over the palm, both links and the object's size, 8 starts and the atlas beside them,
//! on all cores; and the 2-variable example at a fixed finger length.

use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use handsynth_actuation::Actuated;
use handsynth_design::{DesignSpace, Dimension, Metric, Objective, Settings, optimize};
use std::hint::black_box;

fn bench_optimize(c: &mut Criterion) {
    let objective = Objective {
        metric: Metric::Volume,
        phi: 0.0,
        phi_range: None,
        actuated: Actuated::Base,
    };
    let four = DesignSpace {
        base_side: Dimension::Between(0.5, 2.0),
        l1: Dimension::Between(0.1, 0.9),
        l2: Dimension::Between(0.1, 0.9),
        grasp_radius: Dimension::Between(0.2, 0.5),
        total_length: None,
    };
    let two = DesignSpace {
        grasp_radius: Dimension::Fixed(0.3),
        total_length: Some(1.0),
        ..four
    };
    let never = AtomicBool::new(false);
    let mut group = c.benchmark_group("optimize");
    group.sample_size(10);
    for (name, space) in [("volume_4_variables", four), ("volume_palm_and_split", two)] {
        group.bench_function(name, |b| {
            b.iter(|| {
                optimize(
                    black_box(&space),
                    &objective,
                    &Settings::default(),
                    &|_| {},
                    &never,
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_optimize);
criterion_main!(benches);
