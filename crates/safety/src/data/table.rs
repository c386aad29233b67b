//! A small CSV reader that keeps line numbers, so every bad cell can be reported as file:line.

use crate::error::{Error, Result};
use std::io::Read;
use std::path::{Path, PathBuf};

/// A CSV file read fully into memory: header plus rows of raw strings, with their 1-based lines.
pub(crate) struct RawTable {
    pub path: PathBuf,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    pub lines: Vec<u64>,
}

impl RawTable {
    /// Opens and reads the file at `path`.
    pub fn read(path: &Path) -> Result<RawTable> {
        let file = std::fs::File::open(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        RawTable::from_reader(path, file)
    }

    /// Reads CSV text from `reader`; `path` is the name that messages report. The input is
    /// bounded ([`vocab::bounded`]): lines of at most 1 MiB, a quarter of the available memory in
    /// all, so an endless input is refused instead of exhausting the memory.
    pub fn from_reader(path: &Path, reader: impl Read) -> Result<RawTable> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(false)
            .from_reader(vocab::bounded::Bounded::text_default(reader));
        let csv_err = |e: csv::Error| Error::Csv {
            path: path.to_path_buf(),
            line: e.position().map(|p| p.line()).unwrap_or(1),
            message: e.to_string(),
        };
        let header: Vec<String> = reader
            .headers()
            .map_err(csv_err)?
            .iter()
            .map(|h| h.trim().to_string())
            .collect();
        for (i, name) in header.iter().enumerate() {
            if let Some(first) = header[..i].iter().position(|h| h == name) {
                return Err(Error::Csv {
                    path: path.to_path_buf(),
                    line: 1,
                    message: format!(
                        "column `{name}` appears twice (columns {} and {})",
                        first + 1,
                        i + 1
                    ),
                });
            }
        }
        let mut rows = Vec::new();
        let mut lines = Vec::new();
        for record in reader.records() {
            let record = record.map_err(csv_err)?;
            lines.push(record.position().map(|p| p.line()).unwrap_or(0));
            rows.push(record.iter().map(|s| s.trim().to_string()).collect());
        }
        if rows.is_empty() {
            return Err(Error::Empty {
                path: path.to_path_buf(),
            });
        }
        Ok(RawTable {
            path: path.to_path_buf(),
            header,
            rows,
            lines,
        })
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    pub fn require_column(&self, name: &str, needed_for: &str) -> Result<usize> {
        self.column_index(name).ok_or_else(|| Error::MissingColumn {
            path: self.path.clone(),
            column: name.to_string(),
            needed_for: needed_for.to_string(),
        })
    }

    /// Parses column `col` as floats. Empty cells and `nan` become NaN (checked where the value is
    /// used); anything else unparsable is an error.
    pub fn float_column(&self, col: usize) -> Result<Vec<f64>> {
        self.rows
            .iter()
            .zip(&self.lines)
            .map(|(row, &line)| {
                let cell = &row[col];
                if cell.is_empty() {
                    return Ok(f64::NAN);
                }
                cell.parse::<f64>().map_err(|_| Error::BadValue {
                    path: self.path.clone(),
                    line,
                    column: self.header[col].clone(),
                    message: format!("`{cell}` is not a number"),
                })
            })
            .collect()
    }

    /// Parses column `col` as non-negative event counts (integers, possibly written as `3.0`).
    pub fn count_column(&self, col: usize) -> Result<Vec<f64>> {
        let values = self.float_column(col)?;
        for (v, &line) in values.iter().zip(&self.lines) {
            if !(v.is_finite() && *v >= 0.0 && v.fract() == 0.0) {
                return Err(Error::BadValue {
                    path: self.path.clone(),
                    line,
                    column: self.header[col].clone(),
                    message: format!("`{v}` is not a non-negative integer count"),
                });
            }
        }
        Ok(values)
    }
}
