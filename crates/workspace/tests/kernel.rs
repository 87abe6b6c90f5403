//! The area kernel against the engine: `intersection_area` must report what
//! `classify(...).1.area` reports, on thousands of seeded random hands and on the degenerate
//! ones (coincident centres, equal links, tangencies, empty), and must not allocate.

mod common;

use std::alloc::System;
use std::f64::consts::{PI, TAU};
use std::hint::black_box;
use std::sync::{Mutex, MutexGuard, PoisonError};

use handsynth_workspace::kernel::{MAX_FINGERS, intersection_area, symmetric_area};
use handsynth_workspace::{
    Annulus, Outcome, PlanarFinger, PlanarHand, Point, SymmetricHand, SymmetricLimits, Tolerance,
    classify,
};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

use common::Rng;

/// The system allocator, counting every allocation in static atomics.
#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// The counters are global, so the tests of this file take turns: while the allocation test
/// counts, no other test of the file runs.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(PoisonError::into_inner)
}

/// What the comparisons met: the engine's outcomes, and how often the two agreed to the bit.
#[derive(Debug, Default)]
struct Tally {
    cases: usize,
    regions: usize,
    points: usize,
    empties: usize,
    bit_identical: usize,
    max_relative: f64,
    /// The engine's area, over `scale²`, where the relative difference is largest.
    at_area: f64,
    /// The largest relative difference among areas of at least 1e-3·scale².
    max_relative_sizable: f64,
}

impl Tally {
    /// Checks the kernel against the engine on `annuli` with `tol`; `label` names the case.
    fn check(&mut self, annuli: &[Annulus], tol: &Tolerance, label: &str) {
        let (outcome, region, _) = classify(annuli, tol);
        let kernel = intersection_area(annuli, tol);
        self.compare(kernel, region.area, outcome, tol, label, annuli);
    }

    fn compare(
        &mut self,
        kernel: f64,
        engine: f64,
        outcome: Outcome,
        tol: &Tolerance,
        label: &str,
        annuli: &[Annulus],
    ) {
        let diff = (kernel - engine).abs();
        assert!(
            diff <= 1e-12 * engine.abs() || diff <= 1e-12 * tol.scale * tol.scale,
            "{label}: kernel {kernel}, engine {engine} ({outcome:?}), annuli {annuli:?}, tol {tol:?}"
        );
        self.cases += 1;
        match outcome {
            Outcome::Region => self.regions += 1,
            Outcome::Point | Outcome::Curve => self.points += 1,
            Outcome::Empty => self.empties += 1,
        }
        if kernel.to_bits() == engine.to_bits() {
            self.bit_identical += 1;
        }
        if engine > 0.0 {
            let scale2 = tol.scale * tol.scale;
            if diff / engine > self.max_relative {
                self.max_relative = diff / engine;
                self.at_area = engine / scale2;
            }
            if engine >= 1e-3 * scale2 {
                self.max_relative_sizable = self.max_relative_sizable.max(diff / engine);
            }
        }
    }

    fn report(&self, name: &str) {
        eprintln!(
            "{name}: {} cases ({} region, {} point, {} empty), {} bit-identical; largest relative \
             difference {:.1e} (at area {:.1e}·scale²), {:.1e} over areas ≥ 1e-3·scale²",
            self.cases,
            self.regions,
            self.points,
            self.empties,
            self.bit_identical,
            self.max_relative,
            self.at_area,
            self.max_relative_sizable,
        );
    }
}

fn symmetric(l: f64, l1: f64, l2: f64, l3: f64) -> SymmetricHand {
    SymmetricHand {
        base_side: l,
        l1,
        l2,
        grasp_radius: l3,
    }
}

/// Checks both kernel entry points on the symmetric hand `s` at `phi`.
fn check_symmetric(tally: &mut Tally, s: &SymmetricHand, phi: f64, label: &str) {
    let hand = s.hand().expect("valid lengths");
    let (annuli, tol) = (hand.annuli(phi), hand.tolerance());
    tally.check(&annuli, &tol, label);
    let (outcome, region, _) = classify(&annuli, &tol);
    let direct = symmetric_area(s, phi);
    // Not counted twice in the tally: the same case through the other entry point.
    let diff = (direct - region.area).abs();
    assert!(
        diff <= 1e-12 * region.area || diff <= 1e-12 * tol.scale * tol.scale,
        "{label} (symmetric_area): {direct} vs engine {} ({outcome:?}), {s:?} at {phi}",
        region.area
    );
}

/// Two or three links, now and then one (a finger that reaches a circle, not an annulus).
fn random_links(rng: &mut Rng) -> Vec<f64> {
    let n = if rng.chance(0.03) { 1 } else { rng.count(2, 3) };
    (0..n).map(|_| rng.range(0.15, 1.2)).collect()
}

fn reach(links: &[f64]) -> (f64, f64) {
    let sum: f64 = links.iter().sum();
    let longest = links.iter().copied().fold(0.0, f64::max);
    ((2.0 * longest - sum).max(0.0), sum)
}

/// A random hand of `n` fingers; with `anchored`, every finger reaches a common point at
/// `phi` (a non-empty workspace, often a small one).
fn random_hand(rng: &mut Rng, n: usize, phi: f64, anchored: bool) -> PlanarHand {
    let p0 = Point::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
    let fingers = (0..n)
        .map(|_| {
            let links = random_links(rng);
            let contact = Point::new(rng.range(-0.4, 0.4), rng.range(-0.4, 0.4));
            let base = if anchored {
                let (inner, outer) = reach(&links);
                let tip = p0 + contact.rotated(phi);
                tip + Point::unit(rng.range(0.0, TAU)) * rng.range(inner, outer)
            } else {
                Point::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0))
            };
            PlanarFinger {
                base: [base.x, base.y],
                links,
                contact: [contact.x, contact.y],
                ..Default::default()
            }
        })
        .collect();
    PlanarHand {
        object: None,
        fingers,
    }
}

#[test]
fn symmetric_hands_match_the_engine() {
    let _serial = serial();
    let mut rng = Rng::new(0x5EED_4B45_524E_0001);
    let mut tally = Tally::default();
    for k in 0..2000 {
        let l = rng.range(0.5, 2.0);
        let l1 = l * rng.range(0.1, 1.5);
        let l2 = if rng.chance(0.15) {
            l1 // equal links: no hole
        } else {
            l * rng.range(0.1, 1.5)
        };
        let l3 = if rng.chance(0.1) {
            l / 3f64.sqrt() // coincident centres at φ = 0
        } else {
            rng.range(0.0, l / 3f64.sqrt() + l1 + l2)
        };
        let phi = match rng.count(0, 5) {
            0 => 0.0,
            1 => PI,
            _ => rng.range(-PI, PI),
        };
        let s = symmetric(l, l1, l2, l3);
        check_symmetric(
            &mut tally,
            &s,
            phi,
            &format!("symmetric #{k} {s:?} at {phi}"),
        );
    }
    tally.report("symmetric");
    assert!(tally.regions >= 500, "{tally:?}");
    assert!(tally.empties >= 100, "{tally:?}");
}

#[test]
fn the_design_notes_cases_match_the_engine() {
    let _serial = serial();
    let mut tally = Tally::default();
    let k = 1.0 / 3f64.sqrt();
    for (l1, l2, l3, phi) in [
        // The counterexample to the report's Eq. 23a (ARCHITECTURE.md): area ≈ 10.5.
        (1.25, 0.75, k + 0.1, 0.0),
        // Coincident centres: the whole annulus; with equal links, the whole disk.
        (0.7, 0.4, k, 0.0),
        (0.5, 0.5, k, 0.0),
        // Equal links: no holes.
        (0.5, 0.5, 0.2, 0.3),
        // Big holes, regions far from the centre triangle.
        (2.0, 1.1, k + 0.05, 0.0),
        // Nearly shrunk to a point.
        (0.4, 0.2, k + 0.6 - 1e-3, 0.0),
        (0.6, 0.4, 0.3, 20f64.to_radians()),
        (0.6, 0.4, 0.3, PI),
        // Too short to reach: empty.
        (0.2, 0.1, 0.05, 0.3),
    ] {
        let s = symmetric(1.0, l1, l2, l3);
        check_symmetric(&mut tally, &s, phi, &format!("fixed {s:?} at {phi}"));
    }
    tally.report("fixed");
    assert_eq!(tally.empties, 1, "{tally:?}");
}

#[test]
fn random_hands_of_three_to_eight_fingers_match_the_engine() {
    let _serial = serial();
    let mut rng = Rng::new(0x5EED_4B45_524E_0002);
    let mut tally = Tally::default();
    for k in 0..3000 {
        let n = rng.count(3, MAX_FINGERS);
        let phi = rng.range(-PI, PI);
        let hand = random_hand(&mut rng, n, phi, k % 3 != 0);
        tally.check(
            &hand.annuli(phi),
            &hand.tolerance(),
            &format!("{n} fingers #{k}"),
        );
    }
    tally.report("random");
    assert!(tally.regions >= 500, "{tally:?}");
    assert!(tally.empties >= 500, "{tally:?}");
}

/// Annuli placed so that circles touch, coincide or nearly coincide, on purpose.
#[test]
fn degenerate_arrangements_match_the_engine() {
    let _serial = serial();
    let mut rng = Rng::new(0x5EED_4B45_524E_0003);
    let mut tally = Tally::default();
    let tol = Tolerance::for_scale(4.0);
    for k in 0..3000 {
        let n = rng.count(2, MAX_FINGERS);
        let mut annuli: Vec<Annulus> = Vec::with_capacity(n);
        let first = {
            let outer = rng.range(0.3, 1.5);
            let inner = if rng.chance(0.3) {
                0.0
            } else {
                outer * rng.range(0.1, 0.9)
            };
            Annulus {
                center: Point::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5)),
                outer,
                inner,
            }
        };
        annuli.push(first);
        while annuli.len() < n {
            let base = annuli[rng.count(0, annuli.len() - 1)];
            let outer = rng.range(0.3, 1.5);
            let inner = if rng.chance(0.3) {
                0.0
            } else {
                outer * rng.range(0.1, 0.9)
            };
            let u = Point::unit(rng.range(0.0, TAU));
            // A small displacement: below the tolerance, just above it, or rounding only.
            let nudge = [0.0, 1e-12, 3e-10, 2e-9, 1e-8][rng.count(0, 4)] * tol.scale;
            let a = match rng.count(0, 7) {
                // The same annulus again, or nearly.
                0 => Annulus {
                    center: base.center + u * nudge,
                    ..base
                },
                // Concentric, radii shared or not.
                1 => Annulus {
                    center: base.center,
                    outer: if rng.chance(0.5) { base.outer } else { outer },
                    inner: if rng.chance(0.5) { base.inner } else { inner },
                },
                // Outer circles externally tangent.
                2 => Annulus {
                    center: base.center + u * (base.outer + outer + nudge),
                    outer,
                    inner,
                },
                // Outer circle internally tangent to the other's outer circle.
                3 => Annulus {
                    center: base.center + u * ((base.outer - outer).abs() + nudge),
                    outer,
                    inner,
                },
                // Outer circle tangent to the other's hole, from inside or outside.
                4 => {
                    let d = if rng.chance(0.5) {
                        (base.inner - outer).abs()
                    } else {
                        base.inner + outer
                    };
                    Annulus {
                        center: base.center + u * (d + nudge),
                        outer,
                        inner,
                    }
                }
                // Hole tangent to the other's outer circle.
                5 if inner > 0.0 => Annulus {
                    center: base.center + u * ((base.outer - inner).abs() + nudge),
                    outer,
                    inner,
                },
                // A circle, not an annulus (one link: inner = outer).
                6 => Annulus {
                    center: base.center + u * rng.range(0.0, 1.0),
                    outer,
                    inner: outer,
                },
                // Anything near.
                _ => Annulus {
                    center: base.center + u * rng.range(0.0, 2.0),
                    outer,
                    inner,
                },
            };
            annuli.push(a);
        }
        tally.check(&annuli, &tol, &format!("degenerate #{k}"));
    }
    tally.report("degenerate");
    assert!(tally.regions >= 300, "{tally:?}");
    assert!(tally.points >= 30, "{tally:?}");
    assert!(tally.empties >= 300, "{tally:?}");
}

#[test]
fn more_fingers_than_the_stack_holds_take_the_heap_and_match_the_engine() {
    let _serial = serial();
    let mut rng = Rng::new(0x5EED_4B45_524E_0004);
    let mut tally = Tally::default();
    for k in 0..40 {
        let n = rng.count(MAX_FINGERS + 1, MAX_FINGERS + 4);
        let phi = rng.range(-PI, PI);
        let hand = random_hand(&mut rng, n, phi, true);
        tally.check(
            &hand.annuli(phi),
            &hand.tolerance(),
            &format!("{n} fingers #{k}"),
        );
    }
    // (`Tally::check` holds each to the engine's area within rounding; the same core, its
    // working arrays on the heap.)
    assert_eq!(tally.cases, 40, "{tally:?}");
    // No annuli, one annulus: nothing to intersect, or the annulus itself.
    let tol = Tolerance::for_scale(1.0);
    assert_eq!(intersection_area(&[], &tol), 0.0);
    let one = Annulus {
        center: Point::new(0.3, -0.2),
        outer: 1.0,
        inner: 0.5,
    };
    tally.check(&[one], &tol, "one annulus");
    assert!((intersection_area(&[one], &tol) - one.area()).abs() < 1e-12);
}

/// The fewest allocations seen over a few attempts of `calls`: the counters are global, so an
/// attempt can see an allocation of the test harness on another thread; an allocation in
/// `calls` itself shows in every attempt.
fn fewest_allocations(mut calls: impl FnMut()) -> usize {
    (0..5)
        .map(|_| {
            let region = Region::new(GLOBAL);
            calls();
            region.change().allocations + region.change().reallocations
        })
        .min()
        .unwrap_or(usize::MAX)
}

#[test]
fn the_kernel_does_not_allocate() {
    let _serial = serial();
    // The counter works: a Vec allocates.
    assert!(fewest_allocations(|| drop(black_box(vec![1u8; 16]))) >= 1);

    let mut rng = Rng::new(0x5EED_4B45_524E_0005);
    let k = 1.0 / 3f64.sqrt();
    let hands: Vec<SymmetricHand> = [
        symmetric(1.0, 0.6, 0.4, 0.3),
        symmetric(1.0, 0.7, 0.4, k),
        symmetric(1.0, 0.5, 0.5, 0.2),
        symmetric(1.0, 0.2, 0.1, 0.05),
    ]
    .into_iter()
    .chain((0..20).map(|_| {
        let l1 = rng.range(0.1, 1.5);
        symmetric(1.0, l1, rng.range(0.1, 1.5), rng.range(0.0, 1.5))
    }))
    .collect();
    let phis: Vec<f64> = (0..50).map(|i| -PI + TAU * f64::from(i) / 50.0).collect();
    let problems: Vec<(Vec<Annulus>, Tolerance)> = hands
        .iter()
        .flat_map(|s| {
            let hand = s.hand().expect("valid lengths");
            phis.iter()
                .map(move |&phi| (hand.annuli(phi), hand.tolerance()))
                .collect::<Vec<_>>()
        })
        .chain((3..=MAX_FINGERS).map(|n| {
            let phi = rng.range(-PI, PI);
            let hand = random_hand(&mut rng, n, phi, true);
            (hand.annuli(phi), hand.tolerance())
        }))
        .collect();
    // At least 1000 calls of each entry point, all kinds of outcome among them.
    assert!(problems.len() >= 1000);
    let outcomes: Vec<Outcome> = problems.iter().map(|(a, t)| classify(a, t).0).collect();
    for kind in [Outcome::Region, Outcome::Empty] {
        assert!(outcomes.contains(&kind), "no {kind:?} case");
    }

    let mut total = 0.0;
    let allocations = fewest_allocations(|| {
        for (annuli, tol) in &problems {
            total += intersection_area(black_box(annuli), black_box(tol));
        }
    });
    assert_eq!(allocations, 0, "intersection_area allocated");
    let allocations = fewest_allocations(|| {
        for s in &hands {
            for &phi in &phis {
                total += symmetric_area(black_box(s), black_box(phi));
            }
        }
    });
    assert_eq!(allocations, 0, "symmetric_area allocated");
    assert!(total > 0.0);
}

#[test]
fn the_kernel_with_limits_does_not_allocate_once_its_arrays_have_grown() {
    use handsynth_workspace::kernel::AreaKernel;
    use handsynth_workspace::limits::limited_fingers;
    let _serial = serial();
    let s = symmetric(1.0, 0.6, 0.4, 0.3);
    let limits = SymmetricLimits {
        joints: Some([[-30.0, 150.0], [-150.0, 0.0]]),
        contact: Some([60.0, 240.0]),
        triangle: true,
    };
    let hand = limits
        .apply(s.hand().expect("a valid hand"))
        .expect("valid limits");
    let tol = hand.tolerance();
    let mut kernel = AreaKernel::new();
    let phis = [-0.4, -0.1, 0.0, 0.2, 0.5];
    let fingers: Vec<_> = phis
        .iter()
        .map(|&phi| limited_fingers(&hand, phi).expect("two-link fingers"))
        .collect();
    for f in &fingers {
        kernel.limited_area(f, &tol);
    }
    let allocations = fewest_allocations(|| {
        for f in &fingers {
            black_box(kernel.limited_area(black_box(f), &tol));
        }
    });
    assert_eq!(allocations, 0);
}
