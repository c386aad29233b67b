//! The two choices the search makes on its own runs: where to simulate next (the candidates
//! whose side of the level set is least certain) and which box to propose (the largest whose
//! predicted average rate clears the required level).

use super::space::UnitBox;
use super::surrogate::Surrogate;

/// Picks `k` of `candidates` (normalised points) to simulate next: each pick is the candidate
/// with the smallest |p - level| / sd (the surrogate is least sure on which side of `level` it
/// lies), after which the picked point counts as one more run near the others (its kernel
/// weight is added to their `n_eff` at an unchanged p), so a batch spreads along the level set
/// instead of piling up. Ties keep the first candidate.
///
/// ```
/// use pipeline::design::{Surrogate, search::select_batch};
/// let pts: Vec<Vec<f64>> = (0..40).map(|i| vec![(i as f64 + 0.5) / 40.0]).collect();
/// let y: Vec<bool> = pts.iter().map(|p| p[0] < 0.5).collect();
/// let s = Surrogate::fit(&pts, &y);
/// let cands: Vec<Vec<f64>> = (0..101).map(|i| vec![i as f64 / 100.0]).collect();
/// let picked = select_batch(&s, &cands, 0.9, 3);
/// // The first near the 0.9 level, just below x = 0.5; then the batch spreads out (to the edges,
/// // where few runs are near).
/// assert!((0.3..0.55).contains(&cands[picked[0]][0]), "{picked:?}");
/// assert!(picked[0] != picked[1] && picked[1] != picked[2] && picked[0] != picked[2]);
/// ```
pub fn select_batch(s: &Surrogate, candidates: &[Vec<f64>], level: f64, k: usize) -> Vec<usize> {
    let est = s.at_all(candidates);
    let mut extra = vec![0.0; candidates.len()];
    let mut taken = vec![false; candidates.len()];
    let mut picked = Vec::with_capacity(k);
    for _ in 0..k.min(candidates.len()) {
        let mut best: Option<(usize, f64)> = None;
        for (i, e) in est.iter().enumerate() {
            if taken[i] {
                continue;
            }
            let z = (e.p - level).abs() / e.sd_with(extra[i]);
            if best.is_none_or(|(_, b)| z < b) {
                best = Some((i, z));
            }
        }
        let Some((i, _)) = best else { break };
        taken[i] = true;
        picked.push(i);
        for (c, x) in candidates.iter().enumerate() {
            extra[c] += s.weight(x, &candidates[i]);
        }
    }
    picked
}

/// What the verification needs to pass: at least `k_min` successes among `runs` fresh runs (the
/// smallest count whose Clopper-Pearson bound reaches the level).
///
/// ```
/// use pipeline::design::search::Verifier;
/// let v = Verifier::new(400, 0.99, 0.9).unwrap();
/// // scipy 1.15: beta.ppf(0.01, 374, 27) = 0.90051, beta.ppf(0.01, 373, 28) = 0.89754: 374 of 400
/// // is the least that passes.
/// assert_eq!(v.k_min, 374);
/// assert!(v.pass_probability(0.97) > 0.99 && v.pass_probability(0.89) < 0.01);
/// assert!((v.pass_probability(0.935) - 0.5).abs() < 0.1);
/// assert!(Verifier::new(40, 0.99, 0.9).is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verifier {
    /// Verification runs.
    pub runs: usize,
    /// Fewest successes that pass.
    pub k_min: usize,
}

impl Verifier {
    /// The verification of `runs` runs at `confidence` against `level`; `None` when even all
    /// successes would not pass.
    pub fn new(runs: usize, confidence: f64, level: f64) -> Option<Verifier> {
        if runs == 0 || rules::anchors::clopper_pearson_lower(runs, runs, confidence) < level {
            return None;
        }
        // The bound grows with the count: bisect for the first passing one.
        let (mut lo, mut hi) = (0, runs);
        while lo < hi {
            let mid = (lo + hi) / 2;
            if rules::anchors::clopper_pearson_lower(mid, runs, confidence) >= level {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        Some(Verifier { runs, k_min: lo })
    }

    /// P(at least `k_min` of `runs` succeed) when each does with probability `p` (normal
    /// approximation with continuity correction: it is evaluated for millions of boxes, where an
    /// exact binomial tail would cost a regularised incomplete beta each).
    pub fn pass_probability(&self, p: f64) -> f64 {
        let n = self.runs as f64;
        let sd = (n * p * (1.0 - p)).sqrt();
        if sd == 0.0 {
            return if p * n >= self.k_min as f64 { 1.0 } else { 0.0 };
        }
        let z = (n * p - self.k_min as f64 + 0.5) / sd;
        0.5 * statrs::function::erf::erfc(-z / std::f64::consts::SQRT_2)
    }
}

/// A box of grid cells and the surrogate's average over it.
#[derive(Debug, Clone, PartialEq)]
pub struct GridBox {
    /// The box, normalised.
    pub unit: UnitBox,
    /// Mean of the surrogate's P(target) over the box's cell centres (= its average under
    /// uniform sampling, to the grid's resolution).
    pub predicted_rate: f64,
    /// The verification's pass probability at `predicted_rate`.
    pub pass_probability: f64,
}

/// The box proposed from the surrogate: over all boxes whose edges lie on a grid of `g` cells
/// per parameter, the one of largest expected verified volume, volume x P(the verification
/// passes | the predicted average rate) (ties: the higher rate, then the first in enumeration
/// order). Where no box can pass, that is the box of highest predicted rate.
///
/// ```
/// use pipeline::design::{Surrogate, search::{Verifier, best_box}};
/// let pts: Vec<Vec<f64>> = (0..200).map(|i| vec![(i as f64 + 0.5) / 200.0]).collect();
/// let y: Vec<bool> = pts.iter().map(|p| p[0] < 0.5).collect();
/// let v = Verifier::new(200, 0.99, 0.9).unwrap();
/// let b = best_box(&Surrogate::fit(&pts, &y), 1, 20, &v);
/// assert!(b.pass_probability > 0.5 && b.unit.lo == [0.0] && (0.35..=0.5).contains(&b.unit.hi[0]), "{b:?}");
/// ```
pub fn best_box(s: &Surrogate, d: usize, g: usize, verifier: &Verifier) -> GridBox {
    let size = |k: usize| if k < d { g } else { 1 };
    let (n0, n1, n2) = (size(0), size(1), size(2));
    let centres: Vec<Vec<f64>> = (0..n0 * n1 * n2)
        .map(|c| {
            let idx = [c / (n1 * n2), (c / n2) % n1, c % n2];
            (0..d).map(|k| (idx[k] as f64 + 0.5) / g as f64).collect()
        })
        .collect();
    let p: Vec<f64> = s.at_all(&centres).iter().map(|e| e.p).collect();
    // Summed-volume table with a zero border: sum over cells [0, i) x [0, j) x [0, l).
    let (m0, m1, m2) = (n0 + 1, n1 + 1, n2 + 1);
    let at = |i: usize, j: usize, l: usize| (i * m1 + j) * m2 + l;
    let mut sum = vec![0.0; m0 * m1 * m2];
    for i in 1..m0 {
        for j in 1..m1 {
            for l in 1..m2 {
                sum[at(i, j, l)] = p[((i - 1) * n1 + (j - 1)) * n2 + (l - 1)]
                    + sum[at(i - 1, j, l)]
                    + sum[at(i, j - 1, l)]
                    + sum[at(i, j, l - 1)]
                    - sum[at(i - 1, j - 1, l)]
                    - sum[at(i - 1, j, l - 1)]
                    - sum[at(i, j - 1, l - 1)]
                    + sum[at(i - 1, j - 1, l - 1)];
            }
        }
    }
    let boxsum = |a: [usize; 3], b: [usize; 3]| {
        sum[at(b[0], b[1], b[2])]
            - sum[at(a[0], b[1], b[2])]
            - sum[at(b[0], a[1], b[2])]
            - sum[at(b[0], b[1], a[2])]
            + sum[at(a[0], a[1], b[2])]
            + sum[at(a[0], b[1], a[2])]
            + sum[at(b[0], a[1], a[2])]
            - sum[at(a[0], a[1], a[2])]
    };
    // (expected verified cells, mean, a, b) of the best box so far.
    let mut best: Option<(f64, f64, [usize; 3], [usize; 3])> = None;
    for a0 in 0..n0 {
        for b0 in a0 + 1..=n0 {
            for a1 in 0..n1 {
                for b1 in a1 + 1..=n1 {
                    for a2 in 0..n2 {
                        for b2 in a2 + 1..=n2 {
                            let (a, b) = ([a0, a1, a2], [b0, b1, b2]);
                            let cells = (b0 - a0) * (b1 - a1) * (b2 - a2);
                            let mean = boxsum(a, b) / cells as f64;
                            let value = cells as f64 * verifier.pass_probability(mean);
                            if best.is_none_or(|(v, m, _, _)| value > v || (value == v && mean > m))
                            {
                                best = Some((value, mean, a, b));
                            }
                        }
                    }
                }
            }
        }
    }
    let (_, mean, a, b) = best.unwrap_or((0.0, 0.5, [0; 3], [1; 3]));
    GridBox {
        unit: UnitBox {
            lo: (0..d).map(|k| a[k] as f64 / g as f64).collect(),
            hi: (0..d).map(|k| b[k] as f64 / g as f64).collect(),
        },
        predicted_rate: mean,
        pass_probability: verifier.pass_probability(mean),
    }
}
