//! The report document: sections of blocks, rendered to HTML, Markdown and a set of files.

use crate::error::Error;
use crate::figure::Figure;
use crate::provenance::Provenance;
use crate::table::Table;
use crate::{html, markdown};
use std::collections::HashSet;
use std::path::PathBuf;

/// One piece of a section.
#[derive(Debug, Clone)]
pub enum Block {
    /// A paragraph of plain text.
    Paragraph(String),
    /// A table (also written to `tables/<id>.csv`).
    Table(Table),
    /// A figure (written to `figures/<id>.png` and `.svg`; the HTML embeds the PNG).
    Figure(Figure),
    /// A list of rules or other items, shown in monospace.
    Rules { title: String, rules: Vec<String> },
    /// A stage or item that was not run, and why.
    NotRun { what: String, reason: String },
}

/// A titled section with a stable anchor id.
#[derive(Debug, Clone)]
pub struct Section {
    pub id: String,
    pub title: String,
    pub blocks: Vec<Block>,
}

impl Section {
    pub fn new(id: &str, title: &str) -> Self {
        Section {
            id: id.to_string(),
            title: title.to_string(),
            blocks: Vec::new(),
        }
    }

    pub fn paragraph(&mut self, text: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Paragraph(text.into()));
        self
    }

    pub fn table(&mut self, table: Table) -> &mut Self {
        self.blocks.push(Block::Table(table));
        self
    }

    pub fn figure(&mut self, figure: Figure) -> &mut Self {
        self.blocks.push(Block::Figure(figure));
        self
    }

    pub fn rules(&mut self, title: impl Into<String>, rules: Vec<String>) -> &mut Self {
        self.blocks.push(Block::Rules {
            title: title.into(),
            rules,
        });
        self
    }

    pub fn not_run(&mut self, what: impl Into<String>, reason: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::NotRun {
            what: what.into(),
            reason: reason.into(),
        });
        self
    }
}

/// A whole report.
#[derive(Debug, Clone)]
pub struct Report {
    pub title: String,
    /// Opening paragraphs (what was run, on which data).
    pub summary: Vec<String>,
    pub sections: Vec<Section>,
    pub provenance: Provenance,
}

/// One output file, relative to the report directory.
#[derive(Debug, Clone)]
pub struct OutputFile {
    pub path: PathBuf,
    pub bytes: Vec<u8>,
}

impl Report {
    /// Every table of the report, in order.
    pub fn tables(&self) -> impl Iterator<Item = &Table> {
        self.blocks().filter_map(|b| match b {
            Block::Table(t) => Some(t),
            _ => None,
        })
    }

    /// Every figure of the report, in order.
    pub fn figures(&self) -> impl Iterator<Item = &Figure> {
        self.blocks().filter_map(|b| match b {
            Block::Figure(f) => Some(f),
            _ => None,
        })
    }

    fn blocks(&self) -> impl Iterator<Item = &Block> {
        self.sections.iter().flat_map(|s| s.blocks.iter())
    }

    /// The self-contained HTML page.
    pub fn to_html(&self) -> Result<String, Error> {
        html::render(self)
    }

    /// The Markdown page (figures linked as `figures/<id>.png`).
    pub fn to_markdown(&self) -> Result<String, Error> {
        markdown::render(self)
    }

    /// All files of the report: `tables/*.csv`, `figures/*.png|svg`, `provenance.json`,
    /// `report.md` and, last, `report.html` (write them in this order so that an interrupted
    /// write never leaves a complete-looking `report.html`). Errors on duplicate ids.
    pub fn files(&self) -> Result<Vec<OutputFile>, Error> {
        let mut seen = HashSet::new();
        let mut out = Vec::new();
        for t in self.tables() {
            if !seen.insert(format!("t:{}", t.id)) {
                return Err(Error::DuplicateId {
                    kind: "table",
                    id: t.id.clone(),
                });
            }
            out.push(OutputFile {
                path: PathBuf::from("tables").join(format!("{}.csv", t.id)),
                bytes: t.to_csv()?,
            });
        }
        for f in self.figures() {
            if !seen.insert(format!("f:{}", f.id)) {
                return Err(Error::DuplicateId {
                    kind: "figure",
                    id: f.id.clone(),
                });
            }
            out.push(OutputFile {
                path: PathBuf::from("figures").join(format!("{}.png", f.id)),
                bytes: f.png.clone(),
            });
            out.push(OutputFile {
                path: PathBuf::from("figures").join(format!("{}.svg", f.id)),
                bytes: f.svg.clone().into_bytes(),
            });
        }
        out.push(OutputFile {
            path: PathBuf::from("provenance.json"),
            bytes: self.provenance.to_json()?.into_bytes(),
        });
        out.push(OutputFile {
            path: PathBuf::from("report.md"),
            bytes: self.to_markdown()?.into_bytes(),
        });
        out.push(OutputFile {
            path: PathBuf::from("report.html"),
            bytes: self.to_html()?.into_bytes(),
        });
        Ok(out)
    }
}
