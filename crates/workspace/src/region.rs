//! The arc-region engine: a plane region bounded by circular arcs, traced exactly.
//!
//! Given candidate boundary circles and a membership predicate, [`trace`] splits every circle
//! at its crossings with the others, keeps the pieces with the region on exactly one side,
//! orients them with the region on their left (counter-clockwise where the region is inside the
//! circle, clockwise where it is outside) and sums Green's theorem over them in closed form:
//! for the arc of the circle about `(c_x, c_y)` of radius `r` from angle `a` to `b`,
//!
//! ```text
//!     ½ ∮ (x dy − y dx) = ½ [ r²(b − a) + r c_x (sin b − sin a) − r c_y (cos b − cos a) ]
//! ```
//!
//! No polygons and no grids; the only approximations are f64 arithmetic and the [`Tolerance`].

use std::f64::consts::TAU;

use serde::Serialize;

use crate::arrangement::{ArcKeys, Band, Boundary, Heap, arrange, norm_at_most};
use crate::geometry::{Circle, Point, normalize_angle};
use crate::tolerance::Tolerance;

/// Which side of a circle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// Inside the circle (towards its centre).
    Inside,
    /// Outside the circle.
    Outside,
}

/// What the engine needs to know of a region.
pub trait Membership {
    /// Whether the region holds the points just to `side` of `point`, where `point` lies on
    /// the candidate circles `on` (one circle, or several that coincide) and on no other.
    ///
    /// `circles` are the candidates as the engine sees them: circles it found to coincide are
    /// snapped to one, and the answer must be decided with these, not the caller's originals,
    /// so that every decision the engine makes rests on the same geometry.
    fn contains_beside(&self, point: Point, on: &[usize], side: Side, circles: &[Circle]) -> bool;

    /// Whether `point` lies in the closed region, within the tolerance.
    fn contains(&self, point: Point) -> bool;

    /// [`contains_beside`](Self::contains_beside) for both sides at once, `(inside, outside)`:
    /// a region may answer both with one pass.
    fn sides(&self, point: Point, on: &[usize], circles: &[Circle]) -> (bool, bool) {
        (
            self.contains_beside(point, on, Side::Inside, circles),
            self.contains_beside(point, on, Side::Outside, circles),
        )
    }

    /// The sides of a piece of the candidate circles `on` whose midpoint is `point`, as the
    /// engine and the kernels classify it: [`sides`](Self::sides) (the default), or what a
    /// region knows to be the same at a piece's midpoint. (Where two circles' pieces bound a
    /// lens thinner than the tolerance, [`sides`](Self::sides) decides, at the lens's middle.)
    fn piece_sides(&self, point: Point, on: &[usize], circles: &[Circle]) -> (bool, bool) {
        self.sides(point, on, circles)
    }

    /// A fast path of the area kernels (see [`arrangement`](crate::arrangement)): `None` if no
    /// piece of candidate circle `i` (which stands for the circles `on`) can bound the region,
    /// whichever its midpoint, to within `e`; otherwise bits of the region's own (passed to
    /// [`sides_near`](Self::sides_near)). The default says nothing.
    fn fate(&self, _i: usize, _on: &[usize], _circles: &[Circle], _e: f64) -> Option<u64> {
        Some(u64::MAX)
    }

    /// A fast path of the area kernels: [`sides`](Self::sides) at every point within `e` of
    /// `point` (a piece's midpoint, so computed), if they all agree; `None` if they might
    /// not, or the region cannot tell (the default). `fate` is what [`fate`](Self::fate) said
    /// of the circle; `bands` decide, for each candidate circle, whether every point within
    /// `e` of a point is certainly inside it or outside. A piece that certainly bounds nothing
    /// (the same on both sides) may be answered `(false, false)` whichever that is: the kernels
    /// keep boundary arcs only.
    fn sides_near(
        &self,
        _point: Point,
        _on: &[usize],
        _fate: u64,
        _circles: &[Circle],
        _bands: &[Band],
    ) -> Option<(bool, bool)> {
        None
    }

    /// Whether the region's boundary can run along candidate circle `i` (which stands for the
    /// circles `on`) at `point`, a point of it between two splits: `false` where the region
    /// knows the circle bounds nothing (for fingers with limits, off the arcs of it that are
    /// images of the edges of the joints' domain). The answer must be the same at every point
    /// of a piece but its ends, for any piece between two splits; a piece it refuses is skipped
    /// by the engine and the kernels alike, unclassified. The default: everywhere.
    fn may_bound(&self, _i: usize, _on: &[usize], _point: Point) -> bool {
        true
    }

    /// For a region bounded on arcs ([`bounds_on_arcs`](Self::bounds_on_arcs)): where on
    /// candidate circle `i` (standing for itself alone) the boundary can lie, as the keys of
    /// its points — [`may_bound`](Self::may_bound) for the circle, asked of it no more — and
    /// that arc widened by a slack: a crossing of two such circles splits them only where it
    /// lies on both widened arcs. The widening must cover the rounding of the crossings at the
    /// arcs' ends (corners, where two of one finger's circles meet), so that every arc's ends
    /// are splits; off either arc no piece of the other changes sides there. Asked by the
    /// engine and the kernels alike. `None` (the default): the whole circle, split at every
    /// crossing. With `pieces` false no piece of the circle is classified (its
    /// [`fate`](Self::fate) gave it up), and only the widened arc is asked: the arc itself
    /// may be left the whole circle.
    fn arc_keys(&self, _i: usize, _pieces: bool) -> Option<ArcKeys> {
        None
    }

    /// Whether [`may_bound`](Self::may_bound) or [`arc_keys`](Self::arc_keys) ever say no:
    /// if not (the default), neither is asked, and pieces are classified at the engine's
    /// midpoint of their end angles; if so, at the midpoint of their ends' directions.
    fn bounds_on_arcs(&self) -> bool {
        false
    }

    /// A fast path of the area kernels: whether this region's pieces may be classified by
    /// counting crossings along a circle (see
    /// [`crossing_weight`](crate::arrangement::crossing_weight)), given its candidate
    /// `circles`: [`disks_holding`](Self::disks_holding) and
    /// [`counted_sides`](Self::counted_sides) then say how. The default: no.
    fn counts(&self, _circles: &[Circle]) -> bool {
        false
    }

    /// For counting crossings: the candidate circles (a bit set) whose disks hold `point`, the
    /// midpoint of the first piece of circle `i`, if that is certain for every point within
    /// `e` of it (by `bands`, as in [`sides_near`](Self::sides_near)); `None` otherwise (the
    /// default).
    fn disks_holding(
        &self,
        _point: Point,
        _i: usize,
        _fate: u64,
        _circles: &[Circle],
        _bands: &[Band],
    ) -> Option<u64> {
        None
    }

    /// For counting crossings: the sides of a piece of circle `i` the region holds, from the
    /// disks its midpoint lies in (`inside`, kept from [`disks_holding`](Self::disks_holding)
    /// by flipping a circle's bit at each crossing with it).
    fn counted_sides(
        &self,
        _inside: u64,
        _i: usize,
        _fate: u64,
        _circles: &[Circle],
    ) -> (bool, bool) {
        (false, false)
    }
}

/// A piece of boundary: an arc of one candidate circle, oriented with the region on its left.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Arc {
    /// The circle the arc lies on.
    pub circle: Circle,
    /// Index of that circle among the candidates.
    pub index: usize,
    /// Starting angle, radians, in `[0, 2π)`.
    pub start: f64,
    /// Signed sweep, radians: positive counter-clockwise (region inside the circle),
    /// negative clockwise (region outside).
    pub sweep: f64,
}

impl Arc {
    /// Which side of its circle the region lies on.
    pub fn region_side(&self) -> Side {
        if self.sweep >= 0.0 {
            Side::Inside
        } else {
            Side::Outside
        }
    }

    /// The angle where the arc ends.
    pub fn end(&self) -> f64 {
        self.start + self.sweep
    }

    /// The point at fraction `t` ∈ [0, 1] along the arc.
    pub fn point_at(&self, t: f64) -> Point {
        self.circle.point_at(self.start + t * self.sweep)
    }

    /// The distance from `p` to the arc: to its circle where `p`'s direction from the centre
    /// falls within the arc, else to the nearer end.
    pub fn distance_to(&self, p: Point) -> f64 {
        let w = p - self.circle.center;
        let (lo, width) = if self.sweep >= 0.0 {
            (self.start, self.sweep)
        } else {
            (self.end(), -self.sweep)
        };
        if normalize_angle(w.angle() - lo) <= width {
            (w.norm() - self.circle.radius).abs()
        } else {
            p.distance(self.point_at(0.0))
                .min(p.distance(self.point_at(1.0)))
        }
    }

    /// Length of the arc.
    pub fn length(&self) -> f64 {
        self.circle.radius * self.sweep.abs()
    }

    /// Green's-theorem contribution `½ ∮ (x dy − y dx)`, coordinates taken from `origin`.
    pub fn green_term(&self, origin: Point) -> f64 {
        let c = self.circle.center - origin;
        let r = self.circle.radius;
        let (a, b) = (self.start, self.end());
        0.5 * (r * r * self.sweep + r * c.x * (b.sin() - a.sin()) - r * c.y * (b.cos() - a.cos()))
    }

    /// Whether the arc may come within `margin` of the box `b` (`[min_x, min_y, max_x,
    /// max_y]`): `false` only where it certainly does not, its bounding box apart from the box
    /// grown by `margin`, or its circle passing wholly inside or outside that grown box's
    /// nearest and farthest points.
    pub fn may_meet_box(&self, b: [f64; 4], margin: f64) -> bool {
        let a = self.bbox();
        let grown = [b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin];
        if a[2] < grown[0] || a[0] > grown[2] || a[3] < grown[1] || a[1] > grown[3] {
            return false;
        }
        let c = self.circle.center;
        let near = Point::new(
            c.x.clamp(grown[0], grown[2]) - c.x,
            c.y.clamp(grown[1], grown[3]) - c.y,
        )
        .norm();
        let far = Point::new(
            (c.x - grown[0]).abs().max((c.x - grown[2]).abs()),
            (c.y - grown[1]).abs().max((c.y - grown[3]).abs()),
        )
        .norm();
        near <= self.circle.radius && self.circle.radius <= far
    }

    /// The arc's bounding box `[min_x, min_y, max_x, max_y]`: its ends and the extreme points
    /// of the circle (angles 0, π/2, π, 3π/2) that it passes.
    pub fn bbox(&self) -> [f64; 4] {
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut add = |p: Point| {
            b[0] = b[0].min(p.x);
            b[1] = b[1].min(p.y);
            b[2] = b[2].max(p.x);
            b[3] = b[3].max(p.y);
        };
        add(self.point_at(0.0));
        add(self.point_at(1.0));
        let (lo, hi) = if self.sweep >= 0.0 {
            (self.start, self.end())
        } else {
            (self.end(), self.start)
        };
        for k in 0..4 {
            let theta = k as f64 * TAU / 4.0;
            // The extreme angle, shifted into [lo, lo + 2π).
            let shifted = lo + normalize_angle(theta - lo);
            if shifted <= hi {
                add(self.circle.point_at(theta));
            }
        }
        b
    }
}

/// A traced region: its oriented boundary arcs and the measures they give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArcRegion {
    /// The boundary, each arc with the region on its left.
    pub arcs: Vec<Arc>,
    /// Area by Green's theorem over the arcs.
    pub area: f64,
    /// Total length of the boundary.
    pub perimeter: f64,
    /// `[min_x, min_y, max_x, max_y]` of the boundary, if there is one.
    pub bbox: Option<[f64; 4]>,
    /// Every point where two candidate circles meet (crossings and tangencies).
    pub vertices: Vec<Point>,
    /// The middle of every piece of every candidate circle between those points, boundary or
    /// not. Membership is the same all along a piece, so with [`vertices`](Self::vertices)
    /// these are where a region of zero area (a point, or a whole circle) must show.
    pub samples: Vec<Point>,
}

/// Two candidate circles known to touch at one point (by construction, not by computation):
/// the engine splits both there and looks for no other meeting of the pair.
///
/// Circles that touch internally by construction meet, after rounding, at two points a
/// root-of-rounding apart (about 1e-8 of the scale, above the tolerance) or not at all; naming
/// the point keeps the pieces where the geometry puts them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tangency {
    /// One circle, by candidate index.
    pub first: usize,
    /// The other.
    pub second: usize,
    /// Where they touch.
    pub point: Point,
}

impl ArcRegion {
    /// The distance from `p` to the nearest boundary arc (infinite without arcs).
    pub fn distance_to_boundary(&self, p: Point) -> f64 {
        self.arcs
            .iter()
            .map(|a| a.distance_to(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// The boundary with consecutive pieces of one circle joined: the engine cuts every circle
    /// wherever another crosses it, boundary or not, so one visible arc can be several pieces.
    /// Pieces join when one ends where the next starts, to [`Tolerance::RELATIVE`] radians
    /// (they share the cut's computed angle, up to a turn's rounding). Area and length are
    /// unchanged.
    pub fn merged_arcs(&self) -> Vec<Arc> {
        let meets = |from: f64, to: f64| {
            let gap = normalize_angle(to - from);
            gap.min(TAU - gap) <= Tolerance::RELATIVE
        };
        let mut out: Vec<Arc> = Vec::with_capacity(self.arcs.len());
        // The engine emits each circle's pieces together: join within each run.
        for run in self.arcs.chunk_by(|a, b| a.index == b.index) {
            let mut pieces: Vec<Arc> = run.to_vec();
            let mut joined = true;
            while joined {
                joined = false;
                'pairs: for i in 0..pieces.len() {
                    for j in 0..pieces.len() {
                        let (a, b) = (pieces[i], pieces[j]);
                        if i != j && (a.sweep >= 0.0) == (b.sweep >= 0.0) && meets(a.end(), b.start)
                        {
                            // a then b: one arc from a's start.
                            pieces[i].sweep += b.sweep;
                            pieces.remove(j);
                            joined = true;
                            break 'pairs;
                        }
                    }
                }
            }
            out.extend(pieces);
        }
        out
    }
}

/// The bounding box `[min_x, min_y, max_x, max_y]` of `arcs`, if there are any.
pub(crate) fn arcs_bbox(arcs: &[Arc]) -> Option<[f64; 4]> {
    arcs.iter().map(Arc::bbox).reduce(|a, b| {
        [
            a[0].min(b[0]),
            a[1].min(b[1]),
            a[2].max(b[2]),
            a[3].max(b[3]),
        ]
    })
}

/// Traces the region of `membership` whose boundary lies on `circles`.
pub fn trace(circles: &[Circle], membership: &impl Membership, tol: &Tolerance) -> ArcRegion {
    trace_with(circles, &[], membership, tol)
}

/// [`trace`], with pairs of circles whose one meeting point is known.
pub fn trace_with(
    circles: &[Circle],
    tangencies: &[Tangency],
    membership: &impl Membership,
    tol: &Tolerance,
) -> ArcRegion {
    let mut boundary = Boundary::default();
    // The heap holds any number of circles.
    arrange(
        circles,
        tangencies,
        membership,
        tol,
        &mut Heap::default(),
        &mut boundary,
    );
    boundary.region(circles.first().map_or(Point::default(), |c| c.center))
}

impl ArcRegion {
    /// The region without its spurs: an arc that leaves a point beside another arc, along that
    /// arc's circle, with more arcs leaving the point than arriving, and leads nowhere (no arc
    /// starts where it ends), or the reverse; area,
    /// perimeter and bounding box summed again. A boundary is closed curves, so at every
    /// vertex as many arcs arrive as leave; where circles run within rounding of each other
    /// for a stretch (two fingers whose swept circles are 13 tolerances apart, fuzzing's F8;
    /// ARCHITECTURE.md, "Tolerance"), the side tests along the stretch can accept one piece of
    /// boundary twice, once on each circle, and the copy that leads nowhere adds to Green's
    /// sum the wedge it spans from the origin. Ends meet within the tolerance's length (so an
    /// arc shorter than that is never a spur). `origin` is the point [`trace_with`] sums from
    /// (the first circle's centre).
    ///
    /// The total-orientation workspace uses it; the constant-orientation one does not, so
    /// that the allocation-free kernel decides exactly as the engine does (a threshold on
    /// distances between ends computed two ways would not, where vertices lie a tolerance
    /// apart), and there the copies' error is within the length tolerance's allowance (the
    /// kernel tests' near-twin case: 1.6e-2 of `tol.area`).
    pub fn without_spurs(mut self, origin: Point, tol: &Tolerance) -> ArcRegion {
        let ends: Vec<(Point, Point)> = self
            .arcs
            .iter()
            .map(|a| (a.point_at(0.0), a.point_at(1.0)))
            .collect();
        // An arc whose ends are within the tolerance of each other is a point here: it
        // neither counts at a vertex nor is dropped (fuzzing's F13: one 0.4 tolerances long
        // made its neighbour's start look like two arcs leaving).
        let mut spur: Vec<bool> = vec![false; ends.len()];
        let short: Vec<bool> = ends
            .iter()
            .map(|&(s, e)| s.distance(e) <= tol.length)
            .collect();
        // How many arcs not yet dropped start (`end` 0) or end (1) at `p`, other than `not`.
        let at = |p: Point, end: usize, spur: &[bool], not: usize| {
            (0..ends.len())
                .filter(|&j| {
                    let q = if end == 0 { ends[j].0 } else { ends[j].1 };
                    j != not && !spur[j] && !short[j] && q.distance(p) <= tol.length
                })
                .count()
        };
        // A copy: arc `k` leaves `p` (`end` 0; or reaches it, 1) beside another arc that does
        // the same, along that arc's circle (its middle within the tolerance of it), and more
        // arcs leave (reach) `p` than reach (leave) it. A lone arc whose next piece is missing
        // is a gap, not a copy, and stays.
        let copy = |k: usize, p: Point, end: usize, spur: &[bool]| {
            let middle = self.arcs[k].point_at(0.5);
            let beside = (0..ends.len()).any(|j| {
                let q = if end == 0 { ends[j].0 } else { ends[j].1 };
                let c = self.arcs[j].circle;
                j != k
                    && !spur[j]
                    && !short[j]
                    && q.distance(p) <= tol.length
                    && (middle.distance(c.center) - c.radius).abs() <= tol.length
            });
            beside && at(p, end, spur, usize::MAX) > at(p, 1 - end, spur, usize::MAX)
        };
        while let Some(k) = (0..ends.len()).find(|&k| {
            let (s, e) = ends[k];
            !spur[k]
                && !short[k]
                && ((at(e, 0, &spur, k) == 0 && copy(k, s, 0, &spur))
                    || (at(s, 1, &spur, k) == 0 && copy(k, e, 1, &spur)))
        }) {
            spur[k] = true;
        }
        if !spur.contains(&true) {
            return self;
        }
        let mut k = 0;
        self.arcs.retain(|_| {
            k += 1;
            !spur[k - 1]
        });
        self.area = self
            .arcs
            .iter()
            .map(|a| a.green_term(origin))
            .sum::<f64>()
            .max(0.0);
        self.perimeter = self.arcs.iter().map(Arc::length).sum();
        self.bbox = arcs_bbox(&self.arcs);
        self
    }
}

/// The point of the region farthest from its boundary (the centre of its largest inscribed
/// circle) and that distance, to `resolution`: no point of the region lies farther from the
/// boundary than the distance returned plus `resolution`, unless the search stopped at
/// [`DEEPEST_CELLS`] cells, which the third value then says (with the bound it reached).
///
/// Best-first branch and bound over squares of the bounding box: the distance to the boundary
/// changes by at most the distance moved, so no point of a square of half-side `h` about `c`
/// lies farther from the boundary than `d(c) + h·√2`; squares that cannot beat the best point
/// found by more than `resolution` are dropped, the others split in four. Only points that
/// `membership` holds count.
pub fn deepest_point(
    region: &ArcRegion,
    membership: &impl Membership,
    resolution: f64,
) -> Option<(Point, f64, Option<f64>)> {
    use std::cmp::Ordering;
    use std::collections::BinaryHeap;

    /// A square to look in: its centre, half-side and upper bound.
    struct Cell {
        centre: Point,
        half: f64,
        bound: f64,
    }
    impl PartialEq for Cell {
        fn eq(&self, other: &Self) -> bool {
            self.bound == other.bound
        }
    }
    impl Eq for Cell {}
    impl PartialOrd for Cell {
        fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
            Some(self.cmp(other))
        }
    }
    impl Ord for Cell {
        fn cmp(&self, other: &Self) -> Ordering {
            self.bound.total_cmp(&other.bound)
        }
    }

    let b = region.bbox?;
    if region.arcs.is_empty() {
        return None;
    }
    let depth = |p: Point| region.distance_to_boundary(p);
    // A square's bound. From a centre inside, `d(c) + h·√2`. From a centre outside, a point
    // of the square inside is at most `h·√2` from the boundary (the segment to the centre
    // crosses it), and a square whose centre is farther than `h·√2` from the boundary holds
    // none at all (`None`: dropped).
    let cell = |centre: Point, half: f64| {
        let (d, reach) = (depth(centre), half * std::f64::consts::SQRT_2);
        let bound = if membership.contains(centre) {
            d + reach
        } else if d <= reach {
            reach
        } else {
            return None;
        };
        Some(Cell {
            centre,
            half,
            bound,
        })
    };
    let mut best: Option<(Point, f64)> = None;
    let consider = |p: Point, best: &mut Option<(Point, f64)>| {
        let d = depth(p);
        if best.is_none_or(|(_, b)| d > b) && membership.contains(p) {
            *best = Some((p, d));
        }
    };
    // A point on the boundary's arcs' middles, pushed inward, seeds the search.
    for a in &region.arcs {
        let m = a.point_at(0.5);
        let inward = {
            let out = (m - a.circle.center) * (1.0 / a.circle.radius);
            if a.sweep >= 0.0 { -out } else { out }
        };
        consider(m + inward * (4.0 * resolution), &mut best);
    }
    let half = 0.5 * (b[2] - b[0]).max(b[3] - b[1]);
    let mut heap = BinaryHeap::new();
    heap.extend(cell(
        Point::new(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])),
        half,
    ));
    let mut cells = 0;
    while let Some(c) = heap.pop() {
        let found = best.map_or(0.0, |(_, d)| d);
        if c.bound <= found + resolution {
            break;
        }
        cells += 1;
        if cells > DEEPEST_CELLS {
            return best.map(|(p, d)| (p, d, Some(c.bound)));
        }
        consider(c.centre, &mut best);
        let h = 0.5 * c.half;
        for (dx, dy) in [(-h, -h), (h, -h), (-h, h), (h, h)] {
            heap.extend(cell(c.centre + Point::new(dx, dy), h));
        }
    }
    best.map(|(p, d)| (p, d, None))
}

/// The most squares [`deepest_point`] looks in. Where the deepest points form a ridge (an
/// annular sector between two concentric circles: its middle arc is deepest all along), the
/// certificate needs squares along the whole ridge at the resolution; the search stops here
/// instead (some 20 ms) and says how far from the deepest its answer may be.
pub const DEEPEST_CELLS: usize = 20_000;

/// A point strictly inside the region, with its clearance (its distance to the nearest
/// candidate circle, so that a clearance above the tolerance proves the region has interior).
///
/// From points along each boundary arc (its middle, quarters and eighths: one point alone can
/// fall where the region is thinnest), half way along the inward normal to the first candidate
/// circle the ray meets ([`interior_candidates`]); the candidate with the largest clearance
/// wins.
pub fn interior_point(
    region: &ArcRegion,
    circles: &[Circle],
    membership: &impl Membership,
    tol: &Tolerance,
) -> Option<(Point, f64)> {
    let live = || circles.iter().filter(|c| c.radius > tol.length);
    let mut best: Option<(Point, f64)> = None;
    for arc in &region.arcs {
        for p in interior_candidates(arc, circles, tol) {
            let clearance = live()
                .map(|c| (p.distance(c.center) - c.radius).abs())
                .fold(f64::INFINITY, f64::min);
            if best.is_none_or(|(_, c)| clearance > c) && membership.contains(p) {
                best = Some((p, clearance));
            }
        }
    }
    best
}

/// The points the interior search tries for one boundary arc: from points along it (its
/// middle, quarters and eighths), half way along the inward normal to the first live candidate
/// circle the ray meets. (The engine's [`interior_point`] keeps the one with the most
/// clearance; the area kernels stop at the first that proves interior.)
pub(crate) fn interior_candidates<'a>(
    arc: &'a Arc,
    circles: &'a [Circle],
    tol: &'a Tolerance,
) -> impl Iterator<Item = Point> + 'a {
    const ALONG: [f64; 7] = [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875];
    ALONG.into_iter().filter_map(move |t| {
        let m = arc.point_at(t);
        let outward = (m - arc.circle.center) * (1.0 / arc.circle.radius);
        let inward = if arc.sweep >= 0.0 { -outward } else { outward };
        let mut first = f64::INFINITY;
        for c in circles.iter().filter(|c| c.radius > tol.length) {
            // The arc's own circle (or one coinciding with it) passes through m: skip its
            // root at t = 0, keep the other. Every other circle counts, however close.
            let own = tol.same_length(c.radius, arc.circle.radius)
                && norm_at_most(c.center - arc.circle.center, tol.length);
            // |m + t·n − c|² = r²  ⇔  t² + 2t n·(m − c) + |m − c|² − r² = 0.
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
        first.is_finite().then(|| m + inward * (0.5 * first))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arc(index: usize, start: f64, sweep: f64) -> Arc {
        Arc {
            circle: Circle::new(Point::new(0.0, 0.0), 1.0),
            index,
            start,
            sweep,
        }
    }

    /// An arc said not to meet a box keeps every point of it (sampled densely) farther than
    /// the margin from the box; and arcs through a box are said to meet it.
    #[test]
    fn an_arc_said_apart_from_a_box_is_apart_from_it() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
        let (mut apart, mut meeting) = (0, 0);
        for _ in 0..4_000 {
            let a = Arc {
                circle: Circle::new(
                    Point::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)),
                    rng.random_range(0.05..1.0),
                ),
                index: 0,
                start: rng.random_range(0.0..TAU),
                sweep: rng.random_range(-TAU..TAU),
            };
            // Half the boxes near a point of the arc's circle.
            let (x, y) = if rng.random_bool(0.5) {
                let p = a.circle.point_at(rng.random_range(0.0..TAU));
                (
                    p.x - rng.random_range(0.0..0.3),
                    p.y - rng.random_range(0.0..0.3),
                )
            } else {
                (rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5))
            };
            let (w, h) = (rng.random_range(0.0..0.3), rng.random_range(0.0..0.3));
            let b = [x, y, x + w, y + h];
            let margin = 1e-3;
            let distance = |p: Point| {
                let dx = (b[0] - p.x).max(p.x - b[2]).max(0.0);
                let dy = (b[1] - p.y).max(p.y - b[3]).max(0.0);
                dx.hypot(dy)
            };
            let nearest = (0..=2_000)
                .map(|k| distance(a.point_at(f64::from(k) / 2_000.0)))
                .fold(f64::INFINITY, f64::min);
            if a.may_meet_box(b, margin) {
                meeting += 1;
            } else {
                apart += 1;
                assert!(
                    nearest > margin,
                    "{a:?} said apart from {b:?}, {nearest} away"
                );
            }
            if nearest == 0.0 {
                assert!(a.may_meet_box(b, margin), "{a:?} runs through {b:?}");
            }
        }
        assert!(
            apart > 1_000 && meeting > 500,
            "{apart} apart, {meeting} meeting"
        );
    }

    #[test]
    fn merged_arcs_join_pieces_of_one_circle_in_either_direction() {
        let region = ArcRegion {
            arcs: vec![
                // Counter-clockwise, across the start angle: 5.5 → 2π → 1 → 2.
                arc(0, 0.0, 1.0),
                arc(0, 1.0, 1.0),
                arc(0, 5.5, TAU - 5.5),
                // Clockwise pieces come in ascending order of their cuts: 2 → 1 → 0.5.
                arc(1, 1.0, -0.5),
                arc(1, 2.0, -1.0),
                // Not touching: stays two.
                arc(2, 0.0, 1.0),
                arc(2, 3.0, 1.0),
            ],
            area: 0.0,
            perimeter: 0.0,
            bbox: None,
            vertices: Vec::new(),
            samples: Vec::new(),
        };
        let merged = region.merged_arcs();
        assert_eq!(merged.len(), 4, "{merged:?}");
        assert!(
            (merged[0].start - 5.5).abs() < 1e-12 && (merged[0].sweep - (TAU - 3.5)).abs() < 1e-12
        );
        assert!((merged[1].start - 2.0).abs() < 1e-12 && (merged[1].sweep + 1.5).abs() < 1e-12);
        let length: f64 = merged.iter().map(Arc::length).sum();
        let before: f64 = region.arcs.iter().map(Arc::length).sum();
        assert!((length - before).abs() < 1e-12);
    }
}
