//! The training data as the explainer samples it: D(z|A) of anchor-exp's `sample_from_train`.

use super::cache::LabelCache;
use super::classifier::Classifier;
use super::discretizer::Discretizer;
use super::error::AnchorError;
use super::predicates::BinRange;
use super::rng::below;
use rand::Rng;

/// Training rows with their bins, and per feature the row indices grouped by bin (so the rows
/// whose value lies in a bin range form one contiguous block).
#[derive(Debug, Clone)]
pub struct TrainPool {
    pub n_rows: usize,
    pub n_features: usize,
    /// Row-major values.
    pub values: Vec<f64>,
    /// Row-major bins.
    pub bins: Vec<u8>,
    /// Per feature: row indices sorted by (bin, row).
    by_bin: Vec<Vec<u32>>,
    /// Per feature: `start[b]` = first position of bin b in `by_bin`, with a final end entry.
    start: Vec<Vec<usize>>,
}

/// A batch of perturbation samples: values and bins (row-major), and for every sample the
/// training row it is an unmodified copy of, if any.
#[derive(Debug, Default)]
pub struct Batch {
    pub values: Vec<f64>,
    pub bins: Vec<u8>,
    pub source: Vec<Option<u32>>,
}

impl TrainPool {
    pub fn new(values: Vec<f64>, n_features: usize, disc: &Discretizer) -> Self {
        let n_rows = values.len() / n_features;
        let bins: Vec<u8> = values
            .iter()
            .enumerate()
            .map(|(k, &v)| disc.bin(k % n_features, v))
            .collect();
        let mut by_bin = Vec::with_capacity(n_features);
        let mut start = Vec::with_capacity(n_features);
        for j in 0..n_features {
            let n_bins = disc.cuts(j).len() + 1;
            let mut rows: Vec<u32> = (0..n_rows as u32).collect();
            rows.sort_by_key(|&r| (bins[r as usize * n_features + j], r));
            let mut s = vec![0usize; n_bins + 1];
            for &r in &rows {
                s[bins[r as usize * n_features + j] as usize + 1] += 1;
            }
            for b in 0..n_bins {
                s[b + 1] += s[b];
            }
            by_bin.push(rows);
            start.push(s);
        }
        TrainPool {
            n_rows,
            n_features,
            values,
            bins,
            by_bin,
            start,
        }
    }

    /// Draws `n` samples from D(·|A): training rows uniformly with replacement; then, per
    /// constrained feature (feature order), every sample whose value lies outside the anchor's bin
    /// range gets the value of a training row drawn uniformly among those inside the range. When no
    /// training value lies inside (possible only for a point outside the training range), the
    /// point's own value `x[j]` is used instead (anchor-exp draws a uniform number between two
    /// bin *indices* there, a latent bug).
    pub fn sample<R: Rng>(
        &self,
        rng: &mut R,
        n: usize,
        ranges: &[(usize, BinRange)],
        x: &[f64],
        x_bins: &[u8],
        out: &mut Batch,
    ) {
        let f = self.n_features;
        out.values.clear();
        out.bins.clear();
        out.source.clear();
        for _ in 0..n {
            let r = below(rng, self.n_rows);
            out.values
                .extend_from_slice(&self.values[r * f..(r + 1) * f]);
            out.bins.extend_from_slice(&self.bins[r * f..(r + 1) * f]);
            out.source.push(Some(r as u32));
        }
        for &(j, range) in ranges {
            let s = &self.start[j];
            let first = range.lo.map_or(0, |l| l as usize + 1).min(s.len() - 1);
            let last = range
                .hi
                .map_or(s.len() - 1, |h| h as usize + 1)
                .min(s.len() - 1);
            let (a, b) = (s[first], s[last.max(first)]);
            for i in 0..n {
                if range.contains(out.bins[i * f + j]) {
                    continue;
                }
                let (v, bin) = if b > a {
                    let row = self.by_bin[j][a + below(rng, b - a)] as usize;
                    (self.values[row * f + j], self.bins[row * f + j])
                } else {
                    (x[j], x_bins[j])
                };
                out.values[i * f + j] = v;
                out.bins[i * f + j] = bin;
                out.source[i] = None;
            }
        }
    }
}

/// Reusable buffers of [`label_batch`].
#[derive(Debug, Default)]
pub struct LabelBuffers {
    rows: Vec<f64>,
    out: Vec<i8>,
}

/// The classifier's labels of a batch: unmodified training rows from the cache (filling it), the
/// other samples predicted in one call.
pub fn label_batch<C: Classifier>(
    batch: &Batch,
    n_features: usize,
    model: &C,
    cache: &LabelCache,
    buf: &mut LabelBuffers,
) -> Result<Vec<i8>, AnchorError> {
    let f = n_features;
    let mut labels: Vec<Option<i8>> = batch
        .source
        .iter()
        .map(|s| s.and_then(|r| cache.get(r)))
        .collect();
    buf.rows.clear();
    for (i, l) in labels.iter().enumerate() {
        if l.is_none() {
            buf.rows
                .extend_from_slice(&batch.values[i * f..(i + 1) * f]);
        }
    }
    let n_missing = buf.rows.len() / f;
    if n_missing > 0 {
        model.predict(&buf.rows, f, &mut buf.out);
        if buf.out.len() != n_missing {
            return Err(AnchorError::ClassifierOutput {
                got: buf.out.len(),
                expected: n_missing,
            });
        }
        let mut k = 0;
        for (i, l) in labels.iter_mut().enumerate() {
            if l.is_none() {
                let v = buf.out[k];
                k += 1;
                *l = Some(v);
                if let Some(r) = batch.source[i] {
                    cache.set(r, v);
                }
            }
        }
    }
    Ok(labels
        .into_iter()
        .map(|l| l.expect("every sample labelled"))
        .collect())
}
