//! `handsynth report`: the research report reproduced section by section, as one
//! self-contained HTML page (or Markdown with its SVG files beside it) in `--out DIR`.

use std::path::Path;

use handsynth_commands::choose;

use crate::args::{Format, ReportArgs};
use crate::bad_value;
use crate::files::write_atomically;
use handsynth_report::{self as report, content::DEFAULT_HAND};

/// The page's file name in `--out`, per form.
const HTML_FILE: &str = "index.html";
const MARKDOWN_FILE: &str = "index.md";

/// Makes sure `dir` is a folder we can write in, creating it if missing: refused as bad
/// input, before any work, if not.
fn prepare(dir: &Path) -> anyhow::Result<()> {
    if dir.as_os_str().is_empty() {
        return Err(bad_value("--out", "", "expected a folder"));
    }
    if dir.exists() && !dir.is_dir() {
        return Err(bad_value(
            "--out",
            dir.display(),
            "it exists and is not a folder",
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        bad_value(
            "--out",
            dir.display(),
            format!("cannot create the folder: {e}"),
        )
    })?;
    let probe = dir.join(format!(".handsynth-probe.{}.tmp", std::process::id()));
    std::fs::write(&probe, b"").map_err(|e| {
        bad_value(
            "--out",
            dir.display(),
            format!("cannot write in the folder: {e}"),
        )
    })?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

pub(crate) fn run(args: &ReportArgs, format: Format) -> anyhow::Result<String> {
    let markdown = match format {
        Format::Text => false,
        Format::Md => true,
        other => {
            return Err(bad_value(
                "--format",
                other.name(),
                "the report is a document: expected text (the default, an HTML page) or md \
                 (Markdown with its SVG files beside it)",
            ));
        }
    };
    let chosen = choose(&crate::run::hand(&args.hand)?.or_dimensions(&DEFAULT_HAND))?;
    prepare(&args.out)?;
    let doc = report::content::document(&chosen)?;
    // No sizes or timings in the line: it is shown in the README, which the tests re-run.
    let sections = doc.sections.len();
    if markdown {
        let (text, files) = report::markdown::render(&doc);
        // The pictures first: the page never links to a file that is not there yet.
        for (name, svg) in &files {
            write_atomically(&args.out.join(name), svg.as_bytes())?;
        }
        let path = args.out.join(MARKDOWN_FILE);
        write_atomically(&path, text.as_bytes())?;
        Ok(format!(
            "wrote {} and {} SVG files beside it ({sections} sections)\n",
            path.display(),
            files.len()
        ))
    } else {
        let page = report::html::render(&doc);
        let pictures = doc
            .sections
            .iter()
            .flat_map(|s| &s.blocks)
            .filter(|b| matches!(b, report::Block::Figure(_)))
            .count();
        let path = args.out.join(HTML_FILE);
        write_atomically(&path, page.as_bytes())?;
        Ok(format!(
            "wrote {} ({sections} sections, {pictures} pictures inline): open it in a browser\n",
            path.display()
        ))
    }
}
