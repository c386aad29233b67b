//! A feature matrix: rows of model inputs, flat and row-major, with their column names.

use crate::feature::Feature;

/// `n_rows × columns.len()` values, row-major (row i is `values[i*d..(i+1)*d]`).
///
/// ```
/// use vocab::{Feature, FeatureMatrix};
/// let m = FeatureMatrix::from_rows(
///     vec![Feature::MeanEntropy, Feature::MedianEntropy],
///     &[vec![2.7, 2.69], vec![2.65, 2.66]],
/// );
/// assert_eq!(m.n_rows(), 2);
/// assert_eq!(m.row(1), &[2.65, 2.66]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FeatureMatrix {
    /// The columns, in model input order.
    pub columns: Vec<Feature>,
    /// The values, row-major.
    pub values: Vec<f64>,
}

impl FeatureMatrix {
    /// From rows of equal length (each `columns.len()` long).
    ///
    /// # Panics
    ///
    /// If a row's length is not `columns.len()`.
    ///
    /// ```
    /// use vocab::{Feature, FeatureMatrix};
    /// let m = FeatureMatrix::from_rows(
    ///     vec![Feature::Eta, Feature::Tau],
    ///     &[vec![1.0, 2.0], vec![3.0, 4.0]],
    /// );
    /// assert_eq!(m.values, [1.0, 2.0, 3.0, 4.0]); // row-major
    /// ```
    pub fn from_rows(columns: Vec<Feature>, rows: &[Vec<f64>]) -> FeatureMatrix {
        let d = columns.len();
        let mut values = Vec::with_capacity(rows.len() * d);
        for r in rows {
            assert_eq!(r.len(), d, "every row has one value per column");
            values.extend_from_slice(r);
        }
        FeatureMatrix { columns, values }
    }

    /// Number of columns.
    ///
    /// ```
    /// use vocab::{Feature, FeatureMatrix};
    /// let m =
    ///     FeatureMatrix::from_rows(vec![Feature::Eta, Feature::Tau, Feature::SafetyMargin], &[]);
    /// assert_eq!((m.n_cols(), m.n_rows()), (3, 0));
    /// ```
    pub fn n_cols(&self) -> usize {
        self.columns.len()
    }

    /// Number of rows.
    ///
    /// ```
    /// use vocab::{Feature, FeatureMatrix};
    /// let m = FeatureMatrix::from_rows(vec![Feature::Eta], &[vec![1.0], vec![2.0], vec![3.0]]);
    /// assert_eq!(m.n_rows(), 3);
    /// // No columns: 0 rows (not a division by zero).
    /// assert_eq!(FeatureMatrix::from_rows(vec![], &[]).n_rows(), 0);
    /// ```
    pub fn n_rows(&self) -> usize {
        self.values.len().checked_div(self.n_cols()).unwrap_or(0)
    }

    /// Row `i`.
    ///
    /// ```
    /// use vocab::{Feature, FeatureMatrix};
    /// let m = FeatureMatrix {
    ///     columns: vec![Feature::Eta, Feature::Tau],
    ///     values: vec![1.0, 2.0, 3.0, 4.0],
    /// };
    /// assert_eq!(m.row(0), &[1.0, 2.0]);
    /// assert_eq!(m.row(1), &[3.0, 4.0]);
    /// ```
    pub fn row(&self, i: usize) -> &[f64] {
        let d = self.n_cols();
        &self.values[i * d..(i + 1) * d]
    }

    /// The rows as vectors.
    ///
    /// ```
    /// use vocab::{Feature, FeatureMatrix};
    /// let rows = vec![vec![1.0, 2.0], vec![3.0, 4.0]];
    /// let m = FeatureMatrix::from_rows(vec![Feature::Eta, Feature::Tau], &rows);
    /// assert_eq!(m.to_rows(), rows);
    /// ```
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        (0..self.n_rows()).map(|i| self.row(i).to_vec()).collect()
    }
}
