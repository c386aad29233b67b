//! Errors of SkopeRules fitting and search.

/// Why SkopeRules could not be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SkopeError {
    #[error("no training rows")]
    Empty,
    #[error("training data has no feature columns")]
    NoFeatures,
    #[error("{rows} rows but {labels} labels")]
    LengthMismatch { rows: usize, labels: usize },
    #[error("row {row} has {len} values, expected {expected}")]
    RaggedRows {
        row: usize,
        len: usize,
        expected: usize,
    },
    #[error("feature `{name}` (column {col}) of row {row} is not a finite number")]
    NonFinite {
        row: usize,
        col: usize,
        name: String,
    },
    #[error(
        "the target class must have both positive and negative rows (got {positives} of {rows})"
    )]
    OneClass { positives: usize, rows: usize },
    #[error("{names} feature names for {cols} columns")]
    NameCount { names: usize, cols: usize },
    #[error("invalid parameter: {0}")]
    Param(String),
}
