//! Everything `--compat paper` changes in the safety crate, in one place (spec
//! `docs/paper-pipeline.md` §13). The default code paths are the correct ones; these functions
//! reproduce the paper's notebooks exactly.
//!
//! 1. Labels (§4.3, §13.1): [`vocab::compat::paper_label_from_count`] — a count of exactly 1 stays +1.
//! 2. Probabilistic-scaling index (§7, §13.9): [`paper_ps_index`] — r = ceil(eps n_c / 2), used as a
//!    0-based index into the decreasing unsafe scores (the (r+1)-th largest), no delta.
//! 3. Conformal quantile (§8, §13.9): [`vocab::numpy::quantile_sorted`] (selected by
//!    [`crate::conformal::QuantileRule::NumpyLinear`]) — numpy's linearly interpolated quantile at
//!    level ceil((n+1)(1-eps))/n instead of the exact order statistic.
//! 4. The SVM (§6, §13.10): [`crate::paper_model::load_paper_model`] evaluates the paper's exported
//!    OSQP solution (alpha, b), which cannot be refitted exactly.

/// The paper's PS index r = ceil(eps * n_c * 0.5) (Python `math.ceil`), later used 0-based.
///
/// ```
/// use safety::compat::paper_ps_index;
/// // ceil(0.1 * 50 / 2) = ceil(2.5) = 3: the 4th largest bad-outcome score.
/// assert_eq!(paper_ps_index(0.1, 50), 3);
/// assert_eq!(paper_ps_index(0.05, 40), 1); // ceil(1.0)
/// ```
pub fn paper_ps_index(epsilon: f64, n_calib: usize) -> usize {
    (epsilon * n_calib as f64 * 0.5).ceil() as usize
}
