//! Inverse and forward kinematics of a planar revolute finger.

use serde::Serialize;

use crate::geometry::Point;
use crate::hand::PlanarFinger;
use crate::tolerance::Tolerance;

/// A configuration of a finger: the joint angles, radians in `(−π, π]`, the first absolute
/// (from the x-axis), each next one relative to the link before.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Configuration {
    /// Joint angles, proximal first.
    pub joint_angles: Vec<f64>,
}

/// The joint positions of `finger` in `config`: base, each joint, and the tip last.
pub fn forward(finger: &PlanarFinger, config: &Configuration) -> Vec<Point> {
    let mut points = vec![finger.base_point()];
    let mut heading = 0.0;
    let mut at = finger.base_point();
    for (l, q) in finger.links.iter().zip(&config.joint_angles) {
        heading += q;
        at = at + Point::unit(heading) * *l;
        points.push(at);
    }
    points
}

/// The configurations that put the tip of `finger` at `target`, one per elbow mode
/// (`[elbow_a, elbow_b]`, the second the mirror of the first about the line from base to
/// target; equal when the finger is stretched or folded), or `None` if the target is out of
/// reach by more than the tolerance.
///
/// For more than two links, the links after the first are treated as one chain whose tip
/// distance is chosen inside both its own reach and what the first link allows, then solved
/// the same way, recursively.
pub fn inverse(
    finger: &PlanarFinger,
    target: Point,
    tol: &Tolerance,
) -> Option<[Configuration; 2]> {
    let to = target - finger.base_point();
    let d = to.norm();
    if d > finger.outer_radius() + tol.length || d < finger.inner_radius() - tol.length {
        return None;
    }
    let heading = if d > tol.length { to.angle() } else { 0.0 };
    let modes = [1.0, -1.0].map(|sign| {
        let mut angles = Vec::with_capacity(finger.links.len());
        solve_chain(&finger.links, d, sign, &mut angles);
        // solve_chain works along the x-axis; turn the chain to face the target.
        angles[0] += heading;
        for q in &mut angles {
            *q = wrap_angle(*q);
        }
        Configuration {
            joint_angles: angles,
        }
    });
    Some(modes)
}

/// `theta` brought into `(−π, π]`.
fn wrap_angle(theta: f64) -> f64 {
    let t = crate::geometry::normalize_angle(theta);
    if t > std::f64::consts::PI {
        t - std::f64::consts::TAU
    } else {
        t
    }
}

/// Joint angles of `links` that put the tip at distance `d` along the x-axis from the base,
/// the first elbow bent to side `sign`.
fn solve_chain(links: &[f64], d: f64, sign: f64, angles: &mut Vec<f64>) {
    match links {
        [] => {}
        [l] => {
            let _ = (l, d);
            angles.push(0.0);
        }
        [l1, rest @ ..] => {
            let rest_outer: f64 = rest.iter().sum();
            let rest_inner = {
                let longest = rest.iter().copied().fold(0.0, f64::max);
                (2.0 * longest - rest_outer).max(0.0)
            };
            // The rest of the chain must span rho: within its reach, and forming a triangle
            // with l1 and d.
            let lo = (d - l1).abs().max(rest_inner);
            let hi = (d + l1).min(rest_outer);
            let rho = if lo <= hi {
                0.5 * (lo + hi)
            } else {
                lo.min(rest_outer)
            };
            // Triangle base–elbow–tip with sides l1, rho, d: angle at the base and at the elbow.
            let cos_base = if d > 0.0 && *l1 > 0.0 {
                ((l1 * l1 + d * d - rho * rho) / (2.0 * l1 * d)).clamp(-1.0, 1.0)
            } else {
                1.0
            };
            let base_angle = sign * cos_base.acos();
            // Direction from the elbow to the tip, relative to link 1.
            let elbow = Point::unit(base_angle) * *l1;
            let tip = Point::new(d, 0.0);
            let to_tip = tip - elbow;
            let rest_heading = if to_tip.norm() > 0.0 {
                to_tip.angle()
            } else {
                base_angle
            };
            angles.push(base_angle);
            let mut sub = Vec::with_capacity(rest.len());
            solve_chain(rest, rho, -sign, &mut sub);
            // The sub-chain was solved along its own x-axis: turn it to face the tip.
            sub[0] += rest_heading - base_angle;
            angles.extend(sub);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn finger(links: &[f64]) -> PlanarFinger {
        PlanarFinger {
            base: [0.3, -0.2],
            links: links.to_vec(),
            contact: [0.0, 0.0],
            ..Default::default()
        }
    }

    #[test]
    fn both_elbow_modes_reach_the_target() {
        let tol = Tolerance::for_scale(3.0);
        for links in [
            vec![0.6, 0.4],
            vec![1.0, 1.0],
            vec![0.5, 2.0, 0.7],
            vec![0.3, 0.3, 0.3, 0.3],
        ] {
            let f = finger(&links);
            let (r, big_r) = (f.inner_radius(), f.outer_radius());
            for k in 0..=10 {
                let d = r + (big_r - r) * k as f64 / 10.0;
                for theta in [0.0, 1.0, -2.5] {
                    let target = f.base_point() + Point::unit(theta) * d;
                    let modes = inverse(&f, target, &tol).expect("reachable");
                    for m in &modes {
                        let tip = *forward(&f, m).last().expect("tip");
                        assert!(
                            tip.distance(target) < 1e-9,
                            "{links:?} d {d} θ {theta}: {tip:?}"
                        );
                    }
                }
            }
            let far = f.base_point() + Point::new(big_r * 1.01, 0.0);
            assert!(inverse(&f, far, &tol).is_none());
        }
    }
}
