//! Validated training matrix: row-major f64 (rules are scored and applied on these values) and
//! column-major f32 copies (what the trees are grown on, as in scikit-learn).

use super::error::SkopeError;
use crate::algebra::Rows;

pub(crate) struct Matrix {
    pub n_rows: usize,
    pub n_features: usize,
    /// Row-major values.
    pub data: Vec<f64>,
    /// `cols[j][i]` = feature j of row i as f32.
    pub cols: Vec<Vec<f32>>,
}

impl Matrix {
    pub fn new<R: Rows + ?Sized>(x: &R, names: &[String]) -> Result<Matrix, SkopeError> {
        let n_rows = x.n_rows();
        if n_rows == 0 {
            return Err(SkopeError::Empty);
        }
        let n_features = x.row(0).len();
        if n_features == 0 {
            return Err(SkopeError::NoFeatures);
        }
        if names.len() != n_features {
            return Err(SkopeError::NameCount {
                names: names.len(),
                cols: n_features,
            });
        }
        let mut data = Vec::with_capacity(n_rows * n_features);
        for i in 0..n_rows {
            let r = x.row(i);
            if r.len() != n_features {
                return Err(SkopeError::RaggedRows {
                    row: i,
                    len: r.len(),
                    expected: n_features,
                });
            }
            if let Some(col) = r.iter().position(|v| !v.is_finite()) {
                return Err(SkopeError::NonFinite {
                    row: i,
                    col,
                    name: names[col].clone(),
                });
            }
            data.extend_from_slice(r);
        }
        let cols = (0..n_features)
            .map(|j| {
                (0..n_rows)
                    .map(|i| data[i * n_features + j] as f32)
                    .collect()
            })
            .collect();
        Ok(Matrix {
            n_rows,
            n_features,
            data,
            cols,
        })
    }

    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.n_features..(i + 1) * self.n_features]
    }

    /// The rows `idx` (in that order) as a new matrix.
    pub fn subset(&self, idx: &[usize]) -> Matrix {
        let mut data = Vec::with_capacity(idx.len() * self.n_features);
        for &i in idx {
            data.extend_from_slice(self.row(i));
        }
        let cols = self
            .cols
            .iter()
            .map(|c| idx.iter().map(|&i| c[i]).collect())
            .collect();
        Matrix {
            n_rows: idx.len(),
            n_features: self.n_features,
            data,
            cols,
        }
    }
}
