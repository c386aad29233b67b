//! Confusion counts and rates. Positive class = +1 = the good outcome (safe / efficient /
//! compliant): a point predicted positive is inside the safety region.

use serde::Serialize;

/// Confusion counts with positive = +1 (good outcome).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Confusion {
    /// True +1 predicted +1 (good runs inside the region).
    pub tp: usize,
    /// True -1 predicted +1 (bad runs inside the region: what eps controls).
    pub fp: usize,
    /// True -1 predicted -1.
    pub tn: usize,
    /// True +1 predicted -1.
    pub fn_: usize,
}

fn ratio(a: usize, b: usize) -> f64 {
    if b == 0 {
        f64::NAN
    } else {
        a as f64 / b as f64
    }
}

impl Confusion {
    /// Counts from true ±1 labels and predictions (true = predicted +1, i.e. inside the region).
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

    pub fn n(&self) -> usize {
        self.tp + self.fp + self.tn + self.fn_
    }
    /// (TP + TN) / N.
    pub fn acc(&self) -> f64 {
        ratio(self.tp + self.tn, self.n())
    }
    /// 2 TP / (2 TP + FP + FN).
    pub fn f1(&self) -> f64 {
        ratio(2 * self.tp, 2 * self.tp + self.fp + self.fn_)
    }
    /// TP / (TP + FP).
    pub fn ppv(&self) -> f64 {
        ratio(self.tp, self.tp + self.fp)
    }
    /// TN / (TN + FN).
    pub fn npv(&self) -> f64 {
        ratio(self.tn, self.tn + self.fn_)
    }
    /// TP / (TP + FN).
    pub fn tpr(&self) -> f64 {
        ratio(self.tp, self.tp + self.fn_)
    }
    /// TN / (TN + FP).
    pub fn tnr(&self) -> f64 {
        ratio(self.tn, self.tn + self.fp)
    }
    /// FP / (FP + TN): fraction of bad runs placed in the region.
    pub fn fpr(&self) -> f64 {
        ratio(self.fp, self.fp + self.tn)
    }
    /// FN / (FN + TP).
    pub fn fnr(&self) -> f64 {
        ratio(self.fn_, self.fn_ + self.tp)
    }
    /// FP / N: the joint rate P(y = -1 and x in region) that PS and CP guarantee <= eps.
    pub fn joint_bad_in_region(&self) -> f64 {
        ratio(self.fp, self.n())
    }
    /// FP / (TP + FP): P(y = -1 | x in region), as the paper's text writes the guarantee.
    pub fn bad_given_region(&self) -> f64 {
        ratio(self.fp, self.tp + self.fp)
    }

    /// The eight rates in `metrics.csv` column order: ACC, F1, PPV, NPV, TPR, TNR, FPR, FNR.
    pub fn rates(&self) -> [(&'static str, f64); 8] {
        [
            ("ACC", self.acc()),
            ("F1", self.f1()),
            ("PPV", self.ppv()),
            ("NPV", self.npv()),
            ("TPR", self.tpr()),
            ("TNR", self.tnr()),
            ("FPR", self.fpr()),
            ("FNR", self.fnr()),
        ]
    }
}
