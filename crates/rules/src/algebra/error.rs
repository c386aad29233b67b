//! Errors of the rule algebra.

/// What went wrong when building, parsing or evaluating rules.
///
/// ```
/// use rules::{Rule, RuleError};
/// let err = Rule::parse("z > 1", &["x", "y"]).unwrap_err();
/// assert!(matches!(err, RuleError::UnknownFeature { .. }));
/// assert_eq!(err.to_string(), "unknown feature `z` in rule `z > 1` (known features: x, y)");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RuleError {
    /// A rule names a feature that is not in the feature list.
    #[error("unknown feature `{name}` in rule `{rule}` (known features: {known})")]
    UnknownFeature {
        /// The name as written in the rule.
        name: String,
        /// The whole rule text.
        rule: String,
        /// The known names, comma-separated.
        known: String,
    },
    /// A rule term could not be parsed.
    #[error("cannot parse rule term `{term}` in `{rule}`: {expected}")]
    BadTerm {
        /// The term that failed.
        term: String,
        /// The whole rule text.
        rule: String,
        /// What a term must look like.
        expected: &'static str,
    },
    /// A threshold is NaN or infinite.
    #[error("threshold of `{name}` must be a finite number, got {value}")]
    NonFiniteThreshold {
        /// Feature of the condition.
        name: String,
        /// The parsed threshold (NaN or ±inf).
        value: f64,
    },
    /// A condition refers to a column beyond the data's width.
    #[error("rule uses feature `{name}` (column {feature}) but the data has {n_features} columns")]
    FeatureOutOfRange {
        /// Feature name of the condition.
        name: String,
        /// Its column index.
        feature: usize,
        /// Columns the data has.
        n_features: usize,
    },
    /// Rows of a matrix have different lengths.
    #[error("row {row} has {len} values, expected {expected}")]
    RaggedRows {
        /// First row (0-based) whose length differs from row 0's.
        row: usize,
        /// Its length.
        len: usize,
        /// Row 0's length.
        expected: usize,
    },
    /// A flat matrix length is not a multiple of its width.
    #[error("flat matrix of {len} values is not a multiple of {n_features} features")]
    BadFlatShape {
        /// Number of values given.
        len: usize,
        /// Requested row width.
        n_features: usize,
    },
    /// Predictions and labels differ in length.
    #[error("{predictions} predictions but {labels} labels")]
    LengthMismatch {
        /// Number of predictions.
        predictions: usize,
        /// Number of labels.
        labels: usize,
    },
    /// A label is not ±1.
    #[error("label at row {row} is {value}, expected +1 or -1")]
    BadLabel {
        /// Row (0-based) of the label.
        row: usize,
        /// The label's value.
        value: f64,
    },
}
