//! Points, circles and how two circles meet.

use serde::{Serialize, Serializer};

use crate::tolerance::Tolerance;

/// A point or vector of the plane.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Point {
    /// Abscissa.
    pub x: f64,
    /// Ordinate.
    pub y: f64,
}

impl Serialize for Point {
    /// As `[x, y]`.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        [self.x, self.y].serialize(s)
    }
}

/// The schema of [`Point`]'s JSON, `[x, y]`: two numbers (for the web API's OpenAPI document).
#[cfg(feature = "openapi")]
impl utoipa::PartialSchema for Point {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{
            ArrayBuilder, KnownFormat, ObjectBuilder, SchemaFormat, Type,
        };
        ArrayBuilder::new()
            .items(
                ObjectBuilder::new()
                    .schema_type(Type::Number)
                    .format(Some(SchemaFormat::KnownFormat(KnownFormat::Double))),
            )
            .min_items(Some(2))
            .max_items(Some(2))
            .description(Some("A point of the plane, `[x, y]`."))
            .into()
    }
}

#[cfg(feature = "openapi")]
impl utoipa::ToSchema for Point {
    fn name() -> std::borrow::Cow<'static, str> {
        "Point".into()
    }
}

impl Point {
    /// The point `(x, y)`.
    pub const fn new(x: f64, y: f64) -> Point {
        Point { x, y }
    }

    /// The unit vector at angle `theta` (radians, counter-clockwise from the x-axis).
    pub fn unit(theta: f64) -> Point {
        let (s, c) = theta.sin_cos();
        Point::new(c, s)
    }

    /// Euclidean length: `√(x² + y²)`, within a unit in the last place of `hypot`, which is
    /// called only where the squares could overflow or lose precision to underflow (it costs
    /// several times as much, and every crossing of two circles takes one).
    pub fn norm(self) -> f64 {
        let squared = self.x * self.x + self.y * self.y;
        if squared > 1e-290 && squared < 1e290 {
            squared.sqrt()
        } else {
            self.x.hypot(self.y)
        }
    }

    /// Distance to `other`.
    pub fn distance(self, other: Point) -> f64 {
        (self - other).norm()
    }

    /// Dot product.
    pub fn dot(self, other: Point) -> f64 {
        self.x * other.x + self.y * other.y
    }

    /// Angle of the vector, in `(−π, π]`.
    pub fn angle(self) -> f64 {
        self.y.atan2(self.x)
    }

    /// The vector turned a quarter turn counter-clockwise.
    pub fn perp(self) -> Point {
        Point::new(-self.y, self.x)
    }

    /// The vector turned counter-clockwise by `phi` radians.
    pub fn rotated(self, phi: f64) -> Point {
        let (s, c) = phi.sin_cos();
        Point::new(c * self.x - s * self.y, s * self.x + c * self.y)
    }

    /// Whether both coordinates are finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl std::ops::Add for Point {
    type Output = Point;
    fn add(self, o: Point) -> Point {
        Point::new(self.x + o.x, self.y + o.y)
    }
}

impl std::ops::Sub for Point {
    type Output = Point;
    fn sub(self, o: Point) -> Point {
        Point::new(self.x - o.x, self.y - o.y)
    }
}

impl std::ops::Mul<f64> for Point {
    type Output = Point;
    fn mul(self, k: f64) -> Point {
        Point::new(self.x * k, self.y * k)
    }
}

impl std::ops::Neg for Point {
    type Output = Point;
    fn neg(self) -> Point {
        Point::new(-self.x, -self.y)
    }
}

/// A circle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Circle {
    /// Centre.
    pub center: Point,
    /// Radius, non-negative.
    pub radius: f64,
}

impl Circle {
    /// The circle about `center` with `radius`.
    pub const fn new(center: Point, radius: f64) -> Circle {
        Circle { center, radius }
    }

    /// The point of the circle at angle `theta`.
    pub fn point_at(&self, theta: f64) -> Point {
        self.center + Point::unit(theta) * self.radius
    }

    /// The angle at which `p` (a point of the circle) sits.
    pub fn angle_of(&self, p: Point) -> f64 {
        (p - self.center).angle()
    }
}

/// Which of two circles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Which {
    /// The first.
    First,
    /// The second.
    Second,
}

/// How two circles meet: the cases are outcomes, not errors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CircleIntersection {
    /// Each lies outside the other; no common point.
    Disjoint,
    /// One lies strictly inside the other; no common point.
    Contained {
        /// The circle inside.
        inner: Which,
    },
    /// One common point; `internal` when one circle lies inside the other.
    Tangent {
        /// The point of contact.
        point: Point,
        /// Whether the tangency is internal (one circle inside the other).
        internal: bool,
    },
    /// Two crossing points, the first to the right of the line from the first centre to the
    /// second, seen from the first centre.
    TwoPoints([Point; 2]),
    /// The same circle, within tolerance.
    Coincident,
}

/// How circles `a` and `b` meet, deciding near-equalities with `tol`.
///
/// Crossings are decided exactly: where the circles cross at two points, the answer is
/// [`TwoPoints`](CircleIntersection::TwoPoints) unless those points lie within the tolerance
/// of each other (then [`Tangent`](CircleIntersection::Tangent) at their middle). Circles
/// that do not cross but come within the tolerance of touching are `Tangent` too. Only circles
/// with centres and radii both within the tolerance are `Coincident`. A tolerance never merges
/// two crossings that are apart, so the pieces the engine cuts always agree with the exact
/// membership of their midpoints.
pub fn intersect(a: &Circle, b: &Circle, tol: &Tolerance) -> CircleIntersection {
    let delta = b.center - a.center;
    let d = delta.norm();
    let (ra, rb) = (a.radius, b.radius);
    let smaller = if ra < rb { Which::First } else { Which::Second };
    if d <= tol.length && tol.same_length(ra, rb) {
        return CircleIntersection::Coincident;
    }
    let gap = (ra - rb).abs();
    if d == 0.0 {
        return CircleIntersection::Contained { inner: smaller };
    }
    let u = delta * (1.0 / d);
    if d >= ra + rb {
        if d - (ra + rb) <= tol.length {
            return CircleIntersection::Tangent {
                point: a.center + u * (ra + 0.5 * (d - ra - rb)),
                internal: false,
            };
        }
        return CircleIntersection::Disjoint;
    }
    if d <= gap {
        if gap - d <= tol.length {
            // On the line of centres, on the far side of the smaller circle from the larger
            // circle's centre.
            let point = if ra >= rb {
                a.center + u * (0.5 * (ra + d + rb))
            } else {
                b.center - u * (0.5 * (rb + d + ra))
            };
            return CircleIntersection::Tangent {
                point,
                internal: true,
            };
        }
        return CircleIntersection::Contained { inner: smaller };
    }
    // |ra − rb| < d < ra + rb: two crossings.
    let along = (d * d + ra * ra - rb * rb) / (2.0 * d);
    let h = (ra * ra - along * along).max(0.0).sqrt();
    let mid = a.center + u * along;
    if 2.0 * h <= tol.length {
        return CircleIntersection::Tangent {
            point: mid,
            internal: along < 0.0 || along > d,
        };
    }
    let across = u.perp() * h;
    CircleIntersection::TwoPoints([mid - across, mid + across])
}

/// An angle in degrees, in radians, reduced modulo 360° first. `%` on f64 is exact, so `1e20°`
/// is exactly the 280° it is modulo 360, while `1e20.to_radians()` keeps none of the fraction
/// of a turn. Angles within ±360° convert as by `to_radians`, to the bit.
pub fn degrees_to_radians(deg: f64) -> f64 {
    (deg % 360.0).to_radians()
}

/// A range of angles `a..b` in degrees, in radians: `a` reduced modulo 360° exactly, as by
/// [`degrees_to_radians`], and `b` moved by the same whole turns, so the range keeps its width.
pub fn degree_range_to_radians(a: f64, b: f64) -> (f64, f64) {
    let start = a % 360.0;
    (start.to_radians(), (start + (b - a)).to_radians())
}

/// The angle `theta` brought into `[0, 2π)`.
pub fn normalize_angle(theta: f64) -> f64 {
    let t = theta.rem_euclid(std::f64::consts::TAU);
    if t >= std::f64::consts::TAU { 0.0 } else { t }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tol() -> Tolerance {
        Tolerance::for_scale(1.0)
    }

    /// Issue 12: `--phi 1e20` gave the area of another orientation.
    #[test]
    fn degrees_are_reduced_modulo_a_turn_exactly() {
        assert_eq!(1e20 % 360.0, 280.0);
        assert_eq!(degrees_to_radians(1e20), 280f64.to_radians());
        assert_eq!(degrees_to_radians(-1e20), (-280f64).to_radians());
        for deg in [0.0, 12.5, -359.9, 180.0, -0.0] {
            assert_eq!(
                degrees_to_radians(deg).to_bits(),
                deg.to_radians().to_bits()
            );
        }
        assert_eq!(degrees_to_radians(720.0 + 30.0), 30f64.to_radians());
        let (a, b) = degree_range_to_radians(1e20, 1e20);
        assert_eq!((a, b), (280f64.to_radians(), 280f64.to_radians()));
        let (a, b) = degree_range_to_radians(350.0, 370.0);
        assert_eq!((a, b), (350f64.to_radians(), 370f64.to_radians()));
        let (a, b) = degree_range_to_radians(730.0, 740.0);
        assert_eq!((a, b), (10f64.to_radians(), 20f64.to_radians()));
    }

    #[test]
    fn two_points_lie_on_both_circles() {
        let a = Circle::new(Point::new(0.0, 0.0), 1.0);
        let b = Circle::new(Point::new(1.0, 0.5), 0.8);
        let CircleIntersection::TwoPoints(ps) = intersect(&a, &b, &tol()) else {
            panic!("expected two points");
        };
        for p in ps {
            assert!((p.distance(a.center) - a.radius).abs() < 1e-12);
            assert!((p.distance(b.center) - b.radius).abs() < 1e-12);
        }
    }

    #[test]
    fn the_cases_are_told_apart() {
        let o = Point::new(0.0, 0.0);
        let c = |x: f64, r: f64| Circle::new(Point::new(x, 0.0), r);
        let t = tol();
        assert_eq!(
            intersect(&c(0.0, 1.0), &c(3.0, 1.0), &t),
            CircleIntersection::Disjoint
        );
        assert_eq!(
            intersect(&c(0.0, 1.0), &c(0.1, 3.0), &t),
            CircleIntersection::Contained {
                inner: Which::First
            }
        );
        assert_eq!(
            intersect(&Circle::new(o, 1.0), &Circle::new(o, 1.0), &t),
            CircleIntersection::Coincident
        );
        assert!(matches!(
            intersect(&c(0.0, 1.0), &c(2.0, 1.0), &t),
            CircleIntersection::Tangent { internal: false, point } if point.distance(Point::new(1.0, 0.0)) < 1e-12
        ));
        assert!(matches!(
            intersect(&c(0.0, 2.0), &c(1.0, 1.0), &t),
            CircleIntersection::Tangent { internal: true, point } if point.distance(Point::new(2.0, 0.0)) < 1e-12
        ));
        assert!(matches!(
            intersect(&c(0.0, 1.0), &c(0.0, 2.0), &t),
            CircleIntersection::Contained {
                inner: Which::First
            }
        ));
    }
}
