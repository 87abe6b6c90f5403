//! The report's Tables 2–4, transcribed as printed, and their check against the enumeration.
//!
//! The tables are data, not truth. Table 4 reached us through text extraction: its row labels
//! are displaced and one tuple has the wrong length. The transcription below keeps every tuple
//! the report prints, and each place where it had to decide which cell a tuple belongs to is
//! commented. Nothing here is edited to agree with the computation: [`check_all`] reports
//! every difference.

use serde::Serialize;

use crate::admissibility::{Limits, assess, is_admissible};
use crate::contact::Space;
use crate::enumerate::{Query, enumerate};
use crate::mobility::Finger;
use crate::range::IntRange;

/// One printed row: the structures the report lists for `(F, n, f)`, uniform spatial contacts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PaperCell {
    /// Total mobility `F`.
    pub mobility: u32,
    /// Number of fingers `n`.
    pub fingers: u32,
    /// Contact freedom `f`.
    pub contact_dof: u32,
    /// The joint tuples as printed.
    pub structures: &'static [&'static [u32]],
}

/// A printed table and the part of the design space it claims to cover.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PaperTable {
    /// The report's table number.
    pub number: u32,
    /// The report's caption.
    pub title: &'static str,
    /// Mobilities covered.
    pub mobility: IntRange,
    /// Finger counts covered.
    pub fingers: IntRange,
    /// The printed rows.
    pub cells: &'static [PaperCell],
}

const fn cell(
    mobility: u32,
    fingers: u32,
    contact_dof: u32,
    structures: &'static [&'static [u32]],
) -> PaperCell {
    PaperCell {
        mobility,
        fingers,
        contact_dof,
        structures,
    }
}

/// Table 2, "Structures for F = 3, n = 3" (Example 1).
pub const TABLE_2: PaperTable = PaperTable {
    number: 2,
    title: "Structures for F = 3, n = 3",
    mobility: IntRange::ordered(3, 3),
    fingers: IntRange::ordered(3, 3),
    cells: &[
        cell(3, 3, 0, &[&[3, 6, 6], &[4, 5, 6], &[5, 5, 5]]),
        cell(3, 3, 1, &[&[2, 5, 5], &[3, 4, 5], &[4, 4, 4]]),
        cell(3, 3, 2, &[&[1, 4, 4], &[2, 3, 4], &[3, 3, 3]]),
        cell(3, 3, 3, &[&[1, 2, 3], &[2, 2, 2]]),
    ],
};

/// Table 3, "Structures for F = 6, n = 4" (Example 2).
pub const TABLE_3: PaperTable = PaperTable {
    number: 3,
    title: "Structures for F = 6, n = 4",
    mobility: IntRange::ordered(6, 6),
    fingers: IntRange::ordered(4, 4),
    cells: &[
        cell(6, 4, 0, &[&[6, 6, 6, 6]]),
        cell(6, 4, 1, &[&[5, 5, 5, 5]]),
        cell(6, 4, 2, &[&[4, 4, 4, 4]]),
        cell(6, 4, 3, &[&[3, 3, 3, 3]]),
        cell(6, 4, 4, &[&[2, 2, 2, 2]]),
    ],
};

/// Table 4, "The total number of admissible structures of multi-finger hands with given
/// mobility and finger numbers", 3 ≤ F ≤ 6, 3 ≤ n ≤ 6.
pub const TABLE_4: PaperTable = PaperTable {
    number: 4,
    title: "Admissible structures of multi-finger hands, 3 ≤ F ≤ 6, 3 ≤ n ≤ 6",
    mobility: IntRange::ordered(3, 6),
    fingers: IntRange::ordered(3, 6),
    cells: &[
        // ---- F = 3 ----
        cell(3, 3, 0, &[&[3, 6, 6], &[4, 5, 6], &[5, 5, 5]]),
        cell(3, 3, 1, &[&[2, 5, 5], &[3, 4, 5], &[4, 4, 4]]),
        cell(3, 3, 2, &[&[1, 4, 4], &[2, 3, 4], &[3, 3, 3]]),
        cell(3, 3, 3, &[&[1, 2, 3], &[2, 2, 2]]),
        cell(3, 4, 0, &[&[3, 6, 6, 6], &[4, 5, 6, 6], &[5, 5, 5, 6]]),
        cell(3, 4, 1, &[&[2, 5, 5, 5], &[3, 4, 5, 5], &[4, 4, 4, 5]]),
        cell(3, 4, 2, &[&[1, 4, 4, 4], &[2, 3, 4, 4], &[3, 3, 3, 4]]),
        cell(3, 4, 3, &[&[1, 2, 3, 3], &[2, 2, 2, 3]]),
        // Interpretation: the extracted text prints "(1,1,1,2)" at the end of the f = 3 line of
        // n = 4 and has no f = 4 line for n = 4. Its joints add up to 5, which gives F = 3 only
        // with f = 4 (6 + 5 − 4·2), and n = 5 and 6 each have an f = 4 line with the same
        // pattern; read as the f = 4 row whose label was lost.
        cell(3, 4, 4, &[&[1, 1, 1, 2]]),
        cell(
            3,
            5,
            0,
            &[&[3, 6, 6, 6, 6], &[4, 5, 6, 6, 6], &[5, 5, 5, 6, 6]],
        ),
        cell(
            3,
            5,
            1,
            &[&[2, 5, 5, 5, 5], &[3, 4, 5, 5, 5], &[4, 4, 4, 5, 5]],
        ),
        cell(
            3,
            5,
            2,
            &[&[1, 4, 4, 4, 4], &[2, 3, 4, 4, 4], &[3, 3, 3, 4, 4]],
        ),
        cell(3, 5, 3, &[&[1, 2, 3, 3, 3], &[2, 2, 2, 3, 3]]),
        // Interpretation: printed with its label "4" in the finger-number column; it follows
        // n = 5's f = 3 row and has five entries, so it is n = 5, f = 4.
        cell(3, 5, 4, &[&[1, 1, 1, 2, 2]]),
        cell(
            3,
            6,
            0,
            &[
                &[3, 6, 6, 6, 6, 6],
                &[4, 5, 6, 6, 6, 6],
                &[5, 5, 5, 6, 6, 6],
            ],
        ),
        cell(
            3,
            6,
            1,
            &[
                &[2, 5, 5, 5, 5, 5],
                &[3, 4, 5, 5, 5, 5],
                &[4, 4, 4, 5, 5, 5],
            ],
        ),
        cell(
            3,
            6,
            2,
            &[
                &[1, 4, 4, 4, 4, 4],
                &[2, 3, 4, 4, 4, 4],
                &[3, 3, 3, 4, 4, 4],
            ],
        ),
        cell(3, 6, 3, &[&[1, 2, 3, 3, 3, 3], &[2, 2, 2, 3, 3, 3]]),
        // Interpretation: as for n = 5, the label "4" sits in the finger-number column.
        cell(3, 6, 4, &[&[1, 1, 1, 2, 2, 2]]),
        // ---- F = 4 ----
        // Interpretation: the block's first line reads "4 3 0 (4,6,6), (5,5,6)" with the mobility
        // label in the finger-number column; every tuple of the block has joints adding up to
        // F + n(6 − f) − 6 with F = 4, so the whole block is F = 4.
        cell(4, 3, 0, &[&[4, 6, 6], &[5, 5, 6]]),
        cell(4, 3, 1, &[&[3, 5, 5], &[4, 4, 5]]),
        cell(4, 3, 2, &[&[2, 4, 4], &[3, 3, 4]]),
        cell(4, 3, 3, &[&[1, 3, 3], &[2, 2, 3]]),
        cell(4, 4, 0, &[&[4, 6, 6, 6], &[5, 5, 6, 6]]),
        cell(4, 4, 1, &[&[3, 5, 5, 5], &[4, 4, 5, 5]]),
        // Interpretation: the labels of n = 4's rows f = 2, 3, 4 and of the n = 5 and n = 6
        // blocks are printed in the mobility column; the tuples' lengths and order place them.
        cell(4, 4, 2, &[&[2, 4, 4, 4], &[3, 3, 4, 4]]),
        cell(4, 4, 3, &[&[1, 3, 3, 3], &[2, 2, 3, 3]]),
        cell(4, 4, 4, &[&[1, 1, 2, 2]]),
        cell(4, 5, 0, &[&[4, 6, 6, 6, 6], &[5, 5, 6, 6, 6]]),
        cell(4, 5, 1, &[&[3, 5, 5, 5, 5], &[4, 4, 5, 5, 5]]),
        cell(4, 5, 2, &[&[2, 4, 4, 4, 4], &[3, 3, 4, 4, 4]]),
        cell(4, 5, 3, &[&[1, 3, 3, 3, 3], &[2, 2, 3, 3, 3]]),
        cell(4, 5, 4, &[&[1, 1, 2, 2, 2]]),
        cell(4, 6, 0, &[&[4, 6, 6, 6, 6, 6], &[5, 5, 6, 6, 6, 6]]),
        cell(4, 6, 1, &[&[3, 5, 5, 5, 5, 5], &[4, 4, 5, 5, 5, 5]]),
        cell(4, 6, 2, &[&[2, 4, 4, 4, 4, 4], &[3, 3, 4, 4, 4, 4]]),
        cell(4, 6, 3, &[&[1, 3, 3, 3, 3, 3], &[2, 2, 3, 3, 3, 3]]),
        cell(4, 6, 4, &[&[1, 1, 2, 2, 2, 2]]),
        // ---- F = 5 ----
        // Interpretation: "5 3 0 (5,6,6)" opens the block; the labels of n = 3's f = 1 and 2 are
        // shifted one column left. As printed, n = 3 stops at f = 2: there is no f = 3 row.
        cell(5, 3, 0, &[&[5, 6, 6]]),
        cell(5, 3, 1, &[&[4, 5, 5]]),
        cell(5, 3, 2, &[&[3, 4, 4]]),
        // As printed, n = 4 stops at f = 3: there is no f = 4 row.
        cell(5, 4, 0, &[&[5, 6, 6, 6]]),
        cell(5, 4, 1, &[&[4, 5, 5, 5]]),
        cell(5, 4, 2, &[&[3, 4, 4, 4]]),
        cell(5, 4, 3, &[&[2, 3, 3, 3]]),
        cell(5, 5, 0, &[&[5, 6, 6, 6, 6]]),
        cell(5, 5, 1, &[&[4, 5, 5, 5, 5]]),
        cell(5, 5, 2, &[&[3, 4, 4, 4, 4]]),
        cell(5, 5, 3, &[&[2, 3, 3, 3, 3]]),
        // Interpretation, and the one tuple of the wrong length: the line "4 (1,2,2,2)" stands in
        // n = 5's block, after its f = 3 row and before the n = 6 block, labelled f = 4, but holds
        // four entries. Two readings: a 5-tuple (1,2,2,2,2) that lost an entry, or n = 4's missing
        // f = 4 row (1,2,2,2) displaced. It is kept where it is printed, as printed; the check
        // reports it as not admissible there and names the cell where it is admissible.
        cell(5, 5, 4, &[&[1, 2, 2, 2]]),
        // Interpretation: the n = 6 block's labels are shifted one column left.
        cell(5, 6, 0, &[&[5, 6, 6, 6, 6, 6]]),
        cell(5, 6, 1, &[&[4, 5, 5, 5, 5, 5]]),
        cell(5, 6, 2, &[&[3, 4, 4, 4, 4, 4]]),
        cell(5, 6, 3, &[&[2, 3, 3, 3, 3, 3]]),
        cell(5, 6, 4, &[&[1, 2, 2, 2, 2, 2]]),
        // ---- F = 6 ----
        // As printed, n = 3 stops at f = 2 and n = 4 at f = 3; Table 3 (F = 6, n = 4) does list
        // f = 4, (2,2,2,2).
        cell(6, 3, 0, &[&[6, 6, 6]]),
        cell(6, 3, 1, &[&[5, 5, 5]]),
        cell(6, 3, 2, &[&[4, 4, 4]]),
        cell(6, 4, 0, &[&[6, 6, 6, 6]]),
        cell(6, 4, 1, &[&[5, 5, 5, 5]]),
        cell(6, 4, 2, &[&[4, 4, 4, 4]]),
        cell(6, 4, 3, &[&[3, 3, 3, 3]]),
        cell(6, 5, 0, &[&[6, 6, 6, 6, 6]]),
        cell(6, 5, 1, &[&[5, 5, 5, 5, 5]]),
        cell(6, 5, 2, &[&[4, 4, 4, 4, 4]]),
        cell(6, 5, 3, &[&[3, 3, 3, 3, 3]]),
        cell(6, 5, 4, &[&[2, 2, 2, 2, 2]]),
        // Interpretation: the n = 6 block's labels are shifted one column left.
        cell(6, 6, 0, &[&[6, 6, 6, 6, 6, 6]]),
        cell(6, 6, 1, &[&[5, 5, 5, 5, 5, 5]]),
        cell(6, 6, 2, &[&[4, 4, 4, 4, 4, 4]]),
        cell(6, 6, 3, &[&[3, 3, 3, 3, 3, 3]]),
        cell(6, 6, 4, &[&[2, 2, 2, 2, 2, 2]]),
    ],
};

/// The report's three tables of structures, in order.
pub const TABLES: [PaperTable; 3] = [TABLE_2, TABLE_3, TABLE_4];

/// How a printed tuple and the computed set differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum DifferenceKind {
    /// Admissible (computed) but not printed in the report.
    MissingFromPaper,
    /// Printed in the report but not admissible in the cell where it is printed.
    NotAdmissible,
}

/// A cell `(F, n, f)` of the design space, uniform spatial contacts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CellRef {
    /// Total mobility `F`.
    pub mobility: u32,
    /// Number of fingers `n`.
    pub fingers: u32,
    /// Contact freedom `f`.
    pub contact_dof: u32,
}

/// One difference between a printed table and the computation.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Difference {
    /// The report's table number.
    pub table: u32,
    /// The cell's mobility `F`.
    pub mobility: u32,
    /// The cell's finger count `n`.
    pub fingers: u32,
    /// The cell's contact freedom `f`.
    pub contact_dof: u32,
    /// The joint tuple concerned.
    pub joints: Vec<u32>,
    /// Which way they differ.
    pub kind: DifferenceKind,
    /// Why, in words: the failed conditions of a printed tuple, or what the report lacks.
    pub reason: String,
    /// For a printed tuple that is not admissible where printed: a cell where it is.
    pub admissible_as: Option<CellRef>,
}

impl DifferenceKind {
    /// In words: `missing from the report`, `printed, not admissible`.
    pub fn words(self) -> &'static str {
        match self {
            DifferenceKind::MissingFromPaper => "missing from the report",
            DifferenceKind::NotAdmissible => "printed, not admissible",
        }
    }

    /// Its JSON and CSV name: `missing_from_paper`, `not_admissible`.
    pub fn name(self) -> &'static str {
        match self {
            DifferenceKind::MissingFromPaper => "missing_from_paper",
            DifferenceKind::NotAdmissible => "not_admissible",
        }
    }
}

impl Difference {
    /// Why, in words, with the cell where a printed tuple is admissible if there is one:
    /// `4 joint counts in a 5-finger row (it is admissible as F = 5, n = 4, f = 4)`.
    pub fn full_reason(&self) -> String {
        match self.admissible_as {
            Some(c) => format!(
                "{} (it is admissible as F = {}, n = {}, f = {})",
                self.reason, c.mobility, c.fingers, c.contact_dof
            ),
            None => self.reason.clone(),
        }
    }
}

/// `Table 4, F = 5, n = 3, f = 3: (2,3,3) — missing from the report: admissible; …`: the one
/// wording of a difference, for every output that words it.
impl std::fmt::Display for Difference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let joints: Vec<String> = self.joints.iter().map(u32::to_string).collect();
        write!(
            f,
            "Table {}, F = {}, n = {}, f = {}: ({}) — {}: {}",
            self.table,
            self.mobility,
            self.fingers,
            self.contact_dof,
            joints.join(","),
            self.kind.words(),
            self.full_reason()
        )
    }
}

/// One cell of a table, printed beside computed.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CellComparison {
    /// Which cell.
    #[serde(flatten)]
    pub cell: CellRef,
    /// The tuples the report prints (none if it has no such row).
    pub paper: Vec<Vec<u32>>,
    /// The tuples the enumeration finds.
    pub computed: Vec<Vec<u32>>,
}

impl CellComparison {
    /// Whether the report and the computation list the same tuples.
    pub fn agrees(&self) -> bool {
        self.paper == self.computed
    }
}

/// A printed table checked against the computation.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct TableCheck {
    /// The report's table number.
    pub table: u32,
    /// Its caption.
    pub title: &'static str,
    /// Every cell that the report prints or the computation fills, in order.
    pub cells: Vec<CellComparison>,
    /// Every difference, in cell order.
    pub differences: Vec<Difference>,
}

/// A structure that one printed table lists and another, covering the same cell, does not.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Inconsistency {
    /// The table that lists it.
    pub listed_in: u32,
    /// The table that covers the cell but does not list it.
    pub absent_from: u32,
    /// The cell.
    #[serde(flatten)]
    pub cell: CellRef,
    /// The joint tuple.
    pub joints: Vec<u32>,
}

/// Every printed table checked, and the tables checked against each other.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PaperCheck {
    /// Tables 2, 3 and 4, each against the computation.
    pub tables: Vec<TableCheck>,
    /// Structures the report's tables disagree on among themselves.
    pub inconsistencies: Vec<Inconsistency>,
}

impl PaperCheck {
    /// Every difference of every table, in table order.
    pub fn differences(&self) -> impl Iterator<Item = &Difference> {
        self.tables.iter().flat_map(|t| t.differences.iter())
    }
}

fn limits_of(table: &PaperTable) -> Limits {
    Limits {
        mobility: table.mobility,
        fingers: table.fingers,
        ..Limits::default()
    }
}

fn uniform(joints: &[u32], contact_dof: u32) -> Vec<Finger> {
    joints
        .iter()
        .map(|&n| Finger::new(n, contact_dof))
        .collect()
}

/// Checks one printed table against the enumeration over the part of the design space it covers.
pub fn check_table(table: &PaperTable) -> TableCheck {
    let limits = limits_of(table);
    let query = Query {
        limits,
        ..Query::report(Space::Spatial)
    };
    // The report's own ranges: always valid, always small.
    let computed = enumerate(&query).unwrap_or_default();

    let mut cells: std::collections::BTreeMap<CellRef, CellComparison> = Default::default();
    fn entry(
        cells: &mut std::collections::BTreeMap<CellRef, CellComparison>,
        cell: CellRef,
    ) -> &mut CellComparison {
        cells.entry(cell).or_insert_with(|| CellComparison {
            cell,
            paper: Vec::new(),
            computed: Vec::new(),
        })
    }
    for printed in table.cells {
        let cell = CellRef {
            mobility: printed.mobility,
            fingers: printed.fingers,
            contact_dof: printed.contact_dof,
        };
        entry(&mut cells, cell).paper = printed.structures.iter().map(|s| s.to_vec()).collect();
    }
    for s in &computed {
        let cell = CellRef {
            mobility: s.mobility,
            fingers: s.fingers.len() as u32,
            contact_dof: s.fingers[0].contact_dof,
        };
        entry(&mut cells, cell).computed.push(s.joints());
    }

    let mut differences = Vec::new();
    for c in cells.values() {
        for joints in c.computed.iter().filter(|j| !c.paper.contains(j)) {
            differences.push(Difference {
                table: table.number,
                mobility: c.cell.mobility,
                fingers: c.cell.fingers,
                contact_dof: c.cell.contact_dof,
                joints: joints.clone(),
                kind: DifferenceKind::MissingFromPaper,
                reason: if c.paper.is_empty() {
                    "admissible; the report prints no row for this cell".to_owned()
                } else {
                    "admissible; the report's row for this cell omits it".to_owned()
                },
                admissible_as: None,
            });
        }
        for joints in c.paper.iter().filter(|j| !c.computed.contains(j)) {
            differences.push(Difference {
                table: table.number,
                mobility: c.cell.mobility,
                fingers: c.cell.fingers,
                contact_dof: c.cell.contact_dof,
                joints: joints.clone(),
                kind: DifferenceKind::NotAdmissible,
                reason: why_not_admissible(c.cell, joints, &limits),
                admissible_as: admissible_cell(joints),
            });
        }
    }
    TableCheck {
        table: table.number,
        title: table.title,
        cells: cells.into_values().collect(),
        differences,
    }
}

/// The failed conditions of a printed tuple in the cell where it is printed.
fn why_not_admissible(cell: CellRef, joints: &[u32], limits: &Limits) -> String {
    if joints.len() != cell.fingers as usize {
        return format!(
            "{} joint counts in a {}-finger row",
            joints.len(),
            cell.fingers
        );
    }
    let assessment = assess(Space::Spatial, &uniform(joints, cell.contact_dof), limits);
    let mut reasons = Vec::new();
    if assessment.mobility != cell.mobility as i64 {
        reasons.push(format!(
            "Grübler's formula gives F = {}, not {}",
            assessment.mobility, cell.mobility
        ));
    }
    reasons.extend(
        assessment
            .violations()
            .map(|c| format!("fails Eq. {}: {}", c.equation.unwrap_or("-"), c.statement)),
    );
    if reasons.is_empty() {
        reasons.push("admissible, yet not found by the enumeration".to_owned());
    }
    reasons.join("; ")
}

/// A cell of the report's design space (3 ≤ F ≤ 6, spatial, uniform) where `joints` is admissible.
fn admissible_cell(joints: &[u32]) -> Option<CellRef> {
    let limits = Limits {
        fingers: IntRange::single(joints.len() as u32),
        ..Limits::default()
    };
    (0..=Space::Spatial.max_contact_dof()).find_map(|f| {
        let fingers = uniform(joints, f);
        is_admissible(Space::Spatial, &fingers, &limits).then(|| CellRef {
            mobility: crate::mobility(Space::Spatial, &fingers) as u32,
            fingers: joints.len() as u32,
            contact_dof: f,
        })
    })
}

/// Structures that `a` lists and `b` omits, or the reverse, in cells both tables cover.
pub fn cross_check(a: &PaperTable, b: &PaperTable) -> Vec<Inconsistency> {
    let covers = |t: &PaperTable, c: &PaperCell| {
        t.mobility.contains(c.mobility.into()) && t.fingers.contains(c.fingers.into())
    };
    let listed = |t: &PaperTable, c: &PaperCell, joints: &[u32]| {
        t.cells.iter().any(|o| {
            (o.mobility, o.fingers, o.contact_dof) == (c.mobility, c.fingers, c.contact_dof)
                && o.structures.contains(&joints)
        })
    };
    let mut out = Vec::new();
    for (from, other) in [(a, b), (b, a)] {
        for c in from.cells.iter().filter(|c| covers(other, c)) {
            for joints in c.structures.iter().filter(|j| !listed(other, c, j)) {
                out.push(Inconsistency {
                    listed_in: from.number,
                    absent_from: other.number,
                    cell: CellRef {
                        mobility: c.mobility,
                        fingers: c.fingers,
                        contact_dof: c.contact_dof,
                    },
                    joints: joints.to_vec(),
                });
            }
        }
    }
    out
}

/// Tables 2–4 against the computation, and against each other.
pub fn check_all() -> PaperCheck {
    let mut inconsistencies = Vec::new();
    for (i, a) in TABLES.iter().enumerate() {
        for b in &TABLES[i + 1..] {
            inconsistencies.extend(cross_check(a, b));
        }
    }
    PaperCheck {
        tables: TABLES.iter().map(check_table).collect(),
        inconsistencies,
    }
}
