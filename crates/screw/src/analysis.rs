//! The three mobilities of one instance, read from the null space of its closure matrix.
//!
//! - total: `dim null(A)`;
//! - object: the rank of the null-space basis restricted to the object-twist unknowns — the
//!   object twists the hand can produce;
//! - internal: total − object, the motions with the object held still.
//!
//! Each finger's own block `[J_i C_i]` is read too: its nullity is that finger's motion with
//! the object held (the internal mobility is their sum, which is checked), its rank the
//! freedoms it alone leaves the object.

use nalgebra::{DMatrix, SVD};
use serde::{Deserialize, Serialize};

use crate::Error;
use crate::closure::{Layout, RateConstraint, constrained_closure_matrix};
use crate::instance::Instance;
use crate::tolerance::{Nearest, Rank, Tolerance};

/// Iterations the SVD may take before it is called non-convergent (far above what a matrix of
/// the sizes allowed here needs).
const SVD_ITERATIONS: usize = 100_000;

/// What one finger does on its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct FingerMobility {
    /// Motions of the finger with the object held still: `N_i + f_i − rank [J_i C_i]`.
    pub self_motion: u32,
    /// Object twists the finger alone allows: `rank [J_i C_i]`.
    pub object_freedoms: u32,
}

/// The mobilities of one instance and how clear-cut their ranks were.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// `dim null(A)`.
    pub total: u32,
    /// Rank of the null space projected on the object twist.
    pub object: u32,
    /// `total − object`.
    pub internal: u32,
    /// Per finger, in order.
    pub fingers: Vec<FingerMobility>,
    /// The closure matrix's singular values nearest the threshold, relative to its largest.
    pub matrix: Nearest,
    /// The projected basis's singular values nearest the threshold (its scale is 1).
    pub projection: Nearest,
    /// Whether any rank was too close to call, or the finger blocks contradict the whole.
    pub degenerate: bool,
}

/// Singular values of `m`, and `V^T` if asked for. `m` must not be empty.
fn svd(m: DMatrix<f64>, vectors: bool) -> Result<(Vec<f64>, Option<DMatrix<f64>>), Error> {
    let (rows, cols) = m.shape();
    let svd = SVD::try_new_unordered(m, false, vectors, f64::EPSILON, SVD_ITERATIONS)
        .ok_or(Error::NoConvergence { rows, cols })?;
    Ok((svd.singular_values.iter().copied().collect(), svd.v_t))
}

fn largest(values: &[f64]) -> f64 {
    values.iter().copied().fold(0.0, f64::max)
}

/// Rank of a `rows × cols` block of `a`, scaled to its own largest singular value.
fn block_rank(a: &DMatrix<f64>, tol: &Tolerance, cols: (usize, usize)) -> Result<Rank, Error> {
    let (start, width) = cols;
    if width == 0 || a.nrows() == 0 {
        return Ok(Rank::default());
    }
    let block = a.columns(start, width).clone_owned();
    let (s, _) = svd(block, false)?;
    Ok(tol.rank(&s, largest(&s)))
}

/// Analyses `instance` with `tol`.
pub fn analyse(instance: &Instance, tol: &Tolerance) -> Result<Analysis, Error> {
    analyse_constrained(instance, &[], tol)
}

/// Analyses `instance` with its joint rates bound by `constraints` (a real hand's couplings).
/// A constraint across two fingers joins their blocks: the fingers' own motions are then not
/// checked to add up to the internal mobility.
pub fn analyse_constrained(
    instance: &Instance,
    constraints: &[RateConstraint],
    tol: &Tolerance,
) -> Result<Analysis, Error> {
    let (a, layout) = constrained_closure_matrix(instance, constraints);
    let (rows, cols) = a.shape();
    // Zero rows to make A square: its SVD then gives all of V, null space included, where a
    // wide A would give only the thin part.
    let mut square = DMatrix::zeros(rows.max(cols), cols);
    square.rows_mut(0, rows).copy_from(&a);
    let (s, v_t) = svd(square, true)?;
    let v_t = v_t.ok_or(Error::NoConvergence { rows, cols })?;
    let scale = largest(&s);
    // The padding adds `cols − rows` exact zeros, the smallest values; A's own singular values
    // are the `min(rows, cols)` largest, and only they are reported.
    let mut own = s.clone();
    own.sort_by(|a, b| b.total_cmp(a));
    own.truncate(rows.min(cols));
    let whole = tol.rank(&own, scale);
    let null: Vec<usize> = (0..s.len())
        .filter(|&i| scale <= 0.0 || s[i] / scale < tol.relative)
        .collect();
    let total = null.len();

    let projection = project(&v_t, &null, &layout, tol)?;
    let object = projection.rank;
    let fingers = layout
        .fingers
        .iter()
        .map(|&cols| {
            let r = block_rank(&a, tol, cols)?;
            Ok((r, cols.1))
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let grey_finger = fingers.iter().any(|(r, _)| r.grey);
    // A finger's block holds its own constraints' rows: they bind its rates, not the object.
    let own = |i: usize| {
        constraints
            .iter()
            .filter(|c| c.within_a_finger() && c.to.0 == i)
            .count()
    };
    let fingers: Vec<FingerMobility> = fingers
        .into_iter()
        .enumerate()
        .map(|(i, (r, width))| FingerMobility {
            self_motion: (width - r.rank) as u32,
            object_freedoms: r.rank.saturating_sub(own(i)) as u32,
        })
        .collect();
    let internal = total.saturating_sub(object);
    let separable = constraints.iter().all(RateConstraint::within_a_finger);
    let fingers_add_up = fingers
        .iter()
        .map(|f| f.self_motion as usize)
        .sum::<usize>()
        == internal;
    let blocks_agree = (fingers_add_up || !separable) && object <= total;
    Ok(Analysis {
        total: total as u32,
        object: object as u32,
        internal: internal as u32,
        fingers,
        matrix: whole.nearest(),
        projection: projection.nearest(),
        degenerate: whole.grey || projection.grey || grey_finger || !blocks_agree,
    })
}

/// The rank of the null-space basis (rows `null` of `V^T`) on the object-twist unknowns.
fn project(
    v_t: &DMatrix<f64>,
    null: &[usize],
    layout: &Layout,
    tol: &Tolerance,
) -> Result<Rank, Error> {
    if null.is_empty() {
        return Ok(Rank::default());
    }
    let p = DMatrix::from_fn(layout.lambda, null.len(), |r, k| {
        v_t[(null[k], layout.object + r)]
    });
    let (s, _) = svd(p, false)?;
    // The basis is orthonormal: every singular value is at most 1, and 1 is the scale.
    Ok(tol.rank(&s, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instance::FingerInstance;
    use crate::twist::planar_revolute;
    use handsynth_synthesis::Space;

    /// A planar finger of one revolute at `joint` with a point contact with friction (a
    /// revolute) at `contact`.
    fn finger(joint: [f64; 2], contact: [f64; 2]) -> FingerInstance {
        FingerInstance {
            joints: vec![planar_revolute(joint)],
            contact: vec![planar_revolute(contact)],
            contact_point: [contact[0], contact[1], 0.0],
        }
    }

    #[test]
    fn three_binary_fingers_lock_the_object_unless_their_lines_meet() {
        // Grübler: F = 3 + 3·(1 + 1 − 3) = 0. Each finger lets the object turn about any
        // point of the line through its two revolutes; three general lines share no point.
        let tol = Tolerance::default();
        let general = Instance {
            space: Space::Planar,
            fingers: vec![
                finger([0.0, 0.0], [1.0, 0.2]),
                finger([2.0, 0.0], [1.5, 1.0]),
                finger([0.5, 2.0], [0.2, 1.0]),
            ],
        };
        let a = analyse(&general, &tol).expect("analysed");
        assert_eq!((a.total, a.object, a.internal), (0, 0, 0));
        // Special geometry: the three lines meet at (1, 1). The object can turn about that
        // point, a mobility Grübler's count cannot see.
        let special = Instance {
            space: Space::Planar,
            fingers: vec![
                finger([0.0, 0.0], [0.5, 0.5]),
                finger([2.0, 0.0], [1.5, 0.5]),
                finger([1.0, 3.0], [1.0, 2.0]),
            ],
        };
        let a = analyse(&special, &tol).expect("analysed");
        assert_eq!((a.total, a.object, a.internal), (1, 1, 0));
        assert!(!a.degenerate);
        assert!(a.matrix.largest_dropped.is_some_and(|d| d < 1e-12));
    }

    #[test]
    fn a_finger_with_more_freedoms_than_the_plane_moves_on_its_own() {
        // Finger 1: three joints and a revolute contact, 4 > λ = 3 freedoms: one self-motion.
        // Finger 2: no joint, a contact with friction along a line (f = 0): the object is
        // welded to the base.
        let tol = Tolerance::default();
        let instance = Instance {
            space: Space::Planar,
            fingers: vec![
                FingerInstance {
                    joints: vec![
                        planar_revolute([0.0, 0.0]),
                        planar_revolute([1.0, 0.1]),
                        planar_revolute([1.7, 0.9]),
                    ],
                    contact: vec![planar_revolute([2.0, 2.0])],
                    contact_point: [2.0, 2.0, 0.0],
                },
                FingerInstance {
                    joints: Vec::new(),
                    contact: Vec::new(),
                    contact_point: [0.0; 3],
                },
            ],
        };
        let a = analyse(&instance, &tol).expect("analysed");
        assert_eq!((a.total, a.object, a.internal), (1, 0, 1));
        assert_eq!(a.fingers[0].self_motion, 1);
        assert_eq!(a.fingers[1].object_freedoms, 0);
    }
}
