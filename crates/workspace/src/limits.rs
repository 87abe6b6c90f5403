//! Joint limits: the constant-orientation workspace of fingers whose joints cannot turn freely,
//! still exact, through the same arc engine.
//!
//! # The geometry
//!
//! For a two-link finger with base `E`, links `l1, l2`, the tip is
//! `B = E + l1·u(θ1) + l2·u(θ1 + θ2)`; the contact joint's angle `ψ` is the direction of `B → A`
//! (the distal link, seen from the contact) less φ, so `θ1 + θ2 = ψ + φ + π`. The limits make a
//! region `D` of the `(θ1, θ2)` torus bounded by lines of three kinds, and the tip's reach is
//! `F(D)`, whose boundary lies in the images of `D`'s edges and of the map's critical lines
//! (`θ2 = 0`, stretched; `θ2 = π`, folded). Each is a circle:
//!
//! | where | circle of the tip |
//! |---|---|
//! | `θ2 = 0` / `π` (the finger stretched / folded) | radius `l1 + l2` / `|l1 − l2|` about `E` |
//! | `θ2 = c` (an elbow limit) | radius `√(l1² + l2² + 2·l1·l2·cos c)` about `E` |
//! | `θ1 = c` (a proximal limit) | radius `l2` about the elbow `E + l1·u(c)` |
//! | `ψ = c` (a contact limit: the distal link's direction fixed) | radius `l1` about `E − l2·u(c + φ)` |
//!
//! The object's reference point is `P = B − R(φ)p`, so each circle moves by `−R(φ)p`; the engine
//! splits them all at their crossings and keeps the pieces with the workspace on exactly one
//! side. A point's membership is decided by inverse kinematics: both elbow solutions, each with
//! its three angles tested against the limits (as directions, by the signs of cross products
//! with the limits' ends: no trigonometry, see [`LimitedFinger::reaches`]). Beside a circle the engine asks about the points
//! just off it: the finger whose circle it is reaches them or not, probed at [`PROBE`]
//! tolerances along its normal (a sliver of the workspace thinner than that is not seen: its
//! area is below `PROBE·tol.length` times its length, inside the tolerance's allowance);
//! every other finger is asked at the piece's midpoint itself (its circles split the piece
//! where they cross it), which differs from probing only where one of its circles passes
//! within the probes' distance of the piece without crossing it: a sliver again.
//!
//! A limit as wide as a turn is no limit; a finger with no limits keeps its two circles, so a
//! hand whose limits are all full turns gives exactly the answers of the same hand without
//! them (the hand goes through [`classify`](crate::workspace::classify) unchanged).

use std::cell::Cell;
use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::arrangement::{ArcKeys, KeyRange, key_of, normalize};
use crate::frame::HandFrame;
use crate::geometry::{Circle, Point, degree_range_to_radians, normalize_angle};
use crate::hand::{HandError, PlanarHand, SymmetricHand, SymmetricLimits};
use crate::interference::settle;
use crate::region::{Membership, Side, Tangency, deepest_point, trace_with};
use crate::tolerance::Tolerance;
use crate::workspace::{
    CircleKind, CircleRef, Outcome, RuledOut, Witness, Workspace, classify_traced, witness_at,
};

/// How far off a circle, in tolerance lengths, the engine's question "which side is the
/// workspace on" is answered: far enough above rounding that inverse kinematics decides it
/// (angles near the stretched finger are good to about 1e-12 rad there), near enough that only
/// slivers inside the tolerance's allowance are missed.
pub const PROBE: f64 = 2.0;

/// How close to the deepest point of the region the witness of a hand with limits or an object
/// is, as a fraction of the hand's size: the "to 1e-6 of the hand's size". (A hand
/// without keeps the engine's first interior point: made the deepest, the property tests, which
/// compute thousands of workspaces, took up to a hundred times as long in a debug build —
/// measured, one file from 1.5 s to 153 s.)
pub const DEPTH: f64 = 1e-6;

/// How far along a circle, as a fraction of the hand's size, beyond [`PROBE`] tolerances, a
/// crossing off the arc of it that can bound its finger's reach still splits
/// ([`LimitedMembership`]'s `arc_keys`): ten times the error of a crossing computed near a
/// tangency (the tolerance policy's 1e-8 relative), so that a crossing at a corner of a
/// finger's domain, where rounding may put it on neither of two arcs, always splits.
const SPLIT_SLACK: f64 = 1e-7;

/// An interval of angles, radians: from `start` counter-clockwise through `width`
/// (`0 ≤ width < 2π`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AngleRange {
    /// Where it starts, radians.
    pub start: f64,
    /// How wide it is, radians.
    pub width: f64,
}

impl AngleRange {
    /// The limit `[lo, hi]` in degrees (`lo` reduced modulo 360° exactly); `None` if it is a
    /// full turn or wider (no limit).
    pub fn from_degrees([lo, hi]: [f64; 2]) -> Option<AngleRange> {
        if hi - lo >= 360.0 {
            return None;
        }
        let (a, b) = degree_range_to_radians(lo, hi);
        Some(AngleRange {
            start: a,
            width: b - a,
        })
    }

    /// Whether `theta` lies in the interval, or within `slack` radians of it.
    pub fn contains(&self, theta: f64, slack: f64) -> bool {
        // (`normalize`: `normalize_angle`'s bits, mostly without its `fmod`.)
        let t = normalize(theta - self.start);
        t <= self.width + slack || t >= TAU - slack
    }

    /// Its two ends in degrees, the start written in (−180°, 180°] (the turn a reader
    /// expects) and the end that plus the width.
    pub fn signed_degrees(&self) -> [f64; 2] {
        let a = self.start.to_degrees();
        let a = if a > 180.0 { a - 360.0 } else { a };
        [a, a + self.width.to_degrees()]
    }

    /// Its two ends, radians.
    pub fn ends(&self) -> [f64; 2] {
        [self.start, self.start + self.width]
    }

    /// The angles in both `self` and `other`: none, one interval, or two (two arcs of a
    /// circle can overlap at both ends), as `Err(count)` when not exactly one.
    pub fn intersect(&self, other: &AngleRange) -> Result<AngleRange, usize> {
        // In self's frame: self is [0, w], other [b, b + v] with 0 ≤ b < 2π.
        let (w, v) = (self.width, other.width);
        let b = normalize_angle(other.start - self.start);
        let piece = |a: f64, e: f64| AngleRange {
            start: normalize_angle(self.start + a),
            width: e - a,
        };
        if b + v < TAU {
            return if b <= w {
                Ok(piece(b, (b + v).min(w)))
            } else {
                Err(0)
            };
        }
        // Other wraps past self's start: it holds [0, e] and [b, 2π), with e < b (v < 2π).
        let e = (b + v - TAU).min(w);
        if b > w { Ok(piece(0.0, e)) } else { Err(2) }
    }
}

/// An [`AngleRange`] as the unit vectors of its ends, for membership by the signs of cross
/// products: a direction of any length is tested without `atan2` (which took most of the
/// kernel's time with limits), to the same rounding.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sector {
    /// The direction of the start.
    from: Point,
    /// The direction of the end.
    to: Point,
    /// Whether it is wider than a half turn.
    wide: bool,
    /// Its width, radians.
    width: f64,
}

impl Sector {
    /// The sectors of `limits`' ranges, `θ1`, `θ2`, `ψ`.
    fn all(limits: &FingerLimits) -> [Option<Sector>; 3] {
        [limits.theta1, limits.theta2, limits.psi].map(|r| r.as_ref().map(Sector::of))
    }

    fn of(range: &AngleRange) -> Sector {
        let [a, b] = range.ends();
        Sector {
            from: Point::unit(a),
            to: Point::unit(b),
            wide: range.width > PI,
            width: range.width,
        }
    }

    /// The range turned by the direction `by` (a unit vector): `[s + β, e + β]`.
    fn rotated(&self, by: Point) -> Sector {
        Sector {
            from: times(self.from, by),
            to: times(self.to, by),
            wide: self.wide,
            width: self.width,
        }
    }

    /// The range reflected about the direction `k` (a unit vector): `[κ − e, κ − s]`.
    fn reflected(&self, k: Point) -> Sector {
        Sector {
            from: over(k, self.to),
            to: over(k, self.from),
            wide: self.wide,
            width: self.width,
        }
    }

    /// The range widened at both ends by at least `slack` radians (and at most twice it), as
    /// the [`Split`](crate::arrangement) keys of its directions: a range of no width is the one
    /// key; one that the widening may take round the turn, every key.
    fn keys(&self, slack: f64) -> KeyRange {
        // Turning by `atan(2·slack)`: between `slack` and `2·slack` for a slack up to 1.
        if slack > 1.0 || self.width + 4.0 * slack >= TAU - 1e-9 {
            return KeyRange::ALL;
        }
        // (No slack: the ends' own keys, which turning by `(1, 0)` would give, to the sign of a
        // zero that `key_of` does not see.)
        let (from, to) = if slack == 0.0 {
            (key_of(self.from), key_of(self.to))
        } else {
            let turn = Point::new(1.0, 2.0 * slack) * (1.0 / (1.0 + 4.0 * slack * slack).sqrt());
            (key_of(over(self.from, turn)), key_of(times(self.to, turn)))
        };
        // The keys' span is at most the range's width (a key turns no faster than its angle).
        // Ends closer than their keys' rounding — a range of a few roundings' width — may come
        // out in either order: the range is then the keys between them. (The gap left out of
        // a range that reaches this far is over 1e-9 rad, and so over 5e-10 in keys, which
        // turn at least half as fast as their angle: its ends never change places.)
        if normalize_key(to - from) > self.width + 4.0 * slack + 1e-12 {
            KeyRange { from: to, to: from }
        } else {
            KeyRange { from, to }
        }
    }

    /// Whether the direction of `v` (not zero) lies in the range: counter-clockwise of its
    /// start and clockwise of its end, both within a half turn (or either, for a range wider
    /// than one).
    fn holds(&self, v: Point) -> bool {
        self.holds_by(cross(self.from, v), cross(v, self.to), || v.dot(self.from))
    }

    /// [`holds`](Self::holds) of the axes' directions `+x`, `+y`, `−x`, `−y`: the cross
    /// products and the dot product read off the ends' coordinates (the same signs, zeros
    /// included, for the ends' finite coordinates).
    fn holds_axes(&self) -> [bool; 4] {
        let (f, t) = (self.from, self.to);
        [
            self.holds_by(-f.y, t.y, || f.x),
            self.holds_by(f.x, -t.x, || f.y),
            self.holds_by(f.y, -t.y, || -f.x),
            self.holds_by(-f.x, t.x, || -f.y),
        ]
    }

    /// [`holds`](Self::holds) from `from × v`, `v × to` and (asked only where both are zero)
    /// `v · from`.
    fn holds_by(&self, after_start: f64, before_end: f64, along: impl Fn() -> f64) -> bool {
        if self.wide {
            after_start >= 0.0 || before_end >= 0.0
        } else {
            // Both zero only along the ends of a range of no width, or opposite them.
            after_start >= 0.0
                && before_end >= 0.0
                && (after_start > 0.0 || before_end > 0.0 || along() > 0.0)
        }
    }
}

/// A difference of two keys in `[0, 4]` taken into `[0, 4]`: counter-clockwise from the
/// second to the first.
fn normalize_key(d: f64) -> f64 {
    if d < 0.0 { d + 4.0 } else { d }
}

/// `a × b`.
fn cross(a: Point, b: Point) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The product of `a` and `b` as complex numbers: directions add.
fn times(a: Point, b: Point) -> Point {
    Point::new(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x)
}

/// The product of `a` and `b`'s conjugate: `b`'s direction taken from `a`'s.
fn over(a: Point, b: Point) -> Point {
    Point::new(a.x * b.x + a.y * b.y, a.y * b.x - a.x * b.y)
}

/// A two-link finger's limits, radians; `None` where a joint turns freely.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FingerLimits {
    /// `θ1`, the proximal joint's absolute angle.
    pub theta1: Option<AngleRange>,
    /// `θ2`, the elbow, relative to the proximal link (its sign is the working mode).
    pub theta2: Option<AngleRange>,
    /// `ψ`, the contact joint, in the object's frame.
    pub psi: Option<AngleRange>,
}

impl FingerLimits {
    /// Whether the elbow may take angle `theta2` (radians): where the finger stretched (0) or
    /// folded (π) is one of its candidate circles.
    pub fn elbow_allows(&self, theta2: f64) -> bool {
        self.theta2.is_none_or(|r| r.contains(theta2, 0.0))
    }

    /// The limits of finger `n` (1-based) of `hand`: `None` if it has none narrower than a
    /// turn. The contact's are its own cut by the directions that do not enter the object, if
    /// the hand has one ([`ObjectShape::free_directions`](crate::object::ObjectShape::free_directions));
    /// if that leaves nothing, or two intervals, it is an error. Limits on a finger of other
    /// than two links are refused (as [`PlanarHand::validate`] does): its reach with limits is
    /// not yet computed exactly.
    pub fn of(hand: &PlanarHand, n: usize) -> Result<Option<FingerLimits>, HandError> {
        let finger = &hand.fingers[n - 1];
        // Joint `k`'s limit, narrower than a turn (nothing is collected: the atlas calls this a
        // design).
        let joint = |k: usize| {
            finger
                .joint_limits_deg
                .as_ref()
                .and_then(|l| l.get(k))
                .and_then(|&j| AngleRange::from_degrees(j))
        };
        let joints_limited = finger
            .joint_limits_deg
            .as_ref()
            .is_some_and(|l| (0..l.len()).any(|k| joint(k).is_some()));
        let own = finger.contact_limits_deg.and_then(AngleRange::from_degrees);
        let psi = match &hand.object {
            None => own,
            Some(object) => {
                let free = object.free_directions(finger.contact_vector(), hand.tolerance().length);
                match own {
                    None => Some(free),
                    Some(own) => Some(own.intersect(&free).map_err(|pieces| {
                        let [lo, hi] = finger.contact_limits_deg.unwrap_or([0.0, 0.0]);
                        let [a, b] = free.signed_degrees();
                        HandError::ContactAgainstOutline {
                            finger: n,
                            lo,
                            hi,
                            free_lo: (a * 1e6).round() / 1e6,
                            free_hi: (b * 1e6).round() / 1e6,
                            what: if pieces == 0 {
                                "leaves the distal link no direction within the limits"
                            } else {
                                "cuts the limits in two (give the contact limits within one side)"
                            },
                        }
                    })?),
                }
            }
        };
        if !(psi.is_some() || joints_limited) {
            return Ok(None);
        }
        if finger.links.len() != 2 {
            return Err(HandError::LimitsNeedTwoLinks {
                finger: n,
                links: finger.links.len(),
            });
        }
        Ok(Some(FingerLimits {
            theta1: joint(0),
            theta2: joint(1),
            psi,
        }))
    }
}

/// Whether any finger of `hand` has a limit narrower than a turn (an error for limits the
/// analysis cannot take).
pub fn has_limits(hand: &PlanarHand) -> Result<bool, HandError> {
    let mut any = false;
    for n in 1..=hand.fingers.len() {
        any |= FingerLimits::of(hand, n)?.is_some();
    }
    Ok(any)
}

/// The candidate circles a finger has, [`CIRCLES`] of them, in this order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum LimitCircle {
    /// The finger stretched (`θ2 = 0`): `l1 + l2` about the base.
    Stretched,
    /// The finger folded (`θ2 = π`): `|l1 − l2|` about the base.
    Folded,
    /// The elbow at the start of its limit.
    ElbowAtStart,
    /// The elbow at the end of its limit.
    ElbowAtEnd,
    /// The proximal joint at the start of its limit: `l2` about that elbow.
    ProximalAtStart,
    /// The proximal joint at the end of its limit.
    ProximalAtEnd,
    /// The contact joint at the start of its limit: `l1` about `E − l2·u(ψ + φ)`.
    ContactAtStart,
    /// The contact joint at the end of its limit.
    ContactAtEnd,
}

/// How many candidate circles a finger has.
pub const CIRCLES: usize = 8;

impl LimitCircle {
    /// Its name in JSON and CSV.
    pub fn name(self) -> &'static str {
        match self {
            LimitCircle::Stretched => "stretched",
            LimitCircle::Folded => "folded",
            LimitCircle::ElbowAtStart => "elbow_at_start",
            LimitCircle::ElbowAtEnd => "elbow_at_end",
            LimitCircle::ProximalAtStart => "proximal_at_start",
            LimitCircle::ProximalAtEnd => "proximal_at_end",
            LimitCircle::ContactAtStart => "contact_at_start",
            LimitCircle::ContactAtEnd => "contact_at_end",
        }
    }

    /// Short, for tables.
    pub fn describe(self) -> &'static str {
        match self {
            LimitCircle::Stretched => "stretched",
            LimitCircle::Folded => "folded",
            LimitCircle::ElbowAtStart => "θ2 at its start",
            LimitCircle::ElbowAtEnd => "θ2 at its end",
            LimitCircle::ProximalAtStart => "θ1 at its start",
            LimitCircle::ProximalAtEnd => "θ1 at its end",
            LimitCircle::ContactAtStart => "ψ at its start",
            LimitCircle::ContactAtEnd => "ψ at its end",
        }
    }

    /// All of them, in candidate order.
    pub const ALL: [LimitCircle; CIRCLES] = [
        LimitCircle::Stretched,
        LimitCircle::Folded,
        LimitCircle::ElbowAtStart,
        LimitCircle::ElbowAtEnd,
        LimitCircle::ProximalAtStart,
        LimitCircle::ProximalAtEnd,
        LimitCircle::ContactAtStart,
        LimitCircle::ContactAtEnd,
    ];
}

/// Candidate circle `index` of a workspace with limits: finger (1-based) and which circle.
pub fn limit_circle_ref(index: usize) -> (usize, LimitCircle) {
    (index / CIRCLES + 1, LimitCircle::ALL[index % CIRCLES])
}

/// A two-link finger at one orientation of the object, with its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitedFinger {
    /// The base `E`.
    pub base: Point,
    /// The proximal link.
    pub l1: f64,
    /// The distal link.
    pub l2: f64,
    /// `R(φ)p`: `P` is the tip less it.
    pub offset: Point,
    /// The orientation φ, radians.
    pub phi: f64,
    /// The limits (all `None`: the finger's annulus).
    pub limits: FingerLimits,
    /// The limits as [`Sector`]s, `θ1`, `θ2`, `ψ`, for [`reaches`](Self::reaches) without a
    /// tolerance.
    sectors: [Option<Sector>; 3],
    /// `u(φ)`: a direction in the hand's frame is `ψ`'s, in the object's, taken from it.
    turn: Point,
    /// Where each candidate circle can bound the reach ([`bounds_along`](Self::bounds_along)),
    /// in [`LimitCircle::ALL`] order.
    bounding: [Bounding; CIRCLES],
    /// `ψ`'s limit as the distal link's direction `u(θ1 + θ2)`: `ψ = θ1 + θ2 + π − φ`.
    distal: Option<Sector>,
    /// A box holding every `P` the finger reaches within its limits: the union of its
    /// bounding arcs' boxes (a compact set lies in the box of its boundary, and the reach's
    /// boundary lies on those arcs).
    reach_box: Bbox,
    /// A box holding each candidate circle's bounding arc ([`Bounding::bbox`]; empty for a
    /// circle that bounds nothing).
    arc_boxes: [Bbox; CIRCLES],
}

/// An axis-aligned box, its least and greatest corners (empty where a least exceeds a greatest).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bbox {
    lo: Point,
    hi: Point,
}

impl Bbox {
    /// Nothing.
    const EMPTY: Bbox = Bbox {
        lo: Point::new(f64::INFINITY, f64::INFINITY),
        hi: Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    };

    /// The box also holding `p`. (Plain comparisons, not `f64::min`'s care for NaN: a NaN
    /// coordinate can only make the box NaN there, which [`apart`](Self::apart) never calls
    /// apart.)
    fn with(self, p: Point) -> Bbox {
        let (lo, hi) = (self.lo, self.hi);
        Bbox {
            lo: Point::new(
                if p.x < lo.x { p.x } else { lo.x },
                if p.y < lo.y { p.y } else { lo.y },
            ),
            hi: Point::new(
                if p.x > hi.x { p.x } else { hi.x },
                if p.y > hi.y { p.y } else { hi.y },
            ),
        }
    }

    /// The box holding both.
    fn union(self, other: Bbox) -> Bbox {
        Bbox {
            lo: Point::new(self.lo.x.min(other.lo.x), self.lo.y.min(other.lo.y)),
            hi: Point::new(self.hi.x.max(other.hi.x), self.hi.y.max(other.hi.y)),
        }
    }

    /// What both hold.
    fn meet(self, other: Bbox) -> Bbox {
        Bbox {
            lo: Point::new(self.lo.x.max(other.lo.x), self.lo.y.max(other.lo.y)),
            hi: Point::new(self.hi.x.min(other.hi.x), self.hi.y.min(other.hi.y)),
        }
    }

    /// Whether the two lie apart by more than `margin` along an axis (an empty box lies apart
    /// from everything; NaN never does).
    fn apart(&self, other: &Bbox, margin: f64) -> bool {
        other.lo.x > self.hi.x + margin
            || other.hi.x < self.lo.x - margin
            || other.lo.y > self.hi.y + margin
            || other.hi.y < self.lo.y - margin
    }
}

/// The arc of a candidate circle that can bound a finger's reach, as the directions from the
/// circle's centre `P` may take there: along each circle the joints it does not fix turn one
/// for one with that direction (or against it), so each of their limits is a [`Sector`] of it,
/// and the arc is where both hold.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bounding {
    /// The circle's centre, where `P` lies (the tip's centre less the offset).
    centre: Point,
    /// The circle's radius.
    radius: f64,
    /// The limits of the two joints the circle does not fix, as directions from `centre`
    /// (`None`: no limit).
    sectors: [Option<Sector>; 2],
}

impl Bounding {
    /// No circle (or no such limit): bounds everywhere.
    const NONE: Bounding = Bounding {
        centre: Point { x: 0.0, y: 0.0 },
        radius: 0.0,
        sectors: [None, None],
    };

    /// A box holding its arc: the circle's, met with each sector's arc's (its ends, and the
    /// circle's extremes along the axes in directions the sector holds).
    fn bbox(&self) -> Bbox {
        let (c, r) = (self.centre, self.radius);
        let circle = Bbox {
            lo: Point::new(c.x - r, c.y - r),
            hi: Point::new(c.x + r, c.y + r),
        };
        self.sectors.iter().flatten().fold(circle, |b, s| {
            let arc = Bbox::EMPTY.with(c + s.from * r).with(c + s.to * r);
            let axes =
                [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)].map(|(x, y)| Point::new(x, y));
            let arc = axes
                .into_iter()
                .zip(s.holds_axes())
                .filter(|&(_, holds)| holds)
                .fold(arc, |a, (d, _)| a.with(c + d * r));
            b.meet(arc)
        })
    }

    /// Its arc as [`ArcKeys`] about its centre, widened by `along` at both ends for `near`
    /// (the arc itself the whole circle unless `exact`: see [`Membership::arc_keys`]).
    fn keys(&self, along: f64, exact: bool) -> ArcKeys {
        let keys = |slack: f64| {
            self.sectors
                .map(|s| s.map_or(KeyRange::ALL, |s| s.keys(slack)))
        };
        ArcKeys {
            exact: if exact { keys(0.0) } else { [KeyRange::ALL; 2] },
            near: keys(along / self.radius),
        }
    }

    /// Whether the direction from the centre to `p` lies in both sectors, each tested by `holds`.
    fn holds(&self, p: Point, holds: impl Fn(&Sector, Point) -> bool) -> bool {
        let v = p - self.centre;
        self.sectors.iter().all(|s| s.is_none_or(|s| holds(&s, v)))
    }
}

impl LimitedFinger {
    /// Finger `n` (1-based) of `hand` at orientation `phi`. Fingers without limits
    /// must have two links too (one or three and more with limits elsewhere in the hand are
    /// refused: see [`FingerLimits::of`]).
    pub fn new(hand: &PlanarHand, n: usize, phi: f64) -> Result<LimitedFinger, HandError> {
        let free = FingerLimits {
            theta1: None,
            theta2: None,
            psi: None,
        };
        let limits = FingerLimits::of(hand, n)?.unwrap_or(free);
        let finger = &hand.fingers[n - 1];
        if finger.links.len() != 2 {
            return Err(HandError::Unsupported {
                what: format!(
                    "finger {n} has {} link(s) in a hand with limits",
                    finger.links.len()
                ),
                why: "a hand with limits is computed exactly when every finger has two links",
            });
        }
        Ok(LimitedFinger::of(
            finger.base_point(),
            [finger.links[0], finger.links[1]],
            finger.contact_vector().rotated(phi),
            phi,
            limits,
        ))
    }

    /// The finger of base `base`, links `l1, l2`, tip `offset` from `P`, at orientation `phi`.
    fn of(
        base: Point,
        links: [f64; 2],
        offset: Point,
        phi: f64,
        limits: FingerLimits,
    ) -> LimitedFinger {
        let turn = Point::unit(phi);
        Self::with_sectors(
            base,
            links,
            offset,
            (phi, turn),
            limits,
            Sector::all(&limits),
        )
    }

    /// [`of`](Self::of) with `u(φ)` and the limits' sectors given (a sweep over designs
    /// finds them once).
    fn with_sectors(
        base: Point,
        [l1, l2]: [f64; 2],
        offset: Point,
        (phi, turn): (f64, Point),
        limits: FingerLimits,
        sectors: [Option<Sector>; 3],
    ) -> LimitedFinger {
        let bounding = Self::bounding(base, [l1, l2], offset, turn, sectors);
        // The stretched and folded circles bound only where the elbow may pass them.
        let live = [limits.elbow_allows(0.0), limits.elbow_allows(PI)];
        let mut arc_boxes = [Bbox::EMPTY; CIRCLES];
        for (k, (a, b)) in arc_boxes.iter_mut().zip(&bounding).enumerate() {
            if b.radius > 0.0 && live.get(k).is_none_or(|&l| l) {
                *a = b.bbox();
            }
        }
        let reach_box = arc_boxes.iter().fold(Bbox::EMPTY, |a, &b| a.union(b));
        LimitedFinger {
            base,
            l1,
            l2,
            offset,
            phi,
            limits,
            sectors,
            turn,
            bounding,
            distal: sectors[2].map(|s| s.rotated(-turn)),
            reach_box,
            arc_boxes,
        }
    }

    /// Each candidate circle's [`Bounding`], from the angles along it (`v` the direction from
    /// its centre, `a`, `b` the links):
    /// - stretched, about `E`: `θ1 = arg v`, `ψ = θ1 + π − φ`;
    /// - folded, about `E`: `θ1 = arg v` (`+ π` where `a < b`), `ψ = θ1 − φ`;
    /// - the elbow at `c`, about `E`: `θ1 = arg v − β`, `β = arg(a + b·u(c))`,
    ///   `ψ = θ1 + c + π − φ`;
    /// - the proximal joint at `c`, about the elbow `E + a·u(c)`: `θ2 = arg v − c`,
    ///   `ψ = arg v + π − φ`;
    /// - the contact at `c`, about `E − b·u(c + φ)`: `θ1 = arg v`, `θ2 = c + φ + π − arg v`.
    fn bounding(
        base: Point,
        [a, b]: [f64; 2],
        offset: Point,
        turn: Point,
        [theta1, theta2, psi]: [Option<Sector>; 3],
    ) -> [Bounding; CIRCLES] {
        let rotated = |s: Option<Sector>, by: Point| s.map(|s| s.rotated(by));
        let at = |centre: Point, radius: f64, sectors: [Option<Sector>; 2]| Bounding {
            centre: centre - offset,
            radius,
            sectors,
        };
        let against = -turn;
        let folded = if a < b {
            Point::new(-1.0, 0.0)
        } else {
            Point::new(1.0, 0.0)
        };
        let elbow = |c: Point| {
            let beta = Point::new(a, 0.0) + c * b;
            let radius = beta.norm();
            let beta = beta * (1.0 / radius);
            at(
                base,
                radius,
                [
                    rotated(theta1, beta),
                    rotated(psi, times(times(beta, against), Point::new(c.x, -c.y))),
                ],
            )
        };
        let proximal = |c: Point| at(base + c * a, b, [rotated(theta2, c), rotated(psi, against)]);
        let contact = |c: Point| {
            let distal = times(c, turn);
            at(
                base - distal * b,
                a,
                [theta1, theta2.map(|s| s.reflected(-distal))],
            )
        };
        let ends = |s: Option<Sector>, f: &dyn Fn(Point) -> Bounding| {
            s.map_or([Bounding::NONE; 2], |s| [f(s.from), f(s.to)])
        };
        let [e0, e1] = ends(theta2, &elbow);
        let [p0, p1] = ends(theta1, &proximal);
        let [c0, c1] = ends(psi, &contact);
        [
            at(base, a + b, [theta1, rotated(psi, against)]),
            at(
                base,
                (a - b).abs(),
                [rotated(theta1, folded), rotated(psi, times(turn, folded))],
            ),
            e0,
            e1,
            p0,
            p1,
            c0,
            c1,
        ]
    }

    /// The reach of the tip from the base, `(l1 + l2, |l1 − l2|)`: outer and inner radius.
    pub fn reach(&self) -> (f64, f64) {
        (self.l1 + self.l2, (self.l1 - self.l2).abs())
    }

    /// Where the object's reference point `P` must lie for the tip to be in reach, with no
    /// limits: the ring [`reach_ring`](Self::reach_ring) about `E − R(φ)p`.
    pub fn reach_centre(&self) -> Point {
        self.base - self.offset
    }

    /// The reach as a ring, `(|l1 − l2|, l1 + l2)`: inner and outer radius.
    fn reach_ring(&self) -> (f64, f64) {
        let (outer, inner) = self.reach();
        (inner, outer)
    }

    /// The tip's distance from the base at elbow angle `theta2`.
    fn reach_at(&self, theta2: f64) -> f64 {
        let (a, b) = (self.l1, self.l2);
        (a * a + b * b + 2.0 * a * b * theta2.cos()).max(0.0).sqrt()
    }

    /// The candidate circles of `P`, in [`LimitCircle::ALL`] order; one that does not apply has
    /// radius 0, which the engine skips.
    pub fn circles(&self) -> [Circle; CIRCLES] {
        let l = &self.limits;
        let moved = |c: Point, r: f64| Circle::new(c - self.offset, r);
        let none = Circle::new(self.base - self.offset, 0.0);
        let [e0, e1] = l.theta2.map_or([none; 2], |r| {
            r.ends().map(|c| moved(self.base, self.reach_at(c)))
        });
        // (The sector's ends are `Point::unit` of the range's: no trigonometry again.)
        let [p0, p1] = self.sectors[0].map_or([none; 2], |s| {
            [s.from, s.to].map(|c| moved(self.base + c * self.l1, self.l2))
        });
        let [c0, c1] = l.psi.map_or([none; 2], |r| {
            r.ends()
                .map(|c| moved(self.base - Point::unit(c + self.phi) * self.l2, self.l1))
        });
        [
            if l.elbow_allows(0.0) {
                moved(self.base, self.l1 + self.l2)
            } else {
                none
            },
            if l.elbow_allows(PI) {
                moved(self.base, (self.l1 - self.l2).abs())
            } else {
                none
            },
            e0,
            e1,
            p0,
            p1,
            c0,
            c1,
        ]
    }

    /// Whether its candidate circle `kind` applies: has a radius in [`circles`](Self::circles)
    /// (which this answers without computing them).
    pub fn has_circle(&self, kind: LimitCircle) -> bool {
        let (l, a, b) = (&self.limits, self.l1, self.l2);
        match kind {
            LimitCircle::Stretched => l.elbow_allows(0.0) && a + b > 0.0,
            LimitCircle::Folded => l.elbow_allows(PI) && (a - b).abs() > 0.0,
            LimitCircle::ElbowAtStart | LimitCircle::ElbowAtEnd => l.theta2.is_some_and(|r| {
                self.reach_at(r.ends()[usize::from(kind == LimitCircle::ElbowAtEnd)]) > 0.0
            }),
            LimitCircle::ProximalAtStart | LimitCircle::ProximalAtEnd => {
                l.theta1.is_some() && b > 0.0
            }
            LimitCircle::ContactAtStart | LimitCircle::ContactAtEnd => l.psi.is_some() && a > 0.0,
        }
    }

    /// The pairs of its candidate circles that touch by construction, and where: a proximal or
    /// contact limit's circle touches the stretched one (`θ2 = 0`) and the folded one
    /// (`θ2 = π`) at the corner of the joints' domain where that edge meets them. The proximal
    /// one at `c` is `l2` about `E + l1·u(c)`, `l1` from the centre of the others (`E`): it
    /// touches them at `E + (l1 ± l2)·u(c)`. The contact one at `c` is `l1` about
    /// `E − l2·u(c + φ)`, `l2` from `E`: at `E ∓ (l1 ± l2)·u(c + φ)`, that is
    /// `E − (l1 + l2)·u(c + φ)` and `E + (l1 − l2)·u(c + φ)`. Computed, such circles meet at two
    /// points a root of rounding apart or not at all; named, the engine splits both at the
    /// corner (see [`Tangency`]).
    pub fn tangencies(&self, mut each: impl FnMut(LimitCircle, LimitCircle, Point)) {
        let live = |kind: LimitCircle| self.has_circle(kind);
        let (a, b) = (self.l1, self.l2);
        let at = |direction: Point, r: f64| self.base + direction * r - self.offset;
        let [theta1, _, psi] = self.sectors;
        let mut touch = |p: LimitCircle, q: LimitCircle, point: Point| {
            if live(p) && live(q) {
                each(p, q, point);
            }
        };
        if let Some(s) = theta1 {
            for (c, kind) in [
                (s.from, LimitCircle::ProximalAtStart),
                (s.to, LimitCircle::ProximalAtEnd),
            ] {
                touch(kind, LimitCircle::Stretched, at(c, a + b));
                touch(kind, LimitCircle::Folded, at(c, a - b));
            }
        }
        if let Some(s) = psi {
            for (c, kind) in [
                (s.from, LimitCircle::ContactAtStart),
                (s.to, LimitCircle::ContactAtEnd),
            ] {
                let distal = times(c, self.turn);
                touch(kind, LimitCircle::Stretched, at(distal, -(a + b)));
                touch(kind, LimitCircle::Folded, at(distal, a - b));
            }
        }
    }

    /// The two inverse-kinematics solutions `(θ1, θ2)` that put the tip at `P + R(φ)p`
    /// (`θ2 ≥ 0` first — elbow b; the witness's poses, from [`inverse`](crate::inverse), put
    /// elbow a, `θ2 ≤ 0`, first), or `None` if it is out of reach by more than `reach_slack`.
    pub fn solutions(&self, p: Point, reach_slack: f64) -> Option<[(f64, f64); 2]> {
        let (heading, t2) = self.elbow(p, reach_slack)?;
        Some([t2, -t2].map(|theta2| self.solution(heading, theta2)))
    }

    /// The direction from the base to the tip and the elbow's `|θ2|` that put the tip at
    /// `P + R(φ)p`, or `None` out of reach by more than `reach_slack`.
    fn elbow(&self, p: Point, reach_slack: f64) -> Option<(f64, f64)> {
        let w = p + self.offset - self.base;
        let d = w.norm();
        let (a, b) = (self.l1, self.l2);
        if d > a + b + reach_slack || d < (a - b).abs() - reach_slack {
            return None;
        }
        let cos2 = ((d * d - a * a - b * b) / (2.0 * a * b)).clamp(-1.0, 1.0);
        Some((w.angle(), cos2.acos()))
    }

    /// The solution `(θ1, θ2)` of elbow angle `theta2` for the tip in direction `heading`.
    fn solution(&self, heading: f64, theta2: f64) -> (f64, f64) {
        let (a, b) = (self.l1, self.l2);
        (
            heading - (b * theta2.sin()).atan2(a + b * theta2.cos()),
            theta2,
        )
    }

    /// Whether the solution `(θ1, θ2)` keeps every angle within its limit, or within `slack`
    /// radians of it.
    pub fn allows(&self, (theta1, theta2): (f64, f64), slack: f64) -> bool {
        let l = &self.limits;
        let psi = theta1 + theta2 + PI - self.phi;
        l.theta1.is_none_or(|r| r.contains(theta1, slack))
            && l.theta2.is_none_or(|r| r.contains(theta2, slack))
            && l.psi.is_none_or(|r| r.contains(psi, slack))
    }

    /// The angle that moves the tip by the tolerance's length at most: the slack of a limit.
    pub fn angle_slack(&self, tol: &Tolerance) -> f64 {
        tol.length / (self.l1 + self.l2)
    }

    /// Whether the tip reaches `P + R(φ)p` within the limits: exactly (`tol` None), or within
    /// the tolerance (its length in reach, and the angle that moves the tip by it).
    pub fn reaches(&self, p: Point, tol: Option<&Tolerance>) -> bool {
        let Some(tol) = tol else {
            return self.reaches_exactly(p);
        };
        let angle = self.angle_slack(tol);
        // `solutions`' arithmetic, the second elbow only if the first is out of its limits.
        self.elbow(p, tol.length).is_some_and(|(heading, t2)| {
            self.allows(self.solution(heading, t2), angle)
                || self.allows(self.solution(heading, -t2), angle)
        })
    }

    /// [`reaches`](Self::reaches) without a tolerance, by directions instead of angles: the
    /// elbow's `(cos θ2, ±sin θ2)` from the law of cosines, `u(θ1)` along
    /// `w·conj(l1 + l2·u(θ2))` (`w` the tip from the base, which is `u(θ1)` times that), and
    /// `ψ`'s along `−u(θ1)·u(θ2)·conj(u(φ))`, each tested by [`Sector::holds`]. One square root
    /// and no trigonometry; the same decisions as the angles', but for rounding.
    fn reaches_exactly(&self, p: Point) -> bool {
        self.reaches_with(p, &[1.0, -1.0])
    }

    /// Whether the tip reaches `P + R(φ)p` within the limits in working mode `sign` (`θ2 ≤ 0`
    /// where negative, `θ2 ≥ 0` otherwise), exactly: [`reaches`](Self::reaches)' test by
    /// directions for that elbow alone.
    pub fn reaches_in_mode(&self, p: Point, sign: i8) -> bool {
        self.reaches_with(p, &[if sign < 0 { -1.0 } else { 1.0 }])
    }

    /// Whether some elbow of `signs` (`±1`: the sign of `sin θ2`) reaches `p` within the limits.
    fn reaches_with(&self, p: Point, signs: &[f64]) -> bool {
        let w = p + self.offset - self.base;
        let d2 = w.dot(w);
        let (a, b) = (self.l1, self.l2);
        if d2 > (a + b) * (a + b) || d2 < (a - b) * (a - b) {
            return false;
        }
        let cos2 = ((d2 - a * a - b * b) / (2.0 * a * b)).clamp(-1.0, 1.0);
        let sin2 = (1.0 - cos2 * cos2).max(0.0).sqrt();
        signs
            .iter()
            .any(|&s| self.admits(w, Point::new(cos2, s * sin2)))
    }

    /// Whether the pose with the tip at `w` from the base and the elbow's direction `elbow`
    /// (`u(θ2)`) keeps every angle within its limit: `θ2` on `elbow`, `θ1` on the proximal
    /// link's direction `w·conj(l1 + l2·u(θ2))`, and `ψ` on the distal link's, their product
    /// (`ψ`'s sector turned to the distal link's direction, [`Bounding`]'s `against`).
    fn admits(&self, w: Point, elbow: Point) -> bool {
        let [theta1, theta2, _] = &self.sectors;
        if theta2.is_some_and(|s| !s.holds(elbow)) {
            return false;
        }
        let proximal = over(w, Point::new(self.l1, 0.0) + elbow * self.l2);
        theta1.is_none_or(|s| s.holds(proximal))
            && self.distal.is_none_or(|s| s.holds(times(proximal, elbow)))
    }

    /// Whether `p`, a point of this finger's candidate circle `kind`, lies on the arc of it
    /// that can bound the finger's reach: the image of the edge of the joints' domain that the
    /// circle is, where the other joints keep within their limits (the finger stretched or
    /// folded: the tip's direction and `ψ`; an elbow limit: `θ1` and `ψ`; a proximal limit:
    /// `θ2` and `ψ`; a contact limit: `θ1` and `θ2`). Off that arc the finger's reach is the
    /// same on both sides of the circle, near it.
    fn bounds_along(&self, kind: LimitCircle, p: Point) -> bool {
        self.bounds_along_by(kind, p, Sector::holds)
    }

    /// [`bounds_along`](Self::bounds_along) with each limit's test `holds`: the direction from
    /// the circle's centre in its [`Bounding`]'s sectors.
    fn bounds_along_by(
        &self,
        kind: LimitCircle,
        p: Point,
        holds: impl Fn(&Sector, Point) -> bool + Copy,
    ) -> bool {
        self.bounding[kind as usize].holds(p, holds)
    }
}

/// The points `by` inside and outside `point`, along the normal of the first of the candidate
/// circles `on` it lies on (`point` itself twice on a circle of no radius): where a membership
/// probes the two sides of a piece.
pub fn probes_beside(point: Point, on: &[usize], circles: &[Circle], by: f64) -> [Point; 2] {
    match on.first().map(|&k| circles[k]) {
        Some(c) if c.radius > 0.0 => {
            let out = (point - c.center) * (1.0 / c.radius);
            [point - out * by, point + out * by]
        }
        _ => [point; 2],
    }
}

/// Membership in the workspace of fingers with limits, for the engine.
pub struct LimitedMembership<'a> {
    /// The fingers at the orientation.
    pub fingers: &'a [LimitedFinger],
    /// The tolerance.
    pub tol: Tolerance,
    /// The finger that last turned a probe away, asked first next time (consecutive pieces
    /// mostly lie in the same cells; every finger must accept a probe, in any order, so the
    /// answer is the same).
    first: Cell<usize>,
    /// The one finger along whose circles alone the boundary is sought (`None`: every
    /// finger's), and whether one of its circles was found to coincide with another finger's.
    along: Option<(usize, Cell<bool>)>,
}

impl<'a> LimitedMembership<'a> {
    /// Membership in the workspace of `fingers`, decided with `tol`.
    pub fn new(fingers: &'a [LimitedFinger], tol: &Tolerance) -> Self {
        LimitedMembership {
            fingers,
            tol: *tol,
            first: Cell::new(0),
            along: None,
        }
    }

    /// The same membership, for the area kernels, with the boundary sought only along the
    /// circles of finger `k` (the first is 0): [`fate`](Membership::fate) gives up every other
    /// finger's circles, whose crossings still split finger `k`'s. The arcs found are the
    /// region's boundary arcs on finger `k`'s circles, all of them, but for where one of its
    /// circles coincides with another finger's ([`coincided`](Self::coincided)).
    pub(crate) fn along(fingers: &'a [LimitedFinger], tol: &Tolerance, k: usize) -> Self {
        LimitedMembership {
            along: Some((k, Cell::new(false))),
            ..LimitedMembership::new(fingers, tol)
        }
    }

    /// Whether, with the boundary sought along one finger's circles, a circle of another
    /// finger coincided with one of its own or of a third (then the engine's one boundary curve
    /// for the two was kept or given up whole, by which finger came first).
    pub(crate) fn coincided(&self) -> bool {
        self.along.as_ref().is_some_and(|(_, c)| c.get())
    }

    /// Whether every finger reaches `probe` exactly, within its limits.
    fn all_reach(&self, probe: Point) -> bool {
        self.all_reach_of(probe, u64::MAX)
    }

    /// Whether every finger of `which` (bits, finger `k` the `k`-th) reaches `probe` exactly.
    fn all_reach_of(&self, probe: Point, which: u64) -> bool {
        let asked = |k: usize| which >> k.min(63) & 1 == 1;
        let first = self.first.get();
        if asked(first)
            && self
                .fingers
                .get(first)
                .is_some_and(|f| !f.reaches(probe, None))
        {
            return false;
        }
        for (k, f) in self.fingers.iter().enumerate() {
            if k != first && asked(k) && !f.reaches(probe, None) {
                self.first.set(k);
                return false;
            }
        }
        true
    }

    /// The points beside `point` (on the circles `on`), probed along the first one's normal:
    /// inside and outside.
    fn probes(&self, point: Point, on: &[usize], circles: &[Circle]) -> [Point; 2] {
        probes_beside(point, on, circles, PROBE * self.tol.length)
    }
}

impl Membership for LimitedMembership<'_> {
    fn contains_beside(&self, point: Point, on: &[usize], side: Side, circles: &[Circle]) -> bool {
        let [inside, outside] = self.probes(point, on, circles);
        self.all_reach(match side {
            Side::Inside => inside,
            Side::Outside => outside,
        })
    }

    fn sides(&self, point: Point, on: &[usize], circles: &[Circle]) -> (bool, bool) {
        let [inside, outside] = self.probes(point, on, circles);
        (self.all_reach(inside), self.all_reach(outside))
    }

    /// Only the fingers whose circles the piece lies on are probed on its two sides; every
    /// other finger is asked at its midpoint (its circles split the piece where they cross
    /// it, so along the piece its reach changes nowhere), and one asking, not two, settles
    /// most pieces, which lie outside some other finger's reach. Probes would see that
    /// finger's reach change only where one of its circles passes within [`PROBE`]
    /// tolerances of the piece without crossing it: a sliver the tolerance allows for.
    fn piece_sides(&self, point: Point, on: &[usize], circles: &[Circle]) -> (bool, bool) {
        let owners = owners(on);
        if !self.all_reach_of(point, !owners) {
            return (false, false);
        }
        let [inside, outside] = self.probes(point, on, circles);
        (
            self.all_reach_of(inside, owners),
            self.all_reach_of(outside, owners),
        )
    }

    fn contains(&self, point: Point) -> bool {
        self.fingers
            .iter()
            .all(|f| f.reaches(point, Some(&self.tol)))
    }

    /// A finger's reach is bounded by its candidate circles only along the arcs that are
    /// images of its joints' domain's edges ([`LimitedFinger::bounds_along`]). Their ends are
    /// corners of the domain, where the circle meets (or touches) another of the finger's
    /// circles, so the engine splits there and each piece lies on an arc or off it. Circles
    /// that coincide (a finger's elbow limits `±c` give one circle twice) bound only on their
    /// arcs' union: off every one of them no finger's reach changes across the circle. Their
    /// arcs' ends are split too, where the one circle they are meets each member's finger's
    /// other circles (every crossing of a circle that coincides with another splits).
    fn may_bound(&self, _i: usize, on: &[usize], point: Point) -> bool {
        on.iter().any(|&c| {
            let (finger, kind) = limit_circle_ref(c);
            self.fingers[finger - 1].bounds_along(kind, point)
        })
    }

    /// The arc of the circle that can bound its finger's reach
    /// (`LimitedFinger::bounds_along`), and the same widened at both ends by at least
    /// [`PROBE`] tolerances plus `SPLIT_SLACK` of the hand's size along the circle: a crossing at a
    /// corner of a finger's domain, where rounding may put it on neither of two arcs, always
    /// splits, and one farther off either circle's arc changes nothing along the other.
    fn arc_keys(&self, i: usize, pieces: bool) -> Option<ArcKeys> {
        let (finger, kind) = limit_circle_ref(i);
        let b = &self.fingers[finger - 1].bounding[kind as usize];
        let along = PROBE * self.tol.length + SPLIT_SLACK * self.tol.scale;
        Some(b.keys(along, pieces))
    }

    fn bounds_on_arcs(&self) -> bool {
        true
    }

    /// The kernel's fast path: a circle every point of which, probes included, lies outside
    /// some other finger's reach (its annulus `|l1 − l2| ≤ |P − (E − R(φ)p)| ≤ l1 + l2`, by a
    /// margin for rounding) bounds nothing — inverse kinematics rejects every probe of it.
    /// With the boundary sought along one finger's circles ([`along`](Self::along)), every
    /// other finger's circle is given up here, and circles of two fingers found to coincide
    /// are noted.
    fn fate(&self, i: usize, on: &[usize], circles: &[Circle], e: f64) -> Option<u64> {
        if let Some((k, coincided)) = &self.along {
            if owners(on).count_ones() > 1 {
                coincided.set(true);
            }
            if i / CIRCLES != *k {
                return None;
            }
        }
        let circle = circles[i];
        let by = e + PROBE * self.tol.length;
        // The box of the circle's arc, where it stands alone (its pieces off the arc bound
        // nothing), and the rounding of its coordinates.
        let arc = match on {
            &[c] => {
                let (finger, kind) = limit_circle_ref(c);
                Some(self.fingers[finger - 1].arc_boxes[kind as usize])
            }
            _ => None,
        };
        let far = 1e-12 * circle.center.norm();
        for (k, f) in self.fingers.iter().enumerate() {
            if on.iter().any(|&c| c / CIRCLES == k) {
                continue;
            }
            let d = circle.center.distance(f.reach_centre());
            let margin = 1e-12 * (d + circle.radius + f.l1 + f.l2) + by;
            if rings_apart(d, (circle.radius, circle.radius), f.reach_ring(), margin)
                || arc.is_some_and(|a| f.reach_box.apart(&a, margin + far))
            {
                return None;
            }
        }
        Some(u64::MAX)
    }
}

impl LimitedMembership<'_> {
    /// Whether two fingers' reaches lie apart by more than the probes could bridge (outer
    /// disks apart, or one inside the other's hole): then no piece of any circle bounds the
    /// workspace, and its area is 0.
    pub(crate) fn reaches_apart(&self) -> bool {
        let margin = |a: &LimitedFinger, b: &LimitedFinger| {
            let size = |f: &LimitedFinger| f.base.norm() + f.offset.norm() + f.l1 + f.l2;
            1e-12 * (size(a) + size(b)) + 2.0 * PROBE * self.tol.length
        };
        self.fingers.iter().enumerate().any(|(k, a)| {
            self.fingers[..k].iter().any(|b| {
                let d = a.reach_centre().distance(b.reach_centre());
                rings_apart(d, a.reach_ring(), b.reach_ring(), margin(a, b))
                    || a.reach_box.apart(&b.reach_box, margin(a, b))
            })
        })
    }
}

/// The fingers (bits, finger `k` the `k`-th; the 64th stands for the rest) of the candidate
/// circles `on`.
fn owners(on: &[usize]) -> u64 {
    on.iter().fold(0, |b, &c| b | 1 << (c / CIRCLES).min(63))
}

/// Whether two rings (annuli, given as `(inner, outer)` radii; a circle is a ring of no
/// width, a point one of radius 0) whose centres lie `d` apart share no point, by more than
/// `margin`: the outer disks apart, or one ring inside the other's hole.
fn rings_apart(
    d: f64,
    (inner_a, outer_a): (f64, f64),
    (inner_b, outer_b): (f64, f64),
    margin: f64,
) -> bool {
    d > outer_a + outer_b + margin
        || d + outer_a < inner_b - margin
        || d + outer_b < inner_a - margin
}

/// Every finger's candidate circles, [`CIRCLES`] a finger (see [`limit_circle_ref`]).
pub fn limited_circles(fingers: &[LimitedFinger]) -> Vec<Circle> {
    fingers.iter().flat_map(LimitedFinger::circles).collect()
}

/// Every finger's pairs of candidate circles that touch by construction, appended to `out`
/// (indices as [`limited_circles`]'): [`LimitedFinger::tangencies`].
pub fn limited_tangencies(fingers: &[LimitedFinger], out: &mut Vec<Tangency>) {
    for (k, f) in fingers.iter().enumerate() {
        f.tangencies(|a, b, point| {
            out.push(Tangency {
                first: k * CIRCLES + a as usize,
                second: k * CIRCLES + b as usize,
                point,
            })
        });
    }
}

/// [`constant_orientation`](crate::constant_orientation) of a hand with limits: in the hand's
/// own frame, traced over every finger's candidate circles with [`LimitedMembership`]; the
/// witness is the region's deepest point ([`deepest_point`], to [`DEPTH`] of the hand's size),
/// its poses marked by whether they keep within the limits.
pub(crate) fn limited_constant_orientation(
    hand: &PlanarHand,
    phi: f64,
) -> Result<Workspace, HandError> {
    let frame = HandFrame::of(hand);
    let own = frame.own(hand);
    let tol = own.tolerance();
    let fingers = limited_fingers(&own, phi)?;
    let (outcome, region, mut point) = limited_region(&fingers, &tol);
    if outcome == Outcome::Region {
        // The pose a designer would believe: the point deepest inside the region, where every
        // finger has the most room (issue 13), not the first point the search found.
        let membership = LimitedMembership::new(&fingers, &tol);
        if let Some((deepest, _, _)) = deepest_point(&region, &membership, DEPTH * tol.scale) {
            point = Some(deepest);
        }
    }
    let witness = point.and_then(|p| {
        let at = |q: Point| limited_witness(&own, &fingers, q, phi, &tol);
        let inside = |q: Point| fingers.iter().all(|f| f.reaches(q, None));
        at(p).map(|w| settle(&own, w, &region, inside, at, phi, &tol))
    });
    let ruled_out_by = (outcome == Outcome::Empty).then(|| RuledOut {
        fingers: (1..=fingers.len()).collect(),
        circles: (1..=fingers.len())
            .map(|finger| CircleRef {
                finger,
                kind: CircleKind::Outer,
            })
            .collect(),
        reason: "no position of the object lets every finger reach its contact with its \
                 joints and contact within their limits"
            .to_owned(),
    });
    let original = limited_circles(&limited_fingers(hand, phi)?);
    Ok(Workspace {
        phi,
        outcome,
        region: frame.region(region, &original),
        witness: witness.map(|w| frame.witness(w)),
        ruled_out_by,
        annuli: hand.annuli(phi),
        tolerance: frame.tolerance(tol),
        limited: true,
    })
}

/// The limits of each finger of the report's symmetric hand `design` under `limits`: what
/// [`FingerLimits::of`] gives each finger of `limits.apply(design.hand())` in its own frame
/// (`None`: no limit narrower than a turn). No length changes them — the joints' and the
/// contact's limits are angles, and the grasp triangle's sides keep their directions at its
/// corners however large it is — so a sweep over designs computes them once
/// ([`symmetric_limited_fingers`]).
pub fn symmetric_finger_limits(
    design: &SymmetricHand,
    limits: &SymmetricLimits,
) -> Result<SymmetricFingerLimits, HandError> {
    let hand = limits.apply(design.hand()?)?;
    let own = HandFrame::of(&hand).own(&hand);
    let mut each = [None; 3];
    for (n, l) in each.iter_mut().enumerate() {
        *l = FingerLimits::of(&own, n + 1)?;
    }
    // Which joints have a limit: the same for every finger, unless turning a range of a full
    // turn by 120° or 240° made it a rounding narrower for one finger (−87.7..272.3 does).
    let limited = |l: &Option<FingerLimits>| {
        l.map(|l| [l.theta1.is_some(), l.theta2.is_some(), l.psi.is_some()])
    };
    Ok(SymmetricFingerLimits {
        each,
        sectors: each.map(|l| l.as_ref().map_or([None; 3], Sector::all)),
        turned: each.iter().all(|l| limited(l) == limited(&each[0])),
    })
}

/// The limits of the three fingers of the report's symmetric hand, as
/// [`symmetric_finger_limits`] finds them (the only way to make one): each finger's are finger
/// 1's turned by `(i − 1)·120°`, so the hand with them turns onto itself by a third of a turn
/// about the palm's centre, which
/// [`symmetric_limited_area`](crate::kernel::AreaKernel::symmetric_limited_area) relies on
/// where [`turned`](Self::turned) says so.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymmetricFingerLimits {
    each: [Option<FingerLimits>; 3],
    /// Each finger's limits as sectors, found once for every design.
    sectors: [[Option<Sector>; 3]; 3],
    /// Whether every finger limits the same joints (else rounding broke the turn's symmetry).
    turned: bool,
}

impl SymmetricFingerLimits {
    /// Each finger's limits (`None`: no limit narrower than a turn).
    pub fn each(&self) -> &[Option<FingerLimits>; 3] {
        &self.each
    }

    /// Whether each finger's limits are finger 1's turned, to rounding: every finger limits
    /// the same joints. (Not so where a limit of a full turn, turned by 120° or 240°, comes
    /// out a rounding narrower than a turn for one finger alone.)
    pub fn turned(&self) -> bool {
        self.turned
    }
}

/// The fingers of the report's symmetric hand `design` at orientation `phi` (radians), with
/// each finger's `limits` (from [`symmetric_finger_limits`]), in the hand's own
/// frame, with that frame and the hand's tolerance: what [`limited_fingers`] gives for
/// `limits.apply(design.hand())` in its own frame (the same arithmetic, so the same bits but
/// for the object's directions, computed once for all designs), without building the hand or
/// allocating: a design of an atlas.
#[inline(always)]
pub fn symmetric_limited_fingers(
    design: &SymmetricHand,
    limits: &SymmetricFingerLimits,
    phi: f64,
) -> ([LimitedFinger; 3], HandFrame, Tolerance) {
    let placed = design.bases_and_contacts();
    let reach = design.l1 + design.l2;
    let frame = HandFrame::around(placed.iter().map(|&(b, p)| (b, p.norm(), reach)));
    // `HandFrame::own`'s arithmetic, then `PlanarHand::scale`'s.
    let own = placed.map(|(b, p)| {
        (
            (b - frame.origin) * (1.0 / frame.unit),
            Point::new(p.x / frame.unit, p.y / frame.unit),
        )
    });
    let links = [design.l1 / frame.unit, design.l2 / frame.unit];
    let scale = own
        .iter()
        .map(|&(b, p)| b.norm() + p.norm() + (links[0] + links[1]))
        .fold(0.0, f64::max);
    let free = FingerLimits {
        theta1: None,
        theta2: None,
        psi: None,
    };
    let turn = Point::unit(phi);
    let finger = |k: usize| {
        let (base, contact) = own[k];
        LimitedFinger::with_sectors(
            base,
            links,
            // (`contact.rotated(phi)`, the same products.)
            times(contact, turn),
            (phi, turn),
            limits.each[k].unwrap_or(free),
            limits.sectors[k],
        )
    };
    // (Built in place: `[0, 1, 2].map` copies each finger, 1.7 KB, several times.)
    let fingers = [finger(0), finger(1), finger(2)];
    (fingers, frame, Tolerance::for_scale(scale))
}

/// Every finger of `hand` at orientation `phi`, with its limits.
pub fn limited_fingers(hand: &PlanarHand, phi: f64) -> Result<Vec<LimitedFinger>, HandError> {
    hand.fingers
        .iter()
        .enumerate()
        .map(|(i, _)| LimitedFinger::new(hand, i + 1, phi))
        .collect()
}

/// The finger poses at `P = p` ([`witness_at`]), each marked by whether it keeps within the
/// limits; `None` if a finger does not reach.
fn limited_witness(
    hand: &PlanarHand,
    fingers: &[LimitedFinger],
    p: Point,
    phi: f64,
    tol: &Tolerance,
) -> Option<Witness> {
    let mut witness = witness_at(hand, p, phi, tol)?;
    for (pose, f) in witness.fingers.iter_mut().zip(fingers) {
        let slack = f.angle_slack(tol);
        pose.within_limits = Some(pose.configurations.each_ref().map(|c| {
            let q = &c.joint_angles;
            f.allows((q[0], q[1]), slack)
        }));
    }
    Some(witness)
}

/// Finger `n`'s (1-based) candidate circles as the object turns, for the orientation analysis: each
/// centre is `E' − R(φ)·p'` with a fixed radius, given as `(E', p', radius)`, in
/// [`LimitCircle::ALL`] order, leaving out those that do not apply. (The contact circles turn
/// against the others: `E − l2·u(ψ + φ) − R(φ)p = E − R(φ)(p + l2·u(ψ))`.)
pub(crate) fn moving_parts(
    hand: &PlanarHand,
    n: usize,
) -> Result<Vec<(Point, Point, f64)>, HandError> {
    let f = LimitedFinger::new(hand, n, 0.0)?;
    let (e, p) = (f.base, hand.fingers[n - 1].contact_vector());
    let l = &f.limits;
    let mut out = Vec::with_capacity(CIRCLES);
    if l.elbow_allows(0.0) {
        out.push((e, p, f.l1 + f.l2));
    }
    if l.elbow_allows(PI) {
        out.push((e, p, (f.l1 - f.l2).abs()));
    }
    for c in l.theta2.iter().flat_map(AngleRange::ends) {
        out.push((e, p, f.reach_at(c)));
    }
    for c in l.theta1.iter().flat_map(AngleRange::ends) {
        out.push((e + Point::unit(c) * f.l1, p, f.l2));
    }
    for c in l.psi.iter().flat_map(AngleRange::ends) {
        out.push((e, p + Point::unit(c) * f.l2, f.l1));
    }
    Ok(out)
}

/// Whether the workspace of `hand` (with limits, in its own frame) at `phi` is not empty.
pub(crate) fn limited_outcome(
    hand: &PlanarHand,
    phi: f64,
    tol: &Tolerance,
) -> Result<Outcome, HandError> {
    Ok(limited_region(&limited_fingers(hand, phi)?, tol).0)
}

/// The traced workspace of `fingers` (at one orientation, with limits): outcome, region, a
/// point of it.
pub(crate) fn limited_region(
    fingers: &[LimitedFinger],
    tol: &Tolerance,
) -> (Outcome, crate::region::ArcRegion, Option<Point>) {
    let circles = limited_circles(fingers);
    let mut tangencies = Vec::new();
    limited_tangencies(fingers, &mut tangencies);
    let membership = LimitedMembership::new(fingers, tol);
    let region = trace_with(&circles, &tangencies, &membership, tol);
    classify_traced(region, &circles, &membership, tol)
}

/// The engine's area of the workspace of `fingers` (at one orientation, with limits): the
/// boundary traced and classified, as [`constant_orientation`](crate::constant_orientation)
/// has it (0 unless the workspace has interior) — what
/// [`limited_area`](crate::kernel::limited_area) reproduces without the boundary.
pub fn limited_region_area(fingers: &[LimitedFinger], tol: &Tolerance) -> f64 {
    limited_region(fingers, tol).1.area
}

/// The area alone of the workspace of `hand` (with or without limits) at `phi` (radians): what
/// [`constant_orientation`](crate::constant_orientation) measures, without its witness (for
/// sweeps over designs), by the area kernel ([`limited_area`](crate::kernel::limited_area))
/// for a hand with limits.
pub fn area_at(hand: &PlanarHand, phi: f64) -> Result<f64, HandError> {
    hand.validate()?;
    let frame = HandFrame::of(hand);
    let own = frame.own(hand);
    let tol = own.tolerance();
    if has_limits(&own)? {
        let area = crate::kernel::limited_area(&limited_fingers(&own, phi)?, &tol);
        Ok(frame.area(area))
    } else {
        Ok(crate::constant_orientation(hand, phi)?.region.area)
    }
}

/// The outcome alone of the workspace of `hand` (with or without limits) at `phi` (radians):
/// what [`constant_orientation`](crate::constant_orientation) decides, without its witness.
pub fn outcome_at(hand: &PlanarHand, phi: f64) -> Result<Outcome, HandError> {
    hand.validate()?;
    let own = HandFrame::of(hand).own(hand);
    let tol = own.tolerance();
    if has_limits(&own)? {
        limited_outcome(&own, phi, &tol)
    } else {
        Ok(crate::constant_orientation(hand, phi)?.outcome)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A random limit, or none a quarter of the time.
    fn random_range(rng: &mut ChaCha8Rng) -> Option<AngleRange> {
        let lo = rng.random_range(-360.0..360.0);
        rng.random_bool(0.75)
            .then(|| AngleRange::from_degrees([lo, lo + rng.random_range(0.0..359.0)]))
            .flatten()
    }

    /// A random finger with random limits.
    fn random_finger(rng: &mut ChaCha8Rng) -> LimitedFinger {
        let mut point = || Point::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        let (base, offset) = (point(), point());
        let limits = FingerLimits {
            theta1: random_range(rng),
            theta2: random_range(rng),
            psi: random_range(rng),
        };
        let links = [rng.random_range(0.1..1.0), rng.random_range(0.1..1.0)];
        LimitedFinger::of(base, links, offset, rng.random_range(-PI..PI), limits)
    }

    /// Whether `theta` lies within `by` of an end of `range`.
    fn near_end(range: &Option<AngleRange>, theta: f64, by: f64) -> bool {
        range.is_some_and(|r| {
            r.ends().iter().any(|&end| {
                let d = normalize_angle(theta - end);
                d.min(TAU - d) < by
            })
        })
    }

    /// Directions against angles: the same verdict, wherever the angle is not within
    /// rounding of an end.
    #[test]
    fn sectors_hold_the_directions_of_the_angles_their_ranges_contain() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        for _ in 0..20_000 {
            let Some(range) = random_range(&mut rng) else {
                continue;
            };
            let theta = rng.random_range(-10.0..10.0);
            if near_end(&Some(range), theta, 1e-9) {
                continue;
            }
            let v = Point::unit(theta) * rng.random_range(1e-3..1e3);
            assert_eq!(
                Sector::of(&range).holds(v),
                range.contains(theta, 0.0),
                "{range:?} at {theta}"
            );
        }
        // The axes, read off the ends' coordinates, as `holds` decides them: random ranges
        // and ranges with an end on an axis (a zero coordinate, of either sign).
        let axes =
            [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)].map(|(x, y)| Point::new(x, y));
        for case in 0..20_000 {
            let range = if case % 2 == 0 {
                random_range(&mut rng)
            } else {
                let end = |rng: &mut ChaCha8Rng| f64::from(rng.random_range(-8..=8)) * 45.0;
                let lo = end(&mut rng);
                AngleRange::from_degrees([lo, lo + end(&mut rng).abs()])
            };
            let Some(range) = range else {
                continue;
            };
            let sector = Sector::of(&range);
            assert_eq!(
                sector.holds_axes(),
                axes.map(|d| sector.holds(d)),
                "{range:?}"
            );
        }
        // A range of no width holds its own direction, and not the opposite one.
        let point = AngleRange::from_degrees([30.0, 30.0]).expect("a limit");
        let sector = Sector::of(&point);
        assert!(sector.holds(sector.from));
        assert!(!sector.holds(-sector.from));
    }

    /// Every point a finger reaches lies in its reach's box, and every point of a bounding
    /// arc in that arc's box: random fingers, limits and points (the boxes decide "certainly
    /// out of reach" in the kernel).
    #[test]
    fn the_boxes_hold_the_reach_and_the_arcs() {
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let (mut reached, mut on_arcs) = (0, 0);
        for _ in 0..400 {
            let f = random_finger(&mut rng);
            for _ in 0..200 {
                let p = f.reach_centre()
                    + Point::unit(rng.random_range(-PI..PI))
                        * ((f.l1 + f.l2) * rng.random_range(0.0f64..1.0).sqrt());
                if f.reaches(p, None) {
                    reached += 1;
                    assert!(
                        !f.reach_box.apart(&Bbox { lo: p, hi: p }, 1e-12),
                        "{f:?} at {p:?}"
                    );
                }
            }
            for (b, arc) in f.bounding.iter().zip(&f.arc_boxes) {
                if b.radius == 0.0 || *arc == Bbox::EMPTY {
                    continue;
                }
                for _ in 0..50 {
                    let p = b.centre + Point::unit(rng.random_range(-PI..PI)) * b.radius;
                    if b.holds(p, Sector::holds) {
                        on_arcs += 1;
                        assert!(!arc.apart(&Bbox { lo: p, hi: p }, 1e-12), "{b:?} at {p:?}");
                    }
                }
            }
        }
        assert!(
            reached > 5_000 && on_arcs > 5_000,
            "{reached} reached, {on_arcs} on arcs"
        );
    }

    /// A sector's keys hold the keys of the directions it holds (exact: away from its ends by
    /// a rounding), widened they hold every direction within the slack of it, and nothing
    /// farther than twice the slack.
    #[test]
    fn sector_keys_hold_the_directions_of_the_range_and_near_it() {
        let mut rng = ChaCha8Rng::seed_from_u64(15);
        let mut near = 0;
        for case in 0..40_000 {
            // A random range; or one of nearly no width, or of nearly a turn, with its ends
            // near angle 0 or π (where the first keys turned slowest: a review's case).
            let range = if case % 2 == 0 {
                random_range(&mut rng)
            } else {
                let end = [0.0, 180.0][rng.random_range(0..2)] + rng.random_range(-1e-6..1e-6);
                let width = if rng.random_bool(0.5) {
                    rng.random_range(0.0..1e-6)
                } else {
                    360.0 - rng.random_range(1e-7..1e-2)
                };
                AngleRange::from_degrees([end, end + width])
            };
            let Some(range) = range else {
                continue;
            };
            let slack: f64 = [1e-12, 1e-6, 1e-3, 2e-2][rng.random_range(0..4)];
            let theta = if rng.random_bool(0.5) {
                // Close to an end, inside or outside.
                range.ends()[rng.random_range(0..2)] + rng.random_range(-3.0..3.0) * slack
            } else {
                rng.random_range(-10.0..10.0)
            };
            let key = key_of(Point::unit(theta));
            let sector = Sector::of(&range);
            let (exact, widened) = (sector.keys(0.0), sector.keys(slack));
            // How far outside the range, radians (0 inside).
            let t = normalize_angle(theta - range.start);
            let off = if t <= range.width {
                0.0
            } else {
                (t - range.width).min(TAU - t)
            };
            if !near_end(&Some(range), theta, 1e-9) {
                assert_eq!(exact.holds(key), off == 0.0, "{range:?} at {theta}");
            }
            if off <= slack {
                assert!(widened.holds(key), "{range:?} at {theta}, slack {slack}");
            }
            if off > 2.0 * slack + 1e-9 {
                assert!(
                    !widened.holds(key),
                    "{range:?} at {theta}, {off} off, slack {slack}"
                );
            }
            near += usize::from(widened.holds(key) && off > 0.0);
        }
        assert!(
            near > 1_000,
            "only {near} directions just outside a range were held"
        );
        // A range a few units in the last place wide, whose ends' keys may come out in either
        // order (a review counted 188 in 220,000 such steps), holds its ends' keys and not
        // the opposite direction's (an inverted range would hold nearly every key).
        let mut inverted = 0;
        for _ in 0..100_000 {
            let start: f64 = rng.random_range(0.0..TAU);
            let ulps = rng.random_range(1..4);
            let range = AngleRange {
                start,
                width: f64::from_bits(start.to_bits() + ulps) - start,
            };
            let sector = Sector::of(&range);
            let (a, b) = (key_of(sector.from), key_of(sector.to));
            inverted += usize::from(a > b && a - b < 1.0);
            for slack in [0.0, 1e-12] {
                let keys = sector.keys(slack);
                assert!(keys.holds(a) && keys.holds(b), "{range:?}");
                assert!(
                    !keys.holds(key_of(-sector.from)),
                    "{range:?}, slack {slack}"
                );
            }
        }
        assert!(inverted > 0, "no range's ends came out of order");
        // A range of no width holds its own direction's key, and not the opposite one's.
        let point = Sector::of(&AngleRange::from_degrees([30.0, 30.0]).expect("a limit"));
        assert!(point.keys(0.0).holds(key_of(point.from)));
        assert!(!point.keys(0.0).holds(key_of(-point.from)));
    }

    /// `reaches` without a tolerance (directions) against the angles of `solutions` and
    /// `allows`, on random fingers and points, away from the limits and the reach's bounds.
    #[test]
    fn reaching_by_directions_is_reaching_by_angles() {
        let mut rng = ChaCha8Rng::seed_from_u64(14);
        let (mut reached, mut checked) = (0, 0);
        while checked < 20_000 {
            let f = random_finger(&mut rng);
            let p = Point::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
            let d = (p + f.offset - f.base).norm();
            let (outer, inner) = f.reach();
            if (d - outer).abs() < 1e-9 || (d - inner).abs() < 1e-9 {
                continue;
            }
            let by_angles = f.solutions(p, 0.0).map(|poses| {
                let borderline = poses.iter().any(|&(t1, t2)| {
                    let l = &f.limits;
                    near_end(&l.theta1, t1, 1e-9)
                        || near_end(&l.theta2, t2, 1e-9)
                        || near_end(&l.psi, t1 + t2 + PI - f.phi, 1e-9)
                });
                (borderline, poses.iter().any(|&q| f.allows(q, 0.0)))
            });
            let want = match by_angles {
                Some((true, _)) => continue,
                Some((false, allowed)) => allowed,
                None => false,
            };
            assert_eq!(f.reaches(p, None), want, "{f:?} at {p:?}");
            // And each working mode alone: elbow b (`θ2 ≥ 0`) first in `solutions`.
            let poses = f.solutions(p, 0.0);
            for (k, sign) in [1i8, -1].into_iter().enumerate() {
                let in_mode = poses.is_some_and(|q| f.allows(q[k], 0.0));
                assert_eq!(
                    f.reaches_in_mode(p, sign),
                    in_mode,
                    "{f:?} at {p:?}, mode {sign}"
                );
            }
            checked += 1;
            reached += usize::from(want);
        }
        // Both answers were tried, many times.
        assert!(reached > 1_000 && reached < 19_000, "{reached} reached");
    }

    /// `bounds_along` against the joints' angles: a point of a candidate circle, put there by
    /// the angles of its edge (one joint at its limit, or the elbow at 0 or π), lies on the
    /// bounding arc exactly when the other joints' angles keep within their limits.
    #[test]
    fn the_bounding_arcs_are_the_edges_of_the_joints_domain() {
        let mut rng = ChaCha8Rng::seed_from_u64(15);
        let mut seen = [[0usize; 2]; CIRCLES];
        for _ in 0..4_000 {
            let f = random_finger(&mut rng);
            let l = f.limits;
            for (k, kind) in LimitCircle::ALL.into_iter().enumerate() {
                assert_eq!(f.has_circle(kind), f.circles()[k].radius > 0.0, "{kind:?}");
                if f.circles()[k].radius == 0.0 {
                    continue;
                }
                let t = rng.random_range(-PI..PI);
                let end = |r: Option<AngleRange>, start: bool| {
                    r.map(|r| r.ends()[usize::from(!start)]).expect("a limit")
                };
                // Its angles (θ1, θ2), and which joint the edge fixes.
                let start = k % 2 == 0;
                let ((t1, t2), fixed) = match kind {
                    LimitCircle::Stretched => ((t, 0.0), 1),
                    LimitCircle::Folded => ((t, PI), 1),
                    LimitCircle::ElbowAtStart | LimitCircle::ElbowAtEnd => {
                        ((t, end(l.theta2, start)), 1)
                    }
                    LimitCircle::ProximalAtStart | LimitCircle::ProximalAtEnd => {
                        ((end(l.theta1, start), t), 0)
                    }
                    LimitCircle::ContactAtStart | LimitCircle::ContactAtEnd => {
                        ((t, end(l.psi, start) + f.phi - PI - t), 2)
                    }
                };
                let angles = [t1, t2, t1 + t2 + PI - f.phi];
                let ranges = [l.theta1, l.theta2, l.psi];
                if (0..3).any(|j| j != fixed && near_end(&ranges[j], angles[j], 1e-9)) {
                    continue;
                }
                let want = (0..3)
                    .all(|j| j == fixed || ranges[j].is_none_or(|r| r.contains(angles[j], 0.0)));
                let tip = f.base + Point::unit(t1) * f.l1 + Point::unit(t1 + t2) * f.l2;
                let p = tip - f.offset;
                assert!(
                    (p.distance(f.circles()[k].center) - f.circles()[k].radius).abs() < 1e-12,
                    "the point lies on its circle"
                );
                assert_eq!(f.bounds_along(kind, p), want, "{kind:?} of {f:?} at {t}");
                seen[k][usize::from(want)] += 1;
            }
        }
        // Every kind of circle was tried on and off its arc.
        for (k, [off, on]) in seen.iter().enumerate() {
            assert!(
                *off > 100 && *on > 100,
                "{:?}: {off} off, {on} on",
                LimitCircle::ALL[k]
            );
        }
    }

    fn deg(lo: f64, hi: f64) -> AngleRange {
        AngleRange::from_degrees([lo, hi]).expect("narrower than a turn")
    }

    /// Against membership of every whole degree.
    #[test]
    fn intersections_of_angle_ranges_are_what_both_hold() {
        let cases = [
            ((0.0, 90.0), (45.0, 180.0), Ok((45.0, 90.0))),
            ((0.0, 90.0), (100.0, 180.0), Err(0)),
            ((-30.0, 30.0), (300.0, 350.0), Ok((330.0, 350.0))),
            ((0.0, 300.0), (280.0, 380.0), Err(2)),
            ((10.0, 20.0), (0.0, 350.0), Ok((10.0, 20.0))),
            ((340.0, 350.0), (300.0, 650.0), Ok((340.0, 350.0))),
            ((0.0, 270.0), (260.0, 365.0), Err(2)),
            ((90.0, 180.0), (170.0, 460.0), Err(2)),
            ((90.0, 180.0), (60.0, 400.0), Ok((90.0, 180.0))),
            ((90.0, 180.0), (150.0, 440.0), Ok((150.0, 180.0))),
        ];
        for (a, b, want) in cases {
            let got = deg(a.0, a.1).intersect(&deg(b.0, b.1));
            let got = got.map(|r| {
                let [s, e] = r.ends().map(f64::to_degrees);
                ((s * 1e9).round() / 1e9, (e * 1e9).round() / 1e9)
            });
            assert_eq!(got, want, "{a:?} ∩ {b:?}");
        }
        // Every one-piece answer holds a whole degree exactly when both do.
        for (a, b, _) in cases {
            let (ra, rb) = (deg(a.0, a.1), deg(b.0, b.1));
            if let Ok(r) = ra.intersect(&rb) {
                for d in 0..360 {
                    let t = (d as f64 + 0.5).to_radians();
                    assert_eq!(
                        r.contains(t, 0.0),
                        ra.contains(t, 0.0) && rb.contains(t, 0.0),
                        "{a:?} ∩ {b:?} at {d}.5°"
                    );
                }
            }
        }
    }
}
