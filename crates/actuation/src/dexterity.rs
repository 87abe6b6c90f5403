//! Dexterity: how well the actuators control the object at a pose — the inverse condition
//! number of the Jacobian from actuated joint rates to the object's twist — and its average
//! over the workspace, the global conditioning index (Gosselin & Angeles 1991).
//!
//! # The Jacobian
//!
//! With the object's twist `t = (v, ω)` about `P`, the contact `B` of finger `i` moves at
//! `v + ω·k × (B − P)`, and the finger's tip at `θ̇1·k × (B − E) + θ̇2·k × (B − A)`. Along the
//! line of the force a finger transmits (see [`loci`](crate::loci)) the passive joints add
//! nothing, so each driven joint gives one row of `J_x·t = J_q·q̇`:
//!
//! - base driven, line `d` along the distal link: `[d, (B − P) × d]·t = ((A − E) × d)·θ̇1`;
//! - elbow driven, line `e` from base to contact: `[e, (B − P) × e]·t = ((B − A) × e)·θ̇2`;
//! - both driven: `[I, k × (B − P)]·t = [k × (B − E), k × (B − A)]·q̇` (two rows).
//!
//! Translation and rotation are made commensurate by a characteristic length `L`:
//! `t' = (v, L·ω)`. The Jacobian `J = J_x'⁻¹·J_q` maps joint rates to `t'`, and its inverse
//! condition number `σ_min/σ_max` (that of `J_q⁻¹·J_x'`, the same) is 1 where the hand moves
//! the object equally well in every direction and 0 on the singularity loci (`J_x` singular)
//! and where a finger is stretched or folded (`J_q` singular).

use handsynth_workspace::{PlanarHand, Point};
use rayon::prelude::*;
use serde::Serialize;

use crate::loci::{Leg, Square, in_mode, legs};
use crate::scheme::{Actuated, ActuationError, Scheme};

/// Points along each side of the dexterity map's grid, by default.
pub const MAP: usize = 200;

/// The dexterity over the workspace at one orientation, for one working mode.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Conditioning {
    /// The working mode (`θ2`'s sign, finger by finger).
    pub mode: Vec<i8>,
    /// The global conditioning index: the inverse condition number averaged over the grid
    /// points in the mode's workspace (an area average: the grid is uniform).
    pub gci: f64,
    /// `L`, which makes a rotation commensurate with a translation.
    pub characteristic_length: f64,
    /// The least and greatest inverse condition number on the grid.
    pub range: [f64; 2],
    /// How many grid points lie in the mode's workspace.
    pub points: usize,
    /// Points along each side of the grid.
    pub grid: usize,
    /// The grid's corner `[x, y]` and spacing, for the map.
    #[serde(skip)]
    pub origin: Point,
    /// The spacing of the grid.
    #[serde(skip)]
    pub spacing: f64,
    /// The inverse condition number at each grid point (row by row from the corner, `x`
    /// fastest), `None` outside the mode's workspace.
    #[serde(skip)]
    pub values: Vec<Option<f64>>,
}

/// The inverse condition number of the Jacobian of `hand` at orientation `phi` with the object
/// at `p`, in `mode`, under `scheme` (three actuators), rotation scaled by `length`; `None`
/// where some finger does not reach `p`.
pub fn inverse_condition(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
    p: Point,
    mode: &[i8],
    length: f64,
) -> Result<Option<f64>, ActuationError> {
    scheme.check_exact()?;
    let legs = legs(hand, phi, scheme)?;
    Ok(at(&legs, p, mode, length))
}

/// The map and its average over `bbox` on a `grid`² lattice of points, for `mode`.
pub fn conditioning(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
    bbox: [f64; 4],
    grid: usize,
    mode: &[i8],
    length: f64,
) -> Result<Conditioning, ActuationError> {
    scheme.check_exact()?;
    let legs = legs(hand, phi, scheme)?;
    let grid = grid.max(2);
    let square = Square::over(bbox, grid - 1);
    let values: Vec<Option<f64>> = (0..grid * grid)
        .into_par_iter()
        .map(|k| {
            let p = square.corner(k % grid, k / grid);
            in_mode(&legs, p, mode)
                .then(|| at(&legs, p, mode, length))
                .flatten()
        })
        .collect();
    let inside: Vec<f64> = values.iter().flatten().copied().collect();
    let points = inside.len();
    let gci = if points == 0 {
        0.0
    } else {
        inside.iter().sum::<f64>() / points as f64
    };
    let range = inside
        .iter()
        .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], &v| {
            [lo.min(v), hi.max(v)]
        });
    Ok(Conditioning {
        mode: mode.to_vec(),
        gci,
        characteristic_length: length,
        range: if points == 0 { [0.0, 0.0] } else { range },
        points,
        grid,
        origin: square.corner(0, 0),
        spacing: square.cell,
        values,
    })
}

/// `σ_min/σ_max` of `J_q⁻¹·J_x'` at `p`; 0 where `J_q` is singular, `None` out of reach.
fn at(legs: &[Leg], p: Point, mode: &[i8], length: f64) -> Option<f64> {
    let cross = |a: Point, b: Point| a.x * b.y - a.y * b.x;
    let perp = |a: Point| Point::new(-a.y, a.x);
    let mut m = [[0.0; 3]; 3];
    let mut n = 0;
    for (leg, &s) in legs.iter().zip(mode) {
        let b = p + leg.finger.offset;
        let a = leg.elbow(crate::loci::P2::at(b), s)?;
        let a = Point::new(a.x, a.y);
        let e = leg.finger.base;
        let r = b - p;
        // A row of J_x' over its actuator's rate factor: a row of J_q⁻¹·J_x'.
        let mut push = |d: Point, lever: f64| {
            if n < 3 {
                m[n] = if lever == 0.0 {
                    [f64::INFINITY; 3]
                } else {
                    [d.x / lever, d.y / lever, cross(r, d) / (length * lever)]
                };
            }
            n += 1;
        };
        match leg.actuated {
            Actuated::None => {}
            Actuated::Base => {
                let d = (b - a) * (1.0 / leg.finger.l2);
                push(d, cross(a - e, d));
            }
            Actuated::Elbow => {
                let d = b - e;
                let d = d * (1.0 / d.norm());
                push(d, cross(b - a, d));
            }
            Actuated::Both => {
                // [I, k × r]·t = F·q̇ with F = [k × (B − E), k × (B − A)]: rows F⁻¹·[I, k × r].
                let (c1, c2) = (perp(b - e), perp(b - a));
                let det = cross(c1, c2);
                if det == 0.0 {
                    return Some(0.0);
                }
                let kr = perp(r);
                let inv = [[c2.y / det, -c2.x / det], [-c1.y / det, c1.x / det]];
                for row in inv {
                    if n < 3 {
                        m[n] = [row[0], row[1], (row[0] * kr.x + row[1] * kr.y) / length];
                    }
                    n += 1;
                }
            }
        }
    }
    if m.iter().flatten().any(|v| !v.is_finite()) {
        return Some(0.0);
    }
    Some(inverse_condition_number(&m))
}

/// `σ_min/σ_max` of a 3×3 matrix: the square root of the ratio of the extreme eigenvalues of
/// `MᵀM`.
pub fn inverse_condition_number(m: &[[f64; 3]; 3]) -> f64 {
    let mut s = [[0.0; 3]; 3];
    for (i, row) in s.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| m[k][i] * m[k][j]).sum();
        }
    }
    let [lo, _, hi] = symmetric_eigenvalues(&s);
    if hi <= 0.0 {
        return 0.0;
    }
    (lo.max(0.0) / hi).sqrt().min(1.0)
}

/// The eigenvalues of a symmetric 3×3 matrix, ascending, by cyclic Jacobi rotations (to
/// rounding: the closed form by `acos` loses half the digits where two eigenvalues meet, as
/// they do wherever the hand is symmetric).
fn symmetric_eigenvalues(a: &[[f64; 3]; 3]) -> [f64; 3] {
    let mut a = *a;
    for _ in 0..32 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let scale = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= 1e-17 * scale || off == 0.0 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // The rotation in the (p, q) plane that zeroes a[p][q].
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A·J, then Jᵀ·(A·J): the columns p and q, then the rows.
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * rp[k] - s * rq[k];
                a[q][k] = s * rp[k] + c * rq[k];
            }
        }
    }
    let mut e = [a[0][0], a[1][1], a[2][2]];
    e.sort_by(f64::total_cmp);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inverse_condition_number_of_known_matrices() {
        let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!((inverse_condition_number(&identity) - 1.0).abs() < 1e-12);
        // A rotation times 3 is isotropic; diag(1, 2, 4) has 1/4; a singular one 0.
        let (c, s) = (0.6, 0.8);
        let rotation = [
            [3.0 * c, -3.0 * s, 0.0],
            [3.0 * s, 3.0 * c, 0.0],
            [0.0, 0.0, 3.0],
        ];
        assert!((inverse_condition_number(&rotation) - 1.0).abs() < 1e-12);
        let diagonal = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 4.0]];
        assert!((inverse_condition_number(&diagonal) - 0.25).abs() < 1e-12);
        let singular = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]];
        assert!(inverse_condition_number(&singular) < 1e-7);
    }
}
