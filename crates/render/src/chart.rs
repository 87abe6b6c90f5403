//! Design charts of the report's symmetric hand (its workspace section, Eq. 19–25).
//!
//! Two charts, each a standalone SVG document (960 × 640 px, white background, plot on the
//! left, legend and numbers in a panel on the right):
//!
//! - [`phi_chart_svg`]: the grasp radius `l3` against the orientation `φ` for one design
//!   `(L, l1, l2)`: the exact set of `(φ, l3)` with a non-empty workspace, filled, and the
//!   report's Eq. 20 set (the circumcentre of `C1C2C3` in every annulus) hatched over it; what
//!   the exact set has beyond the report's is outlined and labelled.
//! - [`reach_chart_svg`]: `l3` against `l1 + l2` (Eq. 20a) or against `|l1 − l2|` (Eq. 20b),
//!   with the report's equality curves — hyperbolas, straight lines at `φ = 0` and `π` — one per
//!   orientation, the side where the inequality holds at `φ = 0` hatched, and optionally a
//!   design marked.
//!
//! # How the sets are drawn
//!
//! Write `k = L/√3` and `ρ(l3, φ) = √(l3² + k² − 2·k·l3·cos φ)` (Eq. 20). By the law of
//! cosines `ρ` is the distance from the point of polar coordinates `(l3, φ)` to the point
//! `(k, 0)`. Both sets are sets of `ρ` ([`exact_rho_set`] and the report's `[|l1 − l2|,
//! l1 + l2]`), so in polar coordinates they are unions of annuli about `(k, 0)`, and in the
//! `(φ, l3)` chart their boundaries are the images of the circles `ρ = h`:
//! `(φ, l3) = (arg p, |p|)` with `p = (k + h·cos t, h·sin t)`. Those curves are the closed
//! form evaluated along `t` (adaptively, until every chord is under two pixels; a picture, so
//! sampling is fine here — the numbers in the panel come from [`exact_l3_ranges`] and the
//! report's Eq. 24 and 25 directly), and the sets are filled between them with the even-odd
//! rule. Parametrising by `t` rather than by `φ` keeps the vertical tangents where a set
//! begins or ends in `φ` sharp.

use std::f64::consts::PI;
use std::fmt::Write as _;

use handsynth_workspace::criteria::{
    Interval, difference, exact_l3_ranges, exact_rho_set, merge, report_eq20_l3_ranges,
    report_eq24, report_eq25,
};

use crate::axes::{self, Axes, Tick};
use crate::page::{self, Panel, REGION_FILL, REGION_STROKE, Rect};
use crate::svg_writer::{SvgOptions, SvgWriter, n};
use crate::text::{number, truncate, wrap};

/// The width and height of every chart, pixels.
pub const SIZE_PX: [u32; 2] = [960, 640];
/// Document width, pixels.
const WIDTH: f64 = SIZE_PX[0] as f64;
/// Document height, pixels.
const HEIGHT: f64 = SIZE_PX[1] as f64;
/// Left edge of the plot area.
const PLOT_LEFT: f64 = 80.0;
/// Top edge of the plot area.
const PLOT_TOP: f64 = 96.0;
/// Width of the plot area.
const PLOT_W: f64 = 588.0;
/// Height of the plot area.
const PLOT_H: f64 = 466.0;
/// Left edge of the panel.
const PANEL_LEFT: f64 = 688.0;
/// Width of the panel.
const PANEL_W: f64 = 262.0;
/// The plot area.
const PLOT: Rect = Rect {
    x: PLOT_LEFT,
    y: PLOT_TOP,
    w: PLOT_W,
    h: PLOT_H,
};
/// The panel: beside the plot, as tall.
const PANEL: Panel = Panel {
    rect: Rect {
        x: PANEL_LEFT,
        y: PLOT_TOP,
        w: PANEL_W,
        h: PLOT_H,
    },
    chars: 36,
};
/// Width of the white halo behind labels, pixels.
const HALO: f64 = 4.0;

/// Fill of the exact feasible set (the workspace picture's region colour).
const EXACT_FILL: &str = REGION_FILL;
/// Opacity of that fill.
const EXACT_OPACITY: f64 = 0.5;
/// Outline of the exact set.
const EXACT_STROKE: &str = REGION_STROKE;
/// The report's set: hatch and outline.
const REPORT: &str = "#1f5fa8";
/// What the exact set has beyond the report's.
const MISSED: &str = "#c0392b";
/// Reference lines.
const GUIDE: &str = "#555555";
/// The design marked on a reach chart.
const DESIGN: &str = "#000000";

/// The longest chord, in pixels, of a sampled curve.
const MAX_CHORD_PX: f64 = 2.0;

/// What the x axis of [`reach_chart_svg`] shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReachAxis {
    /// `l1 + l2`, the outer radius of every annulus: Eq. 20a.
    Sum,
    /// `|l1 − l2|`, the inner radius: Eq. 20b.
    Difference,
}

impl ReachAxis {
    /// `l1 + l2` or `|l1 − l2|`.
    pub fn label(self) -> &'static str {
        match self {
            ReachAxis::Sum => "l1 + l2",
            ReachAxis::Difference => "|l1 − l2|",
        }
    }

    /// `Eq. 20a` or `Eq. 20b`.
    pub fn equation(self) -> &'static str {
        match self {
            ReachAxis::Sum => "Eq. 20a",
            ReachAxis::Difference => "Eq. 20b",
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The closed form, as curves.

/// `L/√3`, the circumradius of the base triangle.
fn base_radius(base_side: f64) -> f64 {
    base_side / 3f64.sqrt()
}

/// The report's `ρ(l3, φ)`, Eq. 20.
fn rho(k: f64, l3: f64, phi: f64) -> f64 {
    (l3 * l3 + k * k - 2.0 * k * l3 * phi.cos()).max(0.0).sqrt()
}

/// The `l3 ≥ 0` at which `ρ(l3, φ) = h`: `k·cos φ ± √(h² − k² sin² φ)`.
fn l3_where_rho_is(k: f64, phi: f64, h: f64) -> Vec<f64> {
    let (a, b) = (k * phi.cos(), k * phi.sin().abs());
    if h.is_nan() || h < b {
        return Vec::new();
    }
    let s = (h * h - b * b).max(0.0).sqrt();
    let mut out: Vec<f64> = [a - s, a + s].into_iter().filter(|&v| v >= 0.0).collect();
    out.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * (1.0 + y.abs()));
    out
}

/// The least distance to the centres over the common part of the outer disks (see
/// [`handsynth_workspace::criteria::best_clearance`]).
fn clearance(rho: f64, big_r: f64) -> f64 {
    handsynth_workspace::criteria::best_clearance(rho, big_r)
}

/// On the sum chart with `|l1 − l2| = r` fixed, at φ = 0: the least `l1 + l2` for which a
/// `ρ < r` is feasible, the larger root of `R² − 3ρR + 3ρ² = r²`.
fn least_sum(rho: f64, r: f64) -> f64 {
    0.5 * (3.0 * rho + (4.0 * r * r - 3.0 * rho * rho).max(0.0).sqrt())
}

// ---------------------------------------------------------------------------------------------
// Page geometry.

/// World-to-pixel map of the plot area (y up), ranges `[x0, x1] × [y0, y1]`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Plot {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Plot {
    /// The plot, or a unit square if the ranges are not finite and increasing.
    fn new(x0: f64, x1: f64, y0: f64, y1: f64) -> Plot {
        let ok = |a: f64, b: f64| a.is_finite() && b.is_finite() && b > a && (b - a) < 1e12;
        if ok(x0, x1) && ok(y0, y1) {
            Plot { x0, x1, y0, y1 }
        } else {
            Plot {
                x0: 0.0,
                x1: 1.0,
                y0: 0.0,
                y1: 1.0,
            }
        }
    }

    fn px(&self, x: f64, y: f64) -> (f64, f64) {
        (
            PLOT_LEFT + (x - self.x0) / (self.x1 - self.x0) * PLOT_W,
            PLOT_TOP + PLOT_H - (y - self.y0) / (self.y1 - self.y0) * PLOT_H,
        )
    }

    /// The pixel distance between two world points.
    fn dist(&self, a: (f64, f64), b: (f64, f64)) -> f64 {
        let (p, q) = (self.px(a.0, a.1), self.px(b.0, b.1));
        (p.0 - q.0).hypot(p.1 - q.1)
    }

    /// Pixels per unit of y.
    #[cfg(test)]
    fn y_scale(&self) -> f64 {
        PLOT_H / (self.y1 - self.y0)
    }
}

/// The curve `f` over `[t0, t1]` as world points: `initial` equal steps, each halved until its
/// chord is at most [`MAX_CHORD_PX`] on the page (at most 12 halvings). Points where `f` is not
/// finite are left out.
fn sample(
    plot: &Plot,
    t0: f64,
    t1: f64,
    initial: usize,
    f: &dyn Fn(f64) -> (f64, f64),
) -> Vec<(f64, f64)> {
    fn refine(
        plot: &Plot,
        f: &dyn Fn(f64) -> (f64, f64),
        (ta, a): (f64, (f64, f64)),
        (tb, b): (f64, (f64, f64)),
        depth: u32,
        out: &mut Vec<(f64, f64)>,
    ) {
        if depth < 12 && plot.dist(a, b) > MAX_CHORD_PX {
            let tm = 0.5 * (ta + tb);
            let m = f(tm);
            if m.0.is_finite() && m.1.is_finite() {
                refine(plot, f, (ta, a), (tm, m), depth + 1, out);
                refine(plot, f, (tm, m), (tb, b), depth + 1, out);
                return;
            }
        }
        out.push(b);
    }
    let n = initial.max(1);
    let ts: Vec<f64> = (0..=n)
        .map(|i| t0 + (t1 - t0) * i as f64 / n as f64)
        .collect();
    let mut out = Vec::new();
    let mut prev: Option<(f64, (f64, f64))> = None;
    for t in ts {
        let p = f(t);
        if !(p.0.is_finite() && p.1.is_finite()) {
            prev = None;
            continue;
        }
        match prev {
            None => out.push(p),
            Some(a) => refine(plot, f, a, (t, p), 0, &mut out),
        }
        prev = Some((t, p));
    }
    out
}

/// The outline, in the `(φ in degrees, l3)` chart, of `{ρ ≤ h}`: the image of the circle of
/// radius `h` about `(k, 0)` in polar coordinates. If the circle encloses the origin
/// (`h ≥ k`) the set spans every φ and is closed along `l3 = 0` and `φ = ±180°`; otherwise it
/// is the closed loop itself, within `|φ| < 90°`.
fn disk_outline(plot: &Plot, k: f64, h: f64) -> Vec<(f64, f64)> {
    if !(h > 0.0 && h.is_finite() && k.is_finite()) {
        return Vec::new();
    }
    let image = |t: f64| {
        let (x, y) = (k + h * t.cos(), h * t.sin());
        (y.atan2(x).to_degrees(), x.hypot(y))
    };
    let mut points = sample(plot, -PI, PI, 720, &image);
    if h >= k {
        // The ends are φ = ∓180° exactly (at h = k, the curve ends at the origin, φ → ∓90°).
        if h > k {
            if let Some(first) = points.first_mut() {
                first.0 = -180.0;
            }
            if let Some(last) = points.last_mut() {
                last.0 = 180.0;
            }
        }
        let mut ring = vec![(-180.0, 0.0)];
        ring.extend(points);
        ring.push((180.0, 0.0));
        ring
    } else {
        points
    }
}

/// The rings whose even-odd interior, in the `(φ°, l3)` chart, is `{ρ ∈ set}` (`set` sorted,
/// disjoint): one ring per positive endpoint, the sets `{ρ ≤ h}` being nested.
fn rho_set_rings(plot: &Plot, k: f64, set: &[Interval]) -> Vec<Vec<(f64, f64)>> {
    let mut rings = Vec::new();
    for &[lo, hi] in set {
        if hi.is_nan() || hi <= 0.0 || hi < lo {
            continue;
        }
        rings.push(disk_outline(plot, k, hi));
        if lo > 0.0 {
            rings.push(disk_outline(plot, k, lo));
        }
    }
    rings.retain(|r| r.len() > 2);
    rings
}

/// The `(φ°, l3)` chart's sets for one design.
struct PhiSets {
    exact: Vec<Vec<(f64, f64)>>,
    report: Vec<Vec<(f64, f64)>>,
    missed: Vec<Vec<(f64, f64)>>,
}

fn phi_sets(plot: &Plot, k: f64, l1: f64, l2: f64) -> PhiSets {
    let (big_r, r) = (l1 + l2, (l1 - l2).abs());
    let exact = exact_rho_set(big_r, r);
    let report = vec![[r, big_r]];
    let missed = merge(difference(&exact, &report));
    PhiSets {
        exact: rho_set_rings(plot, k, &exact),
        report: rho_set_rings(plot, k, &report),
        missed: rho_set_rings(plot, k, &missed),
    }
}

// ---------------------------------------------------------------------------------------------
// Writing SVG.

/// Below this magnitude a number of the chart is written 0. The closed form gives values that
/// are zero in exact arithmetic (an `l3` range that starts at 0, the `l3` where a curve meets
/// the design line at the origin) as rounding noise, about 10⁻¹⁶ times the lengths of the
/// design; the lengths the charts are drawn for are far above this bound.
const WRITTEN_AS_ZERO: f64 = 5e-13;

/// A number of the chart: [`number`], with rounding noise below [`WRITTEN_AS_ZERO`] written 0.
fn short(v: f64) -> String {
    number(if v.abs() < WRITTEN_AS_ZERO { 0.0 } else { v })
}

/// `[a, b] ∪ [c, d]`, or `none`.
fn intervals_text(set: &[Interval]) -> String {
    if set.is_empty() {
        return "none".to_owned();
    }
    set.iter()
        .map(|[a, b]| format!("[{}, {}]", short(*a), short(*b)))
        .collect::<Vec<_>>()
        .join(" ∪ ")
}

/// `prefix` and the intervals of `set`, wrapped at `width` characters between intervals.
fn wrap_intervals(prefix: &str, set: &[Interval], width: usize) -> Vec<String> {
    let text = intervals_text(set);
    let mut lines = vec![prefix.to_owned()];
    for (i, piece) in text.split(" ∪ ").enumerate() {
        let piece = if i == 0 {
            piece.to_owned()
        } else {
            format!("∪ {piece}")
        };
        let last = lines.len() - 1;
        let len = lines[last].chars().count();
        if i > 0 && len + 1 + piece.chars().count() > width {
            lines.push(piece);
        } else {
            if i > 0 {
                lines[last].push(' ');
            }
            lines[last].push_str(&piece);
        }
    }
    lines
}

/// The chart's document so far: its opening, definitions (the plot's clip path, the hatch of
/// the report's sets), background, title and subtitle lines.
fn open(title: &str, subtitle: &[String], options: &SvgOptions) -> SvgWriter {
    let title = page::title_line(title, WIDTH);
    let mut w = SvgWriter::open(WIDTH, HEIGHT, &title, options, HALO);
    let clip = w.clip_rect("plot-area", PLOT.x, PLOT.y, PLOT.w, PLOT.h);
    let hatch = format!(
        r#"<pattern id="{}" patternUnits="userSpaceOnUse" width="9" height="9" patternTransform="rotate(45)"><line x1="0" y1="0" x2="0" y2="9" stroke="{REPORT}" stroke-width="1.6" stroke-opacity="0.85"/></pattern>"#,
        w.id("report-hatch")
    );
    w.defs(&[clip, hatch]);
    w.background();
    let subtitle: Vec<&str> = subtitle.iter().map(String::as_str).collect();
    page::heading(&mut w, &title, &subtitle);
    w
}

/// A path of the world-coordinate `rings` (closed if `closed`).
fn rings_path(
    w: &mut SvgWriter,
    plot: &Plot,
    rings: &[Vec<(f64, f64)>],
    closed: bool,
    attrs: &str,
) {
    let mut d = String::new();
    for ring in rings.iter().filter(|r| r.len() > 1) {
        for (i, &(x, y)) in ring.iter().enumerate() {
            let (px, py) = plot.px(x, y);
            if !(px.is_finite() && py.is_finite()) {
                continue;
            }
            let _ = write!(d, "{}{} {} ", if i == 0 { 'M' } else { 'L' }, n(px), n(py));
        }
        if closed {
            d.push_str("Z ");
        }
    }
    w.path(d.trim_end(), attrs);
}

/// The ticks at the multiples of `step` in `[lo, hi]`, world values placed by `pixel`.
fn ticks(lo: f64, hi: f64, step: f64, suffix: &str, pixel: impl Fn(f64) -> f64) -> Vec<Tick> {
    axes::ticks_along(lo, hi, step, 60, suffix, |v| Some(pixel(v)))
}

/// Grid, ticks, tick labels and the axis names.
fn draw_axes(doc: &mut SvgWriter, x: Vec<Tick>, y: Vec<Tick>, x_name: &str, y_name: &str) {
    axes::draw(
        doc,
        &Axes {
            plot: PLOT,
            x,
            y,
            grid: true,
            x_name,
            y_name,
            y_name_x: 24.0,
        },
    );
}

/// A nice upper end for an axis from 0 showing `max` with a little room.
fn nice_top(max: f64, target: f64) -> (f64, f64) {
    let max = if max.is_finite() && max > 0.0 {
        max
    } else {
        1.0
    };
    let step = axes::nice_step(max * 1.06, target).unwrap_or(max / 5.0);
    let top = ((max * 1.04) / step).ceil() * step;
    (top, step)
}

/// A message in the middle of an empty plot.
fn no_chart(doc: &mut SvgWriter, why: &str) {
    page::plot_frame(doc, PLOT);
    doc.label(
        PLOT_LEFT + PLOT_W / 2.0,
        PLOT_TOP + PLOT_H / 2.0,
        r##"text-anchor="middle" font-size="16" font-weight="bold" fill="#c00000""##,
        &truncate(why, 80),
    );
}

/// Whether every length is finite and positive.
fn lengths_ok(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite() && *v > 0.0)
}

// ---------------------------------------------------------------------------------------------
// The φ chart.

/// The chart of the grasp radius `l3` against the orientation `φ` (degrees, −180° to 180°)
/// for the report's symmetric hand with base side `base_side` and links `l1`, `l2`, titled
/// `title`: a standalone SVG document, 960 × 640 px.
///
/// Drawn:
///
/// - filled (amber): the exact set of `(φ, l3)` whose workspace is not empty, the closed form
///   of [`handsynth_workspace::criteria`] (`ρ(l3, φ)` in [`exact_rho_set`]);
/// - hatched and outlined (blue): the report's Eq. 20 set, `|l1 − l2| ≤ ρ(l3, φ) ≤ l1 + l2`
///   (its Eq. 19, the circumcentre of `C1C2C3` in every annulus, with Eq. 19a's printed `≤`
///   read as `≥`); it lies inside the exact set;
/// - outlined dashed (red) and labelled: the part of the exact set the report misses;
/// - the lines `φ = 0` (the report's Eq. 24) and `φ = ±180°` (Eq. 25), and `l3 = L/√3`;
/// - in the panel: the legend, the design, and the exact and the report's `l3` ranges at
///   `φ = 0` and `φ = π`.
///
/// Never panics: lengths that are not finite and positive give a document that says so.
pub fn phi_chart_svg(base_side: f64, l1: f64, l2: f64, title: &str) -> String {
    phi_chart_svg_with(base_side, l1, l2, title, &SvgOptions::default())
}

/// [`phi_chart_svg`] with `options`: its ids prefixed by [`SvgOptions::id_prefix`], for a page
/// that holds several pictures.
pub fn phi_chart_svg_with(
    base_side: f64,
    l1: f64,
    l2: f64,
    title: &str,
    options: &SvgOptions,
) -> String {
    let subtitle = vec![
        "Grasp radius l3 against object orientation φ: where the workspace of P is not empty"
            .to_owned(),
        "exact (closed form) beside the report's Eq. 20 test (circumcentre of C1C2C3 in every annulus)"
            .to_owned(),
    ];
    let mut doc = open(title, &subtitle, options);
    if !lengths_ok(&[base_side, l1, l2]) {
        no_chart(
            &mut doc,
            "no chart: L, l1 and l2 must be finite positive lengths",
        );
        return doc.finish();
    }
    let k = base_radius(base_side);
    let (big_r, r) = (l1 + l2, (l1 - l2).abs());
    let (top, ystep) = nice_top(k + big_r, 8.0);
    let plot = Plot::new(-180.0, 180.0, 0.0, top);
    let sets = phi_sets(&plot, k, l1, l2);

    draw_axes(
        &mut doc,
        ticks(-180.0, 180.0, 30.0, "°", |x| plot.px(x, 0.0).0),
        ticks(0.0, top, ystep, "", |y| plot.px(0.0, y).1),
        "orientation φ of the object (degrees)",
        "grasp radius l3",
    );

    let hatch = doc.url("report-hatch");
    doc.clipped("plot-area");
    rings_path(
        &mut doc,
        &plot,
        &sets.exact,
        true,
        &format!(
            r#"fill="{EXACT_FILL}" fill-opacity="{EXACT_OPACITY}" fill-rule="evenodd" stroke="none""#
        ),
    );
    rings_path(
        &mut doc,
        &plot,
        &sets.report,
        true,
        &format!(r#"fill="{hatch}" fill-rule="evenodd" stroke="none""#),
    );
    rings_path(
        &mut doc,
        &plot,
        &sets.exact,
        true,
        &format!(
            r#"fill="none" stroke="{EXACT_STROKE}" stroke-width="1.5" stroke-linejoin="round""#
        ),
    );
    rings_path(
        &mut doc,
        &plot,
        &sets.report,
        true,
        &format!(r#"fill="none" stroke="{REPORT}" stroke-width="2" stroke-linejoin="round""#),
    );
    rings_path(
        &mut doc,
        &plot,
        &sets.missed,
        true,
        &format!(
            r#"fill="none" stroke="{MISSED}" stroke-width="2.2" stroke-dasharray="6 3" stroke-linejoin="round""#
        ),
    );

    // Guides: φ = 0 and ±180°, l3 = L/√3.
    let guide = format!(r#"stroke="{GUIDE}" stroke-width="1.3" stroke-dasharray="8 4""#);
    let (x_zero, _) = plot.px(0.0, 0.0);
    doc.line((x_zero, PLOT_TOP), (x_zero, PLOT_TOP + PLOT_H), &guide);
    let (_, y_k) = plot.px(0.0, k);
    doc.line(
        (PLOT_LEFT, y_k),
        (PLOT_LEFT + PLOT_W, y_k),
        &format!(r#"stroke="{GUIDE}" stroke-width="1.2" stroke-dasharray="2 3""#),
    );
    doc.end_group();
    page::plot_frame(&mut doc, PLOT);
    for x in [-180.0, 180.0] {
        let (px, _) = plot.px(x, 0.0);
        doc.line(
            (px, PLOT_TOP),
            (px, PLOT_TOP + PLOT_H),
            &format!(r#"stroke="{GUIDE}" stroke-width="2.5""#),
        );
    }
    let above = PLOT_TOP - 7.0;
    doc.text(
        x_zero,
        above,
        r##"text-anchor="middle" font-size="12" fill="#333333""##,
        "φ = 0: Eq. 24",
    );
    doc.text(
        PLOT_LEFT,
        above,
        r##"text-anchor="start" font-size="12" fill="#333333""##,
        "φ = −π: Eq. 25",
    );
    doc.text(
        PLOT_LEFT + PLOT_W,
        above,
        r##"text-anchor="end" font-size="12" fill="#333333""##,
        "φ = π: Eq. 25",
    );
    doc.label(
        PLOT_LEFT + 6.0,
        y_k - 5.0,
        r##"text-anchor="start" font-size="12" fill="#333333""##,
        "l3 = L/√3",
    );

    // The label of what the report misses, at φ = 0 where it is widest.
    let exact0 = exact_l3_ranges(base_side, l1, l2, 0.0);
    let eq24 = report_eq24(base_side, l1, l2);
    let missed0 = merge(difference(&exact0, &eq24));
    if let Some(&[a, b]) = missed0
        .iter()
        .max_by(|p, q| (p[1] - p[0]).total_cmp(&(q[1] - q[0])))
    {
        let (_, ya) = plot.px(0.0, a);
        let (_, yb) = plot.px(0.0, b);
        let mid = 0.5 * (ya + yb);
        // How far the missed set reaches in φ at that height.
        let l3 = 0.5 * (a + b);
        let reach = (1..=180)
            .map(f64::from)
            .take_while(|&deg| {
                let phi = deg.to_radians();
                let exact = exact_l3_ranges(base_side, l1, l2, phi);
                let report = report_eq20_l3_ranges(base_side, l1, l2, phi);
                let has = |set: &[Interval]| set.iter().any(|i| i[0] <= l3 && l3 <= i[1]);
                has(&exact) && !has(&report)
            })
            .count() as f64;
        let width = 2.0 * reach / 360.0 * PLOT_W;
        let lines = ["exact only:", "the report misses these"];
        if width >= 130.0 && (ya - yb) >= 64.0 {
            let attrs = format!(
                r#"text-anchor="middle" font-size="13" font-weight="bold" fill="{MISSED}""#
            );
            for (i, line) in ["exact only:", "the report", "misses these"]
                .iter()
                .enumerate()
            {
                doc.label(x_zero, mid - 12.0 + 16.0 * i as f64, &attrs, line);
            }
        } else {
            let attrs =
                format!(r#"text-anchor="start" font-size="13" font-weight="bold" fill="{MISSED}""#);
            let tx = x_zero + (0.5 * width).max(20.0) + 40.0;
            // Above the line l3 = L/√3, which runs through the middle of the missed set.
            let ty = (mid - 22.0).clamp(PLOT_TOP + 30.0, PLOT_TOP + PLOT_H - 24.0);
            doc.line(
                (x_zero + 2.0, mid),
                (tx - 4.0, ty - 4.0),
                &format!(r#"stroke="{MISSED}" stroke-width="1.3""#),
            );
            doc.circle((x_zero, mid), 3.0, &format!(r#"fill="{MISSED}""#));
            doc.label(tx, ty - 6.0, &attrs, lines[0]);
            doc.label(tx, ty + 9.0, &attrs, lines[1]);
        }
    }

    // The panel.
    PANEL.draw(&mut doc);
    let mut y = PLOT_TOP + 22.0;
    PANEL.heading(&mut doc, y, "Legend");
    y += 22.0;
    PANEL.row(&mut doc, y, "exact: workspace not empty", |d, x, y| {
        page::swatch(d,
            x,
            y,
            &format!(
                r#"fill="{EXACT_FILL}" fill-opacity="{EXACT_OPACITY}" stroke="{EXACT_STROKE}" stroke-width="1.5""#
            ),
        );
    });
    y += 22.0;
    PANEL.row(&mut doc, y, "the report's Eq. 20 holds", |d, x, y| {
        page::swatch(
            d,
            x,
            y,
            &format!(
                r#"fill="{}" stroke="{REPORT}" stroke-width="2""#,
                d.url("report-hatch")
            ),
        );
    });
    y += 22.0;
    PANEL.row(&mut doc, y, "exact only: Eq. 20 misses", |d, x, y| {
        page::swatch(d,
            x,
            y,
            &format!(
                r#"fill="{EXACT_FILL}" fill-opacity="{EXACT_OPACITY}" stroke="{MISSED}" stroke-width="2.2" stroke-dasharray="6 3""#
            ),
        );
    });
    y += 22.0;
    PANEL.row(&mut doc, y, "l3 = L/√3", |d, x, y| {
        d.line(
            (x, y),
            (x + 30.0, y),
            &format!(r#"stroke="{GUIDE}" stroke-width="1.2" stroke-dasharray="2 3""#),
        );
    });
    y += 22.0;
    PANEL.row(&mut doc, y, "φ = 0 and φ = ±π", |d, x, y| {
        d.line((x, y), (x + 30.0, y), &guide);
    });

    y += 32.0;
    PANEL.heading(&mut doc, y, "Design");
    y += 19.0;
    PANEL.note(
        &mut doc,
        y,
        0.0,
        "",
        &format!(
            "L = {}, l1 = {}, l2 = {}",
            short(base_side),
            short(l1),
            short(l2)
        ),
    );
    y += 17.0;
    PANEL.note(
        &mut doc,
        y,
        0.0,
        "",
        &format!("l1 + l2 = {}, |l1 − l2| = {}", short(big_r), short(r)),
    );
    y += 17.0;
    PANEL.note(&mut doc, y, 0.0, "", &format!("L/√3 = {}", short(k)));

    let exactpi = exact_l3_ranges(base_side, l1, l2, PI);
    let eq25 = report_eq25(base_side, l1, l2);
    for (head, exact, report, eq) in [
        ("l3 ranges at φ = 0", &exact0, &eq24, "Eq. 24"),
        ("l3 ranges at φ = π", &exactpi, &eq25, "Eq. 25"),
    ] {
        y += 30.0;
        PANEL.heading(&mut doc, y, head);
        for (name, set, attrs) in [
            ("exact", exact.as_slice(), String::new()),
            (eq, report.as_slice(), format!(r#"fill="{REPORT}""#)),
        ] {
            let lines = wrap_intervals(&format!("{name}: "), set, 35);
            for (i, line) in lines.iter().enumerate() {
                y += 17.0;
                PANEL.note(&mut doc, y, if i == 0 { 0.0 } else { 14.0 }, &attrs, line);
            }
        }
    }
    y += 28.0;
    let footnote = if sets.missed.is_empty() {
        "Here the report misses nothing. Exact: the closed form of the symmetric hand. Eq. \
         19a's printed ≤ is read as ≥."
    } else {
        "Exact: the closed form of the symmetric hand. Eq. 19a's printed ≤ is read as ≥."
    };
    for line in wrap(footnote, 40) {
        if y > PLOT_TOP + PLOT_H - 8.0 {
            break;
        }
        PANEL.small(&mut doc, y, "#555555", &line);
        y += 14.0;
    }
    doc.finish()
}

// ---------------------------------------------------------------------------------------------
// The reach charts.

/// The colour of the Eq. 20 curve at `phi`: from purple at φ = 0 through blue and teal to
/// olive at φ = π, by `|φ|` reduced to `[0, π]`, so that `φ` and `−φ`, the same curve, share
/// a colour.
fn phi_colour(phi: f64) -> String {
    const STOPS: [[f64; 3]; 5] = [
        [106.0, 27.0, 154.0],
        [31.0, 78.0, 156.0],
        [0.0, 131.0, 143.0],
        [46.0, 125.0, 50.0],
        [130.0, 119.0, 23.0],
    ];
    let t = (phi.cos().clamp(-1.0, 1.0).acos() / PI) * (STOPS.len() - 1) as f64;
    let i = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - i as f64;
    let c: Vec<u8> = (0..3)
        .map(|j| (STOPS[i][j] + f * (STOPS[i + 1][j] - STOPS[i][j])).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// `φ = 60°`.
fn phi_label(phi: f64) -> String {
    format!("φ = {}°", short(phi.to_degrees()))
}

/// Writes `text` along `curve` near its last point at least 44 px inside the plot's right and
/// top edges, rotated with the curve and 5 px above it (the text ends there), clear of the
/// vertical line at pixel `avoid` if there is one.
fn curve_label(
    doc: &mut SvgWriter,
    plot: &Plot,
    curve: &[(f64, f64)],
    text: &str,
    colour: &str,
    avoid: Option<f64>,
) {
    let px: Vec<(f64, f64)> = curve.iter().map(|p| plot.px(p.0, p.1)).collect();
    // About 7.5 px a character of 12 px bold text.
    let span = 7.5 * text.chars().count() as f64;
    let inside = |p: &(f64, f64)| {
        p.0 >= PLOT_LEFT + 20.0
            && p.0 <= PLOT_LEFT + PLOT_W - 44.0
            && p.1 >= PLOT_TOP + 40.0
            && p.1 <= PLOT_TOP + PLOT_H - 10.0
            && avoid.is_none_or(|x| p.0 < x - 10.0 || p.0 - span > x + 6.0)
    };
    let Some(i) = px.iter().rposition(inside) else {
        return;
    };
    // The tangent over about 20 px of the curve.
    let j = (0..i)
        .rev()
        .find(|&j| (px[i].0 - px[j].0).hypot(px[i].1 - px[j].1) >= 20.0)
        .unwrap_or(0);
    let (dx, dy) = (px[i].0 - px[j].0, px[i].1 - px[j].1);
    let len = dx.hypot(dy);
    let (mut angle, normal) = if len > 0.0 {
        let (nx, ny) = (dy / len, -dx / len);
        let normal = if ny <= 0.0 { (nx, ny) } else { (-nx, -ny) };
        (dy.atan2(dx).to_degrees(), normal)
    } else {
        (0.0, (0.0, -1.0))
    };
    if angle > 90.0 {
        angle -= 180.0;
    } else if angle <= -90.0 {
        angle += 180.0;
    }
    let (x, y) = (px[i].0 + 5.0 * normal.0, px[i].1 + 5.0 * normal.1);
    doc.label(
        x,
        y,
        &format!(
            r#"text-anchor="end" font-size="12" font-weight="bold" fill="{colour}" transform="rotate({} {} {})""#,
            n(angle),
            n(x),
            n(y)
        ),
        text,
    );
}

/// The polygon between `left(l3)` and `right(l3)` for `l3` in `[a, b]` (world points
/// `(x, l3)`), sampled densely.
fn between(
    plot: &Plot,
    a: f64,
    b: f64,
    left: &dyn Fn(f64) -> f64,
    right: &dyn Fn(f64) -> f64,
) -> Vec<(f64, f64)> {
    if !(a.is_finite() && b.is_finite() && b > a) {
        return Vec::new();
    }
    let mut ring = sample(plot, a, b, 200, &|t| (left(t), t));
    let mut back = sample(plot, a, b, 200, &|t| (right(t), t));
    back.reverse();
    ring.extend(back);
    ring
}

/// The chart of `l3` against `l1 + l2` ([`ReachAxis::Sum`]) or `|l1 − l2|`
/// ([`ReachAxis::Difference`]) for base side `base_side`, with the report's Eq. 20a (resp.
/// 20b) equality curve `x² = l3² + L²/3 − (2/√3)·l3·L·cos φ` for every `φ` of `phis`
/// (radians), titled `title`: a standalone SVG document, 960 × 640 px.
///
/// The curves are hyperbolas, pairs of straight lines at `φ = 0` and `π`, each labelled; the
/// side where Eq. 20a (`x ≥ ρ`) or Eq. 20b (`x ≤ ρ`) holds at `φ = 0` is hatched. With a
/// `design` `[l1, l2]`, the chart also marks its `l1 + l2` (or `|l1 − l2|`) as a vertical line
/// with a dot where it meets each curve (the `l3` are listed in the panel), and, at `φ = 0`,
/// the exact limit for the design's other radius (`|l1 − l2|` on the sum chart, `l1 + l2` on
/// the difference chart) dashed, the region the exact answer admits and the report's Eq. 20
/// (both halves) rejects filled.
///
/// Never panics: a base side or links that are not finite and positive give a document that
/// says so; angles that are not finite are left out.
pub fn reach_chart_svg(
    base_side: f64,
    phis: &[f64],
    axis: ReachAxis,
    design: Option<[f64; 2]>,
    title: &str,
) -> String {
    reach_chart_svg_with(base_side, phis, axis, design, title, &SvgOptions::default())
}

/// [`reach_chart_svg`] with `options`: its ids prefixed by [`SvgOptions::id_prefix`].
pub fn reach_chart_svg_with(
    base_side: f64,
    phis: &[f64],
    axis: ReachAxis,
    design: Option<[f64; 2]>,
    title: &str,
    options: &SvgOptions,
) -> String {
    let equation = match axis {
        ReachAxis::Sum => "Eq. 20a: (l1 + l2)² ≥ l3² + L²/3 − (2/√3)·l3·L·cos φ",
        ReachAxis::Difference => "Eq. 20b: (l1 − l2)² ≤ l3² + L²/3 − (2/√3)·l3·L·cos φ",
    };
    let subtitle = vec![
        format!(
            "The report's {equation}; the curves are where it holds with equality (hyperbolas)"
        ),
        format!(
            "one curve per orientation φ, straight lines at φ = 0 and π; hatched: {} holds at φ = 0",
            axis.equation()
        ),
    ];
    let mut doc = open(title, &subtitle, options);
    let design = design.filter(|d| lengths_ok(d));
    if !lengths_ok(&[base_side]) {
        no_chart(&mut doc, "no chart: L must be a finite positive length");
        return doc.finish();
    }
    let k = base_radius(base_side);
    let phis: Vec<f64> = phis.iter().copied().filter(|p| p.is_finite()).collect();
    // The design's radius on the x axis and the other one.
    let (x_design, other) = match (design, axis) {
        (Some([l1, l2]), ReachAxis::Sum) => (Some(l1 + l2), Some((l1 - l2).abs())),
        (Some([l1, l2]), ReachAxis::Difference) => (Some((l1 - l2).abs()), Some(l1 + l2)),
        (None, _) => (None, None),
    };
    let extent = match (axis, other) {
        (ReachAxis::Sum, Some(r)) => 2.0 * r,
        (ReachAxis::Difference, Some(big_r)) => k + big_r,
        _ => 0.0,
    };
    let want = (2.2 * k)
        .max(k + x_design.unwrap_or(0.0))
        .max(1.15 * x_design.unwrap_or(0.0))
        .max(extent);
    let (top, step) = nice_top(want, 8.0);
    let plot = Plot::new(0.0, top, 0.0, top);
    draw_axes(
        &mut doc,
        ticks(0.0, top, step, "", |x| plot.px(x, 0.0).0),
        ticks(0.0, top, step, "", |y| plot.px(0.0, y).1),
        &format!(
            "{} (the annuli's {} radius)",
            axis.label(),
            match axis {
                ReachAxis::Sum => "outer",
                ReachAxis::Difference => "inner",
            }
        ),
        "grasp radius l3",
    );

    let hatch_fill = doc.url("report-hatch");
    doc.clipped("plot-area");
    // Where the inequality holds at φ = 0: x ≥ |l3 − k| (20a), x ≤ |l3 − k| (20b).
    let v = |l3: f64| (l3 - k).abs();
    let hatch = match axis {
        ReachAxis::Sum => between(&plot, 0.0, top, &v, &|_| top * 1.01),
        ReachAxis::Difference => between(&plot, 0.0, top, &|_| 0.0, &v),
    };
    rings_path(
        &mut doc,
        &plot,
        &[hatch],
        true,
        &format!(r#"fill="{hatch_fill}" fill-opacity="0.55" stroke="none""#),
    );

    // The exact answer at φ = 0 for the design's other radius.
    let mut exact_curve: Vec<Vec<(f64, f64)>> = Vec::new();
    if let Some(o) = other {
        let (region, curve) = match axis {
            ReachAxis::Sum => {
                // |l1 − l2| = o: for ρ ≥ o exactly Eq. 20a; for ρ < o the outer radius must
                // reach least_sum(ρ, o) (the report rejects every such ρ).
                let (a, b) = ((k - o).max(0.0), (k + o).min(top));
                let region = between(&plot, a, b, &|l3| least_sum(v(l3), o), &|_| top * 1.01);
                // Drawn only where it is not Eq. 20a's line, with the jumps at ρ = o (from
                // x = o to 2o), which are part of the boundary.
                let mut curve = Vec::new();
                if k - o > 0.0 {
                    curve.push((o, k - o));
                }
                curve.extend(sample(&plot, a, b, 200, &|l3| (least_sum(v(l3), o), l3)));
                if k + o < top {
                    curve.push((o, k + o));
                }
                (region, vec![curve])
            }
            ReachAxis::Difference => {
                // l1 + l2 = o: feasible iff ρ ≤ o and |l1 − l2| ≤ g(ρ); beyond Eq. 20b's
                // `|l1 − l2| ≤ ρ` where g(ρ) > ρ, i.e. ρ < o/2.
                let g = |l3: f64| clearance(v(l3), o);
                let (a, b) = ((k - o / 2.0).max(0.0), (k + o / 2.0).min(top));
                let region = between(&plot, a, b, &v, &g);
                // Drawn only where it is not Eq. 20b's line (ρ < o/2).
                (region, vec![sample(&plot, a, b, 300, &|l3| (g(l3), l3))])
            }
        };
        rings_path(
            &mut doc,
            &plot,
            &[region],
            true,
            &format!(r#"fill="{EXACT_FILL}" fill-opacity="{EXACT_OPACITY}" stroke="none""#),
        );
        exact_curve = curve;
    }

    // The Eq. 20 curves, φ = 0 and π thicker; φ and −φ (and φ + 360°) are one curve.
    // (φ, the names of its angles, the curve).
    type Drawn = (f64, Vec<String>, Vec<(f64, f64)>);
    let mut drawn: Vec<Drawn> = Vec::new();
    for &phi in &phis {
        if let Some(same) = drawn
            .iter_mut()
            .find(|(other, _, _)| (other.cos() - phi.cos()).abs() < 1e-12)
        {
            let text = format!("{}°", short(phi.to_degrees()));
            if !same.1.contains(&text) {
                same.1.push(text);
            }
            continue;
        }
        let mut l3s: Vec<f64> = vec![0.0, top * 1.02];
        let vertex = k * phi.cos();
        if vertex > 0.0 && vertex < top {
            l3s.insert(1, vertex);
        }
        let mut curve = Vec::new();
        for w in l3s.windows(2) {
            let piece = sample(&plot, w[0], w[1], 200, &|l3| (rho(k, l3, phi), l3));
            if curve.is_empty() {
                curve = piece;
            } else {
                curve.extend(piece.into_iter().skip(1));
            }
        }
        let colour = phi_colour(phi);
        let straight = phi.sin().abs() < 1e-9;
        rings_path(
            &mut doc,
            &plot,
            std::slice::from_ref(&curve),
            false,
            &format!(
                r#"fill="none" stroke="{colour}" stroke-width="{}" stroke-linejoin="round""#,
                if straight { 2.6 } else { 1.8 }
            ),
        );
        drawn.push((phi, vec![format!("{}°", short(phi.to_degrees()))], curve));
    }
    if !exact_curve.is_empty() {
        rings_path(
            &mut doc,
            &plot,
            &exact_curve,
            false,
            &format!(
                r#"fill="none" stroke="{EXACT_STROKE}" stroke-width="2.2" stroke-dasharray="7 4" stroke-linejoin="round""#
            ),
        );
    }
    // The design line and where it meets the curves.
    let mut crossings: Vec<(f64, Vec<f64>)> = Vec::new();
    if let Some(xd) = x_design {
        let (px, _) = plot.px(xd, 0.0);
        doc.line(
            (px, PLOT_TOP),
            (px, PLOT_TOP + PLOT_H),
            &format!(r#"stroke="{DESIGN}" stroke-width="1.6" stroke-dasharray="10 4""#),
        );
        for &phi in &phis {
            let l3s = l3_where_rho_is(k, phi, xd);
            for &l3 in &l3s {
                if l3 <= top {
                    let c = plot.px(xd, l3);
                    doc.circle(
                        c,
                        4.5,
                        &format!(
                            r##"fill="{}" stroke="#ffffff" stroke-width="1.5""##,
                            phi_colour(phi)
                        ),
                    );
                }
            }
            crossings.push((phi, l3s));
        }
    }
    doc.end_group();
    page::plot_frame(&mut doc, PLOT);
    // Each curve labelled along itself near its upper end, above it: the curves are nearly
    // parallel there (asymptotes of slope 1), so the labels stack without touching.
    for (phi, names, curve) in &drawn {
        curve_label(
            &mut doc,
            &plot,
            curve,
            &format!("φ = {}", names.join(", ")),
            &phi_colour(*phi),
            x_design.map(|x| plot.px(x, 0.0).0),
        );
    }
    if let Some(xd) = x_design {
        let (px, _) = plot.px(xd, 0.0);
        doc.text(
            px,
            PLOT_TOP - 7.0,
            r#"text-anchor="middle" font-size="12" font-weight="bold""#,
            &format!("design: {} = {}", axis.label(), short(xd)),
        );
    }

    // The panel.
    PANEL.draw(&mut doc);
    let mut y = PLOT_TOP + 22.0;
    PANEL.heading(&mut doc, y, "Legend");
    y += 22.0;
    PANEL.row(
        &mut doc,
        y,
        &format!("{} holds at φ = 0", axis.equation()),
        |d, x, y| {
            page::swatch(
                d,
                x,
                y,
                &format!(
                    r##"fill="{}" stroke="#999999" stroke-width="1""##,
                    d.url("report-hatch")
                ),
            );
        },
    );
    if let (Some(o), Some(_)) = (other, x_design) {
        let other_label = match axis {
            ReachAxis::Sum => "|l1 − l2|",
            ReachAxis::Difference => "l1 + l2",
        };
        y += 22.0;
        PANEL.row(
            &mut doc,
            y,
            &format!("exact limit, φ = 0, {other_label} = {}", short(o)),
            |d, x, y| {
                d.line(
                    (x, y),
                    (x + 30.0, y),
                    &format!(
                        r#"stroke="{EXACT_STROKE}" stroke-width="2.2" stroke-dasharray="7 4""#
                    ),
                );
            },
        );
        y += 22.0;
        PANEL.row(&mut doc, y, "exact admits, Eq. 20b fails", |d, x, y| {
            page::swatch(
                d,
                x,
                y,
                &format!(r#"fill="{EXACT_FILL}" fill-opacity="{EXACT_OPACITY}" stroke="none""#),
            );
        });
        y += 22.0;
        PANEL.row(
            &mut doc,
            y,
            &format!("design {}", axis.label()),
            |d, x, y| {
                d.line(
                    (x, y),
                    (x + 30.0, y),
                    &format!(r#"stroke="{DESIGN}" stroke-width="1.6" stroke-dasharray="10 4""#),
                );
            },
        );
    }
    y += 26.0;
    PANEL.heading(&mut doc, y, "Equality curves");
    let shown: Vec<f64> = phis.iter().copied().take(12).collect();
    for (i, &phi) in shown.iter().enumerate() {
        if i % 2 == 0 {
            y += 19.0;
        }
        let x = PANEL_LEFT + 10.0 + (i % 2) as f64 * 120.0;
        let colour = phi_colour(phi);
        doc.line(
            (x, y - 4.0),
            (x + 24.0, y - 4.0),
            &format!(r#"stroke="{colour}" stroke-width="2.6""#),
        );
        doc.text(x + 30.0, y, r#"font-size="12""#, &phi_label(phi));
    }
    if phis.len() > shown.len() {
        y += 17.0;
        PANEL.note(
            &mut doc,
            y,
            0.0,
            "",
            &format!("… and {} more", phis.len() - shown.len()),
        );
    }
    y += 26.0;
    PANEL.note(
        &mut doc,
        y,
        0.0,
        r##"fill="#333333""##,
        &format!("L = {}, L/√3 = {}", short(base_side), short(k)),
    );
    if let (Some(xd), Some([l1, l2])) = (x_design, design) {
        y += 28.0;
        PANEL.heading(
            &mut doc,
            y,
            &format!("The design line {} = {}", axis.label(), short(xd)),
        );
        y += 17.0;
        PANEL.note(
            &mut doc,
            y,
            0.0,
            r##"fill="#333333""##,
            &format!("(l1 = {}, l2 = {}) meets them at", short(l1), short(l2)),
        );
        for (phi, l3s) in &crossings {
            if y > PLOT_TOP + PLOT_H - 26.0 {
                y += 17.0;
                PANEL.note(&mut doc, y, 0.0, "", "…");
                break;
            }
            y += 17.0;
            let at = if l3s.is_empty() {
                "never".to_owned()
            } else {
                format!(
                    "l3 = {}",
                    l3s.iter().map(|v| short(*v)).collect::<Vec<_>>().join(", ")
                )
            };
            PANEL.note(&mut doc, y, 0.0, "", &format!("{}: {at}", phi_label(*phi)));
        }
    }
    doc.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use resvg::usvg;

    fn parses(svg: &str) -> usvg::Tree {
        usvg::Tree::from_str(svg, &usvg::Options::default()).expect("the chart is valid SVG")
    }

    /// Even-odd membership of a world point in `rings`.
    fn inside(rings: &[Vec<(f64, f64)>], p: (f64, f64)) -> bool {
        let mut odd = false;
        for ring in rings {
            let m = ring.len();
            for i in 0..m {
                let (a, b) = (ring[i], ring[(i + 1) % m]);
                if (a.1 > p.1) != (b.1 > p.1) {
                    let x = a.0 + (p.1 - a.1) / (b.1 - a.1) * (b.0 - a.0);
                    if x > p.0 {
                        odd = !odd;
                    }
                }
            }
        }
        odd
    }

    fn in_any(set: &[Interval], x: f64) -> bool {
        set.iter().any(|i| i[0] <= x && x <= i[1])
    }

    fn near_any(set: &[Interval], x: f64, tol: f64) -> bool {
        set.iter()
            .any(|i| (i[0] - x).abs() < tol || (i[1] - x).abs() < tol)
    }

    /// The drawn sets agree with the closed form column by column, away from the boundaries
    /// (within two pixels of a boundary the sampled outline may differ).
    #[test]
    fn the_drawn_sets_are_the_closed_form() {
        use handsynth_workspace::criteria::report_eq20_l3_ranges;
        for (l, l1, l2) in [
            (1.0, 1.25, 0.75),
            (1.0, 0.6, 0.4),
            (1.0, 0.3, 0.3),
            (2.0, 0.5, 0.1),
            (1.0, 0.2, 0.15),
            (1.0, 2.0, 1.6),
        ] {
            let k = base_radius(l);
            let (top, _) = nice_top(k + l1 + l2, 8.0);
            let plot = Plot::new(-180.0, 180.0, 0.0, top);
            let sets = phi_sets(&plot, k, l1, l2);
            let tol = 3.0 / plot.y_scale();
            let mut checked = 0;
            for step in -35..=35 {
                let phi_deg = 5.0 * step as f64 + 0.37;
                let phi = phi_deg.to_radians();
                let exact = exact_l3_ranges(l, l1, l2, phi);
                let report = report_eq20_l3_ranges(l, l1, l2, phi);
                for j in 1..200 {
                    let l3 = top * j as f64 / 200.0;
                    if near_any(&exact, l3, tol) || near_any(&report, l3, tol) {
                        continue;
                    }
                    // Near a vertical tangent the column test is not meaningful either.
                    let skip = [phi_deg - 1.0, phi_deg + 1.0].iter().any(|&p| {
                        in_any(&exact_l3_ranges(l, l1, l2, p.to_radians()), l3)
                            != in_any(&exact, l3)
                    });
                    if skip {
                        continue;
                    }
                    let p = (phi_deg, l3);
                    assert_eq!(
                        inside(&sets.exact, p),
                        in_any(&exact, l3),
                        "exact, L = {l}, l1 = {l1}, l2 = {l2}, φ = {phi_deg}°, l3 = {l3}"
                    );
                    let rep = in_any(&report, l3);
                    assert_eq!(
                        inside(&sets.report, p),
                        rep,
                        "report, L = {l}, l1 = {l1}, l2 = {l2}, φ = {phi_deg}°, l3 = {l3}"
                    );
                    assert_eq!(inside(&sets.missed, p), in_any(&exact, l3) && !rep);
                    checked += 1;
                }
            }
            assert!(checked > 5000, "{checked}");
        }
    }

    #[test]
    fn the_phi_chart_parses_and_has_its_title_and_legend() {
        let svg = phi_chart_svg(1.0, 1.25, 0.75, "Chart <one> & φ");
        let tree = parses(&svg);
        assert_eq!((tree.size().width(), tree.size().height()), (960.0, 640.0));
        assert!(svg.contains("<title>Chart &lt;one&gt; &amp; φ</title>"));
        for text in [
            "Legend",
            "exact: workspace not empty",
            "the report&apos;s Eq. 20 holds",
            "exact only: Eq. 20 misses",
            "Eq. 24: ",
            "Eq. 25: ",
            "misses these",
            "orientation φ of the object (degrees)",
            "−180°",
        ] {
            assert!(svg.contains(text), "{text}");
        }
        // l1 = l2 with a small base: the report misses nothing, no such label.
        let svg = phi_chart_svg(1.0, 0.3, 0.3, "equal links");
        parses(&svg);
        assert!(!svg.contains("misses these"));
    }

    #[test]
    fn reach_charts_parse_and_label_every_curve() {
        let phis: Vec<f64> = [0.0f64, 60.0, 90.0, 120.0, 180.0]
            .iter()
            .map(|d| d.to_radians())
            .collect();
        for axis in [ReachAxis::Sum, ReachAxis::Difference] {
            for design in [None, Some([1.25, 0.75]), Some([0.6, 0.4])] {
                let svg = reach_chart_svg(1.0, &phis, axis, design, "reach");
                parses(&svg);
                for label in ["φ = 0°", "φ = 60°", "φ = 90°", "φ = 120°", "φ = 180°"] {
                    // In the panel and on the curve.
                    assert!(
                        svg.matches(label).count() >= 2,
                        "{axis:?} {design:?} {label}"
                    );
                }
                assert!(svg.contains(axis.equation()));
                assert_eq!(svg.contains("design line"), design.is_some());
            }
        }
    }

    #[test]
    fn bad_input_gives_a_document_that_says_so() {
        for svg in [
            phi_chart_svg(f64::NAN, 1.0, 1.0, "x"),
            phi_chart_svg(1.0, -1.0, 1.0, "x"),
            phi_chart_svg(1.0, 0.0, 1.0, "x"),
            reach_chart_svg(0.0, &[0.0], ReachAxis::Sum, None, "x"),
            reach_chart_svg(f64::INFINITY, &[], ReachAxis::Difference, None, "x"),
        ] {
            parses(&svg);
            assert!(svg.contains("no chart"));
        }
        // Odd angles and a bad design are left out, not fatal.
        let svg = reach_chart_svg(
            1.0,
            &[f64::NAN, 1e9, -3.0],
            ReachAxis::Sum,
            Some([f64::NAN, 1.0]),
            "x",
        );
        parses(&svg);
        assert!(!svg.contains("design line"));
        // Extreme but valid sizes still parse.
        parses(&phi_chart_svg(1e-9, 1e6, 1e-6, "x"));
        parses(&phi_chart_svg(1e6, 1e-6, 1e-6, "x"));
        parses(&reach_chart_svg(
            1e-9,
            &[0.5],
            ReachAxis::Difference,
            Some([1e6, 1.0]),
            "x",
        ));
    }

    /// Pixels: the amber of the exact set where only the exact set is, white where neither.
    #[test]
    fn the_missed_region_is_amber_and_outside_is_white() {
        let svg = phi_chart_svg(1.0, 1.25, 0.75, "pixels");
        let pixmap = crate::raster::render_pixmap(&svg).expect("renders");
        let k = base_radius(1.0);
        let (top, _) = nice_top(k + 2.0, 8.0);
        let plot = Plot::new(-180.0, 180.0, 0.0, top);
        let rgb = |(x, y): (f64, f64)| {
            let c = pixmap
                .pixel(x.round() as u32, y.round() as u32)
                .expect("on the picture");
            [c.red(), c.green(), c.blue()]
        };
        // φ = −40°, l3 = 0.4 (clear of the label and the guides): ρ ≈ 0.37, in the exact set,
        // below |l1 − l2| = 0.5.
        let amber = rgb(plot.px(-40.0, 0.4));
        let want = [1, 3, 5].map(|i| {
            let c = u8::from_str_radix(&EXACT_FILL[i..i + 2], 16).expect("hex");
            255.0 * (1.0 - EXACT_OPACITY) + f64::from(c) * EXACT_OPACITY
        });
        for (got, want) in amber.iter().zip(want) {
            assert!(
                (f64::from(*got) - want).abs() <= 14.0,
                "{amber:?} vs {want:?}"
            );
        }
        // φ = 150°, l3 near the top: ρ > l1 + l2, outside.
        let white = rgb(plot.px(150.0, top * 0.9));
        assert!(white.iter().all(|&c| c >= 240), "{white:?}");
    }

    #[test]
    fn where_rho_is_h() {
        let k = base_radius(1.0);
        assert_eq!(l3_where_rho_is(k, 0.0, 0.5).len(), 2);
        for l3 in l3_where_rho_is(k, 1.0, 0.9) {
            assert!((rho(k, l3, 1.0) - 0.9).abs() < 1e-12);
        }
        assert!(l3_where_rho_is(k, PI / 2.0, 0.1).is_empty());
        // The least l1 + l2 for a ρ below |l1 − l2| matches the exact ρ-set's ends.
        let (big_r, r) = (0.8, 0.5);
        let set = exact_rho_set(big_r, r);
        assert!((least_sum(set[0][1], r) - big_r).abs() < 1e-12, "{set:?}");
        assert_eq!(phi_colour(0.0), "#6a1b9a");
        assert_eq!(phi_colour(PI), "#827717");
        assert_eq!(short(-0.5), "−0.5");
        assert_eq!(
            intervals_text(&[[0.0, 1.5], [2.0, 2.57735]]),
            "[0, 1.5] ∪ [2, 2.577]"
        );
    }
}
