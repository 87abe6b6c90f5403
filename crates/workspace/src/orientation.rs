//! The orientation workspace: the orientations φ at which the object can be held at all (the
//! constant-orientation workspace is non-empty), as exact intervals.
//!
//! # What is guaranteed
//!
//! As φ turns, each annulus centre `C_i(φ) = E_i − R(φ)p_i` moves on a circle; the radii stay
//! fixed. The workspace (an intersection of annuli) can only become empty or non-empty where
//! the arrangement of the circles changes, that is where
//!
//! * **two circles become tangent** — `|C_i − C_j|² = |ΔE|² + |Δp|² − 2(a cos φ + b sin φ)`
//!   with `a = ΔE·Δp`, `b = ΔE × Δp`, equal to `(r ± r')²`: solved in closed form (and polished
//!   by bisection on the same function), or
//! * **three circles pass through one point** — the radical centre of three circles lies on
//!   them: `H(φ) = |det·Q|² − r_a²·det² = 0`, where `Q` solves the two radical-axis equations
//!   and `det` is their determinant. `H` is a trigonometric polynomial of degree at most 4
//!   (centres are of degree 1 in `cos φ, sin φ`), recovered exactly from 16 samples. With
//!   `t = tan(φ/2)` on `|φ| ≤ π/2` (and `tan((φ − π)/2)` on the other half, so `|t| ≤ 1` on
//!   both) it becomes a polynomial of degree 8, whose real roots are isolated by its critical
//!   points (the roots of its derivative, found the same way, recursively): between two
//!   critical points it is monotone, so each piece holds at most one root, found by bisection,
//!   and a critical point where it vanishes to rounding is a root that only touches zero. No
//!   root is missed and none is found by sampling.
//!
//! Between two consecutive events the workspace is empty throughout or non-empty throughout,
//! and the arc engine decides which at the midpoint; each event itself is decided too, so an
//! orientation that is feasible alone (a tangency at one φ) is reported as a zero-width
//! interval. No φ is sampled for feasibility alone.
//!
//! # What "exact" means here, and the one tolerance policy
//!
//! Interval ends are events, found to [`EVENT_RESOLUTION`] (1e-12 rad) of the functions above
//! where the circles cross at a clear angle. Where an end is a double root (circles that touch
//! without crossing), an error `δ` in a radius moves it by about `√δ`, and ends were measured
//! off by up to 2.6e-9 rad in such cases. Whether the stretch between two events is feasible is
//! the engine's answer at its middle, with the [`Tolerance`](crate::Tolerance): annuli that
//! come within `tol.length` (1e-9 of the hand's size) of touching count as touching there.
//! [`constant_orientation`](crate::constant_orientation) keeps to the same set: where its
//! tolerance finds only a point at an orientation these intervals leave out, it answers empty.

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::frame::HandFrame;
use crate::geometry::Point;
use crate::hand::{HandError, PlanarHand};
use crate::kernel::intersection_area;
use crate::limits::{has_limits, limited_fingers, limited_outcome, limited_region, moving_parts};
use crate::workspace::{Outcome, classify};

/// The resolution of event angles, radians.
pub const EVENT_RESOLUTION: f64 = 1e-12;

/// Relative slack, against the size of the numbers involved, for deciding that a computed
/// quantity is zero: a tangency `a cos φ + b sin φ = m` with `|m|` this close above its
/// amplitude still touches, a Fourier coefficient this small is no coefficient, and a
/// polynomial value this small at a critical point is a root that touches zero. It sits a few
/// orders above f64 rounding in these sums (about 1e-16 relative) and below any event a
/// design can have.
const ZERO: f64 = 1e-12;

/// How far from a closed-form root to look for the sign change that bisection polishes it on:
/// the closed forms are good to about 1e-8 rad even where a root is double.
const POLISH_WIDTHS: [f64; 3] = [1e-9, 1e-7, 1e-5];

/// The orientations at which the workspace is non-empty.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrientationSet {
    /// Closed intervals `[a, b]` of φ, radians, ascending, within `[−π, π]`; an interval that
    /// runs through ±π appears as two, one ending at π and one starting at −π.
    pub intervals: Vec<[f64; 2]>,
    /// Their total length, radians.
    pub total: f64,
    /// Candidate events examined.
    pub events: usize,
}

/// `theta` brought into `(−π, π]`.
pub(crate) fn wrap(theta: f64) -> f64 {
    let t = theta.rem_euclid(TAU);
    if t > PI { t - TAU } else { t }
}

/// One circle of the problem as φ turns: centre `E − R(φ)p`, fixed radius.
#[derive(Debug, Clone, Copy)]
struct MovingCircle {
    finger: usize,
    base: Point,
    contact: Point,
    radius: f64,
}

impl MovingCircle {
    fn center(&self, phi: f64) -> Point {
        self.base - self.contact.rotated(phi)
    }
}

fn moving_circles(
    hand: &PlanarHand,
    tol_length: f64,
    limited: bool,
) -> Result<Vec<MovingCircle>, HandError> {
    let mut out = Vec::new();
    for (i, f) in hand.fingers.iter().enumerate() {
        let parts = if limited {
            moving_parts(hand, i + 1)?
        } else {
            [f.outer_radius(), f.inner_radius()]
                .map(|r| (f.base_point(), f.contact_vector(), r))
                .to_vec()
        };
        for (base, contact, radius) in parts {
            if radius > tol_length {
                out.push(MovingCircle {
                    finger: i,
                    base,
                    contact,
                    radius,
                });
            }
        }
    }
    Ok(out)
}

/// Whether the arrangement of `circles` can change as φ turns: circles that turn together
/// (the same `p`, so their centres keep their offsets) never change how they meet. Without
/// limits a finger's two circles are concentric and only other fingers' count; with limits a
/// finger's contact circles turn against its others, so every pair and triple that does not
/// turn rigidly counts.
fn may_change(circles: &[&MovingCircle], limited: bool) -> bool {
    if limited {
        circles.iter().any(|c| c.contact != circles[0].contact)
    } else {
        (0..circles.len())
            .all(|i| (i + 1..circles.len()).all(|j| circles[i].finger != circles[j].finger))
    }
}

/// The φ where circles `x` and `y` are tangent (`|C_x − C_y| = r_x ± r_y`).
fn tangency_events(x: &MovingCircle, y: &MovingCircle, out: &mut Vec<f64>) {
    let de = x.base - y.base;
    let dp = x.contact - y.contact;
    let k = de.dot(de) + dp.dot(dp);
    let a = de.dot(dp);
    let b = de.y * dp.x - de.x * dp.y;
    let amplitude = a.hypot(b);
    if amplitude <= f64::EPSILON * k.max(1.0) {
        return; // the distance does not depend on φ
    }
    let base_angle = b.atan2(a);
    for t in [x.radius + y.radius, (x.radius - y.radius).abs()] {
        // |C_x − C_y|² − t² = k − t² − 2(a cos φ + b sin φ).
        let f = |phi: f64| k - t * t - 2.0 * (a * phi.cos() + b * phi.sin());
        let m = (k - t * t) / (2.0 * amplitude);
        if m.abs() > 1.0 + ZERO {
            continue;
        }
        let spread = m.clamp(-1.0, 1.0).acos();
        for guess in [base_angle + spread, base_angle - spread] {
            out.push(wrap(polish(&f, guess)));
        }
    }
}

/// Refines a root of `f` near `guess` by bisection where `f` changes sign close by; otherwise
/// keeps the guess (a double root, where the closed form is already the best estimate).
fn polish(f: &impl Fn(f64) -> f64, guess: f64) -> f64 {
    for width in POLISH_WIDTHS {
        let (lo, hi) = (guess - width, guess + width);
        if f(lo).signum() != f(hi).signum() {
            return bisect(f, lo, hi);
        }
    }
    guess
}

fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let f_lo = f(lo);
    while hi - lo > EVENT_RESOLUTION {
        let mid = 0.5 * (lo + hi);
        if f(mid).signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// `H(φ)` for three circles: zero where they pass through one point.
fn concurrency(a: &MovingCircle, b: &MovingCircle, c: &MovingCircle, phi: f64) -> f64 {
    let ca = a.center(phi);
    let u = b.center(phi) - ca;
    let v = c.center(phi) - ca;
    let (ra2, rb2, rc2) = (
        a.radius * a.radius,
        b.radius * b.radius,
        c.radius * c.radius,
    );
    // Q = P − C_a with |Q|² = r_a², |Q − u|² = r_b², |Q − v|² = r_c²: two linear equations.
    let alpha = 0.5 * (u.dot(u) + ra2 - rb2);
    let beta = 0.5 * (v.dot(v) + ra2 - rc2);
    let det = u.x * v.y - u.y * v.x;
    let qx = v.y * alpha - u.y * beta;
    let qy = -v.x * alpha + u.x * beta;
    qx * qx + qy * qy - ra2 * det * det
}

/// Fourier coefficients `(A_0, [A_k], [B_k])`, `k = 1..=7`, of a trigonometric polynomial of
/// degree ≤ 7 from 16 equally spaced samples (index 0 of the arrays unused).
fn fourier(h: &impl Fn(f64) -> f64) -> (f64, [f64; 8], [f64; 8]) {
    const N: usize = 16;
    let samples: [f64; N] = std::array::from_fn(|j| h(TAU * j as f64 / N as f64));
    let a0 = samples.iter().sum::<f64>() / N as f64;
    let (mut a, mut b) = ([0.0; 8], [0.0; 8]);
    for k in 1..8 {
        for (j, s) in samples.iter().enumerate() {
            let angle = TAU * (k * j) as f64 / N as f64;
            a[k] += 2.0 * s * angle.cos() / N as f64;
            b[k] += 2.0 * s * angle.sin() / N as f64;
        }
    }
    (a0, a, b)
}

/// Real polynomials, coefficients lowest degree first.
mod poly {
    pub(super) fn mul(a: &[f64], b: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                out[i + j] += x * y;
            }
        }
        out
    }

    pub(super) fn add_scaled(acc: &mut Vec<f64>, p: &[f64], k: f64) {
        if acc.len() < p.len() {
            acc.resize(p.len(), 0.0);
        }
        for (a, x) in acc.iter_mut().zip(p) {
            *a += k * x;
        }
    }

    pub(super) fn eval(p: &[f64], x: f64) -> f64 {
        p.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    pub(super) fn derivative(p: &[f64]) -> Vec<f64> {
        p.iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| k as f64 * c)
            .collect()
    }

    /// The roots of `p` in `[lo, hi]`: between consecutive critical points (the roots of
    /// `p'`, found the same way) `p` is monotone, so each piece holds at most one root, found
    /// by bisection; a critical point where `p` is zero to rounding is a root that touches.
    pub(super) fn roots(p: &[f64], lo: f64, hi: f64, out: &mut Vec<f64>) {
        let size: f64 = p.iter().map(|c| c.abs()).sum();
        let degree = p.iter().rposition(|c| c.abs() > 1e-2 * super::ZERO * size);
        let Some(degree) = degree.filter(|&d| d > 0) else {
            return; // constant: no isolated roots
        };
        let p = &p[..=degree];
        let mut ends = vec![lo];
        roots(&derivative(p), lo, hi, &mut ends);
        ends.push(hi);
        ends.sort_by(f64::total_cmp);
        let touching = 1e2 * super::ZERO * size;
        for w in ends.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (fa, fb) = (eval(p, a), eval(p, b));
            if fa.abs() <= touching {
                out.push(a); // a candidate; a sign change beside it is still looked for
            }
            if fa * fb < 0.0 {
                let (mut x, mut y) = (a, b);
                // Bisection to adjacent floats of t (|t| ≤ 1).
                while y - x > f64::EPSILON {
                    let m = 0.5 * (x + y);
                    if eval(p, m).signum() == fa.signum() {
                        x = m;
                    } else {
                        y = m;
                    }
                }
                out.push(0.5 * (x + y));
            }
        }
        if eval(p, hi).abs() <= touching {
            out.push(hi);
        }
    }
}

/// `(1 + t²)^4 · h(2·atan t)` as a polynomial in `t`, for `h` of degree ≤ 4 with Fourier
/// coefficients `a0, a, b`: with `e^{iφ} = (1 + it)²/(1 + t²)`, the term `e^{ikφ}` becomes
/// `(1 + it)^{2k} (1 + t²)^{4−k}`.
fn half_angle_polynomial(a0: f64, a: &[f64; 8], b: &[f64; 8]) -> Vec<f64> {
    let one_plus_t2 = [1.0, 0.0, 1.0];
    let powers: Vec<Vec<f64>> =
        std::iter::successors(Some(vec![1.0]), |p| Some(poly::mul(p, &one_plus_t2)))
            .take(5)
            .collect();
    let mut out = Vec::new();
    poly::add_scaled(&mut out, &powers[4], a0);
    // (1 + it)^{2k} as real and imaginary parts.
    let (mut re, mut im) = (vec![1.0], vec![0.0]);
    for k in 1..=4 {
        for _ in 0..2 {
            // (re + i·im)(1 + i t) = (re − t·im) + i(im + t·re)
            let t_re = poly::mul(&re, &[0.0, 1.0]);
            let t_im = poly::mul(&im, &[0.0, 1.0]);
            let mut next_re = re.clone();
            poly::add_scaled(&mut next_re, &t_im, -1.0);
            let mut next_im = im.clone();
            poly::add_scaled(&mut next_im, &t_re, 1.0);
            re = next_re;
            im = next_im;
        }
        poly::add_scaled(&mut out, &poly::mul(&re, &powers[4 - k]), a[k]);
        poly::add_scaled(&mut out, &poly::mul(&im, &powers[4 - k]), b[k]);
    }
    out
}

/// Every root of `h`, a trigonometric polynomial of degree ≤ 4, in `(−π, π]`: on two charts,
/// `φ = 2·atan t` for `|φ| ≤ π/2` and `φ = π + 2·atan t` for the rest, `|t| ≤ 1` on both, so
/// that neither stretches any part of the circle.
fn trig_roots(h: &impl Fn(f64) -> f64, out: &mut Vec<f64>) {
    let (a0, a, b) = fourier(h);
    let size = a0.abs() + a.iter().chain(&b).map(|c| c.abs()).sum::<f64>();
    if a[1..=4]
        .iter()
        .chain(&b[1..=4])
        .all(|c| c.abs() <= ZERO * size)
    {
        return; // constant in φ: no event
    }
    for (shift, sign) in [(0.0, 1.0), (PI, -1.0)] {
        // h(φ + π) has coefficients (−1)^k a_k, (−1)^k b_k.
        let mut ak = a;
        let mut bk = b;
        for k in 1..8 {
            let s = if k % 2 == 1 { sign } else { 1.0 };
            ak[k] *= s;
            bk[k] *= s;
        }
        let p = half_angle_polynomial(a0, &ak, &bk);
        let mut ts = Vec::new();
        poly::roots(&p, -1.0, 1.0, &mut ts);
        out.extend(ts.into_iter().map(|t| wrap(shift + 2.0 * t.atan())));
    }
}

/// The orientations at which `hand` can hold the object.
pub fn feasible_orientations(hand: &PlanarHand) -> Result<OrientationSet, HandError> {
    hand.validate()?;
    // Angles do not depend on the frame: work in the hand's own (see `frame`).
    let hand = &HandFrame::of(hand).own(hand);
    let tol = hand.tolerance();
    let limited = has_limits(hand)?;
    let circles = moving_circles(hand, tol.length, limited)?;
    let mut events = vec![-PI, PI];
    for (i, x) in circles.iter().enumerate() {
        for y in &circles[i + 1..] {
            if may_change(&[x, y], limited) {
                tangency_events(x, y, &mut events);
            }
        }
    }
    for (i, x) in circles.iter().enumerate() {
        for (j, y) in circles.iter().enumerate().skip(i + 1) {
            for z in circles.iter().skip(j + 1) {
                if may_change(&[x, y, z], limited) {
                    let h = |phi| concurrency(x, y, z, phi);
                    let mut roots = Vec::new();
                    trig_roots(&h, &mut roots);
                    // The roots came through Fourier coefficients and a polynomial; polish
                    // each on H itself.
                    events.extend(roots.into_iter().map(|r| wrap(polish(&h, r))));
                }
            }
        }
    }
    for e in &mut events {
        // Roots found at −π belong at −π; everything stays in [−π, π].
        *e = e.clamp(-PI, PI);
    }
    events.sort_by(f64::total_cmp);
    events.dedup_by(|b, a| (*b - *a).abs() <= EVENT_RESOLUTION);

    // The kernel decides `Region` exactly as the engine does (tests/kernel.rs) and is ten
    // times faster; only where it finds no interior does the engine tell a point from nothing.
    let feasible = |phi: f64| {
        if limited {
            // Every finger was checked above (`moving_parts`): the limits are ones it takes.
            return limited_outcome(hand, phi, &tol).is_ok_and(|o| o != Outcome::Empty);
        }
        let annuli = hand.annuli(phi);
        intersection_area(&annuli, &tol) > 0.0 || classify(&annuli, &tol).0 != Outcome::Empty
    };
    let mut intervals: Vec<[f64; 2]> = Vec::new();
    let push = |a: f64, b: f64, intervals: &mut Vec<[f64; 2]>| match intervals.last_mut() {
        Some(last) if (a - last[1]).abs() <= EVENT_RESOLUTION => last[1] = b,
        _ => intervals.push([a, b]),
    };
    let at_events: Vec<bool> = events.iter().map(|&e| feasible(e)).collect();
    for k in 0..events.len() {
        if at_events[k] {
            push(events[k], events[k], &mut intervals);
        }
        if k + 1 < events.len() && feasible(0.5 * (events[k] + events[k + 1])) {
            push(events[k], events[k + 1], &mut intervals);
        }
    }
    let total = intervals.iter().map(|[a, b]| b - a).sum();
    Ok(OrientationSet {
        intervals,
        total,
        events: events.len(),
    })
}

/// The workspace's area at one orientation of an [`area_profile`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ProfileSample {
    /// The orientation, in degrees: the profile's samples are round numbers of degrees, and
    /// converting them to radians and back would not give them again.
    pub phi_deg: f64,
    /// The area of the constant-orientation workspace there.
    pub area: f64,
}

/// The workspace's area at `n` orientations spread evenly over (−180°, 180°]: the `k`-th
/// (`k = 1..=n`) at `−180° + 360°·k/n`. Each area is the arc engine's, exact (the same as
/// [`crate::constant_orientation`]'s); the samples only say where to look, never whether an
/// orientation is feasible ([`feasible_orientations`] does that without sampling). With joint
/// or contact limits, the areas are those of the workspace within them (for a hand whose
/// limits [`feasible_orientations`] accepts; one it refuses gives areas of 0).
pub fn area_profile(hand: &PlanarHand, n: u32) -> Vec<ProfileSample> {
    let frame = HandFrame::of(hand);
    let own = frame.own(hand);
    let tol = own.tolerance();
    let limited = has_limits(hand).unwrap_or(true);
    (1..=n)
        .map(|k| {
            let phi_deg = -180.0 + 360.0 * f64::from(k) / f64::from(n);
            let phi = phi_deg.to_radians();
            let area = if limited {
                limited_fingers(&own, phi).map_or(0.0, |f| limited_region(&f, &tol).1.area)
            } else {
                classify(&own.annuli(phi), &tol).1.area
            };
            ProfileSample {
                phi_deg,
                area: frame.area(area),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hand::SymmetricHand;

    #[test]
    fn concurrency_is_a_trig_polynomial_of_degree_four() {
        let c = |base: [f64; 2], contact: [f64; 2], radius| MovingCircle {
            finger: 0,
            base: Point::new(base[0], base[1]),
            contact: Point::new(contact[0], contact[1]),
            radius,
        };
        let (x, y, z) = (
            c([0.0, 0.0], [0.3, 0.1], 1.2),
            c([1.0, 0.2], [-0.2, 0.4], 0.9),
            c([0.4, 1.1], [0.1, -0.3], 1.1),
        );
        let h = |phi| concurrency(&x, &y, &z, phi);
        let (a0, a, b) = fourier(&h);
        for k in 5..8 {
            assert!(
                a[k].abs() + b[k].abs() < 1e-12 * (a0.abs() + 1.0),
                "degree {k}"
            );
        }
        // The series reproduces H between the samples.
        for phi in [0.1, 1.7, -2.9] {
            let series: f64 = a0
                + (1..8)
                    .map(|k| a[k] * (k as f64 * phi).cos() + b[k] * (k as f64 * phi).sin())
                    .sum::<f64>();
            assert!((series - h(phi)).abs() < 1e-9 * (a0.abs() + 1.0));
        }
    }

    #[test]
    fn a_symmetric_hand_that_always_works() {
        // Centres circle O at radius ≤ |l3 − L/√3| .. l3 + L/√3; with big links every φ works.
        let h = SymmetricHand {
            base_side: 1.0,
            l1: 1.0,
            l2: 0.9,
            grasp_radius: 0.2,
        }
        .hand()
        .expect("valid");
        let set = feasible_orientations(&h).expect("valid");
        assert_eq!(set.intervals.len(), 1, "{:?}", set.intervals);
        assert!((set.total - TAU).abs() < 1e-9);
    }
}
