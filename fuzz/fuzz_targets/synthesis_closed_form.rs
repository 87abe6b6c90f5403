//! The admissible set in closed form (`closed_form`, `uniform_cell_count`) against the search
//! (`enumerate`, `count`): the same structures in the same order, the same counts per cell,
//! and the same refusals of a malformed query.
//!
//! Queries are kept small enough to answer in milliseconds (finger counts up to 7, mobility up
//! to 12, mixed contacts with fewer); a query with values beyond the library's bounds is only
//! validated, and both must refuse it alike.

#![no_main]

use std::collections::BTreeMap;

use arbitrary::Arbitrary;
use handsynth_synthesis::{
    Error, IntRange, Limits, Query, Space, closed_form, count, enumerate, uniform_cell_count,
};
use libfuzzer_sys::fuzz_target;

#[derive(Debug, Arbitrary)]
struct Input {
    planar: bool,
    mixed: bool,
    mobility: (u8, u8),
    fingers: (u8, u8),
    min_joints: u8,
    max_joints: Option<u8>,
    contact_dofs: (u8, u8),
    /// Values beyond the small ones: only validated.
    huge: Option<(u32, u32, u32)>,
}

fn range(what: &'static str, (a, b): (u32, u32)) -> Option<IntRange> {
    IntRange::new(what, a.min(b), a.max(b)).ok()
}

fuzz_target!(|input: Input| {
    let space = if input.planar {
        Space::Planar
    } else {
        Space::Spatial
    };
    let small = |v: u8, most: u8| u32::from(v % (most + 1));
    let (most_fingers, most_mobility) = if input.mixed { (5, 9) } else { (7, 12) };
    let mut mobility = (
        small(input.mobility.0, most_mobility),
        small(input.mobility.1, most_mobility),
    );
    let mut fingers = (
        small(input.fingers.0, most_fingers),
        small(input.fingers.1, most_fingers),
    );
    let mut min_joints = small(input.min_joints, 8);
    let mut max_joints = input.max_joints.map(|m| small(m, 9));
    let contact = (
        small(input.contact_dofs.0, 6),
        small(input.contact_dofs.1, 6),
    );
    let huge = input.huge.is_some();
    if let Some((f, m, j)) = input.huge {
        fingers.1 = f;
        mobility.1 = m;
        match j % 3 {
            0 => min_joints = j,
            1 => max_joints = Some(j),
            _ => {}
        }
    }
    let (Some(mobility), Some(fingers), Some(contact_dofs)) = (
        range("mobility", mobility),
        range("finger", fingers),
        range("contact DOF", contact),
    ) else {
        return;
    };
    let query = Query {
        space,
        limits: Limits {
            mobility,
            fingers,
            min_joints,
            max_joints,
        },
        contact_dofs,
        mixed: input.mixed,
    };
    if huge {
        // Only the refusals: a valid huge query is work, not a test.
        if let Err(e) = query.validate() {
            assert_eq!(closed_form(&query), Err(e.clone()), "{query:?}");
            assert_eq!(enumerate(&query), Err(e.clone()), "{query:?}");
            assert_eq!(count(&query), Err(e), "{query:?}");
        }
        return;
    }
    let searched = enumerate(&query);
    let formula = closed_form(&query);
    match (&searched, &formula) {
        (Ok(s), Ok(f)) => assert_eq!(s, f, "{query:?}"),
        (Err(Error::SearchTooLarge { .. } | Error::TooManyStructures { .. }), _) => return,
        (s, f) => assert_eq!(s, f, "{query:?}"),
    }
    let Ok(structures) = formula else { return };
    // Counts per cell: `count` against the closed form's structures grouped by cell.
    let counted = count(&query).expect("count refuses what enumerate refuses");
    let mut grouped: BTreeMap<(u32, u32, Vec<u32>), u64> = BTreeMap::new();
    for s in &structures {
        *grouped
            .entry((s.mobility, s.fingers.len() as u32, s.contact_dofs()))
            .or_default() += 1;
    }
    let nonzero: BTreeMap<(u32, u32, Vec<u32>), u64> = counted
        .iter()
        .filter(|c| c.count > 0)
        .map(|c| ((c.mobility, c.fingers, c.contact_dofs.clone()), c.count))
        .collect();
    assert_eq!(nonzero, grouped, "{query:?}");
    if !query.mixed && query.limits.max_joints.is_none() {
        for c in &counted {
            assert_eq!(
                c.count,
                uniform_cell_count(space, c.mobility, c.fingers, c.contact_dofs[0], min_joints),
                "cell {c:?} of {query:?}"
            );
        }
    }
});
