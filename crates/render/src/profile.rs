//! The orientation profile: workspace area against the object's orientation φ, with the
//! feasible orientations shaded.

use crate::axes::{self, Axes};
use crate::page::{self, REGION_FILL, Rect};
use crate::svg_writer::{SvgOptions, SvgWriter};

/// Document width, pixels.
const WIDTH: f64 = 800.0;
/// Document height, pixels.
const HEIGHT: f64 = 420.0;
/// The plot area.
const PLOT: Rect = Rect {
    x: 80.0,
    y: 60.0,
    w: WIDTH - 80.0 - 30.0,
    h: HEIGHT - 60.0 - 70.0,
};
/// Fill of the feasible orientations.
const FEASIBLE: &str = "#7fbf7f";
/// Outline of a feasible orientation that is a single φ.
const FEASIBLE_STROKE: &str = "#2e7d32";

/// An SVG chart of `area` against φ (`points` are `(φ in degrees, area)`, ascending φ within
/// −180..180) with the `intervals` (degrees) where the workspace is non-empty shaded, a title,
/// axes with ticks and a legend: a standalone document, 800 × 420 px. A title `"A — B"` is
/// drawn as a title A over a subtitle B. Non-finite values are skipped.
pub fn profile_svg(points: &[(f64, f64)], intervals: &[[f64; 2]], title: &str) -> String {
    profile_svg_with(points, intervals, title, &SvgOptions::default())
}

/// [`profile_svg`] with `options` (the same for every picture of the crate; this one has no
/// ids, so the document is the same whatever the prefix).
pub fn profile_svg_with(
    points: &[(f64, f64)],
    intervals: &[[f64; 2]],
    title: &str,
    options: &SvgOptions,
) -> String {
    let (x0, x1) = (-180.0, 180.0);
    let top = points
        .iter()
        .map(|p| p.1)
        .filter(|a| a.is_finite())
        .fold(0.0f64, f64::max);
    let y1 = if top > 0.0 { top * 1.08 } else { 1.0 };
    let sx = |x: f64| PLOT.x + (x - x0) / (x1 - x0) * PLOT.w;
    let sy = |y: f64| PLOT.bottom() - y / y1 * PLOT.h;

    let whole = page::title_line(title, WIDTH);
    let mut w = SvgWriter::open(WIDTH, HEIGHT, &whole, options, 3.5);
    w.background();
    // "Title — what it is of": the second part goes on a line of its own.
    let (head, rest) = whole.split_once(" — ").unwrap_or((&whole, ""));
    page::heading(&mut w, head, &[rest]);

    // Feasible orientations, shaded (a zero-width interval as a line).
    for &[a, b] in intervals
        .iter()
        .filter(|i| i[0].is_finite() && i[1].is_finite())
    {
        let (xa, xb) = (sx(a.max(x0)), sx(b.min(x1)));
        w.rect(
            xa,
            PLOT.y,
            (xb - xa).max(0.0),
            PLOT.h,
            &format!(
                r#"fill="{FEASIBLE}" fill-opacity="0.35" stroke="{FEASIBLE_STROKE}" stroke-width="{}""#,
                if xb - xa < 1.0 { 1.5 } else { 0.0 }
            ),
        );
    }

    // Axes and ticks.
    let step = axes::nice_step(y1, 5.0).unwrap_or(y1);
    axes::draw(
        &mut w,
        &Axes {
            plot: PLOT,
            x: axes::ticks_along(x0, x1, 45.0, 20, "°", |x| Some(sx(x))),
            y: axes::ticks_along(0.0, y1, step, 30, "", |y| Some(sy(y))),
            grid: true,
            x_name: "object orientation φ (degrees)",
            y_name: "workspace area",
            y_name_x: 18.0,
        },
    );

    // The area curve.
    let curve: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|&(x, y)| (sx(x), sy(y)))
        .collect();
    w.poly(
        &curve,
        false,
        &format!(r#"fill="none" stroke="{REGION_FILL}" stroke-width="2""#),
    );
    page::plot_frame(&mut w, PLOT);

    // Legend, under the axis name.
    let ly = HEIGHT - 12.0;
    page::swatch(
        &mut w,
        PLOT.x,
        ly - 4.0,
        &format!(r#"fill="{FEASIBLE}" fill-opacity="0.5""#),
    );
    w.text(
        PLOT.x + 36.0,
        ly,
        r#"font-size="12""#,
        "orientations where the object can be held (exact intervals)",
    );
    page::line_sample(
        &mut w,
        PLOT.x + 470.0,
        ly - 4.0,
        &format!(r#"stroke="{REGION_FILL}" stroke-width="2""#),
    );
    w.text(PLOT.x + 506.0, ly, r#"font-size="12""#, "area at sampled φ");
    w.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_profile_parses_and_shows_its_parts() {
        let points: Vec<(f64, f64)> = (0..=72)
            .map(|k| {
                let x = -180.0 + 5.0 * k as f64;
                (x, (x.to_radians().cos() + 1.0).max(0.0))
            })
            .collect();
        let svg = profile_svg(&points, &[[-90.0, 90.0], [120.0, 120.0]], "Profile <test>");
        assert!(resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default()).is_ok());
        assert!(svg.contains("Profile &lt;test&gt;"));
        assert!(svg.contains("<polyline"));
        assert_eq!(
            svg.matches("fill=\"#7fbf7f\" fill-opacity=\"0.35\"")
                .count(),
            2
        );
    }
}
