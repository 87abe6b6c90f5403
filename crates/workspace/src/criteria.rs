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

/// Eq. 19a as printed has `≤` where `≥` is meant.
pub const EQ19A_TYPO: &str = "Eq. 19a prints (l1 + l2) ≤ d/[2 sin(D)], a typo for ≥: the outer \
     radius must reach the circumcentre of C1C2C3. Eq. 20a, its square, has the intended ≥; this \
     tool reads Eq. 19a that way.";

/// What the report's Eq. 24c claims, and what is true.
pub const EQ24C_NOTE: &str = "Eq. 24c says that at l3 = L/√3 (φ = 0) l1 must equal l2. In fact \
     the three annulus centres then coincide and the workspace is the whole annulus, \
     π((l1 + l2)² − (l1 − l2)²) = 4π·l1·l2, whatever l1 and l2.";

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
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct RangePair {
    /// The report's (Eq. 24 at φ = 0, Eq. 25 at φ = π).
    #[cfg_attr(feature = "openapi", schema(value_type = Vec<[f64; 2]>))]
    pub seed: Vec<Interval>,
    /// The exact ranges.
    #[cfg_attr(feature = "openapi", schema(value_type = Vec<[f64; 2]>))]
    pub exact: Vec<Interval>,
    /// `l3` the exact answer admits and the report does not.
    #[cfg_attr(feature = "openapi", schema(value_type = Vec<[f64; 2]>))]
    pub missed_by_seed: Vec<Interval>,
    /// `l3` the report admits and the exact answer does not (the report's criteria are
    /// sufficient, so this should be empty).
    #[cfg_attr(feature = "openapi", schema(value_type = Vec<[f64; 2]>))]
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

/// Whether the arc-region engine confirms `ranges` (the exact `l3` ranges at `phi`): at every
/// endpoint that is not `l3 = 0`, the workspace is non-empty `step` inside the range and empty
/// `step` outside it, and non-empty at every range's midpoint. `step` is relative to the hand's
/// size (`1e-6` is far above the engine's tolerance and far below any feature of the ranges).
pub fn engine_confirms(
    base_side: f64,
    l1: f64,
    l2: f64,
    phi: f64,
    ranges: &[Interval],
    step: f64,
) -> bool {
    let nonempty = |l3: f64| {
        let hand = SymmetricHand {
            base_side,
            l1,
            l2,
            grasp_radius: l3,
        };
        match hand.hand() {
            Ok(h) => crate::workspace::constant_orientation(&h, phi)
                .is_ok_and(|w| w.outcome != crate::workspace::Outcome::Empty),
            Err(_) => false,
        }
    };
    let d = step * (base_side + l1 + l2);
    ranges.iter().all(|&[a, b]| {
        let inner_ok =
            nonempty(0.5 * (a + b)) && (b - a < 2.0 * d || (nonempty(a + d) && nonempty(b - d)));
        let outer_ok = (a <= d || !nonempty(a - d)) && !nonempty(b + d);
        inner_ok && outer_ok
    })
}

/// How one of the report's criteria fares against the exact answer over a grid of designs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CriterionSurvey {
    /// Which criterion: `"Eq. 20"`, `"Eq. 24"` or `"Eq. 25"`.
    pub criterion: &'static str,
    /// The orientations it was tried at, degrees.
    pub phi_deg: Vec<f64>,
    /// Designs `(l1, l2, l3, φ)` tried.
    pub designs: usize,
    /// Designs where the criterion and the exact answer agree.
    pub agree: usize,
    /// Designs the criterion calls infeasible whose workspace is not empty.
    pub missed_by_report: usize,
    /// Designs the criterion calls feasible whose workspace is empty (it is sufficient: 0).
    pub wrongly_admitted_by_report: usize,
    /// The missed designs with the largest workspace, largest first.
    pub worst: Vec<Counterexample>,
}

/// A design the report's criterion calls infeasible, with the area of its actual workspace.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Counterexample {
    /// Base side `L`.
    pub base_side: f64,
    /// `l1`.
    pub l1: f64,
    /// `l2`.
    pub l2: f64,
    /// `l3`.
    pub l3: f64,
    /// Orientation, degrees.
    pub phi_deg: f64,
    /// Area of the exact workspace.
    pub area: f64,
}

/// The grid of [`survey`]: `L = 1`, `l1, l2` in `step..=max_link` by `step`, `l3` in
/// `0..=max_grasp` by `step`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SurveyGrid {
    /// Grid step for all lengths.
    pub step: f64,
    /// Largest link length.
    pub max_link: f64,
    /// Largest grasp radius.
    pub max_grasp: f64,
    /// Counterexamples kept per criterion.
    pub worst: usize,
}

impl Default for SurveyGrid {
    /// Steps of 0.05 up to links of 1.5 and grasp radii of 2 (30 × 30 × 41 designs).
    fn default() -> SurveyGrid {
        SurveyGrid {
            step: 0.05,
            max_link: 1.5,
            max_grasp: 2.0,
            worst: 5,
        }
    }
}

/// Eq. 20 (at φ = 0°, 30°, …, 180°), Eq. 24 (φ = 0) and Eq. 25 (φ = π) against the exact
/// answer over `grid`, with the exact workspace area of the worst misses from the engine.
pub fn survey(grid: &SurveyGrid) -> Vec<CriterionSurvey> {
    // k / per_unit, not k·step: 29/20 prints as 1.45, 29·0.05 as 1.4500000000000002.
    let per_unit = (1.0 / grid.step).round();
    let steps = |max: f64, from: usize| -> Vec<f64> {
        let n = (max * per_unit).round() as usize;
        (from..=n).map(|k| k as f64 / per_unit).collect()
    };
    let (links, grasps) = (steps(grid.max_link, 1), steps(grid.max_grasp, 0));
    let l = 1.0;
    let in_any = |set: &[Interval], x: f64| set.iter().any(|i| i[0] <= x && x <= i[1]);
    type Test<'a> = Box<dyn Fn(&SymmetricHand, f64) -> bool + 'a>;
    let eq24: Test = Box::new(|h, _| in_any(&report_eq24(h.base_side, h.l1, h.l2), h.grasp_radius));
    let eq25: Test = Box::new(|h, _| in_any(&report_eq25(h.base_side, h.l1, h.l2), h.grasp_radius));
    let eq20: Test = Box::new(report_eq20_holds);
    let criteria: [(&'static str, Vec<f64>, Test); 3] = [
        ("Eq. 20", (0..=6).map(|k| 30.0 * k as f64).collect(), eq20),
        ("Eq. 24", vec![0.0], eq24),
        ("Eq. 25", vec![180.0], eq25),
    ];
    criteria
        .into_iter()
        .map(|(criterion, phis, test)| {
            let mut s = CriterionSurvey {
                criterion,
                phi_deg: phis.clone(),
                designs: 0,
                agree: 0,
                missed_by_report: 0,
                wrongly_admitted_by_report: 0,
                worst: Vec::new(),
            };
            let mut missed: Vec<SymmetricHand> = Vec::new();
            let mut missed_phi: Vec<f64> = Vec::new();
            for &l1 in &links {
                for &l2 in &links {
                    for &l3 in &grasps {
                        for &phi_deg in &phis {
                            let h = SymmetricHand {
                                base_side: l,
                                l1,
                                l2,
                                grasp_radius: l3,
                            };
                            let phi = phi_deg.to_radians();
                            let (report, exact) = (test(&h, phi), exact_nonempty(&h, phi));
                            s.designs += 1;
                            match (report, exact) {
                                (a, b) if a == b => s.agree += 1,
                                (false, true) => {
                                    s.missed_by_report += 1;
                                    missed.push(h);
                                    missed_phi.push(phi_deg);
                                }
                                _ => s.wrongly_admitted_by_report += 1,
                            }
                        }
                    }
                }
            }
            // The largest workspaces among the misses: the engine's area for each.
            let mut examples: Vec<Counterexample> = missed
                .iter()
                .zip(&missed_phi)
                .filter_map(|(h, &phi_deg)| {
                    let hand = h.hand().ok()?;
                    let annuli = hand.annuli(phi_deg.to_radians());
                    let (_, region, _) = crate::workspace::classify(&annuli, &hand.tolerance());
                    Some(Counterexample {
                        base_side: h.base_side,
                        l1: h.l1,
                        l2: h.l2,
                        l3: h.grasp_radius,
                        phi_deg,
                        area: region.area,
                    })
                })
                .collect();
            examples.sort_by(|a, b| b.area.total_cmp(&a.area));
            examples.truncate(grid.worst);
            s.worst = examples;
            s
        })
        .collect()
}
