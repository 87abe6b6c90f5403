//! The Type II loci of the report's hand at one orientation and working mode (issue 14's
//! target: under 20 ms), at the default grid and a coarser one; the conditioning map (under 50 ms
//! at 200 × 200) and the singularity-free part about the pose.

use criterion::{Criterion, criterion_group, criterion_main};
use handsynth_actuation::{
    Actuated, GRID, MAP, Scheme, conditioning, singularity_free, trace_loci,
};
use handsynth_workspace::{SymmetricHand, constant_orientation};
use std::hint::black_box;

fn bench_loci(c: &mut Criterion) {
    let hand = SymmetricHand {
        base_side: 1.0,
        l1: 0.6,
        l2: 0.4,
        grasp_radius: 0.3,
    }
    .hand()
    .expect("valid");
    let phi = 20f64.to_radians();
    let bbox = constant_orientation(&hand, phi)
        .expect("a workspace")
        .region
        .bbox;
    let mode = [vec![1, 1, 1]];
    let mut group = c.benchmark_group("loci");
    group.sample_size(10);
    for actuated in [Actuated::Base, Actuated::Elbow] {
        let scheme = Scheme::uniform(actuated, 3);
        for grid in [64, GRID] {
            group.bench_function(format!("{actuated:?}/grid_{grid}"), |b| {
                b.iter(|| trace_loci(black_box(&hand), phi, &scheme, bbox, grid, Some(&mode)))
            });
        }
        // The mode of every elbow negative: the slowest of the eight for base actuation (the
        // most curve and edge, 2026-12-24).
        let slowest = [vec![-1, -1, -1]];
        group.bench_function(format!("{actuated:?}/grid_{GRID}_mode_---"), |b| {
            b.iter(|| trace_loci(black_box(&hand), phi, &scheme, bbox, GRID, Some(&slowest)))
        });
        let region = bbox.expect("a region");
        // The singularity-free part about the pose, the loci given (the default grid).
        let witness = constant_orientation(&hand, phi)
            .expect("a workspace")
            .witness
            .expect("a pose")
            .point;
        let loci = trace_loci(&hand, phi, &scheme, bbox, GRID, Some(&mode)).expect("loci");
        group.bench_function(format!("{actuated:?}/singularity_free_{GRID}"), |b| {
            b.iter(|| {
                singularity_free(
                    black_box(&hand),
                    phi,
                    &scheme,
                    &loci.modes[0],
                    loci.resolution,
                    witness,
                )
            })
        });
        group.bench_function(format!("{actuated:?}/conditioning_{MAP}"), |b| {
            b.iter(|| conditioning(black_box(&hand), phi, &scheme, region, MAP, &mode[0], 1.0))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_loci);
criterion_main!(benches);
