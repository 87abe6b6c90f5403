//! Enumeration speed. The target: any range with n ≤ 12 and F ≤ 12, mixed contacts
//! included, under a second in release mode.

use criterion::{Criterion, criterion_group, criterion_main};
use handsynth_synthesis::{
    IntRange, Query, Space, closed_form, count, enumerate, for_each_structure,
};
use std::hint::black_box;

fn query(space: Space, mobility: (u32, u32), fingers: (u32, u32), mixed: bool) -> Query {
    let mut q = Query::report(space);
    q.limits.mobility = IntRange::new("mobility", mobility.0, mobility.1).expect("ordered");
    q.limits.fingers = IntRange::new("finger", fingers.0, fingers.1).expect("ordered");
    q.mixed = mixed;
    q
}

fn bench_enumerate(c: &mut Criterion) {
    let mut group = c.benchmark_group("enumerate");
    let cases = [
        ("table4", query(Space::Spatial, (3, 6), (3, 6), false)),
        (
            "uniform_F0-12_n1-12",
            query(Space::Spatial, (0, 12), (1, 12), false),
        ),
        (
            "mixed_F3-6_n3-6",
            query(Space::Spatial, (3, 6), (3, 6), true),
        ),
        (
            "mixed_F0-12_n1-12",
            query(Space::Spatial, (0, 12), (1, 12), true),
        ),
        (
            "mixed_F3-6_n1-8",
            query(Space::Spatial, (3, 6), (1, 8), true),
        ),
        (
            "planar_mixed_F0-12_n1-12",
            query(Space::Planar, (0, 12), (1, 12), true),
        ),
    ];
    group.sample_size(10);
    for (name, q) in cases
        .iter()
        .filter(|(name, _)| *name != "mixed_F0-12_n1-12")
    {
        group.bench_function(*name, |b| b.iter(|| enumerate(black_box(q))));
    }
    // The largest range of the target: 4.8 million structures, visited without allocation
    // (`enumerate` refuses to collect more than a million).
    group.bench_function("visit_mixed_F0-12_n1-12", |b| {
        b.iter(|| {
            let mut joints = 0u64;
            for_each_structure(black_box(&cases[3].1), |_, fingers| {
                joints += fingers.iter().map(|f| u64::from(f.joints)).sum::<u64>();
            })
            .map(|_| joints)
        })
    });
    group.bench_function("count_mixed_F0-12_n1-12", |b| {
        b.iter(|| count(black_box(&cases[3].1)))
    });
    group.bench_function("closed_form_table4", |b| {
        b.iter(|| closed_form(black_box(&cases[0].1)))
    });
    group.finish();
}

criterion_group!(benches, bench_enumerate);
criterion_main!(benches);
