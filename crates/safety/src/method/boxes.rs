//! Box rules for the good outcome (+1): an axis-aligned box on two features, fitted on the training
//! part so that the bad outcome stays rare inside it, and the one-parameter family of its
//! enlargements and shrinkings ([`GrownBox`]) whose parameter PS or CP sets on the calibration part.
//!
//! Why our own: no crate searches boxes under a joint-rate constraint; the search is exhaustive
//! on a quantile grid (2-D prefix sums), so it is exact and deterministic.

use super::model::ScoreModel;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use vocab::numpy::percentile_sorted;

/// An axis-aligned box: x is inside iff `lo[k] < x[features[k]] <= hi[k]` for every k (a bound
/// may be infinite: that side is open). Bounds are in feature units.
///
/// ```
/// use safety::boxes::FeatureBox;
/// let b = FeatureBox {
///     features: vec![0, 1],
///     lo: vec![2.6, f64::NEG_INFINITY],
///     hi: vec![2.75, 2.74],
/// };
/// assert!(b.contains(&[2.7, 2.0]));
/// assert!(!b.contains(&[2.6, 2.0])); // lo is excluded
/// assert!(b.contains(&[2.75, 2.74])); // hi is included
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FeatureBox {
    /// Column indices of the bounded features.
    pub features: Vec<usize>,
    /// Lower bounds (exclusive), one per feature of `features`.
    pub lo: Vec<f64>,
    /// Upper bounds (inclusive), one per feature of `features`.
    pub hi: Vec<f64>,
}

impl FeatureBox {
    /// True when the row `x` (all columns) is inside the box.
    ///
    /// ```
    /// use safety::boxes::FeatureBox;
    /// let b = FeatureBox { features: vec![1], lo: vec![0.0], hi: vec![1.0] };
    /// assert!(b.contains(&[9.0, 0.5]) && !b.contains(&[0.5, 1.5]));
    /// ```
    pub fn contains(&self, x: &[f64]) -> bool {
        self.features
            .iter()
            .zip(self.lo.iter().zip(&self.hi))
            .all(|(&j, (&lo, &hi))| lo < x[j] && x[j] <= hi)
    }
}

/// A box found by [`fit_box`] with its counts on the rows it was fitted on.
///
/// See [`fit_box`] for an example.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoxFit {
    /// The box.
    pub boxed: FeatureBox,
    /// Good-outcome (+1) training rows inside.
    pub tp: usize,
    /// Bad-outcome (-1) training rows inside.
    pub fp: usize,
    /// Training rows.
    pub n: usize,
    /// Bad rows the constraint allowed inside: floor(epsilon n).
    pub allowed_fp: usize,
}

/// The box with the most good-outcome rows inside subject to the training joint rate
/// #(bad and inside) / n <= `epsilon`, over the boxes whose sides are cuts of a quantile grid of the
/// training columns (the k/`grid` percentiles, k = 1..grid-1, numpy linear interpolation, or an
/// open side), one box per pair in `pairs`. Ties keep fewer bad rows, then the smaller number of
/// grid cells, then the first pair and the lowest cut indices. A side at the grid's end is left
/// open. `None` when no box has a good row inside within the constraint (the reason is the
/// caller's to report). `y` is ±1 (+1 = good outcome).
///
/// ```
/// use safety::boxes::fit_box;
/// // x0 in [0, 1): good iff 0.3 <= x0 < 0.7; x1 is noise.
/// let x: Vec<Vec<f64>> = (0..100).map(|i| vec![i as f64 / 100.0, (i * 37 % 100) as f64]).collect();
/// let y: Vec<i8> = x.iter().map(|r| if (0.3..0.7).contains(&r[0]) { 1 } else { -1 }).collect();
/// let fit = fit_box(&x, &y, &[(0, 1)], 0.0, 10).unwrap().unwrap();
/// assert_eq!((fit.tp, fit.fp, fit.allowed_fp), (40, 0, 0));
/// assert!(fit.boxed.contains(&[0.5, 50.0]) && !fit.boxed.contains(&[0.8, 50.0]));
/// ```
pub fn fit_box(
    x: &[Vec<f64>],
    y: &[i8],
    pairs: &[(usize, usize)],
    epsilon: f64,
    grid: usize,
) -> Result<Option<BoxFit>> {
    if !(0.0..1.0).contains(&epsilon) {
        return Err(Error::Parameter {
            name: "epsilon".into(),
            value: epsilon.to_string(),
            expected: "expected 0 <= epsilon < 1".into(),
        });
    }
    if !(2..=1000).contains(&grid) {
        return Err(Error::Parameter {
            name: "grid".into(),
            value: grid.to_string(),
            expected: "expected 2 to 1000 quantile steps".into(),
        });
    }
    let n = x.len();
    let allowed_fp = (epsilon * n as f64).floor() as usize;
    let mut best: Option<(Key, BoxFit)> = None;
    for (pair_index, &(a, b)) in pairs.iter().enumerate() {
        let (ca, cb) = (cuts(x, a, grid), cuts(x, b, grid));
        let counts = CellCounts::new(x, y, (a, &ca), (b, &cb));
        let (na, nb) = (ca.len() + 1, cb.len() + 1);
        for a0 in 0..na {
            for a1 in a0..na {
                for b0 in 0..nb {
                    for b1 in b0..nb {
                        if a0 == 0 && a1 == na - 1 && b0 == 0 && b1 == nb - 1 {
                            continue; // the whole space is no rule
                        }
                        let (tp, fp) = counts.sum(a0, a1, b0, b1);
                        if tp == 0 || fp > allowed_fp {
                            continue;
                        }
                        let cells = (a1 - a0 + 1) * (b1 - b0 + 1);
                        let key = Key {
                            tp,
                            fp,
                            cells,
                            order: (pair_index, a0, a1, b0, b1),
                        };
                        if best.as_ref().is_none_or(|(k, _)| key.better_than(k)) {
                            let side = |c: &[f64], i0: usize, i1: usize| {
                                let lo = if i0 == 0 {
                                    f64::NEG_INFINITY
                                } else {
                                    c[i0 - 1]
                                };
                                let hi = if i1 == c.len() { f64::INFINITY } else { c[i1] };
                                (lo, hi)
                            };
                            let (la, ha) = side(&ca, a0, a1);
                            let (lb, hb) = side(&cb, b0, b1);
                            let fit = BoxFit {
                                boxed: FeatureBox {
                                    features: vec![a, b],
                                    lo: vec![la, lb],
                                    hi: vec![ha, hb],
                                },
                                tp,
                                fp,
                                n,
                                allowed_fp,
                            };
                            best = Some((key, fit));
                        }
                    }
                }
            }
        }
    }
    Ok(best.map(|(_, f)| f))
}

struct Key {
    tp: usize,
    fp: usize,
    cells: usize,
    order: (usize, usize, usize, usize, usize),
}

impl Key {
    fn better_than(&self, o: &Key) -> bool {
        (
            self.tp,
            std::cmp::Reverse(self.fp),
            std::cmp::Reverse(self.cells),
        ) > (o.tp, std::cmp::Reverse(o.fp), std::cmp::Reverse(o.cells))
            || ((self.tp, self.fp, self.cells) == (o.tp, o.fp, o.cells) && self.order < o.order)
    }
}

/// The sorted unique k/grid percentiles (k = 1..grid-1) of column j.
fn cuts(x: &[Vec<f64>], j: usize, grid: usize) -> Vec<f64> {
    let mut col: Vec<f64> = x.iter().map(|r| r[j]).collect();
    col.sort_by(f64::total_cmp);
    if col.is_empty() {
        return Vec::new();
    }
    let mut c: Vec<f64> = (1..grid)
        .map(|k| percentile_sorted(&col, 100.0 * k as f64 / grid as f64))
        .collect();
    c.dedup();
    c
}

/// Bin of v for cuts c: the number of cuts strictly below v (bin k: c[k-1] < v <= c[k]).
fn bin(c: &[f64], v: f64) -> usize {
    c.partition_point(|&q| q < v)
}

/// Good and bad counts per grid cell, as 2-D prefix sums.
struct CellCounts {
    nb: usize,
    good: Vec<usize>,
    bad: Vec<usize>,
}

impl CellCounts {
    fn new(x: &[Vec<f64>], y: &[i8], a: (usize, &[f64]), b: (usize, &[f64])) -> Self {
        let (na, nb) = (a.1.len() + 1, b.1.len() + 1);
        // prefix[(i + 1) * (nb + 1) + (j + 1)] = count over cells (<= i, <= j).
        let w = nb + 1;
        let mut good = vec![0usize; (na + 1) * w];
        let mut bad = vec![0usize; (na + 1) * w];
        for (row, &label) in x.iter().zip(y) {
            let (i, j) = (bin(a.1, row[a.0]), bin(b.1, row[b.0]));
            let cell = (i + 1) * w + (j + 1);
            if label > 0 {
                good[cell] += 1;
            } else {
                bad[cell] += 1;
            }
        }
        for t in [&mut good, &mut bad] {
            for i in 1..=na {
                for j in 1..=nb {
                    t[i * w + j] += t[(i - 1) * w + j] + t[i * w + j - 1] - t[(i - 1) * w + j - 1];
                }
            }
        }
        CellCounts { nb, good, bad }
    }

    /// (good, bad) rows in cells a0..=a1 x b0..=b1.
    fn sum(&self, a0: usize, a1: usize, b0: usize, b1: usize) -> (usize, usize) {
        let w = self.nb + 1;
        let rect = |t: &[usize]| {
            t[(a1 + 1) * w + b1 + 1] + t[a0 * w + b0] - t[a0 * w + b1 + 1] - t[(a1 + 1) * w + b0]
        };
        (rect(&self.good), rect(&self.bad))
    }
}

/// The nested family B_t of a box grown by t per-feature units: B_t = {x : lo_k - t w_k < x_k <
/// hi_k + t w_k for every bounded side} (t < 0 shrinks it; open sides stay open). As a
/// [`ScoreModel`] its score is rho_bar(x) = -max over bounded sides of the signed excess (lo_k -
/// x_k) / w_k, (x_k - hi_k) / w_k, so the region {rho_bar > rho} is B_(-rho): PS or CP calibrate
/// rho, hence t, on the calibration part like any region. `unit` w_k is in feature units (e.g.
/// the training standard deviation).
///
/// ```
/// use safety::boxes::{FeatureBox, GrownBox};
/// use safety::ScoreModel;
/// let b = FeatureBox { features: vec![0], lo: vec![1.0], hi: vec![2.0] };
/// let family = GrownBox::new(b, vec![0.5]).unwrap();
/// assert_eq!(family.score(&[1.5]), 1.0); // 0.5 inside both sides: 1 unit
/// assert_eq!(family.score(&[3.0]), -2.0); // 1.0 above hi: 2 units outside
/// // rho = -1 (t = 1): the box grown by 0.5 on each side.
/// assert_eq!(family.bounds_at(-1.0).hi, vec![2.5]);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GrownBox {
    /// The box at t = 0.
    pub boxed: FeatureBox,
    /// The unit w_k of each bounded feature, in feature units (> 0).
    pub unit: Vec<f64>,
}

impl GrownBox {
    /// The family of `boxed` with units `unit` (one per feature, finite and > 0; at least one
    /// finite bound, else every score would be infinite).
    ///
    /// ```
    /// use safety::boxes::{FeatureBox, GrownBox};
    /// let open = FeatureBox { features: vec![0], lo: vec![f64::NEG_INFINITY], hi: vec![f64::INFINITY] };
    /// assert!(GrownBox::new(open, vec![1.0]).is_err());
    /// ```
    pub fn new(boxed: FeatureBox, unit: Vec<f64>) -> Result<Self> {
        if unit.len() != boxed.features.len() || unit.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
            return Err(Error::Parameter {
                name: "unit".into(),
                value: format!("{unit:?}"),
                expected: "expected one finite positive unit per box feature".into(),
            });
        }
        if !boxed.lo.iter().chain(&boxed.hi).any(|v| v.is_finite()) {
            return Err(Error::Parameter {
                name: "box".into(),
                value: "every side open".into(),
                expected: "expected at least one finite bound".into(),
            });
        }
        Ok(GrownBox { boxed, unit })
    }

    /// The box of the region {rho_bar > rho}: bounds moved out by t = -rho units (open on both
    /// sides: lo' < x < hi').
    ///
    /// ```
    /// use safety::boxes::{FeatureBox, GrownBox};
    /// let b = FeatureBox { features: vec![0], lo: vec![1.0], hi: vec![2.0] };
    /// let family = GrownBox::new(b, vec![0.5]).unwrap();
    /// let shrunk = family.bounds_at(0.4); // t = -0.4: 0.2 in from each side
    /// assert_eq!((shrunk.lo[0], shrunk.hi[0]), (1.2, 1.8));
    /// ```
    pub fn bounds_at(&self, rho: f64) -> FeatureBox {
        let t = -rho;
        let moved = |v: &[f64], sign: f64| -> Vec<f64> {
            v.iter()
                .zip(&self.unit)
                .map(|(b, w)| b + sign * t * w)
                .collect()
        };
        FeatureBox {
            features: self.boxed.features.clone(),
            lo: moved(&self.boxed.lo, -1.0),
            hi: moved(&self.boxed.hi, 1.0),
        }
    }
}

impl ScoreModel for GrownBox {
    fn score(&self, x: &[f64]) -> f64 {
        let mut excess = f64::NEG_INFINITY;
        for (k, &j) in self.boxed.features.iter().enumerate() {
            let w = self.unit[k];
            excess = excess
                .max((self.boxed.lo[k] - x[j]) / w)
                .max((x[j] - self.boxed.hi[k]) / w);
        }
        -excess
    }
}

/// Population standard deviation of column j (numpy `std`, ddof 0), the natural unit of a
/// [`GrownBox`]; 0 for fewer than two rows.
///
/// ```
/// let x = vec![vec![1.0], vec![3.0]];
/// assert_eq!(safety::boxes::column_std(&x, 0), 1.0);
/// ```
pub fn column_std(x: &[Vec<f64>], j: usize) -> f64 {
    if x.len() < 2 {
        return 0.0;
    }
    let n = x.len() as f64;
    let mean = x.iter().map(|r| r[j]).sum::<f64>() / n;
    (x.iter().map(|r| (r[j] - mean).powi(2)).sum::<f64>() / n).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    // Hand case, 8 rows on a 2x2 layout: the good rows sit at x0 in (0.5, 1]; 2 bad rows there.
    #[test]
    fn constraint_trades_good_rows_for_bad_ones() {
        let x: Vec<Vec<f64>> = (0..8)
            .map(|i| vec![if i < 4 { 0.25 } else { 0.75 }, i as f64])
            .collect();
        // rows 4..8 (x0 = 0.75): 4, 5 good, 6, 7 bad at x1 = 6, 7; rows 0..4 bad.
        let y = [-1, -1, -1, -1, 1, 1, -1, -1];
        // epsilon 0: only rows 4, 5 (x1 <= 5) can be kept.
        let f = fit_box(&x, &y, &[(0, 1)], 0.0, 8).unwrap().unwrap();
        assert_eq!((f.tp, f.fp), (2, 0));
        // epsilon 0.25 (2 of 8 bad allowed) keeps the same 2 good rows, without bad ones.
        let g = fit_box(&x, &y, &[(0, 1)], 0.25, 8).unwrap().unwrap();
        assert_eq!((g.tp, g.fp), (2, 0));
        // No good row at all: no box.
        assert!(fit_box(&x, &[-1; 8], &[(0, 1)], 0.5, 4).unwrap().is_none());
    }

    #[test]
    fn prefix_sums_count_every_rectangle() {
        let x: Vec<Vec<f64>> = (0..50)
            .map(|i| vec![(i * 7 % 50) as f64, (i * 13 % 50) as f64])
            .collect();
        let y: Vec<i8> = (0..50).map(|i| if i % 3 == 0 { 1 } else { -1 }).collect();
        let (ca, cb) = (cuts(&x, 0, 5), cuts(&x, 1, 5));
        let c = CellCounts::new(&x, &y, (0, &ca), (1, &cb));
        for a0 in 0..=ca.len() {
            for a1 in a0..=ca.len() {
                for b0 in 0..=cb.len() {
                    for b1 in b0..=cb.len() {
                        let inside = |r: &Vec<f64>| {
                            (a0..=a1).contains(&bin(&ca, r[0]))
                                && (b0..=b1).contains(&bin(&cb, r[1]))
                        };
                        let good = x
                            .iter()
                            .zip(&y)
                            .filter(|(r, l)| **l > 0 && inside(r))
                            .count();
                        let bad = x
                            .iter()
                            .zip(&y)
                            .filter(|(r, l)| **l < 0 && inside(r))
                            .count();
                        assert_eq!(c.sum(a0, a1, b0, b1), (good, bad));
                    }
                }
            }
        }
    }
}
