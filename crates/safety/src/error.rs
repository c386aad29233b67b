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
}

/// Shorthand result type.
pub type Result<T> = std::result::Result<T, Error>;
