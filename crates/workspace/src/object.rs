//! The object's shape: a simple polygon in the object frame, through every contact.
//!
//! It does two things. It limits each contact joint `ψ` (the direction of the distal link seen
//! from the contact, object frame) to the directions from the contact that do not enter the
//! object — the exterior angle at a vertex, the outer half-plane on an edge — and the
//! interference check ([`crate::interference`]) tests every link against it at a pose.
//!
//! The cone is local: on a convex outline a direction outside it is outside the object along
//! the whole link; on a concave one the distal link may still cross the object farther from
//! the contact, which the interference check at the shown pose reports (the workspace does not
//! exclude it).

use serde::{Deserialize, Deserializer, Serialize};

use crate::geometry::{Point, normalize_angle};
use crate::limits::AngleRange;

/// The most vertices an outline may have: its simplicity is checked on every pair of edges.
pub const MAX_OUTLINE_VERTICES: usize = 1024;

/// The object: its outline, a simple polygon in the object frame (either orientation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct ObjectShape {
    /// The vertices `[x, y]`, object frame (seen from `P` at φ = 0).
    #[serde(deserialize_with = "points2")]
    pub outline: Vec<[f64; 2]>,
}

fn points2<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<[f64; 2]>, D::Error> {
    let lists = Vec::<Vec<f64>>::deserialize(deserializer)?;
    lists
        .iter()
        .map(|values| {
            <[f64; 2]>::try_from(values.as_slice()).map_err(|_| {
                serde::de::Error::invalid_length(values.len(), &"a vertex [x, y] of two numbers")
            })
        })
        .collect()
}

/// Why an outline is not one the analysis takes.
#[derive(Debug, Clone, PartialEq)]
pub enum OutlineFault {
    /// Fewer than three vertices, or more than [`MAX_OUTLINE_VERTICES`].
    Count(usize),
    /// A vertex with a coordinate that is not finite or beyond 1e100.
    Coordinate(usize),
    /// Two consecutive vertices at the same place (1-based: vertex `k` and the next).
    Repeated(usize),
    /// Edges `a` and `b` (1-based, edge `k` from vertex `k` to the next) meet other than at a
    /// shared vertex.
    Crossing(usize, usize),
    /// No area: all vertices on a line.
    Flat,
}

impl std::fmt::Display for OutlineFault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OutlineFault::Count(n) => write!(
                f,
                "has {n} vertices: expected a simple polygon of 3 to {MAX_OUTLINE_VERTICES}"
            ),
            OutlineFault::Coordinate(k) => write!(
                f,
                "vertex {k} is not a finite point of magnitude at most 1e100"
            ),
            OutlineFault::Repeated(k) => write!(
                f,
                "vertex {k} and the next are the same point: expected a simple polygon"
            ),
            OutlineFault::Crossing(a, b) => write!(
                f,
                "edges {a} and {b} meet (edge k runs from vertex k to the next): expected a simple polygon"
            ),
            OutlineFault::Flat => write!(f, "has no area: expected a simple polygon"),
        }
    }
}

impl ObjectShape {
    /// The outline, counter-clockwise, as points.
    pub fn counter_clockwise(&self) -> Vec<Point> {
        let mut v: Vec<Point> = self
            .outline
            .iter()
            .map(|&[x, y]| Point::new(x, y))
            .collect();
        if signed_area(&v) < 0.0 {
            v.reverse();
        }
        v
    }

    /// Checks that the outline is a simple polygon: 3 to [`MAX_OUTLINE_VERTICES`] finite
    /// vertices, no edge of zero length, no two edges meeting but adjacent ones at their shared
    /// vertex, a non-zero area. The tests are exact (signs of f64 cross products): a polygon
    /// whose edges touch only within rounding is refused, not guessed at.
    pub fn check(&self) -> Result<(), OutlineFault> {
        let n = self.outline.len();
        if !(3..=MAX_OUTLINE_VERTICES).contains(&n) {
            return Err(OutlineFault::Count(n));
        }
        if let Some(k) = self
            .outline
            .iter()
            .position(|v| !v.iter().all(|c| c.is_finite() && c.abs() <= 1e100))
        {
            return Err(OutlineFault::Coordinate(k + 1));
        }
        let v: Vec<Point> = self
            .outline
            .iter()
            .map(|&[x, y]| Point::new(x, y))
            .collect();
        let edge = |k: usize| (v[k], v[(k + 1) % n]);
        if let Some(k) = (0..n).find(|&k| edge(k).0 == edge(k).1) {
            return Err(OutlineFault::Repeated(k + 1));
        }
        for a in 0..n {
            for b in a + 1..n {
                let (p, q) = edge(a);
                let (r, s) = edge(b);
                let adjacent_after = b == a + 1;
                let adjacent_before = a == 0 && b == n - 1;
                let meet = if adjacent_after {
                    // They share q = r: they meet elsewhere only if one doubles back on the other.
                    on_segment(p, r, s) || on_segment(s, p, q)
                } else if adjacent_before {
                    on_segment(q, r, s) || on_segment(r, p, q)
                } else {
                    segments_meet(p, q, r, s)
                };
                if meet {
                    return Err(OutlineFault::Crossing(a + 1, b + 1));
                }
            }
        }
        if signed_area(&v) == 0.0 {
            return Err(OutlineFault::Flat);
        }
        Ok(())
    }

    /// How far `p` is from the outline.
    pub fn distance_to(&self, p: Point) -> f64 {
        let v = self.counter_clockwise();
        (0..v.len())
            .map(|k| segment_distance(p, v[k], v[(k + 1) % v.len()]))
            .fold(f64::INFINITY, f64::min)
    }

    /// The directions from the contact `p` (on the outline within `slack`) that do not enter
    /// the object: from the direction of the outline's edge behind `p` counter-clockwise to the
    /// one ahead (the outline taken counter-clockwise), both included. At a vertex (within
    /// `slack`) that is its exterior angle; on an edge, the outer half-plane.
    pub fn free_directions(&self, p: Point, slack: f64) -> AngleRange {
        let v = self.counter_clockwise();
        let n = v.len();
        let (behind, ahead) = if let Some(k) = (0..n).find(|&k| v[k].distance(p) <= slack) {
            (v[(k + n - 1) % n] - v[k], v[(k + 1) % n] - v[k])
        } else {
            let k = (0..n)
                .min_by(|&a, &b| {
                    segment_distance(p, v[a], v[(a + 1) % n]).total_cmp(&segment_distance(
                        p,
                        v[b],
                        v[(b + 1) % n],
                    ))
                })
                .unwrap_or(0);
            let t = v[(k + 1) % n] - v[k];
            (t * -1.0, t)
        };
        let start = normalize_angle(behind.angle());
        let width = normalize_angle(ahead.angle() - start);
        AngleRange { start, width }
    }

    /// Whether `p` is strictly inside the outline ([`polygon_contains`]).
    pub fn contains(&self, p: Point) -> bool {
        let v: Vec<Point> = self
            .outline
            .iter()
            .map(|&[x, y]| Point::new(x, y))
            .collect();
        polygon_contains(p, &v)
    }

    /// The outline moved to the object at `(origin, phi)`: `origin + R(φ)v` for each vertex.
    pub fn placed(&self, origin: Point, phi: f64) -> Vec<Point> {
        self.outline
            .iter()
            .map(|&[x, y]| origin + Point::new(x, y).rotated(phi))
            .collect()
    }
}

/// Whether `p` is strictly inside the polygon `v` (crossing number; points on it are not).
pub fn polygon_contains(p: Point, v: &[Point]) -> bool {
    let mut odd = false;
    for k in 0..v.len() {
        let (a, b) = (v[k], v[(k + 1) % v.len()]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            odd ^= p.x < x;
        }
    }
    odd
}

/// Twice the signed area of a polygon (positive counter-clockwise).
fn signed_area(v: &[Point]) -> f64 {
    (0..v.len())
        .map(|k| cross(v[k], v[(k + 1) % v.len()]))
        .sum::<f64>()
}

/// The cross product `a × b`.
pub(crate) fn cross(a: Point, b: Point) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The sign of the turn `a → b → c`.
fn orient(a: Point, b: Point, c: Point) -> f64 {
    cross(b - a, c - a)
}

/// Whether `p` lies on the closed segment `ab` (exactly).
fn on_segment(p: Point, a: Point, b: Point) -> bool {
    orient(a, b, p) == 0.0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// Whether the closed segments `pq` and `rs` have a point in common (exactly).
pub(crate) fn segments_meet(p: Point, q: Point, r: Point, s: Point) -> bool {
    let (d1, d2) = (orient(r, s, p), orient(r, s, q));
    let (d3, d4) = (orient(p, q, r), orient(p, q, s));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    on_segment(p, r, s) || on_segment(q, r, s) || on_segment(r, p, q) || on_segment(s, p, q)
}

/// The distance from `p` to the segment `ab`.
pub fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let len2 = d.dot(d);
    let t = if len2 > 0.0 {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + d * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn shape(v: &[[f64; 2]]) -> ObjectShape {
        ObjectShape {
            outline: v.to_vec(),
        }
    }

    #[test]
    fn simple_polygons_pass_and_others_are_named() {
        let square = shape(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        assert_eq!(square.check(), Ok(()));
        let bow = shape(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]);
        assert_eq!(bow.check(), Err(OutlineFault::Crossing(1, 3)));
        let flat = shape(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]);
        assert!(flat.check().is_err(), "a line doubles back on itself");
        let two = shape(&[[0.0, 0.0], [1.0, 0.0]]);
        assert_eq!(two.check(), Err(OutlineFault::Count(2)));
        let repeated = shape(&[[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
        assert_eq!(repeated.check(), Err(OutlineFault::Repeated(1)));
        let spike = shape(&[[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
        assert!(spike.check().is_err(), "an edge doubling back");
    }

    #[test]
    fn free_directions_are_the_exterior_angle_or_the_outer_half_plane() {
        // A clockwise square: taken counter-clockwise all the same.
        let square = shape(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]);
        let corner = square.free_directions(Point::new(0.0, 0.0), 1e-9);
        assert!((corner.width - 1.5 * PI).abs() < 1e-12, "{corner:?}");
        // Pointing into the square (the diagonal) is not free; away from it is.
        assert!(!corner.contains(PI / 4.0, 0.0));
        assert!(corner.contains(PI + PI / 4.0, 0.0));
        let edge = square.free_directions(Point::new(0.5, 0.0), 1e-9);
        assert!((edge.width - PI).abs() < 1e-12, "{edge:?}");
        assert!(edge.contains(-PI / 2.0, 0.0) && !edge.contains(PI / 2.0, 0.0));
    }

    #[test]
    fn containment_and_distance() {
        let tri = shape(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
        assert!(tri.contains(Point::new(0.2, 0.2)));
        assert!(!tri.contains(Point::new(0.8, 0.8)));
        assert!((tri.distance_to(Point::new(0.2, -0.5)) - 0.5).abs() < 1e-15);
    }
}
