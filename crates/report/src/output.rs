//! The report as a set of files, in the order they must be written.

use crate::document::Report;
use crate::error::Error;
use std::collections::HashSet;
use std::path::PathBuf;

/// One output file, relative to the report directory.
///
/// ```
/// let f = report::OutputFile { path: "tables/t1.csv".into(), bytes: b"a,b\n".to_vec() };
/// assert_eq!(f.path.extension().and_then(|e| e.to_str()), Some("csv"));
/// ```
#[derive(Debug, Clone)]
pub struct OutputFile {
    /// Relative path, e.g. `tables/t1.csv` (`/`-separated components, no `..`).
    pub path: PathBuf,
    /// The file's complete contents.
    pub bytes: Vec<u8>,
}

impl Report {
    /// All files of the report: `tables/*.csv`, `figures/*.png|svg`, `provenance.json`,
    /// `report.md` and, last, `report.html` (write them in this order so that an interrupted
    /// write never leaves a complete-looking `report.html`). Errors on duplicate ids.
    ///
    /// ```
    /// use report::{Report, Section, Table};
    /// # let provenance = report::Provenance::toposafe(
    /// #     &report::RunInfo::now("doc".into(), serde_json::Value::Null, String::new(), 1),
    /// #     vec![],
    /// # );
    /// let mut s = Section::new("s", "S");
    /// s.table(Table::new("t1", "T", &["a"]));
    /// let mut report = Report { title: "R".into(), summary: vec![], sections: vec![s], provenance };
    /// let files = report.files().unwrap();
    /// assert_eq!(files[0].path.to_str(), Some("tables/t1.csv"));
    /// assert_eq!(files.last().unwrap().path.to_str(), Some("report.html"));
    /// // A second table with the same id is an error.
    /// report.sections[0].table(Table::new("t1", "T again", &["a"]));
    /// assert!(report.files().is_err());
    /// ```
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
            out.push(OutputFile {
                path: PathBuf::from("tables").join(format!("{}.parquet", t.id)),
                bytes: t.to_parquet()?,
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
