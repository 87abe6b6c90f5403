//! A random generic instance of a structure: every joint axis and every contact frame drawn
//! from a seeded generator.
//!
//! Joint axes are lines with directions uniform on the sphere through points uniform in the
//! cube `[−1, 1]³` (in the plane: revolute centres uniform in `[−1, 1]²`); each contact gets a
//! point in the same cube and a uniformly turned frame. Only the joints' twists at this
//! instant matter, so the axes need not be chained link by link: any hand's configuration is
//! some such set of lines, and a random set avoids every special position (parallel,
//! intersecting, coplanar axes) with probability 1.

use handsynth_synthesis::{ContactType, Space};
use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::Error;
use crate::contact::{PlanarFrame, SpatialFrame, planar_free_twists, spatial_free_twists};
use crate::twist::{Twist, Vec2, Vec3, cross, planar_revolute, spatial_revolute};

/// A finger as the twist model sees it: revolute joints and a contact of Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModelFinger {
    /// Number of revolute joints `N_i`.
    pub joints: u32,
    /// The fingertip contact.
    pub contact: ContactType,
}

/// One finger of an instance: the unit twists of its joints and its contact's free twists.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FingerInstance {
    /// One twist a joint, base to tip.
    pub joints: Vec<Twist>,
    /// The contact's free twists (relative motion of the object on the fingertip).
    pub contact: Vec<Twist>,
    /// Where the contact is (in the plane, `z = 0`): its rotations pass through it, and a
    /// model of the instance puts the fingertip there.
    #[serde(default)]
    pub contact_point: [f64; 3],
}

/// A hand–object system at one instant: every finger's twists, in one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Instance {
    /// Spatial or planar.
    pub space: Space,
    /// The fingers, in the caller's order.
    pub fingers: Vec<FingerInstance>,
}

impl Instance {
    /// Draws an instance of `fingers` from `rng`.
    pub fn random(
        space: Space,
        fingers: &[ModelFinger],
        rng: &mut impl Rng,
    ) -> Result<Instance, Error> {
        let fingers = fingers
            .iter()
            .map(|f| match space {
                Space::Spatial => {
                    let joints = (0..f.joints)
                        .map(|_| spatial_revolute(point3(rng), direction3(rng)))
                        .collect();
                    let frame = frame3(rng);
                    Ok(FingerInstance {
                        joints,
                        contact: spatial_free_twists(f.contact, &frame),
                        contact_point: frame.point,
                    })
                }
                Space::Planar => {
                    let joints = (0..f.joints)
                        .map(|_| planar_revolute(point2(rng)))
                        .collect();
                    let angle = rng.random_range(0.0..std::f64::consts::TAU);
                    let frame = PlanarFrame {
                        point: point2(rng),
                        tangent: [angle.cos(), angle.sin()],
                    };
                    Ok(FingerInstance {
                        joints,
                        contact: planar_free_twists(f.contact, &frame)?,
                        contact_point: [frame.point[0], frame.point[1], 0.0],
                    })
                }
            })
            .collect::<Result<_, Error>>()?;
        Ok(Instance { space, fingers })
    }
}

fn point3(rng: &mut impl Rng) -> Vec3 {
    [0; 3].map(|_| rng.random_range(-1.0..1.0))
}

fn point2(rng: &mut impl Rng) -> Vec2 {
    [0; 2].map(|_| rng.random_range(-1.0..1.0))
}

/// Uniform on the unit sphere (Archimedes: `z` uniform, the azimuth uniform).
fn direction3(rng: &mut impl Rng) -> Vec3 {
    let z: f64 = rng.random_range(-1.0..1.0);
    let phi = rng.random_range(0.0..std::f64::consts::TAU);
    let r = (1.0 - z * z).max(0.0).sqrt();
    [r * phi.cos(), r * phi.sin(), z]
}

/// A random point and a uniformly random orthonormal frame `(n, t1, t2 = n × t1)`.
fn frame3(rng: &mut impl Rng) -> SpatialFrame {
    let point = point3(rng);
    let normal = direction3(rng);
    // t1: a random direction with its normal part removed; a draw nearly along n is redrawn.
    let tangent1 = loop {
        let d = direction3(rng);
        let along: f64 = d.iter().zip(&normal).map(|(a, b)| a * b).sum();
        let t = [0, 1, 2].map(|i| d[i] - along * normal[i]);
        let len = t.iter().map(|c| c * c).sum::<f64>().sqrt();
        if len > 0.1 {
            break t.map(|c| c / len);
        }
    };
    SpatialFrame {
        point,
        normal,
        tangent1,
        tangent2: cross(normal, tangent1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn draws_are_reproducible_from_the_seed() {
        let fingers = [ModelFinger {
            joints: 3,
            contact: ContactType::SoftFinger,
        }; 2];
        let a = Instance::random(Space::Spatial, &fingers, &mut ChaCha8Rng::seed_from_u64(7));
        let b = Instance::random(Space::Spatial, &fingers, &mut ChaCha8Rng::seed_from_u64(7));
        let c = Instance::random(Space::Spatial, &fingers, &mut ChaCha8Rng::seed_from_u64(8));
        assert_eq!(a, b);
        assert_ne!(a, c);
        let a = a.expect("spatial soft fingers");
        assert_eq!(a.fingers[1].joints.len(), 3);
        assert_eq!(a.fingers[1].contact.len(), 2);
    }

    #[test]
    fn frames_are_orthonormal_and_axes_unit() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for _ in 0..100 {
            let f = frame3(&mut rng);
            let dot = |a: Vec3, b: Vec3| a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>();
            for (a, b, want) in [
                (f.normal, f.normal, 1.0),
                (f.tangent1, f.tangent1, 1.0),
                (f.tangent2, f.tangent2, 1.0),
                (f.normal, f.tangent1, 0.0),
                (f.normal, f.tangent2, 0.0),
                (f.tangent1, f.tangent2, 0.0),
            ] {
                assert!((dot(a, b) - want).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn a_planar_hand_refuses_a_spatial_only_contact() {
        let fingers = [ModelFinger {
            joints: 2,
            contact: ContactType::Plane,
        }];
        assert!(
            Instance::random(Space::Planar, &fingers, &mut ChaCha8Rng::seed_from_u64(1)).is_err()
        );
    }
}
