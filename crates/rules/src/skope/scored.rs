//! A rule kept by SkopeRules with its out-of-bag scores: the unit that de-duplication clusters and
//! the fitted model ranks.

use crate::algebra::Rule;
use serde::Serialize;

/// A kept rule with its scores averaged over the trees in which it passed the thresholds.
///
/// ```
/// use rules::Rule;
/// use rules::skope::ScoredRule;
/// let r = ScoredRule {
///     rule: Rule::parse("x > 1", &["x"]).unwrap(),
///     precision: 0.75,
///     recall: 0.25,
///     support: 4,
///     always_col: None,
/// };
/// assert_eq!(r.f1(), 0.375); // 2 * 0.75 * 0.25 / 1.0
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScoredRule {
    /// The rule, canonical (thresholds are float32 midpoints widened to f64, as scikit-learn's).
    pub rule: Rule,
    /// Mean precision on the trees' evaluation (OOB) rows.
    pub precision: f64,
    /// Mean recall on the trees' evaluation rows.
    pub recall: f64,
    /// Number of trees (of both ensembles) whose version of the rule passed the thresholds.
    pub support: usize,
    /// Set for the select-all rule (see skope-rules' `__C__k == __C__k`): the column k.
    #[serde(skip)]
    pub always_col: Option<usize>,
}

impl ScoredRule {
    /// skope-rules' `f1_score`: 2PR/(P+R), 0 if P+R = 0.
    ///
    /// ```
    /// use rules::Rule;
    /// use rules::skope::ScoredRule;
    /// let scored = |precision, recall| ScoredRule {
    ///     rule: Rule::always(),
    ///     precision,
    ///     recall,
    ///     support: 1,
    ///     always_col: None,
    /// };
    /// assert_eq!(scored(0.5, 1.0).f1(), 2.0 / 3.0); // 2 * 0.5 * 1 / 1.5
    /// assert_eq!(scored(0.0, 0.0).f1(), 0.0); // P + R = 0
    /// ```
    pub fn f1(&self) -> f64 {
        let (p, r) = (self.precision, self.recall);
        if p + r > 0.0 {
            2.0 * p * r / (p + r)
        } else {
            0.0
        }
    }
}
