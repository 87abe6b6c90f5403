//! Rendering: one [`Table`] type written as aligned text, CSV, Markdown or LaTeX, and JSON.

use serde::Serialize;

/// Terminal width the text layouts keep to.
pub(crate) const TEXT_WIDTH: usize = 80;

/// A table of strings with a header row.
#[derive(Debug, Clone, Default)]
pub(crate) struct Table {
    pub(crate) headers: Vec<String>,
    pub(crate) rows: Vec<Vec<String>>,
}

impl Table {
    pub(crate) fn new(headers: &[&str]) -> Table {
        Table {
            headers: headers.iter().map(|h| (*h).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    pub(crate) fn push(&mut self, row: Vec<String>) {
        debug_assert_eq!(row.len(), self.headers.len());
        self.rows.push(row);
    }

    /// Columns padded to their widest cell, two spaces apart, a rule under the header.
    pub(crate) fn to_text(&self) -> String {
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

    pub(crate) fn to_csv(&self) -> anyhow::Result<String> {
        let mut writer = csv::Writer::from_writer(Vec::new());
        writer.write_record(&self.headers)?;
        for row in &self.rows {
            writer.write_record(row)?;
        }
        Ok(String::from_utf8(writer.into_inner()?)?)
    }

    pub(crate) fn to_markdown(&self) -> String {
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

    pub(crate) fn to_tex(&self) -> String {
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
pub(crate) fn tex_escape(text: &str) -> String {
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
pub(crate) fn tex_comment(text: &str) -> String {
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

/// Writes `bytes` to `path` whole or not at all: into a temporary file beside it, then renamed
/// over it, so that an error or an interruption never leaves half a file.
pub(crate) fn write_atomically(path: &std::path::Path, bytes: &[u8]) -> anyhow::Result<()> {
    use anyhow::Context;
    let name = path
        .file_name()
        .ok_or_else(|| crate::BadInput(format!("'{}' is not a file name", path.display())))?;
    let mut temp_name = std::ffi::OsString::from(".");
    temp_name.push(name);
    temp_name.push(format!(".{}.tmp", std::process::id()));
    let temp = path.with_file_name(temp_name);
    std::fs::write(&temp, bytes).with_context(|| format!("writing '{}'", path.display()))?;
    std::fs::rename(&temp, path).map_err(|e| {
        let _ = std::fs::remove_file(&temp);
        anyhow::anyhow!("writing '{}': {e}", path.display())
    })
}

/// Refuses, before any work, an output path whose folder does not exist.
pub(crate) fn check_writable(flag: &str, path: &std::path::Path) -> anyhow::Result<()> {
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    if !folder.is_dir() {
        return Err(crate::bad_value(
            flag,
            path.display(),
            format!("the folder '{}' does not exist", folder.display()),
        ));
    }
    Ok(())
}

/// A number for text: up to `digits` decimals, trailing zeros trimmed, true minus sign.
pub(crate) fn num(value: f64, digits: usize) -> String {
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
pub(crate) fn intervals(set: &[[f64; 2]], digits: usize) -> String {
    if set.is_empty() {
        return "∅ (none)".to_owned();
    }
    set.iter()
        .map(|[a, b]| format!("[{}, {}]", num(*a, digits), num(*b, digits)))
        .collect::<Vec<_>>()
        .join(" ∪ ")
}

/// Pretty JSON with a final newline.
pub(crate) fn json(value: &impl Serialize) -> anyhow::Result<String> {
    Ok(serde_json::to_string_pretty(value)? + "\n")
}

/// `(3,6,6)`.
pub(crate) fn tuple(values: &[u32]) -> String {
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
pub(crate) fn list(values: &[u32]) -> String {
    values
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

/// Writes `items` after `prefix`, separated by `sep`, wrapping at [`TEXT_WIDTH`] with
/// continuation lines indented to the prefix's width (or by four spaces if the prefix is wide).
pub(crate) fn wrap_after(prefix: &str, items: &[String], sep: &str) -> String {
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
