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
    pub fn name(self) -> &'static str {
        match self {
            Target::BadOutcome => "bad_outcome",
            Target::GoodOutcome => "good_outcome",
        }
    }

    /// The ±1 label of the target class.
    pub fn label(self) -> i8 {
        match self {
            Target::BadOutcome => -1,
            Target::GoodOutcome => 1,
        }
    }
}

/// Table 1 metrics of one model (positive = its target class) or of their average.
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
