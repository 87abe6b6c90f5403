//! Choosing the dimensions of the report's symmetric hand (issue 14, items 5–7; ARCHITECTURE.md,
//! "Choosing the dimensions").
//!
//! A design space fixes some dimensions of the hand and lets others vary between bounds, with
//! a fixed total finger length `l1 + l2` if asked; an objective is one of the metrics a designer
//! trades; the optimiser maximises it by Nelder–Mead (argmin) from several seeded starts, and
//! checks what it found against the best cell of an atlas over the same space.
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | which dimensions vary, between which bounds; a point of the space as a hand | [`DesignSpace`], [`Dimension`], [`Variable`] |
//! | what to maximise, and its value for a hand | [`Metric`], [`Objective`] |
//! | the seeded multi-start optimisation, its runs and the atlas beside it | [`optimize()`] → [`Optimum`], [`Run`], [`AtlasCheck`], [`Settings`] |
//! | the same over a hand file whose numbers may be ranges `"A..B"` | [`HandSpace`], [`optimize_hand()`] → [`HandOptimum`] |
//! | bad input | [`DesignError`] |

mod hand_space;
mod metric;
mod optimize;
mod space;

pub use hand_space::HandSpace;
pub use metric::{FREE_GRID, MAP_GRID, Metric, Objective, VOLUME_STEP_DEG};
pub use optimize::{
    ATLAS_DESIGNS, AtlasCheck, HandOptimum, Optimum, Run, Settings, optimize, optimize_hand,
};
pub use space::{DesignError, DesignSpace, Dimension, Variable};
