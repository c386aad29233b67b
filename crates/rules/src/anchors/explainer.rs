//! The public explainer: fit on training data, explain points of any classifier.

use super::beam::Search;
use super::cache::LabelCache;
use super::classifier::Classifier;
use super::config::AnchorConfig;
use super::discretizer::{Discretization, Discretizer};
use super::error::AnchorError;
use super::predicates::{Predicate, instance_predicates};
use super::rng::{point_rng, validation_rng};
use super::sampler::TrainPool;
use super::validate::Validation;
use crate::algebra::{Condition, Op, Rule};
use rayon::prelude::*;
use serde::Serialize;
use std::sync::{Arc, Mutex};

/// Anchors for tabular data on a training set (the sampling distribution and, per grid of
/// [`AnchorConfig::discretization`], the cuts). Explanations are a pure function of (training data,
/// classifier, point, config, seed, point index).
///
/// ```
/// use rules::anchors::{AnchorConfig, AnchorExplainer, Discretization};
///
/// // 40 training rows: x = 0, 0.025, ..., 0.975 and an irrelevant feature.
/// let names = vec!["x".to_string(), "noise".to_string()];
/// let train: Vec<f64> = (0..40).flat_map(|i| [i as f64 / 40.0, ((i * 7) % 10) as f64]).collect();
/// let explainer = AnchorExplainer::new(names, &train).unwrap();
/// // Quartiles of x (numpy linear percentiles): the candidate thresholds of anchor-exp.
/// let quartiles = explainer.discretizer(Discretization::Quartiles).unwrap();
/// assert_eq!(quartiles.cuts(0), [0.24375, 0.4875, 0.73125]);
///
/// // The black box: +1 (good outcome) iff x >= 0.5.
/// let model = |row: &[f64]| if row[0] >= 0.5 { 1i8 } else { -1 };
/// let config = AnchorConfig { discretization: Discretization::Quartiles, ..AnchorConfig::default() };
/// let e = explainer.explain(&[0.9, 3.0], &model, &config, 7, 0).unwrap();
/// assert_eq!(e.label, 1);
/// // Every training row above the median of x is labelled +1, so that bound alone is an anchor,
/// // and 2000 fresh samples confirm it (lower bound of the precision >= 0.95).
/// assert_eq!(e.rule.to_string(), "x > 0.4875");
/// assert_eq!(e.display(), "x > 0.49");
/// assert!(e.valid && e.precision == 1.0);
/// assert!(e.validation.unwrap().lower_bound >= 0.95);
/// ```
#[derive(Debug)]
pub struct AnchorExplainer {
    names: Vec<String>,
    train: Vec<f64>,
    /// The grids fitted so far (a few at most), each with its sampling pool.
    fitted: Mutex<Vec<Arc<Fitted>>>,
}

/// A grid's cuts and the training rows binned by them.
#[derive(Debug)]
struct Fitted {
    disc: Discretizer,
    pool: TrainPool,
}

impl Clone for AnchorExplainer {
    fn clone(&self) -> Self {
        AnchorExplainer {
            names: self.names.clone(),
            train: self.train.clone(),
            fitted: Mutex::new(self.fitted.lock().expect("not poisoned").clone()),
        }
    }
}

/// The anchor of one point.
///
/// ```
/// # use rules::anchors::{AnchorConfig, AnchorExplainer};
/// # let names = vec!["x".to_string(), "noise".to_string()];
/// # let train: Vec<f64> =
/// #     (0..40).flat_map(|i| [i as f64 / 40.0, ((i * 7) % 10) as f64]).collect();
/// # let explainer = AnchorExplainer::new(names, &train).unwrap();
/// # let model = |row: &[f64]| if row[0] >= 0.5 { 1i8 } else { -1 };
/// // The explainer and black box of `AnchorExplainer`'s example.
/// let point = [0.9, 3.0];
/// let e = explainer.explain(&point, &model, &AnchorConfig::paper(), 7, 0).unwrap();
/// assert_eq!(e.label, model(&point));
/// assert!(e.rule.fires(&point)); // an anchor holds on the point it explains
/// assert_eq!(e.prefix_precision.last(), Some(&e.precision));
/// assert_eq!(e.prefix_coverage.last(), Some(&e.coverage));
/// assert_eq!(e.names.len(), e.rule.intervals().len()); // one display term per feature
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Explanation {
    /// The classifier's label of the point (the class the anchor explains).
    pub label: i8,
    /// The anchor with its exact cut thresholds (training quartiles), canonical order; empty when
    /// the empty anchor already reached the threshold.
    pub rule: Rule,
    /// anchor-exp's display: one term per feature in the order the features were first added,
    /// thresholds printed with 2 decimals (`medianEntropy > 2.68`, `2.60 < x <= 2.70`).
    pub names: Vec<String>,
    /// Estimated precision of the full anchor (of the empty anchor when `rule` is empty).
    pub precision: f64,
    /// Coverage estimate on resampled training rows (1 for the empty anchor).
    pub coverage: f64,
    /// Precision of each prefix of the anchor, in insertion order (the last is `precision`).
    pub prefix_precision: Vec<f64>,
    /// Coverage of each prefix of the anchor, in insertion order (the last is `coverage`).
    pub prefix_coverage: Vec<f64>,
    /// False when no candidate met the threshold and the best candidate was returned instead;
    /// with a validity check ([`AnchorConfig::validation_samples`] > 0), true only when the
    /// anchor passed it (a point whose anchor is not valid has no valid anchor).
    pub valid: bool,
    /// The validity check of this anchor on fresh samples (None without a check).
    pub validation: Option<Validation>,
    /// Number of perturbation samples labelled by the search (the check's samples not included).
    pub n_samples: usize,
}

impl Explanation {
    /// The anchor's display as anchor-exp joins it (`a AND b`); empty string for the empty anchor.
    ///
    /// ```
    /// use rules::Rule;
    /// use rules::anchors::Explanation;
    /// let e = Explanation {
    ///     label: 1,
    ///     rule: Rule::parse("x > 0.4875 and y <= 1", &["x", "y"]).unwrap(),
    ///     names: vec!["x > 0.49".into(), "y <= 1.00".into()],
    ///     precision: 1.0,
    ///     coverage: 0.4,
    ///     prefix_precision: vec![0.9, 1.0],
    ///     prefix_coverage: vec![0.5, 0.4],
    ///     valid: true,
    ///     validation: None,
    ///     n_samples: 300,
    /// };
    /// assert_eq!(e.display(), "x > 0.49 AND y <= 1.00");
    /// assert_eq!(Explanation { names: vec![], ..e }.display(), ""); // the empty anchor
    /// ```
    pub fn display(&self) -> String {
        self.names.join(" AND ")
    }
}

impl AnchorExplainer {
    /// Checks the training data (row-major, `names.len()` features per row); the cuts of a grid are
    /// fitted when it is first used.
    ///
    /// ```
    /// use rules::anchors::{AnchorError, AnchorExplainer, Discretization};
    /// // Column x = 1, 2, 3, 4: numpy's linear quartiles 1.75, 2.5, 3.25 (index 3q of the
    /// // sorted column).
    /// let explainer = AnchorExplainer::new(vec!["x".into()], &[1.0, 2.0, 3.0, 4.0]).unwrap();
    /// let quartiles = explainer.discretizer(Discretization::Quartiles).unwrap();
    /// assert_eq!(quartiles.cuts(0), [1.75, 2.5, 3.25]);
    /// assert_eq!(
    ///     AnchorExplainer::new(vec!["x".into()], &[]).unwrap_err(),
    ///     AnchorError::EmptyTrain
    /// );
    /// assert!(matches!(
    ///     AnchorExplainer::new(vec!["x".into()], &[1.0, f64::NAN]),
    ///     Err(AnchorError::NonFinite { row: 1, .. })
    /// ));
    /// ```
    pub fn new(names: Vec<String>, train: &[f64]) -> Result<Self, AnchorError> {
        let n_features = names.len();
        if n_features == 0 {
            return Err(AnchorError::NoFeatures);
        }
        if !train.len().is_multiple_of(n_features) {
            return Err(AnchorError::BadShape {
                len: train.len(),
                n_features,
            });
        }
        if train.is_empty() {
            return Err(AnchorError::EmptyTrain);
        }
        if let Some(k) = train.iter().position(|v| !v.is_finite()) {
            return Err(AnchorError::NonFinite {
                what: "training",
                row: k / n_features,
                feature: names[k % n_features].clone(),
                value: train[k],
            });
        }
        Ok(AnchorExplainer {
            names,
            train: train.to_vec(),
            fitted: Mutex::new(Vec::new()),
        })
    }

    fn fitted(&self, grid: Discretization) -> Result<Arc<Fitted>, AnchorError> {
        let mut fitted = self.fitted.lock().expect("not poisoned");
        if let Some(f) = fitted.iter().find(|f| f.disc.grid() == grid) {
            return Ok(Arc::clone(f));
        }
        let f = self.n_features();
        let disc = Discretizer::fit(&self.train, f, grid)?;
        let pool = TrainPool::new(self.train.clone(), f, &disc);
        let new = Arc::new(Fitted { disc, pool });
        fitted.push(Arc::clone(&new));
        Ok(new)
    }

    /// The cuts of `grid` on this training data (errors when the grid has no cut or gives more
    /// than 128 predicates).
    ///
    /// ```
    /// use rules::anchors::{AnchorExplainer, Discretization};
    /// // Feature 0 = 1, 2, 3, 4; feature 1 constant: its three quartiles coincide, one cut
    /// // remains.
    /// let explainer = AnchorExplainer::new(
    ///     vec!["x".into(), "c".into()],
    ///     &[1.0, 5.0, 2.0, 5.0, 3.0, 5.0, 4.0, 5.0],
    /// )
    /// .unwrap();
    /// let d = explainer.discretizer(Discretization::Quartiles).unwrap();
    /// assert_eq!((d.cuts(0), d.cuts(1)), (&[1.75, 2.5, 3.25][..], &[5.0][..]));
    /// assert_eq!(d.n_predicates(), 4);
    /// assert!(explainer.discretizer(Discretization::Quantiles(1)).is_err());
    /// ```
    pub fn discretizer(&self, grid: Discretization) -> Result<Discretizer, AnchorError> {
        Ok(self.fitted(grid)?.disc.clone())
    }

    /// The feature names, one per column.
    ///
    /// ```
    /// let explainer =
    ///     rules::anchors::AnchorExplainer::new(vec!["x".into(), "y".into()], &[1.0, 2.0])
    ///         .unwrap();
    /// assert_eq!(explainer.feature_names(), ["x", "y"]);
    /// ```
    pub fn feature_names(&self) -> &[String] {
        &self.names
    }

    /// Number of features (columns).
    ///
    /// ```
    /// let explainer =
    ///     rules::anchors::AnchorExplainer::new(vec!["x".into(), "y".into()], &[1.0, 2.0])
    ///         .unwrap();
    /// assert_eq!(explainer.n_features(), 2);
    /// ```
    pub fn n_features(&self) -> usize {
        self.names.len()
    }

    /// Explains one point with the generator of (seed, `index`).
    ///
    /// ```
    /// use rules::anchors::{AnchorConfig, AnchorError, AnchorExplainer};
    /// let train: Vec<f64> = (0..20).map(|i| i as f64).collect();
    /// let explainer = AnchorExplainer::new(vec!["x".into()], &train).unwrap();
    /// // A black box that labels everything +1: the empty anchor already has precision 1.
    /// let always_good = |_: &[f64]| 1i8;
    /// let e = explainer
    ///     .explain(&[3.0], &always_good, &AnchorConfig::default(), 1, 0)
    ///     .unwrap();
    /// assert!(e.rule.is_empty() && e.valid);
    /// assert_eq!((e.label, e.precision, e.coverage), (1, 1.0, 1.0));
    /// // The point must have one finite value per feature.
    /// let err = explainer
    ///     .explain(&[3.0, 1.0], &always_good, &AnchorConfig::default(), 1, 0)
    ///     .unwrap_err();
    /// assert_eq!(
    ///     err,
    ///     AnchorError::PointWidth {
    ///         point: 0,
    ///         len: 2,
    ///         n_features: 1
    ///     }
    /// );
    /// ```
    pub fn explain<C: Classifier>(
        &self,
        x: &[f64],
        model: &C,
        config: &AnchorConfig,
        seed: u64,
        index: u64,
    ) -> Result<Explanation, AnchorError> {
        config.validate()?;
        let fitted = self.fitted(config.discretization)?;
        let cache = LabelCache::new(fitted.pool.n_rows);
        self.explain_cached(&fitted, x, model, config, seed, index, &cache)
    }

    /// Explains every point (row-major `points`); point i uses the generator of (seed, i). Runs in
    /// parallel (rayon); the result does not depend on the number of threads.
    ///
    /// ```
    /// use rules::anchors::{AnchorConfig, AnchorExplainer};
    /// let names = vec!["x".to_string(), "noise".to_string()];
    /// let train: Vec<f64> = (0..40)
    ///     .flat_map(|i| [i as f64 / 40.0, ((i * 7) % 10) as f64])
    ///     .collect();
    /// let explainer = AnchorExplainer::new(names, &train).unwrap();
    /// let model = |row: &[f64]| if row[0] >= 0.5 { 1i8 } else { -1 };
    /// let config = AnchorConfig::paper();
    /// let points = [0.9, 3.0, 0.2, 1.0];
    /// let many = explainer.explain_many(&points, &model, &config, 7).unwrap();
    /// assert_eq!(many.len(), 2);
    /// assert_eq!((many[0].label, many[1].label), (1, -1));
    /// // Point i is explained with the stream (seed, i), as `explain` with index i.
    /// assert_eq!(
    ///     many[1],
    ///     explainer
    ///         .explain(&points[2..], &model, &config, 7, 1)
    ///         .unwrap()
    /// );
    /// ```
    pub fn explain_many<C: Classifier>(
        &self,
        points: &[f64],
        model: &C,
        config: &AnchorConfig,
        seed: u64,
    ) -> Result<Vec<Explanation>, AnchorError> {
        config.validate()?;
        let f = self.n_features();
        if !points.len().is_multiple_of(f) {
            return Err(AnchorError::BadShape {
                len: points.len(),
                n_features: f,
            });
        }
        let fitted = self.fitted(config.discretization)?;
        let cache = LabelCache::new(fitted.pool.n_rows);
        points
            .par_chunks_exact(f)
            .enumerate()
            .map(|(i, x)| self.explain_cached(&fitted, x, model, config, seed, i as u64, &cache))
            .collect()
    }

    #[allow(clippy::too_many_arguments)]
    fn explain_cached<C: Classifier>(
        &self,
        fitted: &Fitted,
        x: &[f64],
        model: &C,
        config: &AnchorConfig,
        seed: u64,
        index: u64,
        cache: &LabelCache,
    ) -> Result<Explanation, AnchorError> {
        let f = self.n_features();
        if x.len() != f {
            return Err(AnchorError::PointWidth {
                point: index as usize,
                len: x.len(),
                n_features: f,
            });
        }
        if let Some(j) = x.iter().position(|v| !v.is_finite()) {
            return Err(AnchorError::NonFinite {
                what: "point",
                row: index as usize,
                feature: self.names[j].clone(),
                value: x[j],
            });
        }
        let mut out = Vec::new();
        model.predict(x, f, &mut out);
        if out.len() != 1 {
            return Err(AnchorError::ClassifierOutput {
                got: out.len(),
                expected: 1,
            });
        }
        let label = out[0];
        let disc = &fitted.disc;
        let preds = instance_predicates(disc, x);
        let x_bins: Vec<u8> = x.iter().enumerate().map(|(j, &v)| disc.bin(j, v)).collect();
        let search = Search::new(
            &fitted.pool,
            &preds,
            x,
            &x_bins,
            label,
            model,
            cache,
            config,
            point_rng(seed, index),
            validation_rng(seed, index),
        );
        let res = search.run()?;
        let chosen: Vec<Predicate> = res.order.iter().map(|&i| preds[i as usize]).collect();
        Ok(Explanation {
            label,
            rule: self.rule_of(disc, &chosen),
            names: self.names_of(disc, &chosen),
            precision: res.precision,
            coverage: res.coverage,
            prefix_precision: res.prefix_precision,
            prefix_coverage: res.prefix_coverage,
            valid: res.valid,
            validation: res.validation,
            n_samples: res.n_samples,
        })
    }

    fn rule_of(&self, disc: &Discretizer, preds: &[Predicate]) -> Rule {
        Rule::new(preds.iter().map(|p| {
            Condition::new(
                p.feature,
                self.names[p.feature].clone(),
                p.op,
                disc.cuts(p.feature)[p.cut as usize],
            )
        }))
    }

    /// anchor-exp's names: per feature (first-added order) the interval of its predicates.
    fn names_of(&self, disc: &Discretizer, preds: &[Predicate]) -> Vec<String> {
        let mut features: Vec<usize> = Vec::new();
        for p in preds {
            if !features.contains(&p.feature) {
                features.push(p.feature);
            }
        }
        features
            .iter()
            .map(|&j| {
                let cuts = disc.cuts(j);
                let lo = preds
                    .iter()
                    .filter(|p| p.feature == j && p.op == Op::Gt)
                    .map(|p| p.cut)
                    .max();
                let hi = preds
                    .iter()
                    .filter(|p| p.feature == j && p.op == Op::Le)
                    .map(|p| p.cut)
                    .min();
                let name = &self.names[j];
                match (lo, hi) {
                    (Some(l), Some(h)) => format!(
                        "{:.2} < {name} <= {:.2}",
                        cuts[l as usize], cuts[h as usize]
                    ),
                    (Some(l), None) => format!("{name} > {:.2}", cuts[l as usize]),
                    (None, Some(h)) => format!("{name} <= {:.2}", cuts[h as usize]),
                    (None, None) => unreachable!("a feature in the anchor has a predicate"),
                }
            })
            .collect()
    }
}
