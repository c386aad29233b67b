//! Paper-versus-this-run tables: every metric gets three columns, paper, this run and difference.

use crate::table::{Cell, Table};

/// A value this run produced, or the reason it could not.
///
/// ```
/// use report::Measured;
/// // A stage that produced nothing carries its reason, never a number.
/// let m = Measured::from_option(None, "no SVM");
/// assert_eq!(m, Measured::NotRun("no SVM".into()));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Measured {
    /// The value, in the unit of the paper's column (e.g. %).
    Value(f64),
    /// Why the stage producing it did not run.
    NotRun(String),
}

impl Measured {
    /// `Value(v)` for `Some(v)`, `NotRun(reason)` for `None`.
    ///
    /// ```
    /// use report::Measured;
    /// assert_eq!(Measured::from_option(Some(84.1), "unused"), Measured::Value(84.1));
    /// ```
    pub fn from_option(v: Option<f64>, reason: &str) -> Self {
        match v {
            Some(v) => Measured::Value(v),
            None => Measured::NotRun(reason.to_string()),
        }
    }
}

/// Builder of a comparison table: key columns (e.g. features, method, metric) then
/// `paper`, `this run`, `difference` (this run − paper).
///
/// ```
/// use report::{ComparisonTable, Measured};
///
/// let mut c = ComparisonTable::new("t2", "Table 2", &["method", "metric"]);
/// c.row(&["CP", "ACC"], Some(83.7), Measured::Value(84.1), 1);
/// c.row(&["CP", "TPR"], Some(84.1), Measured::NotRun("no SVM".into()), 1);
/// let t = c.finish();
/// let shown: Vec<String> = t.rows[0].iter().map(|cell| cell.display()).collect();
/// assert_eq!(shown, ["CP", "ACC", "83.7", "84.1", "0.4"]);
/// assert_eq!(t.rows[1][3].display(), "not run [1]");
/// assert_eq!(t.notes, ["[1] not run: no SVM"]);
/// ```
#[derive(Debug, Clone)]
pub struct ComparisonTable {
    table: Table,
    keys: usize,
    /// Distinct not-run reasons, footnoted once each as `[k] not run: reason`.
    reasons: Vec<String>,
}

impl ComparisonTable {
    /// A comparison table with the given key columns.
    ///
    /// ```
    /// let t = report::ComparisonTable::new("t1", "Table 1", &["target"]).finish();
    /// assert_eq!(t.columns, ["target", "paper", "this run", "difference"]);
    /// ```
    pub fn new(id: &str, title: &str, key_columns: &[&str]) -> Self {
        let mut columns: Vec<&str> = key_columns.to_vec();
        columns.extend(["paper", "this run", "difference"]);
        ComparisonTable {
            table: Table::new(id, title, &columns),
            keys: key_columns.len(),
            reasons: Vec::new(),
        }
    }

    /// Adds one compared value. `paper = None` marks a value the paper does not give: the row is
    /// labelled "ours (not in the paper)" and has no difference. Panics unless there is one key
    /// per key column.
    ///
    /// ```
    /// use report::{ComparisonTable, Measured};
    ///
    /// let mut c = ComparisonTable::new("t", "T", &["metric"]);
    /// c.row(&["rules"], None, Measured::Value(12.0), 0);
    /// c.row(&["ACC"], Some(80.0), Measured::Value(79.5), 1);
    /// let t = c.finish();
    /// assert_eq!(t.rows[0][1].display(), "ours (not in the paper)");
    /// assert_eq!(t.rows[0][3].display(), "—"); // no difference without a paper value
    /// assert_eq!(t.rows[1][3].display(), "-0.5");
    /// ```
    pub fn row(&mut self, keys: &[&str], paper: Option<f64>, ours: Measured, decimals: usize) {
        assert_eq!(keys.len(), self.keys, "one key per key column");
        let mut row: Vec<Cell> = keys.iter().map(|k| Cell::text(*k)).collect();
        row.push(match paper {
            Some(p) => Cell::num(p, decimals),
            None => Cell::text("ours (not in the paper)"),
        });
        match &ours {
            Measured::Value(v) => row.push(Cell::num(*v, decimals)),
            Measured::NotRun(r) => {
                let key = match self.reasons.iter().position(|x| x == r) {
                    Some(k) => k + 1,
                    None => {
                        self.reasons.push(r.clone());
                        self.reasons.len()
                    }
                };
                row.push(Cell::NotRunRef {
                    key,
                    reason: r.clone(),
                });
            }
        }
        row.push(match (paper, &ours) {
            (Some(p), Measured::Value(v)) => Cell::num(v - p, decimals),
            _ => Cell::Empty,
        });
        self.table.rows.push(row);
    }

    /// Adds a footnote.
    ///
    /// ```
    /// let mut c = report::ComparisonTable::new("t", "T", &["metric"]);
    /// c.note("Paper values: Table 2.");
    /// assert_eq!(c.finish().notes, ["Paper values: Table 2."]);
    /// ```
    pub fn note(&mut self, note: impl Into<String>) {
        self.table.note(note);
    }

    /// The finished table (not-run reasons appended as footnotes).
    ///
    /// ```
    /// use report::{ComparisonTable, Measured};
    ///
    /// let mut c = ComparisonTable::new("t", "T", &["metric"]);
    /// c.note("First note.");
    /// // The same reason twice gets one footnote.
    /// c.row(&["ACC"], Some(80.0), Measured::NotRun("no SVM".into()), 1);
    /// c.row(&["TPR"], Some(70.0), Measured::NotRun("no SVM".into()), 1);
    /// let t = c.finish();
    /// assert_eq!(t.notes, ["First note.", "[1] not run: no SVM"]);
    /// assert_eq!(t.rows[1][2].display(), "not run [1]");
    /// ```
    pub fn finish(mut self) -> Table {
        for (k, r) in self.reasons.iter().enumerate() {
            self.table.notes.push(format!("[{}] not run: {r}", k + 1));
        }
        self.table
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Differences computed by hand: 84.1 - 83.7 = 0.4; the paper-less row has no difference.
    #[test]
    fn three_columns_paper_ours_difference() {
        let mut c = ComparisonTable::new("t2", "Table 2", &["method", "metric"]);
        c.row(&["CP", "ACC"], Some(83.7), Measured::Value(84.1), 1);
        c.row(
            &["CP", "TPR"],
            Some(84.1),
            Measured::NotRun("no SVM".into()),
            1,
        );
        c.row(&["compliant", "ACC"], None, Measured::Value(80.0), 1);
        let t = c.finish();
        assert_eq!(
            t.columns,
            ["method", "metric", "paper", "this run", "difference"]
        );
        let shown: Vec<Vec<String>> = t
            .rows
            .iter()
            .map(|r| r.iter().map(Cell::display).collect())
            .collect();
        assert_eq!(shown[0], ["CP", "ACC", "83.7", "84.1", "0.4"]);
        assert_eq!(shown[1], ["CP", "TPR", "84.1", "not run [1]", "—"]);
        assert_eq!(t.notes.last().unwrap(), "[1] not run: no SVM");
        assert_eq!(t.rows[1][3].csv(), "not run: no SVM");
        assert_eq!(
            shown[2],
            ["compliant", "ACC", "ours (not in the paper)", "80.0", "—"]
        );
    }
}
