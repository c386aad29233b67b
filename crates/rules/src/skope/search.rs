//! The paper's hyper-parameter search: scikit-learn's `RandomizedSearchCV(n_iter=10, cv=5,
//! scoring="f1", random_state=25)` over a grid of (n_estimators, max_depth_duplication,
//! precision_min). SkopeRules is no scikit-learn classifier, so `cv=5` is an unshuffled `KFold(5)`.
//! The best configuration (largest mean fold F1, first on ties) is refitted on all rows.

use super::bank::TreeBank;
use super::error::SkopeError;
use super::matrix::Matrix;
use super::model::SkopeRules;
use super::numpy_rng::{NumpyRandomState, sample_without_replacement};
use super::params::SkopeParams;
use crate::algebra::Rows;
use rayon::prelude::*;
use serde::Serialize;

/// Values tried for each searched parameter (a scikit-learn grid of lists).
///
/// ```
/// use rules::skope::{SearchSpace, sample_configs};
/// let space = SearchSpace {
///     n_estimators: vec![10, 50],
///     max_depth_duplication: vec![None],
///     precision_min: vec![0.5, 0.9],
/// };
/// // 2 * 1 * 2 = 4 entries; asking for more gives each once.
/// assert_eq!(sample_configs(&space, 10, 25).len(), 4);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SearchSpace {
    /// Values of [`SkopeParams::n_estimators`].
    pub n_estimators: Vec<usize>,
    /// Values of [`SkopeParams::max_depth_duplication`].
    pub max_depth_duplication: Vec<Option<usize>>,
    /// Values of [`SkopeParams::precision_min`].
    pub precision_min: Vec<f64>,
}

impl SearchSpace {
    /// The paper's grid: {10, 50, 100} × {2, 3, 5, 7} × {0.5, …, 0.9}.
    ///
    /// ```
    /// use rules::skope::{SearchSpace, sample_configs};
    /// let space = SearchSpace::paper();
    /// assert_eq!(space.n_estimators, [10, 50, 100]);
    /// assert_eq!(space.precision_min, [0.5, 0.6, 0.7, 0.8, 0.9]);
    /// // 3 * 4 * 5 = 60 entries in all.
    /// assert_eq!(sample_configs(&space, 100, 25).len(), 60);
    /// ```
    pub fn paper() -> Self {
        SearchSpace {
            n_estimators: vec![10, 50, 100],
            max_depth_duplication: vec![Some(2), Some(3), Some(5), Some(7)],
            precision_min: vec![0.5, 0.6, 0.7, 0.8, 0.9],
        }
    }

    fn size(&self) -> usize {
        self.n_estimators.len() * self.max_depth_duplication.len() * self.precision_min.len()
    }

    /// Entry `i` of scikit-learn's `ParameterGrid` (keys sorted by name, last key cycling fastest).
    fn get(&self, i: usize) -> Config {
        let np = self.precision_min.len();
        let ne = self.n_estimators.len();
        Config {
            precision_min: self.precision_min[i % np],
            n_estimators: self.n_estimators[(i / np) % ne],
            max_depth_duplication: self.max_depth_duplication[i / (np * ne)],
        }
    }
}

/// One searched configuration.
///
/// ```
/// use rules::skope::{Config, SearchSpace, sample_configs};
/// let space = SearchSpace {
///     n_estimators: vec![10],
///     max_depth_duplication: vec![Some(2)],
///     precision_min: vec![0.7],
/// };
/// let only = Config {
///     n_estimators: 10,
///     max_depth_duplication: Some(2),
///     precision_min: 0.7,
/// };
/// assert_eq!(sample_configs(&space, 1, 0), [only]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Config {
    /// See [`SkopeParams::n_estimators`].
    pub n_estimators: usize,
    /// See [`SkopeParams::max_depth_duplication`].
    pub max_depth_duplication: Option<usize>,
    /// See [`SkopeParams::precision_min`].
    pub precision_min: f64,
}

impl Config {
    fn apply(&self, base: &SkopeParams) -> SkopeParams {
        SkopeParams {
            n_estimators: self.n_estimators,
            max_depth_duplication: self.max_depth_duplication,
            precision_min: self.precision_min,
            ..base.clone()
        }
    }
}

/// Search settings; `Default` is the paper's.
///
/// ```
/// use rules::skope::{SearchParams, SearchSpace};
/// let p = SearchParams::default();
/// assert_eq!((p.n_iter, p.folds, p.search_seed), (10, 5, 25));
/// assert_eq!(p.space, SearchSpace::paper());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SearchParams {
    /// Everything not searched (seed 12, max_depth 3, …).
    pub base: SkopeParams,
    /// The grid sampled.
    pub space: SearchSpace,
    /// Configurations drawn (capped at the grid size).
    pub n_iter: usize,
    /// Unshuffled K-fold folds (≥ 2, ≤ the number of rows).
    pub folds: usize,
    /// `random_state` of the parameter sampler.
    pub search_seed: u32,
}

impl Default for SearchParams {
    fn default() -> Self {
        SearchParams {
            base: SkopeParams::default(),
            space: SearchSpace::paper(),
            n_iter: 10,
            folds: 5,
            search_seed: 25,
        }
    }
}

/// Result of a search: the sampled configurations with their mean fold F1 (NaN when a fold could
/// not be fitted), the chosen one and the refitted model.
///
/// ```
/// # use rules::skope::{SearchParams, SearchSpace, SkopeParams, search};
/// # let names = vec!["x".to_string()];
/// # let rows: Vec<Vec<f64>> = (0..30).map(|i| vec![i as f64]).collect();
/// # let y: Vec<bool> = (0..30).map(|i| i >= 10).collect();
/// # let space = SearchSpace {
/// #     n_estimators: vec![5],
/// #     max_depth_duplication: vec![None, Some(2)],
/// #     precision_min: vec![0.5, 0.9],
/// # };
/// # let params = SearchParams {
/// #     base: SkopeParams::default(),
/// #     space,
/// #     n_iter: 4,
/// #     folds: 3,
/// #     search_seed: 25,
/// # };
/// // The data of `search`'s example.
/// let result = search(&rows, &y, &names, &params).unwrap();
/// assert_eq!(result.cv_mean_f1.len(), result.configs.len());
/// // The refitted model uses the chosen configuration.
/// let best = result.configs[result.best];
/// assert!(result.model.rules.iter().all(|r| r.precision >= best.precision_min));
/// ```
#[derive(Debug, Clone, Serialize)]
pub struct SearchResult {
    /// The sampled configurations, in sampling order.
    pub configs: Vec<Config>,
    /// Mean test-fold F1 of each configuration (positive = the target class; NaN if a fold's
    /// training part had one class only).
    pub cv_mean_f1: Vec<f64>,
    /// Index of the chosen configuration in `configs`.
    pub best: usize,
    /// The chosen configuration refitted on all rows.
    pub model: SkopeRules,
}

/// scikit-learn's `ParameterSampler` on a grid of lists: `n_iter` distinct grid entries drawn
/// with `sample_without_replacement(grid size, n_iter, RandomState(seed))`.
///
/// ```
/// use rules::skope::{SearchSpace, sample_configs};
/// let space = SearchSpace {
///     n_estimators: vec![10, 50],
///     max_depth_duplication: vec![Some(2)],
///     precision_min: vec![0.5, 0.9],
/// };
/// // Drawing all 4 entries is the identity sample, so the grid order shows: keys sorted by name
/// // (max_depth_duplication, n_estimators, precision_min), the last cycling fastest.
/// let configs = sample_configs(&space, 4, 25);
/// let order: Vec<(usize, f64)> = configs
///     .iter()
///     .map(|c| (c.n_estimators, c.precision_min))
///     .collect();
/// assert_eq!(order, [(10, 0.5), (10, 0.9), (50, 0.5), (50, 0.9)]);
/// ```
pub fn sample_configs(space: &SearchSpace, n_iter: usize, seed: u32) -> Vec<Config> {
    let size = space.size();
    let mut rs = NumpyRandomState::new(seed);
    sample_without_replacement(&mut rs, size, n_iter.min(size))
        .into_iter()
        .map(|i| space.get(i))
        .collect()
}

/// Unshuffled K-fold test ranges (the first n mod k folds get one extra row).
///
/// ```
/// use rules::skope::kfold;
/// // 10 rows in 3 folds: 10 mod 3 = 1, so the first fold gets 4 rows.
/// assert_eq!(kfold(10, 3), [0..4, 4..7, 7..10]);
/// ```
pub fn kfold(n: usize, k: usize) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::with_capacity(k);
    let mut start = 0;
    for f in 0..k {
        let size = n / k + usize::from(f < n % k);
        out.push(start..start + size);
        start += size;
    }
    out
}

/// scikit-learn's binary `f1_score` (2PR/(P+R), 0 when there is no true positive).
fn f1(pred: &[bool], truth: &[bool]) -> f64 {
    let (mut tp, mut fp, mut fn_) = (0usize, 0usize, 0usize);
    for (&p, &t) in pred.iter().zip(truth) {
        match (p, t) {
            (true, true) => tp += 1,
            (true, false) => fp += 1,
            (false, true) => fn_ += 1,
            _ => {}
        }
    }
    let precision = if tp + fp == 0 {
        0.0
    } else {
        tp as f64 / (tp + fp) as f64
    };
    let recall = if tp + fn_ == 0 {
        0.0
    } else {
        tp as f64 / (tp + fn_) as f64
    };
    let denom = precision + recall;
    if denom.abs() <= 1e-8 || tp + fp + tp + fn_ == 0 {
        0.0
    } else {
        2.0 * precision * recall / denom
    }
}

/// Runs the search on rows `x` with target flags `y` and refits the best configuration.
///
/// ```
/// use rules::skope::{SearchParams, SearchSpace, SkopeParams, search};
/// // x = 0..29, target x >= 10; a 2 x 2 grid (searched in full) and 3 folds keep it small.
/// let names = vec!["x".to_string()];
/// let rows: Vec<Vec<f64>> = (0..30).map(|i| vec![i as f64]).collect();
/// let y: Vec<bool> = (0..30).map(|i| i >= 10).collect();
/// let space = SearchSpace {
///     n_estimators: vec![5],
///     max_depth_duplication: vec![None, Some(2)],
///     precision_min: vec![0.5, 0.9],
/// };
/// let params = SearchParams {
///     base: SkopeParams::default(),
///     space,
///     n_iter: 4,
///     folds: 3,
///     search_seed: 25,
/// };
/// let result = search(&rows, &y, &names, &params).unwrap();
/// assert_eq!(result.configs.len(), 4);
/// // The chosen configuration has the largest mean fold F1.
/// let best = result.cv_mean_f1[result.best];
/// assert!(result.cv_mean_f1.iter().all(|&f| f.is_nan() || f <= best));
/// assert!(search(&rows, &y, &names, &SearchParams { folds: 1, ..params }).is_err()); // >= 2 folds
/// ```
pub fn search<R: Rows + ?Sized>(
    x: &R,
    y: &[bool],
    feature_names: &[String],
    params: &SearchParams,
) -> Result<SearchResult, SkopeError> {
    let m = Matrix::new(x, feature_names)?;
    if y.len() != m.n_rows {
        return Err(SkopeError::LengthMismatch {
            rows: m.n_rows,
            labels: y.len(),
        });
    }
    if params.folds < 2 || params.folds > m.n_rows {
        return Err(SkopeError::Param(format!(
            "{} folds for {} rows",
            params.folds, m.n_rows
        )));
    }
    let configs = sample_configs(&params.space, params.n_iter, params.search_seed);
    if configs.is_empty() {
        return Err(SkopeError::Param("empty search space".into()));
    }
    let max_trees = configs.iter().map(|c| c.n_estimators).max().unwrap_or(0);
    let folds = kfold(m.n_rows, params.folds);
    let fold_scores: Vec<Vec<f64>> = folds
        .par_iter()
        .map(|test| -> Result<Vec<f64>, SkopeError> {
            let train: Vec<usize> = (0..m.n_rows).filter(|i| !test.contains(i)).collect();
            let tx = m.subset(&train);
            let ty: Vec<bool> = train.iter().map(|&i| y[i]).collect();
            let positives = ty.iter().filter(|&&b| b).count();
            if positives == 0 || positives == ty.len() {
                return Ok(vec![f64::NAN; configs.len()]);
            }
            let bank_params = SkopeParams {
                n_estimators: max_trees,
                ..params.base.clone()
            };
            let bank = TreeBank::build(&tx, &ty, feature_names, &bank_params)?;
            let test_rows: Vec<&[f64]> = test.clone().map(|i| m.row(i)).collect();
            let truth: Vec<bool> = test.clone().map(|i| y[i]).collect();
            Ok(configs
                .iter()
                .map(|c| {
                    let model = SkopeRules::from_bank(&bank, &c.apply(&params.base), feature_names);
                    let set = model.rule_set();
                    let pred: Vec<bool> = test_rows.iter().map(|r| set.fires(r)).collect();
                    f1(&pred, &truth)
                })
                .collect())
        })
        .collect::<Result<_, _>>()?;
    let cv_mean_f1: Vec<f64> = (0..configs.len())
        .map(|c| {
            let mut s = 0.0;
            for f in &fold_scores {
                s += f[c];
            }
            s / fold_scores.len() as f64
        })
        .collect();
    let mut best = 0;
    for (i, &v) in cv_mean_f1.iter().enumerate() {
        if !v.is_nan() && (cv_mean_f1[best].is_nan() || v > cv_mean_f1[best]) {
            best = i;
        }
    }
    let model = SkopeRules::fit_matrix(&m, y, feature_names, &configs[best].apply(&params.base))?;
    Ok(SearchResult {
        configs,
        cv_mean_f1,
        best,
        model,
    })
}
