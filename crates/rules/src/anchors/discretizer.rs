//! Quartile discretisation of the training data (lime's `QuartileDiscretizer`, used by anchor-exp).

use vocab::numpy::percentile_sorted;

/// Per-feature cuts: the sorted unique 25th, 50th and 75th percentiles of the training column
/// (numpy linear interpolation), normally 3 per feature, fewer when percentiles coincide.
///
/// Bin of a value v = the number of cuts strictly below v (numpy `searchsorted`, side left):
/// bin 0 ⇔ v ≤ q0, bin k ⇔ q(k−1) < v ≤ q(k), bin K ⇔ v > q(K−1).
#[derive(Debug, Clone, PartialEq)]
pub struct Quartiles {
    cuts: Vec<Vec<f64>>,
}

impl Quartiles {
    /// Fits the cuts on a row-major training matrix (`train.len() = n_rows · n_features`, finite
    /// values, at least one row; the caller validates).
    pub fn fit(train: &[f64], n_features: usize) -> Self {
        let n_rows = train.len() / n_features;
        let cuts = (0..n_features)
            .map(|j| {
                let mut col: Vec<f64> = (0..n_rows).map(|i| train[i * n_features + j]).collect();
                col.sort_by(f64::total_cmp);
                let mut q: Vec<f64> = [25.0, 50.0, 75.0]
                    .iter()
                    .map(|&p| percentile_sorted(&col, p))
                    .collect();
                q.dedup();
                q
            })
            .collect();
        Quartiles { cuts }
    }

    /// The cuts of feature `j` (ascending).
    pub fn cuts(&self, j: usize) -> &[f64] {
        &self.cuts[j]
    }

    /// Bin index of value `v` of feature `j` (0..=K).
    #[inline]
    pub fn bin(&self, j: usize, v: f64) -> u8 {
        self.cuts[j].iter().take_while(|&&q| q < v).count() as u8
    }
}

/// A cut value as anchor-exp prints it (`%.2f`) and as the paper re-typed it.
///
/// ```
/// use rules::anchors::two_decimals;
/// assert_eq!(two_decimals(2.675175), 2.68); // '%.2f' % 2.675175
/// assert_eq!(two_decimals(2.65495), 2.65);
/// assert_eq!(two_decimals(0.4875), 0.49);
/// ```
pub fn two_decimals(v: f64) -> f64 {
    format!("{v:.2}").parse().expect("a formatted float parses")
}

#[cfg(test)]
mod tests {
    use super::*;

    // Hand case: column [1, 2, 3, 4] → cuts 1.75, 2.5, 3.25; searchsorted-left bins.
    #[test]
    fn bins_are_searchsorted_left() {
        let q = Quartiles::fit(&[1.0, 2.0, 3.0, 4.0], 1);
        assert_eq!(q.cuts(0), &[1.75, 2.5, 3.25]);
        assert_eq!(q.bin(0, 1.75), 0);
        assert_eq!(q.bin(0, 1.76), 1);
        assert_eq!(q.bin(0, 2.5), 1);
        assert_eq!(q.bin(0, 3.3), 3);
    }

    // Constant column: the three percentiles coincide, one cut remains (numpy.unique).
    #[test]
    fn duplicate_cuts_are_merged() {
        let q = Quartiles::fit(&[5.0, 5.0, 5.0], 1);
        assert_eq!(q.cuts(0), &[5.0]);
    }

    // Python: '%.2f' % 2.65495 == '2.65', '%.2f' % 2.675175 == '2.68'.
    #[test]
    fn two_decimal_rendering_matches_python() {
        assert_eq!(two_decimals(2.65495), 2.65);
        assert_eq!(two_decimals(2.675175), 2.68);
        assert_eq!(two_decimals(2.6554740625), 2.66);
    }
}
