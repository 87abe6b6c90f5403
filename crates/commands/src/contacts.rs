//! `contacts`: the report's Table 1.

use handsynth_synthesis::ContactType;
use serde::Serialize;

use crate::Format;
use crate::error::Result;
use crate::options::CommandSpec;
use crate::table::{Table, json};

/// `contacts` takes no options.
pub const CONTACTS: CommandSpec = CommandSpec {
    name: "contacts",
    about: "The report's Table 1: the freedoms each contact leaves, in space and in the plane.",
    groups: &[],
    takes_hand: false,
    draws: false,
    tabulates: false,
};

/// One contact of Table 1.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ContactRow {
    /// Its name, for `--contact`.
    pub name: &'static str,
    /// Point, line, plane or soft finger.
    pub geometry: &'static str,
    /// Whether the contact has friction.
    pub friction: bool,
    /// The freedoms it leaves in space.
    pub spatial_dof: u32,
    /// The freedoms it leaves in the plane; none where it has no planar meaning.
    pub planar_dof: Option<u32>,
}

/// Table 1.
#[derive(Debug, Clone, Serialize, utoipa::ToSchema)]
pub struct ContactsAnswer {
    /// Its rows, in the report's order.
    pub contacts: Vec<ContactRow>,
}

/// Table 1, from the synthesis library.
pub fn contacts() -> ContactsAnswer {
    let contacts = ContactType::ALL
        .iter()
        .map(|&c| ContactRow {
            name: c.name(),
            geometry: c.geometry(),
            friction: c.friction(),
            spatial_dof: c.spatial_dof(),
            planar_dof: c.planar_dof(),
        })
        .collect();
    ContactsAnswer { contacts }
}

impl ContactsAnswer {
    /// `—` marks a contact with no planar meaning for a reader; CSV leaves the cell empty.
    fn table(&self, none: &str) -> Table {
        let mut table = Table::new(&["contact", "geometry", "friction", "f (space)", "f (plane)"]);
        for r in &self.contacts {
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
    }

    /// The answer in `format`.
    pub fn render(&self, format: Format) -> Result<String> {
        let table = self.table("—");
        Ok(match format {
            Format::Json => json(self)?,
            Format::Csv => self.table("").to_csv()?,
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
}
