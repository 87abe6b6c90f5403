//! The convergence of an optimisation: the best value found so far against the evaluations,
//! one line a start, and the best cell of the atlas over the same space as a dashed line.

use crate::axes::{self, Axes};
use crate::page::{self, Rect};
use crate::svg_writer::{SvgOptions, SvgWriter};

/// Document width, pixels.
const WIDTH: f64 = 800.0;
/// Document height, pixels.
const HEIGHT: f64 = 420.0;
/// The plot area.
const PLOT: Rect = Rect {
    x: 90.0,
    y: 60.0,
    w: WIDTH - 90.0 - 30.0,
    h: HEIGHT - 60.0 - 75.0,
};
/// The starts' colours, in turn.
const COLOURS: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
];
/// The atlas's line.
const ATLAS: &str = "#555555";

/// An SVG chart of each start's best value so far (`runs[k][i]`: after evaluation `i + 1` of
/// start `k`) against its evaluations, the `atlas` value dashed across, a title `"A — B"` (A
/// over a subtitle B), the metric's name on the y axis: a standalone document, 800 × 420 px.
/// Non-finite values are skipped.
pub fn convergence_svg(runs: &[Vec<f64>], atlas: f64, title: &str, metric: &str) -> String {
    let options = SvgOptions::default();
    let finite = |v: &&f64| v.is_finite();
    let all = runs.iter().flatten().filter(finite).copied();
    let (lo, hi) = all
        .chain(atlas.is_finite().then_some(atlas))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else if lo.is_finite() {
        (lo - 0.5, lo + 0.5)
    } else {
        (0.0, 1.0)
    };
    let pad = 0.06 * (hi - lo);
    let (y0, y1) = (lo - pad, hi + pad);
    let longest = runs.iter().map(Vec::len).max().unwrap_or(1).max(2) as f64;
    let sx = |x: f64| PLOT.x + (x - 1.0) / (longest - 1.0) * PLOT.w;
    let sy = |y: f64| PLOT.bottom() - (y - y0) / (y1 - y0) * PLOT.h;

    let whole = page::title_line(title, WIDTH);
    let mut w = SvgWriter::open(WIDTH, HEIGHT, &whole, &options, 3.5);
    w.background();
    let (head, rest) = whole.split_once(" — ").unwrap_or((&whole, ""));
    page::heading(&mut w, head, &[rest]);
    let x_step = axes::nice_step(longest - 1.0, 8.0).unwrap_or(longest);
    let y_step = axes::nice_step(y1 - y0, 6.0).unwrap_or(y1 - y0);
    axes::draw(
        &mut w,
        &Axes {
            plot: PLOT,
            x: axes::ticks_along(1.0, longest, x_step, 30, "", |x| Some(sx(x))),
            y: axes::ticks_along(y0, y1, y_step, 30, "", |y| Some(sy(y))),
            grid: true,
            x_name: "evaluations of the metric (each start's own)",
            y_name: metric,
            y_name_x: 18.0,
        },
    );
    if atlas.is_finite() {
        w.line(
            (PLOT.x, sy(atlas)),
            (PLOT.right(), sy(atlas)),
            &format!(r#"stroke="{ATLAS}" stroke-width="1.5" stroke-dasharray="6 4""#),
        );
    }
    for (k, run) in runs.iter().enumerate() {
        let points: Vec<(f64, f64)> = run
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| (sx(i as f64 + 1.0), sy(v)))
            .collect();
        w.poly(
            &points,
            false,
            &format!(
                r#"class="start" fill="none" stroke="{}" stroke-width="1.6""#,
                COLOURS[k % COLOURS.len()]
            ),
        );
    }
    page::plot_frame(&mut w, PLOT);
    let ly = HEIGHT - 14.0;
    page::line_sample(
        &mut w,
        PLOT.x,
        ly - 4.0,
        &format!(r#"stroke="{}" stroke-width="1.6""#, COLOURS[0]),
    );
    w.text(
        PLOT.x + 36.0,
        ly,
        r#"font-size="12""#,
        &format!("best so far, one line a start ({} starts)", runs.len()),
    );
    page::line_sample(
        &mut w,
        PLOT.x + 360.0,
        ly - 4.0,
        &format!(r#"stroke="{ATLAS}" stroke-width="1.5" stroke-dasharray="6 4""#),
    );
    w.text(
        PLOT.x + 396.0,
        ly,
        r#"font-size="12""#,
        "best cell of the atlas over the same space",
    );
    w.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chart_parses_and_draws_a_line_a_start() {
        let runs = vec![vec![0.1, 0.5, 0.9, 1.0], vec![0.3, 0.3, 0.95]];
        let svg = convergence_svg(&runs, 0.97, "Optimum — of <test>", "volume");
        assert!(resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default()).is_ok());
        assert_eq!(svg.matches(r#"class="start""#).count(), 2);
        assert!(svg.contains("of &lt;test&gt;") && svg.contains("stroke-dasharray"));
        // Nothing to draw still makes a document.
        let empty = convergence_svg(&[], f64::NAN, "Nothing", "area");
        assert!(resvg::usvg::Tree::from_str(&empty, &resvg::usvg::Options::default()).is_ok());
    }
}
