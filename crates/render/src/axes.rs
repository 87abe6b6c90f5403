//! The axes of every plot: the arithmetic of "nice" steps (1, 2 or 5 × 10^k), tick positions
//! and their labels, and the drawing of grid, tick marks, tick labels and axis names
//! ([`draw`]), the same in every picture.

use crate::page::{INK, Rect};
use crate::svg_writer::{SvgWriter, n};
use crate::text::{Digits, number_with};

/// The nice step (1, 2 or 5 × 10^k) nearest (by ratio) to `span / target`, or `None` if the
/// span is not positive and finite.
pub(crate) fn nice_step(span: f64, target: f64) -> Option<f64> {
    if !(span.is_finite() && span > 0.0 && target.is_finite() && target >= 1.0) {
        return None;
    }
    let raw = span / target;
    let exp = raw.log10().floor();
    let base = 10f64.powf(exp);
    let ratio = |s: f64| (s / raw).ln().abs();
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * base)
        .min_by(|a, b| ratio(*a).total_cmp(&ratio(*b)))
        .unwrap_or(base);
    (step.is_finite() && step > 0.0).then_some(step)
}

/// The multiples of `step` in `[lo, hi]`, at most `max` of them.
pub(crate) fn ticks(lo: f64, hi: f64, step: f64, max: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0 && lo <= hi) {
        return Vec::new();
    }
    let first = (lo / step).ceil();
    let mut out = Vec::new();
    for k in 0..max {
        let v = (first + k as f64) * step;
        if v > hi + step * 1e-9 {
            break;
        }
        out.push(v);
    }
    out
}

/// Decimals that show multiples of `step` exactly (for 1/2/5 × 10^k steps).
pub(crate) fn decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    let d = -(step.log10() + 1e-9).floor();
    if d <= 0.0 { 0 } else { (d as usize).min(12) }
}

/// `v` with `decimals` decimals, never `−0`, with a true minus sign: the text's one number
/// formatter at [`Digits::Decimals`].
pub(crate) fn label(v: f64, decimals: usize) -> String {
    number_with(v, Digits::Decimals(decimals))
}

/// A tick of an axis: where it is on the page and what it says.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Tick {
    /// The pixel along the axis: x for the horizontal axis, y for the vertical one.
    pub(crate) at: f64,
    /// Its label.
    pub(crate) label: String,
    /// Whether it is the axis's zero (its grid line is drawn darker).
    pub(crate) zero: bool,
}

/// The ticks at the multiples of `step` in `[lo, hi]` (at most `max`), labelled with the
/// decimals the step needs and `suffix` (`°`), placed by `pixel`; values `pixel` gives no place
/// to (off the page) are left out.
pub(crate) fn ticks_along(
    lo: f64,
    hi: f64,
    step: f64,
    max: usize,
    suffix: &str,
    pixel: impl Fn(f64) -> Option<f64>,
) -> Vec<Tick> {
    let decimals = decimals(step);
    let zero = label(0.0, decimals);
    ticks(lo, hi, step, max)
        .into_iter()
        .filter_map(|v| {
            let text = label(v, decimals);
            pixel(v).map(|at| Tick {
                at,
                zero: text == zero,
                label: format!("{text}{suffix}"),
            })
        })
        .collect()
}

/// The axes of one plot, for [`draw`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axes<'a> {
    /// The plot area.
    pub(crate) plot: Rect,
    /// The ticks of the horizontal axis, under the plot.
    pub(crate) x: Vec<Tick>,
    /// The ticks of the vertical axis, left of the plot.
    pub(crate) y: Vec<Tick>,
    /// Whether grid lines cross the plot at the ticks.
    pub(crate) grid: bool,
    /// The name of the horizontal axis, under its tick labels.
    pub(crate) x_name: &'a str,
    /// The name of the vertical axis.
    pub(crate) y_name: &'a str,
    /// The x of the vertical axis's name (its centre), left of the tick labels.
    pub(crate) y_name_x: f64,
}

/// Light grid lines.
const GRID: &str = "#e4e4e4";
/// The grid line of an axis's zero.
const GRID_ZERO: &str = "#b0b0b0";

/// Draws `axes`: grid lines (if asked; the zero's darker), tick marks 5 px long outside the
/// plot, tick labels at 11 px, and the names in italic at 13 px, the vertical one turned a
/// quarter turn unless it is one letter. Draw it before the plot's contents, which go over the
/// grid.
pub(crate) fn draw(w: &mut SvgWriter, axes: &Axes) {
    let p = axes.plot;
    let (right, bottom) = (p.right(), p.bottom());
    let tick = format!(r#"stroke="{INK}" stroke-width="1""#);
    let grid = |zero: bool| {
        format!(
            r#"stroke="{}" stroke-width="1""#,
            if zero { GRID_ZERO } else { GRID }
        )
    };
    for t in &axes.x {
        if axes.grid {
            w.line((t.at, p.y), (t.at, bottom), &grid(t.zero));
        }
        w.line((t.at, bottom), (t.at, bottom + 5.0), &tick);
        w.text(
            t.at,
            bottom + 18.0,
            r#"text-anchor="middle" font-size="11""#,
            &t.label,
        );
    }
    for t in &axes.y {
        if axes.grid {
            w.line((p.x, t.at), (right, t.at), &grid(t.zero));
        }
        w.line((p.x - 5.0, t.at), (p.x, t.at), &tick);
        w.text(
            p.x - 8.0,
            t.at + 4.0,
            r#"text-anchor="end" font-size="11""#,
            &t.label,
        );
    }
    let name = r#"text-anchor="middle" font-size="13" font-style="italic""#;
    w.text(p.centre().0, bottom + 40.0, name, axes.x_name);
    let (x, y) = (axes.y_name_x, p.centre().1);
    if axes.y_name.chars().count() == 1 {
        w.text(x, y + 4.0, name, axes.y_name);
    } else {
        w.text(
            x,
            y,
            &format!(r#"{name} transform="rotate(-90 {} {})""#, n(x), n(y)),
            axes.y_name,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_nice() {
        assert_eq!(nice_step(10.0, 5.0), Some(2.0));
        assert_eq!(nice_step(4.4, 6.0), Some(1.0));
        assert_eq!(nice_step(0.9, 6.0), Some(0.2));
        assert_eq!(nice_step(3.0, 6.0), Some(0.5));
        assert_eq!(nice_step(2.04, 9.0), Some(0.2));
        assert_eq!(nice_step(8.0, 9.0), Some(1.0));
        assert_eq!(nice_step(0.0, 6.0), None);
        assert_eq!(nice_step(f64::NAN, 6.0), None);
    }

    #[test]
    fn ticks_and_labels() {
        let t = ticks(-1.3, 2.1, 0.5, 100);
        assert_eq!(t, vec![-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]);
        assert_eq!(decimals(0.5), 1);
        assert_eq!(decimals(2.0), 0);
        assert_eq!(decimals(0.01), 2);
        assert_eq!(label(-0.0, 1), "0.0");
        assert_eq!(label(-0.5, 1), "\u{2212}0.5");
        assert_eq!(label(1.0, 0), "1");
        assert!(ticks(0.0, 1.0, 1e-300, 10).len() == 10);
    }
}
