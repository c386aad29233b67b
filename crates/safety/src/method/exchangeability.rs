//! A check of the assumption behind PS and CP: the calibration points are exchangeable with the
//! points the region is used on. It cannot be proven from data, but one consequence can be tested:
//! under a random split of exchangeable runs, the share of good outcomes (+1) in the training part
//! and in the calibration part differ only by sampling error.
//!
//! The test is the two-sided two-proportion z-test with pooled variance: with n_t, n_c the part
//! sizes, p_t, p_c their shares of +1 and p the pooled share,
//! z = (p_t - p_c) / sqrt(p (1 - p) (1/n_t + 1/n_c)), p-value = erfc(|z| / sqrt 2). The normal
//! approximation is adequate when each part holds at least about 5 points of each class.

use crate::error::{Error, Result};
use serde::Serialize;
use std::fmt;

/// The significance level [`crate::calibrate_and_evaluate`] uses: a warning at this level is a
/// false alarm for 1 split in 100 when the parts are exchangeable.
pub const EXCHANGEABILITY_LEVEL: f64 = 0.01;

/// The class counts of one part.
///
/// ```
/// use safety::ClassBalance;
/// let b = ClassBalance::of(&[1, 1, -1, 1]);
/// assert_eq!((b.n, b.n_good, b.good_rate), (4, 3, Some(0.75)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassBalance {
    /// Number of points.
    pub n: usize,
    /// Number of +1 (good outcome) points.
    pub n_good: usize,
    /// n_good / n; `None` for an empty part.
    pub good_rate: Option<f64>,
}

impl ClassBalance {
    /// The counts of ±1 labels `y`.
    ///
    /// ```
    /// use safety::ClassBalance;
    /// assert_eq!(ClassBalance::of(&[-1, 1]).good_rate, Some(0.5));
    /// assert_eq!(ClassBalance::of(&[]).good_rate, None); // no 0/0 rate for an empty part
    /// ```
    pub fn of(y: &[i8]) -> ClassBalance {
        let n_good = y.iter().filter(|&&v| v > 0).count();
        ClassBalance {
            n: y.len(),
            n_good,
            good_rate: (!y.is_empty()).then(|| n_good as f64 / y.len() as f64),
        }
    }

    /// Number of -1 (bad outcome) points.
    ///
    /// ```
    /// assert_eq!(safety::ClassBalance::of(&[1, -1, -1, 1, 1]).n_bad(), 2);
    /// ```
    pub fn n_bad(&self) -> usize {
        self.n - self.n_good
    }
}

/// Something about the calibration part that weakens the PS / CP guarantees.
///
/// ```
/// use safety::{ExchangeabilityWarning, check_exchangeability};
/// // Train 1 of 2 good, calib 3 of 3: pooled p = 4/5, se = sqrt(0.16 (1/2 + 1/3)) = 0.365,
/// // z = -0.5 / se = -1.37, p-value 0.17 > 0.01: the rates may differ by chance, but the
/// // calibration part has no -1 point.
/// let check = check_exchangeability(&[1, -1], &[1, 1, 1], 0.01).unwrap();
/// assert_eq!(
///     check.warnings,
///     [ExchangeabilityWarning::NoBadOutcomeInCalibration { n_calib: 3 }]
/// );
/// assert_eq!(
///     check.warnings[0].to_string(),
///     "the calibration part (3 points) has no bad outcome (-1): PS and CP give no guarantee"
/// );
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ExchangeabilityWarning {
    /// The share of +1 differs between the training and calibration parts beyond sampling error
    /// (p-value below the level): the parts may not be exchangeable draws of the same runs.
    ClassRatesDiffer {
        /// Share of +1 in the training part.
        train_rate: f64,
        /// Share of +1 in the calibration part.
        calib_rate: f64,
        /// The z statistic, (train - calib) / standard error.
        z: f64,
        /// Two-sided p-value of z.
        p_value: f64,
        /// The significance level of the test.
        level: f64,
    },
    /// The calibration part has no bad outcome (-1): the thresholds are set without a single -1
    /// point, so PS and CP give no guarantee on the rate of bad outcomes in the region.
    NoBadOutcomeInCalibration {
        /// Number of calibration points (all +1).
        n_calib: usize,
    },
}

impl fmt::Display for ExchangeabilityWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExchangeabilityWarning::ClassRatesDiffer {
                train_rate,
                calib_rate,
                z,
                p_value,
                level,
            } => write!(
                f,
                "share of good outcomes differs between training ({train_rate:.4}) and \
                 calibration ({calib_rate:.4}) parts beyond sampling error (two-proportion z-test: \
                 z = {z:.2}, p = {p_value:.2e} < {level}); the parts may not be exchangeable, so \
                 the PS / CP guarantees may not hold"
            ),
            ExchangeabilityWarning::NoBadOutcomeInCalibration { n_calib } => write!(
                f,
                "the calibration part ({n_calib} points) has no bad outcome (-1): PS and CP give \
                 no guarantee"
            ),
        }
    }
}

/// The result of [`check_exchangeability`].
///
/// ```
/// use safety::check_exchangeability;
/// // 40 of 50 good in train (0.8), 30 of 50 in calib (0.6): pooled p = 0.7,
/// // z = 0.2 / sqrt(0.7 * 0.3 * (1/50 + 1/50)) = 0.2 / sqrt(0.0084) = 2.1822,
/// // p-value = erfc(z / sqrt 2) = 0.0291.
/// let train: Vec<i8> = (0..50).map(|i| if i < 40 { 1 } else { -1 }).collect();
/// let calib: Vec<i8> = (0..50).map(|i| if i < 30 { 1 } else { -1 }).collect();
/// let at_1 = check_exchangeability(&train, &calib, 0.01).unwrap();
/// assert!((at_1.z.unwrap() - 2.1822).abs() < 1e-4);
/// assert!((at_1.p_value.unwrap() - 0.0291).abs() < 1e-4);
/// assert!(at_1.warnings.is_empty()); // 0.0291 >= 0.01
/// assert_eq!(
///     check_exchangeability(&train, &calib, 0.05)
///         .unwrap()
///         .warnings
///         .len(),
///     1
/// );
/// // Both parts all +1: the standard error is 0 and no z is defined.
/// assert_eq!(
///     check_exchangeability(&[1, 1], &[1, 1, 1], 0.01).unwrap().z,
///     None
/// );
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExchangeabilityCheck {
    /// Class counts of the training part.
    pub train: ClassBalance,
    /// Class counts of the calibration part.
    pub calib: ClassBalance,
    /// The z statistic; `None` when a part is empty or both parts hold a single, common class.
    pub z: Option<f64>,
    /// Two-sided p-value of `z`.
    pub p_value: Option<f64>,
    /// The significance level the p-value is compared with.
    pub level: f64,
    /// What the library found; empty when nothing is suspicious. The library never prints them.
    pub warnings: Vec<ExchangeabilityWarning>,
}

/// Compares the class rates of the training labels `train_y` and calibration labels `calib_y`
/// (±1, +1 = good outcome) with a two-proportion z-test at significance `level` (0 < level < 1),
/// and notes a calibration part without any bad outcome.
///
/// ```
/// use safety::method::exchangeability::{ExchangeabilityWarning, check_exchangeability};
/// let train: Vec<i8> = (0..400).map(|i| if i % 2 == 0 { 1 } else { -1 }).collect(); // 50 % good
/// let calib: Vec<i8> = (0..500).map(|i| if i % 5 == 0 { -1 } else { 1 }).collect(); // 80 % good
/// let check = check_exchangeability(&train, &calib, 0.01).unwrap();
/// assert!(matches!(check.warnings[0], ExchangeabilityWarning::ClassRatesDiffer { .. }));
/// let check = check_exchangeability(&train, &train, 0.01).unwrap();
/// assert!(check.warnings.is_empty());
/// ```
pub fn check_exchangeability(
    train_y: &[i8],
    calib_y: &[i8],
    level: f64,
) -> Result<ExchangeabilityCheck> {
    if !(level > 0.0 && level < 1.0) {
        return Err(Error::Parameter {
            name: "level".into(),
            value: level.to_string(),
            expected: "expected 0 < level < 1".into(),
        });
    }
    let train = ClassBalance::of(train_y);
    let calib = ClassBalance::of(calib_y);
    let mut warnings = Vec::new();
    let (mut z, mut p_value) = (None, None);
    if let (Some(pt), Some(pc)) = (train.good_rate, calib.good_rate) {
        let (nt, nc) = (train.n as f64, calib.n as f64);
        let pooled = (train.n_good + calib.n_good) as f64 / (nt + nc);
        let se = (pooled * (1.0 - pooled) * (1.0 / nt + 1.0 / nc)).sqrt();
        if se > 0.0 {
            let zv = (pt - pc) / se;
            let pv = statrs::function::erf::erfc(zv.abs() / std::f64::consts::SQRT_2);
            if pv < level {
                warnings.push(ExchangeabilityWarning::ClassRatesDiffer {
                    train_rate: pt,
                    calib_rate: pc,
                    z: zv,
                    p_value: pv,
                    level,
                });
            }
            (z, p_value) = (Some(zv), Some(pv));
        }
    }
    if calib.n > 0 && calib.n_bad() == 0 {
        warnings.push(ExchangeabilityWarning::NoBadOutcomeInCalibration { n_calib: calib.n });
    }
    Ok(ExchangeabilityCheck {
        train,
        calib,
        z,
        p_value,
        level,
        warnings,
    })
}
