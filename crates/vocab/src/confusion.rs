//! Confusion counts and the rates derived from them: the one type every stage uses.
//!
//! Convention: "positive" is the class a model predicts or a rule scopes. For regions that is +1,
//! the good outcome (a point predicted positive is inside the safety region); for a rule it is the
//! class the rule was learnt for. A ratio with a zero denominator follows an explicit
//! [`ZeroDivision`] choice, given at every call.

use serde::{Deserialize, Serialize};

/// What a ratio with a zero denominator (0/0, e.g. the precision of a region holding no point) is.
///
/// ```
/// use vocab::{Confusion, ZeroDivision};
/// // No positive at all: recall TP / (TP + FN) is 0/0.
/// let c = Confusion { tp: 0, fp: 2, tn: 3, fn_: 0 };
/// assert_eq!(c.tpr(ZeroDivision::Zero), 0.0);
/// assert!(c.tpr(ZeroDivision::Nan).is_nan());
/// ```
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
    ///
    /// ```
    /// use vocab::Confusion;
    /// // Pairs (pred, actual): (T,T) TP, (T,F) FP, (F,F) TN; the fourth `actual` has no pair.
    /// let c = Confusion::from_flags(&[true, true, false], &[true, false, false, true]);
    /// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (1, 1, 1, 0));
    /// assert_eq!(c.n(), 3);
    /// ```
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
    ///
    /// ```
    /// use vocab::Confusion;
    /// // (y, pred +1?): (+1,T) TP, (+1,F) FN, (-1,T) FP, (-1,F) TN, (+1,T) TP.
    /// let c = Confusion::from_predictions(&[1, 1, -1, -1, 1], &[true, false, true, false, true]);
    /// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (2, 1, 1, 1));
    /// ```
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
    ///
    /// ```
    /// let c = vocab::Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.n(), 20);
    /// ```
    pub fn n(&self) -> u64 {
        self.tp + self.fp + self.tn + self.fn_
    }
    /// ACC = (TP + TN) / N.
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.accuracy(Zero), 0.75); // (6 + 9) / 20
    /// assert!(Confusion::default().accuracy(Nan).is_nan()); // 0/0
    /// ```
    pub fn accuracy(&self, z: ZeroDivision) -> f64 {
        ratio(self.tp + self.tn, self.n(), z)
    }
    /// F1 = 2 TP / (2 TP + FP + FN).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.f1(Zero), 12.0 / 17.0); // 2*6 / (12 + 2 + 3)
    /// assert_eq!(Confusion::default().f1(Zero), 0.0); // 0/0
    /// ```
    pub fn f1(&self, z: ZeroDivision) -> f64 {
        ratio(2 * self.tp, 2 * self.tp + self.fp + self.fn_, z)
    }
    /// Precision = PPV = TP / (TP + FP).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.precision(Zero), 0.75); // 6 / (6 + 2)
    /// // Nothing predicted positive (an empty region): 0/0.
    /// assert!(Confusion { tp: 0, fp: 0, tn: 4, fn_: 1 }.precision(Nan).is_nan());
    /// ```
    pub fn precision(&self, z: ZeroDivision) -> f64 {
        ratio(self.tp, self.tp + self.fp, z)
    }
    /// NPV = TN / (TN + FN).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.npv(Zero), 0.75); // 9 / (9 + 3)
    /// ```
    pub fn npv(&self, z: ZeroDivision) -> f64 {
        ratio(self.tn, self.tn + self.fn_, z)
    }
    /// TPR = recall = the paper's rule coverage C = TP / (TP + FN).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.tpr(Zero), 2.0 / 3.0); // 6 / (6 + 3)
    /// ```
    pub fn tpr(&self, z: ZeroDivision) -> f64 {
        ratio(self.tp, self.tp + self.fn_, z)
    }
    /// TNR = TN / (TN + FP).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.tnr(Zero), 9.0 / 11.0); // 9 / (9 + 2)
    /// assert_eq!(c.tnr(Zero) + c.fpr(Zero), 1.0);
    /// ```
    pub fn tnr(&self, z: ZeroDivision) -> f64 {
        ratio(self.tn, self.tn + self.fp, z)
    }
    /// FPR = the paper's rule error E = FP / (FP + TN): the fraction of negatives predicted positive.
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.fpr(Zero), 2.0 / 11.0); // 2 / (2 + 9)
    /// ```
    pub fn fpr(&self, z: ZeroDivision) -> f64 {
        ratio(self.fp, self.fp + self.tn, z)
    }
    /// FNR = FN / (FN + TP).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.fnr(Zero), 1.0 / 3.0); // 3 / (3 + 6)
    /// ```
    pub fn fnr(&self, z: ZeroDivision) -> f64 {
        ratio(self.fn_, self.fn_ + self.tp, z)
    }
    /// FDR = FP / (FP + TP) = 1 − precision: the "error" the paper's union code prints, and for a
    /// region P(y = −1 | x in region).
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.fdr(Zero), 0.25); // 2 / (2 + 6)
    /// assert_eq!(c.fdr(Zero), 1.0 - c.precision(Zero));
    /// ```
    pub fn fdr(&self, z: ZeroDivision) -> f64 {
        ratio(self.fp, self.fp + self.tp, z)
    }
    /// FP / N: for a region, the joint rate P(y = −1 and x in region) that PS and CP bound by ε.
    ///
    /// ```
    /// use vocab::{Confusion, ZeroDivision::*};
    /// let c = Confusion { tp: 6, fp: 2, tn: 9, fn_: 3 };
    /// assert_eq!(c.joint_fp_rate(Zero), 0.1); // 2 / 20
    /// ```
    pub fn joint_fp_rate(&self, z: ZeroDivision) -> f64 {
        ratio(self.fp, self.n(), z)
    }
}
