//! Enumeration of admissible structures: a depth-first search that prunes with necessary
//! conditions and decides every leaf with [`is_admissible`], the same verdict `assess` gives.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::Error;
use crate::admissibility::{Limits, is_admissible};
use crate::contact::Space;
use crate::mobility::Finger;
use crate::range::IntRange;

/// The most fingers a query may ask for.
pub const MAX_FINGERS: u32 = 1000;
/// The largest mobility a query may ask for.
pub const MAX_MOBILITY: u32 = 10_000;
/// The largest joint bound a query may give.
pub const MAX_JOINTS: u32 = 10_000;
/// Search nodes one query may visit before it is refused as too large (about a second's work).
pub const NODE_BUDGET: u64 = 200_000_000;

/// What to synthesise: the design space and the contacts allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Query {
    /// Spatial (λ = 6) or planar (λ = 3).
    pub space: Space,
    /// Mobility, finger and joint bounds.
    pub limits: Limits,
    /// The contact freedoms `f` allowed.
    pub contact_dofs: IntRange,
    /// Whether fingers of one hand may have different contact freedoms. Off in the report.
    pub mixed: bool,
}

impl Query {
    /// The report's question in `space`: its ranges, every contact freedom of Table 1, uniform
    /// contacts. In space this is Table 4.
    pub fn report(space: Space) -> Query {
        Query {
            space,
            limits: Limits::default(),
            contact_dofs: IntRange::ordered(0, space.max_contact_dof()),
            mixed: false,
        }
    }

    /// Checks that the query makes sense and is of a size the library handles.
    pub fn validate(&self) -> Result<(), Error> {
        let limits = &self.limits;
        if limits.fingers.min() == 0 {
            return Err(Error::NoFingers {
                what: "finger count 0",
            });
        }
        self.space.check_contact_dof(self.contact_dofs.max())?;
        too_large("finger count", limits.fingers.max(), MAX_FINGERS)?;
        too_large("mobility", limits.mobility.max(), MAX_MOBILITY)?;
        too_large("minimum joint count", limits.min_joints, MAX_JOINTS)?;
        if let Some(max) = limits.max_joints {
            too_large("maximum joint count", max, MAX_JOINTS)?;
            IntRange::new("joint", limits.min_joints, max)?;
        }
        Ok(())
    }
}

fn too_large(what: &'static str, value: u32, max: u32) -> Result<(), Error> {
    if value > max {
        return Err(Error::TooLarge {
            what,
            value: value.into(),
            max: max.into(),
        });
    }
    Ok(())
}

/// An admissible hand: its mobility and its fingers in canonical order (by contact freedom,
/// then joints, ascending — the report's `N_1 ≤ … ≤ N_n` for uniform contacts).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct Structure {
    /// Total mobility `F`.
    pub mobility: u32,
    /// The fingers, in canonical order.
    pub fingers: Vec<Finger>,
}

impl Structure {
    /// Joint counts `N_i`, in finger order.
    pub fn joints(&self) -> Vec<u32> {
        self.fingers.iter().map(|f| f.joints).collect()
    }

    /// Contact freedoms `f_i`, in finger order.
    pub fn contact_dofs(&self) -> Vec<u32> {
        self.fingers.iter().map(|f| f.contact_dof).collect()
    }

    /// The order of [`enumerate`]'s output: mobility, finger count, contacts, joints.
    pub fn sort_key(&self) -> (u32, usize, Vec<u32>, Vec<u32>) {
        (
            self.mobility,
            self.fingers.len(),
            self.contact_dofs(),
            self.joints(),
        )
    }
}

/// How much a search did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct SearchStats {
    /// Search nodes visited.
    pub nodes: u64,
    /// Complete candidates decided by the admissibility check.
    pub leaves: u64,
    /// Structures found admissible.
    pub structures: u64,
}

/// Calls `visit(F, fingers)` for every admissible structure of `query`, fingers in canonical
/// order, without allocating per structure. Uniform queries are visited by `F`, `n`, `f`,
/// then joints lexicographically; mixed ones by `F`, `n`, then the search's own order.
pub fn for_each_structure(
    query: &Query,
    mut visit: impl FnMut(u32, &[Finger]),
) -> Result<SearchStats, Error> {
    query.validate()?;
    let mut search = Search {
        space: query.space,
        limits: query.limits,
        dofs: query.contact_dofs,
        fingers: 0,
        mobility: 0,
        target: 0,
        buffer: Vec::with_capacity(query.limits.fingers.max() as usize),
        stats: SearchStats::default(),
    };
    for mobility in query.limits.mobility.iter() {
        for fingers in query.limits.fingers.iter() {
            search.mobility = mobility;
            search.fingers = fingers as usize;
            search.target = mobility as i64 - query.space.lambda() as i64;
            if query.mixed {
                search.descend(0, 0, &mut visit)?;
            } else {
                for f in query.contact_dofs.iter() {
                    search.dofs = IntRange::single(f);
                    search.descend(0, 0, &mut visit)?;
                }
            }
        }
    }
    Ok(search.stats)
}

struct Search {
    space: Space,
    limits: Limits,
    dofs: IntRange,
    fingers: usize,
    mobility: u32,
    /// `F − λ`, what the surpluses `N_i − (λ − f_i)` must add up to (Eq. 2).
    target: i64,
    buffer: Vec<Finger>,
    stats: SearchStats,
}

impl Search {
    /// Extends the fingers in `buffer` (canonical order) whose surpluses add up to `surplus` and
    /// whose contacts put `constraints` on the object.
    fn descend(
        &mut self,
        surplus: i64,
        constraints: i64,
        visit: &mut impl FnMut(u32, &[Finger]),
    ) -> Result<(), Error> {
        self.stats.nodes += 1;
        if self.stats.nodes > NODE_BUDGET {
            return Err(Error::SearchTooLarge {
                budget: NODE_BUDGET,
            });
        }
        if self.buffer.len() == self.fingers {
            self.stats.leaves += 1;
            if is_admissible(self.space, &self.buffer, &self.limits) {
                self.stats.structures += 1;
                visit(self.mobility, &self.buffer);
            }
            return Ok(());
        }
        let lambda = self.space.lambda() as i64;
        let later = (self.fingers - self.buffer.len() - 1) as i64;
        let previous = self.buffer.last().copied();
        let first_dof = previous.map_or(self.dofs.min(), |p| p.contact_dof);
        for dof in first_dof..=self.dofs.max() {
            let c = lambda - dof as i64;
            // Later fingers have f ≥ this f, so at most c constraints each: if even that cannot
            // reach λ + 1 (Eq. 5a), no larger f can either.
            if constraints + c * (later + 1) < self.space.closure_constraints() as i64 {
                break;
            }
            let mut lo = self.limits.min_joints as i64;
            let mut hi = self.limits.max_joints.map_or(i64::MAX, i64::from);
            if let Some(p) = previous.filter(|p| p.contact_dof == dof) {
                lo = lo.max(p.joints as i64);
            }
            // Remaining fingers only lower the sum (next line), so this finger must bring the
            // partial sum to at least the target.
            lo = lo.max(self.target - surplus + c);
            if self.fingers >= 2 {
                // Davies, subchain of all fingers but this one: surplus ≤ 0 (N ≤ λ − f);
                // Davies, this finger alone (Eq. 9): surplus ≥ F − λ.
                hi = hi.min(c);
                lo = lo.max(self.target + c);
            }
            // Later fingers each add at least `least` (their f is no smaller, so their
            // λ − f no larger), so the sum must still be able to fall to the target.
            let mut least = self.limits.min_joints as i64 - c;
            if self.fingers >= 2 {
                least = least.max(self.target);
            }
            for joints in lo.max(0)..=hi {
                let s = joints - c;
                if surplus + s + later * least > self.target {
                    break;
                }
                self.buffer.push(Finger::new(joints as u32, dof));
                let result = self.descend(surplus + s, constraints + c, visit);
                self.buffer.pop();
                result?;
            }
        }
        Ok(())
    }
}

/// Every admissible structure of `query`, sorted by mobility, finger count, contacts, joints.
pub fn enumerate(query: &Query) -> Result<Vec<Structure>, Error> {
    let mut out = Vec::new();
    for_each_structure(query, |mobility, fingers| {
        out.push(Structure {
            mobility,
            fingers: fingers.to_vec(),
        });
    })?;
    if query.mixed {
        out.sort_by_cached_key(Structure::sort_key);
    }
    Ok(out)
}

/// The number of admissible structures in one cell of the design space.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct CellCount {
    /// Total mobility `F`.
    pub mobility: u32,
    /// Number of fingers `n`.
    pub fingers: u32,
    /// The contact freedom of each finger, ascending (all equal for uniform contacts).
    pub contact_dofs: Vec<u32>,
    /// Admissible structures in the cell.
    pub count: u64,
}

/// Counts per cell. Uniform queries list every `(F, n, f)` cell that passes force closure
/// (Eq. 5a), zeros included; mixed queries list the non-empty cells.
pub fn count(query: &Query) -> Result<Vec<CellCount>, Error> {
    let mut cells: BTreeMap<(u32, u32), BTreeMap<Vec<u32>, u64>> = BTreeMap::new();
    if !query.mixed {
        query.validate()?;
        let lambda = query.space.lambda();
        for mobility in query.limits.mobility.iter() {
            for n in query.limits.fingers.iter() {
                let row = cells.entry((mobility, n)).or_default();
                for f in query.contact_dofs.iter() {
                    if u64::from(n) * u64::from(lambda - f) >= query.space.closure_constraints().into()
                    {
                        row.insert(vec![f; n as usize], 0);
                    }
                }
            }
        }
    }
    let mut dofs = Vec::new();
    for_each_structure(query, |mobility, fingers| {
        dofs.clear();
        dofs.extend(fingers.iter().map(|f| f.contact_dof));
        let row = cells.entry((mobility, fingers.len() as u32)).or_default();
        match row.get_mut(dofs.as_slice()) {
            Some(count) => *count += 1,
            None => {
                row.insert(dofs.clone(), 1);
            }
        }
    })?;
    Ok(cells
        .into_iter()
        .flat_map(|((mobility, fingers), row)| {
            row.into_iter().map(move |(contact_dofs, count)| CellCount {
                mobility,
                fingers,
                contact_dofs,
                count,
            })
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_query_gives_table_2_first() {
        let all = enumerate(&Query::report(Space::Spatial)).expect("valid query");
        let first: Vec<_> = all.iter().take(3).map(Structure::joints).collect();
        assert_eq!(first, [vec![3, 6, 6], vec![4, 5, 6], vec![5, 5, 5]]);
    }

    #[test]
    fn zero_fingers_is_refused() {
        let mut q = Query::report(Space::Spatial);
        q.limits.fingers = IntRange::single(0);
        assert!(matches!(enumerate(&q), Err(Error::NoFingers { .. })));
    }

    #[test]
    fn a_contact_dof_beyond_table_1_is_refused() {
        let mut q = Query::report(Space::Planar);
        q.contact_dofs = IntRange::single(3);
        assert_eq!(
            enumerate(&q),
            Err(Error::ContactDofOutOfRange {
                dof: 3,
                space: Space::Planar
            })
        );
    }
}
