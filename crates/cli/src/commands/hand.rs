//! The hand options shared by the workspace commands: the report's symmetric hand from
//! `--base-side`, `--links`, `--grasp-radius`, or any hand from `--hand FILE`.

use handsynth_workspace::{HandError, PlanarHand, SymmetricHand};

use crate::BadInput;
use crate::args::HandArgs;

/// The hand the options describe, and the symmetric description when it is the report's hand.
pub(crate) struct ChosenHand {
    pub(crate) hand: PlanarHand,
    pub(crate) symmetric: Option<SymmetricHand>,
    /// `symmetric hand L = 1, l1 = 0.6, …` or `hand from hand.toml`.
    pub(crate) label: String,
}

/// The flag a field of the symmetric hand comes from.
fn flag_of(field: &str) -> &'static str {
    match field {
        "base side" => "--base-side",
        "l1" | "l2" => "--links",
        _ => "--grasp-radius",
    }
}

/// The report's symmetric hand from `L` and `l1,l2` (and `l3`), checked with flags named.
pub(crate) fn symmetric(
    base_side: f64,
    links: &[f64],
    grasp_radius: f64,
) -> anyhow::Result<SymmetricHand> {
    let &[l1, l2] = links else {
        return Err(BadInput(format!(
            "invalid value '{}' for '--links': expected two lengths l1,l2 (the report's hand has two links a finger; use --hand FILE for others)",
            links.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
        ))
        .into());
    };
    let s = SymmetricHand {
        base_side,
        l1,
        l2,
        grasp_radius,
    };
    s.validate().map_err(|e| match &e {
        HandError::BadLength { field, .. } => {
            BadInput(format!("invalid value for '{}': {e}", flag_of(field)))
        }
        _ => BadInput(e.to_string()),
    })?;
    Ok(s)
}

pub(crate) fn choose(args: &HandArgs) -> anyhow::Result<ChosenHand> {
    if let Some(path) = &args.hand {
        let text = std::fs::read_to_string(path)
            .map_err(|e| BadInput(format!("cannot read hand file '{}': {e}", path.display())))?;
        let hand = PlanarHand::from_toml(&text)
            .map_err(|e| BadInput(format!("hand file '{}': {e}", path.display())))?;
        return Ok(ChosenHand {
            hand,
            symmetric: None,
            label: format!("hand from {}", path.display()),
        });
    }
    let missing: Vec<&str> = [
        ("--base-side", args.base_side.is_none()),
        ("--links", args.links.is_none()),
        ("--grasp-radius", args.grasp_radius.is_none()),
    ]
    .iter()
    .filter(|(_, m)| *m)
    .map(|(f, _)| *f)
    .collect();
    let (Some(l), Some(links), Some(l3)) = (args.base_side, &args.links, args.grasp_radius) else {
        return Err(BadInput(format!(
            "no hand given: expected --hand FILE, or all of --base-side, --links and --grasp-radius (missing {})",
            missing.join(", ")
        ))
        .into());
    };
    let s = symmetric(l, links, l3)?;
    let hand = s.hand().map_err(|e| BadInput(e.to_string()))?;
    Ok(ChosenHand {
        hand,
        symmetric: Some(s),
        label: format!(
            "the report's symmetric hand, L = {}, l1 = {}, l2 = {}, l3 = {}",
            s.base_side, s.l1, s.l2, s.grasp_radius
        ),
    })
}
