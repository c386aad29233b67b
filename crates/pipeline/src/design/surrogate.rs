//! The surrogate of P(target | parameters): a Gaussian-kernel (Nadaraya-Watson / Parzen)
//! classifier on the normalised parameters with a Jeffreys Beta(1/2, 1/2) prior, each run
//! weighted by the inverse of the runs' density at it, one bandwidth per parameter chosen by
//! leave-one-out log loss, plus a share ([`RESIDUAL_SHARE`]) of its own residuals smoothed by the
//! same kernel (partial twicing), which undoes most of the flattening of narrow peaks.
//!
//! Why this and not the project's SVM: the search needs a probability that is calibrated where
//! there are runs and falls back to "unknown" (1/2) where there are none, and an uncertainty (the
//! kernel weight of the runs nearby, `n_eff`) to put the next runs where the level set is least
//! known. The kernel estimate gives both directly; an SVM gives decision values that need a
//! separate calibration and no uncertainty. Per-parameter bandwidths let a parameter that does
//! not matter (a wide bandwidth) not dilute the one that does.

use rayon::prelude::*;

/// Prior successes and failures (Jeffreys).
const PRIOR: (f64, f64) = (0.5, 0.5);

/// Share of the smoothed residuals added back to the estimate ("twicing", Tukey 1977): the
/// kernel estimate flattens a narrow peak (its bias grows with the curvature of P times the
/// bandwidth squared), and smoothing its own residuals with the same kernel and adding them back
/// cancels most of that bias; adding back all of them (full twicing) doubles the estimate's
/// variance, and the box choice, a maximum over millions of boxes, turns variance into optimism.
/// 0.35 was chosen on the synthetic deadlock landscape of `bench_design_profile` (60 seeds,
/// ε 0.1, 600 search runs): predicted box rates were 0.02–0.05 below the truth without the
/// correction and 0.02–0.05 above it with the full one; docs/design.md has the measurements.
pub const RESIDUAL_SHARE: f64 = 0.35;

/// Bandwidths tried per parameter (normalised units: 1 = the sampled range).
pub const BANDWIDTHS: [f64; 11] = [0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 3.0];

/// The estimate at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Posterior mean of P(target) (the prior's 1/2 where no run is near).
    pub p: f64,
    /// Kernel weight of the runs nearby (an effective number of runs).
    pub n_eff: f64,
}

impl Estimate {
    /// Posterior standard deviation of P(target) given `extra` more kernel weight at the same
    /// mean (the Beta posterior of `n_eff + extra` runs at rate `p`).
    pub fn sd_with(&self, extra: f64) -> f64 {
        let n = self.n_eff + extra + PRIOR.0 + PRIOR.1;
        (self.p * (1.0 - self.p) / (n + 1.0)).sqrt()
    }
}

/// A fitted surrogate.
///
/// ```
/// use pipeline::design::Surrogate;
/// // 1-D: the target holds below 0.5 and fails above.
/// let pts: Vec<Vec<f64>> = (0..40).map(|i| vec![(i as f64 + 0.5) / 40.0]).collect();
/// let y: Vec<bool> = pts.iter().map(|p| p[0] < 0.5).collect();
/// let s = Surrogate::fit(&pts, &y);
/// assert!(s.at(&[0.1]).p > 0.9 && s.at(&[0.9]).p < 0.1);
/// assert!((s.at(&[0.5]).p - 0.5).abs() < 0.2);
/// ```
#[derive(Debug, Clone)]
pub struct Surrogate {
    points: Vec<Vec<f64>>,
    omega: Vec<f64>,
    y: Vec<bool>,
    /// The bandwidth of each parameter (normalised units).
    pub bandwidths: Vec<f64>,
    /// Mean leave-one-out log loss (nats per run) at those bandwidths.
    pub loo_log_loss: f64,
    /// The base estimate's residual y - p at each run; empty while the base is being fitted.
    residuals: Vec<f64>,
}

fn kernel(a: &[f64], b: &[f64], inv2h2: &[f64]) -> f64 {
    let mut e = 0.0;
    for k in 0..a.len() {
        let d = a[k] - b[k];
        e += d * d * inv2h2[k];
    }
    if e > 40.0 { 0.0 } else { (-e).exp() }
}

fn inv(h: &[f64]) -> Vec<f64> {
    h.iter().map(|h| 0.5 / (h * h)).collect()
}

/// The posterior mean from the density-weighted sums (`s1` of the successes, `s0` of all) and
/// the plain kernel weight `n` of the runs nearby: the weighted local rate `s1 / s0` counted as
/// `n` runs against the prior, so that the weights correct where the rate is read from without
/// changing how many runs it rests on.
fn posterior(s1: f64, s0: f64, n: f64) -> f64 {
    let rate = if s0 > 0.0 { s1 / s0 } else { 0.5 };
    (rate * n + PRIOR.0) / (n + PRIOR.0 + PRIOR.1)
}

/// Each run's weight: the inverse of the runs' kernel density at it (its own included),
/// scaled to a mean of 1. Weighting by it removes the Nadaraya-Watson estimate's design bias
/// (the pull towards where runs are dense, which the adaptive rounds create along the level
/// set), as the Gasser-Müller estimator does: every region counts by its volume, not its runs.
fn inverse_density(points: &[Vec<f64>], ih: &[f64]) -> Vec<f64> {
    let dens: Vec<f64> = points
        .par_iter()
        .map(|a| points.iter().map(|b| kernel(a, b, ih)).sum::<f64>())
        .collect();
    let w: Vec<f64> = dens.iter().map(|d| 1.0 / d).collect();
    let mean = w.iter().sum::<f64>() / w.len().max(1) as f64;
    w.iter().map(|x| x / mean).collect()
}

/// Mean leave-one-out log loss of the estimate at bandwidths `h` (each run predicted from the
/// others), summed in run order so the value does not depend on the thread count.
fn loo_loss(points: &[Vec<f64>], y: &[bool], h: &[f64]) -> f64 {
    let ih = inv(h);
    let omega = inverse_density(points, &ih);
    let losses: Vec<f64> = (0..points.len())
        .into_par_iter()
        .map(|i| {
            let (mut s1, mut s0, mut n) = (0.0, 0.0, 0.0);
            for j in 0..points.len() {
                if j != i {
                    let k = kernel(&points[i], &points[j], &ih);
                    let w = k * omega[j];
                    n += k;
                    s0 += w;
                    if y[j] {
                        s1 += w;
                    }
                }
            }
            let p = posterior(s1, s0, n);
            -(if y[i] { p } else { 1.0 - p }).ln()
        })
        .collect();
    losses.iter().sum::<f64>() / points.len().max(1) as f64
}

impl Surrogate {
    /// Fits on runs at normalised `points` with outcomes `y`: bandwidths by coordinate descent
    /// on the leave-one-out log loss over [`BANDWIDTHS`] (two passes, from 0.15 each; ties keep
    /// the narrower bandwidth).
    pub fn fit(points: &[Vec<f64>], y: &[bool]) -> Surrogate {
        let d = points.first().map_or(0, |p| p.len());
        let mut h = vec![0.15; d];
        let mut best = loo_loss(points, y, &h);
        for _pass in 0..2 {
            for k in 0..d {
                for &cand in &BANDWIDTHS {
                    if cand == h[k] {
                        continue;
                    }
                    let mut t = h.clone();
                    t[k] = cand;
                    let l = loo_loss(points, y, &t);
                    if l < best || (l == best && cand < h[k]) {
                        best = l;
                        h = t;
                    }
                }
            }
        }
        let mut s = Surrogate {
            omega: inverse_density(points, &inv(&h)),
            points: points.to_vec(),
            y: y.to_vec(),
            bandwidths: h,
            loo_log_loss: best,
            residuals: Vec::new(),
        };
        // The base estimate's residuals at the runs (each run's own included), collected in run
        // order.
        s.residuals = points
            .par_iter()
            .zip(y)
            .map(|(p, &yy)| f64::from(u8::from(yy)) - s.at(p).p)
            .collect();
        s
    }

    /// The estimate at normalised point `u`: P from the density-weighted runs plus
    /// [`RESIDUAL_SHARE`] of their smoothed residuals (shrunk by n / (n + 1) where few runs are
    /// near, clamped to [0, 1]), `n_eff` the plain kernel weight of the runs nearby.
    pub fn at(&self, u: &[f64]) -> Estimate {
        let ih = inv(&self.bandwidths);
        let twice = !self.residuals.is_empty();
        let (mut s1, mut s0, mut n, mut c) = (0.0, 0.0, 0.0, 0.0);
        for (i, ((p, &y), om)) in self.points.iter().zip(&self.y).zip(&self.omega).enumerate() {
            let k = kernel(u, p, &ih);
            let w = k * om;
            n += k;
            s0 += w;
            if y {
                s1 += w;
            }
            if twice {
                c += w * self.residuals[i];
            }
        }
        let mut p = posterior(s1, s0, n);
        if twice && s0 > 0.0 {
            p = (p + RESIDUAL_SHARE * c / s0 * n / (n + 1.0)).clamp(0.0, 1.0);
        }
        Estimate { p, n_eff: n }
    }

    /// The kernel weight between two normalised points at the fitted bandwidths.
    pub fn weight(&self, a: &[f64], b: &[f64]) -> f64 {
        kernel(a, b, &inv(&self.bandwidths))
    }

    /// [`Surrogate::at`] for many points, in parallel, in order.
    pub fn at_all(&self, us: &[Vec<f64>]) -> Vec<Estimate> {
        us.par_iter().map(|u| self.at(u)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A plateau of width 0.05 where the target always holds (nowhere else), 2,000 runs on a
    /// uniform grid: the leave-one-out bandwidth is the narrowest tried (0.02, outcomes are
    /// deterministic), wider than the plateau's half-width, and the plain Gaussian-kernel average at
    /// the centre is then, by hand, erf(0.025 / (√2 h)) = 0.789 on a dense grid (the prior
    /// moves it by < 0.003 with ~100 runs' weight). The residual correction must lift the estimate
    /// there towards the true 1, and keep it ≈ 0 far from the plateau.
    #[test]
    fn the_residual_correction_lifts_a_narrow_plateau() {
        let pts: Vec<Vec<f64>> = (0..2000).map(|i| vec![(i as f64 + 0.5) / 2000.0]).collect();
        let y: Vec<bool> = pts.iter().map(|p| (0.475..0.525).contains(&p[0])).collect();
        let s = Surrogate::fit(&pts, &y);
        let h = s.bandwidths[0];
        assert_eq!(h, 0.02);
        let plain = statrs::function::erf::erf(0.025 / (std::f64::consts::SQRT_2 * h));
        let at_centre = s.at(&[0.5]).p;
        assert!(
            at_centre > plain + 0.04 && at_centre < 1.0,
            "{at_centre} vs {plain}"
        );
        assert!(s.at(&[0.1]).p < 0.01);
    }
}
