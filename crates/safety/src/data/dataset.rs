//! Runs tables: toposafe's own `runs.csv` and the paper's `dataset.csv`.

use super::table::RawTable;
use crate::error::{Error, Result};
use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use vocab::{Feature, FeatureSet, LabelMapping, Outcome};

/// The layout a runs table was read from.
///
/// ```
/// use safety::{Dataset, DatasetFormat, Feature};
/// // The paper's header: no `seed` column, so row i is run i.
/// let csv = "SafetyMargin,Eta,Tau,NumberOfCollisions,meanEntropy\n\
///            0.1,0.5,0.5,2,2.7\n0.4,0.5,0.5,0,2.6\n";
/// let dataset = Dataset::from_reader("dataset.csv", csv.as_bytes()).unwrap();
/// assert_eq!(dataset.format, DatasetFormat::Paper);
/// assert_eq!(dataset.run_ids, [0, 1]);
/// assert_eq!(dataset.column(Feature::MeanEntropy), Some(&[2.7, 2.6][..]));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DatasetFormat {
    /// `toposafe simulate`: `seed,safety_margin,eta,tau,steps,collisions,deadlocks,mean_entropy,...`.
    Toposafe,
    /// The paper's `dataset.csv`: `SafetyMargin,Eta,Tau,NumberOfCollisions[,NumberOfDeadlocks],
    /// meanEntropy,...`; row i is run i (seed i).
    Paper,
}

/// One column as read: its header name and values.
#[derive(Debug, Clone)]
struct Column {
    name: String,
    values: Vec<f64>,
}

/// A runs table: one row per simulated run, with behaviour parameters, event counts and features.
///
/// ```
/// use safety::{Dataset, Error};
/// let runs = "seed,safety_margin,eta,tau,collisions\n10,0.1,0.5,0.5,2\n11,0.4,0.5,0.5,0\n";
/// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
/// assert_eq!(dataset.run_ids, [10, 11]);
/// // A table without HL's parameters (an ORCA experiment imported from navground) loads; the
/// // behaviour feature set is refused on it, naming the column.
/// let orca = "seed,safety_margin,time_horizon,collisions\n0,0.1,2.5,0\n".as_bytes();
/// let dataset = Dataset::from_reader("runs.csv", orca).unwrap();
/// let err = dataset.feature_names(safety::FeatureSet::Behavior).unwrap_err();
/// assert!(matches!(err, Error::MissingColumn { ref column, .. } if column == "eta"));
/// ```
#[derive(Debug, Clone)]
pub struct Dataset {
    /// The file it was read from.
    pub path: PathBuf,
    /// Which layout the file has.
    pub format: DatasetFormat,
    /// Run index (= navground seed) of each row: the `seed` column, or the row number for the paper.
    pub run_ids: Vec<u64>,
    row_by_run: std::collections::HashMap<u64, usize>,
    lines: Vec<u64>,
    features: BTreeMap<Feature, Column>,
    collisions: Option<Column>,
    deadlocks: Option<Column>,
}

const TOPOSAFE_COLLISIONS: &str = "collisions";
const TOPOSAFE_DEADLOCKS: &str = "deadlocks";
const PAPER_COLLISIONS: &str = "NumberOfCollisions";
const PAPER_DEADLOCKS: &str = "NumberOfDeadlocks";

impl Dataset {
    /// Reads a runs table; the format is recognised from the header (`seed` -> toposafe, else the
    /// paper's). Feature columns, the behaviour parameters among them, may be absent: they are
    /// checked when a feature set is requested.
    ///
    /// ```
    /// use safety::Dataset;
    /// let dir =
    ///     std::env::temp_dir().join(format!("safety-doc-dataset-load-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let path = dir.join("runs.csv");
    /// std::fs::write(
    ///     &path,
    ///     "seed,safety_margin,eta,tau\n0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n",
    /// )
    /// .unwrap();
    /// let dataset = Dataset::load(&path).unwrap();
    /// assert_eq!((dataset.len(), dataset.path.as_path()), (2, path.as_path()));
    /// assert!(Dataset::load(&dir.join("missing.csv")).is_err());
    /// std::fs::remove_dir_all(&dir).unwrap();
    /// ```
    pub fn load(path: &Path) -> Result<Dataset> {
        Dataset::from_table(RawTable::read(path)?)
    }

    /// [`Dataset::load`] from any reader; `name` stands for the file in messages and in
    /// [`Dataset::path`].
    ///
    /// ```
    /// use safety::{Dataset, DatasetFormat, Feature, LabelMapping, Outcome};
    /// let runs = "seed,safety_margin,eta,tau,collisions\n0,0.1,0.5,0.5,2\n1,0.4,0.5,0.5,0\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// assert_eq!(dataset.format, DatasetFormat::Toposafe);
    /// assert_eq!(dataset.column(Feature::SafetyMargin), Some(&[0.1, 0.4][..]));
    /// // +1 = safe (no collision).
    /// assert_eq!(dataset.labels(Outcome::Safe, LabelMapping::Correct, &[0, 1]).unwrap(), [-1, 1]);
    /// let bad = "seed,safety_margin,eta,tau\n0,0.1,fast,0.5\n";
    /// let err = Dataset::from_reader("runs.csv", bad.as_bytes()).unwrap_err();
    /// assert_eq!(err.to_string(), "runs.csv:2: column `eta`: `fast` is not a number");
    /// ```
    pub fn from_reader(name: impl AsRef<Path>, reader: impl Read) -> Result<Dataset> {
        Dataset::from_table(RawTable::from_reader(name.as_ref(), reader)?)
    }

    fn from_table(table: RawTable) -> Result<Dataset> {
        let path = table.path.as_path();
        let format = if table.column_index("seed").is_some() {
            DatasetFormat::Toposafe
        } else {
            DatasetFormat::Paper
        };
        let run_ids = match format {
            DatasetFormat::Toposafe => {
                let col = table.require_column("seed", "run index")?;
                table
                    .rows
                    .iter()
                    .zip(&table.lines)
                    .map(|(row, &line)| {
                        row[col].parse::<u64>().map_err(|_| Error::BadValue {
                            path: path.to_path_buf(),
                            line,
                            column: "seed".into(),
                            message: format!("`{}` is not a non-negative integer", row[col]),
                        })
                    })
                    .collect::<Result<Vec<u64>>>()?
            }
            DatasetFormat::Paper => (0..table.rows.len() as u64).collect(),
        };
        let mut seen = std::collections::HashMap::new();
        for (i, &id) in run_ids.iter().enumerate() {
            if let Some(prev) = seen.insert(id, i) {
                return Err(Error::BadValue {
                    path: path.to_path_buf(),
                    line: table.lines[i],
                    column: "seed".into(),
                    message: format!("run {id} already on line {}", table.lines[prev]),
                });
            }
        }
        let name_of = |f: Feature| match format {
            DatasetFormat::Toposafe => Some(f.toposafe_name()),
            DatasetFormat::Paper => f.paper_name(),
        };
        let mut features = BTreeMap::new();
        for f in Feature::ALL {
            let Some(name) = name_of(f) else { continue };
            if let Some(col) = table.column_index(name) {
                features.insert(
                    f,
                    Column {
                        name: name.to_string(),
                        values: table.float_column(col)?,
                    },
                );
            }
        }
        let (coll_name, dead_name) = match format {
            DatasetFormat::Toposafe => (TOPOSAFE_COLLISIONS, TOPOSAFE_DEADLOCKS),
            DatasetFormat::Paper => (PAPER_COLLISIONS, PAPER_DEADLOCKS),
        };
        let count = |name: &str| -> Result<Option<Column>> {
            table
                .column_index(name)
                .map(|col| {
                    Ok(Column {
                        name: name.to_string(),
                        values: table.count_column(col)?,
                    })
                })
                .transpose()
        };
        Ok(Dataset {
            path: path.to_path_buf(),
            format,
            run_ids,
            row_by_run: seen,
            lines: table.lines.clone(),
            features,
            collisions: count(coll_name)?,
            deadlocks: count(dead_name)?,
        })
    }

    /// Number of runs.
    ///
    /// ```
    /// let runs = "seed,safety_margin,eta,tau\n0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n2,0.3,0.5,0.5\n";
    /// let dataset = safety::Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// assert_eq!(dataset.len(), 3);
    /// ```
    pub fn len(&self) -> usize {
        self.run_ids.len()
    }

    /// True when there are no runs (never after a successful [`Dataset::load`]).
    ///
    /// ```
    /// let runs = "seed,safety_margin,eta,tau\n0,0.1,0.5,0.5\n";
    /// assert!(
    ///     !safety::Dataset::from_reader("runs.csv", runs.as_bytes())
    ///         .unwrap()
    ///         .is_empty()
    /// );
    /// // A header without rows is refused on reading.
    /// let header_only = "seed,safety_margin,eta,tau\n";
    /// assert!(safety::Dataset::from_reader("runs.csv", header_only.as_bytes()).is_err());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.run_ids.is_empty()
    }

    /// The 1-based file line of dataset row `row`.
    ///
    /// ```
    /// let runs = "seed,safety_margin,eta,tau\n0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n";
    /// let dataset = safety::Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// // Line 1 is the header.
    /// assert_eq!((dataset.line(0), dataset.line(1)), (2, 3));
    /// ```
    pub fn line(&self, row: usize) -> u64 {
        self.lines[row]
    }

    /// Row of the run with index (seed) `run`.
    ///
    /// ```
    /// let runs = "seed,safety_margin,eta,tau\n20,0.1,0.5,0.5\n10,0.2,0.5,0.5\n";
    /// let dataset = safety::Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// assert_eq!(dataset.row_of_run(10), Some(1));
    /// assert_eq!(dataset.row_of_run(5), None);
    /// ```
    pub fn row_of_run(&self, run: u64) -> Option<usize> {
        self.row_by_run.get(&run).copied()
    }

    /// The values of feature `f`, if the file has that column.
    ///
    /// ```
    /// use safety::{Dataset, Feature};
    /// let runs = "seed,safety_margin,eta,tau\n0,0.1,0.5,0.6\n1,0.2,0.5,0.7\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// assert_eq!(dataset.column(Feature::Tau), Some(&[0.6, 0.7][..])); // s
    /// assert_eq!(dataset.column(Feature::MeanEntropy), None); // no such column in the file
    /// ```
    pub fn column(&self, f: Feature) -> Option<&[f64]> {
        self.features.get(&f).map(|c| c.values.as_slice())
    }

    /// The header names of the features of `set`, as written in this file (paper names for the
    /// paper's CSVs, toposafe names otherwise). Errors if a column is missing.
    ///
    /// ```
    /// use safety::{Dataset, FeatureSet};
    /// let csv = "SafetyMargin,Eta,Tau,NumberOfCollisions\n0.1,0.5,0.5,2\n";
    /// let dataset = Dataset::from_reader("dataset.csv", csv.as_bytes()).unwrap();
    /// assert_eq!(
    ///     dataset.feature_names(FeatureSet::Behavior).unwrap(),
    ///     ["SafetyMargin", "Eta", "Tau"]
    /// );
    /// assert_eq!(
    ///     dataset
    ///         .feature_names(FeatureSet::Topological)
    ///         .unwrap_err()
    ///         .to_string(),
    ///     "dataset.csv: missing column `meanEntropy` (feature set `topological`)"
    /// );
    /// ```
    pub fn feature_names(&self, set: FeatureSet) -> Result<Vec<String>> {
        set.features()
            .iter()
            .map(|&f| {
                self.features
                    .get(&f)
                    .map(|c| c.name.clone())
                    .ok_or_else(|| self.missing_feature(f, set))
            })
            .collect()
    }

    fn missing_feature(&self, f: Feature, set: FeatureSet) -> Error {
        let column = match self.format {
            DatasetFormat::Paper => f.paper_name().unwrap_or(f.toposafe_name()),
            DatasetFormat::Toposafe => f.toposafe_name(),
        };
        Error::MissingColumn {
            path: self.path.clone(),
            column: column.to_string(),
            needed_for: format!("feature set `{}`", set.name()),
        }
    }

    /// Feature vectors of `rows` for `set`, in model input order. NaN or infinite values are errors
    /// naming file, line and column.
    ///
    /// ```
    /// use safety::{Dataset, FeatureSet};
    /// // Row 1 has an empty `eta` cell (read as NaN).
    /// let runs = "seed,safety_margin,eta,tau\n0,0.1,0.5,0.6\n1,0.2,,0.6\n2,0.3,0.4,0.6\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let x = dataset
    ///     .feature_matrix(FeatureSet::Behavior, &[2, 0])
    ///     .unwrap();
    /// // (sigma in m, eta in s, tau in s), in `rows` order.
    /// assert_eq!(x, [[0.3, 0.4, 0.6], [0.1, 0.5, 0.6]]);
    /// assert_eq!(
    ///     dataset
    ///         .feature_matrix(FeatureSet::Behavior, &[1])
    ///         .unwrap_err()
    ///         .to_string(),
    ///     "runs.csv:3: column `eta`: feature value `NaN` is not a finite number"
    /// );
    /// ```
    pub fn feature_matrix(&self, set: FeatureSet, rows: &[usize]) -> Result<Vec<Vec<f64>>> {
        let cols: Vec<&Column> = set
            .features()
            .iter()
            .map(|&f| {
                self.features
                    .get(&f)
                    .ok_or_else(|| self.missing_feature(f, set))
            })
            .collect::<Result<_>>()?;
        rows.iter()
            .map(|&r| {
                cols.iter()
                    .map(|c| {
                        let v = c.values[r];
                        if v.is_finite() {
                            Ok(v)
                        } else {
                            Err(Error::BadValue {
                                path: self.path.clone(),
                                line: self.lines[r],
                                column: c.name.clone(),
                                message: format!("feature value `{v}` is not a finite number"),
                            })
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// True if the file has the count column(s) that `label` needs.
    ///
    /// ```
    /// use safety::{Dataset, Outcome};
    /// let runs = "seed,safety_margin,eta,tau,collisions\n0,0.1,0.5,0.5,2\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// assert!(dataset.has_counts_for(Outcome::Safe));
    /// assert!(!dataset.has_counts_for(Outcome::Efficient)); // no `deadlocks` column
    /// assert!(!dataset.has_counts_for(Outcome::Compliant)); // needs both
    /// ```
    pub fn has_counts_for(&self, label: Outcome) -> bool {
        match label {
            Outcome::Safe => self.collisions.is_some(),
            Outcome::Efficient => self.deadlocks.is_some(),
            Outcome::Compliant => self.collisions.is_some() && self.deadlocks.is_some(),
        }
    }

    /// The event count of `row` for `label` (collision records, deadlocked agents, or their sum for
    /// `Compliant`); `None` if the column is missing.
    ///
    /// ```
    /// use safety::{Dataset, Outcome};
    /// let runs = "seed,safety_margin,eta,tau,collisions,deadlocks\n0,0.1,0.5,0.5,2,1\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// assert_eq!(dataset.count(Outcome::Safe, 0), Some(2.0));
    /// assert_eq!(dataset.count(Outcome::Efficient, 0), Some(1.0));
    /// assert_eq!(dataset.count(Outcome::Compliant, 0), Some(3.0)); // 2 + 1
    /// ```
    pub fn count(&self, label: Outcome, row: usize) -> Option<f64> {
        let c = self.collisions.as_ref().map(|c| c.values[row]);
        let d = self.deadlocks.as_ref().map(|c| c.values[row]);
        match label {
            Outcome::Safe => c,
            Outcome::Efficient => d,
            Outcome::Compliant => Some(c? + d?),
        }
    }

    /// ±1 labels of `rows` (+1 = good outcome). `Compliant` always uses the correct mapping (the
    /// paper's compliant experiment mapped its labels correctly, spec §4.3).
    ///
    /// ```
    /// use safety::{Dataset, LabelMapping, Outcome};
    /// let runs = "seed,safety_margin,eta,tau,collisions,deadlocks\n\
    ///             0,0.1,0.5,0.5,1,0\n1,0.2,0.5,0.5,2,0\n2,0.3,0.5,0.5,0,0\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let rows = [0, 1, 2];
    /// // Collision counts 1, 2, 0: correct labels -1, -1, +1; the paper's keep a count of 1 at +1.
    /// assert_eq!(
    ///     dataset
    ///         .labels(Outcome::Safe, LabelMapping::Correct, &rows)
    ///         .unwrap(),
    ///     [-1, -1, 1]
    /// );
    /// assert_eq!(
    ///     dataset
    ///         .labels(Outcome::Safe, LabelMapping::Paper, &rows)
    ///         .unwrap(),
    ///     [1, -1, 1]
    /// );
    /// // Compliant (counts 1 + 0, 2 + 0, 0 + 0) ignores the paper's mapping.
    /// assert_eq!(
    ///     dataset
    ///         .labels(Outcome::Compliant, LabelMapping::Paper, &rows)
    ///         .unwrap(),
    ///     [-1, -1, 1]
    /// );
    /// ```
    pub fn labels(&self, label: Outcome, mapping: LabelMapping, rows: &[usize]) -> Result<Vec<i8>> {
        if !self.has_counts_for(label) {
            return Err(self.missing_count(label));
        }
        let mapping = if label == Outcome::Compliant {
            LabelMapping::Correct
        } else {
            mapping
        };
        Ok(rows
            .iter()
            .map(|&r| mapping.label_from_count(self.count(label, r).unwrap_or(0.0)))
            .collect())
    }

    pub(crate) fn missing_count(&self, label: Outcome) -> Error {
        let (c, d) = match self.format {
            DatasetFormat::Toposafe => (TOPOSAFE_COLLISIONS, TOPOSAFE_DEADLOCKS),
            DatasetFormat::Paper => (PAPER_COLLISIONS, PAPER_DEADLOCKS),
        };
        let column = match label {
            Outcome::Safe => c,
            Outcome::Efficient => d,
            Outcome::Compliant if self.collisions.is_none() => c,
            Outcome::Compliant => d,
        };
        Error::MissingColumn {
            path: self.path.clone(),
            column: column.to_string(),
            needed_for: format!("label `{}`", label.name()),
        }
    }
}
