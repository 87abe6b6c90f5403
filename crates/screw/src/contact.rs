//! The free twists of each contact of the report's Table 1: the relative motions of the
//! object on the fingertip that the contact allows, to first order.
//!
//! A contact sits at a point `c` with a unit normal `n` and, in space, two unit tangents
//! `t1, t2` (`t1` is the line of a line contact). The free twists, each a unit rotation about a
//! line through `c` or a unit translation:
//!
//! | contact | in space (f) | in the plane (f) |
//! |---|---|---|
//! | point, no friction | rotations about `n`, `t1`, `t2`; translations along `t1`, `t2` (5) | rotation about `c`; translation along `t` (2) |
//! | line, no friction | rotations about `t1` (roll) and `n` (spin); translations along `t1`, `t2` (4) | translation along `t` (1) |
//! | plane, no friction | rotation about `n`; translations along `t1`, `t2` (3) | — |
//! | soft finger | rotations about `t1`, `t2` (2): friction also resists spin about `n` | — |
//! | point, friction | rotations about `n`, `t1`, `t2` (3): a spherical pair | rotation about `c` (1): a revolute pair, as in the report |
//! | line, friction | rotation about `t1` (1) | none (0) |
//! | plane, friction | none (0) | — |
//!
//! In the plane a line contact is an edge on an edge: it can slide along it, not turn.

use handsynth_synthesis::{ContactType, Space};

use crate::Error;
use crate::twist::{
    Twist, Vec2, Vec3, planar_revolute, planar_translation, spatial_revolute, spatial_translation,
};

/// Where a contact sits and how it is turned, in space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialFrame {
    /// The contact point `c`.
    pub point: Vec3,
    /// The unit normal `n`.
    pub normal: Vec3,
    /// The first unit tangent `t1` (the line of a line contact).
    pub tangent1: Vec3,
    /// The second unit tangent `t2 = n × t1`.
    pub tangent2: Vec3,
}

/// Where a contact sits and how it is turned, in the plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarFrame {
    /// The contact point `c`.
    pub point: Vec2,
    /// The unit tangent `t` (the normal is `t` turned a quarter left).
    pub tangent: Vec2,
}

/// The contact the twist model uses for a bare contact freedom `dof`: the first of Table 1
/// that leaves `dof` freedoms in `space`. Where two contacts share a freedom this is the one
/// with friction at a point (a spherical pair for `f = 3` in space, a revolute pair for
/// `f = 1` in the plane), the report's own model.
pub fn contact_for_dof(space: Space, dof: u32) -> Result<ContactType, Error> {
    space.check_contact_dof(dof)?;
    ContactType::ALL
        .into_iter()
        .find(|c| c.dof(space) == Ok(dof))
        .ok_or(Error::Synthesis(
            handsynth_synthesis::Error::ContactDofOutOfRange { dof, space },
        ))
}

/// The free twists of `contact` at `frame` in space: as many as its freedom `f`.
pub fn spatial_free_twists(contact: ContactType, frame: &SpatialFrame) -> Vec<Twist> {
    let c = frame.point;
    let rot = |axis| spatial_revolute(c, axis);
    let (n, t1, t2) = (frame.normal, frame.tangent1, frame.tangent2);
    match contact {
        ContactType::Point => vec![
            rot(n),
            rot(t1),
            rot(t2),
            spatial_translation(t1),
            spatial_translation(t2),
        ],
        ContactType::Line => vec![
            rot(t1),
            rot(n),
            spatial_translation(t1),
            spatial_translation(t2),
        ],
        ContactType::Plane => vec![rot(n), spatial_translation(t1), spatial_translation(t2)],
        ContactType::SoftFinger => vec![rot(t1), rot(t2)],
        ContactType::PointFriction => vec![rot(n), rot(t1), rot(t2)],
        ContactType::LineFriction => vec![rot(t1)],
        ContactType::PlaneFriction => Vec::new(),
    }
}

/// The free twists of `contact` at `frame` in the plane; an error for a contact with no
/// planar meaning.
pub fn planar_free_twists(contact: ContactType, frame: &PlanarFrame) -> Result<Vec<Twist>, Error> {
    let c = frame.point;
    Ok(match contact {
        ContactType::Point => vec![planar_revolute(c), planar_translation(frame.tangent)],
        ContactType::PointFriction => vec![planar_revolute(c)],
        ContactType::Line => vec![planar_translation(frame.tangent)],
        ContactType::LineFriction => Vec::new(),
        ContactType::Plane | ContactType::PlaneFriction | ContactType::SoftFinger => {
            return Err(handsynth_synthesis::Error::NoPlanarMeaning { contact }.into());
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::Tolerance;
    use crate::twist::{planar_force, power, spatial_couple, spatial_force};

    fn frame() -> SpatialFrame {
        // A tilted frame away from the origin: n, t1, t2 orthonormal, t2 = n × t1.
        let s = std::f64::consts::FRAC_1_SQRT_2;
        SpatialFrame {
            point: [0.4, -0.3, 1.1],
            normal: [0.0, s, s],
            tangent1: [1.0, 0.0, 0.0],
            tangent2: [0.0, s, -s],
        }
    }

    fn rank(twists: &[Twist]) -> usize {
        if twists.is_empty() {
            return 0;
        }
        let rows = twists[0].0.len();
        let m = nalgebra::DMatrix::from_fn(rows, twists.len(), |r, c| twists[c].0[r]);
        let s: Vec<f64> = m.singular_values().iter().copied().collect();
        let scale = s.iter().copied().fold(0.0, f64::max);
        Tolerance::default().rank(&s, scale).rank
    }

    #[test]
    fn every_contact_frees_as_many_independent_twists_as_table_1_says() {
        for c in ContactType::ALL {
            let twists = spatial_free_twists(c, &frame());
            assert_eq!(twists.len() as u32, c.spatial_dof(), "{c}");
            assert_eq!(rank(&twists) as u32, c.spatial_dof(), "{c}");
            if let Some(f) = c.planar_dof() {
                let pf = PlanarFrame {
                    point: [0.3, 0.7],
                    tangent: [0.6, 0.8],
                };
                let twists = planar_free_twists(c, &pf).expect("planar contact");
                assert_eq!((twists.len() as u32, rank(&twists) as u32), (f, f), "{c}");
            }
        }
    }

    #[test]
    fn the_constraint_wrenches_do_no_work_on_the_free_twists() {
        // Each contact transmits exactly the wrenches reciprocal to its free twists: the
        // normal force for every contact; friction forces along t1, t2 for friction; the spin
        // couple about n for the soft finger; the tilt couple about t2 for a line.
        let fr = frame();
        let (c, n, t1, t2) = (fr.point, fr.normal, fr.tangent1, fr.tangent2);
        let normal = spatial_force(c, n);
        let cases: [(ContactType, Vec<Twist>); 7] = [
            (ContactType::Point, vec![normal.clone()]),
            (ContactType::Line, vec![normal.clone(), spatial_couple(t2)]),
            (
                ContactType::Plane,
                vec![normal.clone(), spatial_couple(t1), spatial_couple(t2)],
            ),
            (
                ContactType::SoftFinger,
                vec![
                    normal.clone(),
                    spatial_force(c, t1),
                    spatial_force(c, t2),
                    spatial_couple(n),
                ],
            ),
            (
                ContactType::PointFriction,
                vec![normal.clone(), spatial_force(c, t1), spatial_force(c, t2)],
            ),
            (
                ContactType::LineFriction,
                vec![
                    normal.clone(),
                    spatial_force(c, t1),
                    spatial_force(c, t2),
                    spatial_couple(n),
                    spatial_couple(t2),
                ],
            ),
            (
                ContactType::PlaneFriction,
                vec![
                    normal.clone(),
                    spatial_force(c, t1),
                    spatial_force(c, t2),
                    spatial_couple(n),
                    spatial_couple(t1),
                    spatial_couple(t2),
                ],
            ),
        ];
        for (contact, wrenches) in cases {
            let free = spatial_free_twists(contact, &fr);
            // Free twists and constraint wrenches together fill the 6 dimensions.
            assert_eq!(free.len() + wrenches.len(), 6, "{contact}");
            for t in &free {
                for w in &wrenches {
                    let p = power(t, w).expect("both spatial");
                    assert!(p.abs() < 1e-12, "{contact}: {p}");
                }
            }
        }
        let pf = PlanarFrame {
            point: [0.3, 0.7],
            tangent: [0.6, 0.8],
        };
        let normal = planar_force(pf.point, [-0.8, 0.6]);
        for contact in [
            ContactType::Point,
            ContactType::PointFriction,
            ContactType::Line,
        ] {
            for t in planar_free_twists(contact, &pf).expect("planar") {
                assert!(power(&t, &normal).expect("both planar").abs() < 1e-12);
            }
        }
    }

    #[test]
    fn bare_freedoms_map_to_the_reports_contacts() {
        assert_eq!(
            contact_for_dof(Space::Spatial, 3),
            Ok(ContactType::PointFriction)
        );
        assert_eq!(
            contact_for_dof(Space::Planar, 1),
            Ok(ContactType::PointFriction)
        );
        assert_eq!(
            contact_for_dof(Space::Spatial, 2),
            Ok(ContactType::SoftFinger)
        );
        assert!(contact_for_dof(Space::Planar, 3).is_err());
        assert!(
            planar_free_twists(
                ContactType::SoftFinger,
                &PlanarFrame {
                    point: [0.0, 0.0],
                    tangent: [1.0, 0.0],
                }
            )
            .is_err()
        );
    }
}
