//! KL confidence bounds of a Bernoulli mean and the KL-LUCB exploration rate (anchor-exp 0.0.2.0).

/// KL(p‖q) of two Bernoulli means, both clipped to [1e−7, 1 − 1e−16].
///
/// ```
/// use rules::anchors::kl_bernoulli;
/// assert_eq!(kl_bernoulli(0.3, 0.3), 0.0);
/// // 0.3 ln(0.3/0.5) + 0.7 ln(0.7/0.5) = -0.153248 + 0.235531 = 0.082283.
/// assert!((kl_bernoulli(0.3, 0.5) - 0.082283).abs() < 1e-6);
/// // p = 0 is clipped to 1e-7, so the divergence stays finite.
/// assert!(kl_bernoulli(0.0, 0.5).is_finite());
/// ```
pub fn kl_bernoulli(p: f64, q: f64) -> f64 {
    let p = p.clamp(1e-7, 0.9999999999999999);
    let q = q.clamp(1e-7, 0.9999999999999999);
    p * (p / q).ln() + (1.0 - p) * ((1.0 - p) / (1.0 - q)).ln()
}

/// Upper bound max{q ≥ p : KL(p‖q) ≤ level}: 16 bisections on [p, min(1, p + sqrt(level/2))],
/// returning the upper end of the final bracket (slightly conservative).
///
/// ```
/// use rules::anchors::{kl_bernoulli, upper_bound};
/// // KL(0.6 || q) = 0.05 at q = 0.74473 (0.6 ln(0.6/q) + 0.4 ln(0.4/(1-q)), solved by hand);
/// // 16 bisections of [0.6, 0.6 + sqrt(0.025)] leave a bracket 2.4e-6 wide.
/// let ub = upper_bound(0.6, 0.05);
/// assert!((ub - 0.74473).abs() < 1e-5);
/// assert!(kl_bernoulli(0.6, ub) >= 0.05); // the conservative end
/// ```
pub fn upper_bound(p: f64, level: f64) -> f64 {
    let mut lo = p;
    let mut hi = (p + (level / 2.0).sqrt()).min(1.0);
    for _ in 0..16 {
        let mid = (hi + lo) / 2.0;
        if kl_bernoulli(p, mid) > level {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// Lower bound min{q ≤ p : KL(p‖q) ≤ level}: 16 bisections on [max(0, p − sqrt(level/2)), p],
/// returning the lower end of the final bracket.
///
/// ```
/// use rules::anchors::{kl_bernoulli, lower_bound};
/// // KL(0.6 || q) = 0.05 at q = 0.44233 below 0.6 (solved by hand).
/// let lb = lower_bound(0.6, 0.05);
/// assert!((lb - 0.44233).abs() < 1e-5);
/// assert!(kl_bernoulli(0.6, lb) >= 0.05);
/// ```
pub fn lower_bound(p: f64, level: f64) -> f64 {
    let mut hi = p;
    let mut lo = (p - (level / 2.0).sqrt()).clamp(0.0, 1.0);
    for _ in 0..16 {
        let mid = (hi + lo) / 2.0;
        if kl_bernoulli(p, mid) > level {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Exploration rate β(K, t, δ) = u + ln u with u = ln(405.5 · K · t^1.1 / δ).
///
/// ```
/// use rules::anchors::beta;
/// // u = ln(405.5 * 12 * 3^1.1 / 0.1) = ln(162931.6) = 12.00108; u + ln u = 14.48608.
/// assert!((beta(12, 3, 0.1) - 14.48608).abs() < 1e-5);
/// ```
pub fn beta(n_arms: usize, t: usize, delta: f64) -> f64 {
    let u = (405.5 * n_arms as f64 * (t as f64).powf(1.1) / delta).ln();
    u + u.ln()
}

/// One-sided Clopper-Pearson lower bound of a binomial proportion: the p with
/// P(X ≥ `positives` | n, p) = 1 − `confidence`, i.e. the (1 − confidence) quantile of
/// Beta(k, n − k + 1); 0 when k = 0 (or n = 0). The true precision is below it with probability at
/// most 1 − confidence.
///
/// ```
/// use rules::anchors::clopper_pearson_lower;
/// // scipy.stats.beta.ppf(0.05, 1920, 81) = 0.95202328...: 1920 of 2000 samples (96 %) just clear 0.95.
/// assert!((clopper_pearson_lower(1920, 2000, 0.95) - 0.9520232810554612).abs() < 1e-9);
/// // All 2000 positive: 0.05^(1/2000).
/// assert!((clopper_pearson_lower(2000, 2000, 0.95) - 0.05f64.powf(1.0 / 2000.0)).abs() < 1e-12);
/// assert_eq!(clopper_pearson_lower(0, 2000, 0.95), 0.0);
/// ```
pub fn clopper_pearson_lower(positives: usize, n: usize, confidence: f64) -> f64 {
    if positives == 0 || n == 0 {
        return 0.0;
    }
    let alpha = 1.0 - confidence;
    if positives >= n {
        return alpha.powf(1.0 / n as f64);
    }
    let (k, n) = (positives as f64, n as f64);
    statrs::function::beta::inv_beta_reg(k, n - k + 1.0, alpha)
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference values printed by anchor-exp 0.0.2.0 (AnchorBaseBeam.kl_bernoulli, dup_bernoulli,
    // dlow_bernoulli, compute_beta) in the `xai` venv:
    //   kl_bernoulli(0.3, 0.5) = 0.08228287850505175
    //   dup_bernoulli(0.6, 0.05) = 0.7447286318040318
    //   dlow_bernoulli(0.6, 0.05) = 0.44233245287348644
    //   dlow_bernoulli(1.0, log(10)) = 0.0999908447265625
    //   compute_beta(12, 3, 0.1) = 14.486083290720583
    #[test]
    fn matches_anchor_exp() {
        assert!((kl_bernoulli(0.3, 0.5) - 0.08228287850505175).abs() < 1e-15);
        assert!((upper_bound(0.6, 0.05) - 0.7447286318040318).abs() < 1e-15);
        assert!((lower_bound(0.6, 0.05) - 0.44233245287348644).abs() < 1e-15);
        assert!((lower_bound(1.0, 10f64.ln()) - 0.0999908447265625).abs() < 1e-15);
        assert!((beta(12, 3, 0.1) - 14.486083290720583).abs() < 1e-12);
    }

    // scipy 1.15.3, scipy.stats.beta.ppf(0.05, k, n - k + 1) for (k, n):
    //   (1900, 2000) 0.9412296857693275   (1950, 2000) 0.9684619722599741
    //   (1, 10) 0.005116196891823702      (9, 10) 0.6058366975634952
    //   (1940, 2000) 0.9629396361422
    #[test]
    fn clopper_pearson_matches_scipy() {
        for (k, n, want) in [
            (1900, 2000, 0.9412296857693275),
            (1950, 2000, 0.9684619722599741),
            (1, 10, 0.005116196891823702),
            (9, 10, 0.6058366975634952),
            (1940, 2000, 0.9629396361422),
        ] {
            let got = clopper_pearson_lower(k, n, 0.95);
            assert!((got - want).abs() < 1e-9, "({k}, {n}): {got} vs {want}");
        }
    }
}
