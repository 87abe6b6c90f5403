//! Interference at a pose: every link against the object's outline and against every other
//! finger's links, with how deep each collision goes; and, when the pose shown collides, a
//! search of the region for one that does not.
//!
//! Links are segments (no thickness). Two links *collide* when they have more than an end in
//! common: their depth is the shortest of the four pieces their crossing cuts them into (how
//! far the nearer end has gone past the other link), or the length they share when they lie
//! along each other. A link collides with the object when part of it lies inside the outline:
//! its depth is the length inside (found exactly, by cutting the link at every edge). A depth
//! within the tolerance's length is a touch, not a collision: the distal link ends on the
//! outline at its contact.
//!
//! The check is of one pose, not of the region: a region's other points, and the motion
//! between them, may collide where this one does not. The answers say so.

use serde::Serialize;

use crate::geometry::Point;
use crate::hand::PlanarHand;
use crate::kinematics::forward;
use crate::object::{cross, polygon_contains, segments_meet};
use crate::region::ArcRegion;
use crate::tolerance::Tolerance;
use crate::workspace::Witness;

/// The most elbow-mode combinations tried at one point (a hand of many fingers with free
/// elbows has 2ⁿ); they are taken in order, the modes within the limits first.
pub const MODES_PER_POINT: usize = 256;

/// How many points of the region the search for a collision-free pose looks at, at most: a
/// grid of about this many over the region's box, the points inside taken deepest first.
pub const SEARCH_POINTS: usize = 1024;

/// A link: finger and link, both 1-based (link 1 is the proximal one).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct LinkRef {
    /// The finger, 1-based.
    pub finger: usize,
    /// The link, 1-based from the base.
    pub link: usize,
}

impl std::fmt::Display for LinkRef {
    /// `finger 2 link 1`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "finger {} link {}", self.finger, self.link)
    }
}

impl std::fmt::Display for Obstacle {
    /// `the object`, or the other link.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Obstacle::Object => f.write_str("the object"),
            Obstacle::Link(l) => l.fmt(f),
        }
    }
}

/// What a link collides with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum Obstacle {
    /// Another finger's link.
    Link(LinkRef),
    /// The object.
    Object,
}

/// One collision at a pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Collision {
    /// The link.
    pub link: LinkRef,
    /// What it runs into.
    pub with: Obstacle,
    /// How deep (see the module's page): the length of the link inside the object, or the
    /// shortest piece a crossing cuts the two links into.
    pub depth: f64,
}

/// Where the search for a collision-free pose looked, when the deepest pose collided.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct PoseSearch {
    /// The deepest point, whose pose collided.
    pub from: Point,
    /// How many points of the region were tried (deepest first).
    pub points: usize,
    /// The grid's spacing over the region's box.
    pub spacing: f64,
    /// The most elbow-mode combinations tried at a point (`2ⁿ` for `n` fingers, at most
    /// [`MODES_PER_POINT`]).
    pub modes_per_point: usize,
    /// Whether a collision-free pose was found (then it is the one shown).
    pub found: bool,
}

/// Interference at the pose shown.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Interference {
    /// Each finger's elbow mode in the pose shown: 0 for elbow a (`θ2 ≤ 0`, the witness's
    /// `configurations[0]`), 1 for elbow b (`θ2 ≥ 0`).
    pub modes: Vec<usize>,
    /// The collisions of that pose (none: it is free of interference).
    pub collisions: Vec<Collision>,
    /// The search, if the deepest pose collided.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search: Option<PoseSearch>,
}

/// The collisions of `hand` with the object at `(point, phi)` and each finger in the elbow
/// mode `modes[i]` of `witness` (its poses at that point).
pub fn collisions(
    hand: &PlanarHand,
    witness: &Witness,
    modes: &[usize],
    phi: f64,
    tol: &Tolerance,
) -> Vec<Collision> {
    let chains: Vec<Vec<Point>> = witness
        .fingers
        .iter()
        .zip(modes)
        .map(|(pose, &m)| forward(&hand.fingers[pose.finger - 1], &pose.configurations[m]))
        .collect();
    let outline = hand.object.as_ref().map(|o| o.placed(witness.point, phi));
    let mut out = Vec::new();
    for (i, chain) in chains.iter().enumerate() {
        for (k, link) in chain.windows(2).enumerate() {
            let here = LinkRef {
                finger: i + 1,
                link: k + 1,
            };
            if let Some(v) = &outline {
                let depth = length_inside(link[0], link[1], v);
                if depth > tol.length {
                    out.push(Collision {
                        link: here,
                        with: Obstacle::Object,
                        depth,
                    });
                }
            }
            for (j, other) in chains.iter().enumerate().skip(i + 1) {
                for (m, o) in other.windows(2).enumerate() {
                    let depth = crossing_depth(link[0], link[1], o[0], o[1]);
                    if depth > tol.length {
                        out.push(Collision {
                            link: here,
                            with: Obstacle::Link(LinkRef {
                                finger: j + 1,
                                link: m + 1,
                            }),
                            depth,
                        });
                    }
                }
            }
        }
    }
    out
}

/// The length of the segment `ab` inside the polygon `v`: cut at every edge, each piece in or
/// out by its midpoint.
fn length_inside(a: Point, b: Point, v: &[Point]) -> f64 {
    let d = b - a;
    let mut cuts = vec![0.0, 1.0];
    for k in 0..v.len() {
        let (p, q) = (v[k], v[(k + 1) % v.len()]);
        let e = q - p;
        let denom = cross(d, e);
        if denom != 0.0 {
            let t = cross(p - a, e) / denom;
            let s = cross(p - a, d) / denom;
            if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&s) {
                cuts.push(t);
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    let len = d.norm();
    cuts.windows(2)
        .filter(|w| w[1] > w[0] && polygon_contains(a + d * (0.5 * (w[0] + w[1])), v))
        .map(|w| (w[1] - w[0]) * len)
        .sum()
}

/// How deep two links cross: the shortest of the pieces their crossing point cuts them into,
/// or the length they share when they lie along each other; 0 if they do not meet.
fn crossing_depth(a: Point, b: Point, c: Point, d: Point) -> f64 {
    if !segments_meet(a, b, c, d) {
        return 0.0;
    }
    let (u, w) = (b - a, d - c);
    let denom = cross(u, w);
    if denom == 0.0 {
        // Along each other: the overlap, measured along the first.
        let len2 = u.dot(u);
        if len2 == 0.0 {
            return 0.0;
        }
        let t = |p: Point| (p - a).dot(u) / len2;
        let (lo, hi) = (t(c).min(t(d)).max(0.0), t(c).max(t(d)).min(1.0));
        return (hi - lo).max(0.0) * len2.sqrt();
    }
    let t = cross(c - a, w) / denom;
    let s = cross(c - a, u) / denom;
    let (lu, lw) = (u.norm(), w.norm());
    (t.clamp(0.0, 1.0) * lu)
        .min((1.0 - t.clamp(0.0, 1.0)) * lu)
        .min(s.clamp(0.0, 1.0) * lw)
        .min((1.0 - s.clamp(0.0, 1.0)) * lw)
}

/// The elbow-mode combinations to try at a witness: each finger's modes within its limits
/// (both if neither is, or if it has none marked), in order, at most [`MODES_PER_POINT`].
pub fn mode_choices(witness: &Witness) -> Vec<Vec<usize>> {
    let per: Vec<Vec<usize>> = witness
        .fingers
        .iter()
        .map(|p| {
            let ok: Vec<usize> = match p.within_limits {
                Some(w) => (0..2).filter(|&k| w[k]).collect(),
                None => vec![0, 1],
            };
            if ok.is_empty() { vec![0, 1] } else { ok }
        })
        .collect();
    let mut out = vec![Vec::with_capacity(per.len())];
    for options in &per {
        let mut next = Vec::with_capacity((out.len() * options.len()).min(MODES_PER_POINT));
        'grow: for prefix in &out {
            for &m in options {
                if next.len() == MODES_PER_POINT {
                    break 'grow;
                }
                let mut p = prefix.clone();
                p.push(m);
                next.push(p);
            }
        }
        out = next;
    }
    out
}

/// The first mode combination of `witness` free of collisions, or the first of all with its
/// collisions if none is.
pub fn best_modes(
    hand: &PlanarHand,
    witness: &Witness,
    phi: f64,
    tol: &Tolerance,
) -> (Vec<usize>, Vec<Collision>) {
    let choices = mode_choices(witness);
    let mut first = None;
    for modes in choices {
        let c = collisions(hand, witness, &modes, phi, tol);
        if c.is_empty() {
            return (modes, c);
        }
        if first.is_none() {
            first = Some((modes, c));
        }
    }
    first.unwrap_or_default()
}

/// The pose to show: `witness` (at the region's deepest point) in its first elbow modes free of
/// collisions; if it has none, the deepest point of a grid over `region` (about
/// [`SEARCH_POINTS`] points of its box, `inside` deciding which are in it) that has such a
/// pose, found by `witness_at`; if none has, `witness` with its collisions and the search said.
pub fn settle(
    hand: &PlanarHand,
    witness: Witness,
    region: &ArcRegion,
    inside: impl Fn(Point) -> bool,
    witness_at: impl Fn(Point) -> Option<Witness>,
    phi: f64,
    tol: &Tolerance,
) -> Witness {
    let (modes, collisions) = best_modes(hand, &witness, phi, tol);
    if collisions.is_empty() {
        return Witness {
            interference: Some(Interference {
                modes,
                collisions,
                search: None,
            }),
            ..witness
        };
    }
    let Some([x0, y0, x1, y1]) = region.bbox else {
        return with_collisions(witness, modes, collisions, None);
    };
    let spacing = ((x1 - x0) * (y1 - y0) / SEARCH_POINTS as f64)
        .sqrt()
        .max((x1 - x0).max(y1 - y0) / SEARCH_POINTS as f64)
        .max(tol.length);
    let (nx, ny) = (
        (((x1 - x0) / spacing).ceil() as usize).clamp(1, SEARCH_POINTS),
        (((y1 - y0) / spacing).ceil() as usize).clamp(1, SEARCH_POINTS),
    );
    let mut points: Vec<(f64, Point)> = (0..nx * ny)
        .map(|k| {
            Point::new(
                x0 + ((k % nx) as f64 + 0.5) * spacing,
                y0 + ((k / nx) as f64 + 0.5) * spacing,
            )
        })
        .filter(|&p| inside(p))
        .map(|p| (region.distance_to_boundary(p), p))
        .collect();
    points.sort_by(|a, b| b.0.total_cmp(&a.0));
    points.truncate(SEARCH_POINTS);
    let mut search = PoseSearch {
        from: witness.point,
        points: 0,
        spacing,
        modes_per_point: MODES_PER_POINT.min(1 << witness.fingers.len().min(20)),
        found: false,
    };
    for &(_, p) in &points {
        search.points += 1;
        let Some(candidate) = witness_at(p) else {
            continue;
        };
        let (m, c) = best_modes(hand, &candidate, phi, tol);
        if c.is_empty() {
            search.found = true;
            return with_collisions(candidate, m, c, Some(search));
        }
    }
    with_collisions(witness, modes, collisions, Some(search))
}

fn with_collisions(
    witness: Witness,
    modes: Vec<usize>,
    collisions: Vec<Collision>,
    search: Option<PoseSearch>,
) -> Witness {
    Witness {
        interference: Some(Interference {
            modes,
            collisions,
            search,
        }),
        ..witness
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_links_are_as_deep_as_the_shortest_piece() {
        let p = Point::new;
        // Crossing at (0.25, 0): the pieces 0.25, 0.75 and 0.5, 0.5.
        let d = crossing_depth(p(0.0, 0.0), p(1.0, 0.0), p(0.25, -0.5), p(0.25, 0.5));
        assert!((d - 0.25).abs() < 1e-15, "{d}");
        // Meeting at an end: depth 0.
        let d = crossing_depth(p(0.0, 0.0), p(1.0, 0.0), p(1.0, 0.0), p(2.0, 1.0));
        assert_eq!(d, 0.0);
        // Apart.
        assert_eq!(
            crossing_depth(p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0), p(1.0, 1.0)),
            0.0
        );
        // Along each other: the overlap.
        let d = crossing_depth(p(0.0, 0.0), p(1.0, 0.0), p(0.6, 0.0), p(2.0, 0.0));
        assert!((d - 0.4).abs() < 1e-15, "{d}");
    }

    #[test]
    fn the_length_inside_a_polygon_is_cut_at_its_edges() {
        let p = Point::new;
        let square = [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)];
        let l = length_inside(p(-1.0, 0.5), p(0.5, 0.5), &square);
        assert!((l - 0.5).abs() < 1e-15, "{l}");
        // A concave U: a segment across its mouth is inside twice.
        let u = [
            p(0.0, 0.0),
            p(3.0, 0.0),
            p(3.0, 2.0),
            p(2.0, 2.0),
            p(2.0, 1.0),
            p(1.0, 1.0),
            p(1.0, 2.0),
            p(0.0, 2.0),
        ];
        let l = length_inside(p(-1.0, 1.5), p(4.0, 1.5), &u);
        assert!((l - 2.0).abs() < 1e-15, "{l}");
        // Ending on the outline from outside: nothing inside.
        assert_eq!(length_inside(p(-1.0, 0.5), p(0.0, 0.5), &square), 0.0);
    }
}
