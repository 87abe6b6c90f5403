//! `export`: a structure as a model a simulator loads (MJCF for MuJoCo, URDF), on the generic
//! geometry of the screw-theory check of the same seed ([`handsynth_export`]). The command
//! line's and Python's own (a file, not an answer): not one of [`crate::COMMANDS`].

use handsynth_export::Model;
use handsynth_screw::{ModelFinger, RateConstraint, contact_for_dof, first_generic_instance};
use handsynth_synthesis::ContactType;

use crate::error::{Error, Result};
use crate::generic;
use crate::mobility::{MobilityRequest, mobility};

/// A model of the structure `args` describes (as `mobility` reads it: `--joints` with
/// `--contact` or `--contact-dof`, or `--model`), and its counts.
#[derive(Debug, Clone)]
pub struct Export {
    /// The model.
    pub model: Model,
    /// Grübler's count, less one a rigid coupling: the mobility the closed model has when the
    /// structure is admissible.
    pub mobility: i64,
    /// The generic check's total mobility on this very instance.
    pub total: u32,
}

/// The model of `args`' structure on the generic instance of `args.seed` (default 1).
pub fn export(args: &MobilityRequest) -> Result<Export> {
    let checked = mobility(&MobilityRequest {
        generic: false,
        trials: None,
        seed: None,
        ..args.clone()
    })?;
    let space = checked.space_kind();
    let hand = checked.model.as_ref();
    let contacts: Vec<ContactType> = match (&args.contact, hand) {
        (_, Some(_)) | (Some(_), None) => {
            let name = hand.map_or_else(
                || args.contact.clone().unwrap_or_default(),
                |h| h.contact.to_owned(),
            );
            let contact =
                ContactType::from_name(&name).map_err(|e| Error::BadInput(e.to_string()))?;
            vec![contact; checked.joints.len()]
        }
        (None, None) => checked
            .contact_dof
            .iter()
            .map(|&d| contact_for_dof(space, d))
            .collect::<std::result::Result<_, _>>()
            .map_err(|e| Error::internal("a contact for a freedom", e))?,
    };
    let fingers: Vec<ModelFinger> = checked
        .joints
        .iter()
        .zip(&contacts)
        .map(|(&joints, &contact)| ModelFinger { joints, contact })
        .collect();
    let constraints: Vec<RateConstraint> = match &args.model {
        Some(name) => crate::hands::find(name)?
            .couplings
            .iter()
            .filter_map(|c| {
                c.ratio.map(|ratio| RateConstraint {
                    from: (c.from.finger, c.from.joint),
                    to: (c.to.finger, c.to.joint),
                    ratio,
                })
            })
            .collect(),
        None => Vec::new(),
    };
    let seed = args.seed.unwrap_or(1);
    let options = generic::options(seed, 1);
    let (instance, analysis) = first_generic_instance(space, &fingers, &constraints, &options)
        .map_err(|e| Error::internal("the generic instance", e))?;
    let what = match &args.model {
        Some(name) => name.clone(),
        None => format!(
            "joints ({}), contacts {}",
            crate::table::list(&checked.joints),
            contacts
                .iter()
                .map(|c| c.name())
                .collect::<Vec<_>>()
                .join(",")
        ),
    };
    let name = format!(
        "handsynth {what}, {}, generic geometry of seed {seed}",
        space.name()
    );
    Ok(Export {
        model: Model::generic(&name, &instance, &contacts, &constraints),
        mobility: checked.mobility - constraints.len() as i64,
        total: analysis.total,
    })
}
