//! `export`: a structure as a model a simulator loads (MJCF for MuJoCo, URDF), on the generic
//! geometry of the screw-theory check of the same seed ([`handsynth_export`]). The command
//! line's and Python's own (a file, not an answer): not one of [`crate::COMMANDS`].

use handsynth_export::{Model, PlanarFingerPose};
use handsynth_screw::{ModelFinger, RateConstraint, contact_for_dof, first_generic_instance};
use handsynth_synthesis::ContactType;
use handsynth_workspace::limits::{AngleRange, FingerLimits};

use crate::error::{Error, Result, bad_value};
use crate::generic;
use crate::hand::HandOptions;
use crate::mobility::{MobilityRequest, mobility};
use crate::workspace::WorkspaceRequest;

/// A model of the structure `args` describes (as `mobility` reads it: `--joints` with
/// `--contact` or `--contact-dof`, or `--model`), and its counts.
#[derive(Debug, Clone)]
pub struct Export {
    /// The model.
    pub model: Model,
    /// Grübler's count, less one a rigid coupling: the mobility the closed model has when the
    /// structure is admissible.
    pub mobility: i64,
    /// The rigid couplings subtracted.
    pub couplings: usize,
    /// The generic check's total mobility on this very instance (none for a planar hand at
    /// its pose: the simulator's check, `tests/test_export.py`, measures it there).
    pub total: Option<u32>,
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
        Some(name) => crate::hands::rate_constraints(crate::hands::find(name)?),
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
        couplings: constraints.len(),
        total: Some(analysis.total),
    })
}

/// A planar hand (the report's symmetric one or a hand file, with its limits) holding its
/// object at the witness pose of orientation `phi_deg` (the point deepest in the workspace,
/// every finger's angles there, each in the first working mode its limits allow).
pub fn export_hand(hand: &HandOptions, phi_deg: f64) -> Result<Export> {
    let chosen = crate::choose(hand)?;
    let answer = crate::workspace(&WorkspaceRequest {
        hand: hand.clone(),
        phi: phi_deg,
        phi_range: None,
        actuated: None,
        characteristic_length: None,
    })?;
    let crate::WorkspaceAnswer::Constant(answer) = answer else {
        return Err(Error::internal("export", "a workspace over a range of φ"));
    };
    let Some(witness) = answer.witness else {
        return Err(bad_value(
            "--phi",
            phi_deg,
            "the workspace is empty at this orientation: no pose to export",
        ));
    };
    let phi = handsynth_workspace::degrees_to_radians(phi_deg);
    let [px, py] = [witness.point.x, witness.point.y];
    let planar = &chosen.hand;
    let mut fingers = Vec::with_capacity(planar.fingers.len());
    for (i, (finger, pose)) in planar.fingers.iter().zip(&witness.fingers).enumerate() {
        let limits = FingerLimits::of(planar, i + 1).map_err(|e| Error::BadInput(e.to_string()))?;
        let modes = [&pose.elbow_a_deg, &pose.elbow_b_deg];
        let mode = match pose.within_limits {
            Some([false, true]) => 1,
            _ => 0,
        };
        let degrees = modes[mode];
        if degrees.len() != finger.links.len() || finger.links.len() != 2 {
            return Err(bad_value(
                "--hand",
                format!("finger {}", i + 1),
                "export poses two-link fingers only",
            ));
        }
        let (mut t1, mut t2) = (degrees[0].to_radians(), degrees[1].to_radians());
        let within = |t: &mut f64, r: Option<AngleRange>| {
            r.map(|r| {
                *t = into_range(*t, r.start);
                (r.start, r.start + r.width)
            })
        };
        let range1 = within(&mut t1, limits.and_then(|l| l.theta1));
        let range2 = within(&mut t2, limits.and_then(|l| l.theta2));
        // ψ at the pose: the direction from the tip back to the elbow, less φ; the contact
        // hinge turns the object against the distal link, so its coordinate is ψ* − ψ.
        let contact_range = limits.and_then(|l| l.psi).map(|r| {
            let psi = into_range(t1 + t2 + std::f64::consts::PI - phi, r.start);
            (psi - (r.start + r.width), psi - r.start)
        });
        fingers.push(PlanarFingerPose {
            base: finger.base,
            links: finger.links.clone(),
            angles: vec![t1, t2],
            ranges: vec![range1, range2],
            contact_range,
        });
    }
    let name = format!(
        "handsynth {} at phi = {phi_deg} deg, the witness pose",
        chosen.label
    );
    let model = Model::planar_hand(&name, &fingers, ([px, py], phi));
    let n = fingers.len() as i64;
    let joints: i64 = fingers.iter().map(|f| f.links.len() as i64).sum();
    // Planar Grübler (Eq. 2, λ = 3) with point contacts with friction (f = 1).
    let mobility = 3 + joints - 2 * n;
    Ok(Export {
        model,
        mobility,
        couplings: 0,
        total: None,
    })
}

/// `angle` moved by whole turns to the turn starting at `start`.
fn into_range(angle: f64, start: f64) -> f64 {
    start + (angle - start).rem_euclid(std::f64::consts::TAU)
}

/// A structure on given geometry (the TOML of [`handsynth_export::geometry`], named `name` in
/// messages): Grübler's count of its joints and contacts, and the analysis of this very
/// instance (special positions included: that is what given geometry is for).
pub fn export_geometry(name: &str, text: &str) -> Result<Export> {
    let (instance, contacts) = handsynth_export::geometry::read(text)
        .map_err(|why| Error::BadInput(format!("geometry file '{name}': {why}")))?;
    let space = instance.space;
    let fingers: Vec<handsynth_synthesis::Finger> = instance
        .fingers
        .iter()
        .zip(&contacts)
        .map(|(f, c)| {
            handsynth_synthesis::Finger::new(f.joints.len() as u32, c.dof(space).unwrap_or(0))
        })
        .collect();
    let analysis = handsynth_screw::analyse(&instance, &handsynth_screw::Tolerance::default())
        .map_err(|e| Error::internal("the analysis of the given geometry", e))?;
    let label = format!("handsynth geometry from {name}, {}", space.name());
    let mut model = Model::generic(&label, &instance, &contacts, &[]);
    model.geometry = format!("the geometry given in {name}");
    Ok(Export {
        model,
        mobility: handsynth_synthesis::mobility(space, &fingers),
        couplings: 0,
        total: Some(analysis.total),
    })
}
