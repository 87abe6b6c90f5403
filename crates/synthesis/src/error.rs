//! The one error type of the crate: every way a caller's input can make no sense.

use crate::contact::{ContactType, Space};

/// Input that the synthesis library refuses, with the offending value and what was expected.
///
/// Geometric or combinatorial *outcomes* (a structure that is not admissible, a cell with no
/// structures) are never errors; they are data. An error means the question itself is malformed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// A contact name that is not one of Table 1's.
    #[error("unknown contact '{name}': expected one of {expected}")]
    UnknownContact {
        /// The name given.
        name: String,
        /// The names accepted, comma-separated.
        expected: String,
    },
    /// A contact that Table 1 defines only in space, asked for in the plane.
    #[error("contact '{}' has no planar meaning (Table 1 gives it only in space)", .contact.name())]
    NoPlanarMeaning {
        /// The contact asked for.
        contact: ContactType,
    },
    /// A contact freedom that no contact of Table 1 leaves.
    #[error("contact DOF {dof} is out of range: {} a contact leaves 0..{} freedoms (Table 1)", .space.phrase(), .space.max_contact_dof())]
    ContactDofOutOfRange {
        /// The contact freedom given.
        dof: u32,
        /// Spatial or planar.
        space: Space,
    },
    /// A range whose lower end exceeds its upper end.
    #[error("empty {what} range {min}..{max}: the first value must not exceed the second")]
    EmptyRange {
        /// What the range bounds ("mobility", "finger", ...).
        what: &'static str,
        /// Lower end.
        min: u32,
        /// Upper end.
        max: u32,
    },
    /// A hand with no fingers.
    #[error("{what}: a hand needs at least one finger")]
    NoFingers {
        /// Where the zero came from ("finger count 0", "empty joint list").
        what: &'static str,
    },
    /// A number larger than the library is built to handle.
    #[error("{what} {value} is too large: expected at most {max}")]
    TooLarge {
        /// What the number counts.
        what: &'static str,
        /// The number given.
        value: u64,
        /// The largest accepted.
        max: u64,
    },
    /// Per-finger lists of different lengths.
    #[error(
        "{joints} joint counts but {dofs} contact DOFs: give one contact DOF for all fingers or one per finger"
    )]
    LengthMismatch {
        /// Number of joint counts.
        joints: usize,
        /// Number of contact freedoms.
        dofs: usize,
    },
    /// A listing that would hold too many structures.
    #[error(
        "the query has {found} structures, more than the {limit} a listing holds: count them instead, or narrow the finger, mobility or contact ranges"
    )]
    TooManyStructures {
        /// How many structures the query has.
        found: u64,
        /// The most structures a listing holds.
        limit: usize,
    },
    /// A search that would take too long: the caller should narrow it.
    #[error(
        "the search would visit more than {budget} nodes; narrow the finger, mobility or contact ranges"
    )]
    SearchTooLarge {
        /// The node budget that was exceeded.
        budget: u64,
    },
}
