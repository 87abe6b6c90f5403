//! The orientation profile: workspace area against the object's orientation φ, with the
//! feasible orientations shaded.

use crate::axes::{decimals, label, nice_step, ticks};
use crate::svg::REGION_FILL;
use crate::text::{FONTS, escape};

const WIDTH: f64 = 800.0;
const HEIGHT: f64 = 420.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 30.0;
const TOP: f64 = 60.0;
const BOTTOM: f64 = 70.0;

/// An SVG chart of `area` against φ (a title `"A — B"` is drawn as a title A over a subtitle B) (`points` are `(φ in degrees, area)`, ascending φ within
/// −180..180) with the `intervals` (degrees) where the workspace is non-empty shaded, a title,
/// axes with ticks and a legend. Non-finite values are skipped.
pub fn profile_svg(points: &[(f64, f64)], intervals: &[[f64; 2]], title: &str) -> String {
    let (x0, x1) = (-180.0, 180.0);
    let top = points
        .iter()
        .map(|p| p.1)
        .filter(|a| a.is_finite())
        .fold(0.0f64, f64::max);
    let y1 = if top > 0.0 { top * 1.08 } else { 1.0 };
    let (pw, ph) = (WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM);
    // "Title — what it is of": the second part goes on a line of its own.
    let (head, rest) = title.split_once(" — ").unwrap_or((title, ""));
    let sx = |x: f64| LEFT + (x - x0) / (x1 - x0) * pw;
    let sy = |y: f64| TOP + ph - y / y1 * ph;
    let mut s = format!(
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="{FONTS}">
<rect width="100%" height="100%" fill="#ffffff"/>
<text x="{x}" y="24" font-size="15" font-weight="bold" text-anchor="middle">{}</text>
<text x="{x}" y="44" font-size="12" text-anchor="middle" fill="#444444">{}</text>
"##,
        escape(head),
        escape(rest),
        x = WIDTH / 2.0,
    );
    // Feasible orientations, shaded (a zero-width interval as a line).
    for &[a, b] in intervals
        .iter()
        .filter(|i| i[0].is_finite() && i[1].is_finite())
    {
        let (xa, xb) = (sx(a.max(x0)), sx(b.min(x1)));
        s.push_str(&format!(
            r##"<rect x="{xa:.2}" y="{TOP}" width="{:.2}" height="{ph}" fill="#7fbf7f" fill-opacity="0.35" stroke="#2e7d32" stroke-width="{}"/>
"##,
            (xb - xa).max(0.0),
            if xb - xa < 1.0 { 1.5 } else { 0.0 }
        ));
    }
    // Axes and ticks.
    s.push_str(&format!(
        r##"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="#333333"/>
"##
    ));
    for x in ticks(x0, x1, 45.0, 20) {
        s.push_str(&format!(
            r##"<line x1="{0:.2}" y1="{1}" x2="{0:.2}" y2="{2}" stroke="#dddddd"/><text x="{0:.2}" y="{3}" font-size="12" text-anchor="middle">{4}°</text>
"##,
            sx(x),
            TOP,
            TOP + ph,
            TOP + ph + 18.0,
            label(x, 0)
        ));
    }
    let step = nice_step(y1, 5.0).unwrap_or(y1);
    let digits = decimals(step);
    for y in ticks(0.0, y1, step, 30) {
        s.push_str(&format!(
            r##"<line x1="{0}" y1="{1:.2}" x2="{2}" y2="{1:.2}" stroke="#eeeeee"/><text x="{3}" y="{4:.2}" font-size="12" text-anchor="end">{5}</text>
"##,
            LEFT,
            sy(y),
            LEFT + pw,
            LEFT - 6.0,
            sy(y) + 4.0,
            label(y, digits)
        ));
    }
    s.push_str(&format!(
        r##"<text x="{}" y="{}" font-size="13" text-anchor="middle">object orientation φ (degrees)</text>
<text x="18" y="{}" font-size="13" text-anchor="middle" transform="rotate(-90 18 {})">workspace area</text>
"##,
        LEFT + pw / 2.0,
        HEIGHT - 28.0,
        TOP + ph / 2.0,
        TOP + ph / 2.0
    ));
    // The area curve.
    let path: Vec<String> = points
        .iter()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|&(x, y)| format!("{:.2},{:.2}", sx(x), sy(y)))
        .collect();
    if !path.is_empty() {
        s.push_str(&format!(
            r##"<polyline points="{}" fill="none" stroke="{REGION_FILL}" stroke-width="2"/>
"##,
            path.join(" ")
        ));
    }
    // Legend.
    let ly = HEIGHT - 12.0;
    s.push_str(&format!(
        r##"<rect x="{LEFT}" y="{}" width="14" height="10" fill="#7fbf7f" fill-opacity="0.5"/><text x="{}" y="{ly}" font-size="12">orientations where the object can be held (exact intervals)</text>
<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{REGION_FILL}" stroke-width="2"/><text x="{}" y="{ly}" font-size="12">area at sampled φ</text>
"##,
        ly - 9.0,
        LEFT + 20.0,
        LEFT + 470.0,
        ly - 4.0,
        LEFT + 490.0,
        ly - 4.0,
        LEFT + 496.0
    ));
    s.push_str("</svg>\n");
    s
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
