//! Contact geometry between fingertip and object: the report's Table 1.

use serde::{Deserialize, Serialize};

use crate::Error;

/// Where the hand works: in space (a free body has λ = 6 freedoms) or in the plane (λ = 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Space {
    /// Three-dimensional space, λ = 6.
    Spatial,
    /// The plane, λ = 3.
    Planar,
}

impl Space {
    /// λ, the freedoms of an unconstrained rigid body.
    pub const fn lambda(self) -> u32 {
        match self {
            Space::Spatial => 6,
            Space::Planar => 3,
        }
    }

    /// The number of constraints that immobilise a general object: λ + 1
    /// (7 in space after Somoff and Lakshminarayana, 4 in the plane after Reuleaux).
    pub const fn closure_constraints(self) -> u32 {
        self.lambda() + 1
    }

    /// The largest contact freedom Table 1 gives in this space (5 in space, 2 in the plane).
    pub const fn max_contact_dof(self) -> u32 {
        self.lambda() - 1
    }

    /// `"spatial"` or `"planar"`.
    pub const fn name(self) -> &'static str {
        match self {
            Space::Spatial => "spatial",
            Space::Planar => "planar",
        }
    }

    /// `"in space"` or `"in the plane"`, for messages.
    pub const fn phrase(self) -> &'static str {
        match self {
            Space::Spatial => "in space",
            Space::Planar => "in the plane",
        }
    }

    /// Checks that `dof` is a contact freedom some contact of Table 1 leaves in this space.
    pub fn check_contact_dof(self, dof: u32) -> Result<u32, Error> {
        if dof <= self.max_contact_dof() {
            Ok(dof)
        } else {
            Err(Error::ContactDofOutOfRange { dof, space: self })
        }
    }
}

/// A kind of contact between fingertip and object (Table 1 of the report).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "kebab-case")]
pub enum ContactType {
    /// Point contact without friction.
    Point,
    /// Point contact with friction (in the plane: a revolute pair).
    PointFriction,
    /// Line contact without friction.
    Line,
    /// Line contact with friction.
    LineFriction,
    /// Plane contact without friction (space only).
    Plane,
    /// Plane contact with friction (space only).
    PlaneFriction,
    /// Soft-finger contact (space only; the report's ref. 11).
    SoftFinger,
}

impl ContactType {
    /// Every contact of Table 1, in the table's order.
    pub const ALL: [ContactType; 7] = [
        ContactType::Point,
        ContactType::PointFriction,
        ContactType::Line,
        ContactType::LineFriction,
        ContactType::Plane,
        ContactType::PlaneFriction,
        ContactType::SoftFinger,
    ];

    /// The stable name used on the command line and in files.
    pub const fn name(self) -> &'static str {
        match self {
            ContactType::Point => "point",
            ContactType::PointFriction => "point-friction",
            ContactType::Line => "line",
            ContactType::LineFriction => "line-friction",
            ContactType::Plane => "plane",
            ContactType::PlaneFriction => "plane-friction",
            ContactType::SoftFinger => "soft-finger",
        }
    }

    /// The pairing geometry, as Table 1's column heading.
    pub const fn geometry(self) -> &'static str {
        match self {
            ContactType::Point | ContactType::PointFriction => "point",
            ContactType::Line | ContactType::LineFriction => "line",
            ContactType::Plane | ContactType::PlaneFriction => "plane",
            ContactType::SoftFinger => "soft finger",
        }
    }

    /// Whether friction acts at the contact.
    pub const fn friction(self) -> bool {
        matches!(
            self,
            ContactType::PointFriction | ContactType::LineFriction | ContactType::PlaneFriction
        )
    }

    /// Relative freedoms left by the contact in space (Table 1).
    pub const fn spatial_dof(self) -> u32 {
        match self {
            ContactType::Point => 5,
            ContactType::Line => 4,
            ContactType::Plane => 3,
            ContactType::SoftFinger => 2,
            ContactType::PointFriction => 3,
            ContactType::LineFriction => 1,
            ContactType::PlaneFriction => 0,
        }
    }

    /// Relative freedoms left in the plane (Table 1's numbers in parentheses), or `None` for a
    /// contact with no planar meaning.
    pub const fn planar_dof(self) -> Option<u32> {
        match self {
            ContactType::Point => Some(2),
            ContactType::Line => Some(1),
            ContactType::PointFriction => Some(1),
            ContactType::LineFriction => Some(0),
            ContactType::Plane | ContactType::PlaneFriction | ContactType::SoftFinger => None,
        }
    }

    /// Relative freedoms left in `space`; an error for a contact with no planar meaning.
    pub fn dof(self, space: Space) -> Result<u32, Error> {
        match space {
            Space::Spatial => Ok(self.spatial_dof()),
            Space::Planar => self
                .planar_dof()
                .ok_or(Error::NoPlanarMeaning { contact: self }),
        }
    }

    /// Looks a contact up by its stable name.
    pub fn from_name(name: &str) -> Result<ContactType, Error> {
        ContactType::ALL
            .into_iter()
            .find(|c| c.name() == name)
            .ok_or_else(|| Error::UnknownContact {
                name: name.to_owned(),
                expected: ContactType::ALL.map(ContactType::name).join(", "),
            })
    }
}

impl std::fmt::Display for ContactType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ContactType {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        ContactType::from_name(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_1_spatial_and_planar_freedoms() {
        let rows: Vec<_> = ContactType::ALL
            .iter()
            .map(|c| (c.name(), c.spatial_dof(), c.planar_dof()))
            .collect();
        assert_eq!(
            rows,
            [
                ("point", 5, Some(2)),
                ("point-friction", 3, Some(1)),
                ("line", 4, Some(1)),
                ("line-friction", 1, Some(0)),
                ("plane", 3, None),
                ("plane-friction", 0, None),
                ("soft-finger", 2, None),
            ]
        );
    }

    #[test]
    fn every_contact_dof_is_realised_by_some_contact() {
        for space in [Space::Spatial, Space::Planar] {
            for dof in 0..=space.max_contact_dof() {
                assert!(
                    ContactType::ALL.iter().any(|c| c.dof(space) == Ok(dof)),
                    "{dof} in {space:?}"
                );
            }
        }
    }

    #[test]
    fn planar_query_for_a_spatial_only_contact_is_an_error() {
        assert_eq!(
            ContactType::SoftFinger.dof(Space::Planar),
            Err(Error::NoPlanarMeaning {
                contact: ContactType::SoftFinger
            })
        );
    }

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for c in ContactType::ALL {
            assert_eq!(ContactType::from_name(c.name()), Ok(c));
        }
        let err = ContactType::from_name("pointy")
            .expect_err("not a contact name")
            .to_string();
        assert!(
            err.contains("'pointy'") && err.contains("point-friction"),
            "{err}"
        );
    }
}
