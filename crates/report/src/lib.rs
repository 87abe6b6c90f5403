//! The research report reproduced section by section — Table 1, Tables 2-4 recomputed with
//! every difference explained, the closed form, the workspace of its symmetric hand, the
//! orientation profile, the design charts and the counterexamples — as one document
//! (`handsynth report` writes it).
//!
//! # Map
//!
//! | task | items |
//! |---|---|
//! | the document for a hand, from the library crates | [`content::document`] → [`Document`] |
//! | the report's default hand | [`content::DEFAULT_HAND`] |
//! | one self-contained HTML page (inline SVG and CSS, no script) | [`html::render`] |
//! | Markdown, its pictures as SVG files beside it | [`markdown::render`] |
//!
//! [`content`] builds the document — a list of [`Section`]s of [`Block`]s — from the library
//! crates; [`html`] and [`markdown`] only lay it out, so that the HTML page and the Markdown
//! file carry the same content and cannot drift apart.

pub mod content;
pub mod html;
pub mod markdown;

/// The whole document: a title, lines under it, and its sections in order.
#[derive(Debug, Clone)]
pub struct Document {
    /// The page's title.
    pub title: String,
    /// The lines under it.
    pub subtitle: Vec<String>,
    /// Its sections, in order.
    pub sections: Vec<Section>,
}

/// One section, with an anchor `id` (letters, digits and `-` only).
#[derive(Debug, Clone)]
pub struct Section {
    /// Its anchor.
    pub id: &'static str,
    /// Its heading.
    pub title: String,
    /// What it holds, in order.
    pub blocks: Vec<Block>,
}

/// A piece of a section. Every string is plain text: the renderers escape it.
#[derive(Debug, Clone)]
pub enum Block {
    /// A paragraph.
    Para(String),
    /// A sub-heading inside a section.
    Heading(String),
    /// A highlighted paragraph: where the report and the computation part ways, and why.
    Note(String),
    /// A bulleted list; `true` marks an item that is a difference from the report.
    List(Vec<(String, bool)>),
    /// Preformatted text (equations, derivations), kept line for line.
    Pre(String),
    /// A table.
    Table(Table),
    /// A picture: an SVG document, inline in HTML, a file beside the Markdown.
    Figure(Figure),
}

/// A table of text cells; a marked cell is a difference from the report.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// Its caption, if any.
    pub caption: Option<String>,
    /// The header row.
    pub headers: Vec<String>,
    /// The rows, each as long as the header.
    pub rows: Vec<Vec<Cell>>,
}

/// One table cell.
#[derive(Debug, Clone)]
pub struct Cell {
    /// Its text.
    pub text: String,
    /// Whether it is a difference from the report.
    pub marked: bool,
}

impl Cell {
    /// An unmarked cell.
    pub fn plain(text: impl Into<String>) -> Cell {
        Cell {
            text: text.into(),
            marked: false,
        }
    }

    /// A cell, marked if `marked`.
    pub fn marked(text: impl Into<String>, marked: bool) -> Cell {
        Cell {
            text: text.into(),
            marked,
        }
    }
}

impl Table {
    /// A table with these headers and no rows.
    pub fn new(caption: Option<&str>, headers: &[&str]) -> Table {
        Table {
            caption: caption.map(str::to_owned),
            headers: headers.iter().map(|h| (*h).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// A row of unmarked cells.
    pub fn push(&mut self, cells: Vec<String>) {
        self.push_cells(cells.into_iter().map(Cell::plain).collect());
    }

    /// A row of cells.
    pub fn push_cells(&mut self, cells: Vec<Cell>) {
        debug_assert_eq!(cells.len(), self.headers.len());
        self.rows.push(cells);
    }
}

/// An SVG picture. `file` is its name beside the Markdown (`workspace-phi-0.svg`) and the
/// stem of its anchor and element ids in the HTML page.
#[derive(Debug, Clone)]
pub struct Figure {
    /// Its file name.
    pub file: String,
    /// The SVG document.
    pub svg: String,
    /// Its caption.
    pub caption: String,
}
