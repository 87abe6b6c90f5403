//! The area kernel (`kernel::intersection_area`, `kernel::symmetric_area`) against the engine
//! (`classify(…).1.area`, the arc-region engine's Green's-theorem area), on hands of every kind
//! the fuzzer can build: random hands moved and scaled, hands of any valid numbers, arrangements
//! made degenerate on purpose (coincident, concentric, tangent circles, nudged by a few
//! tolerances), and the report's symmetric hand.
//!
//! The comparison is `tests/kernel.rs`'s, with its allowance near degenerate geometry: the area
//! to 1e-12 relative, or to 1e-12·scale² where the area is near zero; and the same outcome —
//! the kernel's area is 0 wherever the engine finds no region, and non-zero wherever it finds
//! one of area beyond that allowance. Debug assertions are on, so the arrangement core's
//! `debug_assert` checks every piece the kernel classifies by counting crossings against its
//! midpoint's classification.

#![no_main]

use std::f64::consts::{PI, TAU};

use arbitrary::{Arbitrary, Unstructured};
use handsynth_fuzz::{Num, in_range};
use handsynth_workspace::kernel::{intersection_area, symmetric_area};
use handsynth_workspace::{
    Annulus, Outcome, PlanarFinger, PlanarHand, Point, SymmetricHand, Tolerance, classify,
};
use libfuzzer_sys::fuzz_target;

/// The most fingers built: one more than the kernel's `MAX_FINGERS`, so its fallback runs too.
const MOST_FINGERS: usize = 9;

#[derive(Debug, Arbitrary)]
enum Input {
    /// A random hand (`tests/kernel.rs`'s `random_hand`), moved and scaled.
    Hand(Vec<u8>),
    /// Any valid hand, from any numbers (magnitudes up to 1e100 included).
    AnyHand(Vec<(Num, Num, Vec<Num>, Num, Num)>, Num),
    /// Annuli placed so that circles touch, coincide or nearly coincide (`tests/kernel.rs`'s
    /// `degenerate_arrangements_match_the_engine`).
    Degenerate(Vec<u8>),
    /// The report's symmetric hand.
    Symmetric(Vec<u8>),
}

fn check(annuli: &[Annulus], tol: &Tolerance) {
    let (outcome, region, _) = classify(annuli, tol);
    let engine = region.area;
    let kernel = intersection_area(annuli, tol);
    let diff = (kernel - engine).abs();
    let scale2 = tol.scale * tol.scale;
    assert!(
        diff <= 1e-12 * engine.abs() || diff <= 1e-12 * scale2,
        "kernel {kernel}, engine {engine} ({outcome:?}), annuli {annuli:?}, {tol:?}"
    );
    // The kernel counts an area only where the engine finds a region (interior farther than
    // the tolerance from every circle); a region's area may round to zero (or the kernel's to
    // a few ulps of scale² where the engine's is zero) only within the allowance above.
    if outcome != Outcome::Region {
        assert_eq!(
            kernel, 0.0,
            "the engine finds no region ({outcome:?}) but the kernel an area: annuli {annuli:?}, {tol:?}"
        );
    } else if engine.abs() > 1e-12 * scale2 {
        assert_ne!(
            kernel, 0.0,
            "the engine finds a region of area {engine} but the kernel none: annuli {annuli:?}, {tol:?}"
        );
    }
}

fn count(u: &mut Unstructured, lo: usize, hi: usize) -> arbitrary::Result<usize> {
    u.int_in_range(lo..=hi)
}

fn random_hand(u: &mut Unstructured) -> arbitrary::Result<(PlanarHand, f64)> {
    let n = count(u, 2, MOST_FINGERS)?;
    let phi = in_range(u, -PI, PI)?;
    let anchored: bool = u.arbitrary()?;
    let p0 = Point::new(in_range(u, -0.5, 0.5)?, in_range(u, -0.5, 0.5)?);
    let mut fingers = Vec::with_capacity(n);
    for _ in 0..n {
        let k = if u.ratio(1, 30)? { 1 } else { count(u, 2, 3)? };
        let links = (0..k)
            .map(|_| in_range(u, 0.15, 1.2))
            .collect::<arbitrary::Result<Vec<f64>>>()?;
        let contact = Point::new(in_range(u, -0.4, 0.4)?, in_range(u, -0.4, 0.4)?);
        let base = if anchored {
            let sum: f64 = links.iter().sum();
            let longest = links.iter().copied().fold(0.0, f64::max);
            let inner = (2.0 * longest - sum).max(0.0);
            // Where between the reach limits: anywhere, or right at one of them.
            let t = match u.int_in_range(0..=3)? {
                0 => 0.0,
                1 => 1.0,
                _ => in_range(u, 0.0, 1.0)?,
            };
            let tip = p0 + contact.rotated(phi);
            tip + Point::unit(in_range(u, 0.0, TAU)?) * (inner + t * (sum - inner))
        } else {
            Point::new(in_range(u, -2.0, 2.0)?, in_range(u, -2.0, 2.0)?)
        };
        fingers.push(PlanarFinger {
            base: [base.x, base.y],
            links,
            contact: [contact.x, contact.y],
            ..Default::default()
        });
    }
    // Scaled by 10^k and moved by up to 10^m of its own size.
    let scale = 10f64.powi(u.int_in_range(-8..=8)?);
    let shift = 10f64.powi(u.int_in_range(-3..=9)?) * scale;
    let (dx, dy) = if u.arbitrary()? {
        (in_range(u, -shift, shift)?, in_range(u, -shift, shift)?)
    } else {
        (0.0, 0.0)
    };
    for f in &mut fingers {
        f.base = [f.base[0] * scale + dx, f.base[1] * scale + dy];
        f.links.iter_mut().for_each(|l| *l *= scale);
        f.contact = [f.contact[0] * scale, f.contact[1] * scale];
    }
    Ok((
        PlanarHand {
            fingers,
            object: None,
        },
        phi,
    ))
}

fn degenerate(u: &mut Unstructured) -> arbitrary::Result<(Vec<Annulus>, Tolerance)> {
    let tol = Tolerance::for_scale(4.0);
    let n = count(u, 1, MOST_FINGERS)?;
    let annulus = |u: &mut Unstructured| -> arbitrary::Result<(f64, f64)> {
        let outer = in_range(u, 0.3, 1.5)?;
        let inner = if u.ratio(3, 10)? {
            0.0
        } else {
            outer * in_range(u, 0.1, 0.9)?
        };
        Ok((outer, inner))
    };
    let (outer, inner) = annulus(u)?;
    let mut annuli = vec![Annulus {
        center: Point::new(in_range(u, -0.5, 0.5)?, in_range(u, -0.5, 0.5)?),
        outer,
        inner,
    }];
    while annuli.len() < n {
        let base = annuli[count(u, 0, annuli.len() - 1)?];
        let (outer, inner) = annulus(u)?;
        let dir = Point::unit(in_range(u, 0.0, TAU)?);
        let nudge =
            [0.0, 1e-12, 3e-10, 1e-9, 2e-9, 1e-8, -1e-9, -3e-10][count(u, 0, 7)?] * tol.scale;
        let a = match count(u, 0, 7)? {
            0 => Annulus {
                center: base.center + dir * nudge,
                ..base
            },
            1 => Annulus {
                center: base.center,
                outer: if u.arbitrary()? { base.outer } else { outer },
                inner: if u.arbitrary()? { base.inner } else { inner },
            },
            2 => Annulus {
                center: base.center + dir * (base.outer + outer + nudge),
                outer,
                inner,
            },
            3 => Annulus {
                center: base.center + dir * ((base.outer - outer).abs() + nudge),
                outer,
                inner,
            },
            4 => {
                let d = if u.arbitrary()? {
                    (base.inner - outer).abs()
                } else {
                    base.inner + outer
                };
                Annulus {
                    center: base.center + dir * (d + nudge),
                    outer,
                    inner,
                }
            }
            5 if inner > 0.0 => Annulus {
                center: base.center + dir * ((base.outer - inner).abs() + nudge),
                outer,
                inner,
            },
            6 => Annulus {
                center: base.center + dir * in_range(u, 0.0, 1.0)?,
                outer,
                inner: outer,
            },
            _ => Annulus {
                center: base.center + dir * in_range(u, 0.0, 2.0)?,
                outer,
                inner,
            },
        };
        annuli.push(a);
    }
    Ok((annuli, tol))
}

fn symmetric(u: &mut Unstructured) -> arbitrary::Result<(SymmetricHand, f64)> {
    let l = in_range(u, 0.5, 2.0)?;
    let l1 = l * in_range(u, 0.1, 1.5)?;
    let l2 = if u.ratio(15, 100)? {
        l1
    } else {
        l * in_range(u, 0.1, 1.5)?
    };
    let k = l / 3f64.sqrt();
    let l3 = match count(u, 0, 9)? {
        0 => k,
        1 => k + l1 + l2,
        2 => (k - (l1 - l2).abs()).abs(),
        _ => in_range(u, 0.0, k + l1 + l2)?,
    };
    let phi = match count(u, 0, 5)? {
        0 => 0.0,
        1 => PI,
        _ => in_range(u, -PI, PI)?,
    };
    Ok((
        SymmetricHand {
            base_side: l,
            l1,
            l2,
            grasp_radius: l3,
        },
        phi,
    ))
}

fuzz_target!(|input: Input| {
    match input {
        Input::Hand(bytes) => {
            let Ok((hand, phi)) = random_hand(&mut Unstructured::new(&bytes)) else {
                return;
            };
            if hand.validate().is_ok() {
                check(&hand.annuli(phi), &hand.tolerance());
            }
        }
        Input::AnyHand(fingers, phi) => {
            let hand = PlanarHand {
                fingers: fingers
                    .iter()
                    .take(MOST_FINGERS)
                    .map(|(bx, by, links, cx, cy)| PlanarFinger {
                        base: [bx.value(), by.value()],
                        links: links.iter().take(4).map(|l| l.value()).collect(),
                        contact: [cx.value(), cy.value()],
                        ..Default::default()
                    })
                    .collect(),
                object: None,
            };
            let phi = phi.value();
            if hand.validate().is_ok() && phi.is_finite() && phi.abs() <= 1e6 {
                check(&hand.annuli(phi), &hand.tolerance());
            }
        }
        Input::Degenerate(bytes) => {
            if let Ok((annuli, tol)) = degenerate(&mut Unstructured::new(&bytes)) {
                check(&annuli, &tol);
            }
        }
        Input::Symmetric(bytes) => {
            let Ok((s, phi)) = symmetric(&mut Unstructured::new(&bytes)) else {
                return;
            };
            let Ok(hand) = s.hand() else { return };
            let (annuli, tol) = (hand.annuli(phi), hand.tolerance());
            check(&annuli, &tol);
            let engine = classify(&annuli, &tol).1.area;
            let direct = symmetric_area(&s, phi);
            let diff = (direct - engine).abs();
            assert!(
                diff <= 1e-12 * engine || diff <= 1e-12 * tol.scale * tol.scale,
                "symmetric_area {direct} vs engine {engine}: {s:?} at {phi}"
            );
        }
    }
});
