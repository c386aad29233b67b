//! KL confidence bounds of a Bernoulli mean and the KL-LUCB exploration rate (anchor-exp 0.0.2.0).

/// KL(p‖q) of two Bernoulli means, both clipped to [1e−7, 1 − 1e−16].
pub fn kl_bernoulli(p: f64, q: f64) -> f64 {
    let p = p.clamp(1e-7, 0.9999999999999999);
    let q = q.clamp(1e-7, 0.9999999999999999);
    p * (p / q).ln() + (1.0 - p) * ((1.0 - p) / (1.0 - q)).ln()
}

/// Upper bound max{q ≥ p : KL(p‖q) ≤ level}: 16 bisections on [p, min(1, p + sqrt(level/2))],
/// returning the upper end of the final bracket (slightly conservative).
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
pub fn beta(n_arms: usize, t: usize, delta: f64) -> f64 {
    let u = (405.5 * n_arms as f64 * (t as f64).powf(1.1) / delta).ln();
    u + u.ln()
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
}
