//! Actuation of planar hands (issue 14; ARCHITECTURE.md, "Actuation and singularities").
//!
//! A planar hand of two-link fingers holding its object with frictional point contacts is a
//! parallel mechanism of mobility 3 (Grübler: `3(2k + 1 − 3k) + 3k = 3` for `k` fingers of
//! three revolute joints each, the contact one of them). Which joints carry the actuators
//! decides where it loses control of the object: with every actuator locked, a finger whose
//! one joint is driven is a two-force member between its two passive joints, so it pushes on
//! the object along the line through them; the object is uncontrolled (a Type II singularity,
//! Gosselin & Angeles 1990) where those lines leave it a freedom — three lines concurrent, or
//! parallel.
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | which joints of each finger are driven; redundant and under-actuated schemes | [`Actuated`], [`Scheme`] |
//! | each finger's transmitted wrenches at a pose, and their determinant | [`wrench_rows`], [`singularity_value`] |
//! | closed intervals of reals, for certified bounds | [`Interval`] |
//! | the Type II loci at one orientation, per working mode, traced and certified | [`trace_loci`] → [`Loci`], [`ModeLoci`] |
//! | dexterity: the Jacobian's inverse condition number, its map and average (GCI) | [`inverse_condition`], [`conditioning`] → [`Conditioning`] |
//! | the singularity-free workspace about a pose: its area (Green's theorem), error bound and outline | [`singularity_free`] → [`SingularityFree`] |
//! | bad input | [`ActuationError`], [`FreeError`] |

mod ball;
mod certify;
mod dexterity;
mod edge;
mod follow;
mod free;
mod interval;
mod loci;
mod scheme;

pub use dexterity::{Conditioning, MAP, conditioning, inverse_condition, inverse_condition_number};

pub use free::{FreeError, SingularityFree, singularity_free};
pub use interval::Interval;
pub use loci::{
    GRID, Loci, Mode, ModeLoci, REFINE, VERTEX, modes, singularity_value, trace_loci, wrench_rows,
};
pub use scheme::{Actuated, ActuationError, MOBILITY, Scheme};
