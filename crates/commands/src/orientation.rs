//! `orientation`: the orientations at which the object can be held, as exact intervals, and
//! optionally the area profile.

use handsynth_workspace::{ProfileSample, area_profile, feasible_orientations};
use serde::Serialize;

use crate::Format;
use crate::error::{Error, Result};
use crate::hand::{ChosenHand, HAND_OPTIONS, HandFile, HandOptions, REAL_FINGER_OPTIONS, choose};
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, json, markdown_text, num, tex_comment};
use crate::values::parse_count;

/// The most samples of `--profile`.
pub const MAX_PROFILE: u32 = 100_000;

/// The samples of the profile a picture draws when `--profile` does not say.
const PICTURE_SAMPLES: u32 = 360;

const ORIENTATION_OWN: [OptionSpec; 1] = [OptionSpec::new(
    "profile",
    ValueKind::Count,
    "Also give the workspace area at N orientations spread over (−180°, 180°].",
)
.with_check(|t| parse_profile(t).map(drop))
.with_example("12")];

/// `orientation`: its options.
pub const ORIENTATION: CommandSpec = CommandSpec {
    name: "orientation",
    about: "The orientations φ at which the object can be held at all, as exact intervals.",
    groups: &[&HAND_OPTIONS, &REAL_FINGER_OPTIONS, &ORIENTATION_OWN],
    takes_hand: true,
    draws: true,
    tabulates: false,
};

/// A planar hand, and how finely to sample its area against φ.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OrientationRequest {
    /// The hand.
    pub hand: HandOptions,
    /// The area at this many orientations spread over (−180°, 180°].
    pub profile: Option<u32>,
}

/// `1..=MAX_PROFILE` samples.
pub fn parse_profile(text: &str) -> Result<u32, String> {
    match parse_count(text)? {
        n if (1..=MAX_PROFILE).contains(&n) => Ok(n),
        n => Err(format!("{n} is not in 1..={MAX_PROFILE}")),
    }
}

impl OrientationRequest {
    /// The request a query describes, with an uploaded hand if any.
    pub fn from_query(query: &Query, file: Option<HandFile>) -> Result<OrientationRequest> {
        Ok(OrientationRequest {
            hand: HandOptions::from_query(query, file)?,
            profile: query.value("profile", parse_profile)?,
        })
    }
}

/// The orientations at which the object can be held.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct OrientationAnswer {
    /// The intervals, degrees.
    pub intervals_deg: Vec<[f64; 2]>,
    /// Their total length, degrees.
    pub total_deg: f64,
    /// The intervals, radians.
    pub intervals_rad: Vec<[f64; 2]>,
    /// Their total length, radians.
    pub total_rad: f64,
    /// How many candidate events were decided.
    pub events: usize,
    /// The area profile, when asked for.
    pub profile: Option<Vec<ProfileSample>>,
    #[serde(skip)]
    chosen: ChosenHand,
}

/// The orientations at which the request's hand can hold the object.
pub fn orientation(args: &OrientationRequest) -> Result<OrientationAnswer> {
    orientation_cancellable(args, &crate::Cancel::never())
}

/// [`orientation`], stopping when `cancel` is set between the orientations and the profile.
pub(crate) fn orientation_cancellable(
    args: &OrientationRequest,
    cancel: &crate::Cancel,
) -> Result<OrientationAnswer> {
    let chosen = choose(&args.hand)?;
    if let Some(n) = args.profile.filter(|n| !(1..=MAX_PROFILE).contains(n)) {
        return Err(crate::error::bad_value(
            "--profile",
            n,
            format!("{n} is not in 1..={MAX_PROFILE}"),
        ));
    }
    let set = feasible_orientations(&chosen.hand).map_err(|e| Error::BadInput(e.to_string()))?;
    cancel.check()?;
    Ok(OrientationAnswer {
        total_deg: set.total.to_degrees(),
        intervals_deg: set
            .intervals
            .iter()
            .map(|[a, b]| [a.to_degrees(), b.to_degrees()])
            .collect(),
        intervals_rad: set.intervals.clone(),
        total_rad: set.total,
        events: set.events,
        profile: args.profile.map(|n| area_profile(&chosen.hand, n)),
        chosen,
    })
}

impl OrientationAnswer {
    /// Area against φ with the feasible orientations shaded, as an SVG document: the profile
    /// asked for, or 360 samples.
    pub fn svg(&self) -> String {
        let sampled;
        let points = match &self.profile {
            Some(p) => p,
            None => {
                sampled = area_profile(&self.chosen.hand, PICTURE_SAMPLES);
                &sampled
            }
        };
        let points: Vec<(f64, f64)> = points.iter().map(|p| (p.phi_deg, p.area)).collect();
        let title = format!("Workspace area against orientation — {}", self.chosen.label);
        handsynth_render::profile_svg(&points, &self.intervals_deg, &title)
    }

    fn text(&self) -> String {
        let mut out = format!(
            "Orientations at which the object can be held\n{}\n\n",
            self.chosen.label
        );
        if self.intervals_deg.is_empty() {
            out.push_str("None: the workspace is empty at every orientation.\n");
        } else {
            let mut t = Table::new(&["from", "to", "width"]);
            for [a, b] in &self.intervals_deg {
                t.push(vec![
                    format!("{}°", num(*a, 9)),
                    format!("{}°", num(*b, 9)),
                    format!("{}°", num(b - a, 9)),
                ]);
            }
            out.push_str(&t.to_text());
            out.push_str(&format!(
                "\nTotal: {}° ({} rad), from {} candidate events\n",
                num(self.total_deg, 9),
                num(self.total_rad, 12),
                self.events
            ));
        }
        out.push_str(
            "Interval ends are circle tangencies and triple concurrencies found from closed\n\
             forms and polynomial roots, not by sampling: to 1e-12 rad where circles cross,\n\
             to about 1e-9 rad where they only touch. Annuli within the length tolerance\n\
             (1e-9 of the hand's size) of touching count as touching, as in `workspace`.\n",
        );
        if let Some(points) = &self.profile {
            out.push_str("\nArea profile:\n");
            let mut t = Table::new(&["φ", "area"]);
            for p in points {
                t.push(vec![format!("{}°", num(p.phi_deg, 6)), num(p.area, 9)]);
            }
            out.push_str(&t.to_text());
        }
        out
    }

    /// The intervals as CSV, `from_deg,to_deg,width_deg`; with a profile, one table of both in
    /// long form, `kind,from_deg,to_deg,width_deg,phi_deg,area` (`kind` is `interval` or
    /// `profile`; the cells a kind has no value for are empty).
    fn csv(&self) -> Result<String> {
        let Some(points) = &self.profile else {
            let mut table = Table::new(&["from_deg", "to_deg", "width_deg"]);
            for [a, b] in &self.intervals_deg {
                table.push(vec![a.to_string(), b.to_string(), (b - a).to_string()]);
            }
            return table.to_csv();
        };
        let mut table = Table::new(&["kind", "from_deg", "to_deg", "width_deg", "phi_deg", "area"]);
        for [a, b] in &self.intervals_deg {
            table.push(vec![
                "interval".to_owned(),
                a.to_string(),
                b.to_string(),
                (b - a).to_string(),
                String::new(),
                String::new(),
            ]);
        }
        for p in points {
            table.push(vec![
                "profile".to_owned(),
                String::new(),
                String::new(),
                String::new(),
                p.phi_deg.to_string(),
                p.area.to_string(),
            ]);
        }
        table.to_csv()
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let mut table = Table::new(&["from_deg", "to_deg", "width_deg"]);
        for [a, b] in &self.intervals_deg {
            table.push(vec![a.to_string(), b.to_string(), (b - a).to_string()]);
        }
        Ok(match format {
            Format::Json => json(self)?,
            Format::Csv => self.csv()?,
            Format::Md => format!("{}\n{}", markdown_text(&self.text()), table.to_markdown()),
            Format::Tex => format!("{}{}", tex_comment(&self.text()), table.to_tex()),
            Format::Text => self.text(),
        })
    }
}
