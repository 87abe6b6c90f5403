//! Exact workspaces of planar multi-finger hands, after the workspace section of *Structural
//! Synthesis and Geometry Analysis for Multi-Finger Hands* (NSC 89-2212-E-002-015, National
//! Taiwan University, 2000) — "the report".
//!
//! A planar hand holds an object with frictional point contacts (revolute pairs). Finger `i`
//! reaches an annulus about its base `E_i`; for the object at orientation φ its reference point
//! `P` must lie in the annulus about `C_i = E_i − R(φ)p_i`, and the workspace is the
//! intersection of those annuli: a region bounded by circular arcs, computed here exactly.
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | tolerance policy (the only epsilons) | [`Tolerance`] |
//! | the hand's own frame every computation runs in (translation- and scale-invariant answers) | [`frame::HandFrame`] |
//! | points, circles, how two circles meet | [`Point`], [`Circle`], [`intersect`] → [`CircleIntersection`] |
//! | degrees given by a user, in radians (reduced modulo a turn exactly) | [`degrees_to_radians`], [`degree_range_to_radians`] |
//! | regions bounded by arcs: boundary, area (Green), perimeter, bbox | [`trace`], [`Membership`], [`ArcRegion`], [`Arc`] |
//! | the one arrangement core behind the engine and the area kernels (circles split, pieces classified, arcs collected) | [`arrangement`] |
//! | hands: any, from TOML, or the report's symmetric one | [`PlanarHand`], [`PlanarFinger`], [`SymmetricHand`], [`Annulus`] |
//! | inverse and forward kinematics of a finger | [`inverse`], [`forward`] |
//! | the constant-orientation workspace, with witness or reason | [`constant_orientation`] → [`Workspace`], [`Outcome`] |
//! | joint and contact limits: the same workspace for fingers that cannot turn freely | [`limits`] |
//! | the object's outline, and the contact directions it leaves free | [`object::ObjectShape`] |
//! | collisions of links with the object and each other at a pose; a free pose searched for | [`interference`] |
//! | its area alone, fast and allocation-free | [`kernel::intersection_area`], [`kernel::symmetric_area`] |
//! | where the object can turn through a whole range of orientations, exactly | [`total_orientation`] → [`TotalWorkspace`] |
//! | the orientations at which the object can be held, as exact intervals | [`orientation`], [`feasible_orientations`] |
//! | the area against φ, sampled (for pictures) | [`area_profile`] → [`ProfileSample`] |
//! | a metric over a grid of designs, on all cores, and its best design | [`atlas::atlas_grid`] → [`atlas::AtlasGrid`] |
//! | the report's Eq. 19–25 and the exact answer for the symmetric hand | [`criteria`] |
//! | bad input | [`HandError`] |

pub mod arrangement;
pub mod atlas;
pub mod criteria;
pub mod frame;
pub mod geometry;
pub mod hand;
pub mod interference;
pub mod kernel;
pub mod kinematics;
pub mod limits;
pub mod object;
pub mod orientation;
pub mod region;
pub mod tolerance;
pub mod total;
pub mod workspace;

pub use geometry::{
    Circle, CircleIntersection, Point, Which, degree_range_to_radians, degrees_to_radians,
    intersect,
};
pub use hand::{
    Annulus, DrivenJoint, HandError, MAX_HAND_FINGERS, PlanarFinger, PlanarHand, SymmetricHand,
    SymmetricLimits,
};
pub use kinematics::{Configuration, forward, inverse};
pub use orientation::{OrientationSet, ProfileSample, area_profile, feasible_orientations};
pub use region::{Arc, ArcRegion, Membership, Side, Tangency, trace, trace_with};
pub use tolerance::Tolerance;
pub use total::{SweptAnnulus, SweptCircle, TotalWorkspace, total_orientation};
pub use workspace::{
    CircleKind, CircleRef, FingerPose, Outcome, RuledOut, Witness, Workspace, classify,
    constant_orientation,
};
