//! The SVG document writer the pictures share: elements appended as text, one a line, with
//! coordinates through [`n`] and text escaped. Each picture adds its own marks in an `impl Doc`
//! block of its module.

use std::fmt::Write as _;

use crate::text::{escape, n};

/// An SVG document being written.
pub(crate) struct Doc {
    /// The text so far.
    pub(crate) out: String,
    /// Width of the white halo behind [`label`](Doc::label)s, pixels.
    pub(crate) halo: f64,
}

impl Doc {
    /// An empty document whose labels get a halo `halo` pixels wide.
    pub(crate) fn with_halo(halo: f64) -> Doc {
        Doc {
            out: String::new(),
            halo,
        }
    }

    /// An element, as written.
    pub(crate) fn push(&mut self, element: &str) {
        self.out.push_str(element);
        self.out.push('\n');
    }

    /// A text at `(x, y)`; `attrs` adds anchor, size, weight, colour.
    pub(crate) fn text(&mut self, x: f64, y: f64, attrs: &str, content: &str) {
        let _ = writeln!(
            self.out,
            r#"<text x="{}" y="{}" {attrs}>{}</text>"#,
            n(x),
            n(y),
            escape(content)
        );
    }

    /// A text with a white halo, legible over the drawing.
    pub(crate) fn label(&mut self, x: f64, y: f64, attrs: &str, content: &str) {
        let attrs = format!(
            r##"{attrs} stroke="#ffffff" stroke-width="{}" stroke-linejoin="round" paint-order="stroke""##,
            n(self.halo)
        );
        self.text(x, y, &attrs, content);
    }

    /// A line from `a` to `b`.
    pub(crate) fn line(&mut self, a: (f64, f64), b: (f64, f64), attrs: &str) {
        let _ = writeln!(
            self.out,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}" {attrs}/>"#,
            n(a.0),
            n(a.1),
            n(b.0),
            n(b.1)
        );
    }

    /// A circle about `c` of radius `r`.
    pub(crate) fn circle(&mut self, c: (f64, f64), r: f64, attrs: &str) {
        let _ = writeln!(
            self.out,
            r#"<circle cx="{}" cy="{}" r="{}" {attrs}/>"#,
            n(c.0),
            n(c.1),
            n(r)
        );
    }

    /// A rectangle with its top left corner at `(x, y)`.
    pub(crate) fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, attrs: &str) {
        let _ = writeln!(
            self.out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" {attrs}/>"#,
            n(x),
            n(y),
            n(w),
            n(h)
        );
    }
}
