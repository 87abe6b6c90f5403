//! The report's closed-form criteria (Eq. 19–25) for the symmetric hand, and the exact answer
//! beside them.
//!
//! # The exact condition, in closed form
//!
//! For the symmetric hand the three annuli are congruent (outer radius `R = l1 + l2`, inner
//! `r = |l1 − l2|`) and their centres `C_i` form an equilateral triangle about the base
//! triangle's centre `O`, of circumradius `ρ(φ) = √(l3² + L²/3 − (2/√3)·l3·L·cos φ)` (Eq. 20).
//! The workspace is non-empty exactly when some point of the three outer disks is at least `r`
//! from every centre:
//!
//! * the outer disks share a point iff `ρ ≤ R` (O minimises the largest distance to the
//!   vertices of an acute triangle, and that distance is `ρ`);
//! * the largest, over the outer disks' common part, of the least distance to the three centres
//!   is `g(ρ) = max(ρ, √(R² − 3ρR + 3ρ²))`: the larger of its value at `O` and at the three
//!   points of the outer circles on the lines `C_i O`, beyond `O` (where two distances are
//!   equal and the third is `R`). The other candidates — the corners of the common part and
//!   points where one distance is stationary along a circle — never do better.
//!
//! So, with `q = r / R`, the workspace is non-empty iff `ρ ≤ R` and `g(ρ) ≥ r`: for `q ≤ ½`
//! every `ρ ∈ [0, R]`; for `q > ½` the `ρ` in `[0, ρ₁] ∪ [r, R]`, with
//! `ρ₁ = R(½ − √(12q² − 3)/6)`. The report's test — is `O` in all three annuli, Eq. 19–20 —
//! is `r ≤ ρ ≤ R`: sufficient, since `g(ρ) ≥ ρ`, but not necessary. The two agree on
//! `[r, R]`; the report misses `[0, min(ρ₁, r))` (or `[0, r)` when `q ≤ ½`).
//!
//! The tests check this closed form against the arc-region engine.

use serde::Serialize;

use crate::hand::{HandError, SymmetricHand};

/// A closed interval `[a, b]`.
pub type Interval = [f64; 2];

/// The report's Eq. 20 (equivalently Eq. 19a with its printed `≤` read as the intended `≥`,
/// and Eq. 19b): `(l1 − l2)² ≤ ρ(φ)² ≤ (l1 + l2)²`, i.e. the circumcentre of `C_1C_2C_3`
/// lies in all three annuli.
pub fn report_eq20_holds(hand: &SymmetricHand, phi: f64) -> bool {
    let rho = hand.centre_circumradius(phi);
    let (big_r, r) = radii(hand);
    r <= rho && rho <= big_r
}

fn radii(hand: &SymmetricHand) -> (f64, f64) {
    (hand.l1 + hand.l2, (hand.l1 - hand.l2).abs())
}

/// The exact test, in closed form: is the symmetric hand's workspace at `phi` non-empty?
pub fn exact_nonempty(hand: &SymmetricHand, phi: f64) -> bool {
    let (big_r, r) = radii(hand);
    let rho = hand.centre_circumradius(phi);
    rho <= big_r && best_clearance(rho, big_r) >= r
}

/// `g(ρ)`: the largest, over the common part of three radius-`R` disks about the vertices of an
/// equilateral triangle of circumradius `ρ ≤ R`, of the least distance to a vertex.
pub fn best_clearance(rho: f64, big_r: f64) -> f64 {
    let axis = (big_r * big_r - 3.0 * rho * big_r + 3.0 * rho * rho)
        .max(0.0)
        .sqrt();
    rho.max(axis)
}

/// The circumradii `ρ` of the centre triangle for which the workspace is non-empty, for
/// annuli of outer radius `big_r` and inner radius `r`.
pub fn exact_rho_set(big_r: f64, r: f64) -> Vec<Interval> {
    if r > big_r {
        return Vec::new();
    }
    let q = r / big_r;
    if q <= 0.5 {
        return vec![[0.0, big_r]];
    }
    let rho1 = big_r * (0.5 - (12.0 * q * q - 3.0).sqrt() / 6.0);
    merge(vec![[0.0, rho1.min(r)], [r, big_r]])
}

/// The `l3 ≥ 0` for which `ρ(l3, φ)` falls in one of `rho_set`: `ρ² = (l3 − a)² + b²` with
/// `a = (L/√3)·cos φ` and `b = (L/√3)·|sin φ|`.
pub fn l3_for_rho(base_side: f64, phi: f64, rho_set: &[Interval]) -> Vec<Interval> {
    let a = base_side / 3f64.sqrt() * phi.cos();
    let b = base_side / 3f64.sqrt() * phi.sin().abs();
    let mut out = Vec::new();
    for &[lo, hi] in rho_set {
        if hi < b {
            continue;
        }
        let s_hi = (hi * hi - b * b).max(0.0).sqrt();
        let s_lo = if lo <= b {
            0.0
        } else {
            (lo * lo - b * b).sqrt()
        };
        for [x, y] in [[a - s_hi, a - s_lo], [a + s_lo, a + s_hi]] {
            if y >= 0.0 {
                out.push([x.max(0.0), y]);
            }
        }
    }
    merge(out)
}

/// The exact ranges of `l3` for which the symmetric hand's workspace at `phi` is non-empty.
pub fn exact_l3_ranges(base_side: f64, l1: f64, l2: f64, phi: f64) -> Vec<Interval> {
    l3_for_rho(base_side, phi, &exact_rho_set(l1 + l2, (l1 - l2).abs()))
}

/// The `l3` ranges the report's Eq. 20 test accepts at `phi`: `ρ ∈ [|l1 − l2|, l1 + l2]`.
pub fn report_eq20_l3_ranges(base_side: f64, l1: f64, l2: f64, phi: f64) -> Vec<Interval> {
    l3_for_rho(base_side, phi, &[[(l1 - l2).abs(), l1 + l2]])
}

/// The report's Eq. 24 (φ = 0), as printed: 24a `L/√3 + |l1 − l2| ≤ l3 ≤ L/√3 + (l1 + l2)`,
/// 24b `max{0, L/√3 − (l1 + l2)} ≤ l3 ≤ L/√3 − |l1 − l2|`, and 24c `l3 = L/√3` when `l1 = l2`.
pub fn report_eq24(base_side: f64, l1: f64, l2: f64) -> Vec<Interval> {
    let k = base_side / 3f64.sqrt();
    let (sum, diff) = (l1 + l2, (l1 - l2).abs());
    let mut out = vec![[k + diff, k + sum]];
    let b = [(k - sum).max(0.0), k - diff];
    if b[0] <= b[1] {
        out.push(b);
    }
    merge(out)
}

/// The report's Eq. 25 (φ = π), as printed: `max{0, |l1 − l2| − L/√3} ≤ l3 ≤ (l1 + l2) − L/√3`.
pub fn report_eq25(base_side: f64, l1: f64, l2: f64) -> Vec<Interval> {
    let k = base_side / 3f64.sqrt();
    let lo = ((l1 - l2).abs() - k).max(0.0);
    let hi = l1 + l2 - k;
    if lo <= hi { vec![[lo, hi]] } else { Vec::new() }
}

/// Sorts and merges overlapping or touching intervals.
pub fn merge(mut intervals: Vec<Interval>) -> Vec<Interval> {
    intervals.retain(|i| i[0] <= i[1]);
    intervals.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut out: Vec<Interval> = Vec::new();
    for i in intervals {
        match out.last_mut() {
            Some(last) if i[0] <= last[1] => last[1] = last[1].max(i[1]),
            _ => out.push(i),
        }
    }
    out
}

/// The parts of `a` not in `b`.
pub fn difference(a: &[Interval], b: &[Interval]) -> Vec<Interval> {
    let mut out = Vec::new();
    for &[lo, hi] in a {
        let mut pieces = vec![[lo, hi]];
        for &[x, y] in b {
            pieces = pieces
                .into_iter()
                .flat_map(|[p, q]| {
                    let mut v = Vec::new();
                    if x > p {
                        v.push([p, q.min(x)]);
                    }
                    if y < q {
                        v.push([p.max(y), q]);
                    }
                    v.into_iter().filter(|[s, t]| t > s)
                })
                .collect();
        }
        out.extend(pieces);
    }
    out
}

/// The report's criteria and the exact answer for one symmetric design `(L, l1, l2)`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriteriaComparison {
    /// At φ = 0 (the report's "least non-empty workspace").
    pub phi0: RangePair,
    /// At φ = π (the report's "maximum orientation range").
    pub phipi: RangePair,
}

/// The `l3` ranges of the report beside the exact ones.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RangePair {
    /// The report's (Eq. 24 at φ = 0, Eq. 25 at φ = π).
    pub seed: Vec<Interval>,
    /// The exact ranges.
    pub exact: Vec<Interval>,
    /// `l3` the exact answer admits and the report does not.
    pub missed_by_seed: Vec<Interval>,
    /// `l3` the report admits and the exact answer does not (the report's criteria are
    /// sufficient, so this should be empty).
    pub wrongly_admitted_by_seed: Vec<Interval>,
}

impl RangePair {
    fn new(seed: Vec<Interval>, exact: Vec<Interval>) -> RangePair {
        RangePair {
            missed_by_seed: difference(&exact, &seed),
            wrongly_admitted_by_seed: difference(&seed, &exact),
            seed,
            exact,
        }
    }
}

/// The report's Eq. 24 and 25 beside the exact ranges, for the design `(L, l1, l2)`.
pub fn compare(base_side: f64, l1: f64, l2: f64) -> Result<CriteriaComparison, HandError> {
    SymmetricHand {
        base_side,
        l1,
        l2,
        grasp_radius: 0.0,
    }
    .validate()?;
    Ok(CriteriaComparison {
        phi0: RangePair::new(
            report_eq24(base_side, l1, l2),
            exact_l3_ranges(base_side, l1, l2, 0.0),
        ),
        phipi: RangePair::new(
            report_eq25(base_side, l1, l2),
            exact_l3_ranges(base_side, l1, l2, std::f64::consts::PI),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_design_notes_counterexample() {
        // L = 1, l1 = 1.25, l2 = 0.75, l3 = 1/√3 + 0.1, φ = 0: the report says infeasible.
        let h = SymmetricHand {
            base_side: 1.0,
            l1: 1.25,
            l2: 0.75,
            grasp_radius: 1.0 / 3f64.sqrt() + 0.1,
        };
        assert!(!report_eq20_holds(&h, 0.0));
        assert!(exact_nonempty(&h, 0.0));
        let k = 1.0 / 3f64.sqrt();
        let in_any = |set: &[Interval], x: f64| set.iter().any(|i| i[0] <= x && x <= i[1]);
        assert!(!in_any(&report_eq24(1.0, 1.25, 0.75), k + 0.1));
        assert!(in_any(&exact_l3_ranges(1.0, 1.25, 0.75, 0.0), k + 0.1));
    }

    #[test]
    fn eq20_ranges_at_zero_and_pi_are_eq24_and_eq25() {
        for (l1, l2) in [(0.6, 0.4), (1.25, 0.75), (0.3, 0.3), (2.0, 0.1)] {
            let close = |a: &[Interval], b: &[Interval]| {
                a.len() == b.len()
                    && a.iter()
                        .zip(b)
                        .all(|(x, y)| (x[0] - y[0]).abs() < 1e-12 && (x[1] - y[1]).abs() < 1e-12)
            };
            assert!(
                close(
                    &report_eq20_l3_ranges(1.0, l1, l2, 0.0),
                    &report_eq24(1.0, l1, l2)
                ),
                "{l1} {l2}"
            );
            assert!(
                close(
                    &report_eq20_l3_ranges(1.0, l1, l2, std::f64::consts::PI),
                    &report_eq25(1.0, l1, l2)
                ),
                "{l1} {l2}"
            );
        }
    }

    #[test]
    fn interval_difference() {
        assert_eq!(
            difference(&[[0.0, 4.0]], &[[1.0, 2.0]]),
            vec![[0.0, 1.0], [2.0, 4.0]]
        );
        assert_eq!(
            difference(&[[0.0, 1.0]], &[[0.0, 1.0]]),
            Vec::<Interval>::new()
        );
    }
}
