//! `criteria`: the report's Eq. 24/25 ranges of l3 beside the exact ones.

use handsynth_workspace::criteria::{RangePair, compare, engine_confirms};
use serde::Serialize;

use crate::Format;
use crate::error::Result;
use crate::hand::symmetric;
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, intervals, json_sorted, num, ranges_csv, wrap_after};
use crate::values::{parse_length, parse_lengths};

/// The relative step the engine checks the exact range endpoints at.
const CONFIRM_STEP: f64 = 1e-6;

use handsynth_workspace::criteria::EQ19A_TYPO as TYPO;

const CRITERIA_OWN: [OptionSpec; 2] = [
    OptionSpec::new(
        "base-side",
        ValueKind::Length,
        "Side L of the base triangle.",
    )
    .with_example("1"),
    OptionSpec::new(
        "links",
        ValueKind::Lengths,
        "Link lengths l1,l2 of every finger.",
    )
    .with_example("0.6,0.4"),
];

/// `criteria`: its options.
pub const CRITERIA: CommandSpec = CommandSpec {
    name: "criteria",
    about: "The report's Eq. 24/25 ranges of the grasp radius l3 beside the exact ones.",
    groups: &[&CRITERIA_OWN],
    takes_hand: false,
    draws: false,
    tabulates: false,
};

/// The report's symmetric hand without its grasp radius.
#[derive(Debug, Clone, PartialEq)]
pub struct CriteriaRequest {
    /// Side L of the base triangle.
    pub base_side: f64,
    /// Link lengths l1, l2 of every finger.
    pub links: Vec<f64>,
}

impl CriteriaRequest {
    /// The request a query describes.
    pub fn from_query(query: &Query) -> Result<CriteriaRequest> {
        query.require(&["base-side", "links"])?;
        Ok(CriteriaRequest {
            base_side: query.required("base-side", parse_length)?,
            links: query.required("links", parse_lengths)?,
        })
    }
}

/// One orientation's ranges.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
#[schema(as = CriteriaSide)]
pub struct Side {
    /// The report's, the exact, and their differences.
    #[serde(flatten)]
    pub ranges: RangePair,
    /// Whether the arc-region engine confirms every exact endpoint, 1e-6 (relative) either side.
    pub engine_confirms: bool,
}

/// The ranges of `l3` at φ = 0 and φ = π. Its JSON keys are in alphabetical order, as they
/// have always been.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct CriteriaAnswer {
    /// Side L of the base triangle.
    pub base_side: f64,
    /// l1, l2.
    pub links: [f64; 2],
    /// At φ = 0 (the report's Eq. 24).
    pub phi0: Side,
    /// At φ = π (the report's Eq. 25).
    pub phipi: Side,
    /// The report's Eq. 19a typo, in words.
    pub typo: &'static str,
}

/// The report's Eq. 24/25 ranges of `l3` beside the exact ones.
pub fn criteria(args: &CriteriaRequest) -> Result<CriteriaAnswer> {
    let s = symmetric(args.base_side, &args.links, 0.0)?;
    let c = compare(s.base_side, s.l1, s.l2).map_err(|e| crate::Error::BadInput(e.to_string()))?;
    let confirm = |phi: f64, r: &RangePair| {
        engine_confirms(s.base_side, s.l1, s.l2, phi, &r.exact, CONFIRM_STEP)
    };
    let phi0 = Side {
        engine_confirms: confirm(0.0, &c.phi0),
        ranges: c.phi0,
    };
    let phipi = Side {
        engine_confirms: confirm(std::f64::consts::PI, &c.phipi),
        ranges: c.phipi,
    };
    Ok(CriteriaAnswer {
        base_side: s.base_side,
        links: [s.l1, s.l2],
        phi0,
        phipi,
        typo: TYPO,
    })
}

impl CriteriaAnswer {
    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let (phi0, phipi) = (&self.phi0, &self.phipi);
        let [l1, l2] = self.links;
        let mut table = Table::new(&[
            "phi",
            "report",
            "exact",
            "missed by the report",
            "engine confirms",
        ]);
        for (name, side, eq) in [("0", phi0, "Eq. 24"), ("π", phipi, "Eq. 25")] {
            table.push(vec![
                format!("{name} ({eq})"),
                intervals(&side.ranges.seed, 6),
                intervals(&side.ranges.exact, 6),
                intervals(&side.ranges.missed_by_seed, 6),
                if side.engine_confirms { "yes" } else { "NO" }.to_owned(),
            ]);
        }
        let text = || {
            let mut out = format!(
                "Ranges of the grasp radius l3 ≥ 0 with a non-empty workspace\n\
             the report's symmetric hand, L = {}, l1 = {}, l2 = {}\n\n",
                self.base_side, l1, l2
            );
            for (title, side) in [
                ("φ = 0, the report's Eq. 24", phi0),
                ("φ = π, the report's Eq. 25", phipi),
            ] {
                out.push_str(&format!("{title}\n"));
                out.push_str(&format!("  report: {}\n", intervals(&side.ranges.seed, 6)));
                out.push_str(&format!("  exact:  {}\n", intervals(&side.ranges.exact, 6)));
                out.push_str(&format!(
                    "  designs the report misses: {}\n",
                    intervals(&side.ranges.missed_by_seed, 6)
                ));
                if !side.ranges.wrongly_admitted_by_seed.is_empty() {
                    out.push_str(&format!(
                        "  designs the report wrongly admits: {}\n",
                        intervals(&side.ranges.wrongly_admitted_by_seed, 6)
                    ));
                }
                out.push_str(&format!(
                    "  arc-region engine, {} either side of each exact endpoint: {}\n\n",
                    num(CONFIRM_STEP, 9),
                    if side.engine_confirms {
                        "agrees"
                    } else {
                        "DISAGREES"
                    }
                ));
            }
            out.push_str(
                "The exact ranges are the closed form of the symmetric hand (see the\n\
             library docs, handsynth_workspace::criteria); the report's are its\n\
             sufficient test that the circumcentre of C1C2C3 lies in every annulus.\n",
            );
            let words: Vec<String> = TYPO.split(' ').map(str::to_owned).collect();
            out.push_str(&wrap_after("Note: ", &words, " "));
            out
        };
        Ok(match format {
            Format::Json => json_sorted(self)?,
            Format::Csv => ranges_csv(
                &[
                    (0.0, &phi0.ranges, vec![phi0.engine_confirms.to_string()]),
                    (
                        180.0,
                        &phipi.ranges,
                        vec![phipi.engine_confirms.to_string()],
                    ),
                ],
                &["engine_confirms"],
            )?,
            Format::Md => format!("{}\n\n{TYPO}\n", table.to_markdown()),
            Format::Tex => format!("% {TYPO}\n{}", table.to_tex()),
            Format::Text => text(),
        })
    }
}
