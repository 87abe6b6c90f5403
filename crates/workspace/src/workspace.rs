//! The constant-orientation workspace: where the object's reference point `P` can be while the
//! object keeps orientation φ — the intersection of the fingers' annuli.

use std::f64::consts::TAU;

use serde::Serialize;

use crate::frame::HandFrame;
use crate::geometry::{Circle, CircleIntersection, Point, intersect, normalize_angle};
use crate::hand::{Annulus, HandError, PlanarHand};
use crate::kinematics::{Configuration, inverse};
use crate::limits::{has_limits, limited_constant_orientation};
use crate::orientation::{EVENT_RESOLUTION, feasible_orientations, wrap};
use crate::region::{Arc, ArcRegion, Membership, arcs_bbox, interior_point, trace};
use crate::tolerance::Tolerance;

/// Whether the workspace is empty, a single point, or a region with area.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    /// No position of `P` works.
    Empty,
    /// Not empty, but of zero area and length: the annuli only touch, at a point.
    Point,
    /// Not empty, of zero area but positive length: the annuli meet along arcs of one circle
    /// (a one-link finger reaches only a circle; an outer circle can coincide with another
    /// finger's inner one). The region's arcs are the curve's pieces, its perimeter their
    /// length, its bounding box theirs.
    Curve,
    /// A region of positive area.
    Region,
}

/// One of a finger's two circles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "lowercase")]
pub enum CircleKind {
    /// The outer circle: the finger's full reach.
    Outer,
    /// The inner circle: the finger's least reach.
    Inner,
}

/// A circle of the problem, named by finger (1-based) and kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CircleRef {
    /// The finger, 1-based.
    pub finger: usize,
    /// Outer or inner.
    pub kind: CircleKind,
}

/// Candidate circle `index` of [`annuli_circles`]: finger `index / 2`, outer if even.
pub fn circle_ref(index: usize) -> CircleRef {
    CircleRef {
        finger: index / 2 + 1,
        kind: if index.is_multiple_of(2) {
            CircleKind::Outer
        } else {
            CircleKind::Inner
        },
    }
}

/// The candidate circles of an intersection of annuli: per finger, outer then inner.
pub fn annuli_circles(annuli: &[Annulus]) -> Vec<Circle> {
    annuli
        .iter()
        .flat_map(|a| [a.outer_circle(), a.inner_circle()])
        .collect()
}

/// Membership in the intersection of annuli, for the engine.
pub struct AnnuliMembership<'a> {
    /// The annuli.
    pub annuli: &'a [Annulus],
    /// The tolerance.
    pub tol: Tolerance,
}

/// A finger's reach of the witness: its contact point and both elbow modes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FingerPose {
    /// The finger, 1-based.
    pub finger: usize,
    /// The contact point `B_i` the tip must reach.
    pub tip: Point,
    /// The two inverse-kinematics solutions (elbow modes).
    pub configurations: [Configuration; 2],
    /// For a finger with limits: whether each solution keeps every angle (the joints' and
    /// the contact's) within its limit, to the tolerance. Absent without limits.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub within_limits: Option<[bool; 2]>,
}

/// A position of `P` in the workspace, with the finger configurations that hold it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Witness {
    /// The position of `P`.
    pub point: Point,
    /// Each finger's pose.
    pub fingers: Vec<FingerPose>,
    /// For a hand with limits or an object: which elbow modes the pose shown takes (0: elbow a,
    /// `θ2 ≤ 0`; 1: elbow b, `θ2 ≥ 0`), its collisions, and the search for a free pose if the
    /// deepest one collided (checked at this pose, not over the region).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interference: Option<crate::interference::Interference>,
}

/// Why a workspace is empty: the fewest fingers whose annuli already have no common point.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct RuledOut {
    /// The fingers, 1-based.
    pub fingers: Vec<usize>,
    /// The circles that do it.
    pub circles: Vec<CircleRef>,
    /// In words.
    pub reason: String,
}

/// The workspace at one orientation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Workspace {
    /// The orientation φ, radians.
    pub phi: f64,
    /// Empty, point or region.
    pub outcome: Outcome,
    /// The region's boundary and measures (no arcs unless `outcome` is `Region`).
    pub region: ArcRegion,
    /// A position of `P` with the finger poses, unless empty.
    pub witness: Option<Witness>,
    /// Why it is empty, if it is.
    pub ruled_out_by: Option<RuledOut>,
    /// The fingers' annuli of `P` at φ.
    pub annuli: Vec<Annulus>,
    /// The tolerance used.
    pub tolerance: Tolerance,
    /// Whether some finger has limits: then the region's arcs name
    /// [`limit_circle_ref`](crate::limits::limit_circle_ref) candidates, eight a finger,
    /// instead of [`circle_ref`]'s two.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub limited: bool,
}

impl Workspace {
    /// The working mode of the pose shown, `θ2`'s sign finger by finger (`1` positive): the
    /// interference check's modes with limits or an object, else every finger's first
    /// configuration (elbow a, `θ2 ≤ 0`), which is also the answer without a pose.
    pub fn shown_mode(&self) -> Vec<i8> {
        match self.witness.as_ref().and_then(|w| w.interference.as_ref()) {
            Some(i) => i
                .modes
                .iter()
                .map(|&m| if m == 0 { -1 } else { 1 })
                .collect(),
            None => vec![-1; self.annuli.len()],
        }
    }
}

/// The outcome and a point of the intersection of `annuli`, if not empty.
///
/// `Region` when a point of the region lies farther than the tolerance from every circle (so
/// the region has interior, however thin); otherwise `Point` when some point lies in every
/// annulus within the tolerance (the annuli touch at a point or along a circle); otherwise
/// `Empty`.
///
/// A `Point` that is in fact a curve of positive length (see [`Outcome::Curve`]) is `Curve`,
/// with the curve's arcs.
pub fn classify(annuli: &[Annulus], tol: &Tolerance) -> (Outcome, ArcRegion, Option<Point>) {
    let circles = annuli_circles(annuli);
    let membership = AnnuliMembership { annuli, tol: *tol };
    let region = trace(&circles, &membership, tol);
    let (outcome, region, point) = classify_traced(region, &circles, &membership, tol);
    if outcome != Outcome::Point {
        return (outcome, region, point);
    }
    match curve(&circles, &membership, tol) {
        Some(arcs) => {
            let longest = arcs.iter().max_by(|a, b| a.length().total_cmp(&b.length()));
            let middle = longest.map(|a| a.point_at(0.5));
            let bbox = arcs_bbox(&arcs);
            let curve = ArcRegion {
                perimeter: arcs.iter().map(Arc::length).sum(),
                arcs,
                area: 0.0,
                bbox,
                ..region
            };
            (Outcome::Curve, curve, middle)
        }
        None => (outcome, region, point),
    }
}

/// The arcs, longer than the tolerance, along which annuli of no common interior still meet:
/// pieces of an outer circle that another annulus's inner circle (its own, for a one-link
/// finger) coincides with, cut where the other circles cross it, kept where their middle lies
/// in every annulus. Each such circle is taken once; `None` if there are no such arcs.
fn curve(circles: &[Circle], membership: &AnnuliMembership, tol: &Tolerance) -> Option<Vec<Arc>> {
    // Coincident as `intersect` decides it.
    let same =
        |a: &Circle, b: &Circle| matches!(intersect(a, b, tol), CircleIntersection::Coincident);
    let mut arcs = Vec::new();
    for (k, carrier) in circles.iter().enumerate().step_by(2) {
        let bounded_outside = circles
            .iter()
            .skip(1)
            .step_by(2)
            .any(|inner| inner.radius > tol.length && same(carrier, inner));
        let seen = circles[..k].iter().step_by(2).any(|c| same(carrier, c));
        if !bounded_outside || seen {
            continue;
        }
        let mut cuts: Vec<f64> = Vec::new();
        for other in circles
            .iter()
            .filter(|c| c.radius > tol.length && !same(carrier, c))
        {
            let points = match intersect(carrier, other, tol) {
                CircleIntersection::TwoPoints(ps) => ps.to_vec(),
                CircleIntersection::Tangent { point, .. } => vec![point],
                _ => Vec::new(),
            };
            cuts.extend(
                points
                    .iter()
                    .map(|&p| normalize_angle((p - carrier.center).angle())),
            );
        }
        cuts.sort_by(f64::total_cmp);
        let pieces: Vec<(f64, f64)> = match cuts.as_slice() {
            [] => vec![(0.0, TAU)],
            _ => (0..cuts.len())
                .map(|i| {
                    let next = cuts.get(i + 1).copied().unwrap_or(cuts[0] + TAU);
                    (cuts[i], next - cuts[i])
                })
                .collect(),
        };
        for (start, sweep) in pieces {
            let arc = Arc {
                circle: *carrier,
                index: k,
                start,
                sweep,
            };
            if arc.length() > tol.length && membership.contains(arc.point_at(0.5)) {
                arcs.push(arc);
            }
        }
    }
    (!arcs.is_empty()).then_some(arcs)
}

/// [`classify`] for any region the engine has traced from `circles` and `membership`.
pub fn classify_traced(
    region: ArcRegion,
    circles: &[Circle],
    membership: &impl Membership,
    tol: &Tolerance,
) -> (Outcome, ArcRegion, Option<Point>) {
    if let Some((p, clearance)) = interior_point(&region, circles, membership, tol)
        && clearance > tol.length
    {
        return (Outcome::Region, region, Some(p));
    }
    let touching = region
        .vertices
        .iter()
        .chain(&region.samples)
        .copied()
        .find(|&p| membership.contains(p));
    let empty_region = ArcRegion {
        arcs: Vec::new(),
        area: 0.0,
        perimeter: 0.0,
        bbox: None,
        vertices: region.vertices,
        samples: region.samples,
    };
    match touching {
        Some(p) => (
            Outcome::Point,
            ArcRegion {
                bbox: Some([p.x, p.y, p.x, p.y]),
                ..empty_region
            },
            Some(p),
        ),
        None => (Outcome::Empty, empty_region, None),
    }
}

/// The constant-orientation workspace of `hand` at orientation `phi` (radians).
pub fn constant_orientation(hand: &PlanarHand, phi: f64) -> Result<Workspace, HandError> {
    hand.validate()?;
    if !phi.is_finite() {
        return Err(HandError::BadAngle {
            field: "phi".to_owned(),
            value: phi,
        });
    }
    if has_limits(hand)? {
        return limited_constant_orientation(hand, phi);
    }
    // In the hand's own frame (see `frame`), then back.
    let frame = HandFrame::of(hand);
    let own = frame.own(hand);
    let tol = own.tolerance();
    let annuli = own.annuli(phi);
    let (mut outcome, mut region, mut point) = classify(&annuli, &tol);
    let mut ruled_out_by = None;
    if outcome == Outcome::Point && !held_over(&own, phi, phi)? {
        // The tolerance found a touching point where the orientation intervals, whose ends are
        // exact, say the annuli do not meet: one answer for both (see `orientation`).
        outcome = Outcome::Empty;
        point = None;
        region = ArcRegion {
            bbox: None,
            ..region
        };
        let all: Vec<usize> = (1..=annuli.len()).collect();
        ruled_out_by = Some(RuledOut {
            circles: (0..2 * annuli.len())
                .filter(|&i| i % 2 == 0 || annuli[i / 2].inner > tol.length)
                .map(circle_ref)
                .collect(),
            reason: "the annuli come within the tolerance of touching here, but not at an \
                     orientation the object can be held at: the orientations near this one \
                     where they meet are the ends of the intervals `orientation` gives"
                .to_owned(),
            fingers: all,
        });
    }
    let witness = point.and_then(|p| witness_at(&own, p, phi, &tol));
    if outcome == Outcome::Empty && ruled_out_by.is_none() {
        ruled_out_by = Some(ruled_out(&annuli, &tol, frame.unit));
    }
    Ok(Workspace {
        phi,
        outcome,
        region: frame.region(region, &annuli_circles(&hand.annuli(phi))),
        witness: witness.map(|w| frame.witness(w)),
        ruled_out_by,
        annuli: hand.annuli(phi),
        tolerance: frame.tolerance(tol),
        limited: false,
    })
}

/// Whether every orientation of `[a, b]` (radians, `a ≤ b`) lies in the orientations
/// [`feasible_orientations`] gives for `hand` (an interval's end to [`EVENT_RESOLUTION`]): the
/// check a touching point found by the tolerance must pass to stand, so that the workspace and
/// the orientation intervals give one answer (ARCHITECTURE.md, "Tolerance").
pub(crate) fn held_over(hand: &PlanarHand, a: f64, b: f64) -> Result<bool, HandError> {
    let set = feasible_orientations(hand)?;
    let start = wrap(a);
    let end = start + (b - a).min(TAU);
    // The intervals over two turns, those that meet joined, so a range through ±π is one.
    let mut joined: Vec<[f64; 2]> = Vec::with_capacity(2 * set.intervals.len());
    for [lo, hi] in set
        .intervals
        .iter()
        .copied()
        .chain(set.intervals.iter().map(|&[lo, hi]| [lo + TAU, hi + TAU]))
    {
        match joined.last_mut() {
            Some(last) if lo <= last[1] + 2.0 * EVENT_RESOLUTION => last[1] = last[1].max(hi),
            _ => joined.push([lo, hi]),
        }
    }
    Ok(joined
        .iter()
        .any(|&[lo, hi]| lo - EVENT_RESOLUTION <= start && end <= hi + EVENT_RESOLUTION))
}

/// The finger poses that hold `P = p` at orientation `phi`, if every finger reaches.
pub(crate) fn witness_at(
    hand: &PlanarHand,
    p: Point,
    phi: f64,
    tol: &Tolerance,
) -> Option<Witness> {
    let fingers = hand
        .fingers
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let tip = f.tip_target(p, phi);
            inverse(f, tip, tol).map(|configurations| FingerPose {
                finger: i + 1,
                tip,
                configurations,
                within_limits: None,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    Some(Witness {
        point: p,
        fingers,
        interference: None,
    })
}

/// `value` to at most six decimals, trailing zeros dropped: `3`, `2.25`, `0.333333`.
fn short(value: f64) -> String {
    let s = format!("{value:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// The fewest fingers whose annuli have no common point, and why; the distances it quotes are
/// multiplied by `unit` (the annuli are in the hand's own frame).
fn ruled_out(annuli: &[Annulus], tol: &Tolerance, unit: f64) -> RuledOut {
    let n = annuli.len();
    let all_circles = |fingers: &[usize]| {
        fingers
            .iter()
            .flat_map(|&f| {
                let mut v = vec![CircleRef {
                    finger: f,
                    kind: CircleKind::Outer,
                }];
                if annuli[f - 1].inner > tol.length {
                    v.push(CircleRef {
                        finger: f,
                        kind: CircleKind::Inner,
                    });
                }
                v
            })
            .collect::<Vec<_>>()
    };
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = (&annuli[i], &annuli[j]);
            let d = a.center.distance(b.center);
            let (fi, fj) = (i + 1, j + 1);
            let outer = |f| CircleRef {
                finger: f,
                kind: CircleKind::Outer,
            };
            let inner = |f| CircleRef {
                finger: f,
                kind: CircleKind::Inner,
            };
            if d > a.outer + b.outer + tol.length {
                return RuledOut {
                    fingers: vec![fi, fj],
                    circles: vec![outer(fi), outer(fj)],
                    reason: format!(
                        "the outer circles of fingers {fi} and {fj} are {} apart, more than the sum of their radii, {}",
                        short(d * unit),
                        short((a.outer + b.outer) * unit)
                    ),
                };
            }
            for (x, y, fx, fy) in [(a, b, fi, fj), (b, a, fj, fi)] {
                if d + y.outer < x.inner - tol.length {
                    return RuledOut {
                        fingers: vec![fi, fj],
                        circles: vec![inner(fx), outer(fy)],
                        reason: format!(
                            "finger {fy}'s outer circle lies inside finger {fx}'s inner circle: finger {fy} cannot reach far enough from finger {fx}'s centre"
                        ),
                    };
                }
            }
            let (outcome, _, _) = classify(&[*a, *b], tol);
            if outcome == Outcome::Empty {
                return RuledOut {
                    fingers: vec![fi, fj],
                    circles: all_circles(&[fi, fj]),
                    reason: format!("the annuli of fingers {fi} and {fj} have no common point"),
                };
            }
        }
    }
    let all: Vec<usize> = (1..=n).collect();
    RuledOut {
        circles: all_circles(&all),
        reason: format!("every two of the {n} annuli meet, but all {n} have no common point"),
        fingers: all,
    }
}
