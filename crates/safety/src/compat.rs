//! Everything `--compat paper` changes in the safety crate, in one place (spec
//! `specs/paper-pipeline.md` §13). The default code paths are the correct ones; these functions
//! reproduce the paper's notebooks exactly.
//!
//! 1. Labels (§4.3, §13.1): [`paper_label_from_count`] — a count of exactly 1 stays +1.
//! 2. Probabilistic-scaling index (§7, §13.9): [`paper_ps_index`] — r = ceil(eps n_c / 2), used as a
//!    0-based index into the decreasing unsafe scores (the (r+1)-th largest), no delta.
//! 3. Conformal quantile (§8, §13.9): [`numpy_linear_quantile`] (selected by
//!    [`crate::conformal::QuantileRule::NumpyLinear`]) — numpy's linearly interpolated quantile at
//!    level ceil((n+1)(1-eps))/n instead of the exact order statistic.
//! 4. The SVM (§6, §13.10): [`crate::paper_model::load_paper_model`] evaluates the paper's exported
//!    OSQP solution (alpha, b), which cannot be refitted exactly.

/// The paper's SVM-notebook label of an event count: "count > 1 -> -1", then "count == 0 -> +1",
/// so a count of 1 is never relabelled and stays +1 (safe). Correct would be count > 0 -> -1.
pub fn paper_label_from_count(count: f64) -> i8 {
    if count > 1.0 { -1 } else { 1 }
}

/// The paper's PS index r = ceil(eps * n_c * 0.5) (Python `math.ceil`), later used 0-based.
pub fn paper_ps_index(epsilon: f64, n_calib: usize) -> usize {
    (epsilon * n_calib as f64 * 0.5).ceil() as usize
}

/// numpy's default (`method="linear"`) quantile of ascending-sorted `sorted` at level `q` in [0, 1],
/// with numpy's two-sided lerp.
pub fn numpy_linear_quantile(sorted: &[f64], q: f64) -> f64 {
    let n = sorted.len();
    let h = (n - 1) as f64 * q;
    let lo = (h.floor() as usize).min(n - 1);
    let hi = (lo + 1).min(n - 1);
    let t = h - lo as f64;
    let (a, b) = (sorted[lo], sorted[hi]);
    let diff = b - a;
    if t >= 0.5 {
        b - diff * (1.0 - t)
    } else {
        a + diff * t
    }
}
