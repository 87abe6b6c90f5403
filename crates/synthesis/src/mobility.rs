//! Grübler–Kutzbach mobility of a hand holding an object (the report's Eq. 1–2).

use serde::{Deserialize, Serialize};

use crate::contact::Space;

/// One finger of a hand: a serial chain of 1-DOF joints ending in a contact with the object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct Finger {
    /// Relative freedoms left by the fingertip contact, `f_i` (Table 1).
    pub contact_dof: u32,
    /// Number of 1-DOF joints, `N_i` (also the number of links).
    pub joints: u32,
}

impl Finger {
    /// A finger with `joints` joints and a contact leaving `contact_dof` freedoms.
    pub const fn new(joints: u32, contact_dof: u32) -> Finger {
        Finger {
            contact_dof,
            joints,
        }
    }

    /// Constraints the contact puts on the object, `λ − f_i`.
    pub const fn constraints(self, space: Space) -> i64 {
        space.lambda() as i64 - self.contact_dof as i64
    }

    /// What the finger adds to the mobility of any chain it is part of: `N_i − (λ − f_i)`.
    ///
    /// Mobility is additive in these: a chain of base, object and the fingers in a set `S` has
    /// mobility `λ + Σ_{i∈S} surplus_i` (Eq. 2 and Eq. 6c).
    pub const fn surplus(self, space: Space) -> i64 {
        self.joints as i64 - self.constraints(space)
    }
}

/// Total mobility of base, object and `fingers` by Grübler's formula (Eq. 2 generalised to
/// per-finger contacts): `F = λ + Σ N_i − Σ (λ − f_i)`.
///
/// With no fingers this is the object's own λ freedoms.
pub fn mobility(space: Space, fingers: &[Finger]) -> i64 {
    space.lambda() as i64 + fingers.iter().map(|f| f.surplus(space)).sum::<i64>()
}

/// Eq. 1 as the report writes it, before simplification: links (base, object, one per joint)
/// times λ minus the constraints of the joints and the contacts. Kept to test Eq. 2 against.
pub fn mobility_eq1(space: Space, fingers: &[Finger]) -> i64 {
    let lambda = space.lambda() as i64;
    let joints: i64 = fingers.iter().map(|f| f.joints as i64).sum();
    let contact_constraints: i64 = fingers.iter().map(|f| f.constraints(space)).sum();
    lambda * (2 + joints - 1) - ((lambda - 1) * joints + contact_constraints)
}

/// The joint total a uniform-contact hand needs for mobility `F` (Eq. 2 solved for `Σ N_i`;
/// Eq. 11 and 15 of the report): `Σ N_i = F + n(λ − f) − λ`.
pub fn uniform_joint_total(space: Space, mobility: u32, fingers: u32, contact_dof: u32) -> i64 {
    let lambda = space.lambda() as i64;
    mobility as i64 + fingers as i64 * (lambda - contact_dof as i64) - lambda
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq1_simplifies_to_eq2() {
        for space in [Space::Spatial, Space::Planar] {
            for joints in [[1, 1, 1], [3, 6, 6], [2, 0, 9]] {
                for f in 0..=space.max_contact_dof() {
                    let fingers = joints.map(|n| Finger::new(n, f));
                    assert_eq!(mobility(space, &fingers), mobility_eq1(space, &fingers));
                }
            }
        }
    }

    #[test]
    fn the_reports_planar_three_rrr_hand_has_mobility_three() {
        // Two links a finger, point contacts with friction acting as revolute pairs.
        let fingers = [Finger::new(2, 1); 3];
        assert_eq!(mobility(Space::Planar, &fingers), 3);
    }
}
