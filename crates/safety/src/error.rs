//! Typed errors of the safety crate. Every input error names where it happened (file, line, column).

use std::path::PathBuf;

/// Errors raised while loading data, fitting models or calibrating regions.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be opened or read.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A CSV file is malformed (wrong number of fields, bad UTF-8, ...).
    #[error("{}:{line}: {message}", path.display())]
    Csv {
        path: PathBuf,
        line: u64,
        message: String,
    },
    /// A column that the request needs is missing from the header.
    #[error("{}: missing column `{column}` ({needed_for})", path.display())]
    MissingColumn {
        path: PathBuf,
        column: String,
        needed_for: String,
    },
    /// A cell holds a value that is not what was expected.
    #[error("{}:{line}: column `{column}`: {message}", path.display())]
    BadValue {
        path: PathBuf,
        line: u64,
        column: String,
        message: String,
    },
    /// A file has no data rows.
    #[error("{}: no data rows", path.display())]
    Empty { path: PathBuf },
    /// A split file row does not correspond to the dataset.
    #[error("{}:{line}: {message}", path.display())]
    SplitMismatch {
        path: PathBuf,
        line: u64,
        message: String,
    },
    /// A split part has no rows.
    #[error("split part `{part}` is empty ({context})")]
    EmptyPart { part: String, context: String },
    /// The labels of a part are all the same class (the SVM needs both).
    #[error("split part `{part}` has a single class ({label}: all {class}); need both classes")]
    SingleClass {
        part: String,
        label: String,
        class: String,
    },
    /// A numerical parameter is out of its valid range.
    #[error("{name} = {value}: {expected}")]
    Parameter {
        name: String,
        value: String,
        expected: String,
    },
    /// Probabilistic scaling or conformal prediction cannot give the guarantee with this many points.
    #[error("calibration set too small: {0}")]
    CalibrationTooSmall(String),
    /// A model file (JSON or alpha CSV) is malformed or does not fit the request.
    #[error("{}: {message}", path.display())]
    Model { path: PathBuf, message: String },
    /// A file holds a different number of items than another file declares.
    #[error(
        "{}: {found} {what}, but {} declares {key} = {declared}",
        path.display(),
        declared_in.display()
    )]
    CountMismatch {
        path: PathBuf,
        what: String,
        found: usize,
        declared_in: PathBuf,
        key: String,
        declared: usize,
    },
    /// A finite feature value that the computation cannot handle without overflowing.
    #[error("{part} row {row} (0-based), feature `{column}` = {value:e}: {expected}")]
    FeatureRange {
        part: String,
        row: usize,
        column: String,
        value: f64,
        expected: String,
    },
    /// A score rho_bar(x) is NaN or infinite, so no threshold can be calibrated or applied.
    #[error("rho_bar of {part} row {row} (0-based{}) is {value}; regions need finite scores", run.map(|r| format!(", run {r}")).unwrap_or_default())]
    NonFiniteScore {
        part: String,
        row: usize,
        run: Option<u64>,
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
