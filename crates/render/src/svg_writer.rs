//! The SVG writer every picture of the crate uses: a document built as text, one element a
//! line, with
//!
//! - coordinates and sizes through [`n`] (two decimals, an ASCII minus, never `-0.00`);
//! - every text escaped ([`crate::text::escape_xml`]) and its symbols marked up ([`markup`]):
//!   the lengths `l`, `l1`, `l2`, `l3`, `L` are set in a serif italic, because in the
//!   pictures' sans-serif font `l1` reads as `I1` and `|l1 − l2|` as `||1 − l2|`;
//! - every `id` and every reference to one built from [`SvgOptions::id_prefix`], so that
//!   several pictures can share one HTML page without rewriting the finished text.
//!
//! The picture modules add their own marks with these elements; the furniture they share
//! (heading, plot frame, panel, legend rows) is in [`crate::page`], the axes in
//! [`crate::axes`].

use std::fmt::Write as _;

use crate::text::{FONTS, SYMBOL_FONTS, escape_xml};

/// What every picture's `*_svg_with` function takes beside its data.
///
/// `SvgOptions::default()` gives the document that the functions without `_with` write.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct SvgOptions {
    /// Put in front of every `id` of the document, and of every reference to one
    /// (`url(#…)`), with a `-` between: with the prefix `fig2` the clip path `plot-area` is
    /// `fig2-plot-area`. Ids are global to an HTML page, so pictures that share one need
    /// different prefixes. Empty (the default): the ids as they are.
    ///
    /// So that every id stays an XML name, each character other than ASCII letters, digits,
    /// `-`, `_` and `.` is written `_x` and its code point in hex and `_` (the prefix
    /// `phi-−45` gives `phi-_x2212_45-plot-area`), and a prefix that does not start with an
    /// ASCII letter or `_` gets a `_` in front (`2` gives `_2-plot-area`). Different prefixes
    /// give different ids.
    pub id_prefix: String,
}

impl SvgOptions {
    /// The options with `prefix` as [`id_prefix`](SvgOptions::id_prefix).
    pub fn with_id_prefix(prefix: impl Into<String>) -> SvgOptions {
        SvgOptions {
            id_prefix: prefix.into(),
        }
    }

    /// The id `name` in a document written with these options.
    pub(crate) fn id(&self, name: &str) -> String {
        if self.id_prefix.is_empty() {
            return name.to_owned();
        }
        let mut id = String::with_capacity(self.id_prefix.len() + name.len() + 2);
        if !self
            .id_prefix
            .starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
        {
            id.push('_');
        }
        for c in self.id_prefix.chars() {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                id.push(c);
            } else {
                let _ = write!(id, "_x{:04x}_", u32::from(c));
            }
        }
        id.push('-');
        id.push_str(name);
        id
    }
}

/// A number for an SVG attribute: two decimals, never `-0.00`.
pub(crate) fn n(v: f64) -> String {
    let s = format!("{v:.2}");
    if s == "-0.00" { "0.00".to_owned() } else { s }
}

/// Whether `word`, a run of ASCII letters and digits, is a symbol set in italic: `l` or `L`,
/// alone or followed by digits (`l1`, `l2`, `l3`, `L`).
fn is_symbol(word: &str) -> bool {
    let mut chars = word.chars();
    matches!(chars.next(), Some('l' | 'L')) && chars.all(|c| c.is_ascii_digit())
}

/// `text` as the content of an SVG `<text>`: escaped, with the letter of each symbol
/// ([`is_symbol`]) in a `<tspan>` of the serif italic [`SYMBOL_FONTS`]: `l1` becomes
/// `<tspan font-family="DejaVu Serif, …" font-style="italic">l</tspan>1`. Only whole words are
/// symbols: the `l` of `lines` or `Legend` is not. The text a reader copies or searches is
/// unchanged.
pub(crate) fn markup(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    let mut rest = text;
    while !rest.is_empty() {
        let word_len = rest
            .find(|c: char| !c.is_ascii_alphanumeric())
            .unwrap_or(rest.len());
        if word_len == 0 {
            let c = rest.chars().next().map_or(1, char::len_utf8);
            out.push_str(&escape_xml(&rest[..c]));
            rest = &rest[c..];
            continue;
        }
        let word = &rest[..word_len];
        if is_symbol(word) {
            let _ = write!(
                out,
                r#"<tspan font-family="{SYMBOL_FONTS}" font-style="italic">{}</tspan>{}"#,
                &word[..1],
                &word[1..]
            );
        } else {
            out.push_str(word);
        }
        rest = &rest[word_len..];
    }
    out
}

/// An SVG document being written.
pub(crate) struct SvgWriter {
    /// The text so far.
    out: String,
    /// Width of the white halo behind [`label`](SvgWriter::label)s, pixels.
    halo: f64,
    /// Width of the document, pixels.
    width: f64,
    /// The options: the id prefix.
    options: SvgOptions,
}

impl SvgWriter {
    /// A document of `width` × `height` pixels titled `title` (its `<title>`, for screen
    /// readers and tooltips; the visible title is [`crate::page::heading`]'s): its opening
    /// tag, with the fonts of [`FONTS`] at 12 px, and the `<title>`. Labels get a halo `halo`
    /// pixels wide.
    pub(crate) fn open(
        width: f64,
        height: f64,
        title: &str,
        options: &SvgOptions,
        halo: f64,
    ) -> SvgWriter {
        let mut w = SvgWriter {
            out: String::new(),
            halo,
            width,
            options: options.clone(),
        };
        let _ = writeln!(
            w.out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="{FONTS}" font-size="12">"#,
        );
        let _ = writeln!(w.out, "<title>{}</title>", escape_xml(title));
        w
    }

    /// The width of the document, pixels.
    pub(crate) fn width(&self) -> f64 {
        self.width
    }

    /// The document's id `name` (with the prefix of the options).
    pub(crate) fn id(&self, name: &str) -> String {
        self.options.id(name)
    }

    /// A reference to the id `name`: `url(#…)`.
    pub(crate) fn url(&self, name: &str) -> String {
        format!("url(#{})", self.id(name))
    }

    /// The definitions `items` (each an element built with [`id`](SvgWriter::id)s of this
    /// document), in one `<defs>`.
    pub(crate) fn defs(&mut self, items: &[String]) {
        let _ = writeln!(self.out, "<defs>{}</defs>", items.concat());
    }

    /// A clip path `name` of the rectangle at `(x, y)` of `w` × `h`, for [`defs`](Self::defs).
    pub(crate) fn clip_rect(&self, name: &str, x: f64, y: f64, w: f64, h: f64) -> String {
        format!(
            r#"<clipPath id="{}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
            self.id(name),
            n(x),
            n(y),
            n(w),
            n(h)
        )
    }

    /// The white background of the whole document.
    pub(crate) fn background(&mut self) {
        self.push(r##"<rect x="0" y="0" width="100%" height="100%" fill="#ffffff"/>"##);
    }

    /// Opens a group clipped to the clip path `name`; [`end_group`](Self::end_group) closes it.
    pub(crate) fn clipped(&mut self, name: &str) {
        let _ = writeln!(self.out, r#"<g clip-path="{}">"#, self.url(name));
    }

    /// Closes a group.
    pub(crate) fn end_group(&mut self) {
        self.push("</g>");
    }

    /// An element, as written.
    pub(crate) fn push(&mut self, element: &str) {
        self.out.push_str(element);
        self.out.push('\n');
    }

    /// A text at `(x, y)`; `attrs` adds anchor, size, weight, colour. The content is escaped
    /// and its symbols marked up ([`markup`]).
    pub(crate) fn text(&mut self, x: f64, y: f64, attrs: &str, content: &str) {
        let space = if attrs.is_empty() { "" } else { " " };
        let _ = writeln!(
            self.out,
            r#"<text x="{}" y="{}"{space}{attrs}>{}</text>"#,
            n(x),
            n(y),
            markup(content)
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

    /// A polyline (or closed polygon) through `points`; nothing for fewer than two.
    pub(crate) fn poly(&mut self, points: &[(f64, f64)], closed: bool, attrs: &str) {
        if points.len() < 2 {
            return;
        }
        let list: Vec<String> = points
            .iter()
            .map(|p| format!("{},{}", n(p.0), n(p.1)))
            .collect();
        let tag = if closed { "polygon" } else { "polyline" };
        let _ = writeln!(self.out, r#"<{tag} points="{}" {attrs}/>"#, list.join(" "));
    }

    /// A path of the path data `d` (built with [`n`]); nothing if `d` is empty.
    pub(crate) fn path(&mut self, d: &str, attrs: &str) {
        if !d.is_empty() {
            let _ = writeln!(self.out, r#"<path d="{d}" {attrs}/>"#);
        }
    }

    /// An image at `(x, y)` of `w` × `h` from the URL `href` (a `data:` URL: nothing is
    /// fetched).
    pub(crate) fn image(&mut self, x: f64, y: f64, w: f64, h: f64, attrs: &str, href: &str) {
        let _ = writeln!(
            self.out,
            r#"<image x="{}" y="{}" width="{}" height="{}" {attrs} href="{}"/>"#,
            n(x),
            n(y),
            n(w),
            n(h),
            escape_xml(href)
        );
    }

    /// The finished document.
    pub(crate) fn finish(mut self) -> String {
        self.push("</svg>");
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_have_two_decimals_and_no_negative_zero() {
        assert_eq!(n(-0.001), "0.00");
        assert_eq!(n(-1.5), "-1.50");
        assert_eq!(n(800.0), "800.00");
    }

    #[test]
    fn symbols_are_set_in_serif_italic_and_nothing_else_is() {
        let italic = |l: &str| {
            format!(r#"<tspan font-family="{SYMBOL_FONTS}" font-style="italic">{l}</tspan>"#)
        };
        assert_eq!(
            markup("|l1 − l2|"),
            format!("|{}1 − {}2|", italic("l"), italic("l"))
        );
        assert_eq!(
            markup("l3 = L/√3"),
            format!("{}3 = {}/√3", italic("l"), italic("L"))
        );
        assert_eq!(markup("Legend, lines, all, l1x"), "Legend, lines, all, l1x");
        assert_eq!(markup("P & <Q>"), "P &amp; &lt;Q&gt;");
        assert_eq!(markup("E1 C1C2C3"), "E1 C1C2C3");
    }

    /// The rasteriser honours the symbols' font: `l1` through [`SvgWriter::text`] is not the
    /// sans-serif `l1` (whose `l` is a bare stroke, like `I` and `|`).
    #[test]
    fn the_symbols_font_reaches_the_pixels() {
        let picture = |write: &dyn Fn(&mut SvgWriter)| {
            let mut w = SvgWriter::open(80.0, 60.0, "l", &SvgOptions::default(), 1.0);
            w.background();
            write(&mut w);
            let pixmap = crate::raster::render_pixmap(&w.finish()).expect("renders");
            pixmap.data().to_vec()
        };
        let marked = picture(&|w| w.text(10.0, 45.0, r#"font-size="40""#, "l1"));
        let plain = picture(&|w| w.push(r#"<text x="10" y="45" font-size="40">l1</text>"#));
        let blank = picture(&|_| {});
        assert_ne!(plain, blank, "the text is drawn at all");
        assert_ne!(marked, plain, "the symbol's l is set in another font");
    }

    #[test]
    fn ids_carry_the_prefix_as_an_xml_name() {
        assert_eq!(SvgOptions::default().id("plot-area"), "plot-area");
        assert_eq!(
            SvgOptions::with_id_prefix("fig2").id("plot-area"),
            "fig2-plot-area"
        );
        assert_eq!(
            SvgOptions::with_id_prefix("2 <x>").id("a"),
            "_2_x0020__x003c_x_x003e_-a"
        );
        assert_eq!(
            SvgOptions::with_id_prefix("phi-\u{2212}45").id("plot-area"),
            "phi-_x2212_45-plot-area"
        );
        assert_ne!(
            SvgOptions::with_id_prefix("a+b").id("c"),
            SvgOptions::with_id_prefix("a\u{2212}b").id("c")
        );
        let w = SvgWriter::open(10.0, 10.0, "t", &SvgOptions::with_id_prefix("p"), 1.0);
        assert_eq!(w.url("clip"), "url(#p-clip)");
    }
}
