//! Twists and wrenches: the velocity and force screws of the model, in one frame.
//!
//! Spatial twists are 6-vectors `(ω, v)`, `v` the velocity of the point at the origin: a
//! rotation about an axis of direction `ω` through `p` is `(ω, p × ω)`, a translation along
//! `d` is `(0, d)`. Planar twists are 3-vectors `(ω, v_x, v_y)`: a rotation about `p` is
//! `(1, p_y, −p_x)`, a translation along `d` is `(0, d_x, d_y)`. Wrenches are written the same
//! way round, `(m, f)`, moment about the origin first, so that the power a wrench does on a
//! twist is the dot product ([`power`]): a force `f` through `p` is `(p × f, f)` in space and
//! `(p_x f_y − p_y f_x, f_x, f_y)` in the plane.

use serde::{Deserialize, Serialize};

/// A twist (or a wrench): 6 components in space, 3 in the plane, in the order stated above.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Twist(pub Vec<f64>);

/// A point or direction in space.
pub type Vec3 = [f64; 3];
/// A point or direction in the plane.
pub type Vec2 = [f64; 2];

pub(crate) fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Rotation about the axis of direction `axis` through `point` (unit rate if `axis` is unit).
pub fn spatial_revolute(point: Vec3, axis: Vec3) -> Twist {
    let v = cross(point, axis);
    Twist(vec![axis[0], axis[1], axis[2], v[0], v[1], v[2]])
}

/// Translation along `direction`.
pub fn spatial_translation(direction: Vec3) -> Twist {
    Twist(vec![
        0.0,
        0.0,
        0.0,
        direction[0],
        direction[1],
        direction[2],
    ])
}

/// Unit-rate rotation about `point` in the plane.
pub fn planar_revolute(point: Vec2) -> Twist {
    Twist(vec![1.0, point[1], -point[0]])
}

/// Translation along `direction` in the plane.
pub fn planar_translation(direction: Vec2) -> Twist {
    Twist(vec![0.0, direction[0], direction[1]])
}

/// A pure force `force` whose line passes through `point`, in space.
pub fn spatial_force(point: Vec3, force: Vec3) -> Twist {
    let m = cross(point, force);
    Twist(vec![m[0], m[1], m[2], force[0], force[1], force[2]])
}

/// A pure couple `moment`, in space.
pub fn spatial_couple(moment: Vec3) -> Twist {
    Twist(vec![moment[0], moment[1], moment[2], 0.0, 0.0, 0.0])
}

/// A force `force` through `point`, in the plane.
pub fn planar_force(point: Vec2, force: Vec2) -> Twist {
    let m = point[0] * force[1] - point[1] * force[0];
    Twist(vec![m, force[0], force[1]])
}

/// The power of `wrench` on `twist` (their reciprocal product); 0 when the wrench is one the
/// motion cannot feel. `None` when their lengths differ.
pub fn power(twist: &Twist, wrench: &Twist) -> Option<f64> {
    (twist.0.len() == wrench.0.len())
        .then(|| twist.0.iter().zip(&wrench.0).map(|(a, b)| a * b).sum())
}

/// The velocity of the body point at `point` under a spatial `twist`: `v + ω × point`.
pub fn spatial_velocity_at(twist: &Twist, point: Vec3) -> Option<Vec3> {
    let [wx, wy, wz, vx, vy, vz] = twist.0[..] else {
        return None;
    };
    let w = cross([wx, wy, wz], point);
    Some([vx + w[0], vy + w[1], vz + w[2]])
}

/// The velocity of the body point at `point` under a planar `twist`: `v + ω k × point`.
pub fn planar_velocity_at(twist: &Twist, point: Vec2) -> Option<Vec2> {
    let [w, vx, vy] = twist.0[..] else {
        return None;
    };
    Some([vx - w * point[1], vy + w * point[0]])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn a_revolute_leaves_its_axis_still_and_has_pitch_zero() {
        let p = [0.3, -1.2, 0.7];
        let axis = [0.0, 0.6, 0.8];
        let t = spatial_revolute(p, axis);
        for s in [0.0, 1.0, -2.5] {
            let on_axis = [p[0] + s * axis[0], p[1] + s * axis[1], p[2] + s * axis[2]];
            let v = spatial_velocity_at(&t, on_axis).expect("spatial");
            assert!(v.iter().all(|&c| close(c, 0.0)), "{v:?}");
        }
        // Pitch ω·v / ω·ω is zero for a pure rotation.
        let pitch: f64 = t.0[..3].iter().zip(&t.0[3..]).map(|(a, b)| a * b).sum();
        assert!(close(pitch, 0.0));
    }

    #[test]
    fn a_force_through_the_axis_does_no_work_on_the_revolute() {
        let p = [0.3, -1.2, 0.7];
        let t = spatial_revolute(p, [1.0, 0.0, 0.0]);
        // A force through a point of the axis does no work, nor does a couple perpendicular
        // to it; a couple along it does.
        let w = spatial_force([p[0] + 2.0, p[1], p[2]], [0.2, -0.5, 0.9]);
        assert!(close(power(&t, &w).expect("same length"), 0.0));
        assert!(close(
            power(&t, &spatial_couple([0.0, 1.0, 1.0])).expect("same length"),
            0.0
        ));
        assert!(close(
            power(&t, &spatial_couple([1.0, 0.0, 0.0])).expect("same length"),
            1.0
        ));
    }

    #[test]
    fn planar_revolute_and_translation() {
        let p = [0.4, -0.9];
        let r = planar_revolute(p);
        let v = planar_velocity_at(&r, p).expect("planar");
        assert!(close(v[0], 0.0) && close(v[1], 0.0));
        // A unit rotation about p moves the origin with velocity k × (0 − p).
        let o = planar_velocity_at(&r, [0.0, 0.0]).expect("planar");
        assert!(close(o[0], p[1]) && close(o[1], -p[0]));
        let w = planar_force(p, [0.3, 0.8]);
        assert!(close(power(&r, &w).expect("same length"), 0.0));
        let t = planar_translation([1.0, 0.0]);
        assert!(close(
            power(&t, &planar_force([5.0, 5.0], [0.0, 1.0])).expect("same length"),
            0.0
        ));
        assert_eq!(power(&t, &spatial_couple([1.0, 0.0, 0.0])), None);
    }
}
