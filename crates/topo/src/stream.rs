//! Statistics of an entropy series as it grows, for the online safety monitor: at any step, the
//! paper's four statistics (mean, median, std, IQR) of the whole series so far and of the last
//! `window` steps, equal to the offline [`crate::series_stats`] of the same values.
//!
//! Median and IQR are kept incrementally by [`OrderStats`] (O(log n) per step, exact order
//! statistics, numpy's interpolation); mean and std are recomputed numpy-exactly (pairwise
//! summation) when asked, which a monitor does at its checkpoints only.

use crate::order::OrderStats;
use vocab::numpy;

/// The four statistics of one stretch of the series (nats).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Four {
    /// Mean (numpy's pairwise sum / n).
    pub mean: f64,
    /// Median.
    pub median: f64,
    /// Population standard deviation (ddof 0).
    pub std: f64,
    /// 75th minus 25th percentile.
    pub iqr: f64,
}

/// A growing series with its running and windowed statistics.
///
/// ```
/// use topo::stream::SeriesStream;
/// let mut s = SeriesStream::new(2);
/// for v in [1.0, 3.0, 5.0] {
///     s.push(v);
/// }
/// // All three: mean 3, median 3, std sqrt(8/3), IQR 4 - 2 = 2 (hand calculation).
/// let all = s.running().unwrap();
/// assert_eq!((all.mean, all.median, all.iqr), (3.0, 3.0, 2.0));
/// assert_eq!(all.std, (8.0f64 / 3.0).sqrt());
/// // The last two (3, 5): mean 4, std 1, IQR 4.5 - 3.5 = 1.
/// let w = s.windowed().unwrap();
/// assert_eq!((w.mean, w.median, w.std, w.iqr), (4.0, 4.0, 1.0, 1.0));
/// ```
#[derive(Debug, Clone)]
pub struct SeriesStream {
    series: Vec<f64>,
    window: usize,
    all: OrderStats,
    last: OrderStats,
}

impl SeriesStream {
    /// An empty series whose window holds the last `window` values (at least 1).
    pub fn new(window: usize) -> Self {
        SeriesStream {
            series: Vec::new(),
            window: window.max(1),
            all: OrderStats::new(),
            last: OrderStats::new(),
        }
    }

    /// Appends the next value (not NaN; the caller checks its input).
    pub fn push(&mut self, value: f64) {
        self.series.push(value);
        self.all.insert(value);
        self.last.insert(value);
        if self.series.len() > self.window {
            let old = self.series[self.series.len() - 1 - self.window];
            self.last.remove(old);
        }
    }

    /// Values so far.
    pub fn len(&self) -> usize {
        self.series.len()
    }

    /// True before the first value.
    pub fn is_empty(&self) -> bool {
        self.series.is_empty()
    }

    /// The series so far.
    pub fn series(&self) -> &[f64] {
        &self.series
    }

    /// The statistics of the whole series so far (None when empty).
    pub fn running(&self) -> Option<Four> {
        (!self.is_empty()).then(|| four(&self.series, &self.all))
    }

    /// The statistics of the last `window` values (None when empty).
    pub fn windowed(&self) -> Option<Four> {
        let start = self.series.len().saturating_sub(self.window);
        (!self.is_empty()).then(|| four(&self.series[start..], &self.last))
    }
}

fn four(values: &[f64], order: &OrderStats) -> Four {
    let (mean, std) = numpy::mean_std(values);
    Four {
        mean,
        median: order.median(),
        std,
        iqr: order.quantile(0.75) - order.quantile(0.25),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The offline reference is series_stats (numpy-exact: crates/topo/tests/stats_peer.rs checks
    // it against numpy / scipy): at every step, running and windowed statistics are its bits.
    #[test]
    fn every_step_equals_the_offline_statistics() {
        let mut x = 7u64;
        let values: Vec<f64> = (0..1500)
            .map(|_| {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
                2.6 + ((x >> 35) % 900) as f64 * 1e-4
            })
            .collect();
        let mut s = SeriesStream::new(100);
        for (i, &v) in values.iter().enumerate() {
            s.push(v);
            for (got, part) in [
                (s.running().unwrap(), &values[..=i]),
                (s.windowed().unwrap(), &values[i.saturating_sub(99)..=i]),
            ] {
                let want = crate::series_stats(part);
                let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
                assert!(same(got.mean, want.mean), "step {i} mean");
                assert!(same(got.median, want.median), "step {i} median");
                assert!(same(got.std, want.std), "step {i} std");
                assert!(same(got.iqr, want.iqr), "step {i} iqr");
            }
        }
    }
}
