//! The report document: sections of blocks. It only holds content; `html`, `markdown` and
//! `output` render it (each adds its own `impl Report` block), so this module depends on none of
//! them.

use crate::figure::Figure;
use crate::provenance::Provenance;
use crate::table::Table;

/// One piece of a section.
///
/// ```
/// use report::{Block, Section};
/// let mut s = Section::new("anchors", "Anchors");
/// s.not_run("Anchors on the deadlock data", "no border point");
/// assert!(matches!(&s.blocks[0], Block::NotRun { reason, .. } if reason == "no border point"));
/// ```
#[derive(Debug, Clone)]
pub enum Block {
    /// A paragraph of plain text.
    Paragraph(String),
    /// A table (also written to `tables/<id>.csv`).
    Table(Table),
    /// A figure (written to `figures/<id>.png` and `.svg`; the HTML embeds the PNG).
    Figure(Figure),
    /// A list of rules or other items, shown in monospace.
    Rules {
        /// Bold heading above the list.
        title: String,
        /// One item per line; an empty list is shown as "(no rule)".
        rules: Vec<String>,
    },
    /// A stage or item that was not run, and why.
    NotRun {
        /// What was not run (e.g. "SkopeRules on the deadlock data").
        what: String,
        /// Why, shown as `"not run: <reason>"`.
        reason: String,
    },
}

/// A titled section with a stable anchor id. The builder methods append one block each and
/// return `&mut Self` so that calls chain.
///
/// ```
/// use report::{Block, Section};
/// let mut s = Section::new("skope", "SkopeRules");
/// s.paragraph("Positive = collision.").rules("Collision", vec![]);
/// assert_eq!(s.blocks.len(), 2);
/// assert!(matches!(&s.blocks[1], Block::Rules { rules, .. } if rules.is_empty()));
/// ```
#[derive(Debug, Clone)]
pub struct Section {
    /// HTML anchor (`#<id>`) of the section; unique within a report.
    pub id: String,
    /// Heading text.
    pub title: String,
    /// The content, in display order.
    pub blocks: Vec<Block>,
}

impl Section {
    /// An empty section.
    ///
    /// ```
    /// let s = report::Section::new("regions", "Safety regions");
    /// assert_eq!((s.id.as_str(), s.blocks.len()), ("regions", 0));
    /// ```
    pub fn new(id: &str, title: &str) -> Self {
        Section {
            id: id.to_string(),
            title: title.to_string(),
            blocks: Vec::new(),
        }
    }

    /// Appends a [`Block::Paragraph`].
    ///
    /// ```
    /// use report::{Block, Section};
    /// let mut s = Section::new("s", "S");
    /// s.paragraph("Positive = collision.");
    /// assert!(matches!(&s.blocks[0], Block::Paragraph(p) if p == "Positive = collision."));
    /// ```
    pub fn paragraph(&mut self, text: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::Paragraph(text.into()));
        self
    }

    /// Appends a [`Block::Table`].
    ///
    /// ```
    /// use report::{Block, Section};
    /// let mut s = Section::new("s", "S");
    /// s.table(report::Table::new("t1", "T", &["a"]));
    /// assert!(matches!(&s.blocks[0], Block::Table(t) if t.id == "t1"));
    /// ```
    pub fn table(&mut self, table: Table) -> &mut Self {
        self.blocks.push(Block::Table(table));
        self
    }

    /// Appends a [`Block::Figure`].
    ///
    /// ```
    /// use report::plots::{Series, entropy_series};
    /// use report::{Block, Section};
    /// let series = [Series { label: "run 0".into(), values: vec![0.5, 0.7] }];
    /// let fig = entropy_series("pe", "Entropy", "", "PE", &series).unwrap();
    /// let mut s = Section::new("s", "S");
    /// s.figure(fig);
    /// assert!(matches!(&s.blocks[0], Block::Figure(f) if f.id == "pe"));
    /// ```
    pub fn figure(&mut self, figure: Figure) -> &mut Self {
        self.blocks.push(Block::Figure(figure));
        self
    }

    /// Appends a [`Block::Rules`].
    ///
    /// ```
    /// use report::{Block, Section};
    /// let mut s = Section::new("s", "S");
    /// s.rules("Collision", vec!["meanEntropy > 2.68".into()]);
    /// assert!(matches!(&s.blocks[0], Block::Rules { rules, .. } if rules.len() == 1));
    /// ```
    pub fn rules(&mut self, title: impl Into<String>, rules: Vec<String>) -> &mut Self {
        self.blocks.push(Block::Rules {
            title: title.into(),
            rules,
        });
        self
    }

    /// Appends a [`Block::NotRun`].
    ///
    /// ```
    /// use report::{Block, Section};
    /// let mut s = Section::new("s", "S");
    /// s.not_run("SVM", "no calibration point");
    /// assert!(matches!(&s.blocks[0], Block::NotRun { what, .. } if what == "SVM"));
    /// ```
    pub fn not_run(&mut self, what: impl Into<String>, reason: impl Into<String>) -> &mut Self {
        self.blocks.push(Block::NotRun {
            what: what.into(),
            reason: reason.into(),
        });
        self
    }
}

/// A whole report: rendered by [`Report::to_html`] and [`Report::to_markdown`], written as files
/// by [`Report::files`].
///
/// ```
/// use report::{Cell, Provenance, Report, Section, Table};
///
/// let mut table = Table::new("t1", "Rules found", &["target", "rules", "accuracy (%)"]);
/// table.push(vec![Cell::text("collision"), Cell::Int(11), Cell::num(83.72, 1)]).unwrap();
/// table.push(vec![Cell::text("deadlock"), Cell::NotRun("no data".into()), Cell::Empty]).unwrap();
///
/// let mut section = Section::new("skope", "SkopeRules");
/// section
///     .paragraph("Rules of the collision model, positive = collision.")
///     .table(table)
///     .rules("Collision", vec!["meanEntropy > 2.68".into()]);
/// let report = Report {
///     title: "Example".into(),
///     summary: vec!["A tiny report.".into()],
///     sections: vec![section],
///     provenance: Provenance {
///         tool: "toposafe".into(),
///         version: "0.1.0".into(),
///         git_commit: "unknown".into(),
///         command: "example".into(),
///         config: serde_json::Value::Null,
///         seeds: "none".into(),
///         threads: 1,
///         started_unix: 0,
///         stages: vec![],
///         wall_time_s: 0.0,
///     },
/// };
///
/// let html = report.to_html().unwrap();
/// assert!(html.contains("<td class=\"num\">83.7</td>"));
/// assert!(html.contains("<td class=\"notrun\">not run: no data</td>"));
/// let md = report.to_markdown().unwrap();
/// assert!(md.contains("| collision | 11 | 83.7 |"));
///
/// // Writing: the files in order, report.html last.
/// let dir = std::env::temp_dir().join(format!("report-doc-{}", std::process::id()));
/// for f in report.files().unwrap() {
///     let path = dir.join(&f.path);
///     std::fs::create_dir_all(path.parent().unwrap()).unwrap();
///     std::fs::write(&path, &f.bytes).unwrap();
/// }
/// let csv = std::fs::read_to_string(dir.join("tables/t1.csv")).unwrap();
/// // CSV keeps full precision; the not-run value is an empty cell, its reason in `status`.
/// assert_eq!(csv.lines().nth(1), Some("collision,11,83.72,ok"));
/// assert_eq!(csv.lines().nth(2), Some("deadlock,,,not run: rules: no data"));
/// assert!(dir.join("report.html").exists() && dir.join("report.md").exists());
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
#[derive(Debug, Clone)]
pub struct Report {
    /// Page title and top heading.
    pub title: String,
    /// Opening paragraphs (what was run, on which data).
    pub summary: Vec<String>,
    /// The sections, in display order (section ids must be unique).
    pub sections: Vec<Section>,
    /// Shown last and written as `provenance.json`.
    pub provenance: Provenance,
}

impl Report {
    /// Every table of the report, in order.
    ///
    /// ```
    /// use report::{Report, Section, Table};
    /// # let provenance = report::Provenance::toposafe(
    /// #     &report::RunInfo::now("doc".into(), serde_json::Value::Null, String::new(), 1),
    /// #     vec![],
    /// # );
    /// let (mut a, mut b) = (Section::new("a", "A"), Section::new("b", "B"));
    /// a.table(Table::new("t1", "T1", &["x"])).paragraph("text");
    /// b.table(Table::new("t2", "T2", &["x"]));
    /// let report = Report { title: "R".into(), summary: vec![], sections: vec![a, b], provenance };
    /// let ids: Vec<&str> = report.tables().map(|t| t.id.as_str()).collect();
    /// assert_eq!(ids, ["t1", "t2"]);
    /// assert_eq!(report.figures().count(), 0);
    /// ```
    pub fn tables(&self) -> impl Iterator<Item = &Table> {
        self.blocks().filter_map(|b| match b {
            Block::Table(t) => Some(t),
            _ => None,
        })
    }

    /// Every figure of the report, in order.
    ///
    /// ```
    /// use report::plots::{Series, entropy_series};
    /// use report::{Report, Section};
    /// # let provenance = report::Provenance::toposafe(
    /// #     &report::RunInfo::now("doc".into(), serde_json::Value::Null, String::new(), 1),
    /// #     vec![],
    /// # );
    /// let series = [Series { label: "run 0".into(), values: vec![0.5, 0.7] }];
    /// let mut s = Section::new("s", "S");
    /// s.figure(entropy_series("pe", "Entropy", "", "PE", &series).unwrap());
    /// let report = Report { title: "R".into(), summary: vec![], sections: vec![s], provenance };
    /// assert_eq!(report.figures().map(|f| f.id.as_str()).collect::<Vec<_>>(), ["pe"]);
    /// ```
    pub fn figures(&self) -> impl Iterator<Item = &Figure> {
        self.blocks().filter_map(|b| match b {
            Block::Figure(f) => Some(f),
            _ => None,
        })
    }

    fn blocks(&self) -> impl Iterator<Item = &Block> {
        self.sections.iter().flat_map(|s| s.blocks.iter())
    }
}
