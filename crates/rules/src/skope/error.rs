//! Errors of SkopeRules fitting and search.

/// Why SkopeRules could not be fitted.
///
/// ```
/// use rules::skope::{SkopeError, SkopeParams, SkopeRules};
/// let rows = vec![vec![0.0], vec![1.0], vec![2.0], vec![3.0]];
/// let err = SkopeRules::fit(
///     &rows,
///     &[false; 4],
///     &["x".to_string()],
///     &SkopeParams::default(),
/// )
/// .unwrap_err();
/// assert_eq!(
///     err,
///     SkopeError::OneClass {
///         positives: 0,
///         rows: 4
///     }
/// );
/// assert_eq!(
///     err.to_string(),
///     "the target class must have both positive and negative rows (got 0 of 4)"
/// );
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SkopeError {
    /// The training data has no row.
    #[error("no training rows")]
    Empty,
    /// The training rows have no column.
    #[error("training data has no feature columns")]
    NoFeatures,
    /// Rows and labels differ in number.
    #[error("{rows} rows but {labels} labels")]
    LengthMismatch {
        /// Number of rows.
        rows: usize,
        /// Number of labels.
        labels: usize,
    },
    /// A row's length differs from row 0's.
    #[error("row {row} has {len} values, expected {expected}")]
    RaggedRows {
        /// The row (0-based).
        row: usize,
        /// Its length.
        len: usize,
        /// Row 0's length.
        expected: usize,
    },
    /// A NaN or infinite feature value.
    #[error("feature `{name}` (column {col}) of row {row} is not a finite number")]
    NonFinite {
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        col: usize,
        /// Feature name of the column.
        name: String,
    },
    /// The labels are all `true` or all `false`.
    #[error(
        "the target class must have both positive and negative rows (got {positives} of {rows})"
    )]
    OneClass {
        /// Rows of the target class.
        positives: usize,
        /// All rows.
        rows: usize,
    },
    /// Feature names and columns differ in number.
    #[error("{names} feature names for {cols} columns")]
    NameCount {
        /// Number of names.
        names: usize,
        /// Number of columns.
        cols: usize,
    },
    /// A hyper-parameter out of range, an empty search, or test data a model cannot be applied to.
    #[error("invalid parameter: {0}")]
    Param(String),
}
