//! The total-orientation workspace (`total_orientation`) against its sub-ranges: the points
//! that stay in the workspace for every orientation of `[a, b]` stay in it for every
//! orientation of any `[c, d] ⊆ [a, b]`, so the sub-range's workspace is never smaller — its
//! area at least the range's less what the tolerance allows (a boundary good to
//! `Tolerance::length`: that times the perimeter, and at least `Tolerance::area`), and never a
//! lesser outcome (empty < point < curve < region). A
//! sub-range of zero length is compared with the constant-orientation workspace at that
//! orientation too (issue 12 found a total-orientation area above it by twice the tolerance).

#![no_main]

use std::f64::consts::{PI, TAU};

use arbitrary::Unstructured;
use handsynth_fuzz::in_range;
use handsynth_workspace::{
    Outcome, PlanarFinger, PlanarHand, constant_orientation, total_orientation,
};
use libfuzzer_sys::fuzz_target;

/// How many times the tolerance's allowance a sub-range's area may fall below the range's:
/// 1, the property, unless `FUZZ_SUBRANGE_ALLOWANCE` says otherwise (to measure how far a
/// breach goes: finding F3, fixed in 00e4098, reached 6900).
fn allowance() -> f64 {
    static ALLOWANCE: std::sync::OnceLock<f64> = std::sync::OnceLock::new();
    *ALLOWANCE.get_or_init(|| {
        std::env::var("FUZZ_SUBRANGE_ALLOWANCE")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(1.0)
    })
}

fn rank(o: Outcome) -> u8 {
    match o {
        Outcome::Empty => 0,
        Outcome::Point => 1,
        Outcome::Curve => 2,
        Outcome::Region => 3,
    }
}

/// A hand of two to four fingers that often has a workspace over a range: bases near a unit
/// triangle (`tests/total_orientation.rs`'s `random_hand`), or anywhere, scaled.
fn hand(u: &mut Unstructured) -> arbitrary::Result<PlanarHand> {
    let n = u.int_in_range(2..=4)?;
    let bases = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.866], [0.5, 0.3]];
    let near: bool = u.arbitrary()?;
    let mut fingers = Vec::with_capacity(n);
    for b in bases.iter().take(n) {
        let (rho, angle) = match u.int_in_range(0..=9)? {
            0 => (0.0, 0.0),
            _ => (in_range(u, 0.0, 0.5)?, in_range(u, -PI, PI)?),
        };
        let k = match u.int_in_range(0..=9)? {
            0 => 1,
            1 => 3,
            _ => 2,
        };
        let mut links = Vec::with_capacity(k);
        for _ in 0..k {
            links.push(in_range(u, 0.05, 1.0)?);
        }
        if k == 2 && u.ratio(1, 10)? {
            links[1] = links[0];
        }
        let base = if near {
            [
                b[0] + in_range(u, -0.1, 0.1)?,
                b[1] + in_range(u, -0.1, 0.1)?,
            ]
        } else {
            [in_range(u, -1.0, 2.0)?, in_range(u, -1.0, 2.0)?]
        };
        fingers.push(PlanarFinger {
            base,
            links,
            contact: [rho * angle.cos(), rho * angle.sin()],
            ..Default::default()
        });
    }
    let scale = 10f64.powi(u.int_in_range(-3..=3)?);
    for f in &mut fingers {
        f.base = [f.base[0] * scale, f.base[1] * scale];
        f.links.iter_mut().for_each(|l| *l *= scale);
        f.contact = [f.contact[0] * scale, f.contact[1] * scale];
    }
    Ok(PlanarHand {
        fingers,
        object: None,
    })
}

/// A range length: tiny (down to 1e-12 rad), moderate, near and beyond a full turn.
fn length(u: &mut Unstructured) -> arbitrary::Result<f64> {
    Ok(match u.int_in_range(0..=5)? {
        0 => 0.0,
        1 => 10f64.powf(in_range(u, -12.0, -3.0)?),
        2 => TAU * (1.0 - 10f64.powf(in_range(u, -12.0, -3.0)?)),
        3 => TAU * in_range(u, 1.0, 1.5)?,
        _ => in_range(u, 0.0, TAU)?,
    })
}

fuzz_target!(|bytes: &[u8]| {
    let mut u = Unstructured::new(bytes);
    let Ok(hand) = hand(&mut u) else { return };
    let Ok(start) = in_range(&mut u, -PI, PI) else {
        return;
    };
    let Ok(len) = length(&mut u) else { return };
    let (a, b) = (start, start + len);
    // The sub-range [c, d]: its ends at fractions of the range, or at the range's own ends.
    let at = |u: &mut Unstructured| -> arbitrary::Result<f64> {
        Ok(match u.int_in_range(0..=4)? {
            0 => a,
            1 => b,
            _ => a + (b - a) * in_range(u, 0.0, 1.0)?,
        })
    };
    let (Ok(x), Ok(y)) = (at(&mut u), at(&mut u)) else {
        return;
    };
    let (c, d) = (x.min(y).max(a), x.max(y).min(b));
    let whole = total_orientation(&hand, a, b).expect("a valid hand and range");
    let part = total_orientation(&hand, c, d).expect("a valid hand and sub-range");
    let tol = whole.tolerance;
    // The boundary is good to the tolerance's length, so the area to that times the perimeter
    // (finding F11, fuzz/RESULTS.md: 1.3 × tol.area, within this); never less than tol.area.
    let slack = allowance()
        * tol
            .area
            .max(tol.length * whole.region.perimeter.max(part.region.perimeter));
    let context = format!("{hand:?}: [{a:e}, {b:e}] ⊇ [{c:e}, {d:e}]");
    assert!(
        part.region.area >= whole.region.area - slack,
        "{context}: the sub-range's area {:e} ({:?}) is below the range's {:e} ({:?}) by {:e}, more than the tolerance {:e}",
        part.region.area,
        part.outcome,
        whole.region.area,
        whole.outcome,
        whole.region.area - part.region.area,
        tol.area
    );
    assert!(
        rank(part.outcome) >= rank(whole.outcome),
        "{context}: the sub-range's workspace is {:?} (area {:e}), the range's {:?} (area {:e})",
        part.outcome,
        part.region.area,
        whole.outcome,
        whole.region.area
    );
    if c == d {
        let constant = constant_orientation(&hand, c).expect("a valid hand");
        assert!(
            constant.region.area >= whole.region.area - slack,
            "{context}: the constant-orientation area at {c:e}, {:e} ({:?}), is below the range's {:e} ({:?}) by {:e}, more than the tolerance {:e}",
            constant.region.area,
            constant.outcome,
            whole.region.area,
            whole.outcome,
            whole.region.area - constant.region.area,
            tol.area
        );
        assert!(
            rank(constant.outcome) >= rank(whole.outcome),
            "{context}: the constant-orientation workspace at {c:e} is {:?}, the range's {:?}",
            constant.outcome,
            whole.outcome
        );
    }
});
