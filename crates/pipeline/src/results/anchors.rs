//! What the default mode adds to an Anchors result: the validity check and the simplified union.

use super::Counts;
use serde::{Deserialize, Serialize};

/// The validity check of the border anchors and the simplification of their union.
///
/// ```
/// use pipeline::results::{AnchorsValidity, Counts};
/// let v = AnchorsValidity {
///     grid: "deciles".into(),
///     threshold: 0.95,
///     validation_samples: 2000,
///     valid_points: 12,
///     no_valid_anchor: 3,
///     distinct_valid: 7,
///     dropped: vec![("x > 2".into(), 1, "contained in x > 1".into())],
///     full_union_vs_truth: Counts { tp: 5, fp: 1, tn: 3, fn_: 1 },
/// };
/// // Every border point labelled +1 either has a valid anchor or is reported without one.
/// assert_eq!(v.valid_points + v.no_valid_anchor, 15);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnchorsValidity {
    /// The discretisation (`deciles`, `quartiles`, `N quantiles`).
    pub grid: String,
    /// Precision threshold the check's lower bound must reach.
    pub threshold: f64,
    /// Fresh samples per check.
    pub validation_samples: usize,
    /// Border points with a valid non-empty +1 anchor.
    pub valid_points: usize,
    /// Border points labelled +1 with no valid anchor (never in the union).
    pub no_valid_anchor: usize,
    /// Distinct valid anchors before simplification.
    pub distinct_valid: usize,
    /// The distinct valid anchors left out of the union: (rule, points with it, why).
    pub dropped: Vec<(String, usize, String)>,
    /// The union of every distinct valid anchor (before simplification) against the ground truth.
    pub full_union_vs_truth: Counts,
}
