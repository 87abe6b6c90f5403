//! `handsynth report`: one document that reproduces the report section by section.
//!
//! [`content`] builds the document — a list of [`Section`]s of [`Block`]s — from the library
//! crates; [`html`] and [`markdown`] only lay it out, so that the HTML page and the Markdown
//! file carry the same content and cannot drift apart.

pub(crate) mod content;
pub(crate) mod html;
pub(crate) mod markdown;

/// The whole document: a title, lines under it, and its sections in order.
#[derive(Debug, Clone)]
pub(crate) struct Document {
    pub(crate) title: String,
    pub(crate) subtitle: Vec<String>,
    pub(crate) sections: Vec<Section>,
}

/// One section, with an anchor `id` (letters, digits and `-` only).
#[derive(Debug, Clone)]
pub(crate) struct Section {
    pub(crate) id: &'static str,
    pub(crate) title: String,
    pub(crate) blocks: Vec<Block>,
}

/// A piece of a section. Every string is plain text: the renderers escape it.
#[derive(Debug, Clone)]
pub(crate) enum Block {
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
pub(crate) struct Table {
    pub(crate) caption: Option<String>,
    pub(crate) headers: Vec<String>,
    pub(crate) rows: Vec<Vec<Cell>>,
}

/// One table cell.
#[derive(Debug, Clone)]
pub(crate) struct Cell {
    pub(crate) text: String,
    pub(crate) marked: bool,
}

impl Cell {
    pub(crate) fn plain(text: impl Into<String>) -> Cell {
        Cell {
            text: text.into(),
            marked: false,
        }
    }

    pub(crate) fn marked(text: impl Into<String>, marked: bool) -> Cell {
        Cell {
            text: text.into(),
            marked,
        }
    }
}

impl Table {
    pub(crate) fn new(caption: Option<&str>, headers: &[&str]) -> Table {
        Table {
            caption: caption.map(str::to_owned),
            headers: headers.iter().map(|h| (*h).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// A row of unmarked cells.
    pub(crate) fn push(&mut self, cells: Vec<String>) {
        self.push_cells(cells.into_iter().map(Cell::plain).collect());
    }

    pub(crate) fn push_cells(&mut self, cells: Vec<Cell>) {
        debug_assert_eq!(cells.len(), self.headers.len());
        self.rows.push(cells);
    }
}

/// An SVG picture. `file` is its name beside the Markdown (`workspace-phi-0.svg`) and the
/// stem of its anchor and element ids in the HTML page.
#[derive(Debug, Clone)]
pub(crate) struct Figure {
    pub(crate) file: String,
    pub(crate) svg: String,
    pub(crate) caption: String,
}
