//! The area kernels: the exact area of a region bounded by arcs, with no heap allocation.
//!
//! [`intersection_area`] computes what [`classify`](crate::classify) reports as the area of an intersection of
//! annuli, and [`limited_area`] what the engine reports for fingers with limits. Both are the
//! [arrangement core](crate::arrangement) — the engine's own algorithm, the same function —
//! run with its working arrays on the stack ([`Stack`]) and the collector that only sums
//! Green's theorem and proves interior ([`AreaSum`]), for up to [`MAX_FINGERS`] fingers (more
//! take the heap: [`Heap`]). They are faster than the engine through the fast paths of the
//! regions' [`Membership`], which must decide as the exact classification does or not at all:
//!
//! - **annuli**: a circle wholly outside some annulus (by the range `[|d − r|, d + r]` of its
//!   points' distances from that annulus's centre, with a margin) has no piece the engine
//!   would keep, and is not split; the pieces of the others are checked only against the
//!   annuli whose verdict can vary along their circle, by squared distances in a band of
//!   margin that covers the midpoint's uncertainty (else the engine's midpoint is classified
//!   exactly); two annuli that certainly share no point end the call at once with area 0;
//! - **fingers with limits**: see [`limits`](crate::limits).
//!
//! The annuli also decide most pieces by counting crossings along a circle instead of
//! classifying their midpoints ([`counts`](Membership::counts)); measured again when the core
//! was made one, the kernel without it was 11 % slower than the old copy and 8 % with it
//! (ARCHITECTURE.md, "The geometry: engine and kernel").
//!
//! The tests (`tests/kernel.rs`, and the unit tests here, which aim at the thresholds) check
//! kernel against engine on thousands of hands, degenerate ones included: the same outcome, the
//! area to 1e-12 relative, or to 1e-12·scale² where the area is near zero.

use crate::arrangement::{
    AreaSum, Band, Collector, Found, Heap, Stack, Storage, arrange, norm_at_least, norm_at_most,
};
use crate::geometry::{Circle, Point};
use crate::hand::{Annulus, SymmetricHand};
use crate::limits::{
    CIRCLES, LimitedFinger, LimitedMembership, SymmetricFingerLimits, limited_tangencies,
    symmetric_limited_fingers,
};
use crate::region::{Membership, Side, Tangency};
use crate::tolerance::Tolerance;
#[cfg(test)]
use crate::workspace::classify;
use crate::workspace::{AnnuliMembership, annuli_circles};

/// The most fingers [`intersection_area`] handles without allocating; more take the heap.
pub const MAX_FINGERS: usize = 8;

/// The area of the intersection of `annuli`, decided with `tol`: what
/// [`classify`](crate::classify)`(annuli, tol).1.area` reports (0 unless the intersection has interior), computed
/// without touching the heap for up to [`MAX_FINGERS`] annuli.
///
/// # Guarantee
///
/// For `annuli.len() ≤ MAX_FINGERS` the call allocates nothing: all working storage is
/// fixed-size arrays on the stack, sized at compile time for the number of fingers (about
/// 2.5 KB for three, 13 KB for eight). It never panics. It makes the engine's decisions — which
/// pieces of which circles bound the region, and whether the region has interior — and its
/// area differs from the engine's by rounding only.
pub fn intersection_area(annuli: &[Annulus], tol: &Tolerance) -> f64 {
    // The storage is sized by the number of circles `C` (two per finger) and the most split
    // angles one circle can have, `S = 2(C − 1)` (two crossings with every other circle).
    // Small hands get small arrays, so that zeroing them costs next to nothing.
    match annuli.len() {
        0..=2 => annuli_area::<4, 6>(annuli, tol),
        3 => annuli_area::<6, 10>(annuli, tol),
        4 => annuli_area::<8, 14>(annuli, tol),
        5 | 6 => annuli_area::<12, 22>(annuli, tol),
        7 | 8 => annuli_area::<16, 30>(annuli, tol),
        _ if apart(annuli, tol) => 0.0,
        _ => area_of(annuli, &annuli_circles(annuli), tol, &mut Heap::default()),
    }
}

/// The area of the intersection of `annuli`, their circles given (outer then inner, finger by
/// finger), arranged in `storage`.
fn area_of(
    annuli: &[Annulus],
    circles: &[Circle],
    tol: &Tolerance,
    storage: &mut impl Storage,
) -> f64 {
    let membership = AnnuliMembership { annuli, tol: *tol };
    let origin = circles.first().map_or(Point::default(), |c| c.center);
    let mut sum = AreaSum::new(origin, tol);
    arrange(circles, &[], &membership, tol, storage, &mut sum);
    sum.area()
}

/// Working arrays the area kernels keep from one call to the next, so that a sweep allocates
/// only on its first evaluation (and when a larger hand comes): one per thread of a sweep.
#[derive(Default)]
pub struct AreaKernel {
    circles: Vec<Circle>,
    tangencies: Vec<Tangency>,
    heap: Heap,
}

impl AreaKernel {
    /// Empty arrays; they grow on first use.
    pub fn new() -> AreaKernel {
        AreaKernel::default()
    }

    /// The area of the constant-orientation workspace of `fingers` (two-link fingers with
    /// limits, at one orientation, as [`limited_fingers`](crate::limits::limited_fingers)
    /// gives them) decided with `tol`: what the engine reports (0 unless the workspace has
    /// interior), without allocating once the arrays have grown to the hand.
    ///
    /// The arrangement core with [`LimitedMembership`]: the same decisions as the engine's
    /// (`limits::limited_region`). Faster through its fast paths: a circle wholly outside some
    /// other finger's reach is not split, two fingers whose reaches lie apart end the call,
    /// and the first arc that proves interior ends the search for it.
    pub fn limited_area(&mut self, fingers: &[LimitedFinger], tol: &Tolerance) -> f64 {
        let membership = LimitedMembership::new(fingers, tol);
        // The engine's origin: the first circle's centre, the first finger's `E − R(φ)p`.
        let origin = fingers
            .first()
            .map_or(Point::default(), LimitedFinger::reach_centre);
        let mut sum = AreaSum::new(origin, tol);
        if !self.arrange_fingers(fingers, fingers.len(), &membership, tol, &mut sum) {
            return 0.0;
        }
        sum.area()
    }

    /// The arrangement core over the candidate circles of `fingers` with `membership`, into
    /// `collector`, with the named tangencies of the first `named` fingers (those of a finger
    /// whose circles `membership` gives up change nothing: a named tangency splits only a
    /// circle that is kept, and pairs its finger's circles, no other); `false`, and nothing
    /// collected, where two fingers' reaches lie apart (the area is 0).
    fn arrange_fingers(
        &mut self,
        fingers: &[LimitedFinger],
        named: usize,
        membership: &LimitedMembership<'_>,
        tol: &Tolerance,
        collector: &mut impl Collector,
    ) -> bool {
        if membership.reaches_apart() {
            return false;
        }
        self.circles.clear();
        for f in fingers {
            self.circles.extend_from_slice(&f.circles());
        }
        self.tangencies.clear();
        limited_tangencies(&fingers[..named.min(fingers.len())], &mut self.tangencies);
        arrange(
            &self.circles,
            &self.tangencies,
            membership,
            tol,
            &mut self.heap,
            collector,
        );
        true
    }
}

impl AreaKernel {
    /// The area of the constant-orientation workspace of the report's symmetric hand `design`
    /// at orientation `phi` (radians), its fingers limited by `limits` (from
    /// [`symmetric_finger_limits`](crate::limits::symmetric_finger_limits)): what
    /// [`area_at`](crate::limits::area_at) gives for `limits.apply(design.hand())`, without
    /// building the hand (the fingers from
    /// [`symmetric_limited_fingers`](crate::limits::symmetric_limited_fingers), the same
    /// arithmetic; where no limit is narrower than a turn, [`symmetric_area`], the kernel of
    /// the engine `area_at` then runs: the same decisions, the area to rounding), and from a
    /// third of the boundary, by the hand's symmetry, wherever that share holds the engine's
    /// decisions (ARCHITECTURE.md, "A third of the symmetric hand's boundary"; the area to
    /// rounding). An atlas's design.
    pub fn symmetric_limited_area(
        &mut self,
        design: &SymmetricHand,
        limits: &SymmetricFingerLimits,
        phi: f64,
    ) -> f64 {
        if limits.each().iter().all(Option::is_none) {
            return symmetric_area(design, phi);
        }
        let (fingers, frame, tol) = symmetric_limited_fingers(design, limits, phi);
        // The hand turns onto itself by a third of a turn about the palm's centre, finger 1
        // onto finger 2 onto finger 3, and so does its workspace: a third of its boundary
        // lies on each finger's circles, and Green's sum from that centre is three times the
        // sum along finger 1's. Where that share cannot be trusted to the engine's decisions,
        // the whole arrangement is traced.
        let centre = (design.palm_centre() - frame.origin) * (1.0 / frame.unit);
        let area = limits
            .turned()
            .then(|| self.one_third_area(&fingers, centre, &tol))
            .flatten()
            .unwrap_or_else(|| self.limited_area(&fingers, &tol));
        frame.area(area)
    }

    /// The area of the workspace of the symmetric hand's `fingers`, from the boundary along
    /// finger 1's circles alone, three times Green's sum from `centre`, the centre of the
    /// hand's turn; `None` where the full arrangement must decide:
    ///
    /// - a circle of one finger coincides with another finger's (the engine's one curve for
    ///   both is counted once, on the finger that comes first, not once a finger);
    /// - a lens thinner than the tolerance joins finger 1's circle to another finger's (the
    ///   rule of lenses keeps the piece of the circle that comes first);
    /// - arcs were found but none of finger 1's proved interior (another finger's arc might,
    ///   by rounding).
    fn one_third_area(
        &mut self,
        fingers: &[LimitedFinger; 3],
        centre: Point,
        tol: &Tolerance,
    ) -> Option<f64> {
        let membership = LimitedMembership::along(fingers, tol, 0);
        let mut share = OneFinger {
            sum: AreaSum::new(centre, tol),
            across: false,
        };
        if !self.arrange_fingers(fingers, 1, &membership, tol, &mut share) {
            return Some(0.0);
        }
        let (sum, proven) = share.sum.sum();
        if share.across || membership.coincided() || (sum != 0.0 && !proven) {
            return None;
        }
        Some(if proven { (3.0 * sum).max(0.0) } else { 0.0 })
    }
}

/// The kernels' collector along one finger's circles: [`AreaSum`], and whether a boundary
/// piece lay on a lens with another finger's circle.
struct OneFinger {
    sum: AreaSum,
    across: bool,
}

impl Collector for OneFinger {
    const EVERY_PIECE: bool = false;

    fn arc(&mut self, found: Found<'_>, circles: &[Circle], membership: &impl Membership) {
        self.sum.arc(found, circles, membership);
    }

    fn lens(&mut self, i: usize, j: usize) {
        self.across |= i / CIRCLES != j / CIRCLES;
    }
}

/// [`AreaKernel::limited_area`] with arrays of its own (which it allocates).
pub fn limited_area(fingers: &[LimitedFinger], tol: &Tolerance) -> f64 {
    AreaKernel::new().limited_area(fingers, tol)
}

/// [`intersection_area`] for at most `C / 2` annuli, with `S ≥ 2(C − 1)`. (Inlined, so that
/// [`intersection_area`] is the kernel itself, not a jump to it.)
#[inline(always)]
fn annuli_area<const C: usize, const S: usize>(annuli: &[Annulus], tol: &Tolerance) -> f64 {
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
    area_of(annuli, &storage[..m], tol, &mut Stack::<C, S>::new())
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

/// The intersection of annuli as the arrangement core sees it: the exact tests of the engine,
/// and the fast paths of the kernel.
impl Membership for AnnuliMembership<'_> {
    fn contains_beside(&self, point: Point, on: &[usize], side: Side, circles: &[Circle]) -> bool {
        let (inside, outside) = self.sides(point, on, circles);
        match side {
            Side::Inside => inside,
            Side::Outside => outside,
        }
    }

    fn contains(&self, point: Point) -> bool {
        contains(point, self.annuli, &self.tol)
    }

    fn sides(&self, point: Point, on: &[usize], circles: &[Circle]) -> (bool, bool) {
        match bits(on, circles) {
            Some(b) => beside(point, |c| b & 1 << c != 0, circles, &self.tol),
            None => beside(point, |c| on.contains(&c), circles, &self.tol),
        }
    }

    fn fate(&self, i: usize, on: &[usize], circles: &[Circle], e: f64) -> Option<u64> {
        match bits(on, circles) {
            Some(b) => fate(&circles[i], b, circles, e, &self.tol),
            None => Some(u64::MAX),
        }
    }

    fn sides_near(
        &self,
        point: Point,
        on: &[usize],
        fingers: u64,
        circles: &[Circle],
        bands: &[Band],
    ) -> Option<(bool, bool)> {
        bits(on, circles).and_then(|b| beside_near(point, b, fingers, circles, bands, &self.tol))
    }

    fn counts(&self, circles: &[Circle]) -> bool {
        // Holes no larger than their disks (an annulus's own circles hold each other's pieces;
        // NaN fails too), and every outer circle a circle, not a point.
        self.annuli.iter().all(|a| a.inner <= a.outer)
            && circles
                .iter()
                .step_by(2)
                .all(|c| c.radius > self.tol.length)
    }

    fn disks_holding(
        &self,
        point: Point,
        i: usize,
        fingers: u64,
        circles: &[Circle],
        bands: &[Band],
    ) -> Option<u64> {
        disks_holding(point, i, fingers, circles, bands, &self.tol)
    }

    fn counted_sides(
        &self,
        inside: u64,
        i: usize,
        fingers: u64,
        circles: &[Circle],
    ) -> (bool, bool) {
        counted_sides(inside, i, fingers, circles, &self.tol)
    }
}

/// Candidate circles `on` as a bit set, if there are at most 64 circles (32 annuli; the fast
/// paths are for fewer, and more are decided exactly).
fn bits(on: &[usize], circles: &[Circle]) -> Option<u64> {
    (circles.len() <= 64).then(|| on.iter().fold(0, |b, &k| b | 1 << k))
}

/// The candidate circles of the annuli in `fingers`, other than circle `i`'s own annulus,
/// whose disks hold `point` (a bit set), if that is certain for every point within `e` of it;
/// `None` otherwise.
fn disks_holding(
    point: Point,
    i: usize,
    fingers: u64,
    snapped: &[Circle],
    bands: &[Band],
    tol: &Tolerance,
) -> Option<u64> {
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
    inside: u64,
    i: usize,
    fingers: u64,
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

/// What the annuli say of the whole of a leader circle, from the range `[|d − r|, d + r]` of
/// the distances of its points from each annulus's centre: `None` if some annulus excludes
/// every point of it (wholly outside the outer disk, or wholly inside the hole), so that the
/// engine rejects every piece; otherwise the bit set of the annuli whose verdict may vary
/// along it (or that it belongs to, `on`), the only ones its pieces need be checked against.
/// The margin covers the rounding of `d`, and the engine's midpoints lying off the circle by
/// at most `e`.
fn fate(circle: &Circle, on: u64, snapped: &[Circle], e: f64, tol: &Tolerance) -> Option<u64> {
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

/// [`beside`] for every point within the `bands`' uncertainty of `point`, or `None` if they
/// might not all agree. Only the annuli in the bit set `fingers` are looked at: the others
/// hold the whole circle the point lies on (see [`fate`]).
fn beside_near(
    point: Point,
    on: u64,
    fingers: u64,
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
/// `on` (whether circle `c` is one of them) at `point`, a piece midpoint on those circles and
/// no other: the engine's classification of both sides at once, on the snapped circles.
fn beside(
    point: Point,
    on: impl Fn(usize) -> bool,
    snapped: &[Circle],
    tol: &Tolerance,
) -> (bool, bool) {
    let (mut inside, mut outside) = (true, true);
    for k in 0..snapped.len() / 2 {
        let (outer, inner) = (snapped[2 * k], snapped[2 * k + 1]);
        // Exact comparisons, as in the engine: the pieces were cut where circles cross.
        let outer_ok = point.distance(outer.center) <= outer.radius;
        let inner_ok = point.distance(inner.center) >= inner.radius;
        if on(2 * k) {
            outside = false;
        } else if !outer_ok {
            return (false, false);
        }
        if inner.radius <= tol.length {
            // A point, not a hole.
        } else if on(2 * k + 1) {
            inside = false;
        } else if !inner_ok {
            return (false, false);
        }
    }
    (inside, outside)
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
    use crate::arrangement::MIDPOINT;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::{PI, TAU};

    /// A seeded generator: the same cases on every run.
    fn rng(seed: u64) -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(seed)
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

    /// The kernel's area against the engine's: the same decisions (the fast paths of
    /// [`AnnuliMembership`] against the exact classification), the area to rounding.
    fn checked(annuli: &[Annulus], tol: &Tolerance) -> f64 {
        let area = intersection_area(annuli, tol);
        let (_, region, _) = classify(annuli, tol);
        let allowed = 1e-12 * region.area.max(tol.scale * tol.scale);
        assert!(
            (area - region.area).abs() <= allowed,
            "kernel {area}, engine {}, {annuli:?}",
            region.area
        );
        area
    }

    #[test]
    fn one_fingers_share_gives_way_where_circles_coincide_or_rounding_breaks_the_turn() {
        // With the contacts on the bases (`l3 = L/√3`) at φ = 0 the three fingers' annuli are
        // one, and here their outer circle bounds the workspace: the engine's one curve for
        // them is finger 1's circle, so the share along finger 1's circles holds all of that
        // curve's boundary, not a third (without the test of coincidence it counts that curve's
        // Green term three times, not once: 0.3596 for 0.1814), and the whole arrangement
        // decides. Elsewhere the share stands, three times, to rounding of the whole. And a
        // full-turn limit that turning makes a rounding narrower for one finger alone
        // (−87.7..272.3) breaks the symmetry: the whole arrangement decides.
        use crate::hand::SymmetricLimits;
        use crate::limits::symmetric_finger_limits;
        let limits = SymmetricLimits {
            joints: Some([[-180.0, 180.0], [-170.0, 170.0]]),
            contact: Some([0.0, 300.0]),
            triangle: false,
        };
        let mut kernel = AreaKernel::new();
        for (grasp_radius, phi, shared) in [
            (1.0 / 3f64.sqrt(), 0.0, false),
            (0.3, 0.0, true),
            (0.3, 0.35, true),
        ] {
            let design = SymmetricHand {
                base_side: 1.0,
                l1: 0.6,
                l2: 0.4,
                grasp_radius,
            };
            let each = symmetric_finger_limits(&design, &limits).expect("valid limits");
            let (fingers, frame, tol) = symmetric_limited_fingers(&design, &each, phi);
            let centre = (design.palm_centre() - frame.origin) * (1.0 / frame.unit);
            let whole = kernel.limited_area(&fingers, &tol);
            let share = kernel.one_third_area(&fingers, centre, &tol);
            assert_eq!(share.is_some(), shared, "l3 {grasp_radius}, φ {phi}");
            assert!(whole > 0.0, "l3 {grasp_radius}, φ {phi}: no region to test");
            let fast = kernel.symmetric_limited_area(&design, &each, phi);
            assert!(each.turned());
            match share {
                None => assert_eq!(fast, frame.area(whole)),
                Some(share) => {
                    assert!(
                        (share - whole).abs() <= 1e-13 * whole,
                        "{share} against {whole}"
                    );
                    assert_eq!(fast, frame.area(share));
                }
            }
        }
        let rounded = SymmetricLimits {
            joints: Some([[-87.7, 272.3], [-170.0, 170.0]]),
            ..limits
        };
        let design = SymmetricHand {
            base_side: 1.0,
            l1: 0.6,
            l2: 0.4,
            grasp_radius: 0.3,
        };
        let each = symmetric_finger_limits(&design, &rounded).expect("valid limits");
        assert!(!each.turned(), "{each:?}");
        let (fingers, frame, tol) = symmetric_limited_fingers(&design, &each, 0.35);
        assert_eq!(
            kernel.symmetric_limited_area(&design, &each, 0.35),
            frame.area(kernel.limited_area(&fingers, &tol))
        );
    }

    #[test]
    fn the_fast_paths_decide_strained_hands_as_the_engine_does() {
        // Hands that strain the fast paths (and the test for annuli that share no point):
        // crossings with tiny chords (near tangency, either side of it), an outer disk grazing
        // a hole, circles through nearly one point (splits close together), and holes from
        // large to nearly none; the area against the engine's.
        let mut rng = rng(0x5EED_0000_0000_0005);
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
            checked(&annuli, &tol);
        }
    }

    #[test]
    fn crossings_that_rounding_places_are_decided_as_the_engine_does() {
        // Nearly concentric, nearly internally tangent circles (whose crossings rounding
        // places), small annuli through the touching point, at scales from 1e-4 to 1e4 and
        // far from the origin (the cases that once decided the thresholds of a shortcut since
        // removed): the area against the engine's.
        let mut rng = rng(0x5EED_0000_0000_0006);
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
            checked(&annuli, &tol);
        }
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
            for on in [0u64, 1 << 2] {
                let exact = beside(p, |c| on & 1 << c != 0, &snapped, &tol);
                match beside_near(p, on, 0b11, &snapped, &bands, &tol) {
                    Some(sides) => assert_eq!(sides, exact),
                    None => gave_up += 1,
                }
                // Far from circle 0, the shortcut decides, and as the engine does.
                let q = c + Point::unit(theta) * (0.75 * r);
                assert_eq!(
                    beside_near(q, on, 0b11, &snapped, &bands, &tol),
                    Some(beside(q, |c| on & 1 << c != 0, &snapped, &tol))
                );
            }
        }
        assert!(gave_up > 1_000, "the shortcut gave up only {gave_up} times");
    }
}
