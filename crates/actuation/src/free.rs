//! The singularity-free workspace: the part of one working mode's workspace that the object
//! reaches from a pose without crossing a Type II locus (issue 14, item 3; ARCHITECTURE.md,
//! "Actuation and singularities").
//!
//! The mode's workspace `R` at the orientation is traced exactly (the workspace crate's arc
//! engine, with membership "every finger reaches in its mode, within its limits"). On `R` the
//! loci are the zeros of `g`, so the part of `R` reached from the pose `W` is the connected
//! piece `F` of `{s·g > 0}` holding `W` (`s` the sign of `g(W)`). Its boundary is made of
//! pieces of `R`'s arcs where `s·g > 0`, split at the zeros of `g` along them, and of the traced
//! curves, each joined at its ends to those zeros. The boundary is walked with `F` on the left
//! (along an arc to a zero, then along the curve that leaves it, then on along the arc where
//! the curve comes back), closed curves inside `R` are cycles of their own, and `F` is the
//! smallest counter-clockwise cycle around `W` less the clockwise cycles directly inside it.
//! Its area is Green's sum over those cycles: exact on the arcs, over the curves' chords.
//!
//! The error bound adds what each approximation can cost: a chord against its curve at most its
//! length times the curve's distance from its midpoint (first order: `|g| / |∇g|` there); a
//! cell the tracing left uncertain, its area (a small closed branch could hide in it); a stretch
//! of arc where `g`'s sign could not be bounded, its length times a cell.

use std::f64::consts::TAU;

use handsynth_workspace::geometry::{Circle, Point};
use handsynth_workspace::limits::{PROBE, limited_tangencies, probes_beside};
use handsynth_workspace::{Arc, Membership, PlanarHand, Side, Tolerance, trace_with};
use serde::Serialize;
use thiserror::Error;

use crate::follow::{follow_from, value_and_gradient};
use crate::interval::Interval;
use crate::loci::{Leg, Mode, ModeLoci, VERTEX, bound, in_mode, legs, value};
use crate::scheme::{ActuationError, MOBILITY, Scheme};

/// The singularity-free workspace of one mode, about a pose.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SingularityFree {
    /// The working mode (the pose's).
    pub mode: Mode,
    /// The area of the part of the mode's workspace reached from the pose without crossing a
    /// locus.
    pub area: f64,
    /// A bound on the error of `area` (see the module's documentation).
    pub error_bound: f64,
    /// The area of the mode's whole workspace at the orientation (exact).
    pub mode_area: f64,
    /// The boundary of that part, its outer cycle first, then its holes, each a closed polyline
    /// (arcs at most 2° a step), for pictures.
    #[serde(skip)]
    pub outline: Vec<Vec<Point>>,
}

/// Why the singularity-free workspace has no answer.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FreeError {
    /// The scheme is not one of three actuators.
    #[error(transparent)]
    Actuation(#[from] ActuationError),
    /// The pose is not in the mode's workspace.
    #[error("the pose ({x}, {y}) is not in the workspace of mode {mode:?}")]
    Outside {
        /// The pose.
        x: f64,
        /// The pose.
        y: f64,
        /// The mode.
        mode: Mode,
    },
    /// The pose is on a locus.
    #[error("the pose ({x}, {y}) is singular: no side of the loci to start from")]
    Singular {
        /// The pose.
        x: f64,
        /// The pose.
        y: f64,
    },
    /// The mode is singular everywhere at the orientation.
    #[error(
        "mode {mode:?} is singular everywhere at this orientation: nothing of it is free of singularities"
    )]
    Everywhere {
        /// The mode.
        mode: Mode,
    },
    /// The traced curves and the zeros of `g` on the workspace's edge do not pair up.
    #[error(
        "the loci could not be closed: {ends} curve end(s) and {zeros} zero(s) on the workspace's edge left unpaired"
    )]
    Unclosed {
        /// Curve ends with no zero near them.
        ends: usize,
        /// Zeros on the edge with no curve end near them.
        zeros: usize,
    },
}

/// Membership in one mode's workspace: every finger reaches the probe in its mode, within its
/// limits.
struct ModeMembership<'a> {
    legs: &'a [Leg],
    mode: &'a [i8],
    probe: f64,
}

impl Membership for ModeMembership<'_> {
    fn contains_beside(&self, point: Point, on: &[usize], side: Side, circles: &[Circle]) -> bool {
        let [inside, outside] = probes_beside(point, on, circles, self.probe);
        in_mode(
            self.legs,
            match side {
                Side::Inside => inside,
                Side::Outside => outside,
            },
            self.mode,
        )
    }

    fn contains(&self, point: Point) -> bool {
        in_mode(self.legs, point, self.mode)
    }
}

/// A zero of `g` on a boundary arc.
#[derive(Debug, Clone, Copy)]
struct Zero {
    arc: usize,
    t: f64,
    point: Point,
}

/// A piece of a cycle: a stretch of arc, or a polyline.
enum Piece {
    Arc(Arc),
    Line(Vec<Point>),
}

/// The singularity-free workspace of `loci.mode` about the pose `witness` (the object's
/// reference point), for `hand` at `phi` under `scheme` (three actuators), the loci traced on
/// cells of side `resolution` ([`crate::Loci::resolution`]).
pub fn singularity_free(
    hand: &PlanarHand,
    phi: f64,
    scheme: &Scheme,
    loci: &ModeLoci,
    resolution: f64,
    witness: Point,
) -> Result<SingularityFree, FreeError> {
    scheme.check_exact()?;
    debug_assert_eq!(scheme.actuators(), MOBILITY);
    let legs = legs(hand, phi, scheme)?;
    let mode = loci.mode.as_slice();
    if loci.everywhere {
        return Err(FreeError::Everywhere {
            mode: mode.to_vec(),
        });
    }
    let tol = hand.tolerance();
    let (x, y) = (witness.x, witness.y);
    if !in_mode(&legs, witness, mode) {
        return Err(FreeError::Outside {
            x,
            y,
            mode: mode.to_vec(),
        });
    }
    let sign = match value(&legs, witness, mode) {
        Some(v) if v > 0.0 => 1.0,
        Some(v) if v < 0.0 => -1.0,
        _ => return Err(FreeError::Singular { x, y }),
    };
    let region = mode_region(&legs, mode, &tol);
    let s = |p: Point| value(&legs, p, mode).map(|v| sign * v);
    let close = VERTEX * tol.scale;
    let inward = PROBE * tol.length;
    let cell = resolution.max(tol.length);
    let mut error = 0.0;

    // The zeros of g along the arcs, each arc sampled at half a cell and certified between.
    let arcs = &region.arcs;
    let mut zeros: Vec<Zero> = Vec::new();
    for (k, arc) in arcs.iter().enumerate() {
        let (found, unbounded) = arc_zeros(&legs, mode, arc, inward, cell, close, sign);
        zeros.extend(found.into_iter().map(|t| Zero {
            arc: k,
            t,
            point: arc.point_at(t),
        }));
        error += unbounded * cell;
    }

    // Curve ends paired with zeros, nearest first, within three cells.
    let curves = &loci.curves;
    let mut added: Vec<Vec<Point>> = Vec::new();
    let closed = |c: &Vec<Point>| c.len() > 2 && c.first() == c.last();
    let mut ends: Vec<(usize, bool)> = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        if !closed(c) {
            ends.push((k, false));
            ends.push((k, true));
        }
    }
    let end_point = |(k, last): (usize, bool)| {
        let c = &curves[k];
        if last { c[c.len() - 1] } else { c[0] }
    };
    let (mut zero_of_end, mut end_of_zero) = pair(&ends, &zeros, &end_point, cell);
    // A zero with no curve: a piece of curve the grid never saw whole in a cell (near a
    // tangency); followed from the zero into the workspace, it ends at another.
    let lone: Vec<usize> = (0..zeros.len())
        .filter(|&z| end_of_zero[z].is_none())
        .collect();
    if !lone.is_empty() {
        for z in lone {
            if end_of_zero[z].is_some() {
                continue;
            }
            let zero = zeros[z];
            let inner = inside_of(&arcs[zero.arc], zero.t, cell * 1e-3);
            let Some((_, grad)) = value_and_gradient(&legs, inner, mode) else {
                continue;
            };
            let into = inner - zero.point;
            let t = grad.perp();
            let t = if t.dot(into) < 0.0 { -t } else { t };
            let t = t * (1.0 / t.norm().max(f64::MIN_POSITIVE));
            if let Some(c) = follow_from(&legs, mode, inner, t, cell, close) {
                added.push(c);
                let k = curves.len() + added.len() - 1;
                ends.push((k, false));
                ends.push((k, true));
                let all: Vec<&Vec<Point>> = curves.iter().chain(added.iter()).collect();
                let end_point = |(k, last): (usize, bool)| {
                    let c = all[k];
                    if last { c[c.len() - 1] } else { c[0] }
                };
                (zero_of_end, end_of_zero) = pair(&ends, &zeros, &end_point, cell);
            }
        }
    }
    let curves: Vec<Vec<Point>> = curves.iter().cloned().chain(added).collect();
    let curves = &curves;
    let lone_ends = zero_of_end.iter().filter(|z| z.is_none()).count();
    let lone_zeros = end_of_zero.iter().filter(|e| e.is_none()).count();
    if lone_ends + lone_zeros > 0 {
        return Err(FreeError::Unclosed {
            ends: lone_ends,
            zeros: lone_zeros,
        });
    }

    // Each arc split at its zeros; a piece is (arc, t0, t1, positive).
    let mut cuts: Vec<Vec<(f64, usize)>> = vec![Vec::new(); arcs.len()];
    for (z, zero) in zeros.iter().enumerate() {
        cuts[zero.arc].push((zero.t, z));
    }
    for c in &mut cuts {
        c.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    let next_arc = successors(arcs);
    // Piece `p` of arc `k`: from cut p − 1 (or the arc's start) to cut p (or its end).
    let piece_ends = |k: usize, p: usize| -> (f64, f64) {
        let c = &cuts[k];
        let t0 = if p == 0 { 0.0 } else { c[p - 1].0 };
        let t1 = if p == c.len() { 1.0 } else { c[p].0 };
        (t0, t1)
    };
    let positive = |k: usize, p: usize| -> bool {
        let (t0, t1) = piece_ends(k, p);
        let m = inside_of(&arcs[k], 0.5 * (t0 + t1), inward);
        s(m).is_some_and(|v| v > 0.0)
    };
    let mut visited: Vec<Vec<bool>> = cuts.iter().map(|c| vec![false; c.len() + 1]).collect();
    let mut cycles: Vec<Vec<Piece>> = Vec::new();
    for k in 0..arcs.len() {
        for p in 0..=cuts[k].len() {
            if visited[k][p] || !positive(k, p) {
                continue;
            }
            let mut cycle = Vec::new();
            let (mut ck, mut cp) = (k, p);
            let limit = 4 * (zeros.len() + arcs.len()) + 4;
            for _ in 0..limit {
                visited[ck][cp] = true;
                let (t0, t1) = piece_ends(ck, cp);
                cycle.push(Piece::Arc(sub_arc(&arcs[ck], t0, t1)));
                if cp < cuts[ck].len() {
                    // A zero: along its curve to the zero at the other end, then on along that
                    // zero's arc.
                    let z = cuts[ck][cp].1;
                    let e = end_of_zero[z].expect("every zero is paired");
                    let (curve, last) = ends[e];
                    let mut line: Vec<Point> = curves[curve].clone();
                    if last {
                        line.reverse();
                    }
                    let other_end = ends
                        .iter()
                        .position(|&x| x == (curve, !last))
                        .expect("open curves have two ends");
                    let z2 = zero_of_end[other_end].expect("every end is paired");
                    line.insert(0, zeros[z].point);
                    line.push(zeros[z2].point);
                    cycle.push(Piece::Line(line));
                    ck = zeros[z2].arc;
                    cp = cuts[ck]
                        .iter()
                        .position(|&(_, zz)| zz == z2)
                        .expect("a zero is a cut of its arc")
                        + 1;
                } else {
                    ck = next_arc[ck];
                    cp = 0;
                }
                if (ck, cp) == (k, p) {
                    break;
                }
            }
            cycles.push(cycle);
        }
    }
    // Closed curves: cycles of their own, turned to have s·g > 0 on their left.
    for c in curves.iter().filter(|c| closed(c)) {
        let (a, b) = (c[0], c[1]);
        let left =
            (a + b) * 0.5 + (b - a).perp() * (0.25 * cell / a.distance(b).max(f64::MIN_POSITIVE));
        let mut line = c.clone();
        if s(left).is_some_and(|v| v < 0.0) {
            line.reverse();
        }
        cycles.push(vec![Piece::Line(line)]);
    }

    // Areas about the pose, outlines for containment and pictures.
    let areas: Vec<f64> = cycles.iter().map(|c| cycle_area(c, witness)).collect();
    let outlines: Vec<Vec<Point>> = cycles.iter().map(|c| outline(c)).collect();
    let outer = (0..cycles.len())
        .filter(|&c| areas[c] > 0.0 && winds(&outlines[c], witness))
        .min_by(|&a, &b| areas[a].total_cmp(&areas[b]))
        .ok_or(FreeError::Outside {
            x,
            y,
            mode: mode.to_vec(),
        })?;
    let inside_outer = |c: usize| winds(&outlines[outer], outlines[c][0]);
    let islands: Vec<usize> = (0..cycles.len())
        .filter(|&c| c != outer && areas[c] > 0.0 && inside_outer(c))
        .collect();
    let holes: Vec<usize> = (0..cycles.len())
        .filter(|&c| {
            areas[c] < 0.0
                && inside_outer(c)
                && !islands.iter().any(|&i| winds(&outlines[i], outlines[c][0]))
        })
        .collect();
    let area = areas[outer] + holes.iter().map(|&h| areas[h]).sum::<f64>();
    for &c in std::iter::once(&outer).chain(&holes) {
        for piece in &cycles[c] {
            if let Piece::Line(line) = piece {
                error += chords_error(&legs, mode, line, cell);
            }
        }
    }
    // The uncertain cells inside the part: what sub-cells three levels down cannot clear.
    let in_part =
        |p: Point| winds(&outlines[outer], p) && !holes.iter().any(|&h| winds(&outlines[h], p));
    error += loci
        .uncertain
        .iter()
        .filter(|b| in_part(Point::new(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]))))
        .map(|b| uncleared_area(&legs, mode, *b, UNCERTAIN_LEVELS))
        .sum::<f64>();
    // And the cells across the workspace's edge with a corner in the part, those a traced curve
    // passes through (not certified to hold only it) too: their sub-cells out of reach clear,
    // those across the edge count whole. (A certified one holds only the drawn curve, whose
    // chords are bounded above.)
    error += loci
        .edge_cells
        .iter()
        .chain(&loci.edge_traced_cells)
        .filter(|b| {
            [(b[0], b[1]), (b[2], b[1]), (b[2], b[3]), (b[0], b[3])]
                .iter()
                .any(|&(x, y)| in_part(Point::new(x, y)))
        })
        .map(|b| uncleared_area(&legs, mode, *b, UNCERTAIN_LEVELS))
        .sum::<f64>();
    let mut outline = vec![outlines[outer].clone()];
    outline.extend(holes.iter().map(|&h| outlines[h].clone()));
    Ok(SingularityFree {
        mode: mode.to_vec(),
        area,
        error_bound: error,
        mode_area: region.area,
        outline,
    })
}

/// Curve ends paired with zeros, nearest first, within three cells: each end's zero, each
/// zero's end.
fn pair(
    ends: &[(usize, bool)],
    zeros: &[Zero],
    end_point: &impl Fn((usize, bool)) -> Point,
    cell: f64,
) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (e, &end) in ends.iter().enumerate() {
        for (z, zero) in zeros.iter().enumerate() {
            let d = end_point(end).distance(zero.point);
            if d <= 3.0 * cell {
                pairs.push((d, e, z));
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut zero_of_end = vec![None; ends.len()];
    let mut end_of_zero = vec![None; zeros.len()];
    for (_, e, z) in pairs {
        if zero_of_end[e].is_none() && end_of_zero[z].is_none() {
            zero_of_end[e] = Some(z);
            end_of_zero[z] = Some(e);
        }
    }
    (zero_of_end, end_of_zero)
}

/// Levels of sub-cells in which an uncertain cell inside the part is bounded again.
const UNCERTAIN_LEVELS: usize = 3;

/// The area of the parts of `b`, down to `levels` halvings, that an interval bound of `g`
/// cannot clear.
fn uncleared_area(legs: &[Leg], mode: &[i8], b: [f64; 4], levels: usize) -> f64 {
    match bound(
        legs,
        Interval::new(b[0], b[2]),
        Interval::new(b[1], b[3]),
        mode,
    ) {
        None => 0.0,
        Some(v) if !v.holds_zero() => 0.0,
        Some(_) if levels == 0 => (b[2] - b[0]) * (b[3] - b[1]),
        Some(_) => {
            let (mx, my) = (0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]));
            [
                [b[0], b[1], mx, my],
                [mx, b[1], b[2], my],
                [b[0], my, mx, b[3]],
                [mx, my, b[2], b[3]],
            ]
            .into_iter()
            .map(|c| uncleared_area(legs, mode, c, levels - 1))
            .sum()
        }
    }
}

/// The mode's workspace, traced exactly on every finger's candidate circles (split where a
/// limit's circle touches the stretched or folded one by construction, as the workspace's
/// engine does: `limited_tangencies`).
pub(crate) fn mode_region(
    legs: &[Leg],
    mode: &[i8],
    tol: &Tolerance,
) -> handsynth_workspace::ArcRegion {
    let circles: Vec<Circle> = legs.iter().flat_map(|l| l.finger.circles()).collect();
    let fingers: Vec<_> = legs.iter().map(|l| l.finger).collect();
    let mut tangencies = Vec::new();
    limited_tangencies(&fingers, &mut tangencies);
    let membership = ModeMembership {
        legs,
        mode,
        probe: PROBE * tol.length,
    };
    trace_with(&circles, &tangencies, &membership, tol)
}

/// The point at fraction `t` of `arc`, `by` into the region.
fn inside_of(arc: &Arc, t: f64, by: f64) -> Point {
    let p = arc.point_at(t);
    let c = arc.circle;
    if c.radius <= 0.0 {
        return p;
    }
    let out = (p - c.center) * (1.0 / c.radius);
    // Region inside the circle where the arc runs counter-clockwise.
    if arc.sweep >= 0.0 {
        p - out * by
    } else {
        p + out * by
    }
}

/// The zeros of `g` along `arc` (fractions of it, sorted), sampled `by` inside the region every
/// half cell and bisected to `close`; and the length of the stretches between samples of one
/// sign where a bound could not rule out a pair of zeros.
fn arc_zeros(
    legs: &[Leg],
    mode: &[i8],
    arc: &Arc,
    by: f64,
    cell: f64,
    close: f64,
    sign: f64,
) -> (Vec<f64>, f64) {
    let n = ((arc.length() / (0.5 * cell)).ceil() as usize).max(4);
    let at = |t: f64| value(legs, inside_of(arc, t, by), mode).map(|v| sign * v);
    let mut zeros = Vec::new();
    let mut unbounded = 0.0;
    let mut prev = (0.0, at(0.0));
    for i in 1..=n {
        let t = i as f64 / n as f64;
        let here = (t, at(t));
        match (prev.1, here.1) {
            (Some(a), Some(b)) if (a > 0.0) != (b > 0.0) => {
                let (mut lo, mut hi) = (prev.0, t);
                while (hi - lo) * arc.length() > close {
                    let m = 0.5 * (lo + hi);
                    if m <= lo || m >= hi {
                        break;
                    }
                    match at(m) {
                        Some(v) if (v > 0.0) == (a > 0.0) => lo = m,
                        Some(_) => hi = m,
                        None => break,
                    }
                }
                zeros.push(0.5 * (lo + hi));
            }
            (Some(_), Some(_)) => {
                if !one_sign(legs, mode, arc, prev.0, t, by) {
                    unbounded += (t - prev.0) * arc.length();
                }
            }
            _ => unbounded += (t - prev.0) * arc.length(),
        }
        prev = here;
    }
    (zeros, unbounded)
}

/// Whether an interval bound shows `g` of one sign on the stretch `[t0, t1]` of `arc` (`by`
/// inside), over its bounding box, halved up to four times.
fn one_sign(legs: &[Leg], mode: &[i8], arc: &Arc, t0: f64, t1: f64, by: f64) -> bool {
    let mut stack = vec![(t0, t1, 0)];
    while let Some((a, b, depth)) = stack.pop() {
        let (p, q, m) = (
            inside_of(arc, a, by),
            inside_of(arc, b, by),
            inside_of(arc, 0.5 * (a + b), by),
        );
        // The stretch's box: its ends and middle, widened by its sagitta's bound.
        let sag = {
            let chord = p.distance(q);
            let r = arc.circle.radius;
            if r > 0.0 {
                chord * chord / (8.0 * r) * 1.01
            } else {
                0.0
            }
        };
        let x = Interval::new(p.x.min(q.x).min(m.x) - sag, p.x.max(q.x).max(m.x) + sag);
        let y = Interval::new(p.y.min(q.y).min(m.y) - sag, p.y.max(q.y).max(m.y) + sag);
        match bound(legs, x, y, mode) {
            Some(v) if !v.holds_zero() => {}
            _ if depth == 4 => return false,
            _ => {
                let h = 0.5 * (a + b);
                stack.push((a, h, depth + 1));
                stack.push((h, b, depth + 1));
            }
        }
    }
    true
}

/// The stretch `[t0, t1]` of `arc`, as an arc.
fn sub_arc(arc: &Arc, t0: f64, t1: f64) -> Arc {
    Arc {
        start: (arc.start + t0 * arc.sweep).rem_euclid(TAU),
        sweep: (t1 - t0) * arc.sweep,
        ..*arc
    }
}

/// For each arc, the arc that starts nearest where it ends (the boundary's next arc).
fn successors(arcs: &[Arc]) -> Vec<usize> {
    arcs.iter()
        .map(|a| {
            let end = a.point_at(1.0);
            (0..arcs.len())
                .min_by(|&i, &j| {
                    end.distance(arcs[i].point_at(0.0))
                        .total_cmp(&end.distance(arcs[j].point_at(0.0)))
                })
                .unwrap_or(0)
        })
        .collect()
}

/// Green's sum over a cycle, about `origin`.
fn cycle_area(cycle: &[Piece], origin: Point) -> f64 {
    cycle
        .iter()
        .map(|piece| match piece {
            Piece::Arc(a) => a.green_term(origin),
            Piece::Line(line) => line
                .windows(2)
                .map(|w| {
                    let (a, b) = (w[0] - origin, w[1] - origin);
                    0.5 * (a.x * b.y - a.y * b.x)
                })
                .sum(),
        })
        .sum()
}

/// A cycle as one polyline, arcs at most 2° a step.
fn outline(cycle: &[Piece]) -> Vec<Point> {
    let mut out = Vec::new();
    for piece in cycle {
        match piece {
            Piece::Arc(a) => {
                let steps = ((a.sweep.abs() / 2f64.to_radians()).ceil() as usize).max(1);
                out.extend((0..=steps).map(|i| a.point_at(i as f64 / steps as f64)));
            }
            Piece::Line(line) => out.extend_from_slice(line),
        }
    }
    out
}

/// Whether the closed polyline winds around `p` (the even-odd rule).
fn winds(polygon: &[Point], p: Point) -> bool {
    let mut inside = false;
    for (i, &a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if x > p.x {
                inside = !inside;
            }
        }
    }
    inside
}

/// The most the chords of `line` can differ in area from the curve they follow: each chord's
/// length times the curve's distance from its midpoint (`|g| / |∇g|`; a cell where the
/// gradient cannot be had).
fn chords_error(legs: &[Leg], mode: &[i8], line: &[Point], cell: f64) -> f64 {
    line.windows(2)
        .map(|w| {
            let m = (w[0] + w[1]) * 0.5;
            w[0].distance(w[1]) * distance_to_curve(legs, mode, m).unwrap_or(cell).min(cell)
        })
        .sum()
}

/// `|g(p)| / |∇g(p)|`, the distance from `p` to the zero set to first order.
fn distance_to_curve(legs: &[Leg], mode: &[i8], p: Point) -> Option<f64> {
    let (v, grad) = value_and_gradient(legs, p, mode)?;
    let n = grad.norm();
    (n > 0.0).then(|| v.abs() / n)
}
