//! Cells across a mode's workspace's edge, cleared — or shown to hold one curve — in the joints'
//! coordinates of the finger whose reach circle crosses them (ARCHITECTURE.md, "Actuation and
//! singularities").
//!
//! Where a finger is stretched or folded the elbow, as a function of the object's position
//! `P`, goes as `√d` at distance `d` from the reach circle: interval bounds over a cell across
//! the circle cannot exclude zero, however small the cell. In that finger's joint coordinates
//! the same points are smooth: with `α` the direction from the base `E` to the tip `B` and
//! `θ2` the elbow angle, `|B − E| = ρ(θ2) = √(l1² + l2² + 2 l1 l2 cos θ2)`, `B = E + ρ u(α)`
//! and the elbow `A = E + l1 u(α − β)`, `β` the angle at the base between the proximal link
//! and `E→B` (`cos β = (l1 + l2 cos θ2)/ρ`, `sin β = l2 sin θ2/ρ`). A box of `(α, θ2)` that
//! holds every pose of the finger with its tip in the cell (in the mode's sign of `θ2`) is
//! bounded by intervals and halved until each piece excludes zero; the other fingers, whose
//! reach the cell does not cross, keep their inverse kinematics. Joint limits are ignored: a
//! box holding more poses only bounds a larger set.
//!
//! A cell not cleared so is certified on a lattice of sub-boxes of that box (`certify.rs`, as
//! the crossed cells are in the position): its zero set there is none, or one curve between two
//! zeros on the box's boundary ([`edge_zeros`]). The cell's zeros are then part of that curve,
//! and where a drawn curve has a vertex in the cell or in the box, that curve is the drawn one.

use handsynth_workspace::Point;

use crate::ball::Ball;
use crate::certify::{Field, Gradient, zeros_on_lattice};
use crate::interval::{Interval, Num, Slope, Trig};
use crate::loci::{Leg, P2, bound, g_with, in_mode, value};

/// Pieces of the joints' box bounded before a cell is given up (the report's hand at 20°, base
/// actuation, 2026-12-18: 64 left 3 to 25 cells a mode, the loci 18 ms; 256 left 3 to 23,
/// 21 ms; the lattice of `edge_zeros` takes the cells left since).
const BUDGET: usize = 64;

/// How a cell across a mode's workspace's edge meets the fingers' reach circles.
enum Across {
    /// Some finger reaches no point of it: no zero of `g` there.
    Unreached,
    /// No reach circle crosses it (a joint limit's edge does): `g` is smooth over it.
    Smooth,
    /// Exactly one finger's reach circle crosses it: finger `k`, and a box of its joints'
    /// coordinates `(α, θ2)` holding every pose of it with the tip in the cell (in the mode's
    /// sign of `θ2`), and the greatest distance of the cell from its base.
    Joints {
        k: usize,
        alpha: Interval,
        theta2: Interval,
        rho_hi: f64,
    },
    /// Two circles cross it, or one both its circles, or it holds a finger's base (or the
    /// finger folds onto its base there): not handled.
    Refused,
}

/// How the cell `x × y` meets the fingers' reach circles, and the box of joints' coordinates
/// of the finger whose circle crosses it.
fn across(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> Across {
    let mut crossing = None;
    for (k, leg) in legs.iter().enumerate() {
        let f = &leg.finger;
        // The box of `B − E` and the range of its length.
        let (wx, wy) = (
            x.shift(f.offset.x - f.base.x),
            y.shift(f.offset.y - f.base.y),
        );
        let near = |i: Interval| {
            if i.holds_zero() {
                0.0
            } else {
                i.lo.abs().min(i.hi.abs())
            }
        };
        let far = |i: Interval| i.lo.abs().max(i.hi.abs());
        let (rho_lo, rho_hi) = (
            near(wx).hypot(near(wy)) * (1.0 - 1e-12),
            far(wx).hypot(far(wy)) * (1.0 + 1e-12),
        );
        let (inner, outer) = ((f.l1 - f.l2).abs(), f.l1 + f.l2);
        if rho_lo > outer || rho_hi < inner {
            return Across::Unreached;
        }
        let across_outer = rho_hi >= outer;
        let across_inner = rho_lo <= inner;
        if across_outer || across_inner {
            if crossing.is_some() || (across_outer && across_inner) || rho_lo <= 0.0 {
                return Across::Refused;
            }
            crossing = Some((k, wx, wy, rho_lo, rho_hi, across_outer));
        }
    }
    let Some((k, wx, wy, rho_lo, rho_hi, outer_circle)) = crossing else {
        return Across::Smooth;
    };
    let f = &legs[k].finger;
    let (l1, l2) = (f.l1, f.l2);
    if l1 == l2 && !outer_circle {
        // Folded onto its base: ρ vanishes there.
        return Across::Refused;
    }
    // `α` over the box (which does not hold the base), and `θ2`'s ends with the same slack
    // for their rounding.
    let alpha = directions(wx, wy);
    let slack = 1e-9;
    // `|θ2|` over the box: from 0 (stretched) to where `ρ` falls to the box's least distance,
    // or from where it rises to the box's greatest to π (folded).
    let cos_at = |rho: f64| ((rho * rho - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let (lo, hi) = if outer_circle {
        (0.0, cos_at(rho_lo).acos() + slack)
    } else {
        (
            (cos_at(rho_hi).acos() - slack).max(0.0),
            std::f64::consts::PI,
        )
    };
    let theta2 = if mode[k] > 0 {
        Interval { lo, hi }
    } else {
        Interval { lo: -hi, hi: -lo }
    };
    Across::Joints {
        k,
        alpha,
        theta2,
        rho_hi,
    }
}

/// Whether `g` certainly has no zero at the points of the cell `x × y` in the mode's workspace,
/// the cell crossing exactly one finger's reach circle (its outer or inner one). `false` where
/// that cannot be shown (other crossings, a cell round a base, the budget spent).
pub(crate) fn edge_clears(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> bool {
    let (k, alpha, theta2, rho_hi) = match across(legs, x, y, mode) {
        Across::Unreached => return true,
        // `g` is smooth over the cell, and the centred form may clear it.
        Across::Smooth => return bound(legs, x, y, mode).is_none_or(|g| !g.holds_zero()),
        Across::Refused => return false,
        Across::Joints {
            k,
            alpha,
            theta2,
            rho_hi,
        } => (k, alpha, theta2, rho_hi),
    };
    let f = &legs[k].finger;
    let (l1, l2) = (f.l1, f.l2);
    // Halve the box, the longer side first (in length: `ρ·dα` against `l2·dθ2`), until every
    // piece is clear. A piece not cleared is sampled at its middle: `g` of both signs in the cell's part of the
    // workspace is a zero there (the locus itself, not traced through the cell), and no
    // halving will clear it.
    let mut signs = [false; 2];
    let mut stack = vec![(alpha, theta2)];
    let mut spent = 0;
    while let Some((a, t)) = stack.pop() {
        spent += 1;
        if spent > BUDGET {
            return false;
        }
        match bound_in_joints(legs, k, a, t, mode, (x, y)) {
            None => continue,
            Some(v) if !v.holds_zero() => continue,
            Some(_) => {}
        }
        let (am, tm) = (0.5 * (a.lo + a.hi), 0.5 * (t.lo + t.hi));
        let rho = (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * tm.cos()).sqrt();
        let p = f.base + Point::new(am.cos(), am.sin()) * rho - f.offset;
        let inside = (x.lo..=x.hi).contains(&p.x) && (y.lo..=y.hi).contains(&p.y);
        if inside
            && in_mode(legs, p, mode)
            && let Some(v) = value(legs, p, mode).filter(|v| *v != 0.0)
        {
            signs[usize::from(v > 0.0)] = true;
            if signs[0] && signs[1] {
                return false;
            }
        }
        if (a.hi - a.lo) * rho_hi >= (t.hi - t.lo) * l2 {
            let m = 0.5 * (a.lo + a.hi);
            stack.push((Interval { lo: a.lo, hi: m }, t));
            stack.push((Interval { lo: m, hi: a.hi }, t));
        } else {
            let m = 0.5 * (t.lo + t.hi);
            stack.push((a, Interval { lo: t.lo, hi: m }));
            stack.push((a, Interval { lo: m, hi: t.hi }));
        }
    }
    true
}

/// The directions from the origin of the points of the box `x × y`, which does not hold the
/// origin (so the extremes are at corners and span less than a half turn): its corners'
/// directions about its centre's, widened for the angles' rounding.
pub(crate) fn directions(x: Interval, y: Interval) -> Interval {
    let centre = (0.5 * (y.lo + y.hi)).atan2(0.5 * (x.lo + x.hi));
    let turn = |a: f64| {
        let mut d = a - centre;
        while d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        }
        while d < -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        d
    };
    let offsets =
        [(x.lo, y.lo), (x.hi, y.lo), (x.hi, y.hi), (x.lo, y.hi)].map(|(a, b)| turn(b.atan2(a)));
    let slack = 1e-9;
    Interval {
        lo: centre + offsets.iter().copied().fold(f64::INFINITY, f64::min) - slack,
        hi: centre + offsets.iter().copied().fold(f64::NEG_INFINITY, f64::max) + slack,
    }
}

/// What the joints' coordinates show of a cell across the edge ([`edge_zeros`]).
pub(crate) enum EdgeZeros {
    /// No zero of `g` at its points in the mode's workspace.
    Clear,
    /// Its zeros all lie on one curve: over the box `alpha × theta2` of finger `k`'s joints'
    /// coordinates (a superset of the cell's poses) the zero set is one curve between two
    /// zeros on the box's boundary.
    OneCurve {
        k: usize,
        alpha: Interval,
        theta2: Interval,
        /// A box of the object's positions holding those poses'.
        hull: (Interval, Interval),
    },
    /// No reach circle crosses the cell (a limit's edge does): `g`, blind to the limits, is
    /// smooth over all of it, and the joints' coordinates add nothing (`loci.rs` bounds it in
    /// the position).
    Smooth,
    /// Not shown: two reach circles cross the cell, or a sub-box is not certified.
    Unknown,
}

impl EdgeZeros {
    /// Whether finger `k`'s pose with the object at `p`, in the mode, lies in the box of joints'
    /// coordinates by more than the pose of a point within `close` of `p` can differ from it:
    /// then a vertex of a drawn curve there (within `close` of a zero of `g`) has that zero on
    /// the box's one curve, so every zero in the cell is joined, inside the box, to a drawn
    /// vertex — no branch drawn nowhere is in it. (Between, the drawn curve follows that curve
    /// unless the follower stopped short: `follow.rs`.) Within `close` the direction `α` moves by
    /// `close/|w|`, and `cos θ2` by `(2|w|·close + close²)/(2·l1·l2)`, `θ2` by at most
    /// `√(2Δcos)`; the box is shrunk by twice those on every side but the physical one
    /// (`θ2 = 0` or `±π`, which the mode's poses cannot cross).
    pub(crate) fn holds_pose(&self, legs: &[Leg], mode: &[i8], p: Point, close: f64) -> bool {
        let EdgeZeros::OneCurve {
            k,
            alpha,
            theta2,
            hull: (hx, hy),
        } = *self
        else {
            return false;
        };
        if !(hx.lo..=hx.hi).contains(&p.x) || !(hy.lo..=hy.hi).contains(&p.y) {
            return false;
        }
        let f = &legs[k].finger;
        let w = p + f.offset - f.base;
        let (l1, l2) = (f.l1, f.l2);
        let cos2 = (w.dot(w) - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
        if !(-1.0..=1.0).contains(&cos2) {
            return false;
        }
        let t2 = f64::from(mode[k]) * cos2.acos();
        // `α` near the box's middle, a turn either way.
        let mid = 0.5 * (alpha.lo + alpha.hi);
        let a = w.y.atan2(w.x);
        let a = a + std::f64::consts::TAU * ((mid - a) / std::f64::consts::TAU).round();
        let d = w.norm();
        let by_alpha = 2.0 * close / d + 1e-12;
        let by_cos = (2.0 * d * close + close * close) / (2.0 * l1 * l2);
        let by_theta2 = 2.0 * (2.0 * by_cos).sqrt() + 1e-12;
        let physical = |t: f64| t == 0.0 || t.abs() == std::f64::consts::PI;
        let lo = if physical(theta2.lo) {
            theta2.lo
        } else {
            theta2.lo + by_theta2
        };
        let hi = if physical(theta2.hi) {
            theta2.hi
        } else {
            theta2.hi - by_theta2
        };
        (alpha.lo + by_alpha..=alpha.hi - by_alpha).contains(&a) && (lo..=hi).contains(&t2)
    }
}

/// The zeros of `g` at the points of the cell `x × y` in the mode's workspace, the cell
/// crossing exactly one finger's reach circle, seen in that finger's joints' coordinates: over
/// the box of them holding every pose with the tip in the cell ([`Across::Joints`]), the zero
/// set shown on a lattice of sub-boxes ([`zeros_on_lattice`]) to be empty or one curve between
/// two zeros on the box's boundary. The box's poses are a superset of the cell's, so the
/// cell's zeros are then none, or a part of that one curve. (Its part in the mode's workspace
/// is connected where the limits do not cut it: the box ignores them, so with limits the
/// caller takes `OneCurve` only where no edge of a limit comes near the box's positions,
/// `loci::limits_away`.)
pub(crate) fn edge_zeros(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> EdgeZeros {
    let (k, alpha, theta2) = match across(legs, x, y, mode) {
        Across::Joints {
            k, alpha, theta2, ..
        } => (k, alpha, theta2),
        Across::Unreached => return EdgeZeros::Clear,
        Across::Smooth => return EdgeZeros::Smooth,
        Across::Refused => return EdgeZeros::Unknown,
    };
    let field = InJoints { legs, k, mode };
    match zeros_on_lattice(
        &field,
        [alpha.lo, alpha.hi],
        [theta2.lo, theta2.hi],
        [f64::NAN; 4],
    ) {
        Some(z) if z.empty => EdgeZeros::Clear,
        Some(z) if z.ends == 2 && z.connected => {
            let f = &legs[k].finger;
            let (l1, l2) = (f.l1, f.l2);
            let rho = theta2
                .cos()
                .scale(2.0 * l1 * l2)
                .shift(l1 * l1 + l2 * l2)
                .sqrt();
            let hull = (
                (rho * alpha.cos()).shift(f.base.x - f.offset.x),
                (rho * alpha.sin()).shift(f.base.y - f.offset.y),
            );
            EdgeZeros::OneCurve {
                k,
                alpha,
                theta2,
                hull,
            }
        }
        _ => EdgeZeros::Unknown,
    }
}

/// `g` over finger `k`'s joints' coordinates `(α, θ2)`, the other fingers by inverse
/// kinematics, for the certificates of `certify.rs` (the poses need not put the tip in any
/// particular cell).
struct InJoints<'a> {
    legs: &'a [Leg],
    k: usize,
    mode: &'a [i8],
}

impl Field for InJoints<'_> {
    fn at_point(&self, u: f64, v: f64) -> Option<Interval> {
        joints_point_value(self.legs, self.k, u, v, self.mode)
    }
    fn bound(&self, u: Interval, v: Interval) -> Option<(Interval, Option<Gradient>)> {
        let all = (Interval::ALL, Interval::ALL);
        let plain = g_in_joints(self.legs, self.k, u, v, self.mode, all)?;
        if !plain.holds_zero() {
            return Some((plain, None));
        }
        let (su, sv) = Slope::variables(u, v);
        let slope = g_in_joints(self.legs, self.k, su, sv, self.mode, all)?;
        let gradient = Some((slope.dx, slope.dy));
        let (um, vm) = (0.5 * (u.lo + u.hi), 0.5 * (v.lo + v.hi));
        let Some(at_middle) = self.at_point(um, vm) else {
            return Some((plain, gradient));
        };
        let centred =
            at_middle + slope.dx * (u - Interval::point(um)) + slope.dy * (v - Interval::point(vm));
        Some((centred.meet(plain), gradient))
    }
    fn gradient(&self, u: Interval, v: Interval) -> Option<Gradient> {
        let all = (Interval::ALL, Interval::ALL);
        let (su, sv) = Slope::variables(u, v);
        g_in_joints(self.legs, self.k, su, sv, self.mode, all).map(|d| (d.dx, d.dy))
    }
}

/// A bound of `g` over the poses of finger `k` with `α ∈ alpha`, `θ2 ∈ theta2`: the plain
/// interval bound, narrowed by the centred form in `(α, θ2)` (the value at the middle plus the
/// gradient's enclosure times the offsets) where the plain one holds zero. `None` where those
/// poses certainly put the object outside `cell`, or some other finger certainly reaches none
/// of them.
fn bound_in_joints(
    legs: &[Leg],
    k: usize,
    alpha: Interval,
    theta2: Interval,
    mode: &[i8],
    cell: (Interval, Interval),
) -> Option<Interval> {
    let plain = g_in_joints(legs, k, alpha, theta2, mode, cell)?;
    if !plain.holds_zero() {
        return Some(plain);
    }
    let (sa, st) = Slope::variables(alpha, theta2);
    let slope = g_in_joints(legs, k, sa, st, mode, cell)?;
    let (am, tm) = (0.5 * (alpha.lo + alpha.hi), 0.5 * (theta2.lo + theta2.hi));
    let Some(at_middle) = joints_point_value(legs, k, am, tm, mode) else {
        return Some(plain);
    };
    let centred = at_middle
        + slope.dx * (alpha - Interval::point(am))
        + slope.dy * (theta2 - Interval::point(tm));
    Some(centred.meet(plain))
}

/// An enclosure of `g` at the pose `α`, `θ2` of finger `k` (in [`Ball`]s, as
/// [`point_value`](crate::loci::point_value)), wherever the object then is.
fn joints_point_value(
    legs: &[Leg],
    k: usize,
    alpha: f64,
    theta2: f64,
    mode: &[i8],
) -> Option<Interval> {
    let all = (Interval::ALL, Interval::ALL);
    g_in_joints(
        legs,
        k,
        Ball::constant(alpha),
        Ball::constant(theta2),
        mode,
        all,
    )
    .map(Ball::hull)
}

/// `g` with finger `k`'s pose given by `α` and `θ2`, in numbers of kind `T`; `None` as for
/// [`bound_in_joints`].
fn g_in_joints<T: Trig>(
    legs: &[Leg],
    k: usize,
    alpha: T,
    theta2: T,
    mode: &[i8],
    (cx, cy): (Interval, Interval),
) -> Option<T> {
    let f = &legs[k].finger;
    let (l1, l2) = (f.l1, f.l2);
    let (sa, ca) = (alpha.sin(), alpha.cos());
    let (s2, c2) = (theta2.sin(), theta2.cos());
    let rho = c2.scale(2.0 * l1 * l2).shift(l1 * l1 + l2 * l2).sqrt();
    let inv = rho.recip();
    let (cb, sb) = (c2.scale(l2).shift(l1) * inv, s2.scale(l2) * inv);
    // The elbow `E + l1·u(α − β)` and the tip `E + ρ·u(α)`; the object at the tip less its offset.
    let elbow = P2 {
        x: (ca * cb + sa * sb).scale(l1).shift(f.base.x),
        y: (sa * cb - ca * sb).scale(l1).shift(f.base.y),
    };
    let px = (rho * ca).shift(f.base.x - f.offset.x);
    let py = (rho * sa).shift(f.base.y - f.offset.y);
    let (hx, hy) = (px.hull(), py.hull());
    if hx.hi < cx.lo || hx.lo > cx.hi || hy.hi < cy.lo || hy.lo > cy.hi {
        return None;
    }
    let origin = Point::new(0.5 * (hx.lo + hx.hi), 0.5 * (hy.lo + hy.hi));
    g_with(legs, px, py, mode, origin, Some((k, elbow)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loci::tests::report_hand_base_actuated;
    use crate::loci::{Square, modes};

    /// The cells of `square` across the mode's edge (some corners in its workspace, some not):
    /// `(i, j)` and their boxes.
    fn across_the_edge(
        legs: &[Leg],
        square: &Square,
        mode: &[i8],
    ) -> Vec<(usize, usize, Interval, Interval)> {
        let grid = square.grid();
        let mut out = Vec::new();
        for i in 0..grid {
            for j in 0..grid {
                let corners = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                    .map(|(a, b)| in_mode(legs, square.corner(a, b), mode));
                if corners.iter().any(|&c| c) && !corners.iter().all(|&c| c) {
                    let (x, y) = square.cells(i as f64, j as f64, 1.0);
                    out.push((i, j, x, y));
                }
            }
        }
        out
    }

    /// The sign classes of samples (`None`: not defined) joined by sides, counted by flooding.
    fn sign_components(samples: &[Vec<Option<bool>>]) -> usize {
        let n = samples.len();
        let mut seen = vec![vec![false; n]; n];
        let mut count = 0;
        for a in 0..n {
            for b in 0..n {
                if seen[a][b] {
                    continue;
                }
                count += 1;
                let class = samples[a][b];
                let mut stack = vec![(a, b)];
                seen[a][b] = true;
                while let Some((p, q)) = stack.pop() {
                    let next = [
                        (p + 1, q),
                        (p.wrapping_sub(1), q),
                        (p, q + 1),
                        (p, q.wrapping_sub(1)),
                    ];
                    for (r, s) in next {
                        if r < n && s < n && !seen[r][s] && samples[r][s] == class {
                            seen[r][s] = true;
                            stack.push((r, s));
                        }
                    }
                }
            }
        }
        count
    }

    /// Where a cell across the edge is certified to hold one curve (or none) in the joints'
    /// coordinates, a fine sampling of its box of joints' coordinates sees `g` of one sign, or
    /// of two signs each in one piece with two sign changes round the box: no second branch, no
    /// closed curve. Cells the certificate refuses are not checked.
    #[test]
    fn a_cell_certified_in_the_joints_coordinates_holds_one_curve_there() {
        let (legs, bbox) = report_hand_base_actuated();
        let grid = 128;
        let square = Square::over(bbox, grid);
        let (mut certified, mut curves) = (0, 0);
        for mode in [vec![1, 1, 1], vec![-1, -1, -1], vec![1, -1, 1]] {
            for (i, j, x, y) in across_the_edge(&legs, &square, &mode) {
                let Across::Joints {
                    k, alpha, theta2, ..
                } = across(&legs, x, y, &mode)
                else {
                    continue;
                };
                let zeros = edge_zeros(&legs, x, y, &mode);
                if matches!(zeros, EdgeZeros::Unknown | EdgeZeros::Smooth) {
                    continue;
                }
                let one_curve = matches!(zeros, EdgeZeros::OneCurve { .. });
                let n = 97;
                let at = |a: usize, b: usize| {
                    let u = alpha.lo + (alpha.hi - alpha.lo) * a as f64 / (n - 1) as f64;
                    let v = theta2.lo + (theta2.hi - theta2.lo) * b as f64 / (n - 1) as f64;
                    g_in_joints(&legs, k, u, v, &mode, (Interval::ALL, Interval::ALL))
                        .filter(|g: &f64| *g != 0.0)
                        .map(|g| g > 0.0)
                };
                let samples: Vec<Vec<Option<bool>>> =
                    (0..n).map(|a| (0..n).map(|b| at(a, b)).collect()).collect();
                if samples.iter().flatten().any(Option::is_none) {
                    continue;
                }
                certified += 1;
                // Round the boundary: bottom, right, top, left.
                let ring: Vec<bool> = (0..n - 1)
                    .map(|a| (a, 0))
                    .chain((0..n - 1).map(|b| (n - 1, b)))
                    .chain((1..n).rev().map(|a| (a, n - 1)))
                    .chain((1..n).rev().map(|b| (0, b)))
                    .map(|(a, b)| samples[a][b].expect("defined"))
                    .collect();
                let changes = (0..ring.len())
                    .filter(|&t| ring[t] != ring[(t + 1) % ring.len()])
                    .count();
                let components = sign_components(&samples);
                // Clear: one sign throughout; one curve: two pieces, two changes round.
                let want = if one_curve { (2, 2) } else { (0, 1) };
                assert_eq!(
                    (changes, components),
                    want,
                    "cell ({i}, {j}) of {mode:?} ({}): sign changes round its box of joints' \
                     coordinates, and pieces of one sign",
                    if one_curve { "one curve" } else { "clear" }
                );
                curves += usize::from(changes == 2);
            }
        }
        assert!(
            certified > 100 && curves > 10,
            "{certified} certified, {curves} with a curve"
        );
    }

    /// A pose lies in a box of joints' coordinates only well inside it (by the margins a vertex's
    /// error allows), on every side but the physical one, and with `α` taken a turn either way.
    #[test]
    fn a_pose_lies_in_a_box_of_joints_coordinates_well_inside_it() {
        let (legs, _) = report_hand_base_actuated();
        let f = legs[0].finger;
        let (l1, l2) = (f.l1, f.l2);
        let rho = |t2: f64| (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * t2.cos()).sqrt();
        // The object's position putting finger 1's tip at direction `a`, elbow `t2`.
        let at = |a: f64, t2: f64| f.base + Point::new(a.cos(), a.sin()) * rho(t2) - f.offset;
        let pi = std::f64::consts::PI;
        let close = 1e-10;
        for s in [1i8, -1] {
            let mode = [s, 1, 1];
            // Across `α = ±π`, and up to the stretched finger (`θ2 = 0`, physical).
            let theta2 = if s > 0 {
                Interval { lo: 0.0, hi: 0.3 }
            } else {
                Interval { lo: -0.3, hi: 0.0 }
            };
            let one = EdgeZeros::OneCurve {
                k: 0,
                alpha: Interval {
                    lo: pi - 0.01,
                    hi: pi + 0.01,
                },
                theta2,
                hull: (Interval::ALL, Interval::ALL),
            };
            let sf = f64::from(s);
            let holds = |a: f64, t2: f64| one.holds_pose(&legs, &mode, at(a, t2), close);
            assert!(holds(pi, 0.15 * sf));
            assert!(holds(-pi + 0.005, 0.15 * sf), "a turn on");
            assert!(holds(pi, 0.0), "on the physical side");
            assert!(!holds(pi + 0.02, 0.15 * sf), "beyond α's end");
            assert!(
                !holds(pi + 0.01 - 1e-11, 0.15 * sf),
                "within the margin of α's end"
            );
            assert!(!holds(pi, 0.3 * sf - 1e-9), "within the margin of θ2's end");
            assert!(holds(pi, 0.29 * sf));
        }
    }

    #[test]
    fn a_cell_cleared_in_the_joints_coordinates_holds_no_sign_change_in_the_workspace() {
        let (legs, bbox) = report_hand_base_actuated();
        let grid = 128;
        let square = Square::over(bbox, grid);
        let (mut cleared, mut refused) = (0, 0);
        for mode in [vec![1, 1, 1], vec![-1, -1, -1], vec![1, -1, 1]] {
            assert!(modes(3).contains(&mode));
            for (i, j, x, y) in across_the_edge(&legs, &square, &mode) {
                if !edge_clears(&legs, x, y, &mode) {
                    refused += 1;
                    continue;
                }
                cleared += 1;
                let (mut pos, mut neg) = (false, false);
                for a in 0..=24 {
                    for b in 0..=24 {
                        let p = Point::new(
                            x.lo + (x.hi - x.lo) * f64::from(a) / 24.0,
                            y.lo + (y.hi - y.lo) * f64::from(b) / 24.0,
                        );
                        if !in_mode(&legs, p, &mode) {
                            continue;
                        }
                        match value(&legs, p, &mode) {
                            Some(v) if v > 0.0 => pos = true,
                            Some(v) if v < 0.0 => neg = true,
                            _ => {}
                        }
                    }
                }
                assert!(
                    !(pos && neg),
                    "cell ({i}, {j}) of {mode:?} cleared, yet g changes sign"
                );
            }
        }
        assert!(cleared > 100, "{cleared} cleared, {refused} not");
    }
}
