//! The fast, exact classifier of a safety region that Anchors queries millions of times.

use rules::anchors::Classifier;
use safety::KernelModel;

/// The region's classifier: sign(rho_bar(x) - rho_eps), with exactly the labels of
/// `safety::KernelModel::score` (same operations in the same order, `direct_score`). A tie is 0
/// in paper mode (numpy's sign), -1 otherwise (the region is open).
///
/// Speed: when it is provably safe, the label comes from `TaylorRbf`, a polynomial form of the
/// same kernel sum whose proven error bound (truncation and rounding) is at most `GUARD / 2`;
/// only when that score lies within `GUARD` of rho_eps is the direct sum computed. Labels are
/// therefore those of the direct sum.
///
/// ```
/// use pipeline::region_classifier::RegionClassifier;
/// use rules::anchors::Classifier;
/// use safety::KernelModel;
///
/// // rho_bar(x) = exp(-x^2): one support vector at 0, gamma 1, b 0. With rho = e^-1 the region
/// // {rho_bar > rho} is |x| < 1.
/// let model = KernelModel {
///     source: "hand".into(),
///     feature_names: vec!["x".into()],
///     gamma: 1.0,
///     b: 0.0,
///     scale: 1.0,
///     support: vec![vec![0.0]],
///     coef: vec![1.0],
/// };
/// let rho = (-1.0f64).exp();
/// let box_rows = [vec![-2.0], vec![2.0]];
/// let c = RegionClassifier::new(&model, rho, false, &box_rows);
/// let mut labels = Vec::new();
/// c.predict(&[0.0, 0.5, -0.99, 1.5, -2.0], 1, &mut labels);
/// assert_eq!(labels, [1, 1, 1, -1, -1]);
/// ```
pub struct RegionClassifier {
    sv: Vec<f64>,
    coef: Vec<f64>,
    gamma: f64,
    b: f64,
    scale: f64,
    rho: f64,
    tie: i8,
    fast: Option<TaylorRbf>,
}

/// Distance from rho_eps below which the exact direct sum decides the label (score units); the
/// polynomial's proven error bound is at most `GUARD / 2` (truncation at most `GUARD / 1000`,
/// the rest rounding).
const GUARD: f64 = 1e-8;

/// Highest Taylor degree tried. The paper's behaviour model (3 parameters, γ = 2 on
/// [0, 0.1] × [0, 1]², 4,000 support vectors) needs 21: 2,024 monomials, one multiply-add each
/// and a single exp, against 4,000 exps for the direct sum (its rounding bound, below, is then
/// 4.7e-9 against the 5e-9 allowed); the topological ones need 7.
const MAX_DEGREE: usize = 32;

impl RegionClassifier {
    /// The classifier of region {x : rho_bar(x) > rho} of `model`; `box_rows` (normally the
    /// training rows) bound where the fast form is used; `paper` makes a tie 0 instead of -1.
    ///
    /// ```
    /// use pipeline::region_classifier::RegionClassifier;
    /// use rules::anchors::Classifier;
    /// use safety::KernelModel;
    ///
    /// // rho_bar(x) = exp(-x^2): one support vector at 0, gamma 1, b 0. With rho = e^-1 the region
    /// // {rho_bar > rho} is |x| < 1.
    /// let model = KernelModel {
    ///     source: "hand".into(),
    ///     feature_names: vec!["x".into()],
    ///     gamma: 1.0,
    ///     b: 0.0,
    ///     scale: 1.0,
    ///     support: vec![vec![0.0]],
    ///     coef: vec![1.0],
    /// };
    /// let rho = (-1.0f64).exp();
    /// let box_rows = [vec![-2.0], vec![2.0]];
    /// // x = 1 lies on the border: rho_bar(1) = e^-1 = rho exactly, a tie.
    /// let mut labels = Vec::new();
    /// RegionClassifier::new(&model, rho, true, &box_rows).predict(&[1.0], 1, &mut labels);
    /// assert_eq!(labels, [0]); // paper mode: numpy's sign
    /// RegionClassifier::new(&model, rho, false, &box_rows).predict(&[1.0], 1, &mut labels);
    /// assert_eq!(labels, [-1]); // the region is open
    /// ```
    pub fn new(model: &KernelModel, rho: f64, paper: bool, box_rows: &[Vec<f64>]) -> Self {
        let sv: Vec<f64> = model.support.iter().flatten().copied().collect();
        let fast = TaylorRbf::build(model, box_rows, GUARD / 1000.0);
        RegionClassifier {
            sv,
            coef: model.coef.clone(),
            gamma: model.gamma,
            b: model.b,
            scale: model.scale,
            rho,
            tie: if paper { 0 } else { -1 },
            fast,
        }
    }

    /// The label of a score: +1 inside the region (score > rho), -1 outside, a tie 0 in paper mode.
    ///
    /// ```
    /// # use pipeline::region_classifier::RegionClassifier;
    /// # use rules::anchors::Classifier;
    /// # use safety::KernelModel;
    /// #
    /// # // rho_bar(x) = exp(-x^2): one support vector at 0, gamma 1, b 0. With rho = e^-1 the region
    /// # // {rho_bar > rho} is |x| < 1.
    /// # let model = KernelModel {
    /// #     source: "hand".into(),
    /// #     feature_names: vec!["x".into()],
    /// #     gamma: 1.0,
    /// #     b: 0.0,
    /// #     scale: 1.0,
    /// #     support: vec![vec![0.0]],
    /// #     coef: vec![1.0],
    /// # };
    /// # let rho = (-1.0f64).exp();
    /// # let box_rows = [vec![-2.0], vec![2.0]];
    /// let paper = RegionClassifier::new(&model, 0.5, true, &box_rows);
    /// let open = RegionClassifier::new(&model, 0.5, false, &box_rows);
    /// assert_eq!([0.7, 0.2, 0.5].map(|s| paper.label_of_score(s)), [1, -1, 0]);
    /// assert_eq!([0.7, 0.2, 0.5].map(|s| open.label_of_score(s)), [1, -1, -1]);
    /// ```
    pub fn label_of_score(&self, s: f64) -> i8 {
        if s > self.rho {
            1
        } else if s < self.rho {
            -1
        } else {
            self.tie
        }
    }

    fn direct_score(&self, x: &[f64]) -> f64 {
        let n = x.len();
        let mut sum = 0.0;
        for (sv, &c) in self.sv.chunks_exact(n).zip(&self.coef) {
            let d2: f64 = sv.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
            sum += c * (-self.gamma * d2).exp();
        }
        self.b + self.scale * sum
    }

    fn label(&self, x: &[f64], scratch: &mut Vec<f64>) -> i8 {
        if let Some(fast) = &self.fast
            && let Some(s) = fast.score(x, scratch)
            && (s - self.rho).abs() > GUARD
        {
            return if s > self.rho { 1 } else { -1 };
        }
        self.label_of_score(self.direct_score(x))
    }
}

impl Classifier for RegionClassifier {
    fn predict(&self, rows: &[f64], n_features: usize, out: &mut Vec<i8>) {
        out.clear();
        let mut scratch = Vec::new();
        out.extend(
            rows.chunks_exact(n_features)
                .map(|x| self.label(x, &mut scratch)),
        );
    }
}

/// The RBF expansion b + scale Σ_i c_i exp(-γ|x - s_i|²) rewritten around a centre μ (x' = x - μ,
/// s' = s - μ) as b + scale exp(-γ|x'|²) Σ_α C_α x'^α, the Taylor series of exp(2γ x'·s') truncated
/// at degree K (C_α = (2γ)^|α| / α! Σ_i c_i exp(-γ|s'|²) s'^α). Valid only for x inside the box it
/// was built for (the training rows' bounding box: every perturbation sample's values come from
/// training rows); there the truncation error is at most `tol` and truncation plus rounding at
/// most `GUARD / 2` (both checked when building).
struct TaylorRbf {
    centre: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    gamma: f64,
    b: f64,
    scale: f64,
    /// Monomials in generation order: (parent monomial, variable multiplied in).
    parents: Vec<(u32, u8)>,
    coef: Vec<f64>,
}

impl TaylorRbf {
    fn build(model: &KernelModel, box_rows: &[Vec<f64>], tol: f64) -> Option<TaylorRbf> {
        let d = model.feature_names.len();
        if d == 0 || box_rows.is_empty() || model.support.is_empty() {
            return None;
        }
        let mut lo = vec![f64::INFINITY; d];
        let mut hi = vec![f64::NEG_INFINITY; d];
        for r in box_rows {
            for j in 0..d {
                lo[j] = lo[j].min(r[j]);
                hi[j] = hi[j].max(r[j]);
            }
        }
        let centre: Vec<f64> = (0..d).map(|j| 0.5 * (lo[j] + hi[j])).collect();
        let half: Vec<f64> = (0..d).map(|j| 0.5 * (hi[j] - lo[j])).collect();
        let shifted: Vec<Vec<f64>> = model
            .support
            .iter()
            .map(|s| s.iter().zip(&centre).map(|(a, m)| a - m).collect())
            .collect();
        let smax: Vec<f64> = (0..d)
            .map(|j| shifted.iter().map(|s| s[j].abs()).fold(0.0, f64::max))
            .collect();
        let bound = 2.0 * model.gamma * (0..d).map(|j| half[j] * smax[j]).sum::<f64>();
        let weights: Vec<f64> = shifted
            .iter()
            .zip(&model.coef)
            .map(|(s, c)| c * (-model.gamma * s.iter().map(|v| v * v).sum::<f64>()).exp())
            .collect();
        let total: f64 = model.scale.abs() * weights.iter().map(|w| w.abs()).sum::<f64>();
        // Remainder of the exponential series after degree k: ≤ B^(k+1)/(k+1)! e^B.
        let growth = bound.exp();
        let mut k = 0usize;
        let mut term = bound;
        loop {
            if total * term * growth <= tol {
                break;
            }
            k += 1;
            term *= bound / (k + 1) as f64;
            if k > MAX_DEGREE {
                return None;
            }
        }
        // Monomials of degree ≤ k with variables in non-decreasing order.
        let mut parents: Vec<(u32, u8)> = vec![(0, 0)];
        let mut last: Vec<(u8, u32)> = vec![(0, 0)];
        let mut fact: Vec<f64> = vec![1.0];
        let mut degree_start = 0usize;
        for deg in 1..=k {
            let prev_end = parents.len();
            for m in degree_start..prev_end {
                let (lv, le) = last[m];
                let from = if deg == 1 { 0 } else { lv as usize };
                for j in from..d {
                    let e = if deg > 1 && j == lv as usize {
                        le + 1
                    } else {
                        1
                    };
                    parents.push((m as u32, j as u8));
                    last.push((j as u8, e));
                    fact.push(fact[m] * e as f64);
                }
            }
            degree_start = prev_end;
            if parents.len() > 20_000 {
                return None;
            }
        }
        let n = parents.len();
        // Rounding, to first order in ε (Higham's γ_m = mε): every term of the polynomial and of
        // the direct sum is at most `total · e^B` in magnitude summed over all of them
        // (Σ_α |C_α x'^α| ≤ scale Σ_i |w_i| e^(2γ|x'·s'_i|)); a coefficient sums n_sv products
        // of at most k + 2 factors, the evaluation n products of at most k + 1 factors, the
        // direct sum n_sv terms, each an exp (≤ 1 ulp) of an exponent γ d² whose d terms carry
        // relative error (d + 2)ε, i.e. an absolute error γ d² (d + 2)ε ≤ γ diam² (d + 2)ε in it.
        // Together with the truncation this stays below GUARD / 2, so a fast score farther than
        // GUARD from rho has the direct sum's sign.
        let diam2: f64 = (0..d).map(|j| (hi[j] - lo[j]).powi(2)).sum::<f64>()
            + (0..d).map(|j| (2.0 * smax[j]).powi(2)).sum::<f64>();
        let factor =
            (2 * model.support.len() + n + 2 * k + 8) as f64 + model.gamma * diam2 * (d + 2) as f64;
        if factor * f64::EPSILON * total * growth + tol > GUARD / 2.0 {
            return None;
        }
        let mut acc = vec![0.0; n];
        let mut val = vec![0.0; n];
        for (s, w) in shifted.iter().zip(&weights) {
            val[0] = 1.0;
            acc[0] += w;
            for m in 1..n {
                let (p, j) = parents[m];
                val[m] = val[p as usize] * s[j as usize];
                acc[m] += w * val[m];
            }
        }
        let two_gamma = 2.0 * model.gamma;
        let mut pow = vec![1.0; n];
        for m in 1..n {
            pow[m] = pow[parents[m].0 as usize] * two_gamma;
        }
        let coef = (0..n).map(|m| acc[m] * pow[m] / fact[m]).collect();
        Some(TaylorRbf {
            centre,
            lo,
            hi,
            gamma: model.gamma,
            b: model.b,
            scale: model.scale,
            parents,
            coef,
        })
    }

    /// The score, or None when `x` lies outside the box the bound was proven for.
    fn score(&self, x: &[f64], val: &mut Vec<f64>) -> Option<f64> {
        if x.iter()
            .enumerate()
            .any(|(j, &v)| !(v >= self.lo[j] && v <= self.hi[j]))
        {
            return None;
        }
        // `val` holds the shifted point, then the monomials (no allocation per sample)
        let d = x.len();
        let n = self.parents.len();
        val.clear();
        val.extend(x.iter().zip(&self.centre).map(|(a, m)| a - m));
        let mut norm = 0.0;
        for v in &val[..d] {
            norm += v * v;
        }
        val.resize(d + n, 0.0);
        let (xs, mono) = val.split_at_mut(d);
        mono[0] = 1.0;
        let mut sum = self.coef[0];
        for m in 1..n {
            let (p, j) = self.parents[m];
            let v = mono[p as usize] * xs[j as usize];
            mono[m] = v;
            sum += self.coef[m] * v;
        }
        Some(self.b + self.scale * (-self.gamma * norm).exp() * sum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The polynomial form against the direct kernel sum on the paper's exported models (their
    // dual solutions) at the 1000 test rows and at 2000 rows mixing training values per feature
    // (what perturbation samples look like): the difference stays below the guard's proven bound
    // and every label equals the direct sum's. `columns`: the model's inputs in test.csv.
    fn taylor_form_matches_the_direct_sum(experiment: &str, columns: std::ops::Range<usize>) {
        let params = testkit::reference(&format!(
            "paper-data/svm_models/{experiment}_svm_params.json"
        ));
        let model = safety::load_paper_model(&params).unwrap();
        let train = model.support.clone();
        let d = columns.len();
        let c = RegionClassifier::new(&model, 0.4234, true, &train);
        let fast = c.fast.as_ref().expect("the bound holds on this model");
        let mut scratch = Vec::new();
        let mut rows: Vec<Vec<f64>> = Vec::new();
        let test = std::fs::read_to_string(testkit::reference(&format!(
            "paper-data/repo_csv/{experiment}/test.csv"
        )))
        .unwrap();
        for line in test.lines().skip(1) {
            let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
            rows.push(v[columns.clone()].to_vec());
        }
        for i in 0..2000usize {
            rows.push(
                (0..d)
                    .map(|j| train[(i * 7 + j * 1013) % train.len()][j])
                    .collect(),
            );
        }
        let mut checked = 0;
        for x in &rows {
            let direct = c.direct_score(x);
            if let Some(s) = fast.score(x, &mut scratch) {
                assert!((s - direct).abs() < GUARD / 100.0, "{s} vs {direct}");
                checked += 1;
            }
            assert_eq!(c.label(x, &mut scratch), c.label_of_score(direct));
        }
        assert!(checked >= 2000, "fast path used for {checked} rows");
    }

    #[test]
    fn taylor_form_matches_the_direct_sum_topological() {
        taylor_form_matches_the_direct_sum("ExpTopologicalCollision", 3..7);
    }

    #[test]
    fn taylor_form_matches_the_direct_sum_behaviour() {
        taylor_form_matches_the_direct_sum("ExpBehaviorCollision", 0..3);
    }
}
