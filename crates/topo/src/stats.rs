//! Statistics of an entropy time series with the exact conventions of the paper's code
//! (`ExpTopological*/getdataset_TopologicalFeatures.py`): numpy `mean`, `median`, `std` (ddof 0),
//! `scipy.stats.iqr`, `np.percentile`, `scipy.stats.kurtosis` / `skew` (defaults: Fisher, biased)
//! and statsmodels `acf(x, nlags=1)[1]`.

use vocab::numpy;

/// Statistics of one series (e.g. the per-step persistent entropies of a run).
///
/// For an empty series every field but `steps` is NaN. `kurtosis` and `skewness` are NaN when
/// scipy's would be (variance `m2 <= (eps * mean)^2`, e.g. a constant series) and `acf1` when the
/// variance is 0 (statsmodels then gives NaN too).
///
/// ```
/// let s = topo::series_stats(&[1.0, 3.0]);
/// // mean 2, population std sqrt((1 + 1) / 2) = 1, range 2.
/// assert_eq!((s.steps, s.mean, s.median, s.std, s.range), (2, 2.0, 2.0, 1.0, 2.0));
/// // Linear percentiles at ranks 0.25 and 0.75 of 0..=1: 1.5 and 2.5, so the IQR is 1.
/// assert_eq!((s.p25, s.p75, s.iqr), (1.5, 2.5, 1.0));
/// // d = -1, 1: m2 = m4 = 1, so kurtosis = 1 - 3 = -2; skewness 0; acf1 = -1 / 2.
/// assert_eq!((s.kurtosis, s.skewness, s.acf1), (-2.0, 0.0, -0.5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeriesStats {
    /// Number of values.
    pub steps: usize,
    /// `np.mean`: numpy pairwise sum / n.
    pub mean: f64,
    /// `np.median`: middle value, or mean of the two middle values.
    pub median: f64,
    /// `np.std` (population, ddof 0): `sqrt(sum((x - mean)^2) / n)`, numpy's pairwise sums.
    pub std: f64,
    /// `scipy.stats.iqr` default: `P75 - P25`, numpy linear percentiles.
    pub iqr: f64,
    /// `|max - min|`.
    pub range: f64,
    /// `np.percentile(x, 10)`, linear.
    pub p10: f64,
    /// `np.percentile(x, 25)`, linear.
    pub p25: f64,
    /// `np.percentile(x, 75)`, linear (the paper's unused Advanced experiment computed 70 here
    /// by mistake; this is the true 75th percentile).
    pub p75: f64,
    /// `np.percentile(x, 90)`, linear.
    pub p90: f64,
    /// `scipy.stats.kurtosis` default: Fisher (normal = 0), biased: `m4 / m2^2 - 3`.
    pub kurtosis: f64,
    /// `scipy.stats.skew` default, biased: `m3 / m2^1.5`.
    pub skewness: f64,
    /// Lag-1 autocorrelation as statsmodels `acf`: `sum_t d_t d_{t+1} / sum_t d_t^2`,
    /// `d = x - mean` (statsmodels uses an FFT, so it agrees to ~1e-15, not bit for bit).
    pub acf1: f64,
}

impl SeriesStats {
    /// The twelve statistics in the runs table's order (`vocab::schema::ENTROPY_COLUMNS`: mean,
    /// median, std, iqr, range, p10, p25, p75, p90, kurtosis, skewness, acf1).
    ///
    /// ```
    /// let v = topo::series_stats(&[1.0, 3.0]).values();
    /// assert_eq!((v[0], v[2], v[4], v[11]), (2.0, 1.0, 2.0, -0.5));
    /// ```
    pub fn values(&self) -> [f64; 12] {
        [
            self.mean,
            self.median,
            self.std,
            self.iqr,
            self.range,
            self.p10,
            self.p25,
            self.p75,
            self.p90,
            self.kurtosis,
            self.skewness,
            self.acf1,
        ]
    }
}

/// Computes [`SeriesStats`] of `values` (in order; order matters only for `acf1`). The statistics
/// are in the unit of the values (nats for an entropy series), except the unitless `kurtosis`,
/// `skewness` and `acf1`.
///
/// ```
/// let s = topo::series_stats(&[1.0, 2.0, 3.0, 4.0]);
/// assert_eq!((s.steps, s.mean, s.median), (4, 2.5, 2.5));
/// // Population std: sqrt(((1.5^2 + 0.5^2) * 2) / 4) = sqrt(1.25).
/// assert_eq!(s.std, 1.25f64.sqrt());
/// // Linear percentiles at ranks 0.3, 0.75, 2.25 and 2.7 of 0..=3.
/// assert_eq!((s.p10, s.p25, s.p75, s.p90), (1.3, 1.75, 3.25, 3.7));
/// assert_eq!((s.iqr, s.range), (1.5, 3.0));
/// // Symmetric: skewness 0; Fisher kurtosis m4 / m2^2 - 3 = 2.5625 / 1.5625 - 3 = -1.36.
/// assert_eq!(s.skewness, 0.0);
/// assert!((s.kurtosis + 1.36).abs() < 1e-15);
/// // d = -1.5, -0.5, 0.5, 1.5: acf1 = (0.75 - 0.25 + 0.75) / 5 = 0.25.
/// assert_eq!(s.acf1, 0.25);
///
/// // A constant series has no defined kurtosis, skewness or acf1 (as scipy and statsmodels).
/// let c = topo::series_stats(&[2.0; 5]);
/// assert_eq!(c.std, 0.0);
/// assert!(c.kurtosis.is_nan() && c.skewness.is_nan() && c.acf1.is_nan());
/// // An empty series: everything but `steps` is NaN.
/// assert!(topo::series_stats(&[]).mean.is_nan());
/// ```
pub fn series_stats(values: &[f64]) -> SeriesStats {
    let n = values.len();
    if n == 0 {
        let nan = f64::NAN;
        return SeriesStats {
            steps: 0,
            mean: nan,
            median: nan,
            std: nan,
            iqr: nan,
            range: nan,
            p10: nan,
            p25: nan,
            p75: nan,
            p90: nan,
            kurtosis: nan,
            skewness: nan,
            acf1: nan,
        };
    }
    let nf = n as f64;
    let mean = numpy::mean(values);
    let dev: Vec<f64> = values.iter().map(|&x| x - mean).collect();
    let sq: Vec<f64> = dev.iter().map(|&d| d * d).collect();
    let m2 = numpy::sum(&sq) / nf;
    let cubes: Vec<f64> = sq.iter().zip(&dev).map(|(&s, &d)| s * d).collect();
    let fourths: Vec<f64> = sq.iter().map(|&s| s * s).collect();
    let m3 = numpy::sum(&cubes) / nf;
    let m4 = numpy::sum(&fourths) / nf;

    let mut sorted = values.to_vec();
    sorted.sort_unstable_by(f64::total_cmp);
    let p25 = numpy::percentile_sorted(&sorted, 25.0);
    let p75 = numpy::percentile_sorted(&sorted, 75.0);

    let degenerate = m2 <= (f64::EPSILON * mean).powi(2);
    let (kurtosis, skewness) = if degenerate {
        (f64::NAN, f64::NAN)
    } else {
        (m4 / m2.powf(2.0) - 3.0, m3 / m2.powf(1.5))
    };
    let lagged: Vec<f64> = dev.windows(2).map(|w| w[0] * w[1]).collect();
    let denom = numpy::sum(&sq);
    let acf1 = if denom == 0.0 {
        f64::NAN
    } else {
        numpy::sum(&lagged) / denom
    };

    SeriesStats {
        steps: n,
        mean,
        median: numpy::median_sorted(&sorted),
        std: m2.sqrt(),
        iqr: p75 - p25,
        range: (sorted[n - 1] - sorted[0]).abs(),
        p10: numpy::percentile_sorted(&sorted, 10.0),
        p25,
        p75,
        p90: numpy::percentile_sorted(&sorted, 90.0),
        kurtosis,
        skewness,
        acf1,
    }
}
