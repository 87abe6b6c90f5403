//! The traced curves carried on to the workspace's edge, by following them.
//!
//! Marching squares traces `g = 0` only in cells whose four corners lie in the mode's
//! workspace, so each curve stops up to a cell short of the edge. Where a curve meets a finger's
//! stretched or folded circle it does so tangentially (the mode's `g` goes as `g₀ ± c√d` at
//! distance `d` inside it, so its zero set touches the circle where `g₀` vanishes), and it runs
//! within a cell of the edge for many cells: the grid breaks it into pieces along the edge.
//! Following the curve from each open end — a step along its tangent, then Newton's method back
//! onto `g = 0` to within [`VERTEX`](crate::VERTEX), the step halved where it would leave the
//! workspace or jump — carries it to the edge, and joins the pieces it runs into on the way.

use handsynth_workspace::Point;

use crate::interval::Dual;
use crate::loci::{Leg, g, in_mode};

/// `g` and its gradient at `p` (moments about `p`), `None` out of the mode's workspace.
pub(crate) fn value_and_gradient(legs: &[Leg], p: Point, mode: &[i8]) -> Option<(f64, Point)> {
    let (x, y) = Dual::variables(p.x, p.y);
    let d = g(legs, x, y, mode, p)?;
    Some((d.value, Point::new(d.dx, d.dy)))
}

/// `p` moved onto `g = 0` by Newton's method, to within `close`; `None` if it leaves the mode's
/// workspace, the gradient vanishes or it does not converge.
fn onto_curve(legs: &[Leg], mut p: Point, mode: &[i8], close: f64) -> Option<Point> {
    for _ in 0..12 {
        if !in_mode(legs, p, mode) {
            return None;
        }
        let (v, grad) = value_and_gradient(legs, p, mode)?;
        let n2 = grad.dot(grad);
        if n2.is_nan() || n2 <= 0.0 {
            return None;
        }
        let step = grad * (v / n2);
        p = p - step;
        if step.norm() <= close {
            return in_mode(legs, p, mode).then_some(p);
        }
    }
    None
}

/// The curve from `from` (a zero of `g` on the edge, or near it) into the workspace along
/// `dir`, followed to the edge; `None` if no point of the curve is found beside `from`.
pub(crate) fn follow_from(
    legs: &[Leg],
    mode: &[i8],
    from: Point,
    dir: Point,
    cell: f64,
    close: f64,
) -> Option<Vec<Point>> {
    let start = onto_curve(legs, from, mode, close)?;
    // A point behind the start gives the first step its direction; dropped after.
    let mut curve = vec![start - dir * (1e-3 * cell), start];
    follow(legs, mode, &mut curve, &[], false, cell, close);
    curve.remove(0);
    (curve.len() >= 2).then_some(curve)
}

/// How a followed end stopped.
enum Stop {
    /// At the edge of the workspace (the last step that would not leave it was below the
    /// smallest).
    Edge,
    /// Into another curve's end: `(curve, its last end?)`.
    Joined(usize, bool),
    /// Into its own curve's other end: the curve is closed.
    Closed,
}

/// The curves, every open end followed to the edge or into another curve's end (joined);
/// `cell` the grid's cell, `close` the vertices' accuracy.
pub(crate) fn follow_to_edge(
    legs: &[Leg],
    mode: &[i8],
    curves: Vec<Vec<Point>>,
    cell: f64,
    close: f64,
) -> Vec<Vec<Point>> {
    let closed = |c: &Vec<Point>| c.len() > 2 && c.first() == c.last();
    let mut done: Vec<Vec<Point>> = Vec::new();
    let mut open: Vec<Option<Vec<Point>>> = Vec::new();
    for c in curves {
        if closed(&c) {
            done.push(c);
        } else {
            open.push(Some(c));
        }
    }
    for k in 0..open.len() {
        let Some(mut curve) = open[k].take() else {
            continue;
        };
        // The last end, then (reversed) the first.
        let mut ends_left = 2;
        while ends_left > 0 {
            // A curve one end of which is at the edge cannot close.
            let may_close = ends_left == 2;
            match follow(legs, mode, &mut curve, &open, may_close, cell, close) {
                Stop::Edge => {
                    ends_left -= 1;
                    curve.reverse();
                }
                Stop::Closed => {
                    let first = curve[0];
                    curve.push(first);
                    ends_left = 0;
                }
                Stop::Joined(other, at_last) => {
                    let mut piece = open[other].take().expect("joined curves are open");
                    if at_last {
                        piece.reverse();
                    }
                    curve.extend(piece);
                }
            }
        }
        done.push(curve);
    }
    done
}

/// Follows `curve` on from its last point, appending the points, until it stops (into its own
/// first point only if `may_close`).
fn follow(
    legs: &[Leg],
    mode: &[i8],
    curve: &mut Vec<Point>,
    open: &[Option<Vec<Point>>],
    may_close: bool,
    cell: f64,
    close: f64,
) -> Stop {
    let longest = 0.5 * cell;
    let shortest = 1e3 * close;
    let mut h = longest;
    let n = curve.len();
    let mut dir = match n {
        0 | 1 => return Stop::Edge,
        _ => curve[n - 1] - curve[n - 2],
    };
    let mut here = curve[n - 1];
    // A curve longer than this has gone round a loop without meeting its start: stop.
    let mut budget = 100_000usize;
    while budget > 0 {
        budget -= 1;
        let Some((_, grad)) = value_and_gradient(legs, here, mode) else {
            return Stop::Edge;
        };
        let mut t = grad.perp();
        let norm = t.norm();
        if norm.is_nan() || norm <= 0.0 {
            return Stop::Edge;
        }
        t = t * (1.0 / norm);
        if t.dot(dir) < 0.0 {
            t = -t;
        }
        let guess = here + t * h;
        let next = onto_curve(legs, guess, mode, close).filter(|q| q.distance(guess) < 0.5 * h);
        let Some(q) = next else {
            if h <= shortest {
                return Stop::Edge;
            }
            h *= 0.5;
            continue;
        };
        // Another curve's end (or this one's first point) within the step: joined there.
        let reach = h.max(0.25 * cell);
        if may_close
            && curve.len() > 3
            && q.distance(curve[0]) < reach
            && (curve[0] - here).dot(t) > 0.0
        {
            return Stop::Closed;
        }
        // The nearest end ahead (a piece shorter than the reach has both ends within it: the
        // nearer is where the curve comes in).
        let mut nearest: Option<(f64, usize, bool)> = None;
        for (k, c) in open.iter().enumerate() {
            let Some(c) = c else { continue };
            for (at_last, end) in [(false, c[0]), (true, c[c.len() - 1])] {
                let d = q.distance(end);
                if d < reach && (end - here).dot(t) > 0.0 && nearest.is_none_or(|n| d < n.0) {
                    nearest = Some((d, k, at_last));
                }
            }
        }
        if let Some((_, k, at_last)) = nearest {
            return Stop::Joined(k, at_last);
        }
        curve.push(q);
        // Within twice the vertices' accuracy of the edge (across the curve, where a curve
        // meeting a stretched or folded finger's circle runs along it): the end.
        let (_, across) = value_and_gradient(legs, q, mode).unwrap_or((0.0, Point::new(0.0, 0.0)));
        let n = across * (2.0 * close / across.norm().max(f64::MIN_POSITIVE));
        if !in_mode(legs, q + n, mode) || !in_mode(legs, q - n, mode) {
            return Stop::Edge;
        }
        dir = q - here;
        here = q;
        h = (2.0 * h).min(longest);
    }
    Stop::Edge
}
