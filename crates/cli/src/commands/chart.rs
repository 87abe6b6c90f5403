//! `handsynth chart`: the report's design charts for the symmetric hand, as SVG or PNG, with
//! the numbers behind them on stdout.

use std::path::Path;

use handsynth_render::{ReachAxis, phi_chart_svg, reach_chart_svg, svg_to_png};
use handsynth_workspace::criteria::{
    EQ19A_TYPO, Interval, compare, exact_l3_ranges, l3_for_rho, report_eq20_l3_ranges,
};
use serde::Serialize;

use super::hand::symmetric;
use crate::args::{ChartArgs, ChartAxis, Format};
use crate::output::{Table, check_writable, intervals, json, num, write_atomically};
use crate::{BadInput, bad_value};

/// The orientations of the Eq. 20 curves when `--phis` is not given, degrees.
const DEFAULT_PHIS: [f64; 5] = [0.0, 60.0, 90.0, 120.0, 180.0];

/// The most curves a reach chart draws (more are unreadable).
const MAX_PHIS: usize = 12;

/// One file written.
#[derive(Serialize)]
struct Written {
    format: &'static str,
    path: String,
    /// Width and height, pixels.
    size_px: [u32; 2],
}

/// One Eq. 20 curve of a reach chart and what the design line tells about it.
#[derive(Serialize)]
struct Curve {
    phi_deg: f64,
    /// The `l3 ≥ 0` where the design's `l1 + l2` (or `|l1 − l2|`) meets the curve.
    design_meets_at_l3: Vec<f64>,
    /// The `l3` ranges the report's Eq. 20 (a and b) accepts for the design at this φ.
    report_eq20: Vec<Interval>,
    /// The exact `l3` ranges for the design at this φ.
    exact: Vec<Interval>,
}

fn axis_name(x: ChartAxis) -> &'static str {
    match x {
        ChartAxis::Phi => "phi",
        ChartAxis::Reach => "reach",
        ChartAxis::Difference => "difference",
    }
}

fn degrees(list: &[f64]) -> String {
    list.iter()
        .map(|d| num(*d, 3))
        .collect::<Vec<_>>()
        .join(",")
}

/// The `[width, height]` of a PNG, from its header.
fn png_size(png: &[u8]) -> [u32; 2] {
    let be = |i: usize| {
        png.get(i..i + 4)
            .and_then(|b| <[u8; 4]>::try_from(b).ok())
            .map_or(0, u32::from_be_bytes)
    };
    [be(16), be(20)]
}

/// Writes the SVG and/or the PNG of `svg`, atomically; returns what was written.
fn write_files(
    svg: &str,
    svg_path: Option<&Path>,
    png_path: Option<&Path>,
) -> anyhow::Result<Vec<Written>> {
    let mut out = Vec::new();
    // Render the PNG first: nothing is written if it fails.
    let png = png_path.map(|_| svg_to_png(svg)).transpose()?;
    if let Some(path) = svg_path {
        write_atomically(path, svg.as_bytes())?;
        out.push(Written {
            format: "svg",
            path: path.display().to_string(),
            size_px: handsynth_render::chart::SIZE_PX,
        });
    }
    if let (Some(path), Some(png)) = (png_path, png) {
        write_atomically(path, &png)?;
        out.push(Written {
            format: "png",
            path: path.display().to_string(),
            size_px: png_size(&png),
        });
    }
    Ok(out)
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
    crate::output::wrap_after("  ", &words, " ")
}

pub(crate) fn run(args: &ChartArgs, format: Format) -> anyhow::Result<String> {
    let s = symmetric(args.base_side, &args.links, 0.0)?;
    if args.svg.is_none() && args.png.is_none() {
        return Err(BadInput(
            "no output file: a chart is a picture, expected --svg FILE, --png FILE or both"
                .to_owned(),
        )
        .into());
    }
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
    for (flag, path) in [("--svg", &args.svg), ("--png", &args.png)] {
        if let Some(path) = path {
            check_writable(flag, path)?;
        }
    }
    let design = format!(
        "the report's symmetric hand, L = {}, l1 = {}, l2 = {}",
        num(s.base_side, 6),
        num(s.l1, 6),
        num(s.l2, 6)
    );
    match args.x {
        ChartAxis::Phi => phi(args, format, &s, &design),
        ChartAxis::Reach | ChartAxis::Difference => reach(args, format, &s, &design),
    }
}

fn phi(
    args: &ChartArgs,
    format: Format,
    s: &handsynth_workspace::SymmetricHand,
    design: &str,
) -> anyhow::Result<String> {
    let c = compare(s.base_side, s.l1, s.l2).map_err(|e| BadInput(e.to_string()))?;
    let title = format!("l3 against φ — {design}");
    let svg = phi_chart_svg(s.base_side, s.l1, s.l2, &title);
    let files = write_files(&svg, args.svg.as_deref(), args.png.as_deref())?;

    let mut table = Table::new(&["phi", "report", "exact", "missed by the report"]);
    for (name, side, eq) in [("0", &c.phi0, "Eq. 24"), ("π", &c.phipi, "Eq. 25")] {
        table.push(vec![
            format!("{name} ({eq})"),
            intervals(&side.seed, 6),
            intervals(&side.exact, 6),
            intervals(&side.missed_by_seed, 6),
        ]);
    }
    let text = || {
        let mut out =
            "Chart of the grasp radius l3 against the orientation φ (−180° to 180°)\n".to_owned();
        out.push_str(&paragraph(&format!(
            "for {design}. Filled: the exact (φ, l3) with a non-empty workspace (closed \
             form); hatched: the report's Eq. 20 set (the circumcentre of C1C2C3 in every \
             annulus); dashed red: what the exact set has beyond the report's."
        )));
        out.push_str(&written_text(&files));
        out.push('\n');
        for (head, side) in [
            ("φ = 0, the report's Eq. 24", &c.phi0),
            ("φ = π, the report's Eq. 25", &c.phipi),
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
        out.push_str(&crate::output::wrap_after("Note: ", &words, " "));
        out
    };
    Ok(match format {
        Format::Json => json(&serde_json::json!({
            "chart": "phi",
            "base_side": s.base_side,
            "links": [s.l1, s.l2],
            "files": files,
            "phi0": c.phi0,
            "phipi": c.phipi,
        }))?,
        Format::Csv => table.to_csv()?,
        Format::Md => format!("{}{}", written_text(&files), table.to_markdown()),
        Format::Tex => format!(
            "{}{}",
            crate::output::tex_comment(&written_text(&files)),
            table.to_tex()
        ),
        Format::Text => text(),
    })
}

fn reach(
    args: &ChartArgs,
    format: Format,
    s: &handsynth_workspace::SymmetricHand,
    design: &str,
) -> anyhow::Result<String> {
    let axis = match args.x {
        ChartAxis::Difference => ReachAxis::Difference,
        _ => ReachAxis::Sum,
    };
    let phis_deg: Vec<f64> = args.phis.clone().unwrap_or_else(|| DEFAULT_PHIS.to_vec());
    let phis: Vec<f64> = phis_deg.iter().map(|d| d.to_radians()).collect();
    let (x, other, other_name) = match axis {
        ReachAxis::Sum => (s.l1 + s.l2, (s.l1 - s.l2).abs(), "|l1 − l2|"),
        ReachAxis::Difference => ((s.l1 - s.l2).abs(), s.l1 + s.l2, "l1 + l2"),
    };
    let title = format!(
        "l3 against {} — the report's {} curves, L = {}",
        axis.label(),
        axis.equation(),
        num(s.base_side, 6)
    );
    let svg = reach_chart_svg(s.base_side, &phis, axis, Some([s.l1, s.l2]), &title);
    let files = write_files(&svg, args.svg.as_deref(), args.png.as_deref())?;

    let curves: Vec<Curve> = phis_deg
        .iter()
        .zip(&phis)
        .map(|(&deg, &phi)| Curve {
            phi_deg: deg,
            design_meets_at_l3: l3_for_rho(s.base_side, phi, &[[x, x]])
                .iter()
                .flat_map(|&[a, b]| if a == b { vec![a] } else { vec![a, b] })
                .collect(),
            report_eq20: report_eq20_l3_ranges(s.base_side, s.l1, s.l2, phi),
            exact: exact_l3_ranges(s.base_side, s.l1, s.l2, phi),
        })
        .collect();
    let mut table = Table::new(&[
        "phi",
        "design line meets the curve at l3",
        "report's Eq. 20",
        "exact",
    ]);
    for c in &curves {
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
    let text = || {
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
        out.push_str(&written_text(&files));
        out.push_str(
            "\nThe design's l3 ranges, the report's Eq. 20 (a and b) beside the exact ones:\n",
        );
        for c in &curves {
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
    Ok(match format {
        Format::Json => json(&serde_json::json!({
            "chart": axis_name(args.x),
            "x_axis": axis.label(),
            "base_side": s.base_side,
            "links": [s.l1, s.l2],
            "design_x": x,
            "curves": curves,
            "files": files,
        }))?,
        Format::Csv => table.to_csv()?,
        Format::Md => format!("{}{}", written_text(&files), table.to_markdown()),
        Format::Tex => format!(
            "{}{}",
            crate::output::tex_comment(&written_text(&files)),
            table.to_tex()
        ),
        Format::Text => text(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_size_reads_the_header() {
        let png = svg_to_png(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="30" height="20"><rect width="5" height="5"/></svg>"#,
        )
        .expect("renders");
        assert_eq!(png_size(&png), [30, 20]);
        assert_eq!(png_size(b"short"), [0, 0]);
    }
}
