//! The report's constraint conditions (Eq. 3–6c, 9), evaluated one by one with their data.
//!
//! [`assess`] returns every condition with its verdict and the numbers it compared, for people;
//! [`is_admissible`] answers the same question without allocating, for the enumerator.

use serde::{Deserialize, Serialize};

use crate::contact::Space;
use crate::mobility::{Finger, mobility};
use crate::range::IntRange;

/// Bounds of the design space: the report's Eq. 3–4 and the joints a finger may have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Limits {
    /// Admissible total mobility `F` (the report: 3..6, Eq. 3).
    pub mobility: IntRange,
    /// Admissible number of fingers `n` (the report: 3..6, Eq. 4).
    pub fingers: IntRange,
    /// Fewest joints on one finger (1: every finger has a joint).
    pub min_joints: u32,
    /// Most joints on one finger, if bounded.
    pub max_joints: Option<u32>,
}

/// The report's range for both mobility and finger count (Eq. 3–4).
const REPORT_RANGE: IntRange = IntRange::ordered(3, 6);

impl Default for Limits {
    /// The report's design space: `3 ≤ F ≤ 6`, `3 ≤ n ≤ 6`, at least one joint a finger.
    fn default() -> Limits {
        Limits {
            mobility: REPORT_RANGE,
            fingers: REPORT_RANGE,
            min_joints: 1,
            max_joints: None,
        }
    }
}

/// Which condition a [`Check`] evaluates.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(tag = "condition", rename_all = "snake_case")]
pub enum Condition {
    /// `F_min ≤ F ≤ F_max` (Eq. 3).
    MobilityRange,
    /// `n_min ≤ n ≤ n_max` (Eq. 4).
    FingerRange,
    /// Every finger has at least the minimum number of joints (and at most the maximum).
    JointRange {
        /// The fingers (1-based) outside the range, or, if none, the ones nearest its ends.
        fingers: Vec<usize>,
    },
    /// Force closure by counting: `Σ (λ − f_i) ≥ λ + 1` (Eq. 5a).
    ForceClosure,
    /// Davies: the subchain of base, object and `fingers` has mobility `≥ F` (Eq. 6c; Eq. 9 for
    /// one finger). For each subset size, the subset with the least mobility is checked, which
    /// decides the condition for all subsets of that size.
    Subchain {
        /// The fingers of the subchain, 1-based, in the caller's order.
        fingers: Vec<usize>,
    },
}

/// One evaluated condition: `min ≤ value ≤ max` (either bound may be absent) and whether it held.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Check {
    /// What was checked.
    #[serde(flatten)]
    pub condition: Condition,
    /// The report's equation number, if the condition is one of the report's.
    pub equation: Option<&'static str>,
    /// The inequality in words, with the numbers filled in.
    pub statement: String,
    /// The quantity compared.
    pub value: i64,
    /// Its lower bound, if any.
    pub min: Option<i64>,
    /// Its upper bound, if any.
    pub max: Option<i64>,
    /// Whether `min ≤ value ≤ max`.
    pub holds: bool,
}

impl Check {
    fn new(
        condition: Condition,
        equation: Option<&'static str>,
        statement: String,
        value: i64,
        min: Option<i64>,
        max: Option<i64>,
    ) -> Check {
        let holds = min.is_none_or(|m| value >= m) && max.is_none_or(|m| value <= m);
        Check {
            condition,
            equation,
            statement,
            value,
            min,
            max,
            holds,
        }
    }
}

/// A structure's mobility and every admissibility condition, evaluated.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Assessment {
    /// Total mobility by Grübler's formula (Eq. 2).
    pub mobility: i64,
    /// Every condition, in the report's order.
    pub checks: Vec<Check>,
}

impl Assessment {
    /// Whether every condition holds.
    pub fn admissible(&self) -> bool {
        self.checks.iter().all(|c| c.holds)
    }

    /// The conditions that failed.
    pub fn violations(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| !c.holds)
    }
}

/// The report's label for the subchain condition on `size` fingers.
fn subchain_equation(size: usize) -> &'static str {
    match size {
        1 => "9",
        2 => "6a",
        3 => "6b",
        _ => "6c",
    }
}

/// Evaluates every admissibility condition of `fingers` (in the caller's order) within `limits`.
pub fn assess(space: Space, fingers: &[Finger], limits: &Limits) -> Assessment {
    let lambda = space.lambda() as i64;
    let total = mobility(space, fingers);
    let n = fingers.len();
    let mut checks = Vec::with_capacity(n + 4);

    checks.push(Check::new(
        Condition::MobilityRange,
        Some("3"),
        format!(
            "{} ≤ F = {total} ≤ {}",
            limits.mobility.min(),
            limits.mobility.max()
        ),
        total,
        Some(limits.mobility.min() as i64),
        Some(limits.mobility.max() as i64),
    ));
    checks.push(Check::new(
        Condition::FingerRange,
        Some("4"),
        format!(
            "{} ≤ n = {n} ≤ {}",
            limits.fingers.min(),
            limits.fingers.max()
        ),
        n as i64,
        Some(limits.fingers.min() as i64),
        Some(limits.fingers.max() as i64),
    ));

    if let Some(check) = joint_range_check(fingers, limits) {
        checks.push(check);
    }

    let constraints: i64 = fingers.iter().map(|f| f.constraints(space)).sum();
    checks.push(Check::new(
        Condition::ForceClosure,
        Some("5a"),
        format!(
            "Σ(λ − f_i) = {constraints} ≥ λ + 1 = {}",
            space.closure_constraints()
        ),
        constraints,
        Some(space.closure_constraints() as i64),
        None,
    ));

    // Davies. Subchain S has mobility λ + Σ_S surplus; the least over subsets of size k is
    // reached by the k fingers of least surplus, so sorting once decides every size.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| (fingers[i].surplus(space), i));
    for (i, finger) in fingers.iter().enumerate() {
        // Subchain of finger i alone: λ + N_i − (λ − f_i) ≥ F, written as Eq. 9: N_i ≥ F − f_i.
        let bound = total - finger.contact_dof as i64;
        checks.push(Check::new(
            Condition::Subchain {
                fingers: vec![i + 1],
            },
            Some(subchain_equation(1)),
            format!(
                "finger {} alone: N = {} ≥ F − f = {bound}",
                i + 1,
                finger.joints
            ),
            finger.joints as i64,
            Some(bound),
            None,
        ));
    }
    let mut prefix = lambda;
    for size in 1..n {
        prefix += fingers[order[size - 1]].surplus(space);
        if size == 1 {
            continue; // decided finger by finger above
        }
        let mut subset: Vec<usize> = order[..size].iter().map(|&i| i + 1).collect();
        subset.sort_unstable();
        let names = subset
            .iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(", ");
        checks.push(Check::new(
            Condition::Subchain { fingers: subset },
            Some(subchain_equation(size)),
            format!("least mobile subchain of {size}, fingers {{{names}}}: mobility {prefix} ≥ F = {total}"),
            prefix,
            Some(total),
            None,
        ));
    }

    Assessment {
        mobility: total,
        checks,
    }
}

fn joint_range_check(fingers: &[Finger], limits: &Limits) -> Option<Check> {
    let lowest = fingers.iter().map(|f| f.joints).min()?;
    let highest = fingers.iter().map(|f| f.joints).max()?;
    let outside: Vec<usize> = fingers
        .iter()
        .enumerate()
        .filter(|(_, f)| {
            f.joints < limits.min_joints || limits.max_joints.is_some_and(|m| f.joints > m)
        })
        .map(|(i, _)| i + 1)
        .collect();
    let max_text = limits
        .max_joints
        .map_or_else(String::new, |m| format!(" ≤ {m}"));
    // A finger below the minimum is reported before one above the maximum, whatever the order.
    let (value, fingers) = if outside.is_empty() {
        (lowest, Vec::new())
    } else if lowest < limits.min_joints {
        (lowest, outside)
    } else {
        (highest, outside)
    };
    Some(Check::new(
        Condition::JointRange { fingers },
        None,
        format!(
            "{} ≤ N_i{max_text} for every finger (fewest {lowest}, most {highest})",
            limits.min_joints
        ),
        value as i64,
        Some(limits.min_joints as i64),
        limits.max_joints.map(i64::from),
    ))
}

/// The least mobility of a proper, non-empty subchain, minus λ: `min Σ_{i∈S} surplus_i` over
/// `∅ ≠ S ⊊ fingers`. `None` for fewer than two fingers (no such subchain).
///
/// Equal to the least prefix sum of the surpluses sorted ascending (prefixes of length
/// `1..n−1`), computed in one pass: the sum of the negative surpluses, unless that takes no finger
/// (then the least surplus) or every finger (then all but the greatest).
pub fn least_proper_subchain_surplus(surpluses: impl Iterator<Item = i64>) -> Option<i64> {
    let (mut n, mut negatives, mut negative_sum) = (0usize, 0usize, 0i64);
    let (mut least, mut greatest, mut total) = (i64::MAX, i64::MIN, 0i64);
    for s in surpluses {
        n += 1;
        total += s;
        least = least.min(s);
        greatest = greatest.max(s);
        if s < 0 {
            negatives += 1;
            negative_sum += s;
        }
    }
    match n {
        0 | 1 => None,
        _ if negatives == 0 => Some(least),
        _ if negatives == n => Some(total - greatest),
        _ => Some(negative_sum),
    }
}

/// Davies' condition (Eq. 6c for every proper subset, Eq. 9 included) in O(n), no allocation.
pub fn davies_holds(space: Space, fingers: &[Finger]) -> bool {
    let total = mobility(space, fingers) - space.lambda() as i64;
    least_proper_subchain_surplus(fingers.iter().map(|f| f.surplus(space)))
        .is_none_or(|least| least >= total)
}

/// Davies' condition by its definition: every one of the `2^n − 2` proper, non-empty subsets.
/// Exponential; the reference the fast test is checked against. `None` for more than 24 fingers.
pub fn davies_holds_all_subsets(space: Space, fingers: &[Finger]) -> Option<bool> {
    let n = fingers.len();
    if n > 24 {
        return None;
    }
    let total = mobility(space, fingers);
    let lambda = space.lambda() as i64;
    let all = (1u32 << n) - 1;
    Some((1..all).all(|mask| {
        let sub: i64 = (0..n)
            .filter(|i| mask & (1 << i) != 0)
            .map(|i| fingers[i].surplus(space))
            .sum();
        lambda + sub >= total
    }))
}

/// Whether `fingers` is admissible within `limits`: the verdict of [`assess`], without allocating.
pub fn is_admissible(space: Space, fingers: &[Finger], limits: &Limits) -> bool {
    let total = mobility(space, fingers);
    let constraints: i64 = fingers.iter().map(|f| f.constraints(space)).sum();
    limits.mobility.contains(total)
        && limits.fingers.contains(fingers.len() as i64)
        && fingers.iter().all(|f| {
            f.joints >= limits.min_joints && limits.max_joints.is_none_or(|m| f.joints <= m)
        })
        && constraints >= space.closure_constraints() as i64
        && davies_holds(space, fingers)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(joints: &[u32], f: u32) -> Vec<Finger> {
        joints.iter().map(|&n| Finger::new(n, f)).collect()
    }

    #[test]
    fn a_table_2_structure_passes_every_check() {
        let a = assess(Space::Spatial, &uniform(&[3, 6, 6], 0), &Limits::default());
        assert_eq!(a.mobility, 3);
        assert!(a.admissible(), "{:#?}", a.violations().collect::<Vec<_>>());
    }

    #[test]
    fn a_lopsided_hand_fails_davies_and_names_the_subsets() {
        // (1,1,6) with point contacts with friction: F = 6 + 8 − 9 = 5, but a one-joint finger
        // and the object alone have 6 + 1 − 3 = 4 < 5.
        let a = assess(Space::Spatial, &uniform(&[1, 1, 6], 3), &Limits::default());
        assert_eq!(a.mobility, 5);
        let failed: Vec<_> = a.violations().map(|c| c.condition.clone()).collect();
        assert_eq!(
            failed,
            [
                Condition::Subchain { fingers: vec![1] },
                Condition::Subchain { fingers: vec![2] },
                Condition::Subchain {
                    fingers: vec![1, 2]
                },
            ]
        );
        assert!(!is_admissible(
            Space::Spatial,
            &uniform(&[1, 1, 6], 3),
            &Limits::default()
        ));
    }

    #[test]
    fn force_closure_and_ranges_are_reported_with_their_numbers() {
        let a = assess(Space::Spatial, &uniform(&[1, 1, 1], 5), &Limits::default());
        let closure = a
            .checks
            .iter()
            .find(|c| c.condition == Condition::ForceClosure)
            .expect("force closure is always checked");
        assert_eq!(
            (closure.value, closure.min, closure.holds),
            (3, Some(7), false)
        );
        assert_eq!(closure.equation, Some("5a"));
        let range = &a.checks[0];
        assert_eq!((range.value, range.holds), (6 + 3 - 3, true));
    }

    #[test]
    fn least_proper_subchain_covers_the_three_cases() {
        assert_eq!(
            least_proper_subchain_surplus([2, 1, 3].into_iter()),
            Some(1)
        );
        assert_eq!(
            least_proper_subchain_surplus([-2, 1, -3].into_iter()),
            Some(-5)
        );
        assert_eq!(
            least_proper_subchain_surplus([-2, -1, -3].into_iter()),
            Some(-5)
        );
        assert_eq!(least_proper_subchain_surplus([-2].into_iter()), None);
    }
}
