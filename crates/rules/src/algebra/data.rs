//! Feature matrices the rules are evaluated on.

use super::error::RuleError;

/// Row access to a feature matrix (rows = samples, columns = features).
///
/// ```
/// use rules::{RuleError, Rows};
/// let rows = vec![vec![1.0, 2.0], vec![3.0, 4.0], vec![5.0, 6.0]];
/// assert_eq!((rows.n_rows(), rows.row(2)), (3, &[5.0, 6.0][..]));
/// assert_eq!(rows.width(), Ok(Some(2)));
/// let ragged = vec![vec![1.0, 2.0], vec![3.0]];
/// assert_eq!(ragged.width(), Err(RuleError::RaggedRows { row: 1, len: 1, expected: 2 }));
/// assert_eq!(Vec::<Vec<f64>>::new().width(), Ok(None)); // no rows, no width
/// ```
pub trait Rows {
    /// Number of rows (samples).
    fn n_rows(&self) -> usize;
    /// Row `i` (`i < n_rows()`).
    fn row(&self, i: usize) -> &[f64];
    /// Common row width; None when there are no rows. Errors if rows differ in length.
    fn width(&self) -> Result<Option<usize>, RuleError>;
}

impl Rows for [Vec<f64>] {
    fn n_rows(&self) -> usize {
        self.len()
    }
    fn row(&self, i: usize) -> &[f64] {
        &self[i]
    }
    fn width(&self) -> Result<Option<usize>, RuleError> {
        let Some(first) = self.first() else {
            return Ok(None);
        };
        let expected = first.len();
        match self.iter().position(|r| r.len() != expected) {
            Some(row) => Err(RuleError::RaggedRows {
                row,
                len: self[row].len(),
                expected,
            }),
            None => Ok(Some(expected)),
        }
    }
}

impl Rows for Vec<Vec<f64>> {
    fn n_rows(&self) -> usize {
        self.len()
    }
    fn row(&self, i: usize) -> &[f64] {
        &self[i]
    }
    fn width(&self) -> Result<Option<usize>, RuleError> {
        self.as_slice().width()
    }
}

/// A row-major flat matrix: row i is `data[i*n_features .. (i+1)*n_features]`.
///
/// ```
/// use rules::{FlatRows, Rows};
///
/// let m = FlatRows::new(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 3).unwrap();
/// assert_eq!((m.n_rows(), m.row(1)), (2, &[4.0, 5.0, 6.0][..]));
/// assert!(FlatRows::new(&[1.0, 2.0], 3).is_err()); // not a whole number of rows
/// ```
#[derive(Debug, Clone, Copy)]
pub struct FlatRows<'a> {
    data: &'a [f64],
    n_features: usize,
}

impl<'a> FlatRows<'a> {
    /// Errors if `data.len()` is not a multiple of `n_features` (or `n_features == 0` with data).
    ///
    /// ```
    /// use rules::{FlatRows, Rows};
    /// let m = FlatRows::new(&[1.0, 2.0, 3.0, 4.0], 2).unwrap();
    /// assert_eq!((m.n_rows(), m.row(0), m.row(1)), (2, &[1.0, 2.0][..], &[3.0, 4.0][..]));
    /// assert_eq!(FlatRows::new(&[], 0).unwrap().n_rows(), 0);
    /// assert_eq!(
    ///     FlatRows::new(&[1.0], 0).unwrap_err().to_string(),
    ///     "flat matrix of 1 values is not a multiple of 0 features"
    /// );
    /// ```
    pub fn new(data: &'a [f64], n_features: usize) -> Result<Self, RuleError> {
        if (n_features == 0 && !data.is_empty())
            || (n_features > 0 && !data.len().is_multiple_of(n_features))
        {
            return Err(RuleError::BadFlatShape {
                len: data.len(),
                n_features,
            });
        }
        Ok(FlatRows { data, n_features })
    }

    /// Columns per row.
    ///
    /// ```
    /// let m = rules::FlatRows::new(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 3).unwrap();
    /// assert_eq!(m.n_features(), 3);
    /// ```
    pub fn n_features(&self) -> usize {
        self.n_features
    }
}

impl Rows for FlatRows<'_> {
    fn n_rows(&self) -> usize {
        self.data.len().checked_div(self.n_features).unwrap_or(0)
    }
    fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.n_features..(i + 1) * self.n_features]
    }
    fn width(&self) -> Result<Option<usize>, RuleError> {
        Ok(Some(self.n_features))
    }
}
