//! The furniture every picture's page shares, written with the [`SvgWriter`]: the heading
//! (title and subtitles), the frame of the plot area, the panel beside the plot with its
//! headings, legend rows and notes, and the colours more than one picture uses. The axes are in
//! [`crate::axes`].

use crate::svg_writer::{SvgWriter, n};
use crate::text::truncate;

/// Ticks, tick marks, the frame of the plot and of the colour bar.
pub(crate) const INK: &str = "#222222";
/// The amber of a workspace region (and of the exact sets of the charts).
pub(crate) const REGION_FILL: &str = "#ffb000";
/// Its opacity in the workspace picture.
pub(crate) const REGION_OPACITY: f64 = 0.45;
/// The outline of a workspace region.
pub(crate) const REGION_STROKE: &str = "#a86f00";

/// A rectangle of the page: top left corner, width and height, pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    /// Left edge.
    pub(crate) x: f64,
    /// Top edge.
    pub(crate) y: f64,
    /// Width.
    pub(crate) w: f64,
    /// Height.
    pub(crate) h: f64,
}

impl Rect {
    /// The right edge.
    pub(crate) fn right(&self) -> f64 {
        self.x + self.w
    }

    /// The bottom edge.
    pub(crate) fn bottom(&self) -> f64 {
        self.y + self.h
    }

    /// The centre.
    pub(crate) fn centre(&self) -> (f64, f64) {
        (self.x + self.w / 2.0, self.y + self.h / 2.0)
    }
}

/// The title of a picture `width` pixels wide as it is shown: trimmed, and cut (with an
/// ellipsis) to what fits at the smallest title size.
pub(crate) fn title_line(title: &str, width: f64) -> String {
    truncate(title.trim(), (width / 6.6) as usize)
}

/// The visible heading, centred: `title` in bold, at most 18 px and smaller if it is long, at
/// the top; under it up to two `subtitles` lines in grey (empty ones left out).
pub(crate) fn heading(w: &mut SvgWriter, title: &str, subtitles: &[&str]) {
    let width = w.width();
    let chars = title.chars().count().max(1) as f64;
    let size = (width * 1.7 / chars).clamp(9.0, 18.0);
    w.text(
        width / 2.0,
        26.0,
        &format!(
            r#"text-anchor="middle" font-size="{}" font-weight="bold""#,
            n(size)
        ),
        title,
    );
    let lines = subtitles.iter().map(|s| s.trim()).filter(|s| !s.is_empty());
    for (i, line) in lines.take(2).enumerate() {
        w.text(
            width / 2.0,
            46.0 + 16.0 * i as f64,
            r##"text-anchor="middle" font-size="12" fill="#444444""##,
            &truncate(line, (width / 6.4) as usize),
        );
    }
}

/// The frame of the plot area `plot`, drawn over the drawing.
pub(crate) fn plot_frame(w: &mut SvgWriter, plot: Rect) {
    w.rect(
        plot.x,
        plot.y,
        plot.w,
        plot.h,
        &format!(r#"fill="none" stroke="{INK}" stroke-width="1""#),
    );
}

/// A legend sample: a filled swatch 30 × 14 px, its left edge at `x`, centred on `y`.
pub(crate) fn swatch(w: &mut SvgWriter, x: f64, y: f64, attrs: &str) {
    w.rect(x, y - 7.0, 30.0, 14.0, attrs);
}

/// A legend sample: a line 30 px long from `x`, at `y`.
pub(crate) fn line_sample(w: &mut SvgWriter, x: f64, y: f64, attrs: &str) {
    w.line((x, y), (x + 30.0, y), attrs);
}

/// The panel beside a plot: a light box holding the legend and the numbers, with its text cut
/// to `chars` characters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Panel {
    /// Where it is.
    pub(crate) rect: Rect,
    /// The most characters a line of its text has.
    pub(crate) chars: usize,
}

impl Panel {
    /// The left edge of its text.
    pub(crate) fn left(&self) -> f64 {
        self.rect.x + 10.0
    }

    /// Its box.
    pub(crate) fn draw(&self, w: &mut SvgWriter) {
        let r = self.rect;
        w.rect(
            r.x,
            r.y,
            r.w,
            r.h,
            r##"fill="#fafafa" stroke="#bbbbbb" rx="4""##,
        );
    }

    /// A bold heading at `y`.
    pub(crate) fn heading(&self, w: &mut SvgWriter, y: f64, text: &str) {
        w.text(
            self.left(),
            y,
            r#"font-size="13" font-weight="bold""#,
            &truncate(text, self.chars),
        );
    }

    /// A legend row at `y`: a sample drawn by `sample` (given its left edge and `y`; 30 px
    /// wide, as [`swatch`] and [`line_sample`]), `text` to its right.
    pub(crate) fn row(
        &self,
        w: &mut SvgWriter,
        y: f64,
        text: &str,
        sample: impl FnOnce(&mut SvgWriter, f64, f64),
    ) {
        sample(w, self.left(), y);
        w.text(
            self.left() + 38.0,
            y + 4.0,
            r#"font-size="12""#,
            &truncate(text, self.chars),
        );
    }

    /// A line of text at `y`, `indent` pixels in, 12 px with `attrs` added (colour, weight).
    pub(crate) fn note(&self, w: &mut SvgWriter, y: f64, indent: f64, attrs: &str, text: &str) {
        let space = if attrs.is_empty() { "" } else { " " };
        w.text(
            self.left() + indent,
            y,
            &format!(r#"font-size="12"{space}{attrs}"#),
            &truncate(text, self.chars),
        );
    }

    /// A line of small text at `y` in the colour `fill` (an explanation, a footnote; the
    /// caller wraps it, at about a sixth more characters than [`chars`](Panel::chars)).
    pub(crate) fn small(&self, w: &mut SvgWriter, y: f64, fill: &str, text: &str) {
        w.text(
            self.left(),
            y,
            &format!(r#"font-size="11" fill="{fill}""#),
            text,
        );
    }
}
