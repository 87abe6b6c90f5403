//! Independent oracles for the enumeration.
//!
//! A brute-force enumerator written here from the definitions alone — Grübler's formula (Eq. 2),
//! force closure by counting (Eq. 5a) and Davies' condition over *every* proper, non-empty subset
//! of fingers (Eq. 6c, Eq. 9) — with none of the library's pruning, sorting tricks or closed form.
//! `enumerate`, `closed_form`, `count` and `uniform_cell_count` are compared with it over small
//! design spaces: spatial and planar, uniform and mixed contacts, `1 ≤ n ≤ 5`, `0 ≤ F ≤ 7`,
//! `0 ≤ N_min ≤ 2`, with and without a maximum joint count.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

use handsynth_synthesis::{
    CellCount, Error, IntRange, Limits, Query, Space, Structure, closed_form, count, enumerate,
    uniform_cell_count,
};

/// The largest mobility the oracle covers.
const F_MAX: u32 = 7;
/// The most fingers the oracle covers.
const N_MAX: u32 = 5;

/// A hand as a sorted multiset of fingers `(f, N)`.
type Hand = Vec<(u32, u32)>;

fn lambda(space: Space) -> u32 {
    match space {
        Space::Spatial => 6,
        Space::Planar => 3,
    }
}

/// The most joints the brute force gives one finger: `λ + F_MAX`, beyond anything admissible
/// (the tests check that no admissible hand comes near it, so the cap decides nothing).
fn joint_cap(space: Space) -> u32 {
    lambda(space) + F_MAX
}

/// Davies' condition by its definition: every proper, non-empty subset `S` of the fingers keeps
/// `λ + Σ_S (N_i − (λ − f_i)) ≥ F`.
fn davies_by_definition(lam: i64, dofs: &[u32], joints: &[u32], total: i64) -> bool {
    let n = dofs.len();
    let all: u32 = (1 << n) - 1;
    (1..all).all(|mask| {
        let mut sub = lam;
        for i in 0..n {
            if mask & (1 << i) != 0 {
                sub += i64::from(joints[i]) - (lam - i64::from(dofs[i]));
            }
        }
        sub >= total
    })
}

/// Calls `visit` with every composition of `total` into `parts.len()` ordered parts, each in
/// `0..=cap`.
fn compositions(total: u32, cap: u32, parts: &mut [u32], visit: &mut impl FnMut(&[u32])) {
    fn go(at: usize, left: u32, cap: u32, parts: &mut [u32], visit: &mut impl FnMut(&[u32])) {
        if at + 1 == parts.len() {
            if left <= cap {
                parts[at] = left;
                visit(parts);
            }
            return;
        }
        for v in 0..=left.min(cap) {
            parts[at] = v;
            go(at + 1, left - v, cap, parts, visit);
        }
    }
    if parts.is_empty() {
        if total == 0 {
            visit(parts);
        }
        return;
    }
    go(0, total, cap, parts, visit);
}

/// Every non-decreasing tuple of `n` contact freedoms from `min..=max`.
///
/// Non-decreasing is enough: the joints are then distributed over *all* orderings, so every
/// multiset of fingers `(f, N)` is met (with its fingers sorted by `f`), most of them many times.
fn dof_tuples(n: usize, min: u32, max: u32) -> Vec<Vec<u32>> {
    let mut out = vec![Vec::new()];
    for _ in 0..n {
        out = out
            .into_iter()
            .flat_map(|t: Vec<u32>| {
                let from = t.last().copied().unwrap_or(min);
                (from..=max).map(move |f| {
                    let mut t = t.clone();
                    t.push(f);
                    t
                })
            })
            .collect();
    }
    out
}

/// The smallest contact freedom the mixed brute force gives `n` fingers: all of Table 1 where
/// that is cheap, fewer where the number of hands explodes (mixed queries stay inside this).
fn mixed_dof_min(space: Space, n: u32) -> u32 {
    match (space, n) {
        (Space::Spatial, 0..=3) | (Space::Planar, 0..=4) => 0,
        (Space::Spatial, 4) | (Space::Planar, _) => 1,
        (Space::Spatial, _) => 3,
    }
}

/// Admissible hands by `(n, F)`.
type Cells = BTreeMap<(u32, u32), BTreeSet<Hand>>;

/// Adds to `cells` every admissible hand whose contact freedoms are one of `dof_tuples`, with
/// `1 ≤ n ≤ N_MAX`, `0 ≤ F ≤ F_MAX` and `0 ≤ N_i ≤ joint_cap`.
fn brute_force(space: Space, dof_tuples: &[Vec<u32>], cells: &mut Cells) {
    let lam = lambda(space);
    let cap = joint_cap(space);
    for dofs in dof_tuples {
        let n = dofs.len() as u32;
        let mut joints = vec![0u32; dofs.len()];
        let constraints: u32 = dofs.iter().map(|&f| lam - f).sum();
        // Force closure does not depend on the joints: a tuple failing it yields nothing.
        if constraints < lam + 1 {
            continue;
        }
        for mobility in 0..=F_MAX {
            // Eq. 2 fixes the joint total: Σ N = F − λ + Σ (λ − f).
            let Some(total) = (mobility + constraints).checked_sub(lam) else {
                continue;
            };
            let cell = cells.entry((n, mobility)).or_default();
            compositions(total, cap, &mut joints, &mut |joints| {
                let grubler = i64::from(lam)
                    + dofs
                        .iter()
                        .zip(joints)
                        .map(|(&f, &j)| i64::from(j) - i64::from(lam - f))
                        .sum::<i64>();
                assert_eq!(grubler, i64::from(mobility));
                if davies_by_definition(lam.into(), dofs, joints, grubler) {
                    let mut hand: Hand = dofs.iter().copied().zip(joints.iter().copied()).collect();
                    hand.sort_unstable();
                    cell.insert(hand);
                }
            });
        }
    }
}

/// The brute-force admissible sets of one space, at least 0 joints a finger and no maximum,
/// deduplicated: uniform contacts with every `f` of Table 1, and mixed contacts with
/// `f ≥ mixed_dof_min(n)`.
struct Universe {
    space: Space,
    uniform: Cells,
    mixed: Cells,
}

impl Universe {
    fn build(space: Space) -> Universe {
        let top = lambda(space) - 1;
        let mut uniform = Cells::new();
        let mut mixed = Cells::new();
        for n in 1..=N_MAX {
            let constant: Vec<Vec<u32>> = (0..=top).map(|f| vec![f; n as usize]).collect();
            brute_force(space, &constant, &mut uniform);
            let from = mixed_dof_min(space, n);
            brute_force(space, &dof_tuples(n as usize, from, top), &mut mixed);
        }
        Universe {
            space,
            uniform,
            mixed,
        }
    }

    fn get(space: Space) -> &'static Universe {
        static SPATIAL: OnceLock<Universe> = OnceLock::new();
        static PLANAR: OnceLock<Universe> = OnceLock::new();
        match space {
            Space::Spatial => SPATIAL.get_or_init(|| Universe::build(Space::Spatial)),
            Space::Planar => PLANAR.get_or_init(|| Universe::build(Space::Planar)),
        }
    }

    /// The admissible structures of `query` (finger counts up to `N_MAX`, mobilities up to
    /// `F_MAX`), as `(F, hand)`, in the library's order.
    fn answer(&self, query: &Query) -> Vec<(u32, Hand)> {
        assert_eq!(query.space, self.space);
        let limits = &query.limits;
        assert!(limits.fingers.max() <= N_MAX && limits.mobility.max() <= F_MAX);
        let mut out = Vec::new();
        for mobility in limits.mobility.iter() {
            for n in limits.fingers.iter() {
                if query.mixed {
                    assert!(
                        query.contact_dofs.min() >= mixed_dof_min(self.space, n),
                        "the mixed brute force does not cover {query:?}"
                    );
                }
                let cells = if query.mixed {
                    &self.mixed
                } else {
                    &self.uniform
                };
                let Some(cell) = cells.get(&(n, mobility)) else {
                    continue;
                };
                for hand in cell {
                    let dofs_ok = hand
                        .iter()
                        .all(|&(f, _)| query.contact_dofs.contains(f.into()));
                    let joints_ok = hand.iter().all(|&(_, j)| {
                        j >= limits.min_joints && limits.max_joints.is_none_or(|m| j <= m)
                    });
                    if dofs_ok && joints_ok {
                        out.push((mobility, hand.clone()));
                    }
                }
            }
        }
        out.sort_by_key(|(mobility, hand)| {
            let dofs: Vec<u32> = hand.iter().map(|p| p.0).collect();
            let joints: Vec<u32> = hand.iter().map(|p| p.1).collect();
            (*mobility, hand.len(), dofs, joints)
        });
        out
    }
}

/// A library structure as the oracle writes it, checking that its fingers are in canonical order.
fn as_hand(s: &Structure) -> (u32, Hand) {
    let hand: Hand = s
        .fingers
        .iter()
        .map(|f| (f.contact_dof, f.joints))
        .collect();
    assert!(hand.is_sorted(), "fingers not in canonical order: {s:?}");
    (s.mobility, hand)
}

fn range(what: &'static str, min: u32, max: u32) -> IntRange {
    IntRange::new(what, min, max).expect("ordered test range")
}

/// `(min_joints, max_joints)` pairs the comparisons run over.
const JOINT_LIMITS: [(u32, Option<u32>); 9] = [
    (0, None),
    (1, None),
    (2, None),
    (0, Some(1)),
    (0, Some(3)),
    (1, Some(2)),
    (1, Some(4)),
    (2, Some(2)),
    (2, Some(5)),
];

/// The queries the comparisons run over for `space` and contact mode, inside what the brute
/// force covers.
fn queries(space: Space, mixed: bool) -> Vec<Query> {
    let top = lambda(space) - 1;
    let mut finger_ranges: Vec<IntRange> = (1..=N_MAX).map(IntRange::single).collect();
    finger_ranges.extend([range("finger", 1, N_MAX), range("finger", 2, 4)]);
    let mobility_ranges = [
        range("mobility", 0, F_MAX),
        range("mobility", 3, 6),
        IntRange::single(0),
        IntRange::single(lambda(space) - 1),
        IntRange::single(F_MAX),
    ];
    let dof_ranges: Vec<IntRange> = match (space, mixed) {
        (Space::Spatial, false) => vec![
            range("contact", 0, top),
            IntRange::single(0),
            IntRange::single(top),
            range("contact", 2, 4),
        ],
        (Space::Spatial, true) => vec![
            range("contact", 0, top),
            range("contact", 0, 2),
            range("contact", 1, top),
            range("contact", 3, top),
            range("contact", 4, top),
            IntRange::single(3),
        ],
        (Space::Planar, _) => vec![
            range("contact", 0, top),
            range("contact", 0, 1),
            range("contact", 1, top),
            IntRange::single(if mixed { 1 } else { 0 }),
        ],
    };
    let mut out = Vec::new();
    for &fingers in &finger_ranges {
        for &mobility in &mobility_ranges {
            for &contact_dofs in &dof_ranges {
                if mixed && contact_dofs.min() < mixed_dof_min(space, fingers.max()) {
                    continue;
                }
                for (min_joints, max_joints) in JOINT_LIMITS {
                    out.push(Query {
                        space,
                        limits: Limits {
                            mobility,
                            fingers,
                            min_joints,
                            max_joints,
                        },
                        contact_dofs,
                        mixed,
                    });
                }
            }
        }
    }
    out
}

/// Every hand of `cells`.
fn hands(cells: &Cells) -> impl Iterator<Item = &Hand> {
    cells.values().flatten()
}

#[test]
fn the_brute_force_is_sound_on_its_own() {
    for space in [Space::Spatial, Space::Planar] {
        let universe = Universe::get(space);
        // The joint cap decides nothing: no admissible hand comes near it.
        let most = hands(&universe.uniform)
            .chain(hands(&universe.mixed))
            .flatten()
            .map(|&(_, j)| j)
            .max()
            .expect("some hand is admissible");
        assert!(most < joint_cap(space), "{space:?}: {most} joints");
        // One finger never closes: λ − f < λ + 1.
        for cells in [&universe.uniform, &universe.mixed] {
            assert!(cells.range((1, 0)..(2, 0)).all(|(_, c)| c.is_empty()));
        }
        // The two runs agree where both apply: the uniform hands of the mixed run are the
        // uniform run's hands with f ≥ mixed_dof_min(n).
        for n in 1..=N_MAX {
            for mobility in 0..=F_MAX {
                let uniform: BTreeSet<&Hand> = universe
                    .uniform
                    .get(&(n, mobility))
                    .into_iter()
                    .flatten()
                    .filter(|h| h[0].0 >= mixed_dof_min(space, n))
                    .collect();
                let from_mixed: BTreeSet<&Hand> = universe
                    .mixed
                    .get(&(n, mobility))
                    .into_iter()
                    .flatten()
                    .filter(|h| h.iter().all(|&(f, _)| f == h[0].0))
                    .collect();
                assert_eq!(uniform, from_mixed, "{space:?} n={n} F={mobility}");
            }
        }
    }
    // Spot checks against the report: Table 2's f = 0 row (F = 3, n = 3) and Table 3 (F = 6,
    // n = 4), with at least one joint a finger.
    let spatial = Universe::get(Space::Spatial);
    let table_2_f0: Vec<Vec<u32>> = spatial.uniform[&(3, 3)]
        .iter()
        .filter(|h| h.iter().all(|&(f, j)| f == 0 && j >= 1))
        .map(|h| h.iter().map(|p| p.1).collect())
        .collect();
    assert_eq!(table_2_f0, [vec![3, 6, 6], vec![4, 5, 6], vec![5, 5, 5]]);
    let table_3: Vec<Hand> = spatial.uniform[&(4, 6)]
        .iter()
        .filter(|h| h.iter().all(|&(_, j)| j >= 1))
        .cloned()
        .collect();
    let expected: Vec<Hand> = (0..=4).map(|f| vec![(f, 6 - f); 4]).collect();
    assert_eq!(table_3, expected);
}

/// Compares `enumerate` and `closed_form` with the brute force on every query of the mode.
fn compare_with_brute_force(space: Space, mixed: bool) {
    let universe = Universe::get(space);
    let mut compared = 0usize;
    for query in queries(space, mixed) {
        let expected = universe.answer(&query);
        let got: Vec<(u32, Hand)> = enumerate(&query)
            .expect("valid query")
            .iter()
            .map(as_hand)
            .collect();
        assert_eq!(got, expected, "enumerate, {query:?}");
        let closed: Vec<(u32, Hand)> = closed_form(&query)
            .expect("valid query")
            .iter()
            .map(as_hand)
            .collect();
        assert_eq!(closed, expected, "closed_form, {query:?}");
        compared += expected.len();
    }
    assert!(
        compared > 1000,
        "{space:?}: only {compared} structures compared"
    );
}

#[test]
fn spatial_uniform_enumeration_agrees_with_brute_force() {
    compare_with_brute_force(Space::Spatial, false);
}

#[test]
fn spatial_mixed_enumeration_agrees_with_brute_force() {
    compare_with_brute_force(Space::Spatial, true);
}

#[test]
fn planar_uniform_enumeration_agrees_with_brute_force() {
    compare_with_brute_force(Space::Planar, false);
}

#[test]
fn planar_mixed_enumeration_agrees_with_brute_force() {
    compare_with_brute_force(Space::Planar, true);
}

#[test]
fn an_empty_joint_range_is_refused() {
    let mut query = Query::report(Space::Spatial);
    query.limits.min_joints = 3;
    query.limits.max_joints = Some(2);
    assert!(matches!(enumerate(&query), Err(Error::EmptyRange { .. })));
    assert!(matches!(closed_form(&query), Err(Error::EmptyRange { .. })));
    assert!(matches!(count(&query), Err(Error::EmptyRange { .. })));
}

/// `(F, n, contact freedoms)` of a cell.
type CellKey = (u32, u32, Vec<u32>);

fn counts_by_cell(counts: &[CellCount]) -> BTreeMap<CellKey, u64> {
    let mut out = BTreeMap::new();
    for c in counts {
        assert!(c.contact_dofs.is_sorted(), "{c:?}");
        assert_eq!(c.contact_dofs.len(), c.fingers as usize, "{c:?}");
        let previous = out.insert((c.mobility, c.fingers, c.contact_dofs.clone()), c.count);
        assert!(previous.is_none(), "cell listed twice: {c:?}");
    }
    out
}

/// Compares `count` with `enumerate` grouped by cell on every query of the mode, and uniform
/// cells with no joint maximum with `uniform_cell_count`.
fn compare_counts(space: Space, mixed: bool) {
    let lam = lambda(space);
    for query in queries(space, mixed) {
        let counted = counts_by_cell(&count(&query).expect("valid query"));
        let mut grouped: BTreeMap<CellKey, u64> = BTreeMap::new();
        for s in enumerate(&query).expect("valid query") {
            let key = (s.mobility, s.fingers.len() as u32, s.contact_dofs());
            *grouped.entry(key).or_default() += 1;
        }
        let nonzero: BTreeMap<CellKey, u64> = counted
            .iter()
            .filter(|&(_, &c)| c > 0)
            .map(|(k, &c)| (k.clone(), c))
            .collect();
        assert_eq!(nonzero, grouped, "{query:?}");
        if mixed {
            assert_eq!(
                nonzero.len(),
                counted.len(),
                "mixed lists non-empty cells only"
            );
            continue;
        }
        // Uniform: every (F, n, f) cell that passes force closure, zeros included.
        let mut cells = BTreeSet::new();
        for mobility in query.limits.mobility.iter() {
            for n in query.limits.fingers.iter() {
                for f in query.contact_dofs.iter() {
                    if n * (lam - f) > lam {
                        cells.insert((mobility, n, vec![f; n as usize]));
                    }
                }
            }
        }
        assert_eq!(
            counted.keys().cloned().collect::<BTreeSet<_>>(),
            cells,
            "{query:?}"
        );
        if query.limits.max_joints.is_none() {
            for ((mobility, n, dofs), &c) in &counted {
                let closed =
                    uniform_cell_count(space, *mobility, *n, dofs[0], query.limits.min_joints);
                assert_eq!(c, closed, "cell ({mobility}, {n}, {dofs:?}) of {query:?}");
            }
        }
    }
}

#[test]
fn uniform_count_agrees_with_enumerate_and_uniform_cell_count() {
    compare_counts(Space::Spatial, false);
    compare_counts(Space::Planar, false);
}

#[test]
fn mixed_count_agrees_with_enumerate() {
    compare_counts(Space::Spatial, true);
    compare_counts(Space::Planar, true);
}

#[test]
fn uniform_cell_count_agrees_with_brute_force_cell_by_cell() {
    for space in [Space::Spatial, Space::Planar] {
        let universe = Universe::get(space);
        for n in 1..=N_MAX {
            for mobility in 0..=F_MAX {
                for f in 0..lambda(space) {
                    for min_joints in 0..=3 {
                        let brute = universe.uniform.get(&(n, mobility)).map_or(0, |cell| {
                            cell.iter()
                                .filter(|h| h.iter().all(|&(g, j)| g == f && j >= min_joints))
                                .count() as u64
                        });
                        assert_eq!(
                            uniform_cell_count(space, mobility, n, f, min_joints),
                            brute,
                            "{space:?} F={mobility} n={n} f={f} N_min={min_joints}"
                        );
                    }
                }
            }
        }
    }
}
