//! Errors of the Anchors explainer and of the local-rule procedure.

/// What went wrong when fitting the explainer, explaining a point or evaluating anchors.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnchorError {
    /// No training rows: there is nothing to discretise or sample from.
    #[error("the training data is empty (need at least one row to discretise and sample from)")]
    EmptyTrain,
    /// Zero features.
    #[error("the data has no features")]
    NoFeatures,
    /// The flat training matrix is not a whole number of rows.
    #[error("training data has {len} values, not a multiple of the {n_features} features")]
    BadShape { len: usize, n_features: usize },
    /// Names and columns disagree.
    #[error("{names} feature names given for {n_features} feature columns")]
    NameCount { names: usize, n_features: usize },
    /// A NaN or infinite value in the data.
    #[error("{what} row {row}, feature `{feature}`: value {value} is not a finite number")]
    NonFinite {
        what: &'static str,
        row: usize,
        feature: String,
        value: f64,
    },
    /// A point to explain has the wrong number of values.
    #[error("point {point} has {len} values, expected {n_features}")]
    PointWidth {
        point: usize,
        len: usize,
        n_features: usize,
    },
    /// Too many predicates for the bit-set representation.
    #[error(
        "{predicates} candidate predicates (3 per feature) exceed the supported 128; use at most 42 features"
    )]
    TooManyPredicates { predicates: usize },
    /// A configuration value out of range.
    #[error("anchors setting `{name}` = {value} is invalid: {expected}")]
    BadConfig {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// The classifier returned the wrong number of labels.
    #[error("the classifier returned {got} labels for {expected} rows")]
    ClassifierOutput { got: usize, expected: usize },
    /// No point lies within the border band of the region.
    #[error(
        "no point labelled +1 by the region lies within {d} of its border ({n_positive} of {n} points are labelled +1); nothing to explain (try a larger --border)"
    )]
    NoBorderPoints { d: f64, n_positive: usize, n: usize },
    /// Every border point got an empty anchor (or a −1 anchor), so there is no union.
    #[error(
        "none of the {explained} border points got a non-empty anchor for the +1 class; there is no union to evaluate"
    )]
    NoAnchors { explained: usize },
    /// Label vectors of the wrong length.
    #[error("{what}: {got} labels for {expected} points")]
    LabelCount {
        what: &'static str,
        got: usize,
        expected: usize,
    },
    /// A rule error (unknown feature, bad width, bad label, ...).
    #[error(transparent)]
    Rule(#[from] crate::algebra::RuleError),
}
