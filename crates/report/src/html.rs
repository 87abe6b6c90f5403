//! The document as one self-contained HTML page: inline CSS, inline SVG, no script, nothing
//! fetched. The page is also well-formed XML (every element closed, only XML's own entities),
//! so that the tests can parse it whole.

use handsynth_render::text::escape_xml_lines;

use crate::{Block, Document, Figure, Table};

/// The style sheet, inline. No `<` or `&` in it (it sits in an XML-parsable page).
const STYLE: &str = "
body { font-family: 'DejaVu Sans', Arial, Helvetica, sans-serif; line-height: 1.45;
  max-width: 70rem; margin: 0 auto; padding: 1rem 1.5rem 3rem; color: #1a1a1a; }
h1 { font-size: 1.6rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.3rem; margin-top: 2.5rem; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05rem; margin-top: 1.5rem; }
p.sub { margin: 0.1rem 0; color: #444; }
nav { background: #f5f5f5; padding: 0.5rem 1rem; margin: 1rem 0; }
nav ol { margin: 0.3rem 0; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.9rem; }
caption { text-align: left; font-weight: bold; padding-bottom: 0.3rem; }
th, td { border: 1px solid #bbb; padding: 0.2rem 0.5rem; text-align: left;
  vertical-align: top; }
th { background: #eee; }
td.diff, li.diff { background: #ffe08a; font-weight: bold; }
tr.diff td:first-child { border-left: 4px solid #d9534f; }
p.note { background: #fff6d6; border-left: 4px solid #e0a800; padding: 0.4rem 0.7rem; }
pre { background: #f7f7f7; padding: 0.6rem; overflow-x: auto; font-size: 0.85rem; }
figure { margin: 1rem 0; }
figure svg { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.9rem; color: #333; }
footer { margin-top: 3rem; font-size: 0.85rem; color: #555; }
";

/// Text made safe for HTML (and XML) content and attribute values, line breaks kept for
/// `<pre>`: the project's one escaper ([`handsynth_render::text::escape_xml_lines`]).
fn escape(text: &str) -> String {
    escape_xml_lines(text)
}

fn table(t: &Table) -> String {
    let mut out = String::from("<table>\n");
    if let Some(caption) = &t.caption {
        out.push_str(&format!("<caption>{}</caption>\n", escape(caption)));
    }
    out.push_str("<thead><tr>");
    for h in &t.headers {
        out.push_str(&format!("<th>{}</th>", escape(h)));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in &t.rows {
        let differs = row.iter().any(|c| c.marked);
        out.push_str(if differs {
            "<tr class=\"diff\">"
        } else {
            "<tr>"
        });
        for c in row {
            if c.marked {
                out.push_str(&format!("<td class=\"diff\">{}</td>", escape(&c.text)));
            } else {
                out.push_str(&format!("<td>{}</td>", escape(&c.text)));
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");
    out
}

fn figure(f: &Figure) -> String {
    let stem = f.file.trim_end_matches(".svg");
    format!(
        "<figure id=\"fig-{stem}\">\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
        f.svg.trim(),
        escape(&f.caption)
    )
}

/// The page.
pub fn render(doc: &Document) -> String {
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n\
         <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<header>\n<h1>{}</h1>\n",
        escape(&doc.title),
        escape(&doc.title)
    );
    for line in &doc.subtitle {
        out.push_str(&format!("<p class=\"sub\">{}</p>\n", escape(line)));
    }
    out.push_str("</header>\n<nav>\n<strong>Contents</strong>\n<ol>\n");
    for s in &doc.sections {
        out.push_str(&format!(
            "<li><a href=\"#{}\">{}</a></li>\n",
            s.id,
            escape(&s.title)
        ));
    }
    out.push_str("</ol>\n</nav>\n");
    for s in &doc.sections {
        out.push_str(&format!(
            "<section id=\"{}\">\n<h2>{}</h2>\n",
            s.id,
            escape(&s.title)
        ));
        for b in &s.blocks {
            match b {
                Block::Para(t) => out.push_str(&format!("<p>{}</p>\n", escape(t))),
                Block::Heading(t) => out.push_str(&format!("<h3>{}</h3>\n", escape(t))),
                Block::Note(t) => out.push_str(&format!("<p class=\"note\">{}</p>\n", escape(t))),
                Block::List(items) => {
                    out.push_str("<ul>\n");
                    for (item, differs) in items {
                        let class = if *differs { " class=\"diff\"" } else { "" };
                        out.push_str(&format!("<li{class}>{}</li>\n", escape(item)));
                    }
                    out.push_str("</ul>\n");
                }
                Block::Pre(t) => out.push_str(&format!("<pre>{}</pre>\n", escape(t.trim_end()))),
                Block::Table(t) => out.push_str(&table(t)),
                Block::Figure(f) => out.push_str(&figure(f)),
            }
        }
        out.push_str("</section>\n");
    }
    out.push_str(&format!(
        "<footer>\n<p>Written by handsynth {} (handsynth report). Highlighted: where the \
         computation differs from what the report prints.</p>\n</footer>\n</body>\n</html>\n",
        env!("CARGO_PKG_VERSION")
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_is_escaped() {
        assert_eq!(
            escape("a < b & \"c\" > d\u{1}"),
            "a &lt; b &amp; &quot;c&quot; &gt; d"
        );
    }
}
