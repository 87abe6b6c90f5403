//! The report's worked examples (Example 1: Eq. 10–13 and Table 2; Example 2: Eq. 14–18 and
//! Table 3) as named tests through the public API, and the pinned outcome of `paper::check_all`.
//!
//! The expected tuples are written out here, not read from `paper.rs`, so that a change to the
//! fixtures there does not silently change what these tests expect.

use handsynth_synthesis::paper::{self, CellRef, DifferenceKind};
use handsynth_synthesis::{
    Condition, Finger, IntRange, Limits, Query, Space, Structure, assess, enumerate, mobility,
    uniform_joint_total,
};

const LAMBDA: i64 = 6;

/// The report's question for one `(F, n)`: spatial, uniform contacts, every `f` of Table 1.
fn cell_query(mobility: u32, fingers: u32) -> Query {
    Query {
        limits: Limits {
            mobility: IntRange::single(mobility),
            fingers: IntRange::single(fingers),
            ..Limits::default()
        },
        ..Query::report(Space::Spatial)
    }
}

fn uniform(joints: &[u32], contact_dof: u32) -> Vec<Finger> {
    joints
        .iter()
        .map(|&n| Finger::new(n, contact_dof))
        .collect()
}

/// The enumerated structures of one `(F, n)` grouped by contact freedom `f`, in output order.
fn by_contact_dof(structures: &[Structure]) -> Vec<(u32, Vec<Vec<u32>>)> {
    let mut out: Vec<(u32, Vec<Vec<u32>>)> = Vec::new();
    for s in structures {
        let dofs = s.contact_dofs();
        let f = dofs[0];
        assert!(dofs.iter().all(|&d| d == f), "uniform query gave {s:?}");
        match out.last_mut() {
            Some((last, rows)) if *last == f => rows.push(s.joints()),
            _ => out.push((f, vec![s.joints()])),
        }
    }
    out
}

/// The largest uniform contact freedom that passes the force-closure check of `assess` (Eq. 5a)
/// for `n` fingers, scanning every `f` of Table 1.
fn largest_f_passing_force_closure(n: usize) -> Option<u32> {
    (0..=Space::Spatial.max_contact_dof())
        .filter(|&f| {
            let fingers = vec![Finger::new(1, f); n];
            let a = assess(Space::Spatial, &fingers, &Limits::default());
            let closure = a
                .checks
                .iter()
                .find(|c| c.condition == Condition::ForceClosure)
                .expect("force closure is always checked");
            assert_eq!(closure.value, n as i64 * (LAMBDA - f as i64));
            assert_eq!(closure.min, Some(7));
            closure.holds
        })
        .max()
}

/// Every subset of `0..n` of size `size`, as index lists.
fn subsets_of_size(n: usize, size: usize) -> Vec<Vec<usize>> {
    (0u32..1 << n)
        .filter(|mask| mask.count_ones() as usize == size)
        .map(|mask| (0..n).filter(|i| mask & (1 << i) != 0).collect())
        .collect()
}

/// The Davies bound on the joints of `l` fingers, solved from
/// `λ + Σ_S (N_i − (λ − f)) ≥ F`: `Σ_S N_i ≥ F − λ + l(λ − f)`.
fn davies_joint_bound(mobility: i64, l: usize, contact_dof: i64) -> i64 {
    mobility - LAMBDA + l as i64 * (LAMBDA - contact_dof)
}

/// Checks, for every structure of the `(F, n)` cell at `f = 0`, that the subchain bounds
/// `expected[l − 1]` on `Σ_S N` hold for every subset `S` of size `l`, and that the subchain
/// checks `assess` reports translate to exactly those bounds and the structure's own sums.
fn check_subchain_bounds(mobility: u32, n: usize, expected: &[i64]) {
    let f = 0u32;
    assert_eq!(expected.len(), n - 1, "one bound per proper subset size");
    for (l, &bound) in (1..n).zip(expected) {
        assert_eq!(davies_joint_bound(mobility.into(), l, f.into()), bound);
    }
    let structures: Vec<Structure> = enumerate(&cell_query(mobility, n as u32))
        .expect("the report's query is valid")
        .into_iter()
        .filter(|s| s.contact_dofs().iter().all(|&d| d == f))
        .collect();
    assert!(!structures.is_empty());
    for s in &structures {
        let joints = s.joints();
        for (l, &bound) in (1..n).zip(expected) {
            for subset in subsets_of_size(n, l) {
                let sum: i64 = subset.iter().map(|&i| i64::from(joints[i])).sum();
                assert!(
                    sum >= bound,
                    "{joints:?}: Σ over {subset:?} = {sum} < {bound}"
                );
            }
        }

        let a = assess(Space::Spatial, &s.fingers, &Limits::default());
        assert!(
            a.admissible(),
            "{joints:?}: {:#?}",
            a.violations().collect::<Vec<_>>()
        );
        let mut singles = 0;
        let mut sizes_seen = Vec::new();
        for check in &a.checks {
            let Condition::Subchain { fingers } = &check.condition else {
                continue;
            };
            let l = fingers.len();
            assert!((1..n).contains(&l), "{check:?}");
            // The check compares the subchain's mobility λ + Σ_S N − l(λ − f) with F; moved to
            // the joint side, its bound is the report's.
            let shift = l as i64 * (LAMBDA - i64::from(f)) - LAMBDA;
            let sum: i64 = fingers.iter().map(|&i| i64::from(joints[i - 1])).sum();
            assert_eq!(check.value + shift, sum, "{check:?}");
            assert_eq!(
                check.min.map(|m| m + shift),
                Some(expected[l - 1]),
                "{check:?}"
            );
            assert_eq!(check.max, None);
            assert!(check.holds);
            let equation = match l {
                1 => "9",
                2 => "6a",
                3 => "6b",
                _ => "6c",
            };
            assert_eq!(check.equation, Some(equation), "{check:?}");
            if l == 1 {
                singles += 1;
            } else {
                sizes_seen.push(l);
            }
        }
        assert_eq!(singles, n, "one Eq. 9 check per finger");
        assert_eq!(
            sizes_seen,
            (2..n).collect::<Vec<_>>(),
            "one check per larger size"
        );
    }
}

/// Asserts that a tuple with the right joint total but too few joints on some `l` fingers is
/// refused, and that `assess` names a failed subchain of that size.
fn assert_bound_binds(expected_mobility: u32, joints: &[u32], failing_size: usize) {
    let fingers = uniform(joints, 0);
    assert_eq!(
        mobility(Space::Spatial, &fingers),
        i64::from(expected_mobility)
    );
    let a = assess(Space::Spatial, &fingers, &Limits::default());
    assert!(!a.admissible(), "{joints:?}");
    assert!(
        a.violations().any(|c| matches!(
            &c.condition,
            Condition::Subchain { fingers } if fingers.len() == failing_size
        )),
        "{joints:?}: {:#?}",
        a.violations().collect::<Vec<_>>()
    );
}

#[test]
fn example_1_eq10_contact_dof_limit() {
    // F = 3, n = 3: 3(6 − f) ≥ 7 gives f ≤ 3 (Eq. 10), the floor of (6n − 7)/n = 11/3.
    assert_eq!(largest_f_passing_force_closure(3), Some(3));
    assert_eq!((6 * 3 - 7) / 3, 3);
    // The enumeration agrees: no structure of the cell has f > 3.
    let all = enumerate(&cell_query(3, 3)).expect("valid query");
    let max_f = all
        .iter()
        .flat_map(Structure::contact_dofs)
        .max()
        .expect("the cell is not empty");
    assert_eq!(max_f, 3);
}

#[test]
fn example_1_eq11_joint_total() {
    assert_eq!(uniform_joint_total(Space::Spatial, 3, 3, 0), 15);
    // And for the other rows of Table 2: 15 − 3f.
    let totals: Vec<i64> = (0..=3)
        .map(|f| uniform_joint_total(Space::Spatial, 3, 3, f))
        .collect();
    assert_eq!(totals, [15, 12, 9, 6]);
    for s in enumerate(&cell_query(3, 3)).expect("valid query") {
        let f = s.contact_dofs()[0];
        let sum: u32 = s.joints().iter().sum();
        assert_eq!(
            i64::from(sum),
            uniform_joint_total(Space::Spatial, 3, 3, f),
            "{s:?}"
        );
    }
}

#[test]
fn example_1_eq12_eq13_subchain_bounds() {
    // Eq. 12: N_i ≥ 3; Eq. 13: N_i + N_j ≥ 9 (F = 3, n = 3, f = 0).
    check_subchain_bounds(3, 3, &[3, 9]);
    // Both bounds bind: (2,6,7) has Σ = 15 but N_1 = 2 < 3; (3,5,7) has N_1 + N_2 = 8 < 9.
    assert_bound_binds(3, &[2, 6, 7], 1);
    assert_bound_binds(3, &[3, 5, 7], 2);
}

#[test]
fn example_1_table_2() {
    let all = enumerate(&cell_query(3, 3)).expect("valid query");
    let expected: Vec<(u32, Vec<Vec<u32>>)> = vec![
        (0, vec![vec![3, 6, 6], vec![4, 5, 6], vec![5, 5, 5]]),
        (1, vec![vec![2, 5, 5], vec![3, 4, 5], vec![4, 4, 4]]),
        (2, vec![vec![1, 4, 4], vec![2, 3, 4], vec![3, 3, 3]]),
        (3, vec![vec![1, 2, 3], vec![2, 2, 2]]),
    ];
    assert_eq!(by_contact_dof(&all), expected);
    assert!(all.iter().all(|s| s.mobility == 3));
    // The fixture of `paper` says the same.
    let fixture: Vec<(u32, Vec<Vec<u32>>)> = paper::TABLE_2
        .cells
        .iter()
        .map(|c| {
            assert_eq!((c.mobility, c.fingers), (3, 3));
            (
                c.contact_dof,
                c.structures.iter().map(|s| s.to_vec()).collect(),
            )
        })
        .collect();
    assert_eq!(fixture, expected);
}

#[test]
fn example_2_eq14_contact_dof_limit() {
    // F = 6, n = 4: 4(6 − f) ≥ 7 gives f ≤ 4 (Eq. 14), the floor of 17/4.
    assert_eq!(largest_f_passing_force_closure(4), Some(4));
    assert_eq!((6 * 4 - 7) / 4, 4);
    let all = enumerate(&cell_query(6, 4)).expect("valid query");
    let max_f = all
        .iter()
        .flat_map(Structure::contact_dofs)
        .max()
        .expect("the cell is not empty");
    assert_eq!(max_f, 4);
}

#[test]
fn example_2_eq15_joint_total() {
    assert_eq!(uniform_joint_total(Space::Spatial, 6, 4, 0), 24);
    let totals: Vec<i64> = (0..=4)
        .map(|f| uniform_joint_total(Space::Spatial, 6, 4, f))
        .collect();
    assert_eq!(totals, [24, 20, 16, 12, 8]);
}

#[test]
fn example_2_eq16_eq18_subchain_bounds() {
    // Eq. 16: N_1 ≥ 6; Eq. 17: N_1 + N_2 ≥ 12; Eq. 18: N_1 + N_2 + N_3 ≥ 18 (F = 6, f = 0).
    check_subchain_bounds(6, 4, &[6, 12, 18]);
    // (5,6,6,7) has Σ = 24 but breaks all three: 5 < 6, 5 + 6 < 12, 5 + 6 + 6 < 18.
    for size in 1..=3 {
        assert_bound_binds(6, &[5, 6, 6, 7], size);
    }
}

#[test]
fn example_2_table_3() {
    let all = enumerate(&cell_query(6, 4)).expect("valid query");
    let expected: Vec<(u32, Vec<Vec<u32>>)> = vec![
        (0, vec![vec![6, 6, 6, 6]]),
        (1, vec![vec![5, 5, 5, 5]]),
        (2, vec![vec![4, 4, 4, 4]]),
        (3, vec![vec![3, 3, 3, 3]]),
        (4, vec![vec![2, 2, 2, 2]]),
    ];
    assert_eq!(by_contact_dof(&all), expected);
    // Eq. 15–18 solved: only (6,6,6,6) at f = 0.
    assert_eq!(all[0].joints(), [6, 6, 6, 6]);
    let fixture: Vec<(u32, Vec<Vec<u32>>)> = paper::TABLE_3
        .cells
        .iter()
        .map(|c| {
            (
                c.contact_dof,
                c.structures.iter().map(|s| s.to_vec()).collect(),
            )
        })
        .collect();
    assert_eq!(fixture, expected);
}

/// `(table, F, n, f, joints, kind, admissible_as)` of one difference.
type Pinned = (
    u32,
    u32,
    u32,
    u32,
    Vec<u32>,
    DifferenceKind,
    Option<CellRef>,
);

#[test]
fn paper_check_finds_exactly_the_known_differences() {
    let check = paper::check_all();
    assert_eq!(
        check.tables.iter().map(|t| t.table).collect::<Vec<_>>(),
        [2, 3, 4]
    );

    let got: Vec<Pinned> = check
        .differences()
        .map(|d| {
            assert!(!d.reason.is_empty(), "{d:?}");
            (
                d.table,
                d.mobility,
                d.fingers,
                d.contact_dof,
                d.joints.clone(),
                d.kind,
                d.admissible_as,
            )
        })
        .collect();
    let missing = DifferenceKind::MissingFromPaper;
    let expected: Vec<Pinned> = vec![
        (4, 5, 3, 3, vec![2, 3, 3], missing, None),
        (4, 5, 4, 4, vec![1, 2, 2, 2], missing, None),
        (4, 5, 5, 4, vec![1, 2, 2, 2, 2], missing, None),
        (
            4,
            5,
            5,
            4,
            vec![1, 2, 2, 2],
            DifferenceKind::NotAdmissible,
            Some(CellRef {
                mobility: 5,
                fingers: 4,
                contact_dof: 4,
            }),
        ),
        (4, 6, 3, 3, vec![3, 3, 3], missing, None),
        (4, 6, 4, 4, vec![2, 2, 2, 2], missing, None),
    ];
    assert_eq!(got, expected);

    // Tables 2 and 3 agree with the computation cell by cell.
    for t in &check.tables[..2] {
        assert!(
            t.differences.is_empty(),
            "table {}: {:?}",
            t.table,
            t.differences
        );
        assert!(t.cells.iter().all(|c| c.agrees()), "table {}", t.table);
    }

    // The printed tables among themselves: Table 3 lists (2,2,2,2) for F = 6, n = 4, f = 4;
    // Table 4 prints no such row.
    let inconsistencies: Vec<_> = check
        .inconsistencies
        .iter()
        .map(|i| (i.listed_in, i.absent_from, i.cell, i.joints.clone()))
        .collect();
    assert_eq!(
        inconsistencies,
        [(
            3,
            4,
            CellRef {
                mobility: 6,
                fingers: 4,
                contact_dof: 4
            },
            vec![2, 2, 2, 2]
        )]
    );
}
