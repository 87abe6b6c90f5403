//! Text for people: the one number formatter and the one XML escaper of the pictures, public
//! so that every other part of the project that writes numbers or markup for a reader can use
//! the same rules; and the crate's own helpers for fitting text into a picture (truncation,
//! wrapping, the font list).
//!
//! # Numbers
//!
//! [`number`] and [`number_with`] write a number for a reader (pictures, terminal text, HTML):
//!
//! - a negative number starts with the true minus sign `−` (U+2212), also in an exponent
//!   (`1.5e−7`), never the ASCII hyphen `-`;
//! - a number that is written as zero has no sign: `−0.0`, and `−0.0004` at two decimals, are
//!   `0` and `0.00`, never `−0`;
//! - [`Digits`] says how many digits: a number of significant digits, or of decimals, and
//!   whether trailing zeros after the decimal point are trimmed (`2.50` → `2.5`, `3.00` → `3`);
//! - non-finite values are `∞`, `−∞` and `NaN`.
//!
//! Machine-read output (CSV, JSON) wants an ASCII minus and every digit; it does not go through
//! these functions. Numbers in SVG attributes (coordinates, sizes) are not text for people
//! either: the SVG writer formats them itself, with two decimals and an ASCII minus, as SVG
//! requires.
//!
//! # Markup
//!
//! [`escape_xml`] makes text safe as XML (and HTML) content or attribute value, on one line;
//! [`escape_xml_lines`] does the same keeping line breaks and tabs (for `<pre>`). Both escape
//! `& < > " '` and drop the characters XML 1.0 forbids; they differ only in what becomes of
//! `\t`, `\n` and `\r` (see [`Lines`]), and share one core, [`escape_xml_with`].

/// The font families of every text of every picture, most wanted first.
pub(crate) const FONTS: &str = "DejaVu Sans, Arial, Helvetica, sans-serif";

/// The font families of the symbols set in italic in the pictures' text (`l1`, `L`, …): a serif
/// italic, whose `l` has a tail and cannot be read as `I`, `1` or `|` (see the SVG writer).
/// DejaVu Serif Italic is in Debian's `fonts-dejavu-extra`; with `fonts-dejavu-core` alone the
/// rasteriser takes the upright DejaVu Serif, whose `l` has serifs and is as unambiguous.
pub(crate) const SYMBOL_FONTS: &str = "DejaVu Serif, Georgia, Times New Roman, serif";

/// How many digits [`number_with`] writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Digits {
    /// This many significant digits (at least one), trailing zeros trimmed: `10.5`, `0.07735`,
    /// `2577`. Magnitudes from 10⁻³ up to (not including) 10⁶ are written in fixed notation,
    /// which keeps every digit before the decimal point (`12346` at four digits); the others
    /// in scientific notation with the same digits: `1.5e−7`, `2.5e6`.
    Significant(usize),
    /// Exactly this many decimals, trailing zeros kept, so that the labels of one axis line
    /// up: `0.0`, `0.5`, `1.0`.
    Decimals(usize),
    /// At most this many decimals, trailing zeros (and a bare decimal point) trimmed: `3`,
    /// `2.25`, `0.333333`.
    AtMostDecimals(usize),
}

/// The pictures' number: [`number_with`] at four significant digits, the precision of every
/// value a picture writes in its text (`area = 10.48`, `P = (−0.5576, −0.3219)`, `1e−5`).
///
/// ```
/// use handsynth_render::text::number;
///
/// assert_eq!(number(10.503_61), "10.5");
/// assert_eq!(number(-0.557_63), "\u{2212}0.5576");
/// assert_eq!(number(-0.0), "0");
/// assert_eq!(number(123.0), "123");
/// assert_eq!(number(-0.000_01), "\u{2212}1e\u{2212}5");
/// assert_eq!(number(2.5e7), "2.5e7");
/// ```
pub fn number(v: f64) -> String {
    number_with(v, Digits::Significant(4))
}

/// `v` written for a reader with `digits` (the rules are in the [module's
/// documentation](self)): a true minus sign, no sign on zero, `∞`/`−∞`/`NaN` when not finite.
///
/// ```
/// use handsynth_render::text::{Digits, number_with};
///
/// assert_eq!(number_with(-0.5, Digits::Decimals(1)), "\u{2212}0.5");
/// assert_eq!(number_with(-0.0001, Digits::Decimals(2)), "0.00");
/// assert_eq!(number_with(2.0, Digits::Decimals(1)), "2.0");
/// assert_eq!(number_with(2.250, Digits::AtMostDecimals(6)), "2.25");
/// assert_eq!(number_with(1.0 / 3.0, Digits::AtMostDecimals(6)), "0.333333");
/// assert_eq!(number_with(f64::NEG_INFINITY, Digits::Significant(4)), "\u{2212}∞");
/// ```
pub fn number_with(v: f64, digits: Digits) -> String {
    if v.is_nan() {
        return "NaN".to_owned();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "\u{2212}∞" }.to_owned();
    }
    // From 1e15 up a fixed-point form is all integer digits, most of them not the value's
    // (f64 has 17 significant ones; `--phi 1e300` printed 301 digits): the exponent form says
    // what the value is.
    if v.abs() >= 1e15 {
        // Rust's shortest form that reads back as `v`: `1e300`, not `1.0000000000000001e300`.
        return true_minus(&format!("{v:e}"));
    }
    let ascii = match digits {
        Digits::Decimals(d) => format!("{v:.d$}"),
        Digits::AtMostDecimals(d) => trim_zeros(&format!("{v:.d$}")),
        Digits::Significant(s) => significant(v, s.max(1)),
    };
    true_minus(&ascii)
}

/// `v` to `s` significant digits, trailing zeros trimmed, with ASCII signs (see
/// [`Digits::Significant`]).
fn significant(v: f64, s: usize) -> String {
    if v == 0.0 {
        return "0".to_owned();
    }
    let magnitude = v.abs().log10().floor();
    if (-3.0..6.0).contains(&magnitude) {
        // `magnitude` is an integer from −3 to 5 here.
        let decimals = (s as f64 - 1.0 - magnitude).max(0.0) as usize;
        trim_zeros(&format!("{v:.decimals$}"))
    } else {
        let mantissa_decimals = s - 1;
        let text = format!("{v:.mantissa_decimals$e}");
        match text.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim_zeros(mantissa)),
            None => text,
        }
    }
}

/// `text` (a number with ASCII signs) without the zeros that end its fraction, nor a decimal
/// point left bare.
fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text.to_owned()
    }
}

/// `text` (a number with ASCII signs) with every `-` made a true minus, and no sign at all if
/// every digit is zero.
fn true_minus(text: &str) -> String {
    let mantissa = text.split(['e', 'E']).next().unwrap_or(text);
    let zero = mantissa.chars().all(|c| matches!(c, '-' | '+' | '0' | '.'));
    if zero && text.starts_with('-') {
        text[1..].replace('-', "\u{2212}")
    } else {
        text.replace('-', "\u{2212}")
    }
}

/// What [`escape_xml_with`] does with tabs and line breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lines {
    /// One line: `\t`, `\n` and `\r` each become a space (the text of a picture, an attribute).
    Join,
    /// Line breaks and tabs kept, `\r` dropped (`\r\n` becomes `\n`): text in `<pre>`.
    Keep,
}

/// `text` made safe for XML (and HTML) content and attribute values, on one line: `&`, `<`,
/// `>`, `"` and `'` escaped (`&amp;`, `&lt;`, `&gt;`, `&quot;`, `&apos;`), tabs and line breaks
/// made spaces, and the characters XML 1.0 forbids (other control characters, U+FFFE, U+FFFF)
/// dropped. [`escape_xml_with`] with [`Lines::Join`].
///
/// ```
/// use handsynth_render::text::escape_xml;
///
/// assert_eq!(escape_xml("a<b & \"c\"\u{1}"), "a&lt;b &amp; &quot;c&quot;");
/// assert_eq!(escape_xml("two\nlines"), "two lines");
/// ```
pub fn escape_xml(text: &str) -> String {
    escape_xml_with(text, Lines::Join)
}

/// As [`escape_xml`], keeping line breaks and tabs, for preformatted text (`<pre>`):
/// [`escape_xml_with`] with [`Lines::Keep`].
///
/// It serves where `crates/cli/src/report/html.rs` has an escaper of its own, and differs
/// from that one only in writing `'` as `&apos;` (valid in HTML5 and XML) and in dropping
/// U+FFFE and U+FFFF, which XML forbids.
///
/// ```
/// use handsynth_render::text::escape_xml_lines;
///
/// assert_eq!(escape_xml_lines("x < 1\r\n\ty's"), "x &lt; 1\n\ty&apos;s");
/// ```
pub fn escape_xml_lines(text: &str) -> String {
    escape_xml_with(text, Lines::Keep)
}

/// The one XML escaper: `&`, `<`, `>`, `"`, `'` escaped, tabs and line breaks as `lines` says,
/// every other character XML 1.0 forbids dropped.
pub fn escape_xml_with(text: &str, lines: Lines) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match (c, lines) {
            ('&', _) => out.push_str("&amp;"),
            ('<', _) => out.push_str("&lt;"),
            ('>', _) => out.push_str("&gt;"),
            ('"', _) => out.push_str("&quot;"),
            ('\'', _) => out.push_str("&apos;"),
            ('\t' | '\n' | '\r', Lines::Join) => out.push(' '),
            ('\t' | '\n', Lines::Keep) => out.push(c),
            (c, _) if (c as u32) < 0x20 || c == '\u{fffe}' || c == '\u{ffff}' => {}
            (c, _) => out.push(c),
        }
    }
    out
}

/// `text` cut to at most `max` characters, with an ellipsis if cut.
pub(crate) fn truncate(text: &str, max: usize) -> String {
    if text.chars().count() <= max {
        text.to_owned()
    } else {
        let mut s: String = text.chars().take(max.saturating_sub(1)).collect();
        s.push('…');
        s
    }
}

/// Greedy word wrap at `width` characters (long words are cut).
pub(crate) fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(4);
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let word = truncate(word, width);
        let len = line.chars().count();
        if len > 0 && len + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(&word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cases of the formatters this one replaced (`short` of the workspace picture and the
    /// charts, `significant` of the heat map, `label` of the axes), with the true minus sign
    /// and trimmed exponents they now share.
    /// Noticed in issue 12's work: `--phi 1e300` printed all 301 integer digits in the title.
    #[test]
    fn huge_values_are_written_with_an_exponent_whatever_the_digits() {
        assert_eq!(number_with(1e300, Digits::AtMostDecimals(3)), "1e300");
        assert_eq!(number_with(-2.5e20, Digits::Decimals(2)), "\u{2212}2.5e20");
        assert_eq!(
            number_with(123_456.5, Digits::AtMostDecimals(3)),
            "123456.5"
        );
    }

    #[test]
    fn numbers_follow_one_contract() {
        assert_eq!(number(10.503_61), "10.5");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(-0.000_01), "\u{2212}1e\u{2212}5");
        assert_eq!(number(123.0), "123");
        assert_eq!(number(-0.5), "\u{2212}0.5");
        assert_eq!(number(2.577_35), "2.577");
        assert_eq!(number(0.077_350_27), "0.07735");
        assert_eq!(number(999_999.9), "1000000");
        assert_eq!(number(1.0e6), "1e6");
        assert_eq!(number(-1.234_56e-7), "\u{2212}1.235e\u{2212}7");
        assert_eq!(number(0.000_999_96), "1e\u{2212}3");
        assert_eq!(number(-0.001), "\u{2212}0.001");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(f64::INFINITY), "∞");
        assert_eq!(number_with(-0.0, Digits::Decimals(1)), "0.0");
        assert_eq!(number_with(-0.5, Digits::Decimals(1)), "\u{2212}0.5");
        assert_eq!(number_with(1.0, Digits::Decimals(0)), "1");
        assert_eq!(number_with(-0.004, Digits::Decimals(2)), "0.00");
        assert_eq!(number_with(-0.0004, Digits::AtMostDecimals(3)), "0");
        assert_eq!(number_with(-2.5, Digits::AtMostDecimals(3)), "\u{2212}2.5");
        assert_eq!(number_with(3.0, Digits::AtMostDecimals(6)), "3");
        assert_eq!(number_with(1234.6, Digits::Significant(2)), "1235");
        assert_eq!(number(12_345.6), "12346");
        assert_eq!(number_with(0.123_45, Digits::Significant(0)), "0.1");
        for v in [-1e300, -3.5, -1e-9, -f64::MIN_POSITIVE] {
            for digits in [
                Digits::Significant(4),
                Digits::Decimals(3),
                Digits::AtMostDecimals(3),
            ] {
                assert!(!number_with(v, digits).contains('-'), "{v} {digits:?}");
            }
        }
    }

    #[test]
    fn escaping_joins_or_keeps_lines_and_drops_what_xml_forbids() {
        assert_eq!(escape_xml("a<b & \"c\"\u{1}"), "a&lt;b &amp; &quot;c&quot;");
        assert_eq!(escape_xml("it's\tok\r\n"), "it&apos;s ok  ");
        assert_eq!(escape_xml("\u{fffe}x\u{ffff}\u{fffd}"), "x\u{fffd}");
        assert_eq!(escape_xml_lines("a\r\nb\tc\u{7}"), "a\nb\tc");
        assert_eq!(
            escape_xml_lines("<pre> & 'q'"),
            "&lt;pre&gt; &amp; &apos;q&apos;"
        );
    }

    #[test]
    fn truncating_and_wrapping() {
        assert_eq!(
            wrap("one two three four", 9),
            vec!["one two", "three", "four"]
        );
        assert_eq!(truncate("abcdef", 4), "abc…");
        assert_eq!(truncate("abc", 4), "abc");
    }
}
