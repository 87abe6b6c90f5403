//! Type II singularity loci at one orientation: where the forces the actuated fingers transmit
//! leave the object a freedom, traced per working mode and certified by interval bounds.
//!
//! # What is traced
//!
//! With the object at `P` (orientation φ fixed), finger `i`'s contact is `B = P + R(φ)p` and its
//! elbow `A` one of the two inverse-kinematics solutions (the working mode, `θ2`'s sign). Each
//! finger transmits, actuators locked, one force along a line ([`Actuated::Base`]: through `A`
//! and `B`; [`Actuated::Elbow`]: through `E` and `B`) or two through `B`
//! ([`Actuated::Both`]). A force along direction `f` through a point `Q` is the planar wrench
//! `(f_x, f_y, Q × f)`; with three actuators the mechanism is singular where the 3×3 matrix of
//! those rows is singular ([`singularity_value`], its determinant `g(P)`): three lines
//! concurrent, or parallel.
//!
//! # How, and what is certified
//!
//! The region's bounding box is covered by a square of [`GRID`]² cells (the resolution: its
//! side over [`GRID`]). A quadtree over it drops every node where some finger certainly cannot
//! reach, or where an interval bound of `g` over the node excludes zero ([`Interval`]: `g`
//! evaluated in interval arithmetic, ends widened for rounding); only the cells left are
//! examined. In a cell whose corners' values change sign the curve is drawn by marching
//! squares (a saddle decided by the centre), each vertex found by bisection along the cell's
//! edge to [`VERTEX`] of the hand's size (so within that of a zero of `g`). A cell left whose
//! corners agree could still hold a small closed branch, or a branch entering and leaving
//! through one edge: it is cleared by its bound or by monotonicity (`monotone_clears`), else
//! examined again in [`REFINE`] levels of sub-cells, and counted `unresolved` if a sub-cell
//! still cannot be cleared. A cell with a corner outside the mode's workspace is not drawn
//! (the curves are followed to the edge, `follow.rs`). One wholly outside the workspace as the
//! arc engine traces it (every corner outside, no boundary arc near: [`meets_region`]) is
//! cleared; with joint limits, which the bounds of `g` do not see, most are. Any other is
//! cleared, or shown to hold only a
//! drawn curve, in the joints' coordinates of the finger whose reach crosses it (`edge.rs`);
//! one not is counted `edge`, or `edge_traced` where a followed curve passes through it (drawn
//! but not certified to hold that curve alone). So every zero of `g` in the region lies in a traced cell certified to
//! hold only the curve drawn, or in a counted one; a branch drawn nowhere lies within one group
//! of counted cells ([`ModeLoci::missed_extent`]).

use handsynth_workspace::limits::{LimitCircle, LimitedFinger, limit_circle_ref, limited_fingers};
use handsynth_workspace::{Arc, ArcRegion, PlanarHand, Point, Tolerance};
use rayon::prelude::*;
use serde::Serialize;
use std::collections::HashMap;
use std::f64::consts::TAU;

use crate::ball::Ball;
use crate::certify::{
    Field, Gradient, crossing_is_simple, monotone_clears, root, zeros_on_lattice,
};
use crate::edge::{self, EdgeZeros, edge_clears, edge_zeros};
use crate::follow::follow_to_edge;
use crate::free::mode_region;
use crate::interval::{Forward, Interval, Num, Second, Slope};
use crate::scheme::{Actuated, ActuationError, Scheme};

/// Cells along each side of the square traced over the region's box, by default (a power of
/// two: the quadtree halves it).
pub const GRID: usize = 256;

/// How close to the curve a vertex is put, as a fraction of the hand's size: below the
/// issue's 1e-9.
pub const VERTEX: f64 = 1e-10;

/// Levels of sub-cells (each a quarter of its parent) in which a cell that its bound and
/// monotonicity could not clear, and whose corners agree, is examined again (ARCHITECTURE.md,
/// "Actuation and singularities": with monotonicity, about 750 cells a mode of the report's hand
/// became 1 to 4 at three levels, and with five, none to 2 a mode of all those left; each level
/// costs only where the one before failed).
pub const REFINE: usize = 5;

/// A working mode: `θ2`'s sign for each finger, `1` where positive, `−1` where negative.
pub type Mode = Vec<i8>;

/// Every working mode of `fingers` fingers, finger 1's sign varying slowest, `1` before `−1`.
pub fn modes(fingers: usize) -> Vec<Mode> {
    (0..1usize << fingers)
        .map(|k| {
            (0..fingers)
                .map(|i| {
                    if k >> (fingers - 1 - i) & 1 == 0 {
                        1
                    } else {
                        -1
                    }
                })
                .collect()
        })
        .collect()
}

/// The loci of one working mode.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ModeLoci {
    /// The mode: `θ2`'s sign, finger by finger.
    pub mode: Mode,
    /// The curves, each a polyline (closed when its last point is its first).
    pub curves: Vec<Vec<Point>>,
    /// Cells of the grid in which a zero of `g` could not be ruled out nor traced.
    pub unresolved: usize,
    /// Those cells, `[x_min, y_min, x_max, y_max]` (for the singularity-free area's bound).
    #[serde(skip)]
    pub uncertain: Vec<[f64; 4]>,
    /// Cells across the mode's workspace's edge (a corner outside it) in which a zero of `g`
    /// could not be ruled out, nor shown to lie on a drawn curve (in the crossing finger's
    /// joints' coordinates, `edge.rs`): the traced curves are followed into them
    /// (`follow.rs`), but a branch lying wholly within them could be missed. (Interval bounds in
    /// the position cannot clear them: at a stretched or folded finger the elbow's `√h²` has an
    /// unbounded derivative.)
    pub edge: usize,
    /// Those cells, as [`ModeLoci::uncertain`].
    #[serde(skip)]
    pub edge_cells: Vec<[f64; 4]>,
    /// Cells across the edge that a traced curve passes through: drawn, as a crossed cell is,
    /// but not certified in the joints' coordinates to hold that curve alone (a second branch
    /// within them could be missed), and not counted in [`edge`](Self::edge).
    pub edge_traced: usize,
    /// Those cells, as [`ModeLoci::uncertain`].
    #[serde(skip)]
    pub edge_traced_cells: Vec<[f64; 4]>,
    /// How far a branch of the locus that is drawn nowhere could extend: the greatest extent
    /// (its box's diagonal) of a group of counted cells (`unresolved`, `edge`, `edge_traced`)
    /// joined by sides or corners, in the hand's lengths; 0 if there are none. Such a branch
    /// avoids every cleared cell and every certified traced one, so it lies within one group.
    pub missed_extent: f64,
    /// `g` vanishes wherever the mode's workspace was sampled, to within rounding: the
    /// mechanism is singular everywhere at this orientation (an architecture singularity, such
    /// as the symmetric hand's three elbow-driven lines, all through one point at `φ = 0`), and
    /// no curves are traced.
    pub everywhere: bool,
}

/// The Type II loci of a hand at one orientation.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Loci {
    /// The actuation.
    pub scheme: Scheme,
    /// More actuators than the mobility: no curves are traced (see [`Scheme::redundant`]).
    pub redundant: bool,
    /// The side of a grid cell: every zero of `g` lies in a traced cell or a counted one
    /// ([`ModeLoci::unresolved`], [`ModeLoci::edge`]).
    pub resolution: f64,
    /// One entry a working mode, in [`modes`] order (none for a redundant scheme).
    pub modes: Vec<ModeLoci>,
}

/// One finger at the orientation: its geometry, limits and actuation.
pub(crate) struct Leg {
    pub(crate) finger: LimitedFinger,
    pub(crate) actuated: Actuated,
}

/// A point whose coordinates are numbers of kind `T`.
#[derive(Clone, Copy)]
pub(crate) struct P2<T> {
    pub(crate) x: T,
    pub(crate) y: T,
}

impl<T: Num> P2<T> {
    pub(crate) fn at(p: Point) -> P2<T> {
        P2 {
            x: T::constant(p.x),
            y: T::constant(p.y),
        }
    }
    fn minus(self, o: P2<T>) -> P2<T> {
        P2 {
            x: self.x - o.x,
            y: self.y - o.y,
        }
    }
    /// `self − p` for a constant point.
    fn less(self, p: Point) -> P2<T> {
        P2 {
            x: self.x.shift(-p.x),
            y: self.y.shift(-p.y),
        }
    }
}

impl Leg {
    /// Whether the finger has a joint or contact limit.
    pub(crate) fn limited(&self) -> bool {
        let l = &self.finger.limits;
        l.theta1.is_some() || l.theta2.is_some() || l.psi.is_some()
    }

    /// The elbow for the tip at `b` in `mode` (`1`: `θ2 > 0`); `None` if the tip certainly
    /// cannot reach `b`.
    pub(crate) fn elbow<T: Num>(&self, b: P2<T>, mode: i8) -> Option<P2<T>> {
        let f = &self.finger;
        let (l1, l2) = (f.l1, f.l2);
        let w = b.less(f.base);
        let d2 = w.x * w.x + w.y * w.y;
        if d2.outside((l1 - l2) * (l1 - l2), (l1 + l2) * (l1 + l2)) {
            return None;
        }
        // `A = E + k·w ∓ h·w⊥`, `|A − E| = l1`; `θ2 > 0` is `(A − E) × (B − A) > 0`, which is
        // the minus sign.
        // In `t = 1/d²`, each written with `t` once (interval arithmetic overestimates every
        // repeated operand): `k = ½ + (c/2)·t` with `c = l1² − l2²`, and
        // `h² = l1²·t − k² = α(t − t0)² + β`, a parabola in `t`.
        let t = d2.recip();
        let c = l1 * l1 - l2 * l2;
        let k = t.scale(0.5 * c).shift(0.5);
        let h2 = if c == 0.0 {
            t.scale(l1 * l1).shift(-0.25)
        } else {
            let alpha = -0.25 * c * c;
            let t0 = (l1 * l1 - 0.5 * c) / (0.5 * c * c);
            let beta = -0.25 + (l1 * l1 - 0.5 * c).powi(2) / (c * c);
            t.shift(-t0).square().scale(alpha).shift(beta)
        };
        let h = h2.sqrt().scale(-f64::from(mode));
        Some(P2 {
            x: T::dot([(w.x, k), (-w.y, h)]).shift(f.base.x),
            y: T::dot([(w.y, k), (w.x, h)]).shift(f.base.y),
        })
    }
}

/// Every finger's rows with the object at `(x, y)` in `mode`, moments about `origin`, each
/// given to `push`; `None` where some finger certainly does not reach. (The determinant does
/// not depend on the point moments are taken about — moving it adds multiples of the force
/// columns to the moment column — so a bound may take them where they are smallest.)
fn rows<T: Num>(
    legs: &[Leg],
    x: T,
    y: T,
    mode: &[i8],
    origin: Point,
    push: &mut impl FnMut([T; 3]),
) -> Option<()> {
    rows_with(legs, x, y, mode, origin, None, push)
}

/// [`rows`], finger `k`'s elbow given where `known` is `Some((k, elbow))` (computed from its
/// joints' angles, `edge.rs`) rather than by inverse kinematics.
pub(crate) fn rows_with<T: Num>(
    legs: &[Leg],
    x: T,
    y: T,
    mode: &[i8],
    origin: Point,
    known: Option<(usize, P2<T>)>,
    push: &mut impl FnMut([T; 3]),
) -> Option<()> {
    // The wrench of a force along `f` through `q`: `(f_x, f_y, (q − origin) × f)`.
    let line = |q: P2<T>, f: P2<T>| {
        let r = q.less(origin);
        [f.x, f.y, T::dot([(r.x, f.y), (-r.y, f.x)])]
    };
    let zero = T::constant(0.0);
    let one = T::constant(1.0);
    for (i, (leg, &s)) in legs.iter().zip(mode).enumerate() {
        let off = leg.finger.offset;
        let b = P2 {
            x: x.shift(off.x),
            y: y.shift(off.y),
        };
        let a = match known {
            Some((k, elbow)) if k == i => elbow,
            _ => leg.elbow(b, s)?,
        };
        match leg.actuated {
            Actuated::None => {}
            Actuated::Base => push(line(a, b.minus(a))),
            Actuated::Elbow => {
                // Through the base, a constant point: its moment arm needs no products.
                let f = b.less(leg.finger.base);
                let r = leg.finger.base - origin;
                push([f.x, f.y, f.y.scale(r.x) - f.x.scale(r.y)]);
            }
            Actuated::Both => {
                let r = b.less(origin);
                push([one, zero, -r.y]);
                push([zero, one, r.x]);
            }
        }
    }
    Some(())
}

/// `g` at `(x, y)`: the determinant of the three rows (the scheme has three actuators), moments
/// about `origin`.
pub(crate) fn g<T: Num>(legs: &[Leg], x: T, y: T, mode: &[i8], origin: Point) -> Option<T> {
    g_with(legs, x, y, mode, origin, None)
}

/// [`g`], finger `k`'s elbow given (see [`rows_with`]).
pub(crate) fn g_with<T: Num>(
    legs: &[Leg],
    x: T,
    y: T,
    mode: &[i8],
    origin: Point,
    known: Option<(usize, P2<T>)>,
) -> Option<T> {
    let zero = T::constant(0.0);
    let mut m = [[zero; 3]; 3];
    let mut n = 0;
    rows_with(legs, x, y, mode, origin, known, &mut |r| {
        if n < 3 {
            m[n] = r;
        }
        n += 1;
    })?;
    Some(determinant(m))
}

/// The determinant of three rows.
fn determinant<T: Num>([a, b, c]: [[T; 3]; 3]) -> T {
    let minor = |p: T, q: T, r: T, s: T| T::dot([(p, q), (-r, s)]);
    T::dot([
        (a[0], minor(b[1], c[2], b[2], c[1])),
        (-a[1], minor(b[0], c[2], b[2], c[0])),
        (a[2], minor(b[0], c[1], b[1], c[0])),
    ])
}

/// The wrenches finger by finger (`(f_x, f_y, Q × f)`, a row a driven joint) with the object at
/// `p`, in `mode`; `None` where some finger does not reach.
pub fn wrench_rows(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
    p: Point,
    mode: &[i8],
) -> Option<Vec<[f64; 3]>> {
    let legs = legs(hand, phi, scheme).ok()?;
    let mut out = Vec::new();
    rows(&legs, p.x, p.y, mode, Point::new(0.0, 0.0), &mut |r| {
        out.push(r)
    })?;
    Some(out)
}

/// `g(P)`: the determinant of the three transmitted wrenches with the object at `p` in
/// `mode` (zero on the loci); `None` where some finger does not reach, or the scheme has
/// other than three actuators.
pub fn singularity_value(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
    p: Point,
    mode: &[i8],
) -> Option<f64> {
    let legs = legs(hand, phi, scheme).ok()?;
    (scheme.actuators() == 3).then_some(())?;
    value(&legs, p, mode)
}

pub(crate) fn value(legs: &[Leg], p: Point, mode: &[i8]) -> Option<f64> {
    g(legs, p.x, p.y, mode, Point::new(0.0, 0.0))
}

/// `g` at the centre of the box `x × y`, in intervals, moments about it.
fn centre_value(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> Option<Interval> {
    let (cx, cy) = (0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi));
    point_value(legs, cx, cy, mode)
}

/// Whether `g` at `p` is certainly of the sign `positive` (its enclosure there excludes zero).
fn sign_is(legs: &[Leg], p: Point, mode: &[i8], positive: bool) -> bool {
    point_value(legs, p.x, p.y, mode)
        .is_some_and(|v| if positive { v.lo > 0.0 } else { v.hi < 0.0 })
}

/// Whether the signs of `g` at the corners of cell `(i, j)`, `corner` (taken in floating point,
/// as marching squares takes them), are certain.
fn corners_certain(
    legs: &[Leg],
    square: &Square,
    (i, j): (usize, usize),
    mode: &[i8],
    corner: [f64; 4],
) -> bool {
    [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
        .iter()
        .zip(corner)
        .all(|(&(a, b), v)| sign_is(legs, square.corner(a, b), mode, v > 0.0))
}

/// An enclosure of `g` at `(x, y)`, moments about it: in [`Ball`]s (a point's rounding bounded
/// for a third of intervals' work).
pub(crate) fn point_value(legs: &[Leg], x: f64, y: f64, mode: &[i8]) -> Option<Interval> {
    g(
        legs,
        Ball::constant(x),
        Ball::constant(y),
        mode,
        Point::new(x, y),
    )
    .map(Ball::hull)
}

/// Whether `g` certainly has no zero in `x × y`, from `gradient`, an enclosure of its gradient
/// over a box holding this one (moments about that box's centre: the determinant does not
/// depend on the point moments are taken about, so the value may be taken about any), and
/// `at_centre`, [`centre_value`].
fn clears_with(x: Interval, y: Interval, (dx, dy): Gradient, at_centre: Option<Interval>) -> bool {
    let Some(at_centre) = at_centre else {
        return false;
    };
    let (cx, cy) = (0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi));
    let bound = at_centre + dx * (x - Interval::point(cx)) + dy * (y - Interval::point(cy));
    !bound.holds_zero()
}

/// How [`bound_with_gradient`] starts.
#[derive(Clone, Copy)]
enum Start {
    /// With the plain interval bound (cheap, and enough far from the loci).
    Plain,
    /// With the gradient at once (near the loci, where the plain bound never suffices; its
    /// value is the plain bound anyway), [`centre_value`] given.
    Gradient(Option<Interval>),
}

/// [`bound`], with the gradient's enclosure it used (none where the plain bound sufficed).
fn bound_with_gradient(
    legs: &[Leg],
    x: Interval,
    y: Interval,
    mode: &[i8],
    start: Start,
) -> Option<(Interval, Option<Gradient>)> {
    let (cx, cy) = (0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi));
    let origin = Point::new(cx, cy);
    let known = match start {
        Start::Plain => {
            let plain = g(legs, x, y, mode, origin)?;
            if !plain.holds_zero() {
                return Some((plain, None));
            }
            None
        }
        Start::Gradient(at_centre) => at_centre,
    };
    let slope = slope_over(legs, x, y, mode)?;
    let gradient = Some((slope.dx, slope.dy));
    let Some(at_centre) = known.or_else(|| centre_value(legs, x, y, mode)) else {
        return Some((slope.value, gradient));
    };
    let centred =
        at_centre + slope.dx * (x - Interval::point(cx)) + slope.dy * (y - Interval::point(cy));
    Some((centred.meet(slope.value), gradient))
}

/// `g` with its gradient's enclosure over the box `x × y`, moments about its centre; `None`
/// where some finger certainly reaches no point.
fn slope_over(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> Option<Slope> {
    let origin = Point::new(0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi));
    let (sx, sy) = Slope::variables(x, y);
    g(legs, sx, sy, mode, origin)
}

/// An enclosure of `g`'s gradient over the box `x × y` by the mean value: the gradient at the
/// centre `c` (in [`Ball`]s) plus the Hessian's enclosure over the box ([`Second`]) times the
/// offsets from `c`, `∇g(p) ∈ ∇g(c) + H(box)·(p − c)` (the segment from `c` to `p` lies in the
/// box), met with the gradient's own enclosure there. Its excess over the gradient's true range
/// shrinks as the box's square, the plain enclosure's as the box: near the loci the plain one
/// over a cell is ten to thirty times that range (the determinant's terms cancel), this one a
/// few times (the report's
/// hand at 20°: it shows the one curve in 90 % of the crossed cells the plain one leaves, for
/// the work of about six slope evaluations).
pub(crate) fn mean_value_gradient(
    legs: &[Leg],
    x: Interval,
    y: Interval,
    mode: &[i8],
) -> Option<Gradient> {
    let (cx, cy) = (0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi));
    let origin = Point::new(cx, cy);
    let (bx, by) = Forward::<Ball>::variables(Ball::constant(cx), Ball::constant(cy));
    let at = g(legs, bx, by, mode, origin)?;
    let (hx, hy) = Second::variables(x, y);
    let h = g(legs, hx, hy, mode, origin)?;
    let (ox, oy) = (x - Interval::point(cx), y - Interval::point(cy));
    let du = at.dx.hull() + h.dxx * ox + h.dxy * oy;
    let dv = at.dy.hull() + h.dxy * ox + h.dyy * oy;
    Some((du.meet(h.dx), dv.meet(h.dy)))
}

/// The enclosure of `g`'s gradient over the box `x × y` alone (no value bound).
fn gradient_over(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> Option<Gradient> {
    slope_over(legs, x, y, mode).map(|d| (d.dx, d.dy))
}

/// `g` over the object's position, in one mode, for the certificates of `certify.rs`.
pub(crate) struct Plane<'a> {
    pub(crate) legs: &'a [Leg],
    pub(crate) mode: &'a [i8],
}

impl Field for Plane<'_> {
    fn at_point(&self, u: f64, v: f64) -> Option<Interval> {
        point_value(self.legs, u, v, self.mode)
    }
    fn bound(&self, u: Interval, v: Interval) -> Option<(Interval, Option<Gradient>)> {
        bound_with_gradient(self.legs, u, v, self.mode, Start::Plain)
    }
    fn gradient(&self, u: Interval, v: Interval) -> Option<Gradient> {
        gradient_over(self.legs, u, v, self.mode)
    }
}

/// Whether the zero set in crossed cell `(i, j)` (corners `corner`) is one curve between the
/// two sign changes on its boundary, shown on sub-cells ([`zeros_on_lattice`]): the cell's
/// boundary changing sign twice, the graph is one path and any number of closed curves, and
/// it is the one curve drawn exactly when it is connected.
fn simple_in_sub_cells(
    legs: &[Leg],
    square: &Square,
    (i, j): (usize, usize),
    mode: &[i8],
    corner: [f64; 4],
) -> bool {
    let (lo, hi) = (square.corner(i, j), square.corner(i + 1, j + 1));
    zeros_on_lattice(&Plane { legs, mode }, [lo.x, hi.x], [lo.y, hi.y], corner)
        .is_some_and(|z| z.ends == 2 && z.connected)
}

/// A bound of `g` over the box `x × y`: the centred form (the value at the centre, in
/// intervals, plus the gradient's bound over the box times the box's offsets from it),
/// narrowed by the plain interval bound; `None` where some finger certainly reaches no point.
pub(crate) fn bound(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> Option<Interval> {
    bound_with_gradient(legs, x, y, mode, Start::Plain).map(|(g, _)| g)
}

pub(crate) fn legs(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
) -> Result<Vec<Leg>, ActuationError> {
    let n = hand.fingers.len();
    if scheme.fingers.len() != n {
        return Err(ActuationError::FingerCount {
            given: scheme.fingers.len(),
            fingers: n,
        });
    }
    if let Some((i, f)) = hand
        .fingers
        .iter()
        .enumerate()
        .find(|(_, f)| f.links.len() != 2)
    {
        return Err(ActuationError::Links {
            finger: i + 1,
            links: f.links.len(),
        });
    }
    let fingers = limited_fingers(hand, phi).map_err(|e| ActuationError::Hand(e.to_string()))?;
    Ok(fingers
        .into_iter()
        .zip(&scheme.fingers)
        .map(|(finger, &actuated)| Leg { finger, actuated })
        .collect())
}

/// The Type II loci of `hand` at orientation `phi` (radians) under `scheme`, over `bbox`
/// (`[x_min, y_min, x_max, y_max]`, the workspace's box; `None`: the workspace is empty, and so
/// are the loci), every working mode (or those of `only`), on a square of `grid`² cells
/// (`grid` rounded up to a power of two; [`GRID`] by default).
pub fn trace_loci(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
    bbox: Option<[f64; 4]>,
    grid: usize,
    only: Option<&[Mode]>,
) -> Result<Loci, ActuationError> {
    let grid = grid.max(2).next_power_of_two();
    scheme.check()?;
    let n = hand.fingers.len();
    if n > 6 {
        return Err(ActuationError::TooManyFingers { fingers: n });
    }
    let legs = legs(hand, phi, scheme)?;
    let tol = hand.tolerance();
    let square = bbox.map(|b| Square::over(b, grid));
    let redundant = scheme.redundant();
    let wanted = only.map_or_else(|| modes(n), <[Mode]>::to_vec);
    let modes = match (&square, redundant) {
        // The modes on all cores.
        (Some(sq), false) => wanted
            .into_par_iter()
            .map(|m| trace_mode(&legs, sq, m, &tol))
            .collect(),
        (None, false) => wanted
            .into_iter()
            .map(|mode| ModeLoci {
                mode,
                curves: Vec::new(),
                unresolved: 0,
                uncertain: Vec::new(),
                edge: 0,
                edge_cells: Vec::new(),
                edge_traced: 0,
                edge_traced_cells: Vec::new(),
                missed_extent: 0.0,
                everywhere: false,
            })
            .collect(),
        (_, true) => Vec::new(),
    };
    Ok(Loci {
        scheme: scheme.clone(),
        redundant,
        resolution: square.map_or(0.0, |s| s.cell),
        modes,
    })
}

/// The square of [`GRID`]² cells over a box.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Square {
    x0: f64,
    y0: f64,
    pub(crate) cell: f64,
    grid: usize,
}

impl Square {
    /// Cells a side.
    #[cfg(test)]
    pub(crate) fn grid(&self) -> usize {
        self.grid
    }

    pub(crate) fn over([x0, y0, x1, y1]: [f64; 4], grid: usize) -> Square {
        // A little larger than the box, so that its edges are inside cells, not on their sides.
        let side = (x1 - x0).max(y1 - y0) * (1.0 + 4.0 / grid as f64);
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        Square {
            x0: cx - 0.5 * side,
            y0: cy - 0.5 * side,
            cell: side / grid as f64,
            grid,
        }
    }

    /// The cell holding `p` (the cells both sides of a shared side, where `p` lies on it, are
    /// told apart by rounding), if in the square.
    pub(crate) fn cell_of(&self, p: Point) -> Option<(usize, usize)> {
        let (i, j) = ((p.x - self.x0) / self.cell, (p.y - self.y0) / self.cell);
        let g = self.grid as f64;
        ((0.0..g).contains(&i) && (0.0..g).contains(&j)).then_some((i as usize, j as usize))
    }

    pub(crate) fn corner(&self, i: usize, j: usize) -> Point {
        Point::new(
            self.x0 + i as f64 * self.cell,
            self.y0 + j as f64 * self.cell,
        )
    }

    /// The box of `size` cells from corner `(i, j)`, as intervals: exactly between the points
    /// [`corner`](Self::corner) gives (and, for fractions of a cell, `corner(0, 0)` plus them
    /// times the cell), so that the sides a certificate bounds pass through the points whose
    /// signs it takes. (Rounding is monotone, so a node's box holds its children's.)
    pub(crate) fn cells(&self, i: f64, j: f64, size: f64) -> (Interval, Interval) {
        let at = |origin: f64, k: f64| origin + k * self.cell;
        (
            Interval {
                lo: at(self.x0, i),
                hi: at(self.x0, i + size),
            },
            Interval {
                lo: at(self.y0, j),
                hi: at(self.y0, j + size),
            },
        )
    }
}

/// Whether the object at `p` is in `mode`'s workspace: every finger reaches it in its mode,
/// within its limits.
pub(crate) fn in_mode(legs: &[Leg], p: Point, mode: &[i8]) -> bool {
    legs.iter()
        .zip(mode)
        .all(|(leg, &s)| leg.finger.reaches_in_mode(p, s))
}

/// The loci of one mode over `square`.
fn trace_mode(legs: &[Leg], square: &Square, mode: Mode, tol: &Tolerance) -> ModeLoci {
    let scale = tol.scale;
    if singular_everywhere(legs, square, &mode) {
        return ModeLoci {
            mode,
            curves: Vec::new(),
            unresolved: 0,
            uncertain: Vec::new(),
            edge: 0,
            edge_cells: Vec::new(),
            edge_traced: 0,
            edge_traced_cells: Vec::new(),
            missed_extent: 0.0,
            everywhere: true,
        };
    }
    // The mode's workspace as the arc engine traces it: a cell whose corners are all outside
    // it and which no boundary arc of it comes near holds no point of it.
    let region = mode_region(legs, &mode, tol);
    // Cells a quadtree cannot clear, its larger nodes on all cores.
    let mut leaves = Vec::new();
    quadtree(legs, square, &mode, (0, 0, square.grid), None, &mut leaves);
    // The corners' values, every leaf's, on all cores: infinite outside the mode's workspace.
    let side = square.grid + 1;
    let mut needed: Vec<usize> = leaves
        .iter()
        .flat_map(|&(i, j, _)| {
            let k = j * side + i;
            [k, k + 1, k + side, k + side + 1]
        })
        .collect();
    needed.sort_unstable();
    needed.dedup();
    let values: Vec<f64> = needed
        .par_iter()
        .map(|&k| {
            let p = square.corner(k % side, k / side);
            if in_mode(legs, p, &mode) {
                value(legs, p, &mode).unwrap_or(f64::INFINITY)
            } else {
                f64::INFINITY
            }
        })
        .collect();
    let mut corners = vec![f64::INFINITY; side * side];
    for (&k, v) in needed.iter().zip(values) {
        corners[k] = v;
    }
    let at = |i: usize, j: usize| corners[j * side + i];
    // Each leaf's verdict, on all cores.
    let verdicts: Vec<Verdict> = leaves
        .par_iter()
        .map(|&(i, j, parent)| {
            let g = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            let (x, y) = square.cells(i as f64, j as f64, 1.0);
            if g.iter().all(|v| v.is_infinite()) && !meets_region(&region, x, y, tol) {
                // Wholly outside the mode's workspace: no point of the loci there.
                return Verdict::Clear;
            }
            if g.iter().any(|v| v.is_infinite()) {
                // Across the mode's workspace's edge: cleared only by a bound over the whole cell
                // (the part outside does not matter, but intervals cannot leave it out).
                let at_centre = centre_value(legs, x, y, &mode);
                // (Those left are tried in the joints' coordinates once the curves are traced,
                // below: a cell a curve passes through needs no such bound.)
                let (cx, cy) = (0.5 * (x.lo + x.hi), 0.5 * (y.lo + y.hi));
                let clear = parent.is_some_and(|p| clears_with(x, y, p, at_centre))
                    || self::g(legs, x, y, &mode, Point::new(cx, cy))
                        .is_none_or(|v| !v.holds_zero());
                return if clear { Verdict::Clear } else { Verdict::Edge };
            }
            if (0..4).any(|k| (g[k] > 0.0) != (g[(k + 1) % 4] > 0.0)) {
                // Drawn; counted unresolved too unless its zero set is shown to be the one curve
                // drawn: by the enclosing node's gradient, the cell's own, or the cell's own
                // by the mean value (its Hessian's bound: tighter, and dearer), else on
                // sub-cells. (The corners' signs, taken in floating point, made certain where
                // a certificate uses them.)
                let simple_with =
                    |d: Gradient| crossing_is_simple(&Plane { legs, mode: &mode }, x, y, d, g);
                let simple = ((parent.is_some_and(simple_with)
                    || gradient_over(legs, x, y, &mode).is_some_and(simple_with)
                    || mean_value_gradient(legs, x, y, &mode).is_some_and(simple_with))
                    && corners_certain(legs, square, (i, j), &mode, g))
                    || simple_in_sub_cells(legs, square, (i, j), &mode, g);
                return if simple {
                    Verdict::Crossed
                } else {
                    Verdict::CrossedUncertain
                };
            }
            let at_centre = centre_value(legs, x, y, &mode);
            // Monotonicity needs the corners' one sign certain.
            let monotone = |p: Gradient| {
                monotone_clears(&Plane { legs, mode: &mode }, x, y, p)
                    && corners_certain(legs, square, (i, j), &mode, g)
            };
            if parent.is_some_and(|p| clears_with(x, y, p, at_centre) || monotone(p)) {
                return Verdict::Clear;
            }
            let clear = match bound_with_gradient(legs, x, y, &mode, Start::Gradient(at_centre)) {
                None => true,
                Some((g, _)) if !g.holds_zero() => true,
                Some((_, own)) => {
                    own.is_some_and(monotone)
                        || cleared(legs, square, (i, j), &mode, g[0] > 0.0, own.or(parent))
                }
            };
            if clear {
                Verdict::Clear
            } else {
                Verdict::Uncertain
            }
        })
        .collect();
    let close = VERTEX * scale;
    // The cell edges a curve crosses (each once: id, ends, g at the first) and the pairs of
    // them each crossed cell joins, in the leaves' order.
    let mut wanted: Vec<Crossed> = Vec::new();
    let mut wanted_ids: std::collections::HashSet<usize> = std::collections::HashSet::new();
    let mut joined: Vec<(usize, usize)> = Vec::new();
    let mut uncertain = Vec::new();
    // Every counted cell's indices, for the extent a missed branch could have.
    let mut counted: Vec<(usize, usize)> = Vec::new();
    let mut edge = Vec::new();
    for (&(i, j, _), verdict) in leaves.iter().zip(&verdicts) {
        let (x, y) = square.cells(i as f64, j as f64, 1.0);
        match verdict {
            Verdict::Clear => continue,
            Verdict::Uncertain => {
                uncertain.push([x.lo, y.lo, x.hi, y.hi]);
                counted.push((i, j));
                continue;
            }
            Verdict::Edge => {
                edge.push((i, j));
                continue;
            }
            Verdict::Crossed => {}
            Verdict::CrossedUncertain => {
                uncertain.push([x.lo, y.lo, x.hi, y.hi]);
                counted.push((i, j));
            }
        }
        let g = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
        let corner = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
        // Edges: bottom, right, top, left, each from corner k to k + 1.
        let id = |k: usize| {
            let ((a, b), (c, d)) = (corner[k], corner[(k + 1) % 4]);
            let (lo, horizontal) = if b == d {
                ((a.min(c), b), true)
            } else {
                ((a, b.min(d)), false)
            };
            2 * (lo.1 * side + lo.0) + usize::from(!horizontal)
        };
        let changes: Vec<usize> = (0..4)
            .filter(|&k| (g[k] > 0.0) != (g[(k + 1) % 4] > 0.0))
            .collect();
        for &k in &changes {
            if wanted_ids.insert(id(k)) {
                wanted.push((id(k), corner[k], corner[(k + 1) % 4], g[k]));
            }
        }
        let pairs: Vec<(usize, usize)> = match changes.as_slice() {
            [a, b] => vec![(*a, *b)],
            [a, b, c, d] => {
                // A saddle: the centre's sign says which corners are joined.
                let centre = square.corner(i, j) + Point::new(0.5, 0.5) * square.cell;
                let gc = value(legs, centre, &mode).unwrap_or(0.0);
                if (gc > 0.0) == (g[0] > 0.0) {
                    vec![(*a, *b), (*c, *d)]
                } else {
                    vec![(*d, *a), (*b, *c)]
                }
            }
            _ => Vec::new(),
        };
        joined.extend(pairs.into_iter().map(|(a, b)| (id(a), id(b))));
    }
    // Every crossing bisected, on all cores; a segment kept where both its ends were found.
    let found: Vec<Option<Point>> = wanted
        .par_iter()
        .map(|&(_, a, b, ga)| {
            zero_between(
                legs,
                square.corner(a.0, a.1),
                square.corner(b.0, b.1),
                ga,
                &mode,
                close,
            )
        })
        .collect();
    let crossings: HashMap<usize, Option<Point>> = wanted.iter().map(|w| w.0).zip(found).collect();
    let segments: Vec<(usize, usize)> = joined
        .into_iter()
        .filter(|(a, b)| crossings[a].is_some() && crossings[b].is_some())
        .collect();
    let chained = chain(&segments, &crossings);
    let curves = follow_to_edge(legs, &mode, chained, square.cell, close);
    // An edge cell a traced curve passes through (a vertex in it: the followed curves step half
    // a cell) is drawn, as a crossed cell is; the others are bounded in the joints' coordinates
    // of the finger whose reach crosses them (`edge.rs`), on all cores, and counted if that
    // fails.
    let traced: std::collections::HashSet<(usize, usize)> = curves
        .iter()
        .flatten()
        .filter_map(|&p| square.cell_of(p))
        .collect();
    let box_of = |(i, j): (usize, usize)| {
        let (x, y) = square.cells(i as f64, j as f64, 1.0);
        [x.lo, y.lo, x.hi, y.hi]
    };
    // Each is seen in the joints' coordinates of the finger whose reach crosses it (`edge.rs`):
    // clear, or every zero in it on one curve. A cell of one curve holds no branch drawn
    // nowhere where a drawn vertex's pose lies well inside its box of joints' coordinates; the
    // others are counted, as `edge_traced` where a curve is drawn through them, as `edge`
    // where not.
    let vertices: Vec<Point> = curves.iter().flatten().copied().collect();
    let limited = legs.iter().any(Leg::limited);
    let boundary = region.merged_arcs();
    let (drawn_across, edge): (Vec<_>, Vec<_>) = edge
        .into_par_iter()
        .filter(|&(i, j)| {
            let (x, y) = square.cells(i as f64, j as f64, 1.0);
            if !traced.contains(&(i, j)) && edge_clears(legs, x, y, &mode) {
                return false;
            }
            match edge_zeros(legs, x, y, &mode) {
                EdgeZeros::Clear => false,
                EdgeZeros::Unknown => true,
                EdgeZeros::Smooth => {
                    !(clears_across_a_limit(legs, square, (i, j), &mode)
                        || traced.contains(&(i, j))
                            && one_piece_across_a_limit(
                                legs,
                                square,
                                (i, j),
                                &mode,
                                &boundary,
                                &vertices,
                                tol,
                            ))
                }
                // With limits, a curve connected in the box could leave the workspace through
                // a limit and come back in: one curve counts only where no limit's edge is near.
                one @ EdgeZeros::OneCurve { hull, .. } => {
                    !((!limited || limits_away(&region, hull, tol))
                        && vertices
                            .iter()
                            .any(|&p| one.holds_pose(legs, &mode, p, close)))
                }
            }
        })
        .partition(|c| traced.contains(c));
    counted.extend(&drawn_across);
    let edge_traced_cells: Vec<[f64; 4]> = drawn_across.into_iter().map(box_of).collect();
    counted.extend(&edge);
    let missed_extent = widest_group(&counted) * square.cell;
    let edge: Vec<[f64; 4]> = edge.into_iter().map(box_of).collect();
    ModeLoci {
        mode,
        curves,
        unresolved: uncertain.len(),
        uncertain,
        edge: edge.len(),
        edge_cells: edge,
        edge_traced: edge_traced_cells.len(),
        edge_traced_cells,
        missed_extent,
        everywhere: false,
    }
}

/// How near, in lengths of the tolerance, a boundary arc of the mode's workspace must come to a
/// cell for the cell to be taken as meeting it: 1e-6 of the hand's size, far above the arcs'
/// errors (about 1e-8 of it near a tangency, `Tolerance`) and far below a cell. (It does not
/// cover a sliver of the workspace thinner than the engine's tolerance, which the engine does
/// not trace at all: the clearing is as good as the workspace's own answer, not better.)
const NEAR_REGION: f64 = 1e3;

/// Whether the cell `x × y` may meet the mode's workspace `region` through its boundary: some
/// arc of it may come within [`NEAR_REGION`] tolerances of the cell (a cell whose corners are
/// all outside and which no arc comes near lies wholly outside).
fn meets_region(region: &ArcRegion, x: Interval, y: Interval, tol: &Tolerance) -> bool {
    let cell = [x.lo, y.lo, x.hi, y.hi];
    region.arcs.iter().any(|a| near_box(a, cell, tol))
}

/// Whether the arc `a` may come within [`NEAR_REGION`] tolerances of the box `b`.
fn near_box(a: &Arc, b: [f64; 4], tol: &Tolerance) -> bool {
    a.may_meet_box(b, NEAR_REGION * tol.length)
}

/// `g` at the corners of cell `(i, j)` in `f64`, limits ignored (`(lo, lo)`, `(hi, lo)`,
/// `(hi, hi)`, `(lo, hi)`, as marching squares takes them); `None` where a finger reaches one
/// of them in no pose.
fn corner_values(
    legs: &[Leg],
    square: &Square,
    (i, j): (usize, usize),
    mode: &[i8],
) -> Option<[f64; 4]> {
    let [a, b, c, d] = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
        .map(|(a, b)| value(legs, square.corner(a, b), mode));
    Some([a?, b?, c?, d?])
}

/// Whether `g` has no zero in cell `(i, j)`, a cell across the edge of a joint or contact limit
/// only (`g`, blind to the limits, smooth over all of it: [`EdgeZeros::Smooth`]), shown over
/// the whole cell as for a
/// cell inside ([`cleared`]: its corners of one sign, sub-cells bounded; the bound over the
/// whole cell, tried before where no curve is drawn through it, is often too wide).
fn clears_across_a_limit(
    legs: &[Leg],
    square: &Square,
    (i, j): (usize, usize),
    mode: &[i8],
) -> bool {
    let (x, y) = square.cells(i as f64, j as f64, 1.0);
    let Some(g) = corner_values(legs, square, (i, j), mode) else {
        return false;
    };
    let positive = g[0] > 0.0;
    g.iter().all(|&v| v != 0.0 && (v > 0.0) == positive)
        && cleared(
            legs,
            square,
            (i, j),
            mode,
            positive,
            gradient_over(legs, x, y, mode),
        )
}

/// Whether the zeros of `g` in the mode's workspace in cell `(i, j)`, a cell across the edge
/// of a joint or contact limit only (no reach circle crosses it: `g`, blind to the limits, is
/// smooth over all of it, [`EdgeZeros::Smooth`]), are one connected piece holding a drawn vertex, so that no branch
/// drawn nowhere is there. Shown by:
/// - `g`'s zero set over the whole cell is one curve `γ` between two sign changes on its
///   boundary ([`crossing_is_simple`], the corners' signs certain);
/// - one arc `A` of the workspace's boundary comes near the cell ([`meets_region`]), and `A`
///   spans every direction of the cell from its circle `C`'s centre, so that in the cell the
///   workspace is exactly the cell's part on `A`'s side of `C`;
/// - `g` along `C` is monotone over those directions (the gradient's enclosure over the cell
///   times `C`'s tangent `t(θ)` there excludes zero), so `γ` meets `C` at most once, though
///   `C` may cut the cell twice: for two points `p = C(θ1)`, `q = C(θ2)` of the cell,
///   `q − p = r·∫t(θ)dθ` over `[θ1, θ2]`, and along the chord (in the cell, which is convex)
///   `∇g·(q − p) = r·∫∇g·t(θ)dθ` keeps one sign, so `g(p) ≠ g(q)`. Its part on the
///   workspace's side is then connected (the workspace's part of the cell need not be);
/// - a drawn vertex in the workspace lies inside the cell by more than its error, on that part.
///
/// As [`meets_region`], it is as good as the traced workspace (to the engine's tolerance).
fn one_piece_across_a_limit(
    legs: &[Leg],
    square: &Square,
    (i, j): (usize, usize),
    mode: &[i8],
    boundary: &[Arc],
    vertices: &[Point],
    tol: &Tolerance,
) -> bool {
    let (x, y) = square.cells(i as f64, j as f64, 1.0);
    let close = VERTEX * tol.scale;
    if !vertices.iter().any(|&p| {
        p.x > x.lo + close
            && p.x < x.hi - close
            && p.y > y.lo + close
            && p.y < y.hi - close
            && in_mode(legs, p, mode)
    }) {
        return false;
    }
    let cell = [x.lo, y.lo, x.hi, y.hi];
    // (Each circle's pieces joined: the engine splits them at crossings that bound nothing.)
    let mut near = boundary.iter().filter(|a| near_box(a, cell, tol));
    let (Some(arc), None) = (near.next(), near.next()) else {
        return false;
    };
    // The cell's directions from `C`'s centre (the cell not round it), and `A` spanning them.
    let c = arc.circle.center;
    let (wx, wy) = (x.shift(-c.x), y.shift(-c.y));
    if wx.holds_zero() && wy.holds_zero() {
        return false;
    }
    let directions = edge::directions(wx, wy);
    // (Slack for the angles' rounding in the arc's span, which only rejects a cell.)
    let slack = 1e-9;
    let (from, width) = if arc.sweep >= 0.0 {
        (arc.start, arc.sweep)
    } else {
        (arc.start + arc.sweep, -arc.sweep)
    };
    let into = |a: f64| (a - from).rem_euclid(TAU);
    let spans = width >= TAU - slack
        || (into(directions.lo) <= width
            && into(directions.lo) + (directions.hi - directions.lo) <= width);
    if !spans {
        return false;
    }
    // `g` over the whole cell: one curve.
    let Some(g) = corner_values(legs, square, (i, j), mode) else {
        return false;
    };
    let changes = (0..4)
        .filter(|&k| (g[k] > 0.0) != (g[(k + 1) % 4] > 0.0))
        .count();
    if changes != 2 || !corners_certain(legs, square, (i, j), mode, g) {
        return false;
    }
    let plane = Plane { legs, mode };
    let Some((du, dv)) = [
        gradient_over(legs, x, y, mode),
        mean_value_gradient(legs, x, y, mode),
    ]
    .into_iter()
    .flatten()
    .find(|&d| crossing_is_simple(&plane, x, y, d, g)) else {
        return false;
    };
    // Along `C`, the direction of increasing angle is `(−sin θ, cos θ)`.
    let along = Interval::dot([(du, -directions.sin()), (dv, directions.cos())]);
    !along.holds_zero()
}

/// Whether no arc of the mode's workspace's boundary that lies on a limit's circle (not a
/// finger's stretched or folded one) comes near the box of positions `(hx, hy)`
/// ([`NEAR_REGION`]): there the workspace is bounded by the reach circles alone, as without
/// limits. A path of zeros within the box that stays where every finger reaches (the lattice
/// of `edge_zeros` certifies only where `g` is defined) then stays in the workspace: it could
/// leave it only across its boundary, and only a reach circle is there.
fn limits_away(region: &ArcRegion, (hx, hy): (Interval, Interval), tol: &Tolerance) -> bool {
    let b = [hx.lo, hy.lo, hx.hi, hy.hi];
    region.arcs.iter().all(|a| {
        let (_, kind) = limit_circle_ref(a.index);
        matches!(kind, LimitCircle::Stretched | LimitCircle::Folded) || !near_box(a, b, tol)
    })
}

/// The greatest extent, in cells (the diagonal of its box), of a group of `cells` joined by
/// sides or corners; 0 if there are none. A branch of the zero set that is drawn nowhere avoids
/// every cleared cell and every certified traced one, so it lies wholly within one such group
/// of the counted cells.
fn widest_group(cells: &[(usize, usize)]) -> f64 {
    let index: HashMap<(usize, usize), usize> =
        cells.iter().enumerate().map(|(k, &c)| (c, k)).collect();
    let mut parent: Vec<usize> = (0..cells.len()).collect();
    for (k, &(i, j)) in cells.iter().enumerate() {
        for (di, dj) in [(1, 0), (0, 1), (1, 1), (1, usize::MAX)] {
            let next = (i.wrapping_add(di), j.wrapping_add(dj));
            if let Some(&n) = index.get(&next) {
                let (a, b) = (root(&mut parent, k), root(&mut parent, n));
                parent[a] = b;
            }
        }
    }
    // Each group's box: least and greatest `i` and `j`.
    let mut boxes: HashMap<usize, [usize; 4]> = HashMap::new();
    for (k, &(i, j)) in cells.iter().enumerate() {
        let b = boxes.entry(root(&mut parent, k)).or_insert([i, i, j, j]);
        *b = [b[0].min(i), b[1].max(i), b[2].min(j), b[3].max(j)];
    }
    boxes
        .values()
        .map(|b| ((b[1] - b[0] + 1) as f64).hypot((b[3] - b[2] + 1) as f64))
        .fold(0.0, f64::max)
}

/// What a leaf of the quadtree holds.
enum Verdict {
    /// Certainly no zero of `g`.
    Clear,
    /// Corners of both signs: the curve crosses it, and is drawn; its zero set is the one
    /// curve drawn ([`crossing_is_simple`]).
    Crossed,
    /// Corners of both signs, drawn, but its zero set not shown to be only the curve drawn.
    CrossedUncertain,
    /// Corners of one sign, a zero not ruled out.
    Uncertain,
    /// A corner outside the mode's workspace, a zero not ruled out.
    Edge,
}

/// A cell edge a curve crosses: its id, its two corners, and `g` at the first.
type Crossed = (usize, (usize, usize), (usize, usize), f64);

/// A cell of the grid the quadtree leaves, `(i, j)`, with the gradient enclosure of the node
/// that left it.
type Leaf = (usize, usize, Option<Gradient>);

/// Nodes of this side or more split their children over the cores.
const PARALLEL: usize = 64;

/// The cells of node `(i, j, size)` that the quadtree cannot clear, appended to `out` in a
/// fixed order (so the answer does not depend on the threads). A node is tried first with its
/// parent's gradient enclosure (valid over the parent's box, so over its own) about its own
/// centre: an interval value and two products, a fraction of a slope evaluation; only if that
/// fails is its own bound (and gradient, for its children) computed. The cells of a node of two
/// are left unbounded: a cell a curve crosses needs no bound (its corners show it), and the
/// others are bounded with the corners known.
fn quadtree(
    legs: &[Leg],
    square: &Square,
    mode: &[i8],
    (i, j, size): (usize, usize, usize),
    parent: Option<Gradient>,
    out: &mut Vec<Leaf>,
) {
    let (x, y) = square.cells(i as f64, j as f64, size as f64);
    // (The plain bound first where no parent's gradient failed: far from the loci.)
    let start = match parent {
        Some(p) => {
            let at_centre = centre_value(legs, x, y, mode);
            if clears_with(x, y, p, at_centre) {
                return;
            }
            Start::Gradient(at_centre)
        }
        None => Start::Plain,
    };
    let gradient = match bound_with_gradient(legs, x, y, mode, start) {
        None => return,
        Some((g, _)) if !g.holds_zero() => return,
        Some((_, gradient)) => gradient.or(parent),
    };
    match size {
        1 => out.push((i, j, gradient)),
        2 => out.extend([
            (i, j, gradient),
            (i + 1, j, gradient),
            (i, j + 1, gradient),
            (i + 1, j + 1, gradient),
        ]),
        _ => {
            let h = size / 2;
            let children = [(i, j, h), (i + h, j, h), (i, j + h, h), (i + h, j + h, h)];
            if size >= PARALLEL {
                let parts: Vec<Vec<Leaf>> = children
                    .par_iter()
                    .map(|&c| {
                        let mut part = Vec::new();
                        quadtree(legs, square, mode, c, gradient, &mut part);
                        part
                    })
                    .collect();
                out.extend(parts.into_iter().flatten());
            } else {
                for c in children {
                    quadtree(legs, square, mode, c, gradient, out);
                }
            }
        }
    }
}

/// Whether `g` is zero to within rounding at every point of a 9 × 9 lattice over `square` that
/// lies in the mode's workspace (at least four of them): below `ROUNDING` times Hadamard's
/// bound, the product of the rows' lengths.
fn singular_everywhere(legs: &[Leg], square: &Square, mode: &[i8]) -> bool {
    const ROUNDING: f64 = 1e-12;
    let mut inside = 0;
    for a in 1..10 {
        for b in 1..10 {
            let p = square.corner(a * square.grid / 10, b * square.grid / 10);
            if !in_mode(legs, p, mode) {
                continue;
            }
            let mut hadamard = 1.0;
            let mut n = 0;
            if rows(legs, p.x, p.y, mode, p, &mut |r: [f64; 3]| {
                if n < 3 {
                    hadamard *= (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
                }
                n += 1;
            })
            .is_none()
            {
                continue;
            }
            match g(legs, p.x, p.y, mode, p) {
                Some(v) if v.abs() <= ROUNDING * hadamard => inside += 1,
                Some(_) => return false,
                None => {}
            }
        }
    }
    inside >= 4
}

/// Whether sub-cells of cell `(i, j)`, whose corners have `g`'s sign `positive`, down to
/// [`REFINE`] levels, clear it: each is cleared by its interval bound, by a finger that cannot
/// reach it, or by monotonicity ([`monotone_clears`], its corners of the cell's sign). A
/// sub-cell corner of the other sign ends the search: the cell certainly holds a zero.
fn cleared(
    legs: &[Leg],
    square: &Square,
    (i, j): (usize, usize),
    mode: &[i8],
    positive: bool,
    own: Option<Gradient>,
) -> bool {
    // (The quadtree bounded the cell itself already: only its sub-cells can clear it.)
    if REFINE == 0 {
        return false;
    }
    let (x, y) = (i as f64, j as f64);
    let mut stack = vec![
        (x, y, 0.5, 1, own),
        (x + 0.5, y, 0.5, 1, own),
        (x, y + 0.5, 0.5, 1, own),
        (x + 0.5, y + 0.5, 0.5, 1, own),
    ];
    let at = |x: f64, y: f64| square.corner(0, 0) + Point::new(x, y) * square.cell;
    let of_sign = |x: f64, y: f64| {
        value(legs, at(x, y), mode).is_some_and(|v| v != 0.0 && (v > 0.0) == positive)
    };
    // Monotonicity needs the sub-cell's corners' one sign certain.
    let certain = |x: f64, y: f64| sign_is(legs, at(x, y), mode, positive);
    while let Some((x, y, size, level, parent)) = stack.pop() {
        let corners = [(x, y), (x + size, y), (x, y + size), (x + size, y + size)];
        if !corners.iter().all(|&(a, b)| of_sign(a, b)) {
            return false;
        }
        let (bx, by) = square.cells(x, y, size);
        // The enclosing cell's gradient first (a value at the centre), then the sub-cell's.
        let at_centre = centre_value(legs, bx, by, mode);
        if parent.is_some_and(|p| clears_with(bx, by, p, at_centre)) {
            continue;
        }
        let gradient = match bound_with_gradient(legs, bx, by, mode, Start::Gradient(at_centre)) {
            None => continue,
            Some((g, _)) if !g.holds_zero() => continue,
            Some((_, gradient)) => gradient,
        };
        if gradient.is_some_and(|d| monotone_clears(&Plane { legs, mode }, bx, by, d))
            && corners.iter().all(|&(a, b)| certain(a, b))
        {
            continue;
        }
        if level == REFINE {
            return false;
        }
        let h = size / 2.0;
        let inner = gradient.or(parent);
        stack.extend([
            (x, y, h, level + 1, inner),
            (x + h, y, h, level + 1, inner),
            (x, y + h, h, level + 1, inner),
            (x + h, y + h, h, level + 1, inner),
        ]);
    }
    true
}

/// A zero of `g` between `a` (where it is `ga`) and `b`, to within `close`: the middle of a
/// bracket no longer than `close` across which `g` changes sign, found by the Illinois method
/// (regula falsi, the value of an end kept twice running halved: six steps on average where
/// bisection takes some thirty); `None` if the segment leaves the workspace.
fn zero_between(
    legs: &[Leg],
    mut a: Point,
    mut b: Point,
    ga: f64,
    mode: &[i8],
    close: f64,
) -> Option<Point> {
    let positive = ga > 0.0;
    let (mut fa, mut fb) = (ga, value(legs, b, mode)?);
    // Which end the last step moved (to halve the other's value when it moves again).
    let mut moved_a = None;
    // (Bisection alone after this many steps: a bound on the work however the values fall.)
    let mut secants = 40;
    while a.distance(b) > close {
        // The secant's zero; the middle where the values do not bracket it (a sign of 0) or
        // it rounds onto an end.
        let middle = (a + b) * 0.5;
        if middle == a || middle == b {
            break;
        }
        let t = fa / (fa - fb);
        let secant = a + (b - a) * t;
        secants -= 1;
        let m = if secants > 0
            && (fb > 0.0) != positive
            && t > 0.0
            && t < 1.0
            && secant != a
            && secant != b
        {
            secant
        } else {
            middle
        };
        let gm = value(legs, m, mode)?;
        if (gm > 0.0) == positive {
            a = m;
            fa = gm;
            if moved_a == Some(true) {
                fb *= 0.5;
            }
            moved_a = Some(true);
        } else {
            b = m;
            fb = gm;
            if moved_a == Some(false) {
                fa *= 0.5;
            }
            moved_a = Some(false);
        }
    }
    Some((a + b) * 0.5)
}

/// Segments (pairs of edge ids) joined into polylines through their shared crossings.
fn chain(
    segments: &[(usize, usize)],
    crossings: &HashMap<usize, Option<Point>>,
) -> Vec<Vec<Point>> {
    let mut at: HashMap<usize, Vec<usize>> = HashMap::new();
    for (k, &(a, b)) in segments.iter().enumerate() {
        at.entry(a).or_default().push(k);
        at.entry(b).or_default().push(k);
    }
    let mut used = vec![false; segments.len()];
    let mut curves = Vec::new();
    let point = |e: usize| crossings[&e].expect("kept segments have both crossings");
    // Open chains first (from an end, a crossing of one segment), then closed loops.
    let mut starts: Vec<usize> = at
        .iter()
        .filter(|(_, s)| s.len() == 1)
        .map(|(&e, _)| e)
        .collect();
    starts.sort_unstable();
    let mut loops: Vec<usize> = segments.iter().map(|s| s.0).collect();
    loops.sort_unstable();
    for start in starts.into_iter().chain(loops) {
        let mut edge = start;
        let mut line = Vec::new();
        while let Some(&k) = at[&edge].iter().find(|&&k| !used[k]) {
            if line.is_empty() {
                line.push(point(edge));
            }
            used[k] = true;
            let (a, b) = segments[k];
            edge = if a == edge { b } else { a };
            line.push(point(edge));
        }
        if line.len() >= 2 {
            curves.push(line);
        }
    }
    curves
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use handsynth_workspace::{SymmetricHand, constant_orientation};

    /// Whether `g` takes both signs on a 17 × 17 lattice over the cell (where it is defined).
    fn changes_sign(legs: &[Leg], x: Interval, y: Interval, mode: &[i8]) -> bool {
        let (mut pos, mut neg) = (false, false);
        for a in 0..=16 {
            for b in 0..=16 {
                let p = Point::new(
                    x.lo + (x.hi - x.lo) * f64::from(a) / 16.0,
                    y.lo + (y.hi - y.lo) * f64::from(b) / 16.0,
                );
                match value(legs, p, mode) {
                    Some(v) if v > 0.0 => pos = true,
                    Some(v) if v < 0.0 => neg = true,
                    _ => {}
                }
            }
        }
        pos && neg
    }

    /// The legs of the report's hand at 20°, base actuation, and its workspace's box (for the
    /// unit tests here and in `edge.rs`).
    pub(crate) fn report_hand_base_actuated() -> (Vec<Leg>, [f64; 4]) {
        let hand = SymmetricHand {
            base_side: 1.0,
            l1: 0.6,
            l2: 0.4,
            grasp_radius: 0.3,
        }
        .hand()
        .expect("valid");
        let phi = 20f64.to_radians();
        let bbox = constant_orientation(&hand, phi)
            .expect("a workspace")
            .region
            .bbox
            .expect("a region");
        let legs = legs(&hand, phi, &Scheme::uniform(Actuated::Base, 3)).expect("legs");
        (legs, bbox)
    }

    #[test]
    fn a_crossed_cell_certified_simple_changes_sign_twice_round_its_boundary() {
        let (legs, bbox) = report_hand_base_actuated();
        let square = Square::over(bbox, GRID);
        let (mut simple, mut quarters, mut crossed) = (0, 0, 0);
        for mode in [vec![1, 1, 1], vec![-1, 1, -1]] {
            for i in (0..GRID).step_by(2) {
                for j in (0..GRID).step_by(2) {
                    let (x, y) = square.cells(i as f64, j as f64, 1.0);
                    let at = |a: f64, b: f64| value(&legs, Point::new(a, b), &mode);
                    let corners = [(x.lo, y.lo), (x.hi, y.lo), (x.hi, y.hi), (x.lo, y.hi)];
                    let Some(g) = corners
                        .iter()
                        .map(|&(a, b)| at(a, b))
                        .collect::<Option<Vec<f64>>>()
                    else {
                        continue;
                    };
                    if (0..4).all(|k| (g[k] > 0.0) == (g[(k + 1) % 4] > 0.0)) {
                        continue;
                    }
                    crossed += 1;
                    let g = [g[0], g[1], g[2], g[3]];
                    let whole = bound_with_gradient(&legs, x, y, &mode, Start::Gradient(None))
                        .and_then(|(_, d)| d)
                        .is_some_and(|d| {
                            crossing_is_simple(
                                &Plane {
                                    legs: &legs,
                                    mode: &mode,
                                },
                                x,
                                y,
                                d,
                                g,
                            )
                        });
                    if whole {
                        simple += 1;
                    } else if simple_in_sub_cells(&legs, &square, (i, j), &mode, g) {
                        quarters += 1;
                    } else {
                        continue;
                    }
                    // 64 points an edge, round the boundary: exactly two sign changes.
                    let mut signs = Vec::new();
                    for k in 0..4 {
                        let (a, b) = (corners[k], corners[(k + 1) % 4]);
                        for t in 0..64 {
                            let t = f64::from(t) / 64.0;
                            let v = at(a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                            signs.push(v.expect("inside") > 0.0);
                        }
                    }
                    let changes = (0..signs.len())
                        .filter(|&k| signs[k] != signs[(k + 1) % signs.len()])
                        .count();
                    assert_eq!(changes, 2, "cell ({i}, {j}) of {mode:?}");
                }
            }
        }
        // (Both ways certify many; every crossed cell here is certified one way or the other.)
        assert!(
            simple > 50 && quarters > 20 && crossed >= simple + quarters,
            "{simple} simple, {quarters} in sub-cells, of {crossed}"
        );
    }

    /// Over crossed cells the mean-value enclosure of the gradient holds the gradient at points
    /// of the cell, and is narrower than the plain enclosure: of the cells where the plain one
    /// holds 0 in both partials, in most the mean value's excludes it in one.
    #[test]
    fn the_mean_value_gradient_holds_the_gradient_and_is_narrower_near_the_loci() {
        let (legs, bbox) = report_hand_base_actuated();
        let square = Square::over(bbox, GRID);
        let (mut checked, mut sharper) = (0, 0);
        for mode in [vec![1, 1, 1], vec![-1, -1, -1]] {
            for i in (0..GRID).step_by(3) {
                for j in (0..GRID).step_by(3) {
                    let (x, y) = square.cells(i as f64, j as f64, 1.0);
                    let corners = [(x.lo, y.lo), (x.hi, y.lo), (x.hi, y.hi), (x.lo, y.hi)]
                        .map(|(a, b)| value(&legs, Point::new(a, b), &mode));
                    let Some(g) = corners.iter().copied().collect::<Option<Vec<f64>>>() else {
                        continue;
                    };
                    if g.iter().all(|&v| (v > 0.0) == (g[0] > 0.0)) {
                        continue;
                    }
                    let (Some((du, dv)), Some((pu, pv))) = (
                        mean_value_gradient(&legs, x, y, &mode),
                        gradient_over(&legs, x, y, &mode),
                    ) else {
                        continue;
                    };
                    for a in 0..=4 {
                        for b in 0..=4 {
                            let p = Point::new(
                                x.lo + (x.hi - x.lo) * f64::from(a) / 4.0,
                                y.lo + (y.hi - y.lo) * f64::from(b) / 4.0,
                            );
                            let Some((_, d)) = crate::follow::value_and_gradient(&legs, p, &mode)
                            else {
                                continue;
                            };
                            // (The point's gradient in floating point: a rounding's slack.)
                            let slack = 1e-12 * (1.0 + d.norm());
                            assert!(
                                du.lo - slack <= d.x && d.x <= du.hi + slack,
                                "∂x {d:?} outside {du:?} in cell ({i}, {j}) of {mode:?}"
                            );
                            assert!(
                                dv.lo - slack <= d.y && d.y <= dv.hi + slack,
                                "∂y {d:?} outside {dv:?} in cell ({i}, {j}) of {mode:?}"
                            );
                        }
                    }
                    if pu.holds_zero() && pv.holds_zero() {
                        checked += 1;
                        if !(du.holds_zero() && dv.holds_zero()) {
                            sharper += 1;
                        }
                    }
                }
            }
        }
        assert!(
            checked > 20 && 2 * sharper > checked,
            "{sharper} of {checked} cells with a sign by the mean value"
        );
    }

    /// Groups join by sides and by corners, either diagonal; a group's extent is its box's
    /// diagonal, in cells.
    #[test]
    fn the_widest_group_of_cells_is_measured_by_its_box() {
        assert_eq!(widest_group(&[]), 0.0);
        assert_eq!(widest_group(&[(3, 4)]), 2f64.sqrt());
        // (0, 1) and (1, 0) touch at a corner; (5, 5) is alone.
        let cells = [(0, 1), (1, 0), (2, 0), (5, 5)];
        assert_eq!(widest_group(&cells), 3f64.hypot(2.0));
        // A row of four beside a cell two rows up: apart.
        let cells = [(0, 0), (1, 0), (2, 0), (3, 0), (0, 2)];
        assert_eq!(widest_group(&cells), 4f64.hypot(1.0));
    }

    #[test]
    fn a_cell_cleared_by_monotonicity_holds_no_sign_change() {
        let (legs, bbox) = report_hand_base_actuated();
        // The default grid (cells small enough for monotonicity to clear some), every fourth
        // row and column.
        let square = Square::over(bbox, GRID);
        let (mut cleared, mut crossing) = (0, 0);
        for mode in [vec![1, 1, -1], vec![-1, -1, -1]] {
            for i in (0..GRID).step_by(4) {
                for j in (0..GRID).step_by(4) {
                    let (x, y) = square.cells(i as f64, j as f64, 1.0);
                    let corners = [(x.lo, y.lo), (x.hi, y.lo), (x.hi, y.hi), (x.lo, y.hi)]
                        .map(|(a, b)| value(&legs, Point::new(a, b), &mode));
                    let Some(corners) = corners.iter().copied().collect::<Option<Vec<f64>>>()
                    else {
                        continue;
                    };
                    if corners.iter().any(|&v| (v > 0.0) != (corners[0] > 0.0)) {
                        crossing += 1;
                        continue;
                    }
                    let Some((_, Some(gradient))) =
                        bound_with_gradient(&legs, x, y, &mode, Start::Plain)
                    else {
                        continue;
                    };
                    if monotone_clears(
                        &Plane {
                            legs: &legs,
                            mode: &mode,
                        },
                        x,
                        y,
                        gradient,
                    ) {
                        cleared += 1;
                        assert!(
                            !changes_sign(&legs, x, y, &mode),
                            "cell ({i}, {j}) of mode {mode:?} cleared, yet g changes sign"
                        );
                    }
                }
            }
        }
        // (The test means something only if both kinds of cell occur.)
        assert!(
            cleared > 20 && crossing > 20,
            "{cleared} cleared, {crossing} crossed"
        );
    }
}
