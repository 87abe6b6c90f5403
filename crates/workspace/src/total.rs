//! The total-orientation workspace: the positions of `P` from which the object can turn through
//! *every* orientation of a range `[A, B]` — exact, as arcs, through the same engine.
//!
//! # The geometry
//!
//! As φ runs over `[A, B]` the centre `C_i(φ) = E_i − R(φ)p_i` of finger `i`'s annulus runs over
//! an arc `Γ_i` of the circle of radius `ρ_i = |p_i|` about the base `E_i`, from angle
//! `θ_A = arg(−p_i) + A` to `θ_A + (B − A)`. `P` qualifies for finger `i` iff every point of
//! `Γ_i` is within the finger's outer radius `R_i` and no closer than its inner radius `r_i`:
//!
//! ```text
//!     max_{c∈Γ} |P − c| ≤ R_i   and   min_{c∈Γ} |P − c| ≥ r_i.
//! ```
//!
//! With `P − E = d·u(β)`, `|P − c(θ)|² = d² + ρ² − 2dρ cos(θ − β)`: along the arc the distance
//! is largest at the point opposite `P` (θ = β + π, distance `d + ρ`) if that point is on the
//! arc, and otherwise at one of the arc's ends; it is smallest at the point towards `P`
//! (θ = β, distance `|d − ρ|`) if that is on the arc, and otherwise at an end. So
//!
//! ```text
//!     max ≤ R  ⇔  |P − c_A| ≤ R,  |P − c_B| ≤ R,  and  d ≤ R − ρ  where β + π ∈ Γ's angles,
//!     min ≥ r  ⇔  |P − c_A| ≥ r,  |P − c_B| ≥ r,  and  d ≥ ρ + r or d ≤ ρ − r  where β ∈ them,
//! ```
//!
//! and the boundary lies on seven circles a finger ([`SweptCircle`]): radius `R` and `r` about
//! the end-orientation centres `c_A`, `c_B`, and radii `R − ρ`, `ρ + r`, `ρ − r` about the base.
//! Both sides of each condition agree on the rays that bound the wedges (there the opposite or
//! nearest point *is* an end), so the distance functions are continuous and those rays bound
//! nothing; but a base circle stops being boundary exactly where it touches an end circle on
//! such a ray — the two are internally tangent there by construction, so those tangency points
//! are given to the engine ([`trace_with`]) rather than left to rounding.
//!
//! A range of 360° or more is a full turn: `Γ` is the whole circle, the end circles drop out,
//! and each finger leaves the annulus `ρ + r ≤ d ≤ R − ρ` (and the disk `d ≤ ρ − r`).

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::frame::HandFrame;
use crate::geometry::{Circle, Point, normalize_angle};
use crate::hand::{HandError, PlanarHand};
use crate::limits::has_limits;
use crate::region::{ArcRegion, Membership, Side, Tangency, trace_with};
use crate::tolerance::Tolerance;
use crate::workspace::{
    CircleKind, CircleRef, Outcome, RuledOut, Witness, classify_traced, held_over, witness_at,
};

/// One of the seven candidate circles of a finger's swept constraints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum SweptCircle {
    /// Radius `R` about `c_A`, the annulus centre at the range's start.
    OuterAtStart,
    /// Radius `R` about `c_B`, the annulus centre at the range's end.
    OuterAtEnd,
    /// Radius `R − ρ` about the base: the point of the arc opposite `P` is the farthest.
    OuterAboutBase,
    /// Radius `r` about `c_A`.
    InnerAtStart,
    /// Radius `r` about `c_B`.
    InnerAtEnd,
    /// Radius `ρ + r` about the base: the point of the arc towards `P` is the nearest.
    InnerAboutBaseFar,
    /// Radius `ρ − r` about the base (when `ρ > r`): `P` inside the arc's circle.
    InnerAboutBaseNear,
}

impl SweptCircle {
    /// All seven, in candidate order.
    pub const ALL: [SweptCircle; 7] = [
        SweptCircle::OuterAtStart,
        SweptCircle::OuterAtEnd,
        SweptCircle::OuterAboutBase,
        SweptCircle::InnerAtStart,
        SweptCircle::InnerAtEnd,
        SweptCircle::InnerAboutBaseFar,
        SweptCircle::InnerAboutBaseNear,
    ];

    /// Whether the circle bounds the finger's outer (reach) constraint.
    pub fn is_outer(self) -> bool {
        matches!(
            self,
            SweptCircle::OuterAtStart | SweptCircle::OuterAtEnd | SweptCircle::OuterAboutBase
        )
    }

    /// Short, for tables: its radius and centre (`c_A`, `c_B` the annulus centres at the
    /// range's start and end, `E` the base).
    pub fn describe(self) -> &'static str {
        match self {
            SweptCircle::OuterAtStart => "R about c_A",
            SweptCircle::OuterAtEnd => "R about c_B",
            SweptCircle::OuterAboutBase => "R − ρ about E",
            SweptCircle::InnerAtStart => "r about c_A",
            SweptCircle::InnerAtEnd => "r about c_B",
            SweptCircle::InnerAboutBaseFar => "ρ + r about E",
            SweptCircle::InnerAboutBaseNear => "ρ − r about E",
        }
    }
}

/// Candidate circle `index` of a total-orientation problem: finger (1-based) and which circle.
pub fn swept_circle_ref(index: usize) -> (usize, SweptCircle) {
    (index / 7 + 1, SweptCircle::ALL[index % 7])
}

/// A finger's annulus swept over the orientation range: the arc of centres and the radii.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweptAnnulus {
    /// The base `E_i`, centre of the arc of annulus centres.
    pub base: Point,
    /// `ρ = |p_i|`, the radius of that arc.
    pub rho: f64,
    /// Angle of `c_A − E` (the centre at the range's start), radians.
    pub start: f64,
    /// Angular length of the arc, radians, in `[0, 2π]`; `2π` is a full turn.
    pub sweep: f64,
    /// Outer radius `R`.
    pub outer: f64,
    /// Inner radius `r`.
    pub inner: f64,
}

impl SweptAnnulus {
    fn full(&self) -> bool {
        self.sweep >= TAU
    }

    /// The annulus centre at the start of the range.
    pub fn start_center(&self) -> Point {
        self.base + Point::unit(self.start) * self.rho
    }

    /// The annulus centre at the end of the range.
    pub fn end_center(&self) -> Point {
        self.base + Point::unit(self.start + self.sweep) * self.rho
    }

    /// Whether direction `theta` (radians) from the base lies on the arc's span of angles.
    fn spans(&self, theta: f64) -> bool {
        self.full() || normalize_angle(theta - self.start) <= self.sweep
    }

    /// The farthest and nearest distances from `p` to the arc of centres.
    pub fn distance_range(&self, p: Point) -> (f64, f64) {
        let w = p - self.base;
        let (d, beta) = (w.norm(), w.angle());
        let ends = [
            p.distance(self.start_center()),
            p.distance(self.end_center()),
        ];
        let far = if self.spans(beta + PI) {
            d + self.rho
        } else {
            ends[0].max(ends[1])
        };
        let near = if self.spans(beta) {
            (d - self.rho).abs()
        } else {
            ends[0].min(ends[1])
        };
        (far, near)
    }

    /// The seven candidate circles, in [`SweptCircle::ALL`] order; a circle that does not
    /// apply (an end circle of a full turn, a negative radius, every inner circle of a finger
    /// with no inner radius, which [`SweptMembership`] then ignores, a base circle of a range
    /// so short that the end circles suffice) has radius 0, which the engine skips.
    fn circles(&self, tol: &Tolerance) -> [Circle; 7] {
        let (a, b) = (self.start_center(), self.end_center());
        let on = |keep: bool| if keep { 1.0 } else { 0.0 };
        let ends = on(!self.full());
        let hole = on(self.inner > tol.length);
        let outer_base = on(!self.outer_by_ends(tol));
        let inner_base = hole * on(!self.inner_by_ends(tol));
        let at = |c: Point, r: f64| Circle::new(c, r.max(0.0));
        [
            at(a, ends * self.outer),
            at(b, ends * self.outer),
            at(self.base, outer_base * (self.outer - self.rho)),
            at(a, hole * ends * self.inner),
            at(b, hole * ends * self.inner),
            at(self.base, inner_base * (self.rho + self.inner)),
            at(self.base, inner_base * (self.rho - self.inner)),
        ]
    }

    /// Where each base circle stops being boundary: its tangency with an end circle on a ray
    /// that bounds a wedge. `offset` is the finger's first candidate index.
    fn tangencies(&self, offset: usize, tol: &Tolerance, out: &mut Vec<Tangency>) {
        if self.full() {
            return;
        }
        let end_angle = self.start + self.sweep;
        let mut add = |base_circle: usize, end_circle: usize, radius: f64, angle: f64| {
            if radius > tol.length {
                out.push(Tangency {
                    first: offset + base_circle,
                    second: offset + end_circle,
                    point: self.base + Point::unit(angle) * radius,
                });
            }
        };
        if !self.outer_by_ends(tol) {
            // Outer: the base circle R − ρ meets the end circles opposite the ends.
            add(2, 0, self.outer - self.rho, self.start + PI);
            add(2, 1, self.outer - self.rho, end_angle + PI);
        }
        if self.inner > tol.length && !self.inner_by_ends(tol) {
            // Inner: the base circles ρ ± r meet the end circles on the rays through the ends.
            add(5, 3, self.rho + self.inner, self.start);
            add(5, 4, self.rho + self.inner, end_angle);
            add(6, 3, self.rho - self.inner, self.start);
            add(6, 4, self.rho - self.inner, end_angle);
        }
    }
}

impl SweptAnnulus {
    /// Whether the outer circles at the range's two ends alone give the reach constraint to
    /// within the tolerance's length: the arc of centres bulges from its chord by its
    /// sagitta, `ρ(1 − cos(w/2)) ≤ ρw²/8`. Then the base circle `R − ρ` is left out: its piece
    /// would be shorter than its rounding. (Issue 12: over a range of 1e-6° the base circles'
    /// pieces were 1e-8 long, their ends failed to close, and the area came out above the
    /// constant-orientation one at the range's start.)
    fn outer_by_ends(&self, tol: &Tolerance) -> bool {
        let w = self.sweep;
        !self.full() && self.rho * w * w / 8.0 <= tol.length
    }

    /// Whether the inner circles at the range's two ends alone give the hole constraint to
    /// within the tolerance's length: the union of the inner disks along the arc of centres
    /// dips between the two end disks by at most `c²/(8r)` for a chord `c ≤ ρw`, and by at
    /// most the sagitta where the hole is larger than the chord. Decided apart from the reach
    /// constraint (fuzzing's F3: a hole of 6.6 tolerances kept both on the seven-circle path,
    /// whose base circles were then 30 tolerances from the end circles).
    fn inner_by_ends(&self, tol: &Tolerance) -> bool {
        let w = self.sweep;
        let chord = self.rho * w;
        !self.full()
            && self.rho * w * w / 8.0 <= tol.length
            && (self.inner <= tol.length || chord * chord / (8.0 * self.inner) <= tol.length)
    }
}

/// Whether the points beside `point` are on side `want` of `circle`, candidate `index`:
/// decided by `side` for the circles `point` lies on (`on`), exactly for the others.
fn beside(
    point: Point,
    on: &[usize],
    side: Side,
    circle: &Circle,
    index: usize,
    want: Side,
) -> bool {
    if on.contains(&index) {
        side == want
    } else {
        let d = point.distance(circle.center);
        match want {
            Side::Inside => d <= circle.radius,
            Side::Outside => d >= circle.radius,
        }
    }
}

/// Membership in the total-orientation workspace, for the engine.
pub struct SweptMembership<'a> {
    /// The fingers' swept annuli.
    pub swept: &'a [SweptAnnulus],
    /// The tolerance.
    pub tol: Tolerance,
}

impl Membership for SweptMembership<'_> {
    fn contains_beside(&self, point: Point, on: &[usize], side: Side, circles: &[Circle]) -> bool {
        self.swept.iter().enumerate().all(|(k, s)| {
            let beside = |index: usize, want: Side| {
                beside(
                    point,
                    on,
                    side,
                    &circles[7 * k + index],
                    7 * k + index,
                    want,
                )
            };
            let beta = (point - s.base).angle();
            let ends_apply = !s.full();
            let outer_ok = (!ends_apply || (beside(0, Side::Inside) && beside(1, Side::Inside)))
                && (s.outer_by_ends(&self.tol)
                    || !s.spans(beta + PI)
                    || (s.outer > s.rho && beside(2, Side::Inside)));
            let inner_ok = s.inner <= self.tol.length
                || ((!ends_apply || (beside(3, Side::Outside) && beside(4, Side::Outside)))
                    && (s.inner_by_ends(&self.tol)
                        || !s.spans(beta)
                        || beside(5, Side::Outside)
                        || (s.rho > s.inner && beside(6, Side::Inside))));
            outer_ok && inner_ok
        })
    }

    fn contains(&self, point: Point) -> bool {
        self.swept.iter().all(|s| {
            let (far, near) = s.distance_range(point);
            let ends = [s.start_center(), s.end_center()].map(|c| point.distance(c));
            let far = if s.outer_by_ends(&self.tol) {
                ends[0].max(ends[1])
            } else {
                far
            };
            let near = if s.inner_by_ends(&self.tol) {
                ends[0].min(ends[1])
            } else {
                near
            };
            far <= s.outer + self.tol.length && near >= s.inner - self.tol.length
        })
    }
}

/// The workspace over a range of orientations.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TotalWorkspace {
    /// The range `[A, B]`, radians, as given.
    pub phi_range: (f64, f64),
    /// Whether the range is a full turn (`B − A ≥ 2π`).
    pub full_turn: bool,
    /// Empty, point or region.
    pub outcome: Outcome,
    /// The region's boundary and measures; arc indices name [`swept_circle_ref`] candidates.
    pub region: ArcRegion,
    /// A position of `P`, with the finger poses at the range's start and end, unless empty.
    pub witness: Option<[Witness; 2]>,
    /// Why it is empty, if it is: the fewest fingers that already cannot stay together.
    pub ruled_out_by: Option<RuledOut>,
    /// Per finger, its annulus swept over the range.
    pub swept: Vec<SweptAnnulus>,
    /// The tolerance used.
    pub tolerance: Tolerance,
}

/// The fingers' annuli swept over `[a, b]` (radians, `a ≤ b`).
pub fn swept_annuli(hand: &PlanarHand, a: f64, b: f64) -> Vec<SweptAnnulus> {
    let sweep = (b - a).min(TAU);
    hand.fingers
        .iter()
        .map(|f| {
            let p = f.contact_vector();
            SweptAnnulus {
                base: f.base_point(),
                rho: p.norm(),
                start: normalize_angle((-p).angle() + a),
                sweep,
                outer: f.outer_radius(),
                inner: f.inner_radius(),
            }
        })
        .collect()
}

/// The candidate circles of a total-orientation problem, seven a finger (see
/// [`swept_circle_ref`]), and the tangencies the engine must split at.
pub fn swept_circles(swept: &[SweptAnnulus], tol: &Tolerance) -> (Vec<Circle>, Vec<Tangency>) {
    let mut circles = Vec::with_capacity(7 * swept.len());
    let mut tangencies = Vec::new();
    for (k, s) in swept.iter().enumerate() {
        circles.extend(s.circles(tol));
        s.tangencies(7 * k, tol, &mut tangencies);
    }
    (circles, tangencies)
}

/// The total-orientation workspace of `hand` over `[a, b]` (radians, `a ≤ b`): the positions of
/// `P` that stay in every finger's annulus for every orientation of the range.
///
/// A range of zero length is the constant-orientation workspace at `a` (with the same
/// candidate numbering as every other range); one of `2π` or more is a full turn.
pub fn total_orientation(hand: &PlanarHand, a: f64, b: f64) -> Result<TotalWorkspace, HandError> {
    hand.validate()?;
    for (field, value) in [("phi_range start", a), ("phi_range end", b)] {
        if !value.is_finite() {
            return Err(HandError::BadAngle {
                field: field.to_owned(),
                value,
            });
        }
    }
    if a > b {
        return Err(HandError::BadRange { start: a, end: b });
    }
    if has_limits(hand)? {
        return Err(HandError::Unsupported {
            what: "a range of orientations for a hand with joint or contact limits".to_owned(),
            why: "the total-orientation workspace does not take limits yet: ask for one orientation (--phi), or for the orientations the object can be held at (`orientation`), which do",
        });
    }
    // In the hand's own frame (see `frame`), then back.
    let frame = HandFrame::of(hand);
    let own = frame.own(hand);
    let tol = own.tolerance();
    let swept = swept_annuli(&own, a, b);
    let (circles, tangencies) = swept_circles(&swept, &tol);
    let membership = SweptMembership { swept: &swept, tol };
    let region = traced(&circles, &tangencies, &membership, &tol);
    let (mut outcome, mut region, mut point) = classify_traced(region, &circles, &membership, &tol);
    let mut ruled_out_by = None;
    if outcome == Outcome::Point && !held_over(&own, a, b)? {
        // The tolerance found a touching point where the orientation intervals, whose ends are
        // exact, say some orientation of the range cannot be held: one answer for both, as the
        // constant-orientation workspace gives (fuzzing's F10).
        outcome = Outcome::Empty;
        point = None;
        region.bbox = None;
        let all: Vec<usize> = (1..=swept.len()).collect();
        ruled_out_by = Some(RuledOut {
            circles: ruled_out_circles(&swept, &all, &tol),
            reason: "the swept annuli come within the tolerance of touching here, but the \
                     object cannot be held at every orientation of the range: the orientation \
                     intervals `orientation` gives do not cover it"
                .to_owned(),
            fingers: all,
        });
    }
    let witness =
        point.and_then(|p| Some([witness_at(&own, p, a, &tol)?, witness_at(&own, p, b, &tol)?]));
    if outcome == Outcome::Empty && ruled_out_by.is_none() {
        ruled_out_by = Some(ruled_out(&swept, &tol));
    }
    let tolerance = frame.tolerance(tol);
    let swept = swept_annuli(hand, a, b);
    let circles = swept_circles(&swept, &tolerance).0;
    Ok(TotalWorkspace {
        phi_range: (a, b),
        full_turn: b - a >= TAU,
        outcome,
        region: frame.region(region, &circles),
        witness: witness.map(|w| w.map(|w| frame.witness(w))),
        ruled_out_by,
        swept,
        tolerance,
    })
}

/// The traced region of the swept candidate circles, without the spurs that circles running
/// together can leave ([`ArcRegion::without_spurs`]).
fn traced(
    circles: &[Circle],
    tangencies: &[Tangency],
    membership: &SweptMembership,
    tol: &Tolerance,
) -> ArcRegion {
    let origin = circles.first().map_or(Point::default(), |c| c.center);
    trace_with(circles, tangencies, membership, tol).without_spurs(origin, tol)
}

/// The outcome for the fingers `subset` (0-based) alone.
fn outcome_of(swept: &[SweptAnnulus], subset: &[usize], tol: &Tolerance) -> Outcome {
    let some: Vec<SweptAnnulus> = subset.iter().map(|&k| swept[k]).collect();
    let (circles, tangencies) = swept_circles(&some, tol);
    let membership = SweptMembership {
        swept: &some,
        tol: *tol,
    };
    let region = traced(&circles, &tangencies, &membership, tol);
    classify_traced(region, &circles, &membership, tol).0
}

/// The outer and (where there is a hole) inner circles of `fingers` (1-based).
fn ruled_out_circles(swept: &[SweptAnnulus], fingers: &[usize], tol: &Tolerance) -> Vec<CircleRef> {
    fingers
        .iter()
        .flat_map(|&f| {
            [CircleKind::Outer, CircleKind::Inner].map(|kind| CircleRef { finger: f, kind })
        })
        .filter(|c| c.kind == CircleKind::Outer || swept[c.finger - 1].inner > tol.length)
        .collect()
}

/// The fewest fingers (one, then two) whose swept annuli have no common point, and why.
fn ruled_out(swept: &[SweptAnnulus], tol: &Tolerance) -> RuledOut {
    let refs = |fingers: &[usize]| ruled_out_circles(swept, fingers, tol);
    let n = swept.len();
    for i in 0..n {
        if outcome_of(swept, &[i], tol) == Outcome::Empty {
            let f = i + 1;
            return RuledOut {
                fingers: vec![f],
                circles: refs(&[f]),
                reason: format!(
                    "finger {f} alone cannot follow the object through the range: no point stays within its reach of every annulus centre the range gives it"
                ),
            };
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            if outcome_of(swept, &[i, j], tol) == Outcome::Empty {
                let (fi, fj) = (i + 1, j + 1);
                return RuledOut {
                    fingers: vec![fi, fj],
                    circles: refs(&[fi, fj]),
                    reason: format!(
                        "fingers {fi} and {fj} cannot both follow the object through the range"
                    ),
                };
            }
        }
    }
    let all: Vec<usize> = (1..=n).collect();
    RuledOut {
        circles: refs(&all),
        reason: format!(
            "every two fingers can follow the object through the range, but not all {n} together"
        ),
        fingers: all,
    }
}
