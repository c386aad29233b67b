//! Settings of the anchor search.

use super::discretizer::Discretization;
use super::error::AnchorError;
use serde::{Deserialize, Serialize};

/// Anchor search settings (names of anchor-exp 0.0.2.0's `explain_instance` / `anchor_beam`), the
/// discretisation of the candidate predicates and the validity check of the anchor found.
///
/// ```
/// use rules::anchors::{AnchorConfig, Discretization};
/// let c = AnchorConfig::default();
/// assert_eq!(
///     (c.threshold, c.delta, c.epsilon, c.batch_size, c.beam_size),
///     (0.95, 0.1, 0.15, 100, 4)
/// );
/// assert_eq!(c.discretization, Discretization::Deciles);
/// assert_eq!((c.validation_samples, c.validation_confidence), (2000, 0.95));
/// let greedy = AnchorConfig {
///     beam_size: 1,
///     ..AnchorConfig::default()
/// };
/// assert!(greedy.validate().is_ok());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnchorConfig {
    /// Precision threshold τ: an anchor must have precision ≥ τ with confidence 1 − δ (0.95).
    pub threshold: f64,
    /// δ of the confidence bounds (0.1).
    pub delta: f64,
    /// KL-LUCB tolerance ε (anchor-exp's `tau`, 0.15).
    pub epsilon: f64,
    /// Tolerance of the per-candidate precision check (0.05).
    pub epsilon_stop: f64,
    /// Samples per KL-LUCB pull (100).
    pub batch_size: usize,
    /// Beam width B. anchor-exp 0.0.2.0 accepts `beam_size=4` but never forwards it, so its search
    /// runs with B = 1 (greedy); the default here is the intended 4, `paper()` uses 1.
    pub beam_size: usize,
    /// Largest anchor (number of predicates); None = all predicates.
    pub max_anchor_size: Option<usize>,
    /// Samples of the empty anchor before the first check (0 means 1, as in anchor-exp).
    pub min_samples_start: usize,
    /// Training rows resampled to estimate coverage (10 000).
    pub coverage_samples: usize,
    /// Stop at the first valid anchor (false).
    pub stop_on_first: bool,
    /// Candidate cuts of every feature: deciles of the training data (quartiles under the
    /// paper, anchor-exp's only choice).
    pub discretization: Discretization,
    /// Fresh samples of D(z|A) drawing the validity check of an anchor (2000); 0 = no check, the
    /// search's own estimate decides (anchor-exp, the paper). With a check, an anchor is valid only
    /// when the one-sided Clopper-Pearson lower bound of its precision on these samples, at
    /// `validation_confidence`, is at least `threshold`; a candidate that fails is not accepted
    /// and the search goes on.
    pub validation_samples: usize,
    /// Confidence of the validity check's lower bound (0.95).
    pub validation_confidence: f64,
    /// Skip the extensions of a candidate by a predicate it already implies (a looser bound on a
    /// feature it bounds on the same side), which repeat the candidate's box (true). anchor-exp
    /// keeps them (`paper()`: false).
    pub prune_redundant: bool,
}

impl Default for AnchorConfig {
    fn default() -> Self {
        AnchorConfig {
            threshold: 0.95,
            delta: 0.1,
            epsilon: 0.15,
            epsilon_stop: 0.05,
            batch_size: 100,
            beam_size: 4,
            max_anchor_size: None,
            min_samples_start: 0,
            coverage_samples: 10_000,
            stop_on_first: false,
            discretization: Discretization::Deciles,
            validation_samples: 2000,
            validation_confidence: 0.95,
            prune_redundant: true,
        }
    }
}

impl AnchorConfig {
    /// The paper's call: `explain_instance(x, predict, threshold=0.5)` of anchor-exp 0.0.2.0,
    /// whose search is effectively greedy (beam 1), with its quartile discretiser and no validity
    /// check (the search's fallback counts as the anchor); everything else default.
    ///
    /// ```
    /// use rules::anchors::{AnchorConfig, Discretization};
    /// let p = AnchorConfig::paper();
    /// assert_eq!((p.threshold, p.beam_size), (0.5, 1));
    /// assert_eq!((p.discretization, p.validation_samples), (Discretization::Quartiles, 0));
    /// let back = AnchorConfig {
    ///     threshold: 0.95,
    ///     beam_size: 4,
    ///     discretization: Discretization::Deciles,
    ///     validation_samples: 2000,
    ///     prune_redundant: true,
    ///     ..p
    /// };
    /// assert_eq!(back, AnchorConfig::default());
    /// ```
    pub fn paper() -> Self {
        AnchorConfig {
            threshold: 0.5,
            beam_size: 1,
            discretization: Discretization::Quartiles,
            validation_samples: 0,
            prune_redundant: false,
            ..AnchorConfig::default()
        }
    }

    /// Whether anchors are checked on fresh samples (`validation_samples > 0`); without the
    /// check the search's fallback counts as the point's anchor, as in anchor-exp.
    ///
    /// ```
    /// use rules::anchors::AnchorConfig;
    /// assert!(AnchorConfig::default().strict());
    /// assert!(!AnchorConfig::paper().strict());
    /// ```
    pub fn strict(&self) -> bool {
        self.validation_samples > 0
    }

    /// Checks every value's range.
    ///
    /// ```
    /// use rules::anchors::AnchorConfig;
    /// assert!(AnchorConfig::paper().validate().is_ok());
    /// let no_delta = AnchorConfig { delta: 0.0, ..AnchorConfig::default() };
    /// assert_eq!(
    ///     no_delta.validate().unwrap_err().to_string(),
    ///     "anchors setting `delta` = 0 is invalid: a number in (0, 1)"
    /// );
    /// assert!(AnchorConfig { batch_size: 0, ..AnchorConfig::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), AnchorError> {
        let unit = |name, v: f64, open: bool| {
            let ok = if open {
                v > 0.0 && v < 1.0
            } else {
                (0.0..=1.0).contains(&v)
            };
            if ok {
                Ok(())
            } else {
                Err(AnchorError::BadConfig {
                    name,
                    value: v,
                    expected: if open {
                        "a number in (0, 1)"
                    } else {
                        "a number in [0, 1]"
                    },
                })
            }
        };
        unit("threshold", self.threshold, false)?;
        unit("delta", self.delta, true)?;
        unit("epsilon", self.epsilon, false)?;
        unit("epsilon_stop", self.epsilon_stop, false)?;
        unit("validation_confidence", self.validation_confidence, true)?;
        self.discretization.validate()?;
        let positive = |name, v: usize| {
            if v == 0 {
                Err(AnchorError::BadConfig {
                    name,
                    value: 0.0,
                    expected: "a positive integer",
                })
            } else {
                Ok(())
            }
        };
        positive("batch_size", self.batch_size)?;
        positive("beam_size", self.beam_size)?;
        positive("coverage_samples", self.coverage_samples)?;
        if let Some(m) = self.max_anchor_size {
            positive("max_anchor_size", m)?;
        }
        Ok(())
    }
}
