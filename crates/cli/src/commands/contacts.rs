//! `handsynth contacts`: the report's Table 1.

use handsynth_synthesis::ContactType;
use serde::Serialize;

use crate::args::Format;
use crate::output::{Table, json};

#[derive(Serialize)]
struct Row {
    name: &'static str,
    geometry: &'static str,
    friction: bool,
    spatial_dof: u32,
    planar_dof: Option<u32>,
}

pub(crate) fn run(format: Format) -> anyhow::Result<String> {
    let rows: Vec<Row> = ContactType::ALL
        .iter()
        .map(|&c| Row {
            name: c.name(),
            geometry: c.geometry(),
            friction: c.friction(),
            spatial_dof: c.spatial_dof(),
            planar_dof: c.planar_dof(),
        })
        .collect();
    // "—" marks a contact with no planar meaning for a reader; CSV leaves the cell empty.
    let table_with = |none: &str| {
        let mut table = Table::new(&["contact", "geometry", "friction", "f (space)", "f (plane)"]);
        for r in &rows {
            table.push(vec![
                r.name.to_owned(),
                r.geometry.to_owned(),
                if r.friction { "with" } else { "without" }.to_owned(),
                r.spatial_dof.to_string(),
                r.planar_dof
                    .map_or_else(|| none.to_owned(), |d| d.to_string()),
            ]);
        }
        table
    };
    let table = table_with("—");
    Ok(match format {
        Format::Json => json(&serde_json::json!({ "contacts": rows }))?,
        Format::Csv => table_with("").to_csv()?,
        Format::Md => format!(
            "## Table 1. Contact geometry and degree of freedom\n\n{}",
            table.to_markdown()
        ),
        Format::Tex => format!(
            "% Table 1. Contact geometry and degree of freedom (handsynth)\n{}",
            table.to_tex()
        ),
        Format::Text => format!(
            "Table 1. Contact geometry and the freedoms f it leaves between fingertip\n\
             and object (planar: — where the contact has no planar meaning; the names\n\
             are for --contact)\n\n{}",
            table.to_text()
        ),
    })
}
