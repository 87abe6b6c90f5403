//! Which joints of each finger are driven.

use handsynth_workspace::{DrivenJoint, PlanarHand};
use serde::{Deserialize, Serialize};

/// The mobility of a planar hand of two-link fingers with frictional point contacts, whatever
/// the number of fingers: the freedoms of the object (see the crate's documentation).
pub const MOBILITY: usize = 3;

/// The driven joints of one two-link finger (the contact joint is never driven).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum Actuated {
    /// The proximal joint `θ1` (at the palm): the finger pushes along its distal link, the
    /// line through the elbow and the contact.
    Base,
    /// The elbow `θ2`: the finger pushes along the line through its base and the contact.
    Elbow,
    /// Both: the finger holds the contact point where it is, two forces through it.
    Both,
    /// Neither: the finger follows the object.
    None,
}

impl Actuated {
    /// How many actuators the finger has.
    pub fn actuators(self) -> usize {
        match self {
            Actuated::Base | Actuated::Elbow => 1,
            Actuated::Both => 2,
            Actuated::None => 0,
        }
    }

    /// From a hand file's `actuated` list (checked by the hand: no joint twice).
    pub fn from_joints(joints: &[DrivenJoint]) -> Actuated {
        match (
            joints.contains(&DrivenJoint::Base),
            joints.contains(&DrivenJoint::Elbow),
        ) {
            (true, true) => Actuated::Both,
            (true, false) => Actuated::Base,
            (false, true) => Actuated::Elbow,
            (false, false) => Actuated::None,
        }
    }
}

/// Why an actuation cannot be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ActuationError {
    /// Fewer actuators than the mobility.
    #[error(
        "the actuation drives {actuators} joint(s), fewer than the hand's mobility {MOBILITY}: \
         the object is not controlled anywhere (drive one joint of each of three fingers, or more)"
    )]
    UnderActuated {
        /// How many.
        actuators: usize,
    },
    /// More actuators than the mobility, where a square Jacobian is needed.
    #[error(
        "the actuation drives {actuators} joints for mobility {MOBILITY}: its Jacobian is not square, and the conditioning is computed for exactly {MOBILITY} actuators"
    )]
    NotSquare {
        /// How many.
        actuators: usize,
    },
    /// A scheme for a different number of fingers.
    #[error("the actuation names {given} finger(s), the hand has {fingers}")]
    FingerCount {
        /// In the scheme.
        given: usize,
        /// In the hand.
        fingers: usize,
    },
    /// A finger of other than two links.
    #[error(
        "finger {finger} has {links} link(s): singularity loci are computed for two-link fingers"
    )]
    Links {
        /// 1-based.
        finger: usize,
        /// How many it has.
        links: usize,
    },
    /// The hand itself is refused (its message).
    #[error("{0}")]
    Hand(String),
    /// Too many fingers for one entry per working mode.
    #[error(
        "the hand has {fingers} fingers: singularity loci are computed per working mode for at most 6 (64 modes)"
    )]
    TooManyFingers {
        /// How many it has.
        fingers: usize,
    },
}

/// The driven joints of every finger of a hand.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Scheme {
    /// Finger by finger.
    pub fingers: Vec<Actuated>,
}

impl Scheme {
    /// The same actuation on each of `fingers` fingers.
    pub fn uniform(actuated: Actuated, fingers: usize) -> Scheme {
        Scheme {
            fingers: vec![actuated; fingers],
        }
    }

    /// The actuation a hand file gives (its fingers' `actuated` keys; a finger without one is
    /// not driven), or `None` if no finger has the key.
    pub fn of_hand(hand: &PlanarHand) -> Option<Scheme> {
        hand.fingers
            .iter()
            .any(|f| f.actuated.is_some())
            .then(|| Scheme {
                fingers: hand
                    .fingers
                    .iter()
                    .map(|f| {
                        f.actuated
                            .as_deref()
                            .map_or(Actuated::None, Actuated::from_joints)
                    })
                    .collect(),
            })
    }

    /// How many actuators in all.
    pub fn actuators(&self) -> usize {
        self.fingers.iter().map(|a| a.actuators()).sum()
    }

    /// Whether it has more actuators than the mobility: then the transmitted wrenches are more
    /// than three, and the object is uncontrolled only where every three of them are
    /// dependent — generically at isolated poses or none, not along curves. (The actuators
    /// then also fight each other unless their torques agree: internal forces, which a
    /// redundant hand uses to squeeze the object.)
    pub fn redundant(&self) -> bool {
        self.actuators() > MOBILITY
    }

    /// An error unless it has at least [`MOBILITY`] actuators.
    pub fn check(&self) -> Result<(), ActuationError> {
        match self.actuators() {
            n if n < MOBILITY => Err(ActuationError::UnderActuated { actuators: n }),
            _ => Ok(()),
        }
    }

    /// An error unless it has exactly [`MOBILITY`] actuators (a square Jacobian).
    pub fn check_exact(&self) -> Result<(), ActuationError> {
        self.check()?;
        match self.actuators() {
            MOBILITY => Ok(()),
            n => Err(ActuationError::NotSquare { actuators: n }),
        }
    }

    /// One line for the text answer.
    pub fn describe(&self) -> String {
        let names: Vec<&str> = self
            .fingers
            .iter()
            .map(|a| match a {
                Actuated::Base => "base",
                Actuated::Elbow => "elbow",
                Actuated::Both => "base and elbow",
                Actuated::None => "none",
            })
            .collect();
        let kind = match self.actuators() {
            n if n > MOBILITY => format!(
                "{n} actuators for mobility {MOBILITY}: redundant (singular only where every three \
                 transmitted forces are dependent, generically no curves)"
            ),
            n if n == MOBILITY => format!("{n} actuators for mobility {MOBILITY}"),
            n => format!("{n} actuators for mobility {MOBILITY}: under-actuated"),
        };
        format!("{} — {kind}", names.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hand_file_s_keys_make_the_scheme() {
        use DrivenJoint::{Base, Elbow};
        assert_eq!(Actuated::from_joints(&[Base]), Actuated::Base);
        assert_eq!(Actuated::from_joints(&[Elbow, Base]), Actuated::Both);
        assert_eq!(Actuated::from_joints(&[]), Actuated::None);
        let text = |second: &str| {
            format!(
                "[[finger]]\nbase = [0, 0]\nlinks = [1, 1]\ncontact = [0.1, 0]\nactuated = [\"base\"]\n\
                 [[finger]]\nbase = [2, 0]\nlinks = [1, 1]\ncontact = [-0.1, 0]\n{second}"
            )
        };
        let hand = PlanarHand::from_toml(&text("actuated = [\"elbow\"]\n")).expect("valid");
        assert_eq!(
            Scheme::of_hand(&hand).expect("given").fingers,
            [Actuated::Base, Actuated::Elbow]
        );
        let hand = PlanarHand::from_toml(&text("")).expect("valid");
        assert_eq!(
            Scheme::of_hand(&hand).expect("given").fingers,
            [Actuated::Base, Actuated::None]
        );
        let twice = PlanarHand::from_toml(&text("actuated = [\"base\", \"base\"]\n"));
        assert!(
            twice
                .expect_err("refused")
                .to_string()
                .contains("finger 2 actuated names base twice")
        );
        let knee = PlanarHand::from_toml(&text("actuated = [\"knee\"]\n"));
        assert!(knee.expect_err("refused").to_string().contains("knee"));
    }

    #[test]
    fn schemes_count_their_actuators_against_the_mobility() {
        assert!(!Scheme::uniform(Actuated::Base, 3).redundant());
        assert!(Scheme::uniform(Actuated::Both, 3).redundant());
        assert!(Scheme::uniform(Actuated::Base, 4).redundant());
        assert_eq!(
            Scheme::uniform(Actuated::Elbow, 2).check(),
            Err(ActuationError::UnderActuated { actuators: 2 })
        );
    }
}
