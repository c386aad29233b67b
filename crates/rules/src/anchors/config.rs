//! Settings of the anchor search.

use super::error::AnchorError;
use serde::{Deserialize, Serialize};

/// Anchor search settings (names of anchor-exp 0.0.2.0's `explain_instance` / `anchor_beam`).
///
/// ```
/// use rules::anchors::AnchorConfig;
/// let c = AnchorConfig::default();
/// assert_eq!(
///     (c.threshold, c.delta, c.epsilon, c.batch_size, c.beam_size),
///     (0.95, 0.1, 0.15, 100, 4)
/// );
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
        }
    }
}

impl AnchorConfig {
    /// The paper's call: `explain_instance(x, predict, threshold=0.5)` of anchor-exp 0.0.2.0,
    /// whose search is effectively greedy (beam 1); everything else default.
    ///
    /// ```
    /// use rules::anchors::AnchorConfig;
    /// let p = AnchorConfig::paper();
    /// assert_eq!((p.threshold, p.beam_size), (0.5, 1));
    /// assert_eq!(AnchorConfig { threshold: 0.95, beam_size: 4, ..p }, AnchorConfig::default());
    /// ```
    pub fn paper() -> Self {
        AnchorConfig {
            threshold: 0.5,
            beam_size: 1,
            ..AnchorConfig::default()
        }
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
