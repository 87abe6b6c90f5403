//! The document as Markdown (CommonMark with GitHub's tables), its pictures as SVG files
//! beside it, linked by relative paths.

use crate::{Block, Document, Table};

/// Text made literal in Markdown: the punctuation that could start markup is backslashed.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '\\' | '*' | '_' | '`' | '<' | '>' | '[' | ']' | '|' | '#' => {
                out.push('\\');
                out.push(c);
            }
            '\n' => out.push(' '),
            c if (c as u32) < 0x20 => {}
            c => out.push(c),
        }
    }
    out
}

fn table(t: &Table) -> String {
    let mut out = String::new();
    if let Some(caption) = &t.caption {
        out.push_str(&format!("**{}**\n\n", escape(caption)));
    }
    let row = |cells: Vec<String>| format!("| {} |\n", cells.join(" | "));
    out.push_str(&row(t.headers.iter().map(|h| escape(h)).collect()));
    out.push_str(&row(t.headers.iter().map(|_| "---".to_owned()).collect()));
    for r in &t.rows {
        out.push_str(&row(r
            .iter()
            .map(|c| {
                if c.marked {
                    format!("**{}**", escape(&c.text))
                } else {
                    escape(&c.text)
                }
            })
            .collect()));
    }
    out.push('\n');
    out
}

/// The Markdown text, and the SVG files it links to: `(file name, contents)`.
pub fn render(doc: &Document) -> (String, Vec<(String, String)>) {
    let mut out = format!("# {}\n\n", escape(&doc.title));
    for line in &doc.subtitle {
        out.push_str(&format!("{}  \n", escape(line)));
    }
    out.push_str("\n**Contents**\n\n");
    for (i, s) in doc.sections.iter().enumerate() {
        out.push_str(&format!("{}. [{}](#{})\n", i + 1, escape(&s.title), s.id));
    }
    out.push('\n');
    let mut files = Vec::new();
    for s in &doc.sections {
        // An explicit anchor: heading slugs differ between Markdown renderers.
        out.push_str(&format!(
            "<a id=\"{}\"></a>\n\n## {}\n\n",
            s.id,
            escape(&s.title)
        ));
        for b in &s.blocks {
            match b {
                Block::Para(t) => out.push_str(&format!("{}\n\n", escape(t))),
                Block::Heading(t) => out.push_str(&format!("### {}\n\n", escape(t))),
                Block::Note(t) => out.push_str(&format!("> **Note.** {}\n\n", escape(t))),
                Block::List(items) => {
                    for (item, differs) in items {
                        if *differs {
                            out.push_str(&format!("- **{}**\n", escape(item)));
                        } else {
                            out.push_str(&format!("- {}\n", escape(item)));
                        }
                    }
                    out.push('\n');
                }
                Block::Pre(t) => out.push_str(&format!("```text\n{}\n```\n\n", t.trim_end())),
                Block::Table(t) => out.push_str(&table(t)),
                Block::Figure(f) => {
                    out.push_str(&format!(
                        "![{}]({})\n\n*{}*\n\n",
                        escape(&f.caption),
                        f.file,
                        escape(&f.caption)
                    ));
                    files.push((f.file.clone(), f.svg.clone()));
                }
            }
        }
    }
    out.push_str(&format!(
        "---\n\nWritten by handsynth {} (handsynth report --format md). Bold: where the \
         computation differs from what the report prints.\n",
        env!("CARGO_PKG_VERSION")
    ));
    (out, files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_is_backslashed() {
        assert_eq!(escape("a|b *c* <d> N_i"), "a\\|b \\*c\\* \\<d\\> N\\_i");
    }
}
