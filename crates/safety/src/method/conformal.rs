//! Conformal safety region (spec §8). Non-conformity score s(x, y) = -y rho_bar(x); s_eps is the
//! finite-sample (1 - eps) quantile of the calibration scores; the region is
//! {x : rho_bar(x) > |s_eps|}, the points whose conformal set is exactly {+1}. Marginally over an
//! exchangeable calibration draw, P(y not in C(x)) <= eps, hence P(y = -1 and x in region) <= eps.

use crate::error::{Error, Result};
use serde::Serialize;

/// Which quantile of the calibration scores is s_eps.
///
/// ```
/// use safety::{QuantileRule, conformal};
/// let scores = [0.9, 0.7, 0.4, -0.1, 0.2, -0.6, 0.8, -0.3, 0.5, 0.1];
/// let y = [1, 1, 1, -1, 1, -1, 1, -1, 1, -1];
/// // Sorted s = -y rho_bar: -0.9 -0.8 -0.7 -0.6 -0.5 -0.4 -0.3 -0.2 -0.1 0.1;
/// // k = ceil(11 * 0.8) = 9.
/// let exact = conformal(&scores, &y, 0.2, QuantileRule::OrderStatistic).unwrap();
/// assert_eq!(exact.s_eps, -0.1); // the 9th smallest
/// // numpy at level k/n = 0.9: index 9 * 0.9 = 8.1, so -0.1 + 0.1 * (0.1 - (-0.1)) = -0.08.
/// let numpy = conformal(&scores, &y, 0.2, QuantileRule::NumpyLinear).unwrap();
/// assert!((numpy.s_eps - -0.08).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QuantileRule {
    /// Correct split-conformal: the k-th smallest score, k = ceil((n + 1)(1 - eps)).
    OrderStatistic,
    /// The paper (§13.9): `numpy.quantile(s, k / n)` with linear interpolation.
    NumpyLinear,
}

/// The result of conformal calibration.
///
/// ```
/// use safety::{QuantileRule, conformal};
/// let scores = [0.9, 0.7, 0.4, -0.1, 0.2, -0.6, 0.8, -0.3, 0.5, 0.1];
/// let y = [1, 1, 1, -1, 1, -1, 1, -1, 1, -1];
/// let cp = conformal(&scores, &y, 0.2, QuantileRule::OrderStatistic).unwrap();
/// // n = 10, k = ceil(11 * 0.8) = 9, level = 9 / 10.
/// assert_eq!((cp.n_calib, cp.k, cp.level, cp.epsilon), (10, 9, 0.9, 0.2));
/// assert_eq!(cp.rho_eps, cp.s_eps.abs());
/// // Too few points: eps = 0.2 needs ceil(1 / 0.2 - 1) = 4.
/// assert!(conformal(&scores[..3], &y[..3], 0.2, QuantileRule::OrderStatistic).is_err());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CpCalibration {
    /// Threshold of the region: |s_eps|.
    pub rho_eps: f64,
    /// The (1 - eps) quantile of the non-conformity scores.
    pub s_eps: f64,
    /// k = ceil((n + 1)(1 - eps)), 1-based order statistic.
    pub k: usize,
    /// k / n, the quantile level the paper passes to numpy.
    pub level: f64,
    /// Target rate eps of bad outcomes inside the region.
    pub epsilon: f64,
    /// Number of calibration points (both classes).
    pub n_calib: usize,
    /// Which quantile s_eps is.
    pub rule: QuantileRule,
}

/// s_i = -y_i rho_bar(x_i).
///
/// ```
/// use safety::conformal::nonconformity_scores;
/// // A +1 point scores -rho_bar, a -1 point +rho_bar: large when label and score disagree.
/// assert_eq!(
///     nonconformity_scores(&[0.5, -0.2, 0.3], &[1, -1, -1]),
///     [-0.5, -0.2, 0.3]
/// );
/// ```
pub fn nonconformity_scores(scores: &[f64], y: &[i8]) -> Vec<f64> {
    scores
        .iter()
        .zip(y)
        .map(|(&s, &l)| -f64::from(l) * s)
        .collect()
}

/// Calibrates the CP threshold from calibration scores rho_bar(x_i) and labels y_i (±1, +1 = good
/// outcome), for a target rate 0 < `epsilon` < 1. Errors: fewer than ceil(1/eps - 1) points, scores
/// that are NaN or infinite ([`Error::NonFiniteScore`]), labels other than ±1 or not one per score.
///
/// ```
/// use safety::{QuantileRule, conformal};
/// let scores = [0.9, 0.7, 0.4, -0.1, 0.2, -0.6, 0.8, -0.3, 0.5, 0.1];
/// let y = [1, 1, 1, -1, 1, -1, 1, -1, 1, -1];
/// // k = ceil(11 * 0.8) = 9: the 9th smallest of s = -y rho_bar is -0.1, so rho_eps = 0.1.
/// let cp = conformal(&scores, &y, 0.2, QuantileRule::OrderStatistic).unwrap();
/// assert_eq!((cp.k, cp.s_eps, cp.rho_eps), (9, -0.1, 0.1));
/// ```
pub fn conformal(
    scores: &[f64],
    y: &[i8],
    epsilon: f64,
    rule: QuantileRule,
) -> Result<CpCalibration> {
    super::scaling::check_epsilon(epsilon)?;
    super::scaling::check_calibration_scores(scores, y)?;
    let n = scores.len();
    let k = ((n + 1) as f64 * (1.0 - epsilon)).ceil() as usize;
    if n == 0 || k > n {
        return Err(Error::CalibrationTooSmall(format!(
            "conformal prediction with epsilon {epsilon} needs at least {} calibration points, got {n}",
            (1.0 / epsilon - 1.0).ceil()
        )));
    }
    let mut s = nonconformity_scores(scores, y);
    s.sort_by(f64::total_cmp);
    let level = k as f64 / n as f64;
    let s_eps = match rule {
        QuantileRule::OrderStatistic => s[k - 1],
        QuantileRule::NumpyLinear => vocab::numpy::quantile_sorted(&s, level),
    };
    Ok(CpCalibration {
        rho_eps: s_eps.abs(),
        s_eps,
        k,
        level,
        epsilon,
        n_calib: n,
        rule,
    })
}
