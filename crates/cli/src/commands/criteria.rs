//! `handsynth criteria`: the report's Eq. 24/25 ranges of l3 beside the exact ones.

use handsynth_workspace::criteria::{RangePair, compare, engine_confirms};
use serde::Serialize;

use super::hand::symmetric;
use crate::args::{CriteriaArgs, Format};
use crate::output::{Table, intervals, json, num};

/// The relative step the engine checks the exact range endpoints at.
const CONFIRM_STEP: f64 = 1e-6;

use handsynth_workspace::criteria::EQ19A_TYPO as TYPO;

#[derive(Serialize)]
struct Side<'a> {
    #[serde(flatten)]
    ranges: &'a RangePair,
    /// Whether the arc-region engine confirms every exact endpoint, 1e-6 (relative) either side.
    engine_confirms: bool,
}

pub(crate) fn run(args: &CriteriaArgs, format: Format) -> anyhow::Result<String> {
    let s = symmetric(args.base_side, &args.links, 0.0)?;
    let c = compare(s.base_side, s.l1, s.l2).map_err(|e| crate::BadInput(e.to_string()))?;
    let confirm = |phi: f64, r: &RangePair| {
        engine_confirms(s.base_side, s.l1, s.l2, phi, &r.exact, CONFIRM_STEP)
    };
    let phi0 = Side {
        ranges: &c.phi0,
        engine_confirms: confirm(0.0, &c.phi0),
    };
    let phipi = Side {
        ranges: &c.phipi,
        engine_confirms: confirm(std::f64::consts::PI, &c.phipi),
    };

    let mut table = Table::new(&[
        "phi",
        "report",
        "exact",
        "missed by the report",
        "engine confirms",
    ]);
    for (name, side, eq) in [("0", &phi0, "Eq. 24"), ("π", &phipi, "Eq. 25")] {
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
            s.base_side, s.l1, s.l2
        );
        for (title, side) in [
            ("φ = 0, the report's Eq. 24", &phi0),
            ("φ = π, the report's Eq. 25", &phipi),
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
        out.push_str(&crate::output::wrap_after("Note: ", &words, " "));
        out
    };
    Ok(match format {
        Format::Json => json(&serde_json::json!({
            "base_side": s.base_side,
            "links": [s.l1, s.l2],
            "phi0": phi0,
            "phipi": phipi,
            "typo": TYPO,
        }))?,
        Format::Csv => table.to_csv()?,
        Format::Md => format!("{}\n\n{TYPO}\n", table.to_markdown()),
        Format::Tex => format!("% {TYPO}\n{}", table.to_tex()),
        Format::Text => text(),
    })
}
