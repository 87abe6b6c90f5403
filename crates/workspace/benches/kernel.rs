//! Speed of the area kernel beside the engine it reproduces, of the orientation intervals and
//! of the total-orientation workspace. The targets: the constant-orientation area of a
//! three-finger hand in at most 1 µs, without allocation; its orientation intervals in under
//! 1 ms.
//!
//! `cargo bench -p handsynth-workspace --bench kernel`; the side-by-side comparison with
//! Shapely and `geo` is `bench/run` at the top of the repository.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use handsynth_workspace::kernel::{intersection_area, symmetric_area};
use handsynth_workspace::{
    Annulus, PlanarFinger, PlanarHand, SymmetricHand, Tolerance, classify, feasible_orientations,
    total_orientation,
};

fn symmetric(l1: f64, l2: f64, l3: f64) -> SymmetricHand {
    SymmetricHand {
        base_side: 1.0,
        l1,
        l2,
        grasp_radius: l3,
    }
}

/// The annuli and tolerance of `hand` at `phi`, as the engine sees them.
fn problem(hand: &PlanarHand, phi: f64) -> (Vec<Annulus>, Tolerance) {
    (hand.annuli(phi), hand.tolerance())
}

fn symmetric_problem(s: &SymmetricHand, phi: f64) -> (Vec<Annulus>, Tolerance) {
    problem(&s.hand().expect("valid lengths"), phi)
}

fn finger(base: [f64; 2], links: &[f64], contact: [f64; 2]) -> PlanarFinger {
    PlanarFinger {
        base,
        links: links.to_vec(),
        contact,
        ..Default::default()
    }
}

/// A four-finger hand: bases on a square, links and contacts all different.
fn four_fingers() -> PlanarHand {
    PlanarHand {
        object: None,
        fingers: vec![
            finger([0.0, 0.0], &[0.7, 0.4], [-0.15, -0.1]),
            finger([1.0, 0.0], &[0.6, 0.45], [0.12, -0.1]),
            finger([1.0, 1.0], &[0.8, 0.3], [0.1, 0.14]),
            finger([0.0, 1.0], &[0.55, 0.5], [-0.1, 0.12]),
        ],
    }
}

fn bench_kernel(c: &mut Criterion) {
    let k = 1.0 / 3f64.sqrt();
    let cases: Vec<(&str, Vec<Annulus>, Tolerance)> = vec![
        {
            let (a, t) = symmetric_problem(&symmetric(0.6, 0.4, 0.3), 20f64.to_radians());
            ("symmetric_region", a, t)
        },
        {
            // l3 = L/√3 at φ = 0: the three centres coincide, the circles group.
            let (a, t) = symmetric_problem(&symmetric(0.7, 0.4, k), 0.0);
            ("coincident_centres", a, t)
        },
        {
            // Reach too short for the grasp: the annuli share no point.
            let (a, t) = symmetric_problem(&symmetric(0.2, 0.1, 0.05), 0.3);
            ("empty", a, t)
        },
        {
            let (a, t) = problem(&four_fingers(), 0.2);
            ("four_fingers", a, t)
        },
    ];

    let mut group = c.benchmark_group("area");
    for (name, annuli, tol) in &cases {
        group.bench_function(format!("kernel/{name}"), |b| {
            b.iter(|| intersection_area(black_box(annuli), black_box(tol)))
        });
        group.bench_function(format!("engine/{name}"), |b| {
            b.iter(|| classify(black_box(annuli), black_box(tol)).1.area)
        });
    }
    let s = symmetric(0.6, 0.4, 0.3);
    group.bench_function("symmetric_area/symmetric_region", |b| {
        b.iter(|| symmetric_area(black_box(&s), black_box(20f64.to_radians())))
    });
    group.finish();
}

/// A three-finger hand with no symmetry: bases off a triangle, different links and contacts.
fn three_fingers() -> PlanarHand {
    PlanarHand {
        object: None,
        fingers: vec![
            finger([0.0, 0.05], &[0.7, 0.4], [-0.15, -0.1]),
            finger([1.05, 0.0], &[0.6, 0.45], [0.2, -0.05]),
            finger([0.45, 0.9], &[0.8, 0.3], [0.0, 0.22]),
        ],
    }
}

fn bench_orientation(c: &mut Criterion) {
    let hands = [
        (
            "symmetric",
            symmetric(0.6, 0.4, 0.3).hand().expect("valid lengths"),
        ),
        (
            "symmetric_wide",
            symmetric(1.25, 0.75, 0.6774).hand().expect("valid"),
        ),
        ("three_fingers", three_fingers()),
        ("four_fingers", four_fingers()),
    ];
    let mut group = c.benchmark_group("orientation");
    for (name, hand) in &hands {
        group.bench_function(format!("intervals/{name}"), |b| {
            b.iter(|| feasible_orientations(black_box(hand)).map(|o| o.total))
        });
    }
    for (name, hand) in &hands[..3] {
        group.bench_function(format!("total_workspace_40deg/{name}"), |b| {
            b.iter(|| {
                total_orientation(black_box(hand), 0.0, 40f64.to_radians()).map(|t| t.region.area)
            })
        });
    }
    group.finish();
}

/// The area of a hand with limits (issue 13): three two-link fingers with every limit set, and
/// the same hand with the grasp triangle as its object — by the area kernel, by the engine it
/// reproduces, and from the hand (`area_at`), and from the design (what `atlas` calls) — and
/// the unlimited kernel on the same hand beside them.
fn bench_limits(c: &mut Criterion) {
    use handsynth_workspace::SymmetricLimits;
    use handsynth_workspace::kernel::AreaKernel;
    use handsynth_workspace::limits::{area_at, limited_fingers, limited_region_area};
    let s = symmetric(0.6, 0.4, 0.3);
    let limits = SymmetricLimits {
        joints: Some([[-60.0, 120.0], [-170.0, 170.0]]),
        contact: Some([120.0, 300.0]),
        triangle: false,
    };
    let limited = limits.apply(s.hand().expect("valid")).expect("valid");
    let shaped = SymmetricLimits {
        triangle: true,
        ..limits
    }
    .apply(s.hand().expect("valid"))
    .expect("valid");
    let phi = 20f64.to_radians();
    let mut group = c.benchmark_group("limits");
    // The kernel alone: the fingers at φ built once, its arrays kept between calls.
    for (name, hand) in [
        ("all_limits", &limited),
        ("all_limits_and_triangle", &shaped),
    ] {
        let fingers = limited_fingers(hand, phi).expect("two-link fingers");
        let tol = hand.tolerance();
        let mut kernel = AreaKernel::new();
        group.bench_function(format!("kernel_area/{name}"), |b| {
            b.iter(|| kernel.limited_area(black_box(&fingers), black_box(&tol)))
        });
        group.bench_function(format!("engine_area/{name}"), |b| {
            b.iter(|| limited_region_area(black_box(&fingers), black_box(&tol)))
        });
        // From the hand: validated, in its own frame, the fingers built, then the kernel.
        group.bench_function(format!("area_at/{name}"), |b| {
            b.iter(|| area_at(black_box(hand), phi))
        });
    }
    // The atlas's path for the same hand: the fingers built from the design, then the kernel
    // along finger 1's circles (a third of the boundary, by the hand's symmetry).
    let each = handsynth_workspace::limits::symmetric_finger_limits(&s, &limits).expect("valid");
    let mut kernel = AreaKernel::new();
    group.bench_function("symmetric_kernel_area/all_limits", |b| {
        b.iter(|| kernel.symmetric_limited_area(black_box(&s), &each, phi))
    });
    group.bench_function("kernel_area/no_limits", |b| {
        b.iter(|| handsynth_workspace::kernel::symmetric_area(black_box(&s), phi))
    });
    group.finish();
}

criterion_group!(benches, bench_kernel, bench_orientation, bench_limits);
criterion_main!(benches);
