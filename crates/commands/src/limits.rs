//! The options shared by the commands that judge admissibility (`mobility`, `synthesize`):
//! the ranges of mobility and fingers, the joints a finger may have, space or plane.

use handsynth_synthesis::{ContactType, IntRange, Limits, Space, enumerate};

use crate::error::{Result, bad_value};
use crate::options::{OptionSpec, Query, ValueKind};
use crate::values::{parse_count, parse_range};

/// The options of [`LimitOptions`].
pub(crate) const LIMIT_OPTIONS: [OptionSpec; 5] = [
    OptionSpec::new(
        "mobility",
        ValueKind::Range,
        "Admissible total mobility F: N or A..B (the report's Eq. 3: 3..6).",
    )
    .with_default("3..6"),
    OptionSpec::new(
        "fingers",
        ValueKind::Range,
        "Admissible number of fingers n: N or A..B (the report's Eq. 4: 3..6).",
    )
    .with_default("3..6"),
    OptionSpec::new(
        "min-joints",
        ValueKind::Count,
        "Fewest joints a finger may have.",
    )
    .with_default("1"),
    OptionSpec::new(
        "max-joints",
        ValueKind::Count,
        "Most joints a finger may have (no bound by default).",
    ),
    OptionSpec::new(
        "planar",
        ValueKind::Flag,
        "Planar hand (λ = 3) instead of spatial (λ = 6).",
    ),
];

/// The bounds of an admissibility question.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LimitOptions {
    /// Admissible total mobility F.
    pub mobility: IntRange,
    /// Admissible number of fingers n.
    pub fingers: IntRange,
    /// Fewest joints a finger may have.
    pub min_joints: u32,
    /// Most joints a finger may have.
    pub max_joints: Option<u32>,
    /// Planar (λ = 3) instead of spatial (λ = 6).
    pub planar: bool,
}

impl Default for LimitOptions {
    /// The report's: F and n from 3 to 6, at least one joint a finger, in space.
    fn default() -> LimitOptions {
        let report = Limits::default();
        LimitOptions {
            mobility: report.mobility,
            fingers: report.fingers,
            min_joints: report.min_joints,
            max_joints: report.max_joints,
            planar: false,
        }
    }
}

impl LimitOptions {
    pub(crate) fn from_query(query: &Query) -> Result<LimitOptions> {
        Ok(LimitOptions {
            mobility: query.value_or("mobility", parse_range)?,
            fingers: query.value_or("fingers", parse_range)?,
            min_joints: query.value_or("min-joints", parse_count)?,
            max_joints: query.value("max-joints", parse_count)?,
            planar: query.flag("planar")?,
        })
    }
}

pub(crate) fn space(planar: bool) -> Space {
    if planar {
        Space::Planar
    } else {
        Space::Spatial
    }
}

/// The limits of `--mobility`, `--fingers`, `--min-joints`, `--max-joints`, each checked with
/// its flag named.
pub(crate) fn limits(args: &LimitOptions) -> Result<Limits> {
    if args.fingers.min() == 0 {
        return Err(bad_value(
            "--fingers",
            args.fingers,
            "a hand needs at least one finger",
        ));
    }
    if args.fingers.max() > enumerate::MAX_FINGERS {
        return Err(bad_value(
            "--fingers",
            args.fingers,
            format!("expected at most {} fingers", enumerate::MAX_FINGERS),
        ));
    }
    if args.mobility.max() > enumerate::MAX_MOBILITY {
        return Err(bad_value(
            "--mobility",
            args.mobility,
            format!("expected a mobility of at most {}", enumerate::MAX_MOBILITY),
        ));
    }
    for (flag, value) in [
        ("--min-joints", Some(args.min_joints)),
        ("--max-joints", args.max_joints),
    ] {
        if let Some(v) = value.filter(|&v| v > enumerate::MAX_JOINTS) {
            return Err(bad_value(
                flag,
                v,
                format!("expected at most {} joints", enumerate::MAX_JOINTS),
            ));
        }
    }
    if let Some(max) = args.max_joints.filter(|&m| m < args.min_joints) {
        return Err(bad_value(
            "--max-joints",
            max,
            format!("expected at least --min-joints ({})", args.min_joints),
        ));
    }
    Ok(Limits {
        mobility: args.mobility,
        fingers: args.fingers,
        min_joints: args.min_joints,
        max_joints: args.max_joints,
    })
}

/// The freedoms `--contact NAME` leaves in `space`.
pub(crate) fn contact_dof(name: &str, space: Space) -> Result<u32> {
    let contact = ContactType::from_name(name).map_err(|e| bad_value("--contact", name, e))?;
    contact.dof(space).map_err(|e| {
        let planar: Vec<&str> = ContactType::ALL
            .iter()
            .filter(|c| c.planar_dof().is_some())
            .map(|c| c.name())
            .collect();
        bad_value(
            "--contact",
            name,
            format!("{e}; drop --planar, or choose one of {}", planar.join(", ")),
        )
    })
}
