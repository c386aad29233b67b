//! A plain table: an id (its CSV file stem), a title, column names, rows of cells and notes.

use crate::error::Error;

/// One table cell.
///
/// ```
/// use report::Cell;
///
/// assert_eq!(Cell::Int(42).display(), "42");
/// assert_eq!(Cell::Empty.display(), "—");
/// let cell = Cell::NotRunRef { key: 2, reason: "no data".into() };
/// assert_eq!(cell.display(), "not run [2]");
/// assert_eq!(cell.csv(), "not run: no data");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Free text.
    Text(String),
    /// A number shown with a fixed number of decimals (CSV keeps full precision). NaN is shown
    /// as "n/a" (a rate with a zero denominator), and a negative value that rounds to zero
    /// without its sign.
    Num {
        /// The value, full precision.
        value: f64,
        /// Decimals shown in HTML and Markdown.
        decimals: usize,
    },
    /// An integer (counts).
    Int(i64),
    /// A value a stage did not produce; shown as `"not run: <reason>"`.
    NotRun(String),
    /// A value a stage did not produce, whose reason is footnote `[key]` of the table: shown as
    /// `"not run [key]"`; CSV keeps the full `"not run: <reason>"`.
    NotRunRef {
        /// Footnote number (1-based).
        key: usize,
        /// The reason in full.
        reason: String,
    },
    /// Nothing to show (e.g. a paper value the paper does not give).
    Empty,
}

impl Cell {
    /// Text cell.
    ///
    /// ```
    /// assert_eq!(report::Cell::text("collision"), report::Cell::Text("collision".into()));
    /// ```
    pub fn text(s: impl Into<String>) -> Self {
        Cell::Text(s.into())
    }

    /// Number cell with `decimals` shown.
    ///
    /// ```
    /// use report::Cell;
    ///
    /// assert_eq!(Cell::num(0.5, 2), Cell::Num { value: 0.5, decimals: 2 });
    /// ```
    pub fn num(value: f64, decimals: usize) -> Self {
        Cell::Num { value, decimals }
    }

    /// How the cell reads in HTML and Markdown.
    ///
    /// ```
    /// use report::Cell;
    ///
    /// assert_eq!(Cell::num(83.72, 1).display(), "83.7");
    /// assert_eq!(Cell::num(f64::NAN, 1).display(), "n/a");
    /// assert_eq!(Cell::num(-0.001, 2).display(), "0.00"); // no "-0.00"
    /// assert_eq!(Cell::NotRun("no data".into()).display(), "not run: no data");
    /// ```
    pub fn display(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Num { value, decimals } => format_num(*value, *decimals),
            Cell::Int(i) => i.to_string(),
            Cell::NotRun(reason) => format!("not run: {reason}"),
            Cell::NotRunRef { key, .. } => format!("not run [{key}]"),
            Cell::Empty => "—".to_string(),
        }
    }

    /// How the cell reads as CSV text: numbers in full precision (shortest round-trip form),
    /// `"not run: <reason>"` for missing values, empty for [`Cell::Empty`]. ([`Table::to_csv`]
    /// writes a missing value as an empty cell and its reason in a `status` column.)
    ///
    /// ```
    /// use report::Cell;
    ///
    /// assert_eq!(Cell::num(0.123456789, 2).csv(), "0.123456789");
    /// assert_eq!(Cell::Empty.csv(), "");
    /// assert_eq!(Cell::text("a, b").csv(), "a, b"); // quoting is the writer's job
    /// ```
    pub fn csv(&self) -> String {
        match self {
            Cell::Num { value, .. } => format!("{value}"),
            Cell::Empty => String::new(),
            Cell::NotRunRef { reason, .. } => format!("not run: {reason}"),
            other => other.display(),
        }
    }

    /// Why the value is missing, for [`Cell::NotRun`] and [`Cell::NotRunRef`].
    ///
    /// ```
    /// use report::Cell;
    /// assert_eq!(Cell::NotRun("no data".into()).not_run_reason(), Some("no data"));
    /// assert_eq!(Cell::Int(3).not_run_reason(), None);
    /// ```
    pub fn not_run_reason(&self) -> Option<&str> {
        match self {
            Cell::NotRun(r) | Cell::NotRunRef { reason: r, .. } => Some(r),
            _ => None,
        }
    }
}

fn format_num(value: f64, decimals: usize) -> String {
    if value.is_nan() {
        // A rate with an empty denominator (e.g. error FP/(FP+TP) of a rule that never fires).
        return "n/a".to_string();
    }
    let s = format!("{value:.decimals$}");
    // "-0.0" reads as a sign error in a difference column.
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// A table with a stable `id` (used as `tables/<id>.csv`), a title, columns, rows and notes.
///
/// ```
/// use report::{Cell, Table};
///
/// let mut t = Table::new("t1", "Rules found", &["target", "rules"]);
/// t.push(vec![Cell::text("collision"), Cell::Int(11)]).unwrap();
/// t.note("Paper values from Table 1.");
/// assert_eq!((t.rows.len(), t.notes.len()), (1, 1));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// File stem of `tables/<id>.csv` and the HTML anchor `#tab-<id>`; unique within a report.
    pub id: String,
    /// Caption.
    pub title: String,
    /// Column headers.
    pub columns: Vec<String>,
    /// Rows, one cell per column each (enforced by [`Table::push`]).
    pub rows: Vec<Vec<Cell>>,
    /// Footnotes shown under the table (sources of reference values, caveats).
    pub notes: Vec<String>,
}

impl Table {
    /// An empty table with the given columns.
    ///
    /// ```
    /// let t = report::Table::new("t2", "Accuracy", &["method", "accuracy (%)"]);
    /// assert_eq!(t.columns, ["method", "accuracy (%)"]);
    /// assert!(t.rows.is_empty() && t.notes.is_empty());
    /// ```
    pub fn new(id: impl Into<String>, title: impl Into<String>, columns: &[&str]) -> Self {
        Table {
            id: id.into(),
            title: title.into(),
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: Vec::new(),
            notes: Vec::new(),
        }
    }

    /// Appends a row; it must have one cell per column.
    ///
    /// ```
    /// use report::{Cell, Table};
    ///
    /// let mut t = Table::new("t", "T", &["a", "b"]);
    /// assert!(t.push(vec![Cell::Int(1), Cell::Int(2)]).is_ok());
    /// // One cell for two columns: an error, and the table is unchanged.
    /// assert!(t.push(vec![Cell::Int(3)]).is_err());
    /// assert_eq!(t.rows.len(), 1);
    /// ```
    pub fn push(&mut self, row: Vec<Cell>) -> Result<(), Error> {
        if row.len() != self.columns.len() {
            return Err(Error::data(
                format!("table {}", self.id),
                format!(
                    "row has {} cells, the table has {} columns",
                    row.len(),
                    self.columns.len()
                ),
            ));
        }
        self.rows.push(row);
        Ok(())
    }

    /// Adds a footnote.
    ///
    /// ```
    /// let mut t = report::Table::new("t", "T", &["a"]);
    /// t.note("n/a: no run in the bin.");
    /// assert_eq!(t.notes, ["n/a: no run in the bin."]);
    /// ```
    pub fn note(&mut self, note: impl Into<String>) {
        self.notes.push(note.into());
    }

    /// The table as CSV (header + rows, RFC 4180 quoting). A value a stage did not produce is an
    /// empty cell, and the table then gains a last column `status`: `ok`, or `not run: <column>:
    /// <reason>` for each missing value of the row (`; `-separated). So a numeric column holds
    /// only numbers (or nothing) and parses as such.
    ///
    /// ```
    /// use report::{Cell, Table};
    ///
    /// let mut t = Table::new("t", "T", &["name", "value", "n"]);
    /// t.push(vec![Cell::text("a, b"), Cell::num(0.125, 1), Cell::Empty]).unwrap();
    /// let csv = String::from_utf8(t.to_csv().unwrap()).unwrap();
    /// assert_eq!(csv, "name,value,n\n\"a, b\",0.125,\n");
    /// // A missing value: an empty cell, the reason in the status column.
    /// t.push(vec![Cell::text("c"), Cell::NotRun("no SVM".into()), Cell::Int(3)]).unwrap();
    /// let csv = String::from_utf8(t.to_csv().unwrap()).unwrap();
    /// assert_eq!(csv, "name,value,n,status\n\"a, b\",0.125,,ok\nc,,3,not run: value: no SVM\n");
    /// ```
    pub fn to_csv(&self) -> Result<Vec<u8>, Error> {
        let err = |e: csv::Error| Error::Csv {
            table: self.id.clone(),
            message: e.to_string(),
        };
        let status = self
            .rows
            .iter()
            .flatten()
            .any(|c| c.not_run_reason().is_some());
        let mut w = csv::Writer::from_writer(Vec::new());
        let mut header = self.columns.clone();
        if status {
            header.push("status".into());
        }
        w.write_record(&header).map_err(err)?;
        for row in &self.rows {
            let mut fields: Vec<String> = Vec::with_capacity(row.len() + 1);
            let mut missing = Vec::new();
            for (cell, col) in row.iter().zip(&self.columns) {
                match cell.not_run_reason() {
                    Some(reason) => {
                        missing.push(format!("{col}: {reason}"));
                        fields.push(String::new());
                    }
                    None => fields.push(cell.csv()),
                }
            }
            if status {
                fields.push(if missing.is_empty() {
                    "ok".into()
                } else {
                    format!("not run: {}", missing.join("; "))
                });
            }
            w.write_record(&fields).map_err(err)?;
        }
        w.into_inner().map_err(|e| Error::Csv {
            table: self.id.clone(),
            message: e.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Expected CSV text written by hand (RFC 4180: fields with commas or quotes are quoted).
    #[test]
    fn csv_keeps_full_precision_and_quotes() {
        let mut t = Table::new("t", "T", &["name", "value", "n"]);
        t.push(vec![
            Cell::text("a, b"),
            Cell::num(0.123456789, 2),
            Cell::Int(3),
        ])
        .unwrap();
        t.push(vec![
            Cell::NotRun("no simulator".into()),
            Cell::Empty,
            Cell::Int(-1),
        ])
        .unwrap();
        let csv = String::from_utf8(t.to_csv().unwrap()).unwrap();
        assert_eq!(
            csv,
            "name,value,n,status\n\"a, b\",0.123456789,3,ok\n,,-1,not run: name: no simulator\n"
        );
    }

    #[test]
    fn rejects_rows_of_the_wrong_width() {
        let mut t = Table::new("t", "T", &["a", "b"]);
        assert!(t.push(vec![Cell::Int(1)]).is_err());
    }

    // Rounding by hand: 0.8455 to 1 decimal is 0.8; -0.00001 to 2 decimals must not print "-0.00".
    #[test]
    fn display_rounds_and_drops_negative_zero() {
        assert_eq!(Cell::num(84.55, 1).display(), "84.5"); // 84.55 is 84.5499.. in binary
        assert_eq!(Cell::num(-0.00001, 2).display(), "0.00");
        assert_eq!(Cell::num(-0.5, 1).display(), "-0.5");
        assert_eq!(Cell::NotRun("x".into()).display(), "not run: x");
        assert_eq!(Cell::num(f64::NAN, 1).display(), "n/a");
    }
}
