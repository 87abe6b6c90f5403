//! Enumeration of admissible structures: a depth-first search that prunes with necessary
//! conditions and decides every leaf with [`is_admissible`], the same verdict `assess` gives.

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
/// Search nodes one query may visit before it is refused as too large: about a second's work,
/// twice what the largest query with `n ≤ 12` and `F ≤ 12` needs (20 million, mixed contacts).
pub const NODE_BUDGET: u64 = 40_000_000;
/// The most structures [`enumerate`] lists.
pub const MAX_LISTED: usize = 1_000_000;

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
/// order, without allocating per structure, in [`Structure::sort_key`] order: by `F`, `n`, the
/// contacts, then the joints lexicographically.
pub fn for_each_structure(
    query: &Query,
    visit: impl FnMut(u32, &[Finger]),
) -> Result<SearchStats, Error> {
    for_each_structure_within(query, NODE_BUDGET, visit)
}

/// [`for_each_structure`] with a node budget of the caller's choosing.
pub fn for_each_structure_within(
    query: &Query,
    budget: u64,
    mut visit: impl FnMut(u32, &[Finger]),
) -> Result<SearchStats, Error> {
    query.validate()?;
    let capacity = query.limits.fingers.max() as usize;
    let mut search = Search {
        space: query.space,
        limits: query.limits,
        dofs: query.contact_dofs,
        fingers: 0,
        mobility: 0,
        joint_total: 0,
        contact_dofs: vec![0; capacity],
        lo: vec![0; capacity + 1],
        hi: vec![0; capacity + 1],
        suffix_lo: vec![0; capacity + 1],
        suffix_hi: vec![0; capacity + 1],
        buffer: Vec::with_capacity(capacity),
        stats: SearchStats::default(),
        budget,
    };
    for mobility in query.limits.mobility.iter() {
        for fingers in query.limits.fingers.iter() {
            search.mobility = mobility;
            search.fingers = fingers as usize;
            if query.mixed {
                search.choose_contacts(0, 0, &mut visit)?;
            } else {
                for f in query.contact_dofs.iter() {
                    search.dofs = IntRange::single(f);
                    search.choose_contacts(0, 0, &mut visit)?;
                }
            }
        }
    }
    Ok(search.stats)
}

/// The search: first the contact freedom of each finger (ascending), then its joints
/// (ascending among fingers of equal contact), within bounds that are necessary conditions.
/// Every complete candidate is then decided by [`is_admissible`].
struct Search {
    space: Space,
    limits: Limits,
    dofs: IntRange,
    fingers: usize,
    mobility: u32,
    /// `Σ N_i` that Eq. 2 asks of the chosen contacts: `F − λ + Σ (λ − f_i)`.
    joint_total: i64,
    contact_dofs: Vec<u32>,
    /// Bounds on each finger's joints, and their sums over the fingers from `k` on.
    lo: Vec<i64>,
    hi: Vec<i64>,
    suffix_lo: Vec<i64>,
    suffix_hi: Vec<i64>,
    buffer: Vec<Finger>,
    stats: SearchStats,
    budget: u64,
}

impl Search {
    fn visit_node(&mut self) -> Result<(), Error> {
        self.stats.nodes += 1;
        if self.stats.nodes > self.budget {
            return Err(Error::SearchTooLarge {
                budget: self.budget,
            });
        }
        Ok(())
    }

    /// Chooses the contact freedom of finger `k`, the fingers before it putting `constraints`
    /// on the object.
    fn choose_contacts(
        &mut self,
        k: usize,
        constraints: i64,
        visit: &mut impl FnMut(u32, &[Finger]),
    ) -> Result<(), Error> {
        self.visit_node()?;
        if k == self.fingers {
            return self.start_joints(constraints, visit);
        }
        let lambda = self.space.lambda() as i64;
        let first = if k == 0 {
            self.dofs.min()
        } else {
            self.contact_dofs[k - 1]
        };
        for dof in first..=self.dofs.max() {
            let c = lambda - dof as i64;
            // Fingers from k on have f ≥ this f, so at most c constraints each: if even that
            // cannot reach λ + 1 (force closure, Eq. 5a), no larger f can either.
            if constraints + c * ((self.fingers - k) as i64)
                < self.space.closure_constraints() as i64
            {
                break;
            }
            self.contact_dofs[k] = dof;
            self.choose_contacts(k + 1, constraints + c, visit)?;
        }
        Ok(())
    }

    /// Sets each finger's joint bounds for the chosen contacts and, if the joint total
    /// is within reach, chooses the joints.
    fn start_joints(
        &mut self,
        constraints: i64,
        visit: &mut impl FnMut(u32, &[Finger]),
    ) -> Result<(), Error> {
        let lambda = self.space.lambda() as i64;
        let n = self.fingers;
        self.joint_total = self.mobility as i64 - lambda + constraints;
        for k in 0..n {
            let c = lambda - self.contact_dofs[k] as i64;
            let mut lo = self.limits.min_joints as i64;
            let mut hi = self.limits.max_joints.map_or(i64::MAX / 4, i64::from);
            if n >= 2 {
                // Davies, finger k alone (Eq. 9): N ≥ F − f.
                lo = lo.max(self.mobility as i64 - self.contact_dofs[k] as i64);
                // Davies, every finger but k: N ≤ λ − f.
                hi = hi.min(c);
            }
            self.lo[k] = lo;
            self.hi[k] = hi;
        }
        self.suffix_lo[n] = 0;
        self.suffix_hi[n] = 0;
        for k in (0..n).rev() {
            self.suffix_lo[k] = self.suffix_lo[k + 1].saturating_add(self.lo[k]);
            self.suffix_hi[k] = self.suffix_hi[k + 1].saturating_add(self.hi[k]);
        }
        if self.suffix_lo[0] > self.joint_total || self.suffix_hi[0] < self.joint_total {
            return Ok(());
        }
        self.choose_joints(0, 0, visit)
    }

    /// Chooses the joints of finger `k`, the fingers before it having `sum` joints.
    fn choose_joints(
        &mut self,
        k: usize,
        sum: i64,
        visit: &mut impl FnMut(u32, &[Finger]),
    ) -> Result<(), Error> {
        self.visit_node()?;
        if k == self.fingers {
            self.stats.leaves += 1;
            if is_admissible(self.space, &self.buffer, &self.limits) {
                self.stats.structures += 1;
                visit(self.mobility, &self.buffer);
            }
            return Ok(());
        }
        if sum + self.suffix_hi[k] == self.joint_total {
            // Only one completion: every remaining finger at its upper bound, which depends on
            // the contact alone and so keeps the canonical order. Skip the chain of nodes.
            let start = self.buffer.len();
            for i in k..self.fingers {
                let joints = self.hi[i] as u32;
                self.buffer.push(Finger::new(joints, self.contact_dofs[i]));
            }
            self.stats.leaves += 1;
            if is_admissible(self.space, &self.buffer, &self.limits) {
                self.stats.structures += 1;
                visit(self.mobility, &self.buffer);
            }
            self.buffer.truncate(start);
            return Ok(());
        }
        let dof = self.contact_dofs[k];
        let mut lo = self.lo[k];
        if let Some(p) = self.buffer.last().filter(|p| p.contact_dof == dof) {
            lo = lo.max(p.joints as i64); // canonical order: ascending within a contact
        }
        // The fingers after k must be able to make up the joint total.
        let lo = lo.max(self.joint_total - sum - self.suffix_hi[k + 1]);
        let hi = self.hi[k].min(self.joint_total - sum - self.suffix_lo[k + 1]);
        for joints in lo.max(0)..=hi {
            self.buffer.push(Finger::new(joints as u32, dof));
            let result = self.choose_joints(k + 1, sum + joints, visit);
            self.buffer.pop();
            result?;
        }
        Ok(())
    }
}

/// Every admissible structure of `query`, sorted by mobility, finger count, contacts, joints.
/// Refuses, rather than fill memory, a query with more than [`MAX_LISTED`] structures:
/// [`count`] and [`for_each_structure`] have no such limit.
pub fn enumerate(query: &Query) -> Result<Vec<Structure>, Error> {
    let mut out = Vec::new();
    let stats = for_each_structure(query, |mobility, fingers| {
        if out.len() < MAX_LISTED {
            out.push(Structure {
                mobility,
                fingers: fingers.to_vec(),
            });
        }
    })?;
    if stats.structures > MAX_LISTED as u64 {
        return Err(Error::TooManyStructures {
            found: stats.structures,
            limit: MAX_LISTED,
        });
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
    let mut found: Vec<CellCount> = Vec::new();
    for_each_structure(query, |mobility, fingers| {
        // Structures arrive grouped by cell, so only the last cell can match.
        let same_cell = found.last().is_some_and(|c| {
            c.mobility == mobility
                && c.fingers as usize == fingers.len()
                && c.contact_dofs
                    .iter()
                    .zip(fingers)
                    .all(|(&d, f)| d == f.contact_dof)
        });
        if same_cell {
            if let Some(c) = found.last_mut() {
                c.count += 1;
            }
        } else {
            found.push(CellCount {
                mobility,
                fingers: fingers.len() as u32,
                contact_dofs: fingers.iter().map(|f| f.contact_dof).collect(),
                count: 1,
            });
        }
    })?;
    if query.mixed {
        return Ok(found);
    }
    let mut found = found.into_iter().peekable();
    let mut cells = Vec::new();
    let closure = u64::from(query.space.closure_constraints());
    for mobility in query.limits.mobility.iter() {
        for n in query.limits.fingers.iter() {
            for f in query.contact_dofs.iter() {
                if u64::from(n) * u64::from(query.space.lambda() - f) < closure {
                    continue;
                }
                let key = (mobility, n, f);
                let count = match found.peek() {
                    Some(c) if (c.mobility, c.fingers, c.contact_dofs[0]) == key => {
                        found.next().map_or(0, |c| c.count)
                    }
                    _ => 0,
                };
                cells.push(CellCount {
                    mobility,
                    fingers: n,
                    contact_dofs: vec![f; n as usize],
                    count,
                });
            }
        }
    }
    Ok(cells)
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
    fn a_search_over_its_node_budget_is_refused() {
        let q = Query::report(Space::Spatial);
        let full = for_each_structure(&q, |_, _| {}).expect("the report's query is small");
        assert!(full.nodes > 100);
        assert_eq!(
            for_each_structure_within(&q, 100, |_, _| {}),
            Err(Error::SearchTooLarge { budget: 100 })
        );
        assert_eq!(
            for_each_structure_within(&q, full.nodes, |_, _| {}),
            Ok(full)
        );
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
