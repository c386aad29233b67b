//! One-dimensional Gaussian kernel density estimate with Scott's bandwidth factor, as
//! `scipy.stats.gaussian_kde(data)(grid)`: factor n^(-1/5), kernel variance = factor² × the sample
//! variance with ddof = 1.

/// Density of `data` at each point of `grid`. Returns `None` if `data` has fewer than two values or
/// zero variance (scipy raises a singular-matrix error there).
///
/// ```
/// use report::plots::kde::gaussian_kde_scott;
/// // Two points ±1: sample variance 2 (ddof 1), factor 2^(-1/5), so the density is symmetric about 0.
/// let d = gaussian_kde_scott(&[-1.0, 1.0], &[-0.5, 0.0, 0.5]).unwrap();
/// assert!((d[0] - d[2]).abs() < 1e-15);
/// assert!(gaussian_kde_scott(&[1.0, 1.0], &[0.0]).is_none()); // zero variance
/// assert!(gaussian_kde_scott(&[1.0], &[0.0]).is_none());
/// ```
pub fn gaussian_kde_scott(data: &[f64], grid: &[f64]) -> Option<Vec<f64>> {
    let n = data.len();
    if n < 2 {
        return None;
    }
    let nf = n as f64;
    let mean = data.iter().sum::<f64>() / nf;
    let var = data.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (nf - 1.0);
    if var.is_nan() || var <= 0.0 || !var.is_finite() {
        return None;
    }
    let factor = nf.powf(-1.0 / 5.0);
    let bw2 = var * factor * factor;
    let norm = 1.0 / (nf * (2.0 * std::f64::consts::PI * bw2).sqrt());
    Some(
        grid.iter()
            .map(|&g| {
                data.iter()
                    .map(|&x| (-(g - x) * (g - x) / (2.0 * bw2)).exp())
                    .sum::<f64>()
                    * norm
            })
            .collect(),
    )
}

/// `n` evenly spaced points from `lo` to `hi` inclusive: the pipeline's figure-data grid.
pub use pipeline::reproduce::figure_data::linspace;

#[cfg(test)]
mod tests {
    use super::*;

    // Hand calculation: data {0, 2}: mean 1, var (ddof 1) = 2, factor 2^(-1/5),
    // bw² = 2·2^(-2/5) = 2^(3/5). At x = 1 both kernels are exp(-1/(2 bw²)).
    #[test]
    fn two_point_density_by_hand() {
        let bw2 = 2f64.powf(0.6);
        let expected = (-1.0 / (2.0 * bw2)).exp() / (2.0 * std::f64::consts::PI * bw2).sqrt();
        let got = gaussian_kde_scott(&[0.0, 2.0], &[1.0]).unwrap()[0];
        assert!((got - expected).abs() < 1e-15, "{got} vs {expected}");
    }

    #[test]
    fn degenerate_inputs_give_none() {
        assert!(gaussian_kde_scott(&[1.0], &[0.0]).is_none());
        assert!(gaussian_kde_scott(&[1.0, 1.0, 1.0], &[0.0]).is_none());
    }

    #[test]
    fn linspace_endpoints() {
        assert_eq!(linspace(0.0, 1.0, 5), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    }
}
