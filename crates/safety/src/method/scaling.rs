//! Probabilistic scaling (spec §7): the threshold rho_eps such that, with confidence 1 - delta over
//! the calibration draw, P(y = -1 and x in S_eps) <= eps, where S_eps = {x : rho_bar(x) > rho_eps}.
//!
//! rho_eps is the r-th largest calibration score among the -1 (bad outcome) points, the +1 points
//! counting as -inf. If at most r - 1 bad calibration points lie above a threshold t whose true
//! joint rate exceeds eps, a Binomial(n_c, eps) variable was <= r - 1; so r is the largest index
//! with BinomialCDF(r - 1; n_c, eps) <= delta.

use crate::error::{Error, Result};
use serde::Serialize;

/// How the order-statistic index is chosen.
///
/// ```
/// use safety::{PsIndex, probabilistic_scaling};
/// let scores: Vec<f64> = (0..20).map(|i| (i as f64 - 10.0) / 10.0).collect();
/// // Bad (-1) scores, decreasing: 0.3, -0.2, -0.5, -0.9.
/// let y: Vec<i8> = (0..20)
///     .map(|i| if [1, 5, 8, 13].contains(&i) { -1 } else { 1 })
///     .collect();
/// // Binomial: r = 1 (0.8^20 = 0.0115 <= 0.05 < BinomialCDF(1; 20, 0.2) = 0.0692): the largest.
/// let binomial =
///     probabilistic_scaling(&scores, &y, 0.2, PsIndex::Binomial { delta: 0.05 }).unwrap();
/// assert_eq!((binomial.rank, binomial.rho_eps), (1, 0.3));
/// // The paper: r = ceil(0.2 * 20 / 2) = 2, used 0-based: the 3rd largest.
/// let paper = probabilistic_scaling(&scores, &y, 0.2, PsIndex::Paper).unwrap();
/// assert_eq!((paper.r, paper.rank, paper.rho_eps), (2, 3, -0.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "rule", rename_all = "snake_case")]
pub enum PsIndex {
    /// Correct: the largest r >= 1 with BinomialCDF(r - 1; n_c, eps) <= delta; r-th largest.
    Binomial {
        /// The guarantee holds with confidence 1 - delta over the calibration draw (0 < delta < 1).
        delta: f64,
    },
    /// The paper (§13.9): r = ceil(eps n_c / 2) as a 0-based index, i.e. the (r+1)-th largest.
    Paper,
}

/// The result of probabilistic scaling.
///
/// ```
/// use safety::{PsIndex, probabilistic_scaling};
/// let scores: Vec<f64> = (0..20).map(|i| (i as f64 - 10.0) / 10.0).collect();
/// let y: Vec<i8> = (0..20)
///     .map(|i| if [1, 5, 8, 13].contains(&i) { -1 } else { 1 })
///     .collect();
/// let ps = probabilistic_scaling(&scores, &y, 0.2, PsIndex::Binomial { delta: 0.1 }).unwrap();
/// // BinomialCDF(1; 20, 0.2) = 0.0692 <= 0.1 < CDF(2) = 0.2061: r = 2, the 2nd largest bad score.
/// assert_eq!((ps.r, ps.rank, ps.rho_eps), (2, 2, -0.2));
/// assert_eq!((ps.n_calib, ps.n_bad, ps.delta), (20, 4, Some(0.1)));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PsCalibration {
    /// Threshold: S_eps = {x : rho_bar(x) > rho_eps}. -inf when fewer than `rank` bad points exist.
    pub rho_eps: f64,
    /// The index r of the rule (for the paper's rule, its 0-based index).
    pub r: usize,
    /// 1-based rank of rho_eps among the bad calibration scores, in decreasing order.
    pub rank: usize,
    /// The confidence parameter (None for the paper's rule, which has none).
    pub delta: Option<f64>,
    /// Target joint rate.
    pub epsilon: f64,
    /// Number of calibration points (both classes).
    pub n_calib: usize,
    /// Number of -1 calibration points.
    pub n_bad: usize,
    /// Which rule chose r.
    pub index: PsIndex,
}

/// Checks 0 < eps < 1.
///
/// ```
/// use safety::scaling::check_epsilon;
/// assert!(check_epsilon(0.05).is_ok());
/// assert_eq!(
///     check_epsilon(1.0).unwrap_err().to_string(),
///     "epsilon = 1: expected 0 < epsilon < 1"
/// );
/// assert!(check_epsilon(0.0).is_err() && check_epsilon(f64::NAN).is_err());
/// ```
pub fn check_epsilon(epsilon: f64) -> Result<()> {
    if epsilon > 0.0 && epsilon < 1.0 {
        Ok(())
    } else {
        Err(Error::Parameter {
            name: "epsilon".into(),
            value: epsilon.to_string(),
            expected: "expected 0 < epsilon < 1".into(),
        })
    }
}

/// Checks calibration inputs: one ±1 label per score, every score finite (a NaN or infinite score
/// would make the threshold NaN or meaningless).
pub(super) fn check_calibration_scores(scores: &[f64], y: &[i8]) -> Result<()> {
    if scores.len() != y.len() {
        return Err(Error::Parameter {
            name: "calibration labels".into(),
            value: format!("{} labels", y.len()),
            expected: format!("expected one per score ({})", scores.len()),
        });
    }
    if let Some(row) = y.iter().position(|&l| l != 1 && l != -1) {
        return Err(Error::Parameter {
            name: format!("label of calibration row {row}"),
            value: y[row].to_string(),
            expected: "expected +1 or -1".into(),
        });
    }
    if let Some(row) = scores.iter().position(|s| !s.is_finite()) {
        return Err(Error::NonFiniteScore {
            part: "calibration".into(),
            row,
            run: None,
            value: scores[row],
        });
    }
    Ok(())
}

/// ln BinomialCDF(k; n, p), summed in log space (exact up to rounding for any n), for
/// 0 <= p <= 1 (p = 0: CDF 1; p = 1: CDF 0 below n, 1 at n).
///
/// ```
/// use safety::scaling::ln_binomial_cdf;
/// // The degenerate ends: X = 0 always for p = 0, X = n always for p = 1.
/// assert_eq!(ln_binomial_cdf(0, 3, 0.0), 0.0);
/// assert_eq!(ln_binomial_cdf(1, 3, 1.0), f64::NEG_INFINITY);
/// assert_eq!(ln_binomial_cdf(3, 3, 1.0), 0.0);
/// // Binomial(3, 1/2): P(X <= 0) = 1/8, P(X <= 1) = 1/8 + 3/8 = 1/2, P(X <= 3) = 1.
/// assert!((ln_binomial_cdf(0, 3, 0.5) - 0.125f64.ln()).abs() < 1e-12);
/// assert!((ln_binomial_cdf(1, 3, 0.5) - 0.5f64.ln()).abs() < 1e-12);
/// assert!(ln_binomial_cdf(3, 3, 0.5).abs() < 1e-12);
/// ```
pub fn ln_binomial_cdf(k: usize, n: usize, p: f64) -> f64 {
    let k = k.min(n);
    if p <= 0.0 {
        return 0.0;
    }
    if p >= 1.0 {
        return if k == n { 0.0 } else { f64::NEG_INFINITY };
    }
    let ln_odds = p.ln() - (-p).ln_1p();
    let mut ln_pmf = n as f64 * (-p).ln_1p();
    let mut ln_cdf = ln_pmf;
    for i in 0..k {
        ln_pmf += ((n - i) as f64 / (i + 1) as f64).ln() + ln_odds;
        ln_cdf = log_add(ln_cdf, ln_pmf);
    }
    ln_cdf
}

fn log_add(a: f64, b: f64) -> f64 {
    let (hi, lo) = if a > b { (a, b) } else { (b, a) };
    hi + (lo - hi).exp().ln_1p()
}

/// The largest r >= 1 with BinomialCDF(r - 1; n, eps) <= delta, or an error if even r = 1 fails
/// ((1 - eps)^n > delta: too few calibration points).
///
/// ```
/// use safety::scaling::binomial_index;
/// // Binomial(20, 0.2): CDF(0) = 0.0115, CDF(1) = 0.0692, CDF(2) = 0.2061.
/// assert_eq!(binomial_index(20, 0.2, 0.05).unwrap(), 1);
/// assert_eq!(binomial_index(20, 0.2, 0.1).unwrap(), 2);
/// // 0.8^10 = 0.107 > 0.05: even r = 1 fails; n >= ln 0.05 / ln 0.8 = 13.4 is needed.
/// assert_eq!(
///     binomial_index(10, 0.2, 0.05).unwrap_err().to_string(),
///     "calibration set too small: probabilistic scaling with epsilon 0.2 and delta 0.05 needs at \
///      least 14 calibration points, got 10"
/// );
/// ```
pub fn binomial_index(n: usize, epsilon: f64, delta: f64) -> Result<usize> {
    check_epsilon(epsilon)?;
    if !(delta > 0.0 && delta < 1.0) {
        return Err(Error::Parameter {
            name: "delta".into(),
            value: delta.to_string(),
            expected: "expected 0 < delta < 1".into(),
        });
    }
    let ln_delta = delta.ln();
    let ln_odds = epsilon.ln() - (-epsilon).ln_1p();
    let mut ln_pmf = n as f64 * (-epsilon).ln_1p();
    let mut ln_cdf = ln_pmf;
    if ln_cdf > ln_delta {
        let need = (ln_delta / (-epsilon).ln_1p()).ceil();
        return Err(Error::CalibrationTooSmall(format!(
            "probabilistic scaling with epsilon {epsilon} and delta {delta} needs at least {need} \
             calibration points, got {n}"
        )));
    }
    let mut k = 0;
    while k < n {
        ln_pmf += ((n - k) as f64 / (k + 1) as f64).ln() + ln_odds;
        let next = log_add(ln_cdf, ln_pmf);
        if next > ln_delta {
            break;
        }
        ln_cdf = next;
        k += 1;
    }
    Ok(k + 1)
}

/// Calibrates the PS threshold from calibration scores rho_bar(x_i) and labels y_i (±1, +1 = good
/// outcome), for a target joint rate 0 < `epsilon` < 1. Errors: too few calibration points for the
/// rule, scores that are NaN or infinite ([`Error::NonFiniteScore`]), labels other than ±1 or not
/// one per score.
///
/// ```
/// use safety::{PsIndex, probabilistic_scaling};
/// let scores: Vec<f64> = (0..100).map(|i| i as f64 / 100.0 - 0.5).collect();
/// let y: Vec<i8> = (0..100).map(|i| if i % 3 == 0 { -1 } else { 1 }).collect();
/// let ps = probabilistic_scaling(&scores, &y, 0.2, PsIndex::Binomial { delta: 0.05 }).unwrap();
/// // The region {rho_bar > rho_eps} keeps rank - 1 of the 34 bad calibration points.
/// assert_eq!(ps.n_bad, 34);
/// assert_eq!(scores.iter().zip(&y).filter(|&(&s, &l)| l < 0 && s > ps.rho_eps).count(), ps.rank - 1);
/// ```
pub fn probabilistic_scaling(
    scores: &[f64],
    y: &[i8],
    epsilon: f64,
    index: PsIndex,
) -> Result<PsCalibration> {
    check_epsilon(epsilon)?;
    check_calibration_scores(scores, y)?;
    let n = scores.len();
    let mut bad: Vec<f64> = scores
        .iter()
        .zip(y)
        .filter(|(_, l)| **l < 0)
        .map(|(&s, _)| s)
        .collect();
    bad.sort_by(|a, b| b.total_cmp(a));
    let (r, rank, delta) = match index {
        PsIndex::Binomial { delta } => {
            let r = binomial_index(n, epsilon, delta)?;
            (r, r, Some(delta))
        }
        PsIndex::Paper => {
            let r = crate::compat::paper_ps_index(epsilon, n);
            if r >= bad.len() {
                return Err(Error::CalibrationTooSmall(format!(
                    "the paper's index r = {r} needs more than {r} bad-outcome calibration points, \
                     got {}",
                    bad.len()
                )));
            }
            (r, r + 1, None)
        }
    };
    let rho_eps = bad.get(rank - 1).copied().unwrap_or(f64::NEG_INFINITY);
    Ok(PsCalibration {
        rho_eps,
        r,
        rank,
        delta,
        epsilon,
        n_calib: n,
        n_bad: bad.len(),
        index,
    })
}
