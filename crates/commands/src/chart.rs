//! `chart`: the report's design charts for the symmetric hand, a picture with the numbers
//! behind it.

use handsynth_render::{ReachAxis, phi_chart_svg, reach_chart_svg};
use handsynth_workspace::criteria::{
    EQ19A_TYPO, Interval, RangePair, compare, exact_l3_ranges, l3_for_rho, report_eq20_l3_ranges,
};
use handsynth_workspace::{SymmetricHand, degrees_to_radians};
use serde::Serialize;

use crate::Format;
use crate::error::{Error, Result, bad_value};
use crate::hand::symmetric;
use crate::options::{CommandSpec, OptionSpec, Query, ValueKind};
use crate::table::{Table, intervals, json_sorted, num, ranges_csv, tex_comment, wrap_after};
use crate::values::{parse_angles, parse_length, parse_lengths};

/// The orientations of the Eq. 20 curves when `--phis` is not given, degrees.
const DEFAULT_PHIS: [f64; 5] = [0.0, 60.0, 90.0, 120.0, 180.0];

/// The most curves a reach chart draws (more are unreadable).
const MAX_PHIS: usize = 12;

/// The words `--x` takes.
const AXES: [&str; 5] = ["phi", "reach", "sum", "difference", "reach-difference"];

const CHART_OWN: [OptionSpec; 4] = [
    OptionSpec::new(
        "base-side",
        ValueKind::Length,
        "Side L of the base triangle.",
    )
    .with_example("1"),
    OptionSpec::new(
        "links",
        ValueKind::Lengths,
        "Link lengths l1,l2 of every finger (on the reach charts: the design marked).",
    )
    .with_example("1.25,0.75"),
    OptionSpec::new("x", ValueKind::Choice(&AXES), "What the x axis shows.")
        .with_check(|t| ChartAxis::parse(t).map(drop))
        .with_default("phi"),
    OptionSpec::new(
        "phis",
        ValueKind::Angles,
        "Orientations φ of the Eq. 20 curves, degrees, comma-separated (reach charts only; default 0,60,90,120,180).",
    ),
];

/// `chart`: its options.
pub const CHART: CommandSpec = CommandSpec {
    name: "chart",
    about: "Design charts: l3 against φ (the exact feasible set and the report's Eq. 20 set), or against l1 + l2 or |l1 − l2| (the report's Eq. 20 hyperbolas).",
    groups: &[&CHART_OWN],
    takes_hand: false,
    draws: true,
    tabulates: false,
};

/// The x axis of a chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ChartAxis {
    /// The orientation φ: the exact feasible set of l3 and the report's Eq. 20 set.
    #[default]
    Phi,
    /// l1 + l2: the report's Eq. 20a curves.
    Reach,
    /// |l1 − l2|: the report's Eq. 20b curves.
    Difference,
}

impl ChartAxis {
    /// The axis a word names (`sum` is `reach`, `reach-difference` is `difference`).
    pub fn parse(text: &str) -> Result<ChartAxis, String> {
        match text {
            "phi" => Ok(ChartAxis::Phi),
            "reach" | "sum" => Ok(ChartAxis::Reach),
            "difference" | "reach-difference" => Ok(ChartAxis::Difference),
            // (The aliases unsaid, as the command line's help leaves them.)
            other => Err(format!(
                "'{other}' is not known: expected one of phi, reach, difference"
            )),
        }
    }

    /// Its name in JSON.
    fn name(self) -> &'static str {
        match self {
            ChartAxis::Phi => "phi",
            ChartAxis::Reach => "reach",
            ChartAxis::Difference => "difference",
        }
    }
}

/// A chart of the report's symmetric hand.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartRequest {
    /// Side L of the base triangle.
    pub base_side: f64,
    /// Link lengths l1, l2 of every finger.
    pub links: Vec<f64>,
    /// What the x axis shows.
    pub x: ChartAxis,
    /// Orientations of the Eq. 20 curves, degrees (reach charts only).
    pub phis: Option<Vec<f64>>,
}

impl ChartRequest {
    /// The request a query describes.
    pub fn from_query(query: &Query) -> Result<ChartRequest> {
        query.require(&["base-side", "links"])?;
        Ok(ChartRequest {
            base_side: query.required("base-side", parse_length)?,
            links: query.required("links", parse_lengths)?,
            x: query.value_or("x", ChartAxis::parse)?,
            phis: query.value("phis", parse_angles)?,
        })
    }
}

/// One file a caller wrote of the picture.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct Written {
    /// `svg` or `png`.
    pub format: &'static str,
    /// Where.
    pub path: String,
    /// Width and height, pixels.
    pub size_px: [u32; 2],
}

/// One Eq. 20 curve of a reach chart and what the design line tells about it.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct Curve {
    /// Its orientation, degrees.
    pub phi_deg: f64,
    /// The `l3 ≥ 0` where the design's `l1 + l2` (or `|l1 − l2|`) meets the curve.
    pub design_meets_at_l3: Vec<f64>,
    /// The `l3` ranges the report's Eq. 20 (a and b) accepts for the design at this φ.
    #[schema(value_type = Vec<[f64; 2]>)]
    pub report_eq20: Vec<Interval>,
    /// The exact `l3` ranges for the design at this φ.
    #[schema(value_type = Vec<[f64; 2]>)]
    pub exact: Vec<Interval>,
}

/// A chart: the numbers behind it, and the picture ([`ChartAnswer::svg`]). Its JSON keys are
/// in alphabetical order, as they have always been.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ChartAnswer {
    /// `phi`, `reach` or `difference`.
    pub chart: &'static str,
    /// Side L of the base triangle.
    pub base_side: f64,
    /// l1, l2.
    pub links: [f64; 2],
    /// The φ chart: the ranges at φ = 0 (Eq. 24).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi0: Option<RangePair>,
    /// The φ chart: the ranges at φ = π (Eq. 25).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phipi: Option<RangePair>,
    /// A reach chart: what its x axis is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x_axis: Option<&'static str>,
    /// A reach chart: the design's value on the x axis.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design_x: Option<f64>,
    /// A reach chart: its curves.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curves: Option<Vec<Curve>>,
    /// The files the caller wrote of the picture ([`ChartAnswer::wrote`]).
    pub files: Vec<Written>,
    #[serde(skip)]
    hand: SymmetricHand,
    #[serde(skip)]
    axis: ChartAxis,
    #[serde(skip)]
    phis_deg: Vec<f64>,
}

fn degrees(list: &[f64]) -> String {
    list.iter()
        .map(|d| num(*d, 3))
        .collect::<Vec<_>>()
        .join(",")
}

/// `Written: a.svg (SVG, 960 × 640 px)`, one file a line.
fn written_text(files: &[Written]) -> String {
    let mut out = String::new();
    for (i, f) in files.iter().enumerate() {
        out.push_str(&format!(
            "{}{} ({}, {} × {} px)\n",
            if i == 0 { "Written: " } else { "         " },
            f.path,
            f.format.to_uppercase(),
            f.size_px[0],
            f.size_px[1]
        ));
    }
    out
}

/// `text` wrapped at the text width, every line indented by two spaces.
fn paragraph(text: &str) -> String {
    let words: Vec<String> = text.split(' ').map(str::to_owned).collect();
    wrap_after("  ", &words, " ")
}

fn reach_axis(x: ChartAxis) -> ReachAxis {
    match x {
        ChartAxis::Difference => ReachAxis::Difference,
        _ => ReachAxis::Sum,
    }
}

/// The chart a request asks for.
pub fn chart(args: &ChartRequest) -> Result<ChartAnswer> {
    let s = symmetric(args.base_side, &args.links, 0.0)?;
    if let (ChartAxis::Phi, Some(phis)) = (args.x, &args.phis) {
        return Err(bad_value(
            "--phis",
            degrees(phis),
            "the Eq. 20 curve family belongs to --x reach and --x difference; the φ chart covers every φ",
        ));
    }
    if let Some(phis) = args.phis.as_ref().filter(|p| p.len() > MAX_PHIS) {
        return Err(bad_value(
            "--phis",
            degrees(phis),
            format!(
                "expected at most {MAX_PHIS} orientations (got {}): more curves are unreadable",
                phis.len()
            ),
        ));
    }
    let phis_deg: Vec<f64> = args.phis.clone().unwrap_or_else(|| DEFAULT_PHIS.to_vec());
    let mut answer = ChartAnswer {
        chart: args.x.name(),
        base_side: s.base_side,
        links: [s.l1, s.l2],
        phi0: None,
        phipi: None,
        x_axis: None,
        design_x: None,
        curves: None,
        files: Vec::new(),
        hand: s,
        axis: args.x,
        phis_deg,
    };
    match args.x {
        ChartAxis::Phi => {
            let c = compare(s.base_side, s.l1, s.l2).map_err(|e| Error::BadInput(e.to_string()))?;
            answer.phi0 = Some(c.phi0);
            answer.phipi = Some(c.phipi);
        }
        ChartAxis::Reach | ChartAxis::Difference => {
            let axis = reach_axis(args.x);
            let x = answer.reach_x().0;
            let curves = answer
                .phis_deg
                .iter()
                .map(|&deg| {
                    let phi = degrees_to_radians(deg);
                    Curve {
                        phi_deg: deg,
                        design_meets_at_l3: l3_for_rho(s.base_side, phi, &[[x, x]])
                            .iter()
                            .flat_map(|&[a, b]| if a == b { vec![a] } else { vec![a, b] })
                            .collect(),
                        report_eq20: report_eq20_l3_ranges(s.base_side, s.l1, s.l2, phi),
                        exact: exact_l3_ranges(s.base_side, s.l1, s.l2, phi),
                    }
                })
                .collect();
            answer.x_axis = Some(axis.label());
            answer.design_x = Some(x);
            answer.curves = Some(curves);
        }
    }
    Ok(answer)
}

impl ChartAnswer {
    /// `the report's symmetric hand, L = 1, l1 = 0.6, l2 = 0.4`.
    fn design(&self) -> String {
        let s = &self.hand;
        format!(
            "the report's symmetric hand, L = {}, l1 = {}, l2 = {}",
            num(s.base_side, 6),
            num(s.l1, 6),
            num(s.l2, 6)
        )
    }

    /// A reach chart's design value on its axis, the other radius and its name.
    fn reach_x(&self) -> (f64, f64, &'static str) {
        let s = &self.hand;
        match reach_axis(self.axis) {
            ReachAxis::Sum => (s.l1 + s.l2, (s.l1 - s.l2).abs(), "|l1 − l2|"),
            ReachAxis::Difference => ((s.l1 - s.l2).abs(), s.l1 + s.l2, "l1 + l2"),
        }
    }

    /// The chart as an SVG document.
    pub fn svg(&self) -> String {
        let s = &self.hand;
        match self.axis {
            ChartAxis::Phi => {
                let title = format!("l3 against φ — {}", self.design());
                phi_chart_svg(s.base_side, s.l1, s.l2, &title)
            }
            ChartAxis::Reach | ChartAxis::Difference => {
                let axis = reach_axis(self.axis);
                let title = format!(
                    "l3 against {} — the report's {} curves, L = {}",
                    axis.label(),
                    axis.equation(),
                    num(s.base_side, 6)
                );
                let phis: Vec<f64> = self
                    .phis_deg
                    .iter()
                    .map(|&d| degrees_to_radians(d))
                    .collect();
                reach_chart_svg(s.base_side, &phis, axis, Some([s.l1, s.l2]), &title)
            }
        }
    }

    /// The chart's size in pixels as SVG.
    pub fn svg_size_px(&self) -> [u32; 2] {
        handsynth_render::chart::SIZE_PX
    }

    /// Records a file the caller wrote of the picture, for the text and JSON.
    pub fn wrote(&mut self, file: Written) {
        self.files.push(file);
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        if format == Format::Json {
            return json_sorted(self);
        }
        let files = &self.files;
        let (table, text) = match self.axis {
            ChartAxis::Phi => self.phi_text(),
            ChartAxis::Reach | ChartAxis::Difference => self.reach_text(),
        };
        Ok(match format {
            Format::Json | Format::Text => text,
            Format::Csv => self.csv()?,
            Format::Md => format!("{}{}", written_text(files), table.to_markdown()),
            Format::Tex => format!("{}{}", tex_comment(&written_text(files)), table.to_tex()),
        })
    }

    /// The numbers behind the chart as CSV, one interval a row: the φ chart's
    /// [`ranges_csv`]; a reach chart's `phi_deg,kind,lo,hi` with `kind` `report_eq20`, `exact`
    /// or `design_meets` (where the design line meets the curve: `lo = hi`).
    fn csv(&self) -> Result<String> {
        if let (Some(phi0), Some(phipi)) = (&self.phi0, &self.phipi) {
            return ranges_csv(&[(0.0, phi0, Vec::new()), (180.0, phipi, Vec::new())], &[]);
        }
        let mut t = Table::new(&["phi_deg", "kind", "lo", "hi"]);
        for c in self.curves.as_deref().unwrap_or_default() {
            let phi = c.phi_deg.to_string();
            let meets = c.design_meets_at_l3.iter().map(|&v| [v, v]);
            let rows = c
                .report_eq20
                .iter()
                .map(|i| ("report_eq20", *i))
                .chain(c.exact.iter().map(|i| ("exact", *i)))
                .chain(meets.map(|i| ("design_meets", i)));
            for (kind, [lo, hi]) in rows {
                t.push(vec![
                    phi.clone(),
                    kind.to_owned(),
                    lo.to_string(),
                    hi.to_string(),
                ]);
            }
        }
        t.to_csv()
    }

    /// The φ chart's table and text.
    fn phi_text(&self) -> (Table, String) {
        let (Some(phi0), Some(phipi)) = (&self.phi0, &self.phipi) else {
            return (Table::default(), String::new());
        };
        let files = &self.files;
        let design = self.design();
        let mut table = Table::new(&["phi", "report", "exact", "missed by the report"]);
        for (name, side, eq) in [("0", phi0, "Eq. 24"), ("π", phipi, "Eq. 25")] {
            table.push(vec![
                format!("{name} ({eq})"),
                intervals(&side.seed, 6),
                intervals(&side.exact, 6),
                intervals(&side.missed_by_seed, 6),
            ]);
        }
        let text = {
            let mut out =
                "Chart of the grasp radius l3 against the orientation φ (−180° to 180°)\n"
                    .to_owned();
            out.push_str(&paragraph(&format!(
                "for {design}. Filled: the exact (φ, l3) with a non-empty workspace (closed \
             form); hatched: the report's Eq. 20 set (the circumcentre of C1C2C3 in every \
             annulus); dashed red: what the exact set has beyond the report's."
            )));
            out.push_str(&written_text(files));
            out.push('\n');
            for (head, side) in [
                ("φ = 0, the report's Eq. 24", phi0),
                ("φ = π, the report's Eq. 25", phipi),
            ] {
                out.push_str(&format!("{head}\n"));
                out.push_str(&format!("  report: {}\n", intervals(&side.seed, 6)));
                out.push_str(&format!("  exact:  {}\n", intervals(&side.exact, 6)));
                out.push_str(&format!(
                    "  designs the report misses: {}\n",
                    intervals(&side.missed_by_seed, 6)
                ));
            }
            let words: Vec<String> = EQ19A_TYPO.split(' ').map(str::to_owned).collect();
            out.push_str(&wrap_after("Note: ", &words, " "));
            out
        };
        (table, text)
    }

    /// A reach chart's table and text.
    fn reach_text(&self) -> (Table, String) {
        let files = &self.files;
        let design = self.design();
        let axis = reach_axis(self.axis);
        let (x, other, other_name) = self.reach_x();
        let curves = self.curves.as_deref().unwrap_or_default();
        let phis_deg = &self.phis_deg;
        let mut table = Table::new(&[
            "phi",
            "design line meets the curve at l3",
            "report's Eq. 20",
            "exact",
        ]);
        for c in curves {
            table.push(vec![
                format!("{}°", num(c.phi_deg, 3)),
                if c.design_meets_at_l3.is_empty() {
                    "never".to_owned()
                } else {
                    c.design_meets_at_l3
                        .iter()
                        .map(|v| num(*v, 6))
                        .collect::<Vec<_>>()
                        .join(", ")
                },
                intervals(&c.report_eq20, 6),
                intervals(&c.exact, 6),
            ]);
        }
        let equation = match axis {
            ReachAxis::Sum => "(l1 + l2)² = l3² + L²/3 − (2/√3)·l3·L·cos φ",
            ReachAxis::Difference => "(l1 − l2)² = l3² + L²/3 − (2/√3)·l3·L·cos φ",
        };
        let listed: Vec<String> = phis_deg
            .iter()
            .map(|d| format!("{}°", num(*d, 3)))
            .collect();
        let text = {
            let mut out = format!(
                "Chart of the grasp radius l3 against {label}: the report's {eq} curves\n",
                label = axis.label(),
                eq = axis.equation(),
            );
            out.push_str(&paragraph(&format!(
                "{equation} for φ = {phis}; hatched: where {eq} holds at φ = 0; marked: the design \
             {label} = {x} ({design}) and, at φ = 0, the exact limit for its {other_name} = \
             {other} (filled: what the exact answer admits where Eq. 20b fails).",
                label = axis.label(),
                eq = axis.equation(),
                phis = listed.join(", "),
                x = num(x, 6),
                other = num(other, 6),
            )));
            out.push_str(&written_text(files));
            out.push_str(
                "\nThe design's l3 ranges, the report's Eq. 20 (a and b) beside the exact ones:\n",
            );
            for c in curves {
                let meets = if c.design_meets_at_l3.is_empty() {
                    "never meets the curve".to_owned()
                } else {
                    format!(
                        "meets the curve at l3 = {}",
                        c.design_meets_at_l3
                            .iter()
                            .map(|v| num(*v, 6))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                };
                out.push_str(&format!(
                    "\nφ = {}°: the design line {meets}\n",
                    num(c.phi_deg, 3)
                ));
                out.push_str(&format!("  report: {}\n", intervals(&c.report_eq20, 6)));
                out.push_str(&format!("  exact:  {}\n", intervals(&c.exact, 6)));
            }
            out
        };
        (table, text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_parse_with_their_aliases() {
        assert_eq!(ChartAxis::parse("sum"), Ok(ChartAxis::Reach));
        assert_eq!(
            ChartAxis::parse("reach-difference"),
            Ok(ChartAxis::Difference)
        );
        assert!(ChartAxis::parse("y").is_err());
    }
}
