//! Typed errors of the safety crate. Every input error names where it happened (file, line, column).

use std::path::PathBuf;

/// Errors raised while loading data, fitting models or calibrating regions. `path` is the file (or,
/// for the reader-based loaders, the name given for it); `line` is 1-based (the header is line 1);
/// a `row` is a 0-based index into the slice or part named beside it.
///
/// ```
/// use safety::{Dataset, Error};
/// let err =
///     Dataset::from_reader("runs.csv", "seed,safety_margin,eta,tau\n".as_bytes()).unwrap_err();
/// assert!(matches!(err, Error::Empty { .. }));
/// assert_eq!(err.to_string(), "runs.csv: no data rows");
/// ```
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be opened or read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system reported.
        #[source]
        source: std::io::Error,
    },
    /// A CSV file is malformed (wrong number of fields, bad UTF-8, ...).
    #[error("{}:{line}: {message}", path.display())]
    Csv {
        /// The file.
        path: PathBuf,
        /// Line of the problem.
        line: u64,
        /// The CSV reader's description.
        message: String,
    },
    /// A column that the request needs is missing from the header.
    #[error("{}: missing column `{column}` ({needed_for})", path.display())]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The header name that was looked for.
        column: String,
        /// Why it is needed.
        needed_for: String,
    },
    /// A cell holds a value that is not what was expected.
    #[error("{}:{line}: column `{column}`: {message}", path.display())]
    BadValue {
        /// The file.
        path: PathBuf,
        /// Line of the cell.
        line: u64,
        /// Header name of the cell's column.
        column: String,
        /// What is wrong with the value.
        message: String,
    },
    /// A file has no data rows.
    #[error("{}: no data rows", path.display())]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// A split file row does not correspond to the dataset.
    #[error("{}:{line}: {message}", path.display())]
    SplitMismatch {
        /// The split file.
        path: PathBuf,
        /// Line of the row.
        line: u64,
        /// How it disagrees with the dataset.
        message: String,
    },
    /// A split part has no rows.
    #[error("split part `{part}` is empty ({context})")]
    EmptyPart {
        /// `train`, `test` or `calib`.
        part: String,
        /// Why it came out empty.
        context: String,
    },
    /// The labels of a part are all the same class (the SVM needs both).
    #[error("split part `{part}` has a single class ({label}: all {class}); need both classes")]
    SingleClass {
        /// `train`, `test` or `calib`.
        part: String,
        /// The outcome being predicted (`safe`, ...).
        label: String,
        /// The one class present, e.g. `+1 (no collision)`.
        class: String,
    },
    /// A numerical parameter is out of its valid range.
    #[error("{name} = {value}: {expected}")]
    Parameter {
        /// The parameter (`sigma`, `epsilon`, `training row 3`, ...).
        name: String,
        /// Its value as given.
        value: String,
        /// The valid range, or why the value cannot be used.
        expected: String,
    },
    /// Probabilistic scaling or conformal prediction cannot give the guarantee with this many points.
    #[error("calibration set too small: {0}")]
    CalibrationTooSmall(String),
    /// A model file (JSON or alpha CSV) is malformed or does not fit the request.
    #[error("{}: {message}", path.display())]
    Model {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A file holds a different number of items than another file declares.
    #[error(
        "{}: {found} {what}, but {} declares {key} = {declared}",
        path.display(),
        declared_in.display()
    )]
    CountMismatch {
        /// The file that was counted.
        path: PathBuf,
        /// What was counted (`data rows`).
        what: String,
        /// How many it holds.
        found: usize,
        /// The file with the declaration.
        declared_in: PathBuf,
        /// The declaring key (`n_train`).
        key: String,
        /// The declared count.
        declared: usize,
    },
    /// A finite feature value that the computation cannot handle without overflowing.
    #[error("{part} row {row} (0-based), feature `{column}` = {value:e}: {expected}")]
    FeatureRange {
        /// Which input (`training`).
        part: String,
        /// 0-based row in that input.
        row: usize,
        /// Feature name of the offending value (the largest in magnitude of the row).
        column: String,
        /// The value.
        value: f64,
        /// The valid range.
        expected: String,
    },
    /// A score rho_bar(x) is NaN or infinite, so no threshold can be calibrated or applied.
    #[error(
        "rho_bar of {part} row {row} (0-based{}) is {value}; regions need finite scores",
        run.map(|r| format!(", run {r}")).unwrap_or_default()
    )]
    NonFiniteScore {
        /// `calib`, `test`, or `calibration` for scores passed directly to PS / CP.
        part: String,
        /// 0-based row in that part.
        row: usize,
        /// Run index (seed) of the row, when known.
        run: Option<u64>,
        /// The score.
        value: f64,
    },
}

/// Shorthand result type.
pub type Result<T> = std::result::Result<T, Error>;

/// `v` for messages: plain decimal in the usual range, scientific notation for extreme magnitudes
/// (Rust's `{}` writes 1e-200 with 200 digits).
pub(crate) fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() || (1e-5..1e16).contains(&a) {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}
