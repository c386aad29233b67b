//! The paper's SkopeRules experiment: two searched models per label, one scoping the bad outcome
//! (collision / deadlock / non-compliance: the paper's first model) and one scoping the good
//! outcome, each evaluated on the test rows with its own target class as positive; Table 1 shows
//! the unweighted mean of the two models' metrics.

use super::error::SkopeError;
use super::search::{SearchParams, SearchResult, search};
use crate::algebra::RULE_ZERO_DIVISION as Z;
use crate::algebra::{Confusion, Rows};
use serde::Serialize;

/// Which class a model's rules scope (its positive class).
///
/// ```
/// use rules::skope::Target;
/// assert_eq!((Target::BadOutcome.label(), Target::GoodOutcome.label()), (-1, 1));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Target {
    /// Label −1 (the paper's first model, e.g. "collision").
    BadOutcome,
    /// Label +1.
    GoodOutcome,
}

impl Target {
    /// Snake-case name, as serialised (`"bad_outcome"`, `"good_outcome"`).
    ///
    /// ```
    /// use rules::skope::Target;
    /// assert_eq!(Target::BadOutcome.name(), "bad_outcome");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Target::BadOutcome => "bad_outcome",
            Target::GoodOutcome => "good_outcome",
        }
    }

    /// The ±1 label of the target class.
    ///
    /// ```
    /// use rules::skope::Target;
    /// // The model scoping collisions treats label -1 as its positive class.
    /// let labels = [1i8, -1, -1, 1];
    /// let flags: Vec<bool> = labels.iter().map(|&l| l == Target::BadOutcome.label()).collect();
    /// assert_eq!(flags, [false, true, true, false]);
    /// ```
    pub fn label(self) -> i8 {
        match self {
            Target::BadOutcome => -1,
            Target::GoodOutcome => 1,
        }
    }
}

/// Table 1 metrics of one model (positive = its target class) or of their average.
///
/// ```
/// use rules::Confusion;
/// use rules::skope::TableMetrics;
/// let m = TableMetrics::from_confusion(3, &Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 });
/// // Rates of the positive class: TPR + FNR = 1 and FPR + TNR = 1.
/// assert_eq!((m.tpr + m.fnr, m.fpr + m.tnr), (1.0, 1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TableMetrics {
    /// Number of rules (summed for the average row).
    pub n_rules: usize,
    /// Accuracy (TP+TN)/N, a fraction in [0, 1].
    pub acc: f64,
    /// F1 = 2TP/(2TP+FP+FN).
    pub f1: f64,
    /// TP/(TP+FN).
    pub tpr: f64,
    /// FP/(FP+TN).
    pub fpr: f64,
    /// FN/(FN+TP).
    pub fnr: f64,
    /// TN/(TN+FP).
    pub tnr: f64,
}

impl TableMetrics {
    /// The metrics of `c`, each 0 when its denominator is 0
    /// ([`RULE_ZERO_DIVISION`](crate::RULE_ZERO_DIVISION)).
    ///
    /// ```
    /// use rules::Confusion;
    /// use rules::skope::TableMetrics;
    /// let m = TableMetrics::from_confusion(
    ///     3,
    ///     &Confusion {
    ///         tp: 6,
    ///         fp: 2,
    ///         tn: 9,
    ///         fn_: 3,
    ///     },
    /// );
    /// // N = 20: ACC = 15/20, F1 = 12/17, TPR = 6/9, FPR = 2/11, FNR = 3/9, TNR = 9/11.
    /// assert_eq!((m.n_rules, m.acc, m.f1), (3, 0.75, 12.0 / 17.0));
    /// assert_eq!(
    ///     (m.tpr, m.fpr, m.fnr, m.tnr),
    ///     (2.0 / 3.0, 2.0 / 11.0, 1.0 / 3.0, 9.0 / 11.0)
    /// );
    /// // No positive row in the test set: TPR is 0/0 = 0.
    /// assert_eq!(
    ///     TableMetrics::from_confusion(
    ///         0,
    ///         &Confusion {
    ///             tp: 0,
    ///             fp: 1,
    ///             tn: 4,
    ///             fn_: 0
    ///         }
    ///     )
    ///     .tpr,
    ///     0.0
    /// );
    /// ```
    pub fn from_confusion(n_rules: usize, c: &Confusion) -> Self {
        TableMetrics {
            n_rules,
            acc: c.accuracy(Z),
            f1: c.f1(Z),
            tpr: c.tpr(Z),
            fpr: c.fpr(Z),
            fnr: c.fnr(Z),
            tnr: c.tnr(Z),
        }
    }

    /// The paper's Table 1 row: metrics averaged, rule counts summed.
    ///
    /// ```
    /// use rules::Confusion;
    /// use rules::skope::TableMetrics;
    /// let a = TableMetrics::from_confusion(
    ///     2,
    ///     &Confusion {
    ///         tp: 3,
    ///         fp: 1,
    ///         tn: 3,
    ///         fn_: 1,
    ///     },
    /// ); // ACC 6/8
    /// let b = TableMetrics::from_confusion(
    ///     5,
    ///     &Confusion {
    ///         tp: 1,
    ///         fp: 3,
    ///         tn: 1,
    ///         fn_: 3,
    ///     },
    /// ); // ACC 2/8
    /// let avg = TableMetrics::average(&a, &b);
    /// assert_eq!((avg.n_rules, avg.acc), (7, 0.5)); // 2 + 5 rules, (0.75 + 0.25) / 2
    /// ```
    pub fn average(a: &Self, b: &Self) -> Self {
        let m = |x: f64, y: f64| (x + y) / 2.0;
        TableMetrics {
            n_rules: a.n_rules + b.n_rules,
            acc: m(a.acc, b.acc),
            f1: m(a.f1, b.f1),
            tpr: m(a.tpr, b.tpr),
            fpr: m(a.fpr, b.fpr),
            fnr: m(a.fnr, b.fnr),
            tnr: m(a.tnr, b.tnr),
        }
    }
}

/// One searched model and its test evaluation.
///
/// ```
/// # use rules::skope::{SearchParams, SearchSpace, SkopeParams, run_experiment};
/// # let names = vec!["x".to_string()];
/// # let train: Vec<Vec<f64>> = (0..30).map(|i| vec![i as f64]).collect();
/// # let train_y: Vec<i8> = (0..30).map(|i| if i >= 10 { 1 } else { -1 }).collect();
/// # let test: Vec<Vec<f64>> = (0..10).map(|i| vec![i as f64 * 3.0 + 0.5]).collect();
/// # let test_y: Vec<i8> = test
/// #     .iter()
/// #     .map(|r| if r[0] >= 10.0 { 1 } else { -1 })
/// #     .collect();
/// # let space = SearchSpace {
/// #     n_estimators: vec![5],
/// #     max_depth_duplication: vec![None],
/// #     precision_min: vec![0.5],
/// # };
/// # let params = SearchParams {
/// #     base: SkopeParams::default(),
/// #     space,
/// #     n_iter: 1,
/// #     folds: 3,
/// #     search_seed: 25,
/// # };
/// use rules::skope::Target;
/// // The data of `run_experiment`'s example.
/// let report = run_experiment(&train, &train_y, &test, &test_y, &names, &params).unwrap();
/// let bad = &report.bad_outcome;
/// assert_eq!(bad.target, Target::BadOutcome);
/// // Its test counts have label -1 as positive: 4 test rows (x = 0.5, 3.5, 6.5, 9.5) are -1.
/// assert_eq!(bad.test.tp + bad.test.fn_, 4);
/// assert_eq!(bad.metrics.n_rules, bad.search.model.rules.len());
/// ```
#[derive(Debug, Clone, Serialize)]
pub struct ModelReport {
    /// The class the model's rules scope (its positive class).
    pub target: Target,
    /// The hyper-parameter search on the training rows and the refitted model.
    pub search: SearchResult,
    /// The model's confusion counts on the test rows, positive = `target`.
    pub test: Confusion,
    /// Table 1 metrics of `test`.
    pub metrics: TableMetrics,
}

/// Both models and the averaged row.
///
/// ```
/// # use rules::skope::{SearchParams, SearchSpace, SkopeParams, run_experiment};
/// # let names = vec!["x".to_string()];
/// # let train: Vec<Vec<f64>> = (0..30).map(|i| vec![i as f64]).collect();
/// # let train_y: Vec<i8> = (0..30).map(|i| if i >= 10 { 1 } else { -1 }).collect();
/// # let test: Vec<Vec<f64>> = (0..10).map(|i| vec![i as f64 * 3.0 + 0.5]).collect();
/// # let test_y: Vec<i8> = test
/// #     .iter()
/// #     .map(|r| if r[0] >= 10.0 { 1 } else { -1 })
/// #     .collect();
/// # let space = SearchSpace {
/// #     n_estimators: vec![5],
/// #     max_depth_duplication: vec![None],
/// #     precision_min: vec![0.5],
/// # };
/// # let params = SearchParams {
/// #     base: SkopeParams::default(),
/// #     space,
/// #     n_iter: 1,
/// #     folds: 3,
/// #     search_seed: 25,
/// # };
/// // The data of `run_experiment`'s example.
/// let report = run_experiment(&train, &train_y, &test, &test_y, &names, &params).unwrap();
/// let (bad, good) = (&report.bad_outcome.metrics, &report.good_outcome.metrics);
/// assert_eq!(report.average.n_rules, bad.n_rules + good.n_rules);
/// assert_eq!(report.average.acc, (bad.acc + good.acc) / 2.0);
/// ```
#[derive(Debug, Clone, Serialize)]
pub struct ExperimentReport {
    /// The model scoping label −1.
    pub bad_outcome: ModelReport,
    /// The model scoping label +1.
    pub good_outcome: ModelReport,
    /// The Table 1 row: [`TableMetrics::average`] of the two.
    pub average: TableMetrics,
}

/// Runs the experiment on ±1 labels (+1 = good outcome).
///
/// ```
/// use rules::skope::{SearchParams, SearchSpace, SkopeParams, run_experiment};
/// // Training x = 0..29, +1 (good outcome) from x = 10; test x = 0.5, 3.5, ..., 27.5.
/// let names = vec!["x".to_string()];
/// let train: Vec<Vec<f64>> = (0..30).map(|i| vec![i as f64]).collect();
/// let train_y: Vec<i8> = (0..30).map(|i| if i >= 10 { 1 } else { -1 }).collect();
/// let test: Vec<Vec<f64>> = (0..10).map(|i| vec![i as f64 * 3.0 + 0.5]).collect();
/// let test_y: Vec<i8> = test
///     .iter()
///     .map(|r| if r[0] >= 10.0 { 1 } else { -1 })
///     .collect();
/// // A one-configuration search with 3 folds keeps the example small.
/// let space = SearchSpace {
///     n_estimators: vec![5],
///     max_depth_duplication: vec![None],
///     precision_min: vec![0.5],
/// };
/// let params = SearchParams {
///     base: SkopeParams::default(),
///     space,
///     n_iter: 1,
///     folds: 3,
///     search_seed: 25,
/// };
/// let report = run_experiment(&train, &train_y, &test, &test_y, &names, &params).unwrap();
/// // Each model's test counts cover the 10 test rows; its positives are its target class
/// // (4 rows are -1, 6 are +1).
/// for (m, positives) in [(&report.bad_outcome, 4), (&report.good_outcome, 6)] {
///     assert_eq!(m.test.n(), 10);
///     assert_eq!(m.test.tp + m.test.fn_, positives);
/// }
/// ```
pub fn run_experiment<R: Rows + Sync + ?Sized>(
    train_x: &R,
    train_y: &[i8],
    test_x: &R,
    test_y: &[i8],
    feature_names: &[String],
    params: &SearchParams,
) -> Result<ExperimentReport, SkopeError> {
    let one = |target: Target| -> Result<ModelReport, SkopeError> {
        let flags: Vec<bool> = train_y.iter().map(|&l| l == target.label()).collect();
        let s = search(train_x, &flags, feature_names, params)?;
        let pred = s
            .model
            .predict(test_x)
            .map_err(|e| SkopeError::Param(format!("test data: {e}")))?;
        let truth: Vec<bool> = test_y.iter().map(|&l| l == target.label()).collect();
        let test = crate::algebra::confusion_from_flags(&pred, &truth).map_err(|_| {
            SkopeError::LengthMismatch {
                rows: pred.len(),
                labels: truth.len(),
            }
        })?;
        let metrics = TableMetrics::from_confusion(s.model.rules.len(), &test);
        Ok(ModelReport {
            target,
            search: s,
            test,
            metrics,
        })
    };
    let (bad, good) = rayon::join(|| one(Target::BadOutcome), || one(Target::GoodOutcome));
    let (bad, good) = (bad?, good?);
    let average = TableMetrics::average(&bad.metrics, &good.metrics);
    Ok(ExperimentReport {
        bad_outcome: bad,
        good_outcome: good,
        average,
    })
}
