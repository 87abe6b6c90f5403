//! A screw-theory check of hand structures on random generic geometry, after *Structural
//! Synthesis and Geometry Analysis for Multi-Finger Hands* (NSC 89-2212-E-002-015, National
//! Taiwan University, 2000) — "the report" below.
//!
//! Grübler's formula counts; it does not look at geometry. This crate builds, for a structure,
//! a random instance — revolute joint axes and contact frames in general position — writes the
//! loop-closure velocity equations of every finger as one matrix, and reads three numbers from
//! its null space: the total mobility, the object's, and the internal mobility (fingers moving
//! with the object held). On generic geometry an admissible structure has
//! `total = object = F` and no internal mobility; an inadmissible one shows where the count
//! and the geometry part ways.
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | twists and wrenches (conventions) | [`twist`]: [`Twist`], [`spatial_revolute`](twist::spatial_revolute), [`planar_revolute`](twist::planar_revolute), [`power`](twist::power) |
//! | the free twists of each contact of Table 1 | [`contact`]: [`spatial_free_twists`], [`planar_free_twists`], [`contact_for_dof`] |
//! | a random generic instance | [`instance`]: [`ModelFinger`], [`Instance`] |
//! | the closure equations as one matrix | [`closure`]: [`closure_matrix`] |
//! | total, object, internal mobility of one instance | [`analysis`]: [`analyse`] → [`Analysis`] |
//! | the rank threshold and its grey zone | [`tolerance`]: [`Tolerance`], [`Nearest`] |
//! | the check of a structure, K instances, in words | [`check`]: [`generic_check`], [`generic_check_model`] → [`GenericReport`] |
//! | bad input | [`Error`] |
//!
//! # Example
//!
//! ```
//! use handsynth_screw::{Options, generic_check};
//! use handsynth_synthesis::{Finger, Space};
//!
//! // The report's (1, 1, 6) with point contacts with friction fails Davies' condition: Grübler
//! // counts 5, but the object moves only 2 ways while finger 3 spins 3 ways on its own.
//! let fingers = [1, 1, 6].map(|n| Finger::new(n, 3));
//! let r = generic_check(Space::Spatial, &fingers, &Options::default()).unwrap();
//! assert_eq!((r.grubler, r.total, r.object, r.internal), (5, 5, 2, 3));
//! assert!(!r.agrees);
//! ```

pub mod analysis;
pub mod check;
pub mod closure;
pub mod contact;
mod error;
mod explain;
pub mod instance;
pub mod tolerance;
pub mod twist;

pub use analysis::{Analysis, FingerMobility, analyse, analyse_constrained};
pub use check::{
    GenericReport, MAX_DRAWS, MAX_TRIALS, MAX_UNKNOWNS, Options, Trial, first_generic_instance,
    generic_check, generic_check_constrained, generic_check_model, model_fingers,
};
pub use closure::{Layout, RateConstraint, closure_matrix, constrained_closure_matrix};
pub use contact::{
    PlanarFrame, SpatialFrame, contact_for_dof, planar_free_twists, spatial_free_twists,
};
pub use error::Error;
pub use instance::{FingerInstance, Instance, ModelFinger};
pub use tolerance::{Nearest, Rank, Tolerance};
pub use twist::Twist;
