//! Markdown rendering: pipe tables, figures linked as `figures/<id>.png`.

use crate::document::{Block, Report};
use crate::error::Error;
use crate::escape::md_cell;
use crate::table::Table;
use std::fmt::Write;

impl Report {
    /// The Markdown page (figures linked as `figures/<id>.png`, tables as pipe tables).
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
    /// assert!(report.to_markdown().unwrap().contains("figures/pe.png"));
    /// ```
    pub fn to_markdown(&self) -> Result<String, Error> {
        render(self)
    }
}

fn render(report: &Report) -> Result<String, Error> {
    let mut m = String::new();
    let _ = writeln!(m, "# {}\n", report.title);
    for p in &report.summary {
        let _ = writeln!(m, "{p}\n");
    }
    for s in &report.sections {
        let _ = writeln!(m, "## {}\n", s.title);
        for b in &s.blocks {
            match b {
                Block::Paragraph(p) => {
                    let _ = writeln!(m, "{p}\n");
                }
                Block::Table(t) => table(&mut m, t),
                Block::Figure(f) => {
                    let _ = writeln!(
                        m,
                        "![{}](figures/{}.png)\n\n*{}.* {} ([SVG](figures/{}.svg))\n",
                        f.title, f.id, f.title, f.caption, f.id
                    );
                }
                Block::Rules { title, rules } => {
                    let _ = writeln!(m, "**{title}**\n");
                    if rules.is_empty() {
                        m.push_str("*(no rule)*\n\n");
                    } else {
                        m.push_str("```text\n");
                        for r in rules {
                            let _ = writeln!(m, "{r}");
                        }
                        m.push_str("```\n\n");
                    }
                }
                Block::NotRun { what, reason } => {
                    let _ = writeln!(m, "> **{what}**: not run: {reason}\n");
                }
            }
        }
    }
    let _ = writeln!(
        m,
        "## Provenance\n\n```json\n{}\n```",
        report.provenance.to_json()?
    );
    Ok(m)
}

fn table(m: &mut String, t: &Table) {
    let _ = writeln!(m, "**{}** (`tables/{}.csv`)\n", t.title, t.id);
    let _ = writeln!(
        m,
        "| {} |",
        t.columns
            .iter()
            .map(|c| md_cell(c))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(m, "|{}", "---|".repeat(t.columns.len()));
    for row in &t.rows {
        let _ = writeln!(
            m,
            "| {} |",
            row.iter()
                .map(|c| md_cell(&c.display()))
                .collect::<Vec<_>>()
                .join(" | ")
        );
    }
    m.push('\n');
    for n in &t.notes {
        let _ = writeln!(m, "> {n}");
    }
    if !t.notes.is_empty() {
        m.push('\n');
    }
}
