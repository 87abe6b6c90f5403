//! Output a program can read (issue 11): every CSV is one value a cell with numbers as numbers
//! (ASCII minus, no units), every LaTeX table is ASCII outside its comments (and compiles, where
//! pdflatex is installed), every Markdown answer is Markdown tables, not a code block. The
//! command lines are `format_cases.txt`, which `.ci/formats-test.py` also reads with Python's
//! `csv` module and pandas.

use crate::common;

use common::handsynth;

/// The cases, with `$TMP` replaced by a scratch folder.
fn cases(tmp: &std::path::Path) -> Vec<Vec<String>> {
    include_str!("format_cases.txt")
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            l.split_whitespace()
                .map(|w| w.replace("$TMP", &tmp.display().to_string()))
                .collect()
        })
        .collect()
}

fn run(args: &[String], format: &str) -> String {
    let mut all: Vec<&str> = args.iter().map(String::as_str).collect();
    all.extend(["--format", format]);
    let out = handsynth(&all);
    assert!(out.status.success(), "{args:?} --format {format}: {out:?}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("formats-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

/// Whether a column holds numbers, by its name.
fn numeric(column: &str) -> bool {
    column.ends_with("_deg")
        || [
            "lo",
            "hi",
            "cx",
            "cy",
            "radius",
            "area",
            "phi_deg",
            "l1",
            "l2",
            "mobility",
            "fingers",
            "count",
            "finger",
            "value",
            "min",
            "max",
            "l1_from",
            "l1_to",
            "l2_from",
            "l2_to",
            "grid",
            "designs",
            "best_l1",
            "best_l2",
            "best_area",
            "nonzero",
            "seconds",
        ]
        .contains(&column)
}

#[test]
fn every_csv_is_one_number_or_word_a_cell() {
    let tmp = scratch("csv");
    for args in cases(&tmp) {
        let text = run(&args, "csv");
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let headers = reader.headers().expect("a header row").clone();
        let mut rows = 0;
        for record in reader.records() {
            let record = record.unwrap_or_else(|e| panic!("{args:?}: {e}\n{text}"));
            rows += 1;
            for (column, cell) in headers.iter().zip(record.iter()) {
                // A cell of numbers and signs alone must be one plain number: no degree sign,
                // no true minus, no tuple (a cell with words is text, such as a condition).
                let numberlike = !cell.chars().any(char::is_alphabetic);
                assert!(
                    !numberlike
                        || !(cell.contains('°') || cell.contains('−') || cell.starts_with('(')),
                    "{args:?}: column {column} holds {cell:?}, not one value"
                );
                if numeric(column) && !cell.is_empty() {
                    assert!(
                        cell.parse::<f64>().is_ok(),
                        "{args:?}: column {column} holds {cell:?}, not a number"
                    );
                }
            }
        }
        assert!(rows > 0, "{args:?}: no rows\n{text}");
    }
}

#[test]
fn every_tex_table_is_ascii_and_compiles_where_pdflatex_is() {
    let tmp = scratch("tex");
    let pdflatex = std::process::Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    for (i, args) in cases(&tmp).iter().enumerate() {
        let text = run(args, "tex");
        for line in text.lines().filter(|l| !l.starts_with('%')) {
            assert!(
                line.is_ascii(),
                "{args:?}: a non-ASCII character outside a comment: {line}"
            );
        }
        if pdflatex {
            let doc = tmp.join(format!("case{i}.tex"));
            std::fs::write(
                &doc,
                format!(
                    "\\documentclass{{article}}\n\\usepackage[utf8]{{inputenc}}\n\\begin{{document}}\n\\tiny\n{text}\n\\end{{document}}\n"
                ),
            )
            .expect("written");
            let out = std::process::Command::new("pdflatex")
                .current_dir(&tmp)
                .args(["-interaction=nonstopmode", "-halt-on-error"])
                .arg(&doc)
                .output()
                .expect("pdflatex runs");
            assert!(
                out.status.success(),
                "{args:?}: pdflatex fails:\n{}",
                String::from_utf8_lossy(&out.stdout)
            );
        }
    }
}

#[test]
fn every_markdown_answer_is_tables_not_a_code_block() {
    let tmp = scratch("md");
    for args in cases(&tmp) {
        let text = run(&args, "md");
        assert!(!text.contains("```"), "{args:?}: a code block:\n{text}");
        assert!(
            text.lines().any(|l| l.starts_with("|---")),
            "{args:?}: no Markdown table:\n{text}"
        );
    }
}
