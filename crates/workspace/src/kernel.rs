//! The area kernel: the exact area of an intersection of annuli, with no heap allocation.
//!
//! [`intersection_area`] computes what [`classify`] reports as the area — the same arrangement
//! of circles, the same decisions, the same Green's-theorem sum — but keeps everything in
//! fixed-size arrays on the stack, for hands of up to [`MAX_FINGERS`] fingers. It is the
//! engine's algorithm (see [`trace`](crate::region::trace) and [`classify`]), not a
//! re-derivation:
//!
//! 1. circles of radius within the tolerance are points and are skipped;
//! 2. circles that [`intersect`] calls `Coincident` are grouped transitively, and every member
//!    takes the geometry of its group's first circle;
//! 3. each group's first circle is split at its crossings and tangencies with the others
//!    (angles sorted, equal ones within the tolerance merged);
//! 4. the midpoint of each piece is classified with exact comparisons against the snapped
//!    circles, and a piece with the region on exactly one side is a boundary arc, oriented with
//!    the region on its left;
//! 5. the area is Green's theorem over those arcs in closed form, and it counts only if a point
//!    of the region lies farther than the tolerance from every circle (the engine's test for
//!    [`Outcome::Region`](crate::Outcome::Region)); otherwise the intersection is empty or of
//!    zero area and the answer is 0.
//!
//! # Where it is faster, and why the decisions stay the engine's
//!
//! Most of the engine's time goes to square roots (every distance), `sin`/`cos` (every piece
//! midpoint and every arc end) and `atan2` (every crossing, on both circles). The kernel
//! replaces each by something cheaper that decides the same way, and falls back to the
//! engine's own arithmetic wherever rounding could make the two differ:
//!
//! - a distance is compared with a radius through `x² + y²` against `(r ± m)²`, with a margin
//!   `m` a thousand times the rounding of either form; only inside the margin does it take
//!   the norm and compare as the engine does;
//! - a piece's midpoint is found from the unit vectors of its two ends (their sum, or the
//!   normal of their difference) instead of `sin`/`cos` of the mean angle. It is then known
//!   only to within a bound `e` of the engine's midpoint, so every comparison is made for the
//!   whole disk of radius `e` about it; if any could go either way, the piece is classified
//!   again at the engine's own midpoint with the engine's own arithmetic;
//! - most pieces are not classified at a midpoint at all: along a circle, a piece's midpoint
//!   enters or leaves another circle's disk exactly where a crossing with that circle splits
//!   it, so after the first piece the kernel keeps the set of disks holding the midpoint by
//!   flipping one bit a split. This is used only where it is proven to give the engine's
//!   decision at every midpoint, with room for every rounding (no coincident circles, no
//!   tangency on the circle, a tolerance far above rounding, splits far enough apart for how
//!   well their crossings are conditioned: see `crossing_weight`); elsewhere each piece is
//!   classified alone. Debug builds check every counted piece against the midpoint
//!   classification, and so does `intersection_area_checked` (for tests) in any build;
//! - the crossings on a circle are ordered by a pseudo-angle without trigonometry; the engine's
//!   `atan2` angles are computed only where its merging of nearly equal angles could be at stake
//!   (two crossings, or a crossing and angle 0, closer than 1e-6 rad), and for the first
//!   boundary arc, which the interior test below needs to the bit;
//! - an arc's Green's-theorem term takes `cos` and `sin` of its ends from the crossings'
//!   offsets normalised, and its sweep from one `atan2(cross, dot)`. This changes the area by
//!   rounding only (about 1e-16 of `scale²` per arc), never a decision;
//! - a circle wholly outside some annulus (by the range `[|d − r|, d + r]` of its points'
//!   distances from that annulus's centre, with a margin) has no piece the engine would keep,
//!   and is not split at all; the pieces of the others are checked only against the annuli
//!   whose verdict can vary along their circle;
//! - pairs of circles that certainly neither cross nor touch (by the squared-distance test) are
//!   not passed to [`intersect`], whose answer for them would add no split; and two annuli
//!   that certainly share no point (outer disks apart, or one inside the other's hole) end the
//!   call at once with area 0, since the engine would reject every piece;
//! - the engine builds the boundary and then searches it for an interior point; the kernel sums
//!   each arc as it is found and stops the interior search at the first point that proves the
//!   region has interior (the engine's test only asks whether such a point exists).
//!
//! The tests (`tests/kernel.rs`, and the unit tests here, which aim at the thresholds) check
//! kernel against engine on thousands of hands, degenerate ones included: the same outcome, the
//! area to 1e-12 relative, or to 1e-12·scale² where the area is near zero.

use std::f64::consts::TAU;

use crate::geometry::{Circle, CircleIntersection, Point, intersect, normalize_angle};
use crate::hand::{Annulus, SymmetricHand};
use crate::tolerance::Tolerance;
use crate::workspace::classify;

/// The most fingers [`intersection_area`] handles without allocating; more fall back to
/// [`classify`], which allocates.
pub const MAX_FINGERS: usize = 8;

/// The most splits one circle can have: two crossings with each of the other circles.
const MAX_SPLITS: usize = 2 * (2 * MAX_FINGERS - 1);

/// The area of the intersection of `annuli`, decided with `tol`: what
/// `classify(annuli, tol).1.area` reports (0 unless the intersection has interior), computed
/// without touching the heap for up to [`MAX_FINGERS`] annuli.
///
/// # Guarantee
///
/// For `annuli.len() ≤ MAX_FINGERS` the call allocates nothing: all working storage is
/// fixed-size arrays on the stack, sized at compile time for the number of fingers (about
/// 3.5 KB for three, 24 KB for eight). It never panics. It makes the engine's decisions — which
/// pieces of which circles bound the region, and whether the region has interior — and its
/// area differs from the engine's by rounding only. Beyond `MAX_FINGERS` it calls
/// [`classify`].
pub fn intersection_area(annuli: &[Annulus], tol: &Tolerance) -> f64 {
    // The storage is sized by the number of circles `C` (two per finger) and the most split
    // angles one circle can have, `S = 2(C − 1)` (two crossings with every other circle).
    // Small hands get small arrays, so that zeroing them costs next to nothing.
    area_sized::<false>(annuli, tol, &mut CountingCheck::default())
}

/// [`intersection_area`] with every piece classified by counting crossings checked against
/// its classification at its midpoint, in any build profile: for tests (the kernel's own code
/// path does this in debug builds only, as a `debug_assert`). `area` is what
/// [`intersection_area`] returns.
#[doc(hidden)]
pub fn intersection_area_checked(annuli: &[Annulus], tol: &Tolerance) -> CountingCheck {
    let mut check = CountingCheck::default();
    check.area = area_sized::<true>(annuli, tol, &mut check);
    check
}

/// What [`intersection_area_checked`] saw (for tests).
#[doc(hidden)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CountingCheck {
    /// The area, as [`intersection_area`] returns it.
    pub area: f64,
    /// How many pieces of circles were classified, by either method.
    pub pieces: usize,
    /// How many of them were classified by counting crossings.
    pub counted: usize,
    /// How many counted pieces the midpoint classification puts on other sides.
    pub disagreements: usize,
    /// The first of them: `(circle, piece)`, its index among the candidate circles (outer
    /// then inner, per finger) and among that circle's pieces.
    pub first_disagreement: Option<(usize, usize)>,
}

/// The storage sized for the number of annuli; `CHECK` as in [`area_fixed`]. (Inlined, so
/// that [`intersection_area`] is the kernel itself, not a jump to it.)
#[inline(always)]
fn area_sized<const CHECK: bool>(
    annuli: &[Annulus],
    tol: &Tolerance,
    check: &mut CountingCheck,
) -> f64 {
    match annuli.len() {
        0..=2 => area_fixed::<4, 6, CHECK>(annuli, tol, check),
        3 => area_fixed::<6, 10, CHECK>(annuli, tol, check),
        4 => area_fixed::<8, 14, CHECK>(annuli, tol, check),
        5 | 6 => area_fixed::<12, 22, CHECK>(annuli, tol, check),
        7 | 8 => area_fixed::<16, 30, CHECK>(annuli, tol, check),
        _ => classify(annuli, tol).1.area,
    }
}

/// The area of the constant-orientation workspace of the report's symmetric hand at
/// orientation `phi` (radians): [`intersection_area`] of its three annuli, computed directly
/// by [`symmetric_annuli`] (no [`PlanarHand`](crate::PlanarHand) is built, nothing is
/// allocated).
pub fn symmetric_area(hand: &SymmetricHand, phi: f64) -> f64 {
    let (annuli, tol) = symmetric_annuli(hand, phi);
    intersection_area(&annuli, &tol)
}

/// The three annuli of the report's symmetric hand at orientation `phi` (radians), and the
/// hand's tolerance, without allocating.
///
/// They are those of [`SymmetricHand::hand`] with
/// [`PlanarHand::annuli`](crate::PlanarHand::annuli) and
/// [`PlanarHand::tolerance`](crate::PlanarHand::tolerance), up to rounding in the last bits
/// (the directions to the base triangle's centre are taken as the constants they are, not
/// recomputed with `atan2`). The hand is not validated: for lengths that
/// [`SymmetricHand::validate`] rejects the annuli are meaningless (but nothing panics).
pub fn symmetric_annuli(hand: &SymmetricHand, phi: f64) -> ([Annulus; 3], Tolerance) {
    let (l, l3) = (hand.base_side, hand.grasp_radius);
    let half_sqrt3 = 0.5 * 3f64.sqrt();
    // C_i = E_i + l3·u(φ + θ_i), θ_i the direction from E_i to the base triangle's centre:
    // π/6, 5π/6 and −π/2. u(φ + θ) is u(θ) turned by φ, so one sin_cos serves all three.
    let (s, c) = phi.sin_cos();
    let toward = [
        Point::new(half_sqrt3, 0.5),
        Point::new(-half_sqrt3, 0.5),
        Point::new(0.0, -1.0),
    ];
    let bases = [
        Point::new(0.0, 0.0),
        Point::new(l, 0.0),
        Point::new(0.5 * l, half_sqrt3 * l),
    ];
    let outer = hand.l1 + hand.l2;
    let inner = (2.0 * hand.l1.max(hand.l2) - outer).max(0.0);
    let mut annuli = [Annulus {
        center: Point::default(),
        outer,
        inner,
    }; 3];
    for ((a, e), u) in annuli.iter_mut().zip(bases).zip(toward) {
        let turned = Point::new(c * u.x - s * u.y, s * u.x + c * u.y);
        a.center = e + turned * l3;
    }
    // PlanarHand::scale: the farthest base (L) plus the contact distance (l3) plus the reach.
    (annuli, Tolerance::for_scale(l + l3 + outer))
}

/// A place where a circle is split, at a crossing `p` with another circle.
#[derive(Debug, Clone, Copy)]
struct Split {
    /// `p − centre`, exactly as the engine computes it before taking its `atan2`.
    v: Point,
    /// A pseudo-angle of `v` in `[0, 4)`, increasing with the angle: it orders the splits
    /// without trigonometry.
    key: f64,
    /// The candidate circle whose crossing this is.
    source: u8,
}

impl Split {
    /// A placeholder for storage (all bits zero, so the array is cheap to clear).
    const NONE: Split = Split {
        v: Point::new(0.0, 0.0),
        key: 0.0,
        source: 0,
    };

    /// Angle 0 of an unsplit circle, whose one piece runs from 0 to 2π.
    const START: Split = Split {
        v: Point::new(1.0, 0.0),
        key: 0.0,
        source: 0,
    };

    /// The split of `circle` (`inv_radius` = 1 / its radius) at `p`, a point on it where it
    /// meets candidate circle `source`.
    fn at(circle: &Circle, inv_radius: f64, p: Point, source: usize) -> Split {
        let v = p - circle.center;
        // `1 − cos` above the x-axis and `3 + cos` below: 0 at angle 0, 2 at π, 4 at 2π. Its
        // derivative in the angle is |sin|, at most 1, so gaps in it are at most the gaps in
        // angle (and splits near angle 0 or π look closer than they are, which costs only
        // the engine's angles for their circle; see `order`).
        let dir = unit(v, inv_radius);
        let key = if dir.y >= 0.0 {
            1.0 - dir.x
        } else {
            3.0 + dir.x
        };
        Split {
            v,
            key,
            source: source as u8,
        }
    }

    /// The engine's angle of this split: `normalize_angle(atan2(v))`, the same bits.
    fn angle(&self) -> f64 {
        normalize(self.v.angle())
    }
}

/// The unit vector along `v`, a crossing's offset from the centre of a circle of radius
/// `1 / inv_radius`: `v / r`, which is one to within the rounding of the crossing (a few
/// units in the last place where it is well conditioned); only where it is not (by more than
/// [`UNIT`]) is `v` measured.
fn unit(v: Point, inv_radius: f64) -> Point {
    let dir = v * inv_radius;
    if (dir.dot(dir) - 1.0).abs() <= UNIT {
        dir
    } else {
        v * (1.0 / v.dot(v).sqrt())
    }
}

/// A piece of a circle between two consecutive splits, counter-clockwise from `a` to `b`.
#[derive(Debug, Clone, Copy)]
struct Piece {
    a: Split,
    b: Split,
    /// `b` is met one turn on (the last piece, from the last split round to the first).
    turned: bool,
    /// The piece is the whole circle but one point (the circle has one split, or none).
    whole: bool,
}

impl Piece {
    /// The engine's end angles of the piece: `(angle(a), angle(b) [+ 2π])`.
    fn angles(&self) -> (f64, f64) {
        let b = self.b.angle();
        (self.a.angle(), if self.turned { b + TAU } else { b })
    }

    /// The counter-clockwise sweep from `a` to `b`, in `(0, 2π]`, from the ends' offsets.
    fn sweep(&self) -> f64 {
        if self.whole {
            return TAU;
        }
        let (a, b) = (self.a.v, self.b.v);
        let s = cross(a, b).atan2(a.dot(b));
        if s > 0.0 { s } else { s + TAU }
    }

    /// The unit vector half way along the piece, on a circle of radius `1 / inv_radius`: the
    /// sum of the ends' directions, the normal of their difference, or minus their sum,
    /// whichever is far from zero for this sweep.
    fn bisector(&self, inv_radius: f64) -> Point {
        let v = if self.whole {
            -self.a.v
        } else {
            let (a, b) = (unit(self.a.v, inv_radius), unit(self.b.v, inv_radius));
            if a.dot(b) >= -0.5 {
                // Sweep within 2π/3 of 0 or of 2π.
                if cross(a, b) >= 0.0 { a + b } else { -(a + b) }
            } else {
                // Sweep within π/3 of π.
                let d = b - a;
                Point::new(d.y, -d.x)
            }
        };
        v * (1.0 / v.dot(v).sqrt())
    }
}

/// The z-component of `a × b`.
fn cross(a: Point, b: Point) -> f64 {
    a.x * b.y - a.y * b.x
}

/// [`normalize_angle`], the same bits, without its `fmod` for the angles the kernel meets
/// (an `atan2` result, or one up to a turn beyond `[0, 2π)`): there the remainder is a single
/// exact addition or subtraction of 2π.
fn normalize(theta: f64) -> f64 {
    let t = if (0.0..TAU).contains(&theta) {
        theta
    } else if theta > -TAU && theta < 0.0 {
        // (At −2π itself `fmod` gives −0.)
        theta + TAU
    } else if (TAU..2.0 * TAU).contains(&theta) {
        theta - TAU
    } else {
        return normalize_angle(theta);
    };
    if t >= TAU { 0.0 } else { t }
}

/// [`intersection_area`] for at most `C / 2` annuli, with `S ≥ 2(C − 1)`. With `CHECK`, every
/// counted piece is also classified at its midpoint and `check` told of it (the kernel's own
/// instance, without, does no more than a `debug_assert`).
fn area_fixed<const C: usize, const S: usize, const CHECK: bool>(
    annuli: &[Annulus],
    tol: &Tolerance,
    check: &mut CountingCheck,
) -> f64 {
    if apart(annuli, tol) {
        return 0.0;
    }
    let m = 2 * annuli.len();
    // Candidate circles, per finger outer then inner (as `annuli_circles`).
    let mut storage = [Circle::new(Point::default(), 0.0); C];
    for (k, a) in annuli.iter().enumerate() {
        storage[2 * k] = a.outer_circle();
        storage[2 * k + 1] = a.inner_circle();
    }
    let circles = &storage[..m];
    // A circle of radius within the tolerance is a point: it bounds nothing and cuts nothing.
    let live = |i: usize| circles[i].radius > tol.length;

    // Coincident groups, transitively, each labelled by its first circle.
    let mut group = [0usize; C];
    for (i, g) in group.iter_mut().enumerate() {
        *g = i;
    }
    let group = &mut group[..m];
    for i in (0..m).filter(|&i| live(i)) {
        for j in (0..i).filter(|&j| live(j)) {
            if coincident(&circles[i], &circles[j], tol) {
                let (from, to) = (group[i].max(group[j]), group[i].min(group[j]));
                for g in group.iter_mut() {
                    if *g == from {
                        *g = to;
                    }
                }
            }
        }
    }
    let group = &*group;
    // Every member of a group takes its leader's geometry.
    let mut snapped = [Circle::new(Point::default(), 0.0); C];
    for (s, &g) in snapped.iter_mut().zip(group) {
        *s = circles[g];
    }
    let snapped = &snapped[..m];
    let leader = |i: usize| live(i) && group[i] == i;
    // Piece midpoints are known to within `e` of the engine's (see `MIDPOINT`); one bound for
    // the whole problem lets every circle's squared thresholds be computed once.
    let size = circles
        .iter()
        .map(|c| c.radius + c.center.x.abs() + c.center.y.abs())
        .fold(0.0, f64::max);
    let e = MIDPOINT * size;
    let mut bands = [Band::UNDECIDED; C];
    for (band, c) in bands.iter_mut().zip(snapped) {
        *band = Band::new(c.radius, e);
    }
    let bands = &bands[..m];
    // The circles `i` stands for, as a bit set.
    let on = |i: usize| {
        (0..m)
            .filter(|&k| group[k] == i)
            .fold(0u32, |bits, k| bits | 1 << k)
    };
    // Which annuli each leader's pieces must be checked against; `None` for a circle that
    // lies wholly outside some annulus, none of whose pieces can bound the region.
    let mut checks = [None; C];
    for i in (0..m).filter(|&i| leader(i)) {
        checks[i] = fate(&circles[i], on(i), snapped, e, tol);
    }

    // Where every group's leader is split: two crossings, or one tangency, with every other.
    let mut inv_radius = [0.0; C];
    for (inv, c) in inv_radius.iter_mut().zip(circles) {
        *inv = 1.0 / c.radius;
    }
    let mut splits = [[Split::NONE; S]; C];
    let mut count = [0usize; C];
    // One circle's splits in order, as indices (see `order`).
    let mut at = [0u8; S];
    // The lightest `crossing_weight` of a crossing on each circle; 0 once a tangency splits it.
    let mut weakest = [f64::INFINITY; C];
    let inv_size2 = 1.0 / (size * size);
    for i in (0..m).filter(|&i| leader(i)) {
        for j in (0..i).filter(|&j| leader(j)) {
            // (A circle whose pieces all fail needs no splits, but its crossings still split
            // the other.)
            let wanted = |k: usize| checks[k].is_some();
            // The two circles of one annulus share their centre: `intersect` finds them
            // coincident or one inside the other, never a crossing.
            let partners = i / 2 == j / 2;
            if partners || !(wanted(i) || wanted(j)) || !may_meet(&circles[i], &circles[j], tol) {
                continue;
            }
            let (points, n, weight) = match intersect(&circles[i], &circles[j], tol) {
                CircleIntersection::TwoPoints(ps) => (
                    ps,
                    2,
                    crossing_weight(&circles[i], &circles[j], ps, inv_size2),
                ),
                CircleIntersection::Tangent { point, .. } => ([point, point], 1, 0.0),
                _ => continue,
            };
            for (k, other) in [(i, j), (j, i)] {
                if wanted(k) {
                    for &p in &points[..n] {
                        splits[k][count[k]] = Split::at(&circles[k], inv_radius[k], p, other);
                        count[k] += 1;
                    }
                    weakest[k] = weakest[k].min(weight);
                }
            }
        }
    }

    // Counting crossings needs every circle to be its own group, every outer circle to be a
    // circle, not a point, and a size whose powers in `crossing_weight` stay in range.
    // It also needs the engine's tolerance far above the midpoints' uncertainty (every pair of
    // circles that does not cross is then apart by more than it), and holes no larger than
    // their disks (an annulus's own circles hold each other's pieces; NaN fails too).
    let simple = (1e-60..1e60).contains(&size)
        && tol.length > 10.0 * e
        && annuli.iter().all(|a| a.inner <= a.outer)
        && (0..m).all(|i| group[i] == i && (i % 2 == 1 || live(i)));
    let origin = circles.first().map_or(Point::default(), |c| c.center);
    let mut area = 0.0;
    let mut has_interior = false;
    for i in (0..m).filter(|&i| leader(i)) {
        let Some(fingers) = checks[i] else {
            continue;
        };
        let (circle, on) = (circles[i], on(i));
        let (n, gap) = order(&splits[i][..count[i]], &mut at, tol);
        let ends = |k: usize| splits[i][usize::from(at[k])];
        // Which candidate circles' disks the current piece's midpoint lies in, kept by
        // counting crossings where that is certain (`None`: each piece is classified alone).
        let mut inside: Option<u32> = None;
        let counting = simple
            && n >= 2
            && gap * gap * weakest[i] * (circle.radius * circle.radius * inv_size2) >= COUNTING;
        for k in 0..n.max(1) {
            let piece = match n {
                0 => Piece {
                    a: Split::START,
                    b: Split::START,
                    turned: true,
                    whole: true,
                },
                _ if k + 1 < n => Piece {
                    a: ends(k),
                    b: ends(k + 1),
                    turned: false,
                    whole: false,
                },
                _ => Piece {
                    a: ends(k),
                    b: ends(0),
                    turned: true,
                    whole: n == 1,
                },
            };
            if counting && k == 0 {
                let mid = circle.center + piece.bisector(inv_radius[i]) * circle.radius;
                inside = disks_holding(mid, i, fingers, snapped, bands, tol);
            } else if let Some(bits) = inside.as_mut() {
                // Past a crossing with circle `source`, into or out of its disk.
                *bits ^= 1 << piece.a.source;
            }
            let at_midpoint = || piece_sides(&circle, &piece, on, fingers, snapped, bands, tol);
            let sides = match inside {
                Some(bits) => {
                    let sides = counted_sides(bits, i, fingers, snapped, tol);
                    debug_assert_eq!(
                        sides,
                        at_midpoint(),
                        "counting crossings disagrees with the midpoint on circle {i}, piece {k}"
                    );
                    if CHECK {
                        check.counted += 1;
                        if sides != at_midpoint() {
                            check.disagreements += 1;
                            check.first_disagreement.get_or_insert((i, k));
                        }
                    }
                    sides
                }
                None => at_midpoint(),
            };
            if CHECK {
                check.pieces += 1;
            }
            // The arc with the region on its left: counter-clockwise where the region is
            // inside the circle, clockwise where it is outside.
            let forward = match sides {
                (true, false) => true,
                (false, true) => false,
                _ => continue,
            };
            // Until the interior is proven, arcs are needed as the engine has them, to the
            // bit, for its interior search; their angles give the sweep too.
            let engine = (!has_interior).then(|| piece.angles());
            let sweep = engine.map_or_else(|| piece.sweep(), |(a, b)| b - a);
            area += if forward {
                green_term(&circle, sweep, piece.a.v, piece.b.v, origin)
            } else {
                green_term(&circle, -sweep, piece.b.v, piece.a.v, origin)
            };
            if let Some((a, b)) = engine {
                let (start, sweep) = if forward {
                    (a, b - a)
                } else {
                    (normalize(b), a - b)
                };
                has_interior = proves_interior(&circle, start, sweep, circles, annuli, tol);
            }
        }
    }
    if has_interior { area.max(0.0) } else { 0.0 }
}

/// Whether two of the annuli certainly share no point: their outer disks lie apart, or one's
/// outer disk lies inside the other's hole, by a margin far above any rounding of the
/// engine's (whose midpoint tests then reject every piece of every circle, so that it finds
/// no boundary and reports no area). Squared distances, no square root.
fn apart(annuli: &[Annulus], tol: &Tolerance) -> bool {
    let size = |a: &Annulus| a.center.x.abs() + a.center.y.abs() + a.outer;
    annuli.iter().enumerate().any(|(k, a)| {
        annuli[..k].iter().any(|b| {
            let v = a.center - b.center;
            let d2 = v.dot(v);
            let margin = 1e-12 * (size(a) + size(b));
            let reach = a.outer + b.outer + margin;
            // Disk `inside` within the hole of `about`.
            let in_hole = |inside: &Annulus, about: &Annulus| {
                let room = about.inner - inside.outer - margin;
                about.inner > tol.length && room > 0.0 && d2 < room * room
            };
            d2 > reach * reach || in_hole(a, b) || in_hole(b, a)
        })
    })
}

/// Relative margin for comparing distances through their squares: a thousand times the
/// rounding of `x² + y²` and of the norm (a few units in the last place, ~1e-16).
const ROUNDING: f64 = 1e-13;

/// The squared distances from a centre that are certainly below, or certainly above, a radius
/// `r` as the norm sees it, for every point within `e` of the one measured:
/// `(r − e − ROUNDING·r)²` and `(r + e + ROUNDING·r)²`.
#[derive(Debug, Clone, Copy)]
struct Band {
    below: f64,
    above: f64,
}

impl Band {
    /// A band that decides nothing.
    const UNDECIDED: Band = Band {
        below: f64::NEG_INFINITY,
        above: f64::INFINITY,
    };

    /// The band about `r` for points known to within `e`; undecided where the squares could
    /// overflow or underflow, or `e` is not small beside `r`.
    fn new(r: f64, e: f64) -> Band {
        if !(r > 1e-140 && r < 1e140 && e <= 0.5 * r) {
            return Band::UNDECIDED;
        }
        let margin = e + ROUNDING * r;
        Band {
            below: (r - margin) * (r - margin),
            above: (r + margin) * (r + margin),
        }
    }

    /// `Some(true)` if `|v|` is certainly below the radius, `Some(false)` if certainly above,
    /// `None` if rounding (or the uncertainty of the point) could tip it.
    fn compare(&self, v: Point) -> Option<bool> {
        let d2 = v.dot(v);
        if d2 < self.below {
            Some(true)
        } else if d2 > self.above {
            Some(false)
        } else {
            None
        }
    }
}

/// [`Band::compare`] for a one-off radius.
fn below(v: Point, r: f64, e: f64) -> Option<bool> {
    Band::new(r, e).compare(v)
}

/// Exactly the engine's `v.norm() <= r`, mostly without its square root.
fn norm_at_most(v: Point, r: f64) -> bool {
    below(v, r, 0.0).unwrap_or_else(|| v.norm() <= r)
}

/// Exactly the engine's `v.norm() >= r`, mostly without its square root.
fn norm_at_least(v: Point, r: f64) -> bool {
    if r <= 0.0 && v.x.is_finite() && v.y.is_finite() {
        return true;
    }
    below(v, r, 0.0).map_or_else(|| v.norm() >= r, |b| !b)
}

/// Exactly the engine's `(v.norm() − r).abs() <= t`: `|v|` within `t` of `r`.
fn near(v: Point, r: f64, t: f64) -> bool {
    // The margin is taken from `r + t`, the size of the numbers the engine subtracts.
    let e = ROUNDING * (r + t);
    let decided = match below(v, r + t, e) {
        Some(false) => Some(false),
        Some(true) if r - t <= 0.0 => Some(true),
        Some(true) => below(v, r - t, e).map(|inside| !inside),
        None => None,
    };
    decided.unwrap_or_else(|| (v.norm() - r).abs() <= t)
}

/// Whether `a` and `b` are one circle: exactly when [`intersect`] says `Coincident`.
fn coincident(a: &Circle, b: &Circle, tol: &Tolerance) -> bool {
    tol.same_length(a.radius, b.radius) && norm_at_most(b.center - a.center, tol.length)
}

/// False only if [`intersect`] would certainly answer `Disjoint` or `Contained`: the circles
/// are farther apart, or one is deeper inside the other, than the tolerance by a margin.
fn may_meet(a: &Circle, b: &Circle, tol: &Tolerance) -> bool {
    let v = b.center - a.center;
    let t = tol.length;
    let (sum, gap) = (a.radius + b.radius, (a.radius - b.radius).abs());
    if !(1e-140..1e140).contains(&(sum + t)) {
        // (Where the squares below could overflow or underflow, let `intersect` decide.)
        return true;
    }
    // Squared distances against the thresholds moved out (or in) by twice `ROUNDING`, as
    // `Band` does.
    let d2 = v.dot(v);
    let reach = (sum + t) * (1.0 + 2.0 * ROUNDING);
    let apart = d2 > reach * reach;
    // (Radii that differ by more than the tolerance are never `Coincident`.)
    let room = gap - t - 2.0 * ROUNDING * gap;
    let inside = room > 0.0 && d2 < room * room;
    !(apart || inside)
}

/// What the annuli say of the whole of a leader circle, from the range `[|d − r|, d + r]` of
/// the distances of its points from each annulus's centre: `None` if some annulus excludes
/// every point of it (wholly outside the outer disk, or wholly inside the hole), so that the
/// engine rejects every piece; otherwise the bit set of the annuli whose verdict may vary
/// along it (or that it belongs to, `on`), the only ones its pieces need be checked against.
/// The margin covers the rounding of `d`, and the engine's midpoints lying off the circle by
/// at most `e`.
fn fate(circle: &Circle, on: u32, snapped: &[Circle], e: f64, tol: &Tolerance) -> Option<u32> {
    // How the distances from `centre` of the points of `circle` compare with `radius`:
    // (all above, all below).
    let range = |centre: Point, radius: f64| {
        let d = (circle.center - centre).dot(circle.center - centre).sqrt();
        let margin = 1e-12 * (d + circle.radius + radius) + e;
        let (near, far) = ((d - circle.radius).abs(), d + circle.radius);
        (near > radius + margin, far < radius - margin)
    };
    let mut fingers = 0;
    for k in 0..snapped.len() / 2 {
        let (outer, inner) = (snapped[2 * k], snapped[2 * k + 1]);
        if on & (0b11 << (2 * k)) != 0 {
            fingers |= 1 << k;
            continue;
        }
        let (outside, inside) = range(outer.center, outer.radius);
        if outside {
            return None;
        }
        let mut varies = !inside;
        if inner.radius > tol.length {
            let (outside, inside) = range(inner.center, inner.radius);
            if inside {
                return None;
            }
            varies |= !outside;
        }
        if varies {
            fingers |= 1 << k;
        }
    }
    Some(fingers)
}

/// The splits of one circle in the engine's order, runs within the angle tolerance merged as
/// the engine merges them (each compared with the last one kept, and the last with the first
/// across 2π): fills the front of `at` with the indices of the kept splits, in order, and
/// returns how many there are and, where nothing can have merged, the least gap between
/// neighbouring splits (round the turn) in the pseudo-angle — a lower bound of the least gap
/// in angle — or 0 where the engine's angles were needed.
///
/// Sorting by the pseudo-angle gives the engine's order without `atan2` wherever every gap,
/// and the distance of every split from angle 0, is far above the tolerance (a gap in the
/// pseudo-angle is at most the gap in angle): then the engine merges nothing. Otherwise the
/// engine's angles are computed and its sort and merge done as it does them.
fn order(splits: &[Split], at: &mut [u8], tol: &Tolerance) -> (usize, f64) {
    let n = splits.len();
    // Sorted as integers: a key in [0, 4) orders as its bits do, and its last eight bits
    // (a few 1e-14 of a turn) carry the split's index instead. Keys that close, and a key of
    // −0 (whose bits sort last), leave a gap far below the one asked for below, so the
    // engine's angles decide those circles.
    let mut packed = [0u64; MAX_SPLITS];
    let packed = &mut packed[..n];
    for (k, (p, s)) in packed.iter_mut().zip(splits.iter()).enumerate() {
        *p = (s.key.to_bits() & !0xFF) | k as u64;
    }
    packed.sort_unstable();
    for (a, p) in at.iter_mut().zip(packed.iter()) {
        *a = (p & 0xFF) as u8;
    }
    let key = |k: usize| splits[usize::from(at[k])].key;
    let gap = 1e-6f64.max(2.0 * tol.angle);
    if n == 0 {
        return (0, 0.0);
    }
    // The least gap between neighbours, round the turn (a lone split's is the whole turn).
    // (NaN, not `f64::min`'s silence, if any gap is NaN.)
    let least = (1..n)
        .map(|k| key(k) - key(k - 1))
        .fold(key(0) + 4.0 - key(n - 1), |m, g| {
            if g < m || g.is_nan() { g } else { m }
        });
    if key(0) >= gap && key(n - 1) <= 4.0 - gap && least >= gap {
        return (n, least);
    }
    let mut angles = [0.0; MAX_SPLITS];
    for (angle, s) in angles.iter_mut().zip(splits.iter()) {
        *angle = s.angle();
    }
    let angle = |k: u8| angles[usize::from(k)];
    at[..n].sort_unstable_by(|&a, &b| angle(a).total_cmp(&angle(b)));
    let mut kept = usize::from(n > 0);
    for r in 1..n {
        if (angle(at[r]) - angle(at[kept - 1])).abs() > tol.angle {
            at[kept] = at[r];
            kept += 1;
        }
    }
    if kept > 1 && angle(at[0]) + TAU - angle(at[kept - 1]) <= tol.angle {
        kept -= 1;
    }
    (kept, 0.0)
}

/// How far the midpoint from [`Piece::bisector`] can be from the engine's
/// `point_at(½(a + b))`, per unit of `radius + |centre|`: both are the same direction to
/// within a few rounding units of the angles (which reach 4π), plus the rounding of adding the
/// centre; the ends' directions are unit vectors only to within [`UNIT`] (about 20 units in
/// the last place), which turns their sum or difference by at most about as much. Twenty times
/// the total.
const MIDPOINT: f64 = 1e-13;

/// How far `v / r` may be from a unit vector for [`Split::at`] to take it as one: about 20
/// units in the last place.
const UNIT: f64 = 4e-15;

/// When counting crossings decides a circle's pieces as the engine's midpoints do.
///
/// Counting needs, for every crossing circle `j` and every piece midpoint `m` the engine takes
/// on circle `i`, that `m` lie on the side of `j` the count says, farther from `j` than the
/// engine's rounding could carry it (its midpoints are within `e` of the true circle point,
/// its distances within a few units in the last place). On circle `i` (radius `r`), at angle
/// θ, `|p − cⱼ|² − rⱼ² = 4 r d sin((θ − α₁)/2) sin((θ − α₂)/2)`, where `d` is the distance of
/// the centres and α₁, α₂ the true crossings. A midpoint lies at least `G/2 − δ` from either
/// (`G` the least gap between splits, `δ` the error of a computed crossing's angle), and its
/// distances from the two add up to at least the narrower arc between them, `2·asin(h/r) ≥
/// 2h/r` (`h` half the chord). With `sin(x/2) ≥ x/π`, the distance of `m` from circle `j` is
/// at least `4 d h (G/2 − δ) / (π² (d + r + rⱼ))`.
///
/// Working through `intersect`'s rounding (the distance along the line of centres has error
/// about `1e-15·(d² + r² + rⱼ²)/d`, the half chord that times `r/h`), with ten times each
/// bound, and writing `S` for the problem's size (`e / MIDPOINT`: every radius, centre
/// distance and coordinate is at most `S` or `2S`), this holds once
///
/// - `h² d ≥ 4e-13 S³` for every crossing on the circle (the crossing is no worse than half
///   wrong), and
/// - `G · d h r ≥ 2e-11 S³` for each.
///
/// So each crossing is weighed by `(d h / S²)²` (0 if it fails the first test), each circle
/// keeps its lightest ([`COUNTING`] is the threshold for the second), and none of it needs a
/// square root or a division. (The `r` in the second covers the rounding of adding the centre,
/// about `u·S/r` in angle; and since the narrower arc of one crossing pair holds at least one
/// gap, `G ≤ πh/r`, the second implies the first with 250 times to spare: the first is a cheap
/// guard, not a further condition.)
///
/// The argument also takes for granted what `area_fixed` checks before counting: no coincident
/// circles; every outer circle a circle; holes no larger than their disks; and the engine's
/// tolerance far above the midpoints' uncertainty (`tol.length > 10e`), so that circles that
/// do not cross are apart by more than it. An independent review found inputs breaking each of
/// the last two before they were checked (`tests/kernel_counting.rs`); within them, 2 million
/// adversarial hands gave no disagreement, and the thresholds hold with 1e8 to spare.
fn crossing_weight(a: &Circle, b: &Circle, ps: [Point; 2], inv_size2: f64) -> f64 {
    let d2 = (b.center - a.center).dot(b.center - a.center) * inv_size2;
    let h2 = 0.25 * (ps[1] - ps[0]).dot(ps[1] - ps[0]) * inv_size2;
    // (NaN fails both.)
    if h2 * h2 * d2 >= 1.6e-25 {
        d2 * h2
    } else {
        0.0
    }
}

/// `(2e-11)²`: a circle's pieces are counted when `G² · w · r²/S² ≥ COUNTING`, with `G` the
/// least gap between its splits and `w` its lightest [`crossing_weight`].
const COUNTING: f64 = 4e-22;

/// The candidate circles of the annuli in `fingers`, other than circle `i`'s own annulus,
/// whose disks hold `point` (a bit set), if that is certain for every point within the
/// `bands`' uncertainty of it; `None` otherwise.
fn disks_holding(
    point: Point,
    i: usize,
    fingers: u32,
    snapped: &[Circle],
    bands: &[Band],
    tol: &Tolerance,
) -> Option<u32> {
    let mut bits = 0;
    let mut rest = fingers & !(1 << (i / 2));
    while rest != 0 {
        let k = rest.trailing_zeros() as usize;
        rest &= rest - 1;
        for c in [2 * k, 2 * k + 1] {
            if c % 2 == 1 && snapped[c].radius <= tol.length {
                // A point, not a hole.
                continue;
            }
            if bands[c].compare(point - snapped[c].center)? {
                bits |= 1 << c;
            }
        }
    }
    Some(bits)
}

/// The sides of a piece of circle `i` the region holds, from `inside`, the disks
/// ([`disks_holding`]) its midpoint lies in: none unless every other annulus in `fingers`
/// holds it, and then the side of circle `i` within its own annulus (inside an outer circle,
/// outside an inner one).
fn counted_sides(
    inside: u32,
    i: usize,
    fingers: u32,
    snapped: &[Circle],
    tol: &Tolerance,
) -> (bool, bool) {
    let mut rest = fingers & !(1 << (i / 2));
    while rest != 0 {
        let k = rest.trailing_zeros() as usize;
        rest &= rest - 1;
        let in_hole = snapped[2 * k + 1].radius > tol.length && inside & (1 << (2 * k + 1)) != 0;
        if inside & (1 << (2 * k)) == 0 || in_hole {
            return (false, false);
        }
    }
    let outer = i.is_multiple_of(2);
    (outer, !outer)
}

/// Which sides of `piece` of `circle` the region holds: the engine's `contains_beside` at the
/// piece's midpoint, for the inside and the outside.
fn piece_sides(
    circle: &Circle,
    piece: &Piece,
    on: u32,
    fingers: u32,
    snapped: &[Circle],
    bands: &[Band],
    tol: &Tolerance,
) -> (bool, bool) {
    let mid = circle.center + piece.bisector(1.0 / circle.radius) * circle.radius;
    beside_near(mid, on, fingers, snapped, bands, tol).unwrap_or_else(|| {
        // Some circle passes within `e` of the midpoint: decide as the engine does, at its
        // midpoint with its arithmetic.
        let (a, b) = piece.angles();
        beside(circle.point_at(0.5 * (a + b)), on, snapped, tol)
    })
}

/// [`beside`] for every point within the `bands`' uncertainty of `point`, or `None` if they
/// might not all agree. Only the annuli in the bit set `fingers` are looked at: the others
/// hold the whole circle the point lies on (see [`fate`]).
fn beside_near(
    point: Point,
    on: u32,
    fingers: u32,
    snapped: &[Circle],
    bands: &[Band],
    tol: &Tolerance,
) -> Option<(bool, bool)> {
    let (mut inside, mut outside, mut unsure) = (true, true, false);
    let mut rest = fingers;
    while rest != 0 {
        let k = rest.trailing_zeros() as usize;
        rest &= rest - 1;
        let (outer, inner) = (snapped[2 * k], snapped[2 * k + 1]);
        if on & (1 << (2 * k)) != 0 {
            outside = false;
        } else {
            match bands[2 * k].compare(point - outer.center) {
                Some(true) => {}
                Some(false) => return Some((false, false)),
                None => unsure = true,
            }
        }
        if inner.radius <= tol.length {
            // A point, not a hole.
        } else if on & (1 << (2 * k + 1)) != 0 {
            inside = false;
        } else {
            match bands[2 * k + 1].compare(point - inner.center) {
                Some(true) => return Some((false, false)),
                Some(false) => {}
                None => unsure = true,
            }
        }
        // Neither side, whatever the unsure comparisons say.
        if !inside && !outside {
            return Some((false, false));
        }
    }
    (!unsure).then_some((inside, outside))
}

/// Whether the region holds the points just inside and just outside the candidate circles
/// `on` (a bit set) at `point`, a piece midpoint on those circles and no other: the engine's
/// `AnnuliMembership::contains_beside` for both sides at once, on the snapped circles, with
/// the engine's arithmetic.
fn beside(point: Point, on: u32, snapped: &[Circle], tol: &Tolerance) -> (bool, bool) {
    let (mut inside, mut outside) = (true, true);
    for k in 0..snapped.len() / 2 {
        let (outer, inner) = (snapped[2 * k], snapped[2 * k + 1]);
        // Exact comparisons, as in the engine: the pieces were cut where circles cross.
        let outer_ok = point.distance(outer.center) <= outer.radius;
        let inner_ok = point.distance(inner.center) >= inner.radius;
        if on & (1 << (2 * k)) != 0 {
            outside = false;
        } else if !outer_ok {
            return (false, false);
        }
        if inner.radius <= tol.length {
            // A point, not a hole.
        } else if on & (1 << (2 * k + 1)) != 0 {
            inside = false;
        } else if !inner_ok {
            return (false, false);
        }
    }
    (inside, outside)
}

/// Green's-theorem contribution `½ ∮ (x dy − y dx)` of the arc of `circle` through `sweep`
/// from the direction of `from` to the direction of `to` (the ends' offsets from the centre),
/// coordinates from `origin`: the formula of [`Arc::green_term`](crate::Arc::green_term),
/// `½(r²·sweep + r·c × (u_to − u_from))`, with `cos` and `sin` of the ends read off the
/// offsets normalised, as the engine's angles are. (Not off the offsets themselves: a crossing
/// of nearly concentric circles lies off them by far more than rounding, ~1e-16·S²/d.)
fn green_term(circle: &Circle, sweep: f64, from: Point, to: Point, origin: Point) -> f64 {
    let c = circle.center - origin;
    let r = circle.radius;
    let (from, to) = (
        from * (1.0 / from.dot(from).sqrt()),
        to * (1.0 / to.dot(to).sqrt()),
    );
    0.5 * (r * r * sweep + r * c.x * (to.y - from.y) - r * c.y * (to.x - from.x))
}

/// Whether some point the engine's interior search would try along this boundary arc lies in
/// the region (within the tolerance) with a clearance above the tolerance from every live
/// circle: the engine's `interior_point` for one arc, stopped at the first success.
fn proves_interior(
    circle: &Circle,
    start: f64,
    sweep: f64,
    circles: &[Circle],
    annuli: &[Annulus],
    tol: &Tolerance,
) -> bool {
    const ALONG: [f64; 7] = [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875];
    let live = || circles.iter().filter(|c| c.radius > tol.length);
    for t in ALONG {
        let m = circle.point_at(start + t * sweep);
        let outward = (m - circle.center) * (1.0 / circle.radius);
        let inward = if sweep >= 0.0 { -outward } else { outward };
        let mut first = f64::INFINITY;
        for c in live() {
            // The arc's own circle (or one coinciding with it) passes through m: skip its root
            // at t = 0, keep the other.
            let own = tol.same_length(c.radius, circle.radius)
                && norm_at_most(c.center - circle.center, tol.length);
            let w = m - c.center;
            let half_b = inward.dot(w);
            let disc = half_b * half_b - (w.dot(w) - c.radius * c.radius);
            if disc < 0.0 {
                continue;
            }
            let root = disc.sqrt();
            let beyond = if own { tol.length } else { 0.0 };
            for t in [-half_b - root, -half_b + root] {
                if t > beyond {
                    first = first.min(t);
                }
            }
        }
        if !first.is_finite() {
            continue;
        }
        let p = m + inward * (0.5 * first);
        // The engine's clearance, min |d − r| over live circles, above the tolerance.
        let clear = !live().any(|c| near(p - c.center, c.radius, tol.length));
        if clear && contains(p, annuli, tol) {
            return true;
        }
    }
    false
}

/// Whether `p` lies in every annulus within the tolerance (`AnnuliMembership::contains`).
fn contains(p: Point, annuli: &[Annulus], tol: &Tolerance) -> bool {
    annuli.iter().all(|a| {
        let v = p - a.center;
        norm_at_most(v, a.outer + tol.length) && norm_at_least(v, a.inner - tol.length)
    })
}

#[cfg(test)]
mod tests {
    //! The shortcuts against what they stand for, where the integration tests' hands seldom
    //! go: at the thresholds themselves.
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::PI;

    /// A seeded generator: the same cases on every run.
    fn rng(seed: u64) -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(seed)
    }

    #[test]
    fn distance_tests_are_the_engines_even_at_the_threshold() {
        let mut rng = rng(0x5EED_0000_0000_0001);
        for _ in 0..20_000 {
            let r = rng.random_range(1e-3..10.0);
            let t = r * rng.random_range(1e-10..1e-2);
            let theta = rng.random_range(0.0..TAU);
            // On the circle of radius r, r ± t, and a few units in the last place off them.
            let base = [r, r + t, r - t][rng.random_range(0..3)];
            let d = base * (1.0 + rng.random_range(-4.0..4.0) * f64::EPSILON);
            let v = Point::unit(theta) * d;
            assert_eq!(norm_at_most(v, r), v.norm() <= r, "{v:?} {r}");
            assert_eq!(norm_at_least(v, r), v.norm() >= r, "{v:?} {r}");
            assert_eq!(near(v, r, t), (v.norm() - r).abs() <= t, "{v:?} {r} {t}");
            if let Some(inside) = below(v, r, 0.0) {
                assert_eq!(inside, v.norm() < r);
            }
        }
        assert!(norm_at_least(Point::new(0.0, 0.0), -1.0));
        assert!(!norm_at_most(Point::new(f64::NAN, 0.0), 1.0));
    }

    #[test]
    fn normalize_is_normalize_angle_to_the_bit() {
        let mut rng = rng(0x5EED_0000_0000_0002);
        let edges = [
            0.0,
            -0.0,
            -1e-300,
            -1e-17,
            TAU,
            -TAU,
            TAU - 1e-16,
            2.0 * TAU,
            std::f64::consts::PI,
            -std::f64::consts::PI,
        ];
        let random = (0..10_000).map(|_| rng.random_range(-2.0 * TAU..3.0 * TAU));
        for theta in edges.into_iter().chain(random) {
            assert_eq!(
                normalize(theta).to_bits(),
                normalize_angle(theta).to_bits(),
                "{theta}"
            );
        }
    }

    /// The engine's sort and merge of a circle's split angles (`trace`).
    fn engine_order(mut angles: Vec<f64>, tol: &Tolerance) -> Vec<f64> {
        angles.sort_by(f64::total_cmp);
        angles.dedup_by(|b, a| (*b - *a).abs() <= tol.angle);
        if angles.len() > 1 && angles[0] + TAU - angles[angles.len() - 1] <= tol.angle {
            angles.pop();
        }
        angles
    }

    #[test]
    fn order_is_the_engines_with_clusters_and_near_zero() {
        let mut rng = rng(0x5EED_0000_0000_0003);
        let tol = Tolerance::for_scale(1.0);
        let circle = Circle::new(Point::new(0.3, -0.2), 0.7);
        for _ in 0..5_000 {
            let n = rng.random_range(1..=10);
            let mut angles: Vec<f64> = Vec::new();
            for _ in 0..n {
                let a = match rng.random_range(0..7) {
                    // Near angle 0, either side.
                    0 => rng.random_range(-3e-9..3e-9),
                    // Near an earlier one: within, about, or beyond the tolerance.
                    1 if !angles.is_empty() => {
                        angles[angles.len() - 1] + rng.random_range(-2.0..2.0) * tol.angle
                    }
                    // An earlier one again, or a few units in the last place from it (the
                    // same key, or keys that differ only in the bits the sort gives the index).
                    2 if !angles.is_empty() => {
                        let earlier = angles[rng.random_range(0..angles.len())];
                        earlier * (1.0 + rng.random_range(-8.0f64..8.0).round() * f64::EPSILON)
                    }
                    // Angle 0 itself.
                    3 => 0.0,
                    _ => rng.random_range(-PI..PI),
                };
                angles.push(a);
            }
            let splits: Vec<Split> = angles
                .iter()
                .map(|&a| Split::at(&circle, 1.0 / circle.radius, circle.point_at(a), 0))
                .collect();
            let engine = engine_order(splits.iter().map(Split::angle).collect(), &tol);
            let mut at = [0u8; MAX_SPLITS];
            let (kept, _) = order(&splits, &mut at, &tol);
            let ours: Vec<f64> = at[..kept]
                .iter()
                .map(|&k| splits[usize::from(k)].angle())
                .collect();
            assert_eq!(ours, engine, "{angles:?}");
        }
    }

    /// Three annuli about `centres` with the given radii; the tolerance of their size.
    fn three(centres: [Point; 3], outer: [f64; 3], inner: [f64; 3]) -> ([Annulus; 3], Tolerance) {
        let annuli = [0, 1, 2].map(|k| Annulus {
            center: centres[k],
            outer: outer[k],
            inner: inner[k],
        });
        let size = (0..3)
            .map(|k| outer[k] + centres[k].x.abs() + centres[k].y.abs())
            .fold(0.0, f64::max);
        (annuli, Tolerance::for_scale(size))
    }

    /// The kernel with every counted piece checked against its midpoint classification, in any
    /// build: panics on a disagreement, or on an area other than [`intersection_area`]'s.
    fn checked(annuli: &[Annulus], tol: &Tolerance) -> CountingCheck {
        let check = intersection_area_checked(annuli, tol);
        assert_eq!(
            check.disagreements, 0,
            "counting crossings disagrees with the midpoint (first on (circle, piece) {:?}): \
             {annuli:?}",
            check.first_disagreement
        );
        assert_eq!(
            check.area.to_bits(),
            intersection_area(annuli, tol).to_bits(),
            "{annuli:?}"
        );
        check
    }

    #[test]
    fn counting_crossings_decides_every_piece_as_its_midpoint_does() {
        // Hands that strain the count (and the test for annuli that share no point): crossings
        // with tiny chords (near tangency, either side of it), an outer disk grazing a hole,
        // circles through nearly one point (splits close together), and holes from large to
        // nearly none. Every counted piece is checked against the engine's midpoint
        // decision (`checked`, in any build); here the area is also checked against the
        // engine, and the count is made to have done most of the work.
        let mut rng = rng(0x5EED_0000_0000_0005);
        let (mut pieces, mut counted) = (0, 0);
        for case in 0..6_000 {
            let scale = 10f64.powf(rng.random_range(-3.0..3.0));
            let tiny = scale * 10f64.powf(rng.random_range(-14.0..-2.0));
            let (annuli, tol) = match case % 5 {
                0 => {
                    // Annulus 1's outer circle grazes annulus 0's, inside or out.
                    let r0 = scale * rng.random_range(0.5..1.5);
                    let r1 = scale * rng.random_range(0.5..1.5);
                    let theta = rng.random_range(0.0..TAU);
                    let sign = if rng.random_bool(0.5) { -1.0 } else { 1.0 };
                    let d = if rng.random_bool(0.5) {
                        r0 + r1
                    } else {
                        (r0 - r1).abs()
                    };
                    let c1 = Point::unit(theta) * (d + sign * tiny);
                    let c2 = Point::new(rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5))
                        * scale;
                    three(
                        [Point::default(), c1, c2],
                        [r0, r1, scale * rng.random_range(0.8..2.0)],
                        [
                            r0 * rng.random_range(0.0..0.9),
                            r1 * rng.random_range(0.0..0.9),
                            0.3 * scale,
                        ],
                    )
                }
                1 => {
                    // Three outer circles through nearly the same point.
                    let p = Point::new(rng.random_range(-0.2..0.2), rng.random_range(-0.2..0.2))
                        * scale;
                    let centres = [0, 1, 2].map(|_| {
                        p + Point::unit(rng.random_range(0.0..TAU))
                            * (scale * rng.random_range(0.5..1.5))
                    });
                    let outer =
                        centres.map(|c| (c - p).norm() + tiny * rng.random_range(-1.0..1.0));
                    three(
                        centres,
                        outer,
                        outer.map(|r| r * rng.random_range(0.0..0.5)),
                    )
                }
                3 => {
                    // Annulus 1's outer disk just inside, or just across, annulus 0's hole.
                    let r0 = scale * rng.random_range(0.5..1.5);
                    let hole = r0 * rng.random_range(0.3..0.9);
                    let r1 = hole * rng.random_range(0.1..0.9);
                    let d = hole - r1 + tiny * rng.random_range(-1.0..1.0);
                    let c1 = Point::unit(rng.random_range(0.0..TAU)) * d;
                    three(
                        [Point::default(), c1, c1 * 0.5],
                        [r0, r1, 2.0 * r0],
                        [hole, 0.0, 0.0],
                    )
                }
                2 => {
                    // A small annulus across the outer circle of a large one: its crossings
                    // split the large circle close together.
                    let r0 = scale * rng.random_range(0.5..1.5);
                    let small = scale * 10f64.powf(rng.random_range(-6.5..-3.0));
                    let theta = rng.random_range(0.0..TAU);
                    let c1 = Point::unit(theta) * (r0 + small * rng.random_range(-0.9..0.9));
                    let c2 = c1
                        + Point::unit(rng.random_range(0.0..TAU))
                            * (small * rng.random_range(0.0..1.5));
                    three(
                        [Point::default(), c1, c2],
                        [r0, small, small * rng.random_range(0.5..1.5)],
                        [
                            r0 * rng.random_range(0.0..0.9),
                            small * rng.random_range(0.0..0.5),
                            0.0,
                        ],
                    )
                }
                _ => {
                    // Generic hands, holes from none to nearly the outer circle.
                    let centres = [0, 1, 2].map(|_| {
                        Point::new(rng.random_range(-0.6..0.6), rng.random_range(-0.6..0.6)) * scale
                    });
                    let outer = centres.map(|_| scale * rng.random_range(0.4..1.4));
                    let inner = outer.map(|r| r * [0.0, 1e-7, 0.5, 0.999_999][case % 4]);
                    three(centres, outer, inner)
                }
            };
            let check = checked(&annuli, &tol);
            let area = check.area;
            pieces += check.pieces;
            counted += check.counted;
            let (_, region, _) = classify(&annuli, &tol);
            let allowed = 1e-12 * region.area.max(tol.scale * tol.scale);
            assert!(
                (area - region.area).abs() <= allowed,
                "case {case}: kernel {area}, engine {}, {annuli:?}",
                region.area
            );
        }
        assert!(
            2 * counted > pieces,
            "only {counted} of {pieces} pieces were counted"
        );
        assert!(counted > 20_000, "only {counted} pieces were counted");
    }

    #[test]
    fn counting_survives_crossings_that_rounding_places() {
        // Where the thresholds of `crossing_weight` are what decide: nearly concentric,
        // nearly internally tangent circles (whose crossings rounding places), small annuli
        // through the touching point, at scales from 1e-4 to 1e4 and far from the origin.
        // Decisions (`checked`, in any build), and the area against the engine's. With both
        // thresholds 1e10 times weaker this fails; at 1e8 times weaker it still passes.
        let mut rng = rng(0x5EED_0000_0000_0006);
        let mut counted = 0;
        for _ in 0..20_000 {
            let s = 10f64.powf(rng.random_range(-4.0..4.0));
            let r = s * rng.random_range(0.5..1.5);
            let d = s * 10f64.powf(rng.random_range(-9.0..-3.0));
            let beta = rng.random_range(0.0..TAU);
            let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            let r1 = r + sign * d * (1.0 - 10f64.powf(rng.random_range(-14.0..-1.0)));
            let (h0, h1) = if rng.random_bool(0.3) {
                (r, r1)
            } else {
                (
                    r * rng.random_range(0.0..0.9),
                    r1 * rng.random_range(0.0..0.9),
                )
            };
            let grow = if h0 == r { 1.5 } else { 1.0 };
            let mut annuli = vec![
                Annulus {
                    center: Point::default(),
                    outer: r * grow,
                    inner: h0,
                },
                Annulus {
                    center: Point::unit(beta) * d,
                    outer: r1 * grow,
                    inner: h1,
                },
            ];
            let touch = Point::unit(beta + if sign > 0.0 { PI } else { 0.0 }) * r;
            for _ in 0..rng.random_range(1..=2) {
                let q = touch
                    + Point::unit(rng.random_range(0.0..TAU))
                        * (r * 10f64.powf(rng.random_range(-6.0..-1.0)));
                let c = q * rng.random_range(0.0..0.7)
                    + Point::unit(rng.random_range(0.0..TAU)) * (0.2 * r);
                let outer = (q - c).norm();
                annuli.push(Annulus {
                    center: c,
                    outer,
                    inner: outer * rng.random_range(0.0..0.45),
                });
            }
            if rng.random_bool(0.4) {
                let offset = Point::unit(rng.random_range(0.0..TAU))
                    * (s * 10f64.powf(rng.random_range(0.0..7.0)));
                for a in &mut annuli {
                    a.center = a.center + offset;
                }
            }
            let size = annuli
                .iter()
                .map(|a| a.outer + a.center.x.abs() + a.center.y.abs())
                .fold(0.0, f64::max);
            let tol = Tolerance::for_scale(size);
            let check = checked(&annuli, &tol);
            counted += check.counted;
            let engine = classify(&annuli, &tol).1.area;
            let allowed = 1e-12 * engine.max(tol.scale * tol.scale);
            assert!(
                (check.area - engine).abs() <= allowed,
                "kernel {}, engine {engine}, {annuli:?}",
                check.area
            );
        }
        assert!(counted > 20_000, "only {counted} pieces were counted");
    }

    #[test]
    fn a_midpoint_near_a_circle_is_decided_as_the_engine_decides_it() {
        // Annulus 0 passes through the points tried, within a few rounding units, so the
        // shortcut must give up and the engine's arithmetic decide.
        let mut rng = rng(0x5EED_0000_0000_0004);
        let mut gave_up = 0;
        for _ in 0..5_000 {
            let r = rng.random_range(0.5..2.0);
            let c = Point::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let snapped = [
                Circle::new(c, r),
                Circle::new(c, 0.5 * r),
                Circle::new(c + Point::new(0.1, 0.0), 3.0),
                Circle::new(c + Point::new(0.1, 0.0), 0.0),
            ];
            let tol = Tolerance::for_scale(5.0);
            let e = MIDPOINT * 5.0;
            let bands: Vec<Band> = snapped.iter().map(|s| Band::new(s.radius, e)).collect();
            let theta = rng.random_range(0.0..TAU);
            let p = c + Point::unit(theta) * (r * (1.0 + rng.random_range(-1e-13..1e-13)));
            // The point lies on circle 2 (`on`), or on none.
            for on in [0u32, 1 << 2] {
                let exact = beside(p, on, &snapped, &tol);
                match beside_near(p, on, 0b11, &snapped, &bands, &tol) {
                    Some(sides) => assert_eq!(sides, exact),
                    None => gave_up += 1,
                }
                // Far from circle 0, the shortcut decides, and as the engine does.
                let q = c + Point::unit(theta) * (0.75 * r);
                assert_eq!(
                    beside_near(q, on, 0b11, &snapped, &bands, &tol),
                    Some(beside(q, on, &snapped, &tol))
                );
            }
        }
        assert!(gave_up > 1_000, "the shortcut gave up only {gave_up} times");
    }
}
