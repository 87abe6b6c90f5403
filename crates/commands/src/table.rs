//! The renderings every answer shares: one [`Table`] type written as aligned text, CSV,
//! Markdown or LaTeX; JSON; and the number and list formats of the text.

use serde::Serialize;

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

/// Escapes LaTeX's special characters and spells the Unicode the tables use as math.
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
            '≤' => out.push_str("$\\le$"),
            '≥' => out.push_str("$\\ge$"),
            'λ' => out.push_str("$\\lambda$"),
            'Σ' => out.push_str("$\\Sigma$"),
            '−' => out.push_str("$-$"),
            '…' => out.push_str("\\ldots{}"),
            '—' => out.push_str("---"),
            '–' => out.push_str("--"),
            _ => out.push(ch),
        }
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

/// A number for text: up to `digits` decimals, trailing zeros trimmed, true minus sign.
pub fn num(value: f64, digits: usize) -> String {
    let mut s = format!("{value:.digits$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".to_owned();
    }
    s.replacen('-', "−", 1)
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
    }
}
