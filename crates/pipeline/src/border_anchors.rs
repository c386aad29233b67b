//! Explaining a region's border points with Anchors and building the union of their anchors: the
//! one procedure `toposafe rules anchors` ([`crate::anchors`]) and `toposafe reproduce`
//! ([`crate::reproduce::anchors`]) share, with the settings of the compat profile.
//!
//! Default (correct) mode: 20 quantiles per feature (deciles beyond 6 features), every anchor checked on 2000 fresh samples (valid iff the
//! one-sided 95 % Clopper-Pearson lower bound of its precision reaches the threshold), only valid
//! anchors in the union, which is simplified (contained anchors dropped, the smallest cover of the
//! training rows, at most 5 anchors). `--compat paper`: anchor-exp's quartiles, no check, every
//! distinct anchor (fallbacks included) with 2-decimal thresholds, as the paper.

use crate::region_classifier::RegionClassifier;
use rules::anchors::border::border_points;
use rules::anchors::simplify::{BuiltUnion, DropReason, UnionPolicy, build_union};
use rules::anchors::{AnchorConfig, AnchorError, AnchorExplainer, Classifier, Discretization};
use rules::anchors::{Explanation, Validation};
use safety::KernelModel;
use serde_json::json;
use vocab::Compat;

/// The anchor search and union settings of one run.
///
/// ```
/// use pipeline::border_anchors::AnchorSettings;
/// use rules::anchors::Discretization;
/// use vocab::Compat;
/// let d = AnchorSettings::new(Compat::Correct, None, None, None).unwrap();
/// assert_eq!((d.config.threshold, d.config.discretization), (0.95, Discretization::Deciles));
/// assert!(d.config.strict() && d.policy.valid_only && d.policy.max_anchors == Some(5));
/// let p = AnchorSettings::new(Compat::Paper, None, None, None).unwrap();
/// assert_eq!((p.config.threshold, p.config.discretization), (0.5, Discretization::Quartiles));
/// assert!(!p.config.strict() && !p.policy.simplify);
/// // Flags override either profile; bad values are typed errors.
/// let q = AnchorSettings::new(Compat::Correct, Some(0.9), Some(2), Some(Discretization::Quantiles(20))).unwrap();
/// assert_eq!((q.config.threshold, q.config.beam_size), (0.9, 2));
/// assert!(AnchorSettings::new(Compat::Correct, Some(1.5), None, None).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct AnchorSettings {
    /// The search, its grid and its validity check.
    pub config: AnchorConfig,
    /// How the anchors become the union.
    pub policy: UnionPolicy,
    /// Whether the grid is the caller's (else [`AnchorSettings::for_features`] picks it).
    pub grid_given: bool,
}

/// Bins per feature of the default grid when it fits the 128 predicates (measured on the paper's
/// six border sets at threshold 0.95: every border point gets a valid anchor with 20 bins, against
/// 3 of 6 sets with deciles and 0 with quartiles; see docs/rules-anchors.md).
pub const DEFAULT_BINS: u16 = 20;

impl AnchorSettings {
    /// The settings of `compat`, with the flags' overrides.
    pub fn new(
        compat: Compat,
        threshold: Option<f64>,
        beam_size: Option<usize>,
        grid: Option<Discretization>,
    ) -> Result<Self, AnchorError> {
        let (mut config, policy) = if compat.is_paper() {
            (AnchorConfig::paper(), UnionPolicy::paper())
        } else {
            (AnchorConfig::default(), UnionPolicy::default())
        };
        if let Some(t) = threshold {
            config.threshold = t;
        }
        if let Some(b) = beam_size {
            config.beam_size = b;
        }
        if let Some(g) = grid {
            config.discretization = g;
        }
        config.validate()?;
        Ok(AnchorSettings {
            config,
            policy,
            grid_given: grid.is_some(),
        })
    }

    /// Picks the default grid for `n_features` features unless the caller gave one or the paper's
    /// quartiles apply: [`DEFAULT_BINS`] quantiles when they fit the 128 predicates
    /// (n_features ≤ 6), else deciles (≤ 14 features), else quartiles.
    ///
    /// ```
    /// use pipeline::border_anchors::AnchorSettings;
    /// use rules::anchors::Discretization;
    /// use vocab::Compat;
    /// let grid = |compat, given, nf| {
    ///     let mut s = AnchorSettings::new(compat, None, None, given).unwrap();
    ///     s.for_features(nf);
    ///     s.config.discretization
    /// };
    /// assert_eq!(grid(Compat::Correct, None, 4), Discretization::Quantiles(20));
    /// assert_eq!(grid(Compat::Correct, None, 12), Discretization::Deciles);
    /// assert_eq!(grid(Compat::Correct, None, 40), Discretization::Quartiles);
    /// assert_eq!(grid(Compat::Paper, None, 4), Discretization::Quartiles);
    /// assert_eq!(grid(Compat::Correct, Some(Discretization::Deciles), 4), Discretization::Deciles);
    /// ```
    pub fn for_features(&mut self, n_features: usize) {
        if self.grid_given || !self.config.strict() {
            return;
        }
        let fits = |bins: usize| (bins - 1) * n_features <= 128;
        self.config.discretization = if fits(DEFAULT_BINS as usize) {
            Discretization::Quantiles(DEFAULT_BINS)
        } else if fits(10) {
            Discretization::Deciles
        } else {
            Discretization::Quartiles
        };
    }
}

/// A calibrated region seen on the test rows: the classifier that Anchors explains, its labels
/// of the test rows, their margins `rho_bar(x) − rho` (score units) and the border points.
///
/// Built by [`region_border`]; see its example.
pub struct RegionBorder {
    /// sign(rho_bar(x) − rho): a tie is 0 under the paper, −1 otherwise (the region is open).
    pub classifier: RegionClassifier,
    /// The classifier's label of each test row.
    pub labels: Vec<i8>,
    /// `rho_bar(x) − rho` of each test row.
    pub margins: Vec<f64>,
    /// Test rows labelled +1 with a margin below `band` (see `border_points`).
    pub border: Vec<usize>,
}

/// The region `{rho_bar > rho}` of `model` on the test rows whose scores are `test_scores`, with
/// its border points within `band` score units; `train_x` bounds the classifier's fast path.
///
/// ```
/// use pipeline::border_anchors::region_border;
/// use safety::KernelModel;
/// // rho_bar(x) = exp(-x²): the region {rho_bar > 0.5} is |x| < 0.83.
/// let model = KernelModel {
///     source: "hand".into(),
///     feature_names: vec!["x".into()],
///     gamma: 1.0,
///     b: 0.0,
///     scale: 1.0,
///     support: vec![vec![0.0]],
///     coef: vec![1.0],
/// };
/// let scores = [0.9, 0.52, 0.3];
/// let r = region_border(&model, 0.5, false, &[vec![-2.0], vec![2.0]], &scores, 0.05).unwrap();
/// assert_eq!(r.labels, [1, 1, -1]);
/// assert_eq!(r.border, [1]); // inside, 0.02 from the border
/// ```
pub fn region_border(
    model: &KernelModel,
    rho: f64,
    paper: bool,
    train_x: &[Vec<f64>],
    test_scores: &[f64],
    band: f64,
) -> Result<RegionBorder, AnchorError> {
    let classifier = RegionClassifier::new(model, rho, paper, train_x);
    let margins: Vec<f64> = test_scores.iter().map(|s| s - rho).collect();
    let labels: Vec<i8> = test_scores
        .iter()
        .map(|&s| classifier.label_of_score(s))
        .collect();
    let border = border_points(&margins, &labels, band)?;
    Ok(RegionBorder {
        classifier,
        labels,
        margins,
        border,
    })
}

/// The border points' explanations and their union.
///
/// Built by [`explain_border`]; see its example.
#[derive(Debug, Clone, PartialEq)]
pub struct BorderAnchors {
    /// (test row, explanation) per border point, in border order.
    pub explained: Vec<(usize, Explanation)>,
    /// The union under the settings' policy.
    pub union: BuiltUnion,
}

impl BorderAnchors {
    /// Border points whose explained label is +1 and whose anchor is valid and non-empty.
    ///
    /// See [`explain_border`] for an example.
    pub fn valid_points(&self) -> usize {
        self.explained
            .iter()
            .filter(|(_, e)| e.label == 1 && e.valid && !e.rule.is_empty())
            .count()
    }
}

/// Explains the test rows `border` of `test` (one row per point) with `explainer`'s training data
/// and `clf`, and builds the union over the training rows `train` (row-major). Point k of the
/// border uses the sampling stream (`seed`, k).
///
/// ```
/// use pipeline::border_anchors::{AnchorSettings, explain_border};
/// use rules::anchors::AnchorExplainer;
/// // x = 0..99, label +1 iff x >= 50; border points 55 and 60 (test rows 0 and 1).
/// let train: Vec<f64> = (0..100).map(f64::from).collect();
/// let explainer = AnchorExplainer::new(vec!["x".into()], &train).unwrap();
/// let clf = |row: &[f64]| if row[0] >= 50.0 { 1i8 } else { -1 };
/// let test = vec![vec![55.0], vec![60.0], vec![10.0]];
/// let s = AnchorSettings::new(vocab::Compat::Correct, None, None, None).unwrap();
/// let b = explain_border(&explainer, &test, &[0, 1], &clf, &s, &train, 0).unwrap();
/// assert_eq!(b.valid_points(), 2);
/// // Deciles of 0..99 include 49.5: the anchor x > 49.5 is exact; one anchor covers both points.
/// assert_eq!(b.union.set.to_string(), "(x > 49.5)");
/// ```
pub fn explain_border<C: Classifier>(
    explainer: &AnchorExplainer,
    test: &[Vec<f64>],
    border: &[usize],
    clf: &C,
    settings: &AnchorSettings,
    train: &[f64],
    seed: u64,
) -> Result<BorderAnchors, AnchorError> {
    let points: Vec<f64> = border
        .iter()
        .flat_map(|&i| test[i].iter().copied())
        .collect();
    let exps = explainer.explain_many(&points, clf, &settings.config, seed)?;
    let explained: Vec<(usize, Explanation)> = border.iter().copied().zip(exps).collect();
    let union = build_union(&explained, &settings.policy, train, explainer.n_features())?;
    Ok(BorderAnchors { explained, union })
}

/// A validity check as JSON (`null` without one).
///
/// ```
/// use rules::anchors::Validation;
/// let v = pipeline::border_anchors::validation_json(Some(&Validation::new(1990, 2000, 0.95)));
/// assert_eq!(v["samples"], 2000);
/// assert_eq!(v["precision"], 0.995);
/// assert!(pipeline::border_anchors::validation_json(None).is_null());
/// ```
pub fn validation_json(v: Option<&Validation>) -> serde_json::Value {
    match v {
        None => serde_json::Value::Null,
        Some(v) => json!({
            "samples": v.samples,
            "positives": v.positives,
            "precision": v.precision,
            "confidence": v.confidence,
            "lower_bound": v.lower_bound,
        }),
    }
}

/// Why a distinct anchor is not in the union, readable (None when it is).
///
/// ```
/// use pipeline::border_anchors::drop_text;
/// use rules::anchors::simplify::DropReason;
/// let names = ["x > 1".to_string(), "x > 2".to_string()];
/// assert_eq!(drop_text(&DropReason::ContainedIn { by: 0 }, &names), "contained in x > 1");
/// assert_eq!(drop_text(&DropReason::Redundant, &names), "redundant (its training rows are covered)");
/// ```
pub fn drop_text(reason: &DropReason, rules: &[String]) -> String {
    match reason {
        DropReason::ContainedIn { by } => format!("contained in {}", rules[*by]),
        DropReason::Redundant => "redundant (its training rows are covered)".to_string(),
        DropReason::OverCap { train_rows_lost } => {
            format!("over the cap of the union (would add {train_rows_lost} training rows)")
        }
    }
}
