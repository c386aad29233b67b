//! Errors of the Anchors explainer and of the local-rule procedure.

/// What went wrong when fitting the explainer, explaining a point or evaluating anchors.
///
/// ```
/// use rules::anchors::{AnchorError, AnchorExplainer};
/// let err = AnchorExplainer::new(vec!["x".into(), "y".into()], &[1.0, 2.0, 3.0]).unwrap_err();
/// assert_eq!(err, AnchorError::BadShape { len: 3, n_features: 2 });
/// assert_eq!(err.to_string(), "training data has 3 values, not a multiple of the 2 features");
/// ```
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
    BadShape {
        /// Number of values given.
        len: usize,
        /// Row width (number of feature names).
        n_features: usize,
    },
    /// Names and columns disagree.
    #[error("{names} feature names given for {n_features} feature columns")]
    NameCount {
        /// Number of names.
        names: usize,
        /// Number of columns.
        n_features: usize,
    },
    /// A NaN or infinite value in the data.
    #[error("{what} row {row}, feature `{feature}`: value {value} is not a finite number")]
    NonFinite {
        /// Which input: `"training"` or `"point"`.
        what: &'static str,
        /// Row (0-based) of the training data, or index of the explained point.
        row: usize,
        /// Feature name.
        feature: String,
        /// The value (NaN or ±inf).
        value: f64,
    },
    /// A point to explain has the wrong number of values.
    #[error("point {point} has {len} values, expected {n_features}")]
    PointWidth {
        /// Index of the point.
        point: usize,
        /// Values it has.
        len: usize,
        /// Values expected.
        n_features: usize,
    },
    /// Too many predicates for the bit-set representation.
    #[error(
        "the {grid} grid gives {predicates} candidate predicates over {n_features} features, more than the supported 128; use a coarser --grid (at most {} cuts per feature, e.g. --grid {}) or fewer features", 128 / .n_features.max(&1), (128 / .n_features.max(&1)).min(255) + 1
    )]
    TooManyPredicates {
        /// Number of distinct cuts over all features.
        predicates: usize,
        /// The grid (its display).
        grid: String,
        /// Number of features.
        n_features: usize,
    },
    /// A discretisation that cannot be used.
    #[error("anchors grid `{grid}`: {reason}")]
    BadGrid {
        /// The grid as given.
        grid: String,
        /// Why it cannot be used, with a suggestion.
        reason: &'static str,
    },
    /// A configuration value out of range.
    #[error("anchors setting `{name}` = {value} is invalid: {expected}")]
    BadConfig {
        /// Name of the setting.
        name: &'static str,
        /// Its value (integers converted to f64).
        value: f64,
        /// The allowed range.
        expected: &'static str,
    },
    /// The classifier returned the wrong number of labels.
    #[error("the classifier returned {got} labels for {expected} rows")]
    ClassifierOutput {
        /// Labels returned.
        got: usize,
        /// Rows given.
        expected: usize,
    },
    /// No point lies within the border band of the region.
    #[error(
        "no point labelled +1 by the region lies within {d} of its border ({n_positive} of {n} points are labelled +1); nothing to explain (try a larger --border)"
    )]
    NoBorderPoints {
        /// The border width, in score units.
        d: f64,
        /// Points the region labels +1.
        n_positive: usize,
        /// All points.
        n: usize,
    },
    /// Every border point got an empty anchor (or a −1 anchor), so there is no union.
    #[error(
        "none of the {explained} border points got a non-empty anchor for the +1 class; there is no union to evaluate"
    )]
    NoAnchors {
        /// Number of explained border points.
        explained: usize,
    },
    /// Label vectors of the wrong length.
    #[error("{what}: {got} labels for {expected} points")]
    LabelCount {
        /// Which labels.
        what: &'static str,
        /// Labels given.
        got: usize,
        /// Points (rows) they should label.
        expected: usize,
    },
    /// A rule error (unknown feature, bad width, bad label, ...).
    #[error(transparent)]
    Rule(#[from] crate::algebra::RuleError),
}
