//! The black box an anchor explains.

/// A classifier explained by Anchors: labels for a batch of rows. Labels are small integers (the
/// safety regions give +1 = safe/efficient/compliant, −1 = unsafe, 0 on an exact tie); only
/// equality with the explained point's label matters. Must be a pure function of each row (the
/// explainer caches the labels of unmodified training rows).
///
/// ```
/// use rules::anchors::Classifier;
/// // A closure over one row is a classifier: +1 (good outcome) iff x[0] > 0.5.
/// let model = |row: &[f64]| if row[0] > 0.5 { 1i8 } else { -1 };
/// let mut out = Vec::new();
/// model.predict(&[0.9, 7.0, 0.2, 7.0], 2, &mut out); // two rows of 2 features
/// assert_eq!(out, [1, -1]);
///
/// // Or implement it for a batch at once.
/// struct Threshold(f64);
/// impl Classifier for Threshold {
///     fn predict(&self, rows: &[f64], n_features: usize, out: &mut Vec<i8>) {
///         out.clear();
///         out.extend(rows.chunks_exact(n_features).map(|r| if r[0] > self.0 { 1 } else { -1 }));
///     }
/// }
/// Threshold(0.1).predict(&[0.9, 7.0, 0.2, 7.0], 2, &mut out);
/// assert_eq!(out, [1, 1]);
/// ```
pub trait Classifier: Sync {
    /// Writes one label per row of `rows` (row-major, `n_features` values per row) into `out`
    /// (cleared first).
    fn predict(&self, rows: &[f64], n_features: usize, out: &mut Vec<i8>);
}

/// Any `Fn(&[f64]) -> i8` (one row in, one label out) is a classifier.
impl<F> Classifier for F
where
    F: Fn(&[f64]) -> i8 + Sync,
{
    fn predict(&self, rows: &[f64], n_features: usize, out: &mut Vec<i8>) {
        out.clear();
        out.extend(rows.chunks_exact(n_features).map(self));
    }
}
