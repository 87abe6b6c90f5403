//! The generic check of a structure: K random instances, each analysed, compared with
//! Grübler's count, and every disagreement put in words.

use handsynth_synthesis::{ContactType, Finger, Space, mobility};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::Error;
use crate::analysis::{FingerMobility, analyse_constrained};
use crate::closure::{RateConstraint, unknowns};
use crate::contact::contact_for_dof;
use crate::instance::{Instance, ModelFinger};
use crate::tolerance::{Nearest, Tolerance};

/// The most random instances one check draws.
pub const MAX_TRIALS: u32 = 1000;
/// Draws one trial may make before it gives up on finding a generic one.
pub const MAX_DRAWS: u32 = 8;
/// The most unknowns (joint rates + contact rates + λ) a check solves for: a 600 × 600 SVD
/// takes a fraction of a second.
pub const MAX_UNKNOWNS: usize = 600;

/// How a check is made.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Options {
    /// Seed of the random instances (ChaCha8, so the draws are the same on every machine).
    pub seed: u64,
    /// Random instances to draw, `1..=MAX_TRIALS`.
    pub trials: u32,
    /// The rank threshold and its grey zone.
    pub tolerance: Tolerance,
}

impl Default for Options {
    /// Seed 1, three trials, the default tolerance.
    fn default() -> Options {
        Options {
            seed: 1,
            trials: 3,
            tolerance: Tolerance::default(),
        }
    }
}

/// The three numbers of one random instance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Trial {
    /// Total mobility, `dim null(A)`.
    pub total: u32,
    /// The object's mobility.
    pub object: u32,
    /// Internal mobility: motions with the object held.
    pub internal: u32,
    /// Degenerate draws thrown away before this one.
    pub redraws: u32,
    /// The closure matrix's singular values nearest the threshold (relative to its largest).
    pub matrix: Nearest,
    /// The projected null-space basis's singular values nearest the threshold.
    pub projection: Nearest,
}

/// The generic check of one structure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct GenericReport {
    /// Grübler's count `F` (Eq. 2).
    pub grubler: i64,
    /// Total mobility on generic geometry.
    pub total: u32,
    /// The object's mobility.
    pub object: u32,
    /// Internal mobility.
    pub internal: u32,
    /// `total = object = F` and `internal = 0`, the same in every trial.
    pub agrees: bool,
    /// Every trial gave the same three numbers.
    pub consistent: bool,
    /// The contact the model used for each finger.
    pub contacts: Vec<ContactType>,
    /// What each finger does on its own (first trial).
    pub fingers: Vec<FingerMobility>,
    /// Every trial, in order.
    pub trials: Vec<Trial>,
    /// Degenerate draws thrown away, over all trials.
    pub redraws: u32,
    /// The seed the instances were drawn from.
    pub seed: u64,
    /// The rank threshold used.
    pub tolerance: Tolerance,
    /// Over all trials, the closure matrix's singular values nearest the threshold.
    pub matrix: Nearest,
    /// Over all trials, the projected basis's singular values nearest the threshold.
    pub projection: Nearest,
    /// Each disagreement in words; empty when the check agrees.
    pub reasons: Vec<String>,
}

/// Refuses what the check cannot take; the structure as joints and contact freedoms.
fn validate(
    space: Space,
    fingers: &[ModelFinger],
    constraints: &[RateConstraint],
    options: &Options,
) -> Result<Vec<Finger>, Error> {
    if fingers.is_empty() {
        return Err(Error::NoFingers);
    }
    if !(1..=MAX_TRIALS).contains(&options.trials) {
        return Err(Error::TrialsOutOfRange {
            trials: options.trials,
            max: MAX_TRIALS,
        });
    }
    options.tolerance.validate()?;
    for c in constraints {
        for (finger, joint) in [c.from, c.to] {
            if fingers
                .get(finger)
                .is_none_or(|f| joint >= f.joints as usize)
                || !c.ratio.is_finite()
            {
                return Err(Error::BadConstraint { finger, joint });
            }
        }
    }
    let lambda = space.lambda() as usize;
    let mut plain = Vec::with_capacity(fingers.len());
    for f in fingers {
        plain.push(Finger::new(f.joints, f.contact.dof(space)?));
    }
    let size = unknowns(
        lambda,
        plain
            .iter()
            .map(|f| f.joints as usize + f.contact_dof as usize),
    );
    if size > MAX_UNKNOWNS {
        return Err(Error::TooLarge {
            unknowns: size,
            max: MAX_UNKNOWNS,
        });
    }

    Ok(plain)
}

/// One trial's instance: drawn from `rng` until its ranks are clear-cut (at most
/// [`MAX_DRAWS`] draws); with its analysis and the draws thrown away.
fn draw(
    space: Space,
    fingers: &[ModelFinger],
    constraints: &[RateConstraint],
    options: &Options,
    rng: &mut ChaCha8Rng,
) -> Result<(Instance, crate::analysis::Analysis, u32), Error> {
    let mut redraws = 0;
    loop {
        let instance = Instance::random(space, fingers, rng)?;
        let a = analyse_constrained(&instance, constraints, &options.tolerance)?;
        if !a.degenerate {
            return Ok((instance, a, redraws));
        }
        redraws += 1;
        if redraws == MAX_DRAWS {
            return Err(Error::Degenerate { draws: MAX_DRAWS });
        }
    }
}

/// The instance the generic check of seed `options.seed` analyses first (its trial 1): the
/// generic geometry a model of the structure is built on (`handsynth export`), with the
/// analysis that says its mobilities.
pub fn first_generic_instance(
    space: Space,
    fingers: &[ModelFinger],
    constraints: &[RateConstraint],
    options: &Options,
) -> Result<(Instance, crate::analysis::Analysis), Error> {
    validate(space, fingers, constraints, options)?;
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let (instance, analysis, _) = draw(space, fingers, constraints, options, &mut rng)?;
    Ok((instance, analysis))
}

/// The model fingers of a structure given by bare contact freedoms, each contact chosen by
/// [`contact_for_dof`].
pub fn model_fingers(space: Space, fingers: &[Finger]) -> Result<Vec<ModelFinger>, Error> {
    fingers
        .iter()
        .map(|f| {
            Ok(ModelFinger {
                joints: f.joints,
                contact: contact_for_dof(space, f.contact_dof)?,
            })
        })
        .collect()
}

/// Checks a structure given by joints and contact freedoms (see [`model_fingers`]).
pub fn generic_check(
    space: Space,
    fingers: &[Finger],
    options: &Options,
) -> Result<GenericReport, Error> {
    generic_check_model(space, &model_fingers(space, fingers)?, options)
}

/// Checks a structure with the contact of each finger named.
pub fn generic_check_model(
    space: Space,
    fingers: &[ModelFinger],
    options: &Options,
) -> Result<GenericReport, Error> {
    generic_check_constrained(space, fingers, &[], options)
}

/// Checks a structure whose joint rates `constraints` bind (a real hand's rigid couplings):
/// Grübler's count is then `F` less one a constraint, and each random instance's closure
/// matrix has one more row a constraint.
pub fn generic_check_constrained(
    space: Space,
    fingers: &[ModelFinger],
    constraints: &[RateConstraint],
    options: &Options,
) -> Result<GenericReport, Error> {
    let plain = validate(space, fingers, constraints, options)?;
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let mut trials = Vec::with_capacity(options.trials as usize);
    let mut first_fingers = None;
    for _ in 0..options.trials {
        let (_, analysis, redraws) = draw(space, fingers, constraints, options, &mut rng)?;
        trials.push(Trial {
            total: analysis.total,
            object: analysis.object,
            internal: analysis.internal,
            redraws,
            matrix: analysis.matrix,
            projection: analysis.projection,
        });
        first_fingers.get_or_insert(analysis.fingers);
    }
    let first = trials[0];
    let consistent = trials
        .iter()
        .all(|t| (t.total, t.object, t.internal) == (first.total, first.object, first.internal));
    let grubler = mobility(space, &plain) - constraints.len() as i64;
    let agrees = consistent
        && i64::from(first.total) == grubler
        && i64::from(first.object) == grubler
        && first.internal == 0;
    let fingers_mobility = first_fingers.unwrap_or_default();
    let mut report = GenericReport {
        grubler,
        total: first.total,
        object: first.object,
        internal: first.internal,
        agrees,
        consistent,
        contacts: fingers.iter().map(|f| f.contact).collect(),
        fingers: fingers_mobility,
        redraws: trials.iter().map(|t| t.redraws).sum(),
        seed: options.seed,
        tolerance: options.tolerance,
        matrix: trials
            .iter()
            .fold(Nearest::default(), |n, t| n.worst(t.matrix)),
        projection: trials
            .iter()
            .fold(Nearest::default(), |n, t| n.worst(t.projection)),
        trials,
        reasons: Vec::new(),
    };
    report.reasons = crate::explain::reasons(space, &plain, &report);
    Ok(report)
}
