//! The hand options shared by the workspace commands: the report's symmetric hand from
//! `--base-side`, `--links`, `--grasp-radius`, or any hand from `--hand FILE`.

use handsynth_workspace::{HandError, PlanarHand, SymmetricHand};

use crate::error::{Error, Result};
use crate::options::{OptionSpec, Query, ValueKind};
use crate::values::{parse_length, parse_lengths};

/// The options of the report's symmetric hand.
pub(crate) const HAND_OPTIONS: [OptionSpec; 3] = [
    OptionSpec::new(
        "base-side",
        ValueKind::Length,
        "Side L of the base triangle (the report's symmetric hand).",
    )
    .with_example("1"),
    OptionSpec::new(
        "links",
        ValueKind::Lengths,
        "Link lengths l1,l2 of every finger (the report's symmetric hand).",
    )
    .with_example("0.6,0.4"),
    OptionSpec::new(
        "grasp-radius",
        ValueKind::Length,
        "Circumradius l3 of the grasp triangle (the report's symmetric hand).",
    )
    .with_example("0.3"),
];

/// A hand file's name (for messages and titles) and its TOML text.
#[derive(Debug, Clone, PartialEq)]
pub struct HandFile {
    /// What the file is called where it came from: a path, or an uploaded file's own name.
    pub name: String,
    /// Its text: `[[finger]]` tables of `base`, `links`, `contact`.
    pub text: String,
}

/// A planar hand: the report's symmetric one from its three dimensions, or any hand from a file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HandOptions {
    /// Side L of the base triangle.
    pub base_side: Option<f64>,
    /// Link lengths l1, l2 of every finger.
    pub links: Option<Vec<f64>>,
    /// Circumradius l3 of the grasp triangle.
    pub grasp_radius: Option<f64>,
    /// Any planar hand, from a file (not with the three above).
    pub file: Option<HandFile>,
}

impl HandOptions {
    /// The symmetric hand's options from `query`, with `file` (an uploaded hand) if given.
    pub(crate) fn from_query(query: &Query, file: Option<HandFile>) -> Result<HandOptions> {
        if file.is_some() {
            for name in ["base-side", "links", "grasp-radius"] {
                if query.has(name) {
                    return Err(Error::BadInput(format!(
                        "the argument '--hand' cannot be used with '--{name}'"
                    )));
                }
            }
        }
        Ok(HandOptions {
            base_side: query.value("base-side", parse_length)?,
            links: query.value("links", parse_lengths)?,
            grasp_radius: query.value("grasp-radius", parse_length)?,
            file,
        })
    }
}

/// The hand the options describe, and the symmetric description when it is the report's hand.
#[derive(Debug, Clone)]
pub struct ChosenHand {
    /// The hand.
    pub hand: PlanarHand,
    /// Its symmetric description, when it is the report's hand.
    pub symmetric: Option<SymmetricHand>,
    /// `symmetric hand L = 1, l1 = 0.6, …` or `hand from hand.toml`.
    pub label: String,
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
pub fn symmetric(base_side: f64, links: &[f64], grasp_radius: f64) -> Result<SymmetricHand> {
    let &[l1, l2] = links else {
        return Err(Error::BadInput(format!(
            "invalid value '{}' for '--links': expected two lengths l1,l2 (the report's hand has two links a finger; use --hand FILE for others)",
            links
                .iter()
                .map(f64::to_string)
                .collect::<Vec<_>>()
                .join(",")
        )));
    };
    let s = SymmetricHand {
        base_side,
        l1,
        l2,
        grasp_radius,
    };
    s.validate().map_err(|e| match &e {
        HandError::BadLength { field, .. } => {
            Error::BadInput(format!("invalid value for '{}': {e}", flag_of(field)))
        }
        _ => Error::BadInput(e.to_string()),
    })?;
    Ok(s)
}

/// The hand `args` describe, checked, with the flags of a bad value named.
pub fn choose(args: &HandOptions) -> Result<ChosenHand> {
    if let Some(file) = &args.file {
        let hand = PlanarHand::from_toml(&file.text)
            .map_err(|e| Error::BadInput(format!("hand file '{}': {e}", file.name)))?;
        return Ok(ChosenHand {
            hand,
            symmetric: None,
            label: format!("hand from {}", file.name),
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
        return Err(Error::BadInput(format!(
            "no hand given: expected --hand FILE, or all of --base-side, --links and --grasp-radius (missing {})",
            missing.join(", ")
        )));
    };
    let s = symmetric(l, links, l3)?;
    let hand = s.hand().map_err(|e| Error::BadInput(e.to_string()))?;
    Ok(ChosenHand {
        hand,
        symmetric: Some(s),
        label: format!(
            "the report's symmetric hand, L = {}, l1 = {}, l2 = {}, l3 = {}",
            s.base_side, s.l1, s.l2, s.grasp_radius
        ),
    })
}
