//! The validity check of an anchor: its precision on fresh samples of the explainer's own D(z|A),
//! with a one-sided Clopper-Pearson lower bound.

use super::bounds::clopper_pearson_lower;
use super::cache::LabelCache;
use super::classifier::Classifier;
use super::error::AnchorError;
use super::predicates::BinRange;
use super::sampler::{Batch, LabelBuffers, TrainPool, label_batch};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// The precision of an anchor measured on `samples` fresh perturbation samples (drawn only for
/// this check, never shared with the search), and its lower confidence bound.
///
/// A point may check several candidates; its k-th check (k = 1, 2, ...) bounds at confidence
/// 1 − α/2^k, α = 1 − `validation_confidence` (see [`Validation::level`]), so the chance that a
/// point's anchor passes although its precision is below the threshold is at most α in all (the
/// levels sum to α), however many candidates the search checks.
///
/// ```
/// use rules::anchors::Validation;
/// // 1950 of 2000 samples keep the label: precision 0.975, lower bound 0.9685 at 95 %.
/// let v = Validation::new(1950, 2000, 0.95);
/// assert_eq!(v.precision, 0.975);
/// assert!((v.lower_bound - 0.96846).abs() < 1e-5);
/// assert!(v.passes(0.95) && !v.passes(0.97));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Validation {
    /// Fresh samples drawn.
    pub samples: usize,
    /// Samples the classifier gives the explained label.
    pub positives: usize,
    /// positives / samples.
    pub precision: f64,
    /// Confidence of `lower_bound` (that of the check's rank at its point).
    pub confidence: f64,
    /// One-sided Clopper-Pearson lower bound of the precision at `confidence`.
    pub lower_bound: f64,
}

impl Validation {
    /// The measurement of `positives` hits in `samples` draws, bounded at `confidence`.
    ///
    /// ```
    /// use rules::anchors::Validation;
    /// let v = Validation::new(2000, 2000, 0.95);
    /// assert_eq!(v.precision, 1.0);
    /// assert!((v.lower_bound - 0.05f64.powf(1.0 / 2000.0)).abs() < 1e-12);
    /// ```
    pub fn new(positives: usize, samples: usize, confidence: f64) -> Self {
        Validation {
            samples,
            positives,
            precision: if samples == 0 {
                0.0
            } else {
                positives as f64 / samples as f64
            },
            confidence,
            lower_bound: clopper_pearson_lower(positives, samples, confidence),
        }
    }

    /// Confidence of a point's `k`-th check (k ≥ 1): 1 − (1 − `confidence`)/2^k.
    ///
    /// ```
    /// use rules::anchors::Validation;
    /// assert!((Validation::level(0.95, 1) - 0.975).abs() < 1e-15);
    /// assert!((Validation::level(0.95, 2) - 0.9875).abs() < 1e-15);
    /// ```
    pub fn level(confidence: f64, k: u32) -> f64 {
        1.0 - (1.0 - confidence) / 2f64.powi(k.min(1000) as i32)
    }

    /// Whether the lower bound reaches `threshold`.
    ///
    /// ```
    /// use rules::anchors::Validation;
    /// // 96 % observed on 2000 samples: the bound 0.9520 clears 0.95; 95.5 % would not.
    /// assert!(Validation::new(1920, 2000, 0.95).passes(0.95));
    /// assert!(!Validation::new(1910, 2000, 0.95).passes(0.95));
    /// ```
    pub fn passes(&self, threshold: f64) -> bool {
        self.lower_bound >= threshold
    }
}

/// Everything one check needs: where to sample, what to label, and the buffers.
pub struct Checker<'a, C: Classifier> {
    pub pool: &'a TrainPool,
    pub x: &'a [f64],
    pub x_bins: &'a [u8],
    pub target: i8,
    pub model: &'a C,
    pub cache: &'a LabelCache,
    pub samples: usize,
    pub confidence: f64,
    /// Checks done so far at this point.
    pub checks: u32,
    pub batch: Batch,
    pub buf: LabelBuffers,
}

impl<C: Classifier> Checker<'_, C> {
    /// Draws `samples` fresh samples of D(·|A) for the anchor's bin ranges with `rng` and measures
    /// the share labelled `target`, bounded at the level of this check's rank.
    pub fn check<R: Rng>(
        &mut self,
        ranges: &[(usize, BinRange)],
        rng: &mut R,
    ) -> Result<Validation, AnchorError> {
        self.pool.sample(
            rng,
            self.samples,
            ranges,
            self.x,
            self.x_bins,
            &mut self.batch,
        );
        let labels = label_batch(
            &self.batch,
            self.pool.n_features,
            self.model,
            self.cache,
            &mut self.buf,
        )?;
        let positives = labels.iter().filter(|&&l| l == self.target).count();
        self.checks += 1;
        let level = Validation::level(self.confidence, self.checks);
        Ok(Validation::new(positives, self.samples, level))
    }
}
