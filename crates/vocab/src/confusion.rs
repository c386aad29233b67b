//! Confusion counts and the rates derived from them: the one type every stage uses.
//!
//! Convention: "positive" is the class a model predicts or a rule scopes. For regions that is +1,
//! the good outcome (a point predicted positive is inside the safety region); for a rule it is the
//! class the rule was learnt for. A ratio with a zero denominator follows an explicit
//! [`ZeroDivision`] choice, given at every call.

use serde::{Deserialize, Serialize};

/// What a ratio with a zero denominator (0/0, e.g. the precision of a region holding no point) is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ZeroDivision {
    /// Not a number: the rate is undefined (the regions' `metrics.csv`, where the format says so).
    Nan,
    /// 0, as scikit-learn's `zero_division=0` (the rules' metrics, the paper's tables).
    Zero,
}

/// Confusion counts (TP, FP, TN, FN).
///
/// ```
/// use vocab::{Confusion, ZeroDivision};
/// let c = Confusion::from_flags(&[true, true, false, false], &[true, false, false, true]);
/// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (1, 1, 1, 1));
/// assert_eq!(c.precision(ZeroDivision::Zero), 0.5);
/// assert!(Confusion::default().precision(ZeroDivision::Nan).is_nan());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Confusion {
    /// Positive predicted positive (for a region: good runs inside it).
    pub tp: u64,
    /// Negative predicted positive (for a region: bad runs inside it, what ε controls).
    pub fp: u64,
    /// Negative predicted negative.
    pub tn: u64,
    /// Positive predicted negative.
    pub fn_: u64,
}

fn ratio(num: u64, den: u64, zero: ZeroDivision) -> f64 {
    if den == 0 {
        match zero {
            ZeroDivision::Nan => f64::NAN,
            ZeroDivision::Zero => 0.0,
        }
    } else {
        num as f64 / den as f64
    }
}

impl Confusion {
    /// Counts from predicted flags and true flags (both: "is positive"), pairwise; extra elements
    /// of the longer slice are ignored (callers check lengths where they can differ).
    pub fn from_flags(predicted: &[bool], actual: &[bool]) -> Confusion {
        let mut c = Confusion::default();
        for (&p, &a) in predicted.iter().zip(actual) {
            match (p, a) {
                (true, true) => c.tp += 1,
                (true, false) => c.fp += 1,
                (false, false) => c.tn += 1,
                (false, true) => c.fn_ += 1,
            }
        }
        c
    }

    /// Counts from true ±1 labels (+1 positive) and predictions (true = predicted +1).
    pub fn from_predictions(y_true: &[i8], predicted_positive: &[bool]) -> Confusion {
        let mut c = Confusion::default();
        for (&y, &p) in y_true.iter().zip(predicted_positive) {
            match (y > 0, p) {
                (true, true) => c.tp += 1,
                (false, true) => c.fp += 1,
                (false, false) => c.tn += 1,
                (true, false) => c.fn_ += 1,
            }
        }
        c
    }

    /// N = TP + FP + TN + FN.
    pub fn n(&self) -> u64 {
        self.tp + self.fp + self.tn + self.fn_
    }
    /// ACC = (TP + TN) / N.
    pub fn accuracy(&self, z: ZeroDivision) -> f64 {
        ratio(self.tp + self.tn, self.n(), z)
    }
    /// F1 = 2 TP / (2 TP + FP + FN).
    pub fn f1(&self, z: ZeroDivision) -> f64 {
        ratio(2 * self.tp, 2 * self.tp + self.fp + self.fn_, z)
    }
    /// Precision = PPV = TP / (TP + FP).
    pub fn precision(&self, z: ZeroDivision) -> f64 {
        ratio(self.tp, self.tp + self.fp, z)
    }
    /// NPV = TN / (TN + FN).
    pub fn npv(&self, z: ZeroDivision) -> f64 {
        ratio(self.tn, self.tn + self.fn_, z)
    }
    /// TPR = recall = the paper's rule coverage C = TP / (TP + FN).
    pub fn tpr(&self, z: ZeroDivision) -> f64 {
        ratio(self.tp, self.tp + self.fn_, z)
    }
    /// TNR = TN / (TN + FP).
    pub fn tnr(&self, z: ZeroDivision) -> f64 {
        ratio(self.tn, self.tn + self.fp, z)
    }
    /// FPR = the paper's rule error E = FP / (FP + TN): the fraction of negatives predicted positive.
    pub fn fpr(&self, z: ZeroDivision) -> f64 {
        ratio(self.fp, self.fp + self.tn, z)
    }
    /// FNR = FN / (FN + TP).
    pub fn fnr(&self, z: ZeroDivision) -> f64 {
        ratio(self.fn_, self.fn_ + self.tp, z)
    }
    /// FDR = FP / (FP + TP) = 1 − precision: the "error" the paper's union code prints, and for a
    /// region P(y = −1 | x in region).
    pub fn fdr(&self, z: ZeroDivision) -> f64 {
        ratio(self.fp, self.fp + self.tp, z)
    }
    /// FP / N: for a region, the joint rate P(y = −1 and x in region) that PS and CP bound by ε.
    pub fn joint_fp_rate(&self, z: ZeroDivision) -> f64 {
        ratio(self.fp, self.n(), z)
    }
}
