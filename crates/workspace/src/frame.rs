//! The hand's own frame: every workspace computation runs on the hand moved so the centre of its
//! bases' bounding box is the origin, and scaled by a power of two to a size near 1. Answers are
//! then the same wherever the hand sits and however large it is, and are mapped back to the
//! hand's coordinates at the end.
//!
//! Why: the [`Tolerance`] is relative to the problem's size, and f64 is relative to the size of
//! the coordinates. A hand of size 2 placed at (3e8, −1.5e8) cannot have its arcs' ends
//! represented closer than 6e-8, thirty times its length tolerance; measured from the origin its
//! size was 3.4e8 and the tolerance 0.34, and its area came out 15 % off. A hand of size 1e-90
//! has sums of fourth powers of its lengths below f64's range. In its own frame neither happens.

use crate::geometry::{Circle, Point};
use crate::hand::PlanarHand;
use crate::interference::{Collision, Interference, PoseSearch};
use crate::region::{Arc, ArcRegion};
use crate::tolerance::Tolerance;
use crate::workspace::{FingerPose, Witness};

/// Where a hand's own frame is: its origin and unit, in the hand's coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandFrame {
    /// The own frame's origin: the centre of the bounding box of the fingers' bases.
    pub origin: Point,
    /// The own frame's unit of length: a power of two, so scaling is exact.
    pub unit: f64,
}

impl HandFrame {
    /// The frame of `hand` (a validated hand: at least one finger, finite coordinates).
    pub fn of(hand: &PlanarHand) -> HandFrame {
        HandFrame::around(
            hand.fingers
                .iter()
                .map(|f| (f.base_point(), f.contact_vector().norm(), f.outer_radius())),
        )
    }

    /// The frame of fingers given as their bases, their contacts' distances and their outer
    /// radii: [`of`](Self::of) without the hand.
    pub fn around(fingers: impl Iterator<Item = (Point, f64, f64)> + Clone) -> HandFrame {
        let (mut lo, mut hi) = (
            Point::new(f64::INFINITY, f64::INFINITY),
            Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for (b, _, _) in fingers.clone() {
            lo = Point::new(lo.x.min(b.x), lo.y.min(b.y));
            hi = Point::new(hi.x.max(b.x), hi.y.max(b.y));
        }
        // Halves first: the sum of two coordinates near 1e100 stays finite.
        let origin = Point::new(0.5 * lo.x + 0.5 * hi.x, 0.5 * lo.y + 0.5 * hi.y);
        let size = fingers
            .map(|(b, contact, outer)| (b - origin).norm() + contact + outer)
            .fold(0.0, f64::max);
        let unit = if size.is_finite() && size > 0.0 {
            2f64.powi(size.log2().ceil() as i32)
        } else {
            1.0
        };
        HandFrame { origin, unit }
    }

    /// `hand` in this frame.
    pub fn own(&self, hand: &PlanarHand) -> PlanarHand {
        let mut own = hand.clone();
        for f in &mut own.fingers {
            let b = (f.base_point() - self.origin) * (1.0 / self.unit);
            f.base = [b.x, b.y];
            f.contact = f.contact.map(|v| v / self.unit);
            for l in &mut f.links {
                *l /= self.unit;
            }
        }
        if let Some(object) = &mut own.object {
            for v in &mut object.outline {
                *v = v.map(|c| c / self.unit);
            }
        }
        own
    }

    /// A point of the own frame, in the hand's coordinates.
    pub fn point(&self, p: Point) -> Point {
        self.origin + p * self.unit
    }

    /// A length of the own frame, in the hand's unit.
    pub fn length(&self, l: f64) -> f64 {
        l * self.unit
    }

    /// An area of the own frame, in the hand's unit squared.
    pub fn area(&self, a: f64) -> f64 {
        a * self.unit * self.unit
    }

    /// A circle of the own frame, in the hand's coordinates.
    pub fn circle(&self, c: Circle) -> Circle {
        Circle::new(self.point(c.center), self.length(c.radius))
    }

    /// A region traced in the own frame, in the hand's coordinates; `circles` are the
    /// problem's candidate circles in those coordinates, and each arc takes its own from them
    /// (the input's circle to the bit, not one mapped there and back).
    pub fn region(&self, r: ArcRegion, circles: &[Circle]) -> ArcRegion {
        ArcRegion {
            arcs: r
                .arcs
                .into_iter()
                .map(|a| Arc {
                    circle: circles
                        .get(a.index)
                        .copied()
                        .unwrap_or_else(|| self.circle(a.circle)),
                    ..a
                })
                .collect(),
            area: self.area(r.area),
            perimeter: self.length(r.perimeter),
            bbox: r.bbox.map(|[x0, y0, x1, y1]| {
                let (a, b) = (
                    self.point(Point::new(x0, y0)),
                    self.point(Point::new(x1, y1)),
                );
                [a.x, a.y, b.x, b.y]
            }),
            vertices: r.vertices.into_iter().map(|p| self.point(p)).collect(),
            samples: r.samples.into_iter().map(|p| self.point(p)).collect(),
        }
    }

    /// A witness found in the own frame, in the hand's coordinates (joint angles do not change).
    pub fn witness(&self, w: Witness) -> Witness {
        Witness {
            point: self.point(w.point),
            fingers: w
                .fingers
                .into_iter()
                .map(|f| FingerPose {
                    tip: self.point(f.tip),
                    ..f
                })
                .collect(),
            interference: w.interference.map(|i| Interference {
                collisions: i
                    .collisions
                    .into_iter()
                    .map(|c| Collision {
                        depth: self.length(c.depth),
                        ..c
                    })
                    .collect(),
                search: i.search.map(|s| PoseSearch {
                    from: self.point(s.from),
                    spacing: self.length(s.spacing),
                    ..s
                }),
                ..i
            }),
        }
    }

    /// The own frame's tolerance, in the hand's unit.
    pub fn tolerance(&self, t: Tolerance) -> Tolerance {
        Tolerance {
            scale: self.length(t.scale),
            length: self.length(t.length),
            angle: t.angle,
            area: self.area(t.area),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hand::PlanarFinger;

    fn hand(at: [f64; 2], scale: f64) -> PlanarHand {
        let finger = |base: [f64; 2], contact: [f64; 2]| PlanarFinger {
            base: [at[0] + scale * base[0], at[1] + scale * base[1]],
            links: vec![0.6 * scale, 0.4 * scale],
            contact: contact.map(|v| v * scale),
            ..Default::default()
        };
        PlanarHand {
            object: None,
            fingers: vec![
                finger([0.0, 0.0], [0.1, -0.2]),
                finger([1.0, 0.0], [-0.1, -0.2]),
                finger([0.5, 0.8], [0.0, 0.2]),
            ],
        }
    }

    #[test]
    fn the_own_frame_is_centred_and_of_size_near_one() {
        for (at, scale) in [([0.0, 0.0], 1.0), ([3e8, -1.5e8], 1.0), ([1.0, 2.0], 1e-90)] {
            let h = hand(at, scale);
            let frame = HandFrame::of(&h);
            let own = frame.own(&h);
            let size = own.scale();
            assert!((0.5..=1.0).contains(&size), "{at:?} {scale}: size {size}");
            assert_eq!(frame.unit.log2().fract(), 0.0, "a power of two");
            // Mapping back gives the bases again (to rounding of the coordinates).
            for (f, g) in h.fingers.iter().zip(&own.fingers) {
                let back = frame.point(g.base_point());
                let slack = 4.0 * f64::EPSILON * f.base_point().norm().max(frame.unit);
                assert!(back.distance(f.base_point()) <= slack, "{back:?}");
            }
        }
    }

    #[test]
    fn coordinates_near_the_bound_keep_a_finite_frame() {
        let h = hand([1e100, -1e100], 1e99);
        let frame = HandFrame::of(&h);
        assert!(frame.origin.x.is_finite() && frame.unit.is_finite());
    }
}
