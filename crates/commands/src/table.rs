//! The renderings every answer shares: one [`Table`] type written as aligned text, CSV,
//! Markdown or LaTeX; JSON; and the number and list formats of the text.

use serde::Serialize;

use handsynth_render::text::{Digits, number_with};

use crate::error::{Error, Result};

/// Terminal width the text layouts keep to.
pub const TEXT_WIDTH: usize = 80;

/// A table of strings with a header row.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// The header row.
    pub headers: Vec<String>,
    /// The rows, each as long as the header.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these headers and no rows.
    pub fn new(headers: &[&str]) -> Table {
        Table {
            headers: headers.iter().map(|h| (*h).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// Adds a row.
    pub fn push(&mut self, row: Vec<String>) {
        debug_assert_eq!(row.len(), self.headers.len());
        self.rows.push(row);
    }

    /// Columns padded to their widest cell, two spaces apart, a rule under the header.
    pub fn to_text(&self) -> String {
        let widths: Vec<usize> = (0..self.headers.len())
            .map(|i| {
                std::iter::once(&self.headers[i])
                    .chain(self.rows.iter().map(|r| &r[i]))
                    .map(|c| c.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let line = |cells: &[String]| {
            let mut s = String::new();
            for (i, (cell, w)) in cells.iter().zip(&widths).enumerate() {
                if i + 1 == cells.len() {
                    s.push_str(cell);
                } else {
                    s.push_str(cell);
                    s.push_str(&" ".repeat(w - cell.chars().count() + 2));
                }
            }
            s.trim_end().to_owned() + "\n"
        };
        let mut out = line(&self.headers);
        let rule: Vec<String> = widths.iter().map(|w| "-".repeat(*w)).collect();
        out.push_str(&line(&rule));
        for row in &self.rows {
            out.push_str(&line(row));
        }
        out
    }

    /// The table as CSV, a header row first.
    pub fn to_csv(&self) -> Result<String> {
        let mut writer = csv::Writer::from_writer(Vec::new());
        writer.write_record(&self.headers)?;
        for row in &self.rows {
            writer.write_record(row)?;
        }
        let bytes = writer
            .into_inner()
            .map_err(|e| Error::internal("writing CSV", e))?;
        String::from_utf8(bytes).map_err(|e| Error::internal("writing CSV", e))
    }

    /// The table as a Markdown table.
    pub fn to_markdown(&self) -> String {
        let escape = |c: &String| c.replace('|', "\\|");
        let mut out = format!(
            "| {} |\n|{}|\n",
            self.headers
                .iter()
                .map(escape)
                .collect::<Vec<_>>()
                .join(" | "),
            self.headers
                .iter()
                .map(|_| "---")
                .collect::<Vec<_>>()
                .join("|")
        );
        for row in &self.rows {
            out.push_str(&format!(
                "| {} |\n",
                row.iter().map(escape).collect::<Vec<_>>().join(" | ")
            ));
        }
        out
    }

    /// The table as a LaTeX `tabular`.
    pub fn to_tex(&self) -> String {
        let row = |cells: &[String]| {
            cells
                .iter()
                .map(|c| tex_escape(c))
                .collect::<Vec<_>>()
                .join(" & ")
                + " \\\\\n"
        };
        let mut out = format!(
            "\\begin{{tabular}}{{{}}}\n\\hline\n",
            "l".repeat(self.headers.len())
        );
        out.push_str(&row(&self.headers));
        out.push_str("\\hline\n");
        for r in &self.rows {
            out.push_str(&row(r));
        }
        out.push_str("\\hline\n\\end{tabular}\n");
        out
    }
}

/// Escapes LaTeX's special characters and spells the Unicode the tables use as math, so that
/// every table is ASCII and compiles with plain pdflatex. A character with no spelling here is
/// written `[U+XXXX]`: visible, never dropped.
pub fn tex_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '\\' => out.push_str("\\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(ch);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            '…' => out.push_str("\\ldots{}"),
            '—' => out.push_str("---"),
            '–' => out.push_str("--"),
            c if c.is_ascii() => out.push(c),
            c => match tex_math(c) {
                Some(math) => {
                    out.push('$');
                    out.push_str(math);
                    out.push('$');
                }
                None => out.push_str(&format!("[U+{:04X}]", u32::from(c))),
            },
        }
    }
    out
}

/// The math-mode spelling of a character the tables print.
fn tex_math(c: char) -> Option<&'static str> {
    Some(match c {
        '≤' => "\\le",
        '≥' => "\\ge",
        '≠' => "\\ne",
        '≈' => "\\approx",
        '±' => "\\pm",
        '−' => "-",
        '×' => "\\times",
        '·' => "\\cdot",
        '°' => "^\\circ",
        '∪' => "\\cup",
        '∩' => "\\cap",
        '∅' => "\\emptyset",
        '∈' => "\\in",
        '∞' => "\\infty",
        '√' => "\\surd",
        '→' => "\\to",
        '²' => "^2",
        '³' => "^3",
        'λ' => "\\lambda",
        'Σ' => "\\Sigma",
        'π' => "\\pi",
        'φ' => "\\varphi",
        'ρ' => "\\rho",
        'σ' => "\\sigma",
        'θ' => "\\theta",
        'ψ' => "\\psi",
        _ => return None,
    })
}

/// The `l3` ranges of the report and the exact ones as CSV, one interval a row:
/// `phi_deg,kind,lo,hi` (`kind`: `report`, `exact`, `missed_by_report`,
/// `wrongly_admitted_by_report`; an empty set has no row), and `extra` columns with the same
/// value on every row of an orientation.
pub fn ranges_csv(
    sides: &[(f64, &handsynth_workspace::criteria::RangePair, Vec<String>)],
    extra: &[&str],
) -> Result<String> {
    let mut headers = vec!["phi_deg", "kind", "lo", "hi"];
    headers.extend_from_slice(extra);
    let mut t = Table::new(&headers);
    for (phi_deg, r, more) in sides {
        for (kind, set) in [
            ("report", &r.seed),
            ("exact", &r.exact),
            ("missed_by_report", &r.missed_by_seed),
            ("wrongly_admitted_by_report", &r.wrongly_admitted_by_seed),
        ] {
            for [lo, hi] in set {
                let mut row = vec![
                    phi_deg.to_string(),
                    kind.to_owned(),
                    lo.to_string(),
                    hi.to_string(),
                ];
                row.extend(more.iter().cloned());
                t.push(row);
            }
        }
    }
    t.to_csv()
}

/// Plain text as Markdown, line for line: each line ends in a hard break, a blank line starts a
/// new paragraph, leading spaces are kept (as no-break spaces, so that an indented line is not a
/// code block), and the characters Markdown would read as markup are escaped.
pub fn markdown_text(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        if line.trim().is_empty() {
            out.push('\n');
            continue;
        }
        let body = line.trim_start();
        for _ in 0..(line.len() - body.len()) {
            out.push_str("&nbsp;");
        }
        for ch in body.chars() {
            if matches!(
                ch,
                '\\' | '`' | '*' | '_' | '[' | ']' | '<' | '>' | '#' | '|'
            ) {
                out.push('\\');
            }
            out.push(ch);
        }
        out.push_str("  \n");
    }
    out
}

/// `text` as LaTeX comment lines (`% …`, a bare `%` for a blank line).
pub fn tex_comment(text: &str) -> String {
    text.lines()
        .map(|l| {
            if l.is_empty() {
                "%\n".to_owned()
            } else {
                format!("% {l}\n")
            }
        })
        .collect()
}

/// A number for text: up to `digits` decimals, trailing zeros trimmed, true minus sign, no
/// sign on zero — the project's one number formatter
/// ([`handsynth_render::text::number_with`]) at [`Digits::AtMostDecimals`].
pub fn num(value: f64, digits: usize) -> String {
    number_with(value, Digits::AtMostDecimals(digits))
}

/// `[a, b] ∪ [c, d]`, or `∅`.
pub fn intervals(set: &[[f64; 2]], digits: usize) -> String {
    if set.is_empty() {
        return "∅ (none)".to_owned();
    }
    set.iter()
        .map(|[a, b]| format!("[{}, {}]", num(*a, digits), num(*b, digits)))
        .collect::<Vec<_>>()
        .join(" ∪ ")
}

/// Pretty JSON with a final newline.
pub fn json(value: &impl Serialize) -> Result<String> {
    Ok(serde_json::to_string_pretty(value)? + "\n")
}

/// Pretty JSON with its keys in alphabetical order at every level, and a final newline: the
/// answers that have always been written that way keep it.
pub fn json_sorted(value: &impl Serialize) -> Result<String> {
    json(&serde_json::to_value(value)?)
}

/// An integer with a true minus sign, as the rest of the text writes it.
pub fn signed(value: i64) -> String {
    if value < 0 {
        format!("−{}", value.unsigned_abs())
    } else {
        value.to_string()
    }
}

/// `spatial (λ = 6)`.
pub fn space_label(space: handsynth_synthesis::Space) -> String {
    format!("{} (λ = {})", space.name(), space.lambda())
}

/// `1234567` as `1 234 567`.
pub fn grouped(v: usize) -> String {
    let digits = v.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// `(3,6,6)`.
pub fn tuple(values: &[u32]) -> String {
    format!(
        "({})",
        values
            .iter()
            .map(u32::to_string)
            .collect::<Vec<_>>()
            .join(",")
    )
}

/// `3,6,6`.
pub fn list(values: &[u32]) -> String {
    values
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

/// Writes `items` after `prefix`, separated by `sep`, wrapping at [`TEXT_WIDTH`] with
/// continuation lines indented to the prefix's width (or by four spaces if the prefix is wide).
pub fn wrap_after(prefix: &str, items: &[String], sep: &str) -> String {
    let prefix_width = prefix.chars().count();
    let indent = if prefix_width > TEXT_WIDTH / 2 {
        4
    } else {
        prefix_width
    };
    let mut out = String::from(prefix);
    let mut column = prefix_width;
    if prefix_width > TEXT_WIDTH / 2 && !items.is_empty() {
        out.push('\n');
        out.push_str(&" ".repeat(indent));
        column = indent;
    }
    for (i, item) in items.iter().enumerate() {
        let piece = if i + 1 < items.len() {
            format!("{item}{sep}")
        } else {
            item.clone()
        };
        let width = piece.trim_end().chars().count();
        if column > indent && column + width > TEXT_WIDTH {
            // Trailing separator spaces do not belong at a line's end.
            while out.ends_with(' ') {
                out.pop();
            }
            out.push('\n');
            out.push_str(&" ".repeat(indent));
            column = indent;
        }
        out.push_str(&piece);
        column += piece.chars().count();
    }
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_to_eighty_columns() {
        let items: Vec<String> = (0..30).map(|_| tuple(&[1, 2, 3, 3, 3, 3])).collect();
        let text = wrap_after(" 3  6  3  ", &items, ", ");
        assert!(
            text.lines().all(|l| l.chars().count() <= TEXT_WIDTH),
            "{text}"
        );
        assert!(
            text.lines().skip(1).all(|l| l.starts_with("          (")),
            "{text}"
        );
    }

    #[test]
    fn tex_escapes_specials() {
        assert_eq!(
            tex_escape("a_b & 50% ≤ λ"),
            "a\\_b \\& 50\\% $\\le$ $\\lambda$"
        );
        assert_eq!(
            tex_escape("[0, 1] ∪ ∅, π, 30°, ρ, σ, φ, ✓"),
            "[0, 1] $\\cup$ $\\emptyset$, $\\pi$, 30$^\\circ$, $\\rho$, $\\sigma$, $\\varphi$, [U+2713]"
        );
    }
}
