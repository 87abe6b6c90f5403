//! What can go wrong in a generic check.

use thiserror::Error;

/// Why a generic check could not be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The hand has no fingers: there is no loop to close.
    #[error("a hand needs at least one finger")]
    NoFingers,
    /// A rate constraint names a joint the hand does not have, or a ratio that is not finite.
    #[error(
        "a coupling of joint {joint} of finger {finger}: the hand has no such joint, or the ratio is not finite"
    )]
    BadConstraint {
        /// The finger, from 0.
        finger: usize,
        /// The joint, from 0.
        joint: usize,
    },
    /// The number of random instances is outside `1..=max`.
    #[error("{trials} trials: expected 1 to {max}")]
    TrialsOutOfRange {
        /// The number asked for.
        trials: u32,
        /// The most the check draws.
        max: u32,
    },
    /// The velocity system would have more unknowns than the check handles.
    #[error(
        "{unknowns} unknowns (joint rates, contact rates and the object twist): expected at most {max}"
    )]
    TooLarge {
        /// Joint rates + contact rates + λ.
        unknowns: usize,
        /// The largest system the check solves.
        max: usize,
    },
    /// A tolerance that is not a small positive number.
    #[error(
        "rank tolerance {relative} with grey zone ×{grey_zone}: expected 0 < relative·grey zone < 1 and grey zone ≥ 1"
    )]
    BadTolerance {
        /// The relative threshold given.
        relative: f64,
        /// The grey-zone factor given.
        grey_zone: f64,
    },
    /// A contact or contact freedom the twist model cannot build (from the synthesis crate).
    #[error(transparent)]
    Synthesis(#[from] handsynth_synthesis::Error),
    /// Every draw of one trial had a singular value in the grey zone around the threshold.
    #[error(
        "no generic draw in {draws} tries: every one had a singular value within the grey zone of the rank threshold"
    )]
    Degenerate {
        /// Draws made for the trial.
        draws: u32,
    },
    /// The singular value decomposition did not converge.
    #[error("the singular value decomposition of a {rows}×{cols} matrix did not converge")]
    NoConvergence {
        /// Rows of the matrix.
        rows: usize,
        /// Columns of the matrix.
        cols: usize,
    },
}
