//! Confusion counts of a rule (or rule set) against labels, and the paper's rule metrics.
//!
//! "Positive" means "the rule fires" on the prediction side and "the label is the positive class"
//! on the truth side. Every ratio with a zero denominator is 0 (scikit-learn's `zero_division=0`).

use super::error::RuleError;
use serde::{Deserialize, Serialize};

/// Confusion counts (TP, FP, TN, FN).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Confusion {
    pub tp: u64,
    pub fp: u64,
    pub tn: u64,
    pub fn_: u64,
}

fn ratio(num: u64, den: u64) -> f64 {
    if den == 0 {
        0.0
    } else {
        num as f64 / den as f64
    }
}

impl Confusion {
    /// Counts from predicted flags (rule fires) and true flags (row is of the positive class).
    pub fn from_flags(predicted: &[bool], actual: &[bool]) -> Result<Self, RuleError> {
        if predicted.len() != actual.len() {
            return Err(RuleError::LengthMismatch {
                predictions: predicted.len(),
                labels: actual.len(),
            });
        }
        let mut c = Confusion::default();
        for (&p, &a) in predicted.iter().zip(actual) {
            match (p, a) {
                (true, true) => c.tp += 1,
                (true, false) => c.fp += 1,
                (false, false) => c.tn += 1,
                (false, true) => c.fn_ += 1,
            }
        }
        Ok(c)
    }

    /// Counts against ±1 labels, `positive` being +1 or −1 (the class the rule is meant to scope).
    /// Errors on any label other than ±1.
    pub fn from_pm1<T: Copy + Into<f64>>(
        predicted: &[bool],
        labels: &[T],
        positive: T,
    ) -> Result<Self, RuleError> {
        let pos: f64 = positive.into();
        let actual = labels
            .iter()
            .enumerate()
            .map(|(row, &l)| {
                let v: f64 = l.into();
                if v == 1.0 || v == -1.0 {
                    Ok(v == pos)
                } else {
                    Err(RuleError::BadLabel { row, value: v })
                }
            })
            .collect::<Result<Vec<bool>, _>>()?;
        Confusion::from_flags(predicted, &actual)
    }

    pub fn n(&self) -> u64 {
        self.tp + self.fp + self.tn + self.fn_
    }

    /// Paper's covering C = TP/(TP+FN) (= recall = TPR).
    pub fn coverage(&self) -> f64 {
        ratio(self.tp, self.tp + self.fn_)
    }

    /// Paper's error E = FP/(TN+FP) (false-positive rate; used per rule and in the paper's text).
    pub fn error_fpr(&self) -> f64 {
        ratio(self.fp, self.tn + self.fp)
    }

    /// The "error" the paper's union code prints: FP/(FP+TP) (false-discovery rate = 1 − precision).
    pub fn error_fdr(&self) -> f64 {
        ratio(self.fp, self.fp + self.tp)
    }

    /// Relevance C·(1 − E) with E = `error_fpr`.
    pub fn relevance(&self) -> f64 {
        self.coverage() * (1.0 - self.error_fpr())
    }

    /// Precision TP/(TP+FP) (= PPV).
    pub fn precision(&self) -> f64 {
        ratio(self.tp, self.tp + self.fp)
    }

    /// NPV = TN/(TN+FN).
    pub fn npv(&self) -> f64 {
        ratio(self.tn, self.tn + self.fn_)
    }

    /// ACC = (TP+TN)/N.
    pub fn accuracy(&self) -> f64 {
        ratio(self.tp + self.tn, self.n())
    }

    /// F1 = 2TP/(2TP+FP+FN).
    pub fn f1(&self) -> f64 {
        ratio(2 * self.tp, 2 * self.tp + self.fp + self.fn_)
    }

    /// TPR = TP/(TP+FN).
    pub fn tpr(&self) -> f64 {
        self.coverage()
    }

    /// FPR = FP/(FP+TN).
    pub fn fpr(&self) -> f64 {
        self.error_fpr()
    }

    /// FNR = FN/(FN+TP).
    pub fn fnr(&self) -> f64 {
        ratio(self.fn_, self.fn_ + self.tp)
    }

    /// TNR = TN/(TN+FP).
    pub fn tnr(&self) -> f64 {
        ratio(self.tn, self.tn + self.fp)
    }

    /// All rule metrics at once.
    pub fn rule_metrics(&self) -> RuleMetrics {
        RuleMetrics {
            confusion: *self,
            coverage: self.coverage(),
            error_fpr: self.error_fpr(),
            relevance: self.relevance(),
            precision: self.precision(),
            error_fdr: self.error_fdr(),
        }
    }
}

/// The paper's rule metrics with their confusion counts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RuleMetrics {
    pub confusion: Confusion,
    /// C = TP/(TP+FN).
    pub coverage: f64,
    /// E = FP/(TN+FP).
    pub error_fpr: f64,
    /// C·(1 − E).
    pub relevance: f64,
    /// TP/(TP+FP).
    pub precision: f64,
    /// FP/(FP+TP).
    pub error_fdr: f64,
}
