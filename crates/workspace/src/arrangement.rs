//! The arrangement core: one algorithm for every region bounded by circular arcs.
//!
//! Candidate circles are grouped where they coincide, split where they meet, and each piece
//! between two splits is classified by the region's [`Membership`] at its midpoint; a piece
//! with the region on exactly one side is a boundary arc, oriented with the region on its left.
//! What happens to the arcs is the [`Collector`]'s: [`Boundary`] keeps them (with every
//! crossing and every piece's midpoint) for the engine's [`ArcRegion`]; [`AreaSum`] sums
//! Green's theorem over them and proves the region has interior, allocating nothing. Where the
//! working arrays live is the [`Storage`]'s: on the stack ([`Stack`]) or the heap ([`Heap`]).
//!
//! So the engine ([`trace`](crate::region::trace)) and the area kernels
//! ([`kernel`](crate::kernel)) make the same decisions by construction: they are this one
//! function. The kernels are faster only through hooks of [`Membership`] that a region may
//! implement — [`fate`](Membership::fate) (a circle none of whose pieces can bound the region
//! is not split), [`sides_near`](Membership::sides_near) (a midpoint known only to within `e`
//! decided without the engine's trigonometry where every point within `e` agrees) and
//! [`counts`](Membership::counts) (pieces classified by counting crossings along a circle, see
//! [`crossing_weight`]) — each of which must answer as the exact classification would, or not
//! at all. [`Boundary`] uses none of them: the engine's answer is
//! the exact classification at every piece.
//!
//! # Steps (the engine's since the first version; ARCHITECTURE.md, "The arc engine")
//!
//! 1. circles of radius within the tolerance are points and are skipped;
//! 2. circles that [`intersect`] calls `Coincident` are grouped transitively, and every member
//!    takes the geometry of its group's first circle;
//! 3. each group's first circle is split at its crossings and tangencies with the others, and
//!    at the tangencies its caller names (angles sorted, equal ones within the tolerance
//!    merged — see [`order`]);
//! 4. the midpoint of each piece is classified against the snapped circles;
//! 5. the collector takes each boundary arc.
//!
//! A region that knows where on its circles its boundary can lie ([`Membership::bounds_on_arcs`]:
//! fingers with limits, whose reach is bounded by arcs of their circles, the images of the
//! edges of the joints' domain) skips two things, in the engine and the kernels alike: the
//! splits where two circles meet off the arc of either (by more than a slack), and the pieces
//! off a circle's own arcs ([`may_bound`](Membership::may_bound)). The arcs of a circle that
//! stands alone are given once as ranges of the splits' keys ([`Membership::arc_keys`],
//! [`ArcKeys`]), so both tests compare keys the core computes anyway; its pieces are
//! classified at the midpoint of their ends' directions ([`Piece::bisector`]), the point the
//! arcs are asked at.
//!
//! # Where the fast paths are safe
//!
//! - A distance is compared with a radius through `x² + y²` against `(r ± m)²`, with a margin
//!   `m` a thousand times the rounding of either form ([`Band`], [`norm_at_most`]); only
//!   inside the margin is the norm taken.
//! - A piece's midpoint is found from the unit vectors of its two ends ([`Piece::bisector`])
//!   instead of `sin`/`cos` of the mean angle, to within `e = MIDPOINT·size` of the engine's;
//!   the membership's `sides_near` must decide for the whole disk of radius `e`, or say it
//!   cannot (then the engine's own midpoint is classified with the engine's arithmetic).
//! - The crossings on a circle are ordered by a pseudo-angle without trigonometry; `atan2`
//!   angles are taken only where the engine's merging of nearly equal angles could be at stake.
//! - Pairs of circles that certainly neither cross nor touch ([`may_meet`]) are not passed to
//!   [`intersect`], whose answer would add no split.
//! - Green's term of an arc takes `cos` and `sin` of its ends from the crossings' offsets
//!   normalised: rounding only (about 1e-16 of `scale²` an arc), never a decision.

use std::f64::consts::{PI, TAU};

use crate::geometry::{Circle, CircleIntersection, Point, intersect, normalize_angle};
use crate::region::{Arc, ArcRegion, Membership, Tangency, arcs_bbox, interior_candidates};
use crate::tolerance::Tolerance;

/// A place where a circle is split, at a point `p` where it meets another circle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Split {
    /// `p − centre`, exactly as the engine computes it before taking its `atan2`.
    v: Point,
    /// A pseudo-angle of `v` in `[0, 4]`, increasing with the angle: it orders the splits
    /// without trigonometry ([`key_of`]).
    key: f64,
    /// The candidate circle whose crossing this is.
    source: u16,
}

impl Split {
    /// A placeholder for storage.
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

    /// The split of `circle` at `p`, a point on it where it meets candidate circle `source`.
    pub(crate) fn at(circle: &Circle, p: Point, source: usize) -> Split {
        let v = p - circle.center;
        let key = key_of(v);
        Split {
            v,
            key,
            source: source as u16,
        }
    }

    /// The engine's angle of this split: `normalize_angle(atan2(v))`, the same bits.
    pub(crate) fn angle(&self) -> f64 {
        normalize(self.v.angle())
    }
}

/// The pseudo-angle of the direction of `v` (not zero), a split's key: the "diamond angle",
/// `y / (|x| + |y|)` turned into each quadrant, 0 at angle 0, 1 at π/2, 2 at π, 3 at 3π/2
/// and 4 at 2π, in `[0, 4]` by construction (and +0, never −0, at angle 0). Its derivative
/// in the angle lies between 1/2 and 1: gaps in it are at most the gaps in angle (what
/// [`order`] needs), and at least half of them, so that it tells directions apart to a few
/// roundings everywhere. (The first key, `1 − cos` and `3 + cos` of the unit vector, turned
/// as slowly as `|sin|`: near angle 0 and π it told directions apart only to 1.5e-8 rad, and
/// a unit vector a hair longer than 1 gave a key a hair below 0, which sorted last; a review
/// found both.) NaN for `v` zero or not finite.
pub fn key_of(v: Point) -> f64 {
    let (x, y) = (v.x, v.y);
    let key = if y >= 0.0 {
        if x >= 0.0 {
            y / (x + y)
        } else {
            1.0 + -x / (y - x)
        }
    } else if x <= 0.0 {
        2.0 + -y / (-x - y)
    } else {
        3.0 + x / (x - y)
    };
    // (−0, at angle 0 below the axis by a signed zero, would sort last by its bits.)
    key + 0.0
}

/// An arc of a circle as the keys ([`key_of`]) of its points: counter-clockwise from `from` to
/// `to`, past angle 0 (key 4, which is key 0) where `from > to`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyRange {
    /// The key of its start.
    pub from: f64,
    /// The key of its end.
    pub to: f64,
}

impl KeyRange {
    /// The whole circle.
    pub const ALL: KeyRange = KeyRange { from: 0.0, to: 4.0 };

    /// Whether the point of key `key` lies on the arc (its ends included).
    pub fn holds(&self, key: f64) -> bool {
        if self.from <= self.to {
            self.from <= key && key <= self.to
        } else {
            key >= self.from || key <= self.to
        }
    }
}

/// Where on a candidate circle a region bounded on arcs ([`Membership::arc_keys`]) can have its
/// boundary: where both of two [`KeyRange`]s hold (`exact`), and the same widened by the
/// region's slack (`near`), where a crossing with another circle still splits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcKeys {
    /// The arc: its points lie in both.
    pub exact: [KeyRange; 2],
    /// The arc widened at both ends.
    pub near: [KeyRange; 2],
}

impl ArcKeys {
    /// Whether the point of key `key` lies on the arc.
    fn bounds(&self, key: f64) -> bool {
        self.exact.iter().all(|r| r.holds(key))
    }

    /// Whether the point of key `key` lies on the arc widened.
    fn near(&self, key: f64) -> bool {
        self.near.iter().all(|r| r.holds(key))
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
pub(crate) struct Piece {
    a: Split,
    b: Split,
    /// `b` is met one turn on (the last piece, from the last split round to the first).
    turned: bool,
    /// The piece is the whole circle but one point (the circle has one split, or none).
    whole: bool,
}

impl Piece {
    /// The engine's end angles of the piece: `(angle(a), angle(b) [+ 2π])`.
    pub(crate) fn angles(&self) -> (f64, f64) {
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

/// [`normalize_angle`], the same bits, without its `fmod` for the angles the core meets (an
/// `atan2` result, or one up to a turn beyond `[0, 2π)`): there the remainder is a single
/// exact addition or subtraction of 2π.
pub(crate) fn normalize(theta: f64) -> f64 {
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

/// The most splits [`order`] sorts by the packed pseudo-angle (its index fills the key's last
/// eight bits); a circle with more is sorted by the engine's angles.
const PACKED_SPLITS: usize = 256;

/// The splits of one circle in the engine's order, runs within the angle tolerance merged as
/// the engine merges them (each compared with the last one kept, and the last with the first
/// across 2π): fills the front of `at` with the indices of the kept splits, in order, and
/// returns how many there are and, where nothing can have merged, the least gap between
/// neighbouring splits (round the turn) in the pseudo-angle — a lower bound of the least gap
/// in angle — or 0 where the engine's angles were needed. `packed` and `angles` are scratch,
/// as long as `splits`.
///
/// Sorting by the pseudo-angle gives the engine's order without `atan2` wherever every gap,
/// round the turn, is above four tolerances (a gap in the pseudo-angle is at most the gap in
/// angle, across angle 0 too): then the engine merges nothing. Only a split just below angle 0
/// can sit at the other end of the engine's order, so that one's angle is taken where it is
/// near (a hand whose limits end at 0° or 180° has such splits at every design). Otherwise the
/// engine's angles are taken where its order or merging could differ from the keys'
/// ([`order_runs`]), or, for more than [`PACKED_SPLITS`] splits or NaN, of every split, and its
/// sort and merge done as it does them.
pub(crate) fn order(
    splits: &[Split],
    at: &mut [u16],
    packed: &mut [u64],
    angles: &mut [f64],
    tol: &Tolerance,
) -> (usize, f64) {
    let n = splits.len();
    if n == 0 {
        return (0, 0.0);
    }
    if n <= PACKED_SPLITS {
        // Sorted as integers: a key in [0, 4] orders as its bits do, and its last eight bits
        // (a few 1e-14 of a turn) carry the split's index instead. Keys that close leave a
        // gap far below the one asked for below, so the engine's angles decide their runs.
        // (No key is negative, not even −0, whose bits would sort last: see `key_of`.)
        let packed = &mut packed[..n];
        for (k, (p, s)) in packed.iter_mut().zip(splits).enumerate() {
            *p = (s.key.to_bits() & !0xFF) | k as u64;
        }
        packed.sort_unstable();
        for (a, p) in at.iter_mut().zip(packed.iter()) {
            *a = (p & 0xFF) as u16;
        }
        let key = |k: usize| splits[usize::from(at[k])].key;
        // Keys a gap apart lie at least as far apart in angle (a key turns no faster than
        // its angle), and their rounding — the key's, the eight bits the index takes, the
        // engine's `atan2` — is below 1e-12: past four tolerances the engine merges nothing
        // and orders as the keys do, with three tolerances to spare.
        let gap = 1e-11f64.max(4.0 * tol.angle);
        // The least gap between neighbours, round the turn (a lone split's is the whole
        // turn). (NaN, not `f64::min`'s silence, if any gap is NaN.)
        let least = (1..n)
            .map(|k| key(k) - key(k - 1))
            .fold(key(0) + 4.0 - key(n - 1), |m, g| {
                if g < m || g.is_nan() { g } else { m }
            });
        // Near the seam only the last split's engine angle can disagree with its key: below
        // the x-axis by a rounding, its `atan2` is a turn less a rounding, which `normalize`
        // makes 0 — the engine's first, the key's last, so the engine's order is the keys'
        // turned by one. (A split just above the axis has an angle of 0 or −0, the first in
        // both orders.) Nothing merges either way.
        if least >= gap {
            let last = usize::from(at[n - 1]);
            if key(n - 1) > 4.0 - gap && splits[last].angle() <= PI {
                at[..n].rotate_right(1);
            }
            return (n, least);
        }
        if !least.is_nan() {
            return (order_runs(splits, at, angles, gap, tol), 0.0);
        }
    }
    for (angle, s) in angles.iter_mut().zip(splits) {
        *angle = s.angle();
    }
    for (k, a) in at[..n].iter_mut().enumerate() {
        *a = k as u16;
    }
    let angle = |k: u16| angles[usize::from(k)];
    at[..n].sort_unstable_by(|&a, &b| angle(a).total_cmp(&angle(b)));
    let mut kept = 1;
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

/// [`order`] where some splits' keys lie within `gap` of each other (three circles through one
/// point, by symmetry), or of the seam at angle 0: `at` holds the splits in key order, and
/// becomes the engine's order, merged as the engine merges it; returns how many are kept.
///
/// Only within a run of keys closer than `gap` can the engine's order differ from the keys'
/// or a split merge with its neighbour, and near the seam a split just below angle 0 may be
/// the engine's first (its angle rounds to a turn, which is 0). So the angles are taken of the
/// runs' splits and of those near the seam alone: each run is sorted by them, the last run's
/// splits at angle 0 are moved to the front, and the engine's merge — each split against the
/// last kept, then the last against the first across the turn — compares angles where both
/// are known; elsewhere the two lie in different runs, at least the gap apart, and both stay.
fn order_runs(
    splits: &[Split],
    at: &mut [u16],
    angles: &mut [f64],
    gap: f64,
    tol: &Tolerance,
) -> usize {
    let n = splits.len();
    let key = |at: &[u16], k: usize| splits[usize::from(at[k])].key;
    // What the keys say before any sorting: the first run and the last, whether the ends lie
    // close across the seam, and whether the last lies near it. (Keys above 2 lie below the
    // x-axis: a run reaching the seam holds none at or below 2, so its splits at angle ≤ π
    // are exactly those whose angle rounded to a turn.)
    let mut head = 1;
    while head < n && key(at, head) - key(at, head - 1) < gap {
        head += 1;
    }
    let mut tail = n - 1;
    while tail > 0 && key(at, tail) - key(at, tail - 1) < gap {
        tail -= 1;
    }
    let across = key(at, 0) + 4.0 - key(at, n - 1) < gap;
    let seam = key(at, n - 1) > 4.0 - gap;
    // NaN: not taken.
    for &a in &at[..n] {
        angles[usize::from(a)] = f64::NAN;
    }
    let take = |a: u16, angles: &mut [f64]| {
        angles[usize::from(a)] = splits[usize::from(a)].angle();
    };
    // Each run's angles taken and the run sorted by them (a run's sorting leaves the keys
    // after it in place).
    let mut k = 0;
    while k < n {
        let mut end = k + 1;
        while end < n && key(at, end) - key(at, end - 1) < gap {
            end += 1;
        }
        if end - k > 1 {
            for &a in &at[k..end] {
                take(a, angles);
            }
            at[k..end].sort_unstable_by(|&a, &b| {
                angles[usize::from(a)].total_cmp(&angles[usize::from(b)])
            });
        }
        k = end;
    }
    // (A split alone at either end keeps its place in the sorting above.)
    if across {
        take(at[0], angles);
        take(at[n - 1], angles);
    }
    if seam {
        take(at[n - 1], angles);
    }
    let taken = |a: u16| !angles[usize::from(a)].is_nan();
    let angle = |a: u16| angles[usize::from(a)];
    // The last run's splits at angle 0 (the first of it, sorted) go to the front, into the
    // first run.
    let wrapped = if seam {
        at[tail..n].iter().take_while(|&&a| angle(a) <= PI).count()
    } else {
        0
    };
    if tail > 0 && wrapped > 0 {
        at[..tail + wrapped].rotate_right(wrapped);
        let first = (wrapped + head).min(n);
        at[..first].sort_unstable_by(|&a, &b| angle(a).total_cmp(&angle(b)));
    }
    // The engine's merge.
    let merges = |a: u16, b: u16| taken(a) && taken(b) && (angle(a) - angle(b)).abs() <= tol.angle;
    let mut kept = 1;
    for r in 1..n {
        if !merges(at[r], at[kept - 1]) {
            at[kept] = at[r];
            kept += 1;
        }
    }
    let (first, last) = (at[0], at[kept - 1]);
    if kept > 1 && taken(first) && taken(last) && angle(first) + TAU - angle(last) <= tol.angle {
        kept -= 1;
    }
    kept
}

/// How far the midpoint from [`Piece::bisector`] can be from the engine's
/// `point_at(½(a + b))`, per unit of `radius + |centre|`: both are the same direction to
/// within a few rounding units of the angles (which reach 4π), plus the rounding of adding the
/// centre; the ends' directions are unit vectors only to within [`UNIT`] (about 20 units in
/// the last place), which turns their sum or difference by at most about as much. Twenty times
/// the total.
pub(crate) const MIDPOINT: f64 = 1e-13;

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
/// The argument also takes for granted what [`arrange`] checks before counting (and the
/// membership's [`counts`](Membership::counts): for annuli, every outer circle a circle and
/// holes no larger than their disks): no coincident circles, and the engine's tolerance far
/// above the midpoints' uncertainty (`tol.length > 10e`), so that circles that do not cross
/// are apart by more than it. An independent review found inputs breaking each of
/// the last two before they were checked (`tests/kernel_counting.rs`); within them, 2 million
/// adversarial hands gave no disagreement, and the thresholds hold with 1e8 to spare.
pub(crate) fn crossing_weight(a: &Circle, b: &Circle, ps: [Point; 2], inv_size2: f64) -> f64 {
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
pub(crate) const COUNTING: f64 = 4e-22;

/// How far `v / r` may be from a unit vector for [`Split::at`] to take it as one: about 20
/// units in the last place.
const UNIT: f64 = 4e-15;

/// Relative margin for comparing distances through their squares: a thousand times the
/// rounding of `x² + y²` and of the norm (a few units in the last place, ~1e-16).
pub(crate) const ROUNDING: f64 = 1e-13;

/// The squared distances from a centre that are certainly below, or certainly above, a radius
/// `r` as the norm sees it, for every point within `e` of the one measured:
/// `(r − e − ROUNDING·r)²` and `(r + e + ROUNDING·r)²`.
#[derive(Debug, Clone, Copy)]
pub struct Band {
    below: f64,
    above: f64,
}

impl Band {
    /// A band that decides nothing.
    pub const UNDECIDED: Band = Band {
        below: f64::NEG_INFINITY,
        above: f64::INFINITY,
    };

    /// The band about `r` for points known to within `e`; undecided where the squares could
    /// overflow or underflow, or `e` is not small beside `r`.
    pub fn new(r: f64, e: f64) -> Band {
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
    pub fn compare(&self, v: Point) -> Option<bool> {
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
pub(crate) fn below(v: Point, r: f64, e: f64) -> Option<bool> {
    Band::new(r, e).compare(v)
}

/// Exactly the engine's `v.norm() <= r`, mostly without its square root.
pub(crate) fn norm_at_most(v: Point, r: f64) -> bool {
    below(v, r, 0.0).unwrap_or_else(|| v.norm() <= r)
}

/// Exactly the engine's `v.norm() >= r`, mostly without its square root.
pub(crate) fn norm_at_least(v: Point, r: f64) -> bool {
    if r <= 0.0 && v.x.is_finite() && v.y.is_finite() {
        return true;
    }
    below(v, r, 0.0).map_or_else(|| v.norm() >= r, |b| !b)
}

/// Exactly the engine's `(v.norm() − r).abs() <= t`: `|v|` within `t` of `r`.
pub(crate) fn near(v: Point, r: f64, t: f64) -> bool {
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

/// The working arrays of one call, for `m` circles with at most `s` splits each.
pub(crate) struct Parts<'a> {
    group: &'a mut [usize],
    /// Whether each circle coincides with no other.
    alone: &'a mut [bool],
    snapped: &'a mut [Circle],
    bands: &'a mut [Band],
    fate: &'a mut [Option<u64>],
    inv_radius: &'a mut [f64],
    weakest: &'a mut [f64],
    /// Each circle's arc, for a region bounded on arcs (`None`: the whole circle).
    arcs: &'a mut [Option<ArcKeys>],
    /// `m` rows of `s`.
    splits: &'a mut [Split],
    count: &'a mut [usize],
    on: &'a mut [usize],
    /// The groups' leaders, in order (the first `n` of them).
    leaders: &'a mut [usize],
    /// For at most 64 circles, each one's partners in named tangencies, as bits.
    partners: &'a mut [u64],
    at: &'a mut [u16],
    packed: &'a mut [u64],
    angles: &'a mut [f64],
}

/// Where [`arrange`] keeps its working arrays.
pub(crate) trait Storage {
    /// Arrays for `m` circles with at most `s` splits each, or `None` if they do not fit.
    fn parts(&mut self, m: usize, s: usize) -> Option<Parts<'_>>;
}

/// Fixed arrays for at most `C` circles of at most `S` splits each: nothing on the heap.
pub(crate) struct Stack<const C: usize, const S: usize> {
    group: [usize; C],
    alone: [bool; C],
    snapped: [Circle; C],
    bands: [Band; C],
    fate: [Option<u64>; C],
    inv_radius: [f64; C],
    weakest: [f64; C],
    arcs: [Option<ArcKeys>; C],
    splits: [[Split; S]; C],
    count: [usize; C],
    on: [usize; C],
    leaders: [usize; C],
    partners: [u64; C],
    at: [u16; S],
    packed: [u64; S],
    angles: [f64; S],
}

impl<const C: usize, const S: usize> Stack<C, S> {
    /// Arrays ready for use (their contents are written before they are read).
    pub(crate) fn new() -> Self {
        Stack {
            group: [0; C],
            alone: [true; C],
            snapped: [Circle::new(Point::default(), 0.0); C],
            bands: [Band::UNDECIDED; C],
            fate: [None; C],
            inv_radius: [0.0; C],
            weakest: [0.0; C],
            arcs: [None; C],
            splits: [[Split::NONE; S]; C],
            count: [0; C],
            on: [0; C],
            leaders: [0; C],
            partners: [0; C],
            at: [0; S],
            packed: [0; S],
            angles: [0.0; S],
        }
    }
}

impl<const C: usize, const S: usize> Storage for Stack<C, S> {
    fn parts(&mut self, m: usize, s: usize) -> Option<Parts<'_>> {
        (m <= C && s <= S).then(|| Parts {
            group: &mut self.group[..m],
            alone: &mut self.alone[..m],
            snapped: &mut self.snapped[..m],
            bands: &mut self.bands[..m],
            fate: &mut self.fate[..m],
            inv_radius: &mut self.inv_radius[..m],
            weakest: &mut self.weakest[..m],
            arcs: &mut self.arcs[..m],
            splits: &mut self.splits.as_flattened_mut()[..m * S],
            count: &mut self.count[..m],
            on: &mut self.on[..m],
            leaders: &mut self.leaders[..m],
            partners: &mut self.partners[..m],
            at: &mut self.at[..],
            packed: &mut self.packed[..],
            angles: &mut self.angles[..],
        })
    }
}

/// Vectors, for any number of circles.
#[derive(Default)]
pub(crate) struct Heap {
    group: Vec<usize>,
    alone: Vec<bool>,
    snapped: Vec<Circle>,
    bands: Vec<Band>,
    fate: Vec<Option<u64>>,
    inv_radius: Vec<f64>,
    weakest: Vec<f64>,
    arcs: Vec<Option<ArcKeys>>,
    splits: Vec<Split>,
    count: Vec<usize>,
    on: Vec<usize>,
    leaders: Vec<usize>,
    partners: Vec<u64>,
    at: Vec<u16>,
    packed: Vec<u64>,
    angles: Vec<f64>,
}

impl Storage for Heap {
    fn parts(&mut self, m: usize, s: usize) -> Option<Parts<'_>> {
        self.group.resize(m, 0);
        self.alone.resize(m, true);
        self.snapped.resize(m, Circle::new(Point::default(), 0.0));
        self.bands.resize(m, Band::UNDECIDED);
        self.fate.resize(m, None);
        self.inv_radius.resize(m, 0.0);
        self.weakest.resize(m, 0.0);
        self.arcs.resize(m, None);
        self.splits.resize(m * s, Split::NONE);
        self.count.resize(m, 0);
        self.on.resize(m, 0);
        self.leaders.resize(m, 0);
        self.partners.resize(m, 0);
        self.at.resize(s, 0);
        self.packed.resize(s, 0);
        self.angles.resize(s, 0.0);
        Some(Parts {
            group: &mut self.group,
            alone: &mut self.alone,
            snapped: &mut self.snapped,
            bands: &mut self.bands,
            fate: &mut self.fate,
            inv_radius: &mut self.inv_radius,
            weakest: &mut self.weakest,
            arcs: &mut self.arcs,
            splits: &mut self.splits,
            count: &mut self.count,
            on: &mut self.on,
            leaders: &mut self.leaders,
            partners: &mut self.partners,
            at: &mut self.at,
            packed: &mut self.packed,
            angles: &mut self.angles,
        })
    }
}

/// A boundary arc as the core hands it over: the piece `piece` of candidate circle `index`,
/// with the region on its left (counter-clockwise if `forward`, the region inside).
pub(crate) struct Found<'a> {
    pub(crate) circle: Circle,
    pub(crate) index: usize,
    pub(crate) piece: &'a Piece,
    pub(crate) forward: bool,
}

/// What [`arrange`] does with what it finds.
pub(crate) trait Collector {
    /// Whether every piece of every circle must be classified at the engine's own midpoint
    /// (and shown to [`sample`](Self::sample)): then no fast path of the membership is used.
    const EVERY_PIECE: bool;

    /// A point where two candidate circles meet.
    fn vertex(&mut self, _p: Point) {}

    /// The engine's midpoint of a piece (only with [`EVERY_PIECE`](Self::EVERY_PIECE)).
    fn sample(&mut self, _p: Point) {}

    /// A boundary arc.
    fn arc(&mut self, found: Found<'_>, circles: &[Circle], membership: &impl Membership);

    /// A piece of candidate circle `i` that bounds the region along a lens thinner than the
    /// tolerance with circle `j`, before the rule of lenses keeps one of the two.
    fn lens(&mut self, _i: usize, _j: usize) {}
}

/// Traces the region of `membership` bounded by pieces of `circles` (and split at
/// `tangencies` too), handing every boundary arc to `collector`; `false` if `storage` cannot
/// hold the problem (then nothing was collected).
pub(crate) fn arrange(
    circles: &[Circle],
    tangencies: &[Tangency],
    membership: &impl Membership,
    tol: &Tolerance,
    storage: &mut impl Storage,
    collector: &mut impl Collector,
) -> bool {
    let m = circles.len();
    // Two meetings with every other circle, and the named tangencies.
    let s = 2 * m.saturating_sub(1) + tangencies.len();
    let Some(parts) = storage.parts(m, s) else {
        return false;
    };
    arrange_in(circles, tangencies, membership, tol, parts, s, collector);
    true
}

/// [`arrange`] in the arrays given.
fn arrange_in<C: Collector>(
    circles: &[Circle],
    tangencies: &[Tangency],
    membership: &impl Membership,
    tol: &Tolerance,
    parts: Parts<'_>,
    s: usize,
    collector: &mut C,
) {
    let m = circles.len();
    let fast = !C::EVERY_PIECE;
    let on_arcs = membership.bounds_on_arcs();
    let Parts {
        group,
        alone,
        snapped,
        bands,
        fate,
        inv_radius,
        weakest,
        arcs,
        splits,
        count,
        on,
        leaders,
        partners,
        at,
        packed,
        angles,
    } = parts;
    // A circle of radius within the tolerance is a point: it bounds nothing and cuts nothing.
    let live = |i: usize| circles[i].radius > tol.length;

    // Circles that coincide are one boundary curve: the first of each group stands for all.
    // Grouping is transitive (a circle coinciding with any member joins the group), so a
    // chain of nearly equal circles is one curve, never a tangle of phantom tangencies.
    for (i, g) in group.iter_mut().enumerate() {
        *g = i;
    }
    let mut grouped = false;
    alone.fill(true);
    // The live circles, in order (`on` is scratch until the pieces are classified).
    let lives = listed(on, (0..m).filter(|&i| live(i)));
    for (a, &i) in lives.iter().enumerate() {
        for &j in &lives[..a] {
            if coincident(&circles[i], &circles[j], tol) {
                grouped = true;
                alone[i] = false;
                alone[j] = false;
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
    for (s, &g) in snapped.iter_mut().zip(group) {
        *s = circles[g];
    }
    let snapped = &*snapped;
    let leader = |i: usize| live(i) && group[i] == i;
    let leaders = listed(leaders, (0..m).filter(|&i| leader(i)));
    // The circles group `i` stands for, written into `on`.
    let members = |i: usize, on: &mut [usize]| {
        if alone[i] {
            on[0] = i;
            return 1;
        }
        let mut n = 0;
        for (k, &g) in group.iter().enumerate() {
            if g == i {
                on[n] = k;
                n += 1;
            }
        }
        n
    };
    // Piece midpoints from `Piece::bisector` are within `e` of the engine's (see `MIDPOINT`).
    let size = circles
        .iter()
        .map(|c| c.radius + c.center.x.abs() + c.center.y.abs())
        .fold(0.0, f64::max);
    let e = MIDPOINT * size;
    if fast {
        for (band, c) in bands.iter_mut().zip(snapped) {
            *band = Band::new(c.radius, e);
        }
    }
    let bands = &*bands;
    // What the membership says of each leader as a whole: `None` if no piece of it can bound
    // the region (then it is not split, though its crossings still split the others).
    for (i, f) in fate.iter_mut().enumerate() {
        *f = if !leader(i) {
            None
        } else if fast {
            let n = members(i, on);
            membership.fate(i, &on[..n], snapped, e)
        } else {
            Some(u64::MAX)
        };
    }
    let fate = &*fate;
    let wanted = |k: usize| fate[k].is_some();
    // Where on each circle standing alone a region bounded on arcs can have its boundary.
    if on_arcs {
        for (i, a) in arcs.iter_mut().enumerate() {
            *a = (alone[i] && leader(i))
                .then(|| membership.arc_keys(i, wanted(i)))
                .flatten();
        }
    }
    let arcs = &*arcs;

    for (inv, c) in inv_radius.iter_mut().zip(circles) {
        *inv = 1.0 / c.radius;
    }
    count.fill(0);
    // The lightest `crossing_weight` of a crossing on each circle; 0 once a tangency splits it.
    weakest.fill(f64::INFINITY);
    let inv_size2 = 1.0 / (size * size);
    let mut push_split = |k: usize, split: Split, count: &mut [usize]| {
        splits[k * s + count[k]] = split;
        count[k] += 1;
    };
    let mut push = |k: usize, p: Point, source: usize, count: &mut [usize]| {
        push_split(k, Split::at(&circles[k], p, source), count);
    };
    // A named tangency between two groups stands for every meeting of those groups.
    let touching = |t: &Tangency| {
        (t.first < m && t.second < m && live(t.first) && live(t.second))
            .then(|| (group[t.first], group[t.second], t.point))
            .filter(|&(a, b, _)| a != b)
    };
    // Which pairs of groups are named, as bits (for at most 64 circles; else found by a scan).
    let bits = m <= 64;
    partners.fill(0);
    for (a, b, p) in tangencies.iter().filter_map(touching) {
        if bits {
            partners[a] |= 1 << b;
            partners[b] |= 1 << a;
        }
        collector.vertex(p);
        for (k, other) in [(a, b), (b, a)] {
            if wanted(k) {
                push(k, p, other, count);
                weakest[k] = 0.0;
            }
        }
    }
    // The leaders whose pieces are classified, in order (`on` is scratch again until then): a
    // pair of which neither is split adds nothing, so each leader meets every one below it if
    // it is split itself, and only those split otherwise.
    let split = listed(on, leaders.iter().copied().filter(|&i| wanted(i)));
    // How many of `split` lie below the current leader.
    let mut split_below = 0;
    for (a, &i) in leaders.iter().enumerate() {
        let below = if wanted(i) {
            split_below += 1;
            &leaders[..a]
        } else {
            &split[..split_below]
        };
        for &j in below {
            let named = || {
                if bits {
                    partners[i] >> j & 1 == 1
                } else {
                    tangencies
                        .iter()
                        .filter_map(touching)
                        .any(|(a, b, _)| (a, b) == (i, j) || (a, b) == (j, i))
                }
            };
            if !may_meet(&circles[i], &circles[j], tol) || named() {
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
            for &p in &points[..n] {
                collector.vertex(p);
            }
            for &p in &points[..n] {
                let (at_i, at_j) = (Split::at(&circles[i], p, j), Split::at(&circles[j], p, i));
                // A crossing off the arc of either circle, by more than the region's slack,
                // changes nothing along the other: that one bounds nothing near it, and this
                // one's pieces there are no boundary. (Only where both stand alone; `on_arcs`
                // first, so that a region without arcs compiles to no test.)
                if on_arcs
                    && let (Some(a), Some(b)) = (&arcs[i], &arcs[j])
                    && !(a.near(at_i.key) && b.near(at_j.key))
                {
                    continue;
                }
                for (k, split) in [(i, at_i), (j, at_j)] {
                    if wanted(k) {
                        push_split(k, split, count);
                    }
                }
            }
            for k in [i, j] {
                if wanted(k) {
                    weakest[k] = weakest[k].min(weight);
                }
            }
        }
    }

    // Counting crossings (see `crossing_weight`) needs every circle to be its own group, a
    // size whose powers stay in range, the engine's tolerance far above the midpoints'
    // uncertainty, a bit for every circle, and what the membership asks (`counts`).
    let simple = fast
        && m <= 64
        && (1e-60..1e60).contains(&size)
        && tol.length > 10.0 * e
        && !grouped
        && !on_arcs
        && membership.counts(circles);
    for i in 0..m {
        let Some(checks) = fate[i] else {
            continue;
        };
        let circle = circles[i];
        let n_on = members(i, on);
        let on = &on[..n_on];
        let row = &splits[i * s..i * s + count[i]];
        let (n, gap) = order(row, at, packed, angles, tol);
        let ends = |k: usize| row[usize::from(at[k])];
        // Which candidate circles' disks the current piece's midpoint lies in, kept by
        // counting crossings where that is certain (`None`: each piece is classified alone).
        let mut inside: Option<u64> = None;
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
            // A region bounded on arcs is classified, by the engine and the kernels alike, at
            // the midpoint from the ends' directions, the point its `may_bound` is asked at.
            let bisector = on_arcs.then(|| piece.bisector(inv_radius[i]));
            let bisected = bisector.map(|dir| circle.center + dir * circle.radius);
            let exact = || {
                let mid = bisected.unwrap_or_else(|| {
                    let (a, b) = piece.angles();
                    circle.point_at(0.5 * (a + b))
                });
                (mid, membership.piece_sides(mid, on, snapped))
            };
            let near = || {
                let mid = bisected.unwrap_or_else(|| {
                    circle.center + piece.bisector(inv_radius[i]) * circle.radius
                });
                membership
                    .sides_near(mid, on, checks, snapped, bands)
                    .unwrap_or_else(|| exact().1)
            };
            if counting && k == 0 {
                let mid = circle.center + piece.bisector(inv_radius[i]) * circle.radius;
                inside = membership.disks_holding(mid, i, checks, snapped, bands);
            } else if let Some(bits) = inside.as_mut() {
                // Past a crossing with circle `source`, into or out of its disk.
                *bits ^= 1 << piece.a.source;
            }
            // A piece the region says cannot bound it is skipped, unclassified.
            if let (Some(mid), Some(dir)) = (bisected, bisector)
                && !arcs[i].map_or_else(
                    || membership.may_bound(i, on, mid),
                    |a| a.bounds(key_of(dir)),
                )
            {
                // (The engine still sees the piece's midpoint: a point of the candidates.)
                if !fast {
                    collector.sample(mid);
                }
                continue;
            }
            // A piece between two crossings with one other circle so close that the lens between
            // the two circles' pieces is thinner than the tolerance: both pieces are decided
            // at their arcs' middles, alike in the engine and the kernels, and where both
            // bound the region the same way along the lens only the lower circle's counts
            // (Green's sum would count the stretch twice).
            let lens = (!grouped && !piece.whole)
                .then(|| lens_partner(&piece, i, circles, tol))
                .flatten();
            let sides = if lens.is_some() {
                let mid = lens_middle(&circle, piece.a.v, piece.b.v);
                if !fast {
                    collector.sample(mid);
                }
                membership.sides(mid, on, snapped)
            } else if let Some(bits) = inside {
                let sides = membership.counted_sides(bits, i, checks, snapped);
                debug_assert_eq!(
                    sides,
                    near(),
                    "counting crossings disagrees with the midpoint on circle {i}, piece {k}"
                );
                sides
            } else if fast {
                near()
            } else {
                let (mid, sides) = exact();
                collector.sample(mid);
                sides
            };
            let Some(forward) = direction(sides) else {
                continue;
            };
            if let Some(j) = lens {
                collector.lens(i, j);
            }
            if let Some(j) = lens.filter(|&j| j < i) {
                let partner = circles[j];
                let (a, b) = (circle.center + piece.a.v, circle.center + piece.b.v);
                let (va, vb) = (a - partner.center, b - partner.center);
                let theirs = membership.sides(lens_middle(&partner, va, vb), &[j], snapped);
                // Counter-clockwise on both runs the same way where their normals agree.
                let aligned = piece.a.v.dot(va) > 0.0;
                if direction(theirs).is_some_and(|f| (f == forward) == aligned) {
                    continue;
                }
            }
            collector.arc(
                Found {
                    circle,
                    index: i,
                    piece: &piece,
                    forward,
                },
                circles,
                membership,
            );
        }
    }
}

/// The indices `items` gives, written in order to the front of `out`, which holds them all.
fn listed(out: &mut [usize], items: impl Iterator<Item = usize>) -> &[usize] {
    let mut n = 0;
    for i in items {
        out[n] = i;
        n += 1;
    }
    &out[..n]
}

/// The arc with the region on its left, from a piece's sides `(inside, outside)`:
/// counter-clockwise (`true`) where the region is inside the circle, clockwise where it is
/// outside; `None` where the piece bounds nothing.
fn direction(sides: (bool, bool)) -> Option<bool> {
    match sides {
        (true, false) => Some(true),
        (false, true) => Some(false),
        _ => None,
    }
}

/// The other circle `j` whose two crossings with circle `i` are `piece`'s ends, where the piece
/// is the short arc between them (counter-clockwise, less than a quarter turn) and the lens
/// between the two circles' arcs there is thinner than the tolerance: `h²·(1/r_i + 1/r_j)/2`
/// for half the chord `h` (the two sagittas), at most.
fn lens_partner(piece: &Piece, i: usize, circles: &[Circle], tol: &Tolerance) -> Option<usize> {
    let j = usize::from(piece.a.source);
    if j == i || piece.b.source != piece.a.source || j >= circles.len() {
        return None;
    }
    let (a, b) = (piece.a.v, piece.b.v);
    if !(cross(a, b) > 0.0 && a.dot(b) > 0.0) {
        return None;
    }
    let d = b - a;
    let h2 = 0.25 * d.dot(d);
    let (ri, rj) = (circles[i].radius, circles[j].radius);
    (0.5 * h2 * (1.0 / ri + 1.0 / rj) <= tol.length).then_some(j)
}

/// The middle of the short arc of `circle` between the directions `va` and `vb` from its
/// centre.
fn lens_middle(circle: &Circle, va: Point, vb: Point) -> Point {
    let s = va + vb;
    circle.center + s * (circle.radius / s.norm())
}

/// The engine's collector: every arc as an [`Arc`], every meeting of circles and every
/// piece's midpoint, for an [`ArcRegion`].
#[derive(Default)]
pub(crate) struct Boundary {
    arcs: Vec<Arc>,
    vertices: Vec<Point>,
    samples: Vec<Point>,
}

impl Collector for Boundary {
    const EVERY_PIECE: bool = true;

    fn vertex(&mut self, p: Point) {
        self.vertices.push(p);
    }

    fn sample(&mut self, p: Point) {
        self.samples.push(p);
    }

    fn arc(&mut self, found: Found<'_>, _: &[Circle], _: &impl Membership) {
        let (a, b) = found.piece.angles();
        let (start, sweep) = if found.forward {
            (a, b - a)
        } else {
            (normalize(b), a - b)
        };
        self.arcs.push(Arc {
            circle: found.circle,
            index: found.index,
            start,
            sweep,
        });
    }
}

impl Boundary {
    /// The region: its arcs, with area (Green's theorem from `origin`), perimeter and box.
    pub(crate) fn region(self, origin: Point) -> ArcRegion {
        let area: f64 = self.arcs.iter().map(|a| a.green_term(origin)).sum();
        let perimeter = self.arcs.iter().map(Arc::length).sum();
        let bbox = arcs_bbox(&self.arcs);
        ArcRegion {
            arcs: self.arcs,
            area: area.max(0.0),
            perimeter,
            bbox,
            vertices: self.vertices,
            samples: self.samples,
        }
    }
}

/// The kernels' collector: Green's sum over the arcs, and whether the region has interior —
/// a point the engine's interior search would try lies in the region farther than the
/// tolerance from every circle (the engine's test for
/// [`Outcome::Region`](crate::Outcome::Region)).
pub(crate) struct AreaSum {
    origin: Point,
    tol: Tolerance,
    area: f64,
    has_interior: bool,
}

impl AreaSum {
    /// An empty sum, taken from `origin` (the engine's: the first circle's centre).
    pub(crate) fn new(origin: Point, tol: &Tolerance) -> AreaSum {
        AreaSum {
            origin,
            tol: *tol,
            area: 0.0,
            has_interior: false,
        }
    }

    /// The area: Green's sum, or 0 unless the region has interior.
    pub(crate) fn area(&self) -> f64 {
        if self.has_interior {
            self.area.max(0.0)
        } else {
            0.0
        }
    }

    /// Green's sum over the arcs so far, and whether one of them proved interior.
    pub(crate) fn sum(&self) -> (f64, bool) {
        (self.area, self.has_interior)
    }
}

impl Collector for AreaSum {
    const EVERY_PIECE: bool = false;

    fn arc(&mut self, found: Found<'_>, circles: &[Circle], membership: &impl Membership) {
        let Found {
            circle,
            piece,
            forward,
            ..
        } = found;
        // Until the interior is proven, arcs are needed as the engine has them, to the bit,
        // for its interior search; their angles give the sweep too.
        let engine = (!self.has_interior).then(|| piece.angles());
        let sweep = engine.map_or_else(|| piece.sweep(), |(a, b)| b - a);
        self.area += if forward {
            green_term(&circle, sweep, piece.a.v, piece.b.v, self.origin)
        } else {
            green_term(&circle, -sweep, piece.b.v, piece.a.v, self.origin)
        };
        if let Some((a, b)) = engine {
            let (start, sweep) = if forward {
                (a, b - a)
            } else {
                (normalize(b), a - b)
            };
            self.has_interior =
                proves_interior(&circle, start, sweep, circles, membership, &self.tol);
        }
    }
}

/// Green's-theorem contribution `½ ∮ (x dy − y dx)` of the arc of `circle` through `sweep`
/// from the direction of `from` to the direction of `to` (the ends' offsets from the centre),
/// coordinates from `origin`: the formula of [`Arc::green_term`],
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
/// circle: the engine's [`interior_point`](crate::region::interior_point) for one arc,
/// stopped at the first success.
fn proves_interior(
    circle: &Circle,
    start: f64,
    sweep: f64,
    circles: &[Circle],
    membership: &impl Membership,
    tol: &Tolerance,
) -> bool {
    let arc = Arc {
        circle: *circle,
        index: 0,
        start,
        sweep,
    };
    for p in interior_candidates(&arc, circles, tol) {
        // The engine's clearance, min |d − r| over live circles, above the tolerance.
        let clear = !circles
            .iter()
            .filter(|c| c.radius > tol.length)
            .any(|c| near(p - c.center, c.radius, tol.length));
        if clear && membership.contains(p) {
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    //! The fast arithmetic against the engine's, at the thresholds themselves.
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
        // A review's case: on this circle a split at angle 0 has `v·(1/r)` a hair above 1,
        // whose key as `1 − cos` of that unit vector was a hair below 0 and sorted last.
        let circle = Circle::new(
            Point::new(-0.48785370230679925, -0.5977842688646011),
            0.18917779088913808,
        );
        let splits: Vec<Split> = [0.0, 0.5 * PI, 1.5 * PI]
            .iter()
            .map(|&a| Split::at(&circle, circle.point_at(a), 0))
            .collect();
        let (mut at, mut packed, mut scratch) = ([0u16; 16], [0u64; 16], [0.0; 16]);
        let (kept, _) = order(&splits, &mut at, &mut packed, &mut scratch, &tol);
        assert_eq!(&at[..kept], &[0, 1, 2]);
        for case in 0..20_000 {
            // Circles of every size and place, so that `v·(1/r)` rounds either way.
            let circle = if case % 2 == 0 {
                Circle::new(Point::new(0.3, -0.2), 0.7)
            } else {
                Circle::new(
                    Point::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0)),
                    rng.random_range(0.01..2.0),
                )
            };
            let n = rng.random_range(1..=12);
            let mut angles: Vec<f64> = Vec::new();
            for _ in 0..n {
                let a = match rng.random_range(0..8) {
                    // Near angle 0, either side.
                    0 => rng.random_range(-3e-9..3e-9),
                    // Just below it, by so little that the engine's angle rounds to a turn.
                    7 => rng.random_range(-1e-15..0.0),
                    // Near an earlier one: within, about, or beyond the tolerance, and about
                    // the gap past which the keys alone decide (four tolerances).
                    1 if !angles.is_empty() => {
                        angles[angles.len() - 1] + rng.random_range(-6.0..6.0) * tol.angle
                    }
                    // An earlier one again, or a few units in the last place from it (the
                    // same key, or keys that differ only in the bits the sort gives the index).
                    2 if !angles.is_empty() => {
                        let earlier = angles[rng.random_range(0..angles.len())];
                        earlier * (1.0 + rng.random_range(-8.0f64..8.0).round() * f64::EPSILON)
                    }
                    // Angle 0 itself, or a quarter turn's multiple.
                    3 => [0.0, 0.5 * PI, PI, 1.5 * PI][rng.random_range(0..4)],
                    _ => rng.random_range(-PI..PI),
                };
                angles.push(a);
            }
            let splits: Vec<Split> = angles
                .iter()
                .map(|&a| Split::at(&circle, circle.point_at(a), 0))
                .collect();
            let engine = engine_order(splits.iter().map(Split::angle).collect(), &tol);
            let (mut at, mut packed, mut scratch) = ([0u16; 16], [0u64; 16], [0.0; 16]);
            let (kept, _) = order(&splits, &mut at, &mut packed, &mut scratch, &tol);
            let ours: Vec<f64> = at[..kept]
                .iter()
                .map(|&k| splits[usize::from(k)].angle())
                .collect();
            assert_eq!(ours, engine, "{angles:?}");
        }
    }
}
