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
    let mut table = Table::new(&["contact", "geometry", "friction", "f (space)", "f (plane)"]);
    for r in &rows {
        table.push(vec![
            r.name.to_owned(),
            r.geometry.to_owned(),
            if r.friction { "with" } else { "without" }.to_owned(),
            r.spatial_dof.to_string(),
            r.planar_dof
                .map_or_else(|| "—".to_owned(), |d| d.to_string()),
        ]);
    }
    Ok(match format {
        Format::Json => json(&serde_json::json!({ "contacts": rows }))?,
        Format::Csv => table.to_csv()?,
        Format::Md => format!(
            "## Table 1. Contact geometry and degree of freedom\n\n{}",
            table.to_markdown()
        ),
        Format::Tex => format!(
            "% Table 1. Contact geometry and degree of freedom (handsynth)\n{}",
            table.to_tex()
        ),
        Format::Text => format!(
            "Table 1. Contact geometry and the freedoms f it leaves between fingertip and object\n\
             (planar: — where the contact has no planar meaning; names are for --contact)\n\n{}",
            table.to_text()
        ),
    })
}
