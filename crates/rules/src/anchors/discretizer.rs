//! Discretisation of the training data into per-feature cuts: lime's `QuartileDiscretizer` (used by
//! anchor-exp) and finer quantile grids of the same kind.

use super::error::AnchorError;
use serde::{Deserialize, Serialize};
use std::fmt;
use vocab::numpy::percentile_sorted;

/// Which percentiles of each training column become the candidate cuts of the anchors.
///
/// A grid of `n` bins cuts at the percentiles 100·k/n, k = 1..n−1 (numpy's linear interpolation),
/// so quartiles cut at 25/50/75 (anchor-exp's only choice) and deciles at 10, 20, ..., 90.
///
/// ```
/// use rules::anchors::Discretization;
/// assert_eq!(Discretization::Quartiles.percentiles(), [25.0, 50.0, 75.0]);
/// assert_eq!(Discretization::Deciles.percentiles().len(), 9);
/// assert_eq!(Discretization::Quantiles(5).percentiles(), [20.0, 40.0, 60.0, 80.0]);
/// // Serialised as in `anchors.json`'s `anchor_config`.
/// assert_eq!(serde_json::to_string(&Discretization::Deciles).unwrap(), "\"deciles\"");
/// assert_eq!(serde_json::to_string(&Discretization::Quantiles(20)).unwrap(), r#"{"quantiles":20}"#);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Discretization {
    /// 25th, 50th, 75th percentiles (anchor-exp 0.0.2.0, the paper).
    Quartiles,
    /// 10th, 20th, ..., 90th percentiles.
    Deciles,
    /// `n` bins of equal training mass: the percentiles 100·k/n, k = 1..n−1 (2 ≤ n ≤ 256).
    Quantiles(u16),
}

impl Discretization {
    /// Number of bins the grid would make of a column with distinct percentiles.
    ///
    /// ```
    /// use rules::anchors::Discretization;
    /// assert_eq!(Discretization::Quartiles.bins(), 4);
    /// assert_eq!(Discretization::Deciles.bins(), 10);
    /// assert_eq!(Discretization::Quantiles(20).bins(), 20);
    /// ```
    pub fn bins(self) -> usize {
        match self {
            Discretization::Quartiles => 4,
            Discretization::Deciles => 10,
            Discretization::Quantiles(n) => n as usize,
        }
    }

    /// The percentiles of the cuts, ascending (empty for fewer than 2 bins).
    ///
    /// ```
    /// use rules::anchors::Discretization;
    /// assert_eq!(Discretization::Deciles.percentiles()[..3], [10.0, 20.0, 30.0]);
    /// ```
    pub fn percentiles(self) -> Vec<f64> {
        let n = self.bins();
        (1..n).map(|k| 100.0 * k as f64 / n as f64).collect()
    }

    /// Parses the CLI form: `quartiles`, `deciles` or a number of bins `N` (4 and 10 are
    /// quartiles and deciles).
    ///
    /// ```
    /// use rules::anchors::Discretization;
    /// assert_eq!(Discretization::parse("deciles").unwrap(), Discretization::Deciles);
    /// assert_eq!(Discretization::parse("4").unwrap(), Discretization::Quartiles);
    /// assert_eq!(Discretization::parse("16").unwrap(), Discretization::Quantiles(16));
    /// assert!(Discretization::parse("1").is_err()); // one bin: no cut, nothing to explain
    /// assert!(Discretization::parse("fine").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Self, AnchorError> {
        let d = match text.trim() {
            "quartiles" => Discretization::Quartiles,
            "deciles" => Discretization::Deciles,
            t => match t.parse::<u16>() {
                Ok(4) => Discretization::Quartiles,
                Ok(10) => Discretization::Deciles,
                Ok(n) => Discretization::Quantiles(n),
                Err(_) => {
                    return Err(AnchorError::BadGrid {
                        grid: text.to_string(),
                        reason: "expected quartiles, deciles or a number of bins N (2 to 256)",
                    });
                }
            },
        };
        d.validate()?;
        Ok(d)
    }

    /// Checks that the grid has at least one cut and bins fit in a byte.
    ///
    /// ```
    /// use rules::anchors::Discretization;
    /// assert!(Discretization::Quantiles(2).validate().is_ok());
    /// let err = Discretization::Quantiles(1).validate().unwrap_err();
    /// assert!(err.to_string().contains("no cut"), "{err}");
    /// assert!(Discretization::Quantiles(257).validate().is_err());
    /// ```
    pub fn validate(self) -> Result<(), AnchorError> {
        let n = self.bins();
        if n < 2 {
            return Err(AnchorError::BadGrid {
                grid: self.to_string(),
                reason: "one bin has no cut, so there is no predicate to build an anchor from (use at least 2 bins, e.g. --grid deciles)",
            });
        }
        if n > 256 {
            return Err(AnchorError::BadGrid {
                grid: self.to_string(),
                reason: "at most 256 bins per feature are supported (e.g. --grid 20)",
            });
        }
        Ok(())
    }
}

impl fmt::Display for Discretization {
    /// `quartiles`, `deciles`, or `N quantiles`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Discretization::Quartiles => write!(f, "quartiles"),
            Discretization::Deciles => write!(f, "deciles"),
            Discretization::Quantiles(n) => write!(f, "{n} quantiles"),
        }
    }
}

/// Per-feature cuts fitted on training data: the sorted unique percentiles of the grid (numpy
/// linear interpolation). Quartiles give normally 3 cuts per feature, fewer when percentiles
/// coincide.
///
/// Bin of a value v = the number of cuts strictly below v (numpy `searchsorted`, side left):
/// bin 0 ⇔ v ≤ q0, bin k ⇔ q(k−1) < v ≤ q(k), bin K ⇔ v > q(K−1).
///
/// ```
/// use rules::anchors::{Discretization, Discretizer};
/// // Column 1, 2, 3, 4: numpy's linear quartiles 1.75, 2.5, 3.25.
/// let d = Discretizer::fit(&[1.0, 2.0, 3.0, 4.0], 1, Discretization::Quartiles).unwrap();
/// assert_eq!(d.cuts(0), [1.75, 2.5, 3.25]);
/// assert_eq!((d.bin(0, 1.75), d.bin(0, 1.76), d.bin(0, 9.0)), (0, 1, 3));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Discretizer {
    grid: Discretization,
    cuts: Vec<Vec<f64>>,
}

impl Discretizer {
    /// Fits the cuts on a row-major training matrix (`train.len() = n_rows · n_features`, finite
    /// values, at least one row; the explainer validates those). Errors on a grid without cuts or
    /// with more than 128 predicates in all (the anchors' bit sets hold 128).
    ///
    /// ```
    /// use rules::anchors::{Discretization, Discretizer};
    /// let train: Vec<f64> = (0..=100).map(f64::from).collect();
    /// let d = Discretizer::fit(&train, 1, Discretization::Deciles).unwrap();
    /// assert_eq!(d.cuts(0), [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0]);
    /// // 200 bins of 2 features: 398 predicates, more than 128.
    /// let two: Vec<f64> = (0..400).map(f64::from).collect();
    /// assert!(Discretizer::fit(&two, 2, Discretization::Quantiles(200)).is_err());
    /// ```
    pub fn fit(
        train: &[f64],
        n_features: usize,
        grid: Discretization,
    ) -> Result<Self, AnchorError> {
        grid.validate()?;
        let n_rows = train.len() / n_features;
        let percentiles = grid.percentiles();
        let cuts: Vec<Vec<f64>> = (0..n_features)
            .map(|j| {
                let mut col: Vec<f64> = (0..n_rows).map(|i| train[i * n_features + j]).collect();
                col.sort_by(f64::total_cmp);
                let mut q: Vec<f64> = percentiles
                    .iter()
                    .map(|&p| percentile_sorted(&col, p))
                    .collect();
                q.dedup();
                q
            })
            .collect();
        let predicates: usize = cuts.iter().map(Vec::len).sum();
        if predicates > 128 {
            return Err(AnchorError::TooManyPredicates {
                predicates,
                grid: grid.to_string(),
                n_features,
            });
        }
        Ok(Discretizer { grid, cuts })
    }

    /// The grid these cuts were fitted with.
    ///
    /// ```
    /// use rules::anchors::{Discretization, Discretizer};
    /// let d = Discretizer::fit(&[1.0, 2.0], 1, Discretization::Deciles).unwrap();
    /// assert_eq!(d.grid(), Discretization::Deciles);
    /// ```
    pub fn grid(&self) -> Discretization {
        self.grid
    }

    /// The cuts of feature `j` (ascending, distinct).
    ///
    /// ```
    /// use rules::anchors::{Discretization, Discretizer};
    /// // A constant column: its three quartiles coincide, one cut remains (numpy.unique).
    /// let d = Discretizer::fit(&[5.0, 5.0, 5.0], 1, Discretization::Quartiles).unwrap();
    /// assert_eq!(d.cuts(0), [5.0]);
    /// ```
    pub fn cuts(&self, j: usize) -> &[f64] {
        &self.cuts[j]
    }

    /// Total number of cuts (= candidate predicates of any point).
    ///
    /// ```
    /// use rules::anchors::{Discretization, Discretizer};
    /// let d = Discretizer::fit(&[1.0, 5.0, 2.0, 5.0, 3.0, 5.0], 2, Discretization::Quartiles).unwrap();
    /// assert_eq!(d.n_predicates(), 4); // 3 cuts of the first column, 1 of the constant one
    /// ```
    pub fn n_predicates(&self) -> usize {
        self.cuts.iter().map(Vec::len).sum()
    }

    /// Bin index of value `v` of feature `j` (0..=K).
    ///
    /// ```
    /// use rules::anchors::{Discretization, Discretizer};
    /// let d = Discretizer::fit(&[1.0, 2.0, 3.0, 4.0], 1, Discretization::Quartiles).unwrap();
    /// assert_eq!([1.0, 2.5, 2.6, 4.0].map(|v| d.bin(0, v)), [0, 1, 2, 3]);
    /// ```
    #[inline]
    pub fn bin(&self, j: usize, v: f64) -> u8 {
        self.cuts[j].partition_point(|&q| q < v) as u8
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

    fn quartiles(train: &[f64]) -> Discretizer {
        Discretizer::fit(train, 1, Discretization::Quartiles).unwrap()
    }

    // Hand case: column [1, 2, 3, 4] → cuts 1.75, 2.5, 3.25; searchsorted-left bins.
    #[test]
    fn bins_are_searchsorted_left() {
        let q = quartiles(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(q.cuts(0), &[1.75, 2.5, 3.25]);
        assert_eq!(q.bin(0, 1.75), 0);
        assert_eq!(q.bin(0, 1.76), 1);
        assert_eq!(q.bin(0, 2.5), 1);
        assert_eq!(q.bin(0, 3.3), 3);
    }

    // Constant column: the three percentiles coincide, one cut remains (numpy.unique).
    #[test]
    fn duplicate_cuts_are_merged() {
        assert_eq!(quartiles(&[5.0, 5.0, 5.0]).cuts(0), &[5.0]);
    }

    // By hand: numpy.percentile(range(0, 21), [20, 40, 60, 80]) = 4, 8, 12, 16 (index 20·p/100).
    #[test]
    fn quantile_grid_by_hand() {
        let train: Vec<f64> = (0..=20).map(f64::from).collect();
        let d = Discretizer::fit(&train, 1, Discretization::Quantiles(5)).unwrap();
        assert_eq!(d.cuts(0), &[4.0, 8.0, 12.0, 16.0]);
        assert_eq!(d.bin(0, 8.0), 1);
        assert_eq!(d.bin(0, 8.5), 2);
    }

    // Python: '%.2f' % 2.65495 == '2.65', '%.2f' % 2.675175 == '2.68'.
    #[test]
    fn two_decimal_rendering_matches_python() {
        assert_eq!(two_decimals(2.65495), 2.65);
        assert_eq!(two_decimals(2.675175), 2.68);
        assert_eq!(two_decimals(2.6554740625), 2.66);
    }
}
