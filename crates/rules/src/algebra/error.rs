//! Errors of the rule algebra.

/// What went wrong when building, parsing or evaluating rules.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RuleError {
    /// A rule names a feature that is not in the feature list.
    #[error("unknown feature `{name}` in rule `{rule}` (known features: {known})")]
    UnknownFeature {
        name: String,
        rule: String,
        known: String,
    },
    /// A rule term could not be parsed.
    #[error("cannot parse rule term `{term}` in `{rule}`: {expected}")]
    BadTerm {
        term: String,
        rule: String,
        expected: &'static str,
    },
    /// A threshold is NaN or infinite.
    #[error("threshold of `{name}` must be a finite number, got {value}")]
    NonFiniteThreshold { name: String, value: f64 },
    /// A condition refers to a column beyond the data's width.
    #[error("rule uses feature `{name}` (column {feature}) but the data has {n_features} columns")]
    FeatureOutOfRange {
        name: String,
        feature: usize,
        n_features: usize,
    },
    /// Rows of a matrix have different lengths.
    #[error("row {row} has {len} values, expected {expected}")]
    RaggedRows {
        row: usize,
        len: usize,
        expected: usize,
    },
    /// A flat matrix length is not a multiple of its width.
    #[error("flat matrix of {len} values is not a multiple of {n_features} features")]
    BadFlatShape { len: usize, n_features: usize },
    /// Predictions and labels differ in length.
    #[error("{predictions} predictions but {labels} labels")]
    LengthMismatch { predictions: usize, labels: usize },
    /// A label is not ±1.
    #[error("label at row {row} is {value}, expected +1 or -1")]
    BadLabel { row: usize, value: f64 },
}
