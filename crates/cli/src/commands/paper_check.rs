//! `handsynth paper-check`: the report's Tables 2-4 beside the computed ones.

use handsynth_synthesis::paper::{self, CellComparison, Difference, DifferenceKind, TableCheck};

use crate::args::Format;
use crate::output::{Table, json, list, tuple, wrap_after};

fn kind_name(kind: DifferenceKind) -> &'static str {
    match kind {
        DifferenceKind::MissingFromPaper => "missing_from_paper",
        DifferenceKind::NotAdmissible => "not_admissible",
    }
}

fn tuples(list: &[Vec<u32>]) -> Vec<String> {
    list.iter().map(|j| tuple(j)).collect()
}

fn cell_label(c: &CellComparison) -> String {
    format!(
        "{} {} {}",
        c.cell.mobility, c.cell.fingers, c.cell.contact_dof
    )
}

/// A table in the report's layout: `=` where the report and the computation agree, otherwise
/// both, one under the other.
fn table_text(t: &TableCheck) -> String {
    let mut out = format!(
        "Table {}. {}\n  F n f     (= report and computation agree; ≠ they differ)\n",
        t.table, t.title
    );
    for c in &t.cells {
        let label = cell_label(c);
        if c.agrees() {
            out.push_str(&wrap_after(
                &format!("  {label}  =  "),
                &tuples(&c.paper),
                ", ",
            ));
        } else {
            let none = || vec!["(none)".to_owned()];
            let paper = if c.paper.is_empty() {
                none()
            } else {
                tuples(&c.paper)
            };
            let computed = if c.computed.is_empty() {
                none()
            } else {
                tuples(&c.computed)
            };
            out.push_str(&wrap_after(
                &format!("  {label}  ≠  report:   "),
                &paper,
                ", ",
            ));
            out.push_str(&wrap_after(
                &format!("  {}     computed: ", " ".repeat(label.len())),
                &computed,
                ", ",
            ));
        }
    }
    out
}

fn difference_text(d: &Difference) -> String {
    let mut text = format!(
        "  Table {}, F={} n={} f={}  {}  {}\n      {}",
        d.table,
        d.mobility,
        d.fingers,
        d.contact_dof,
        tuple(&d.joints),
        kind_name(d.kind),
        d.reason
    );
    if let Some(cell) = d.admissible_as {
        text.push_str(&format!(
            " (it is admissible as F={}, n={}, f={})",
            cell.mobility, cell.fingers, cell.contact_dof
        ));
    }
    text.push('\n');
    text
}

fn differences_table(check: &paper::PaperCheck) -> Table {
    let mut table = Table::new(&[
        "table",
        "mobility",
        "fingers",
        "contact_dof",
        "joints",
        "kind",
        "reason",
    ]);
    for d in check.differences() {
        let mut reason = d.reason.clone();
        if let Some(cell) = d.admissible_as {
            reason.push_str(&format!(
                " (admissible as F={}, n={}, f={})",
                cell.mobility, cell.fingers, cell.contact_dof
            ));
        }
        table.push(vec![
            d.table.to_string(),
            d.mobility.to_string(),
            d.fingers.to_string(),
            d.contact_dof.to_string(),
            list(&d.joints),
            kind_name(d.kind).to_owned(),
            reason,
        ]);
    }
    table
}

fn inconsistencies_table(check: &paper::PaperCheck) -> Table {
    let mut table = Table::new(&[
        "listed_in",
        "absent_from",
        "mobility",
        "fingers",
        "contact_dof",
        "joints",
    ]);
    for i in &check.inconsistencies {
        table.push(vec![
            i.listed_in.to_string(),
            i.absent_from.to_string(),
            i.cell.mobility.to_string(),
            i.cell.fingers.to_string(),
            i.cell.contact_dof.to_string(),
            list(&i.joints),
        ]);
    }
    table
}

fn comparison_table(t: &TableCheck) -> Table {
    let mut table = Table::new(&["F", "n", "f", "report", "computed", "agree"]);
    for c in &t.cells {
        table.push(vec![
            c.cell.mobility.to_string(),
            c.cell.fingers.to_string(),
            c.cell.contact_dof.to_string(),
            tuples(&c.paper).join(", "),
            tuples(&c.computed).join(", "),
            if c.agrees() { "yes" } else { "NO" }.to_owned(),
        ]);
    }
    table
}

pub(crate) fn run(format: Format) -> anyhow::Result<String> {
    let check = paper::check_all();
    let n_diff = check.differences().count();
    Ok(match format {
        Format::Json => json(&serde_json::json!({
            "differences": check.differences().collect::<Vec<_>>(),
            "inconsistencies": check.inconsistencies,
            "tables": check.tables,
        }))?,
        Format::Csv => differences_table(&check).to_csv()?,
        Format::Md => {
            let mut out = String::from("# The report's tables against the computation\n\n");
            for t in &check.tables {
                out.push_str(&format!(
                    "## Table {}. {}\n\n{}\n",
                    t.table,
                    t.title,
                    comparison_table(t).to_markdown()
                ));
            }
            out.push_str(&format!(
                "## Differences ({n_diff})\n\n{}\n",
                differences_table(&check).to_markdown()
            ));
            out.push_str(&format!(
                "## The report's tables against each other ({})\n\n{}",
                check.inconsistencies.len(),
                inconsistencies_table(&check).to_markdown()
            ));
            out
        }
        Format::Tex => {
            let mut out = String::new();
            for t in &check.tables {
                out.push_str(&format!(
                    "% Table {}. {}\n{}\n",
                    t.table,
                    t.title,
                    comparison_table(t).to_tex()
                ));
            }
            out.push_str(&format!(
                "% Differences\n{}\n",
                differences_table(&check).to_tex()
            ));
            out.push_str(&format!(
                "% The report's tables against each other\n{}",
                inconsistencies_table(&check).to_tex()
            ));
            out
        }
        Format::Text => {
            let mut out = String::from(
                "The report's Tables 2-4 beside the enumeration (spatial, uniform contacts)\n\n",
            );
            for t in &check.tables {
                out.push_str(&table_text(t));
                out.push('\n');
            }
            out.push_str(&format!("Differences from the computation ({n_diff}):\n"));
            for d in check.differences() {
                out.push_str(&difference_text(d));
            }
            out.push_str(&format!(
                "\nThe report's tables against each other ({}):\n",
                check.inconsistencies.len()
            ));
            for i in &check.inconsistencies {
                out.push_str(&format!(
                    "  F={} n={} f={}  {}  listed in Table {}, absent from Table {}\n",
                    i.cell.mobility,
                    i.cell.fingers,
                    i.cell.contact_dof,
                    tuple(&i.joints),
                    i.listed_in,
                    i.absent_from
                ));
            }
            out
        }
    })
}
