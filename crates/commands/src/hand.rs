//! The hand options shared by the workspace commands: the report's symmetric hand from
//! `--base-side`, `--links`, `--grasp-radius`, or any hand from `--hand FILE`.

use handsynth_workspace::{HandError, PlanarHand, SymmetricHand, SymmetricLimits};

use crate::error::{Error, Result};
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::values::{
    parse_angle_range, parse_angle_ranges, parse_choice, parse_length, parse_lengths,
};

/// The shapes `--object` names.
pub const OBJECTS: [&str; 1] = ["triangle"];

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

/// The options that make the report's symmetric hand real: its limits and its object.
pub(crate) const REAL_FINGER_OPTIONS: [OptionSpec; 3] = [
    OptionSpec::new(
        "joint-limits",
        ValueKind::AngleRanges,
        "Joint limits A..B,C..D of θ1 (proximal, absolute) and θ2 (elbow), degrees, in finger 1's frame; finger i's θ1 limits turn by (i − 1)·120° (the report's symmetric hand).",
    ),
    OptionSpec::new(
        "contact-limits",
        ValueKind::AngleRange,
        "Contact joint limit A..B of ψ (the distal link's direction from the contact, object frame), degrees, in finger 1's frame; turned by (i − 1)·120° for finger i (the report's symmetric hand).",
    ),
    OptionSpec::new(
        "object",
        ValueKind::Choice(&OBJECTS),
        "The object's shape (the report's symmetric hand): triangle, the grasp triangle; the distal links may not enter it.",
    ),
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
    /// Joint limits θ1, θ2 of finger 1, degrees (turned for the others).
    pub joint_limits: Option<Vec<(f64, f64)>>,
    /// Contact limit ψ of finger 1, degrees (turned for the others).
    pub contact_limits: Option<(f64, f64)>,
    /// The object's shape, one of [`OBJECTS`].
    pub object: Option<String>,
    /// Any planar hand, from a file (not with the options above).
    pub file: Option<HandFile>,
}

impl HandOptions {
    /// The symmetric hand's options from `query`, with `file` (an uploaded hand) if given.
    pub(crate) fn from_query(query: &Query, file: Option<HandFile>) -> Result<HandOptions> {
        if file.is_some() {
            for name in [
                "base-side",
                "links",
                "grasp-radius",
                "joint-limits",
                "contact-limits",
                "object",
            ] {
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
            joint_limits: query.value("joint-limits", parse_angle_ranges)?,
            contact_limits: query.value("contact-limits", parse_angle_range)?,
            object: query.value("object", |t| parse_choice(t, &OBJECTS))?,
            file,
        })
    }
}

/// The options of a hand alone: those of the command line's `report` (and Python's
/// `handsynth.report`) that the command layer parses. Not one of [`crate::COMMANDS`]: the report
/// is a document in a folder, not an answer.
pub const HAND_ONLY: CommandSpec = CommandSpec {
    name: "report",
    about: "The research report reproduced section by section for a hand.",
    groups: &[&HAND_OPTIONS, &REAL_FINGER_OPTIONS],
    takes_hand: true,
    draws: false,
    tabulates: false,
};

impl HandOptions {
    /// The hand `pairs` describe (options of [`HAND_ONLY`]), with `file` if given, checked as a
    /// command's options are.
    pub fn from_pairs(pairs: &[(String, String)], file: Option<HandFile>) -> Result<HandOptions> {
        HandOptions::from_query(&Query::new(&HAND_ONLY, pairs)?, file)
    }

    /// With the symmetric hand `dimensions` where a dimension is not given (a hand file
    /// needs none).
    pub fn or_dimensions(self, dimensions: &SymmetricHand) -> HandOptions {
        if self.file.is_some() {
            return self;
        }
        HandOptions {
            base_side: self.base_side.or(Some(dimensions.base_side)),
            links: self
                .links
                .or_else(|| Some(vec![dimensions.l1, dimensions.l2])),
            grasp_radius: self.grasp_radius.or(Some(dimensions.grasp_radius)),
            ..self
        }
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
    let mut hand = s.hand().map_err(|e| Error::BadInput(e.to_string()))?;
    let mut label = format!(
        "the report's symmetric hand, L = {}, l1 = {}, l2 = {}, l3 = {}",
        s.base_side, s.l1, s.l2, s.grasp_radius
    );
    let real = real_fingers(&mut hand, args, l3)?;
    if !real.is_empty() {
        label.push_str(&format!(", {real}"));
    }
    Ok(ChosenHand {
        hand,
        // The report's criterion is about fingers that turn freely.
        symmetric: real.is_empty().then_some(s),
        label,
    })
}

/// Applies the symmetric hand's `--joint-limits`, `--contact-limits` and `--object` to `hand`
/// (finger `i`'s frame turned by `(i − 1)·120°`: θ1 and ψ turn with it, θ2 does not), checks
/// the result, and says what was applied, for the label ("" if nothing).
fn real_fingers(hand: &mut PlanarHand, args: &HandOptions, l3: f64) -> Result<String> {
    let (real, said) = symmetric_limits(
        args.joint_limits.as_deref(),
        args.contact_limits,
        args.object.as_deref(),
        l3,
    )?;
    if !real.is_none() {
        *hand = real
            .apply(hand.clone())
            .map_err(|e| Error::BadInput(format!("with {said}: {e}")))?;
    }
    Ok(said)
}

/// The symmetric hand's `--joint-limits`, `--contact-limits` and `--object` (for a grasp
/// radius `l3`), checked as flags, and what they say, for labels ("" if nothing).
pub(crate) fn symmetric_limits(
    joint_limits: Option<&[(f64, f64)]>,
    contact_limits: Option<(f64, f64)>,
    object: Option<&str>,
    l3: f64,
) -> Result<(SymmetricLimits, String)> {
    let show = |r: &[(f64, f64)]| {
        r.iter()
            .map(|(a, b)| format!("{a}..{b}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    let wide = |flag: &str, r: &[(f64, f64)]| {
        r.iter().any(|(a, b)| b - a > 360.0).then(|| {
            Error::BadInput(format!(
                "invalid value '{}' for '--{flag}': expected ranges at most 360° wide",
                show(r)
            ))
        })
    };
    let mut said = Vec::new();
    let mut real = SymmetricLimits::default();
    if let Some(limits) = joint_limits {
        let &[t1, t2] = limits else {
            return Err(Error::BadInput(format!(
                "invalid value '{}' for '--joint-limits': expected two ranges θ1,θ2 (A..B,C..D), one per joint of the report's two-link fingers",
                show(limits)
            )));
        };
        if let Some(e) = wide("joint-limits", limits) {
            return Err(e);
        }
        real.joints = Some([[t1.0, t1.1], [t2.0, t2.1]]);
        said.push(format!(
            "joint limits θ1 {}..{}°, θ2 {}..{}°",
            t1.0, t1.1, t2.0, t2.1
        ));
    }
    if let Some(c) = contact_limits {
        if let Some(e) = wide("contact-limits", &[c]) {
            return Err(e);
        }
        real.contact = Some([c.0, c.1]);
        said.push(format!("contact limits ψ {}..{}°", c.0, c.1));
    }
    if let Some(object) = object {
        // The only shape: the grasp triangle, through the three contacts.
        if l3 <= 0.0 {
            return Err(Error::BadInput(format!(
                "invalid value '{object}' for '--object': the grasp triangle needs --grasp-radius above 0 (it is the triangle's circumradius)"
            )));
        }
        real.triangle = true;
        said.push("object the grasp triangle".to_owned());
    }
    Ok((real, said.join(", ")))
}
