//! The paper's published numbers (Toscano-Duran et al., XAI 2025, `paper/paper.tex`), hard-coded as
//! reference data for the "paper" column of the report. Percentages are in % as printed; where the
//! paper's LaTeX computes a value (Table 1 averages two models with `\pgfmathparse`), the same
//! formula is written here. Confusion counts are the notebook outputs recorded in
//! `docs/paper-pipeline.md` (§5.4, §9, §10.3), which the paper's percentages are derived from.
//! Region methods are typed ([`Method`]); the report prints their [`Method::label`].

pub use crate::results::Method;

/// ACC, F1, TPR, FPR, FNR, TNR in %, positive = the model's target class.
///
/// ```
/// use report::paper::TABLE2;
/// // The paper's rates are percentages: FNR = 100 − TPR and TNR = 100 − FPR, up to rounding.
/// for row in TABLE2 {
///     let r = row.rates;
///     assert!((r.fnr + r.tpr - 100.0).abs() < 0.2 && (r.tnr + r.fpr - 100.0).abs() < 0.2);
/// }
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// Accuracy (TP+TN)/N.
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

/// Metric names in the order of [`Rates::values`].
pub const RATE_NAMES: [&str; 6] = ["ACC", "F1", "TPR", "FPR", "FNR", "TNR"];

impl Rates {
    /// The six rates in the order of [`RATE_NAMES`].
    ///
    /// ```
    /// use report::paper::{RATE_NAMES, Rates};
    /// let r = Rates { acc: 1.0, f1: 2.0, tpr: 3.0, fpr: 4.0, fnr: 5.0, tnr: 6.0 };
    /// assert_eq!(r.values(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    /// assert_eq!(RATE_NAMES[r.values().iter().position(|&v| v == 3.0).unwrap()], "TPR");
    /// ```
    pub fn values(&self) -> [f64; 6] {
        [self.acc, self.f1, self.tpr, self.fpr, self.fnr, self.tnr]
    }
}

/// Table 1 (`tab:comparisonSkrules`): SkopeRules, collision target, mean of the "collision" and
/// "no collision" models' metrics (the LaTeX averages the two; see spec §5.4).
///
/// ```
/// use report::paper::TABLE1;
/// assert_eq!(TABLE1.map(|r| r.features), ["behaviour parameters", "topological"]);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct SkopeRow {
    /// Feature set ("behaviour parameters" or "topological").
    pub features: &'static str,
    /// Rules of the two models together.
    pub rules: usize,
    /// The two models' mean rates, in %.
    pub rates: Rates,
}

/// Table 1. Behaviour FPR/TNR use TNR 0.7532 as the LaTeX does (the counts give 0.7573, spec §15).
pub const TABLE1: [SkopeRow; 2] = [
    SkopeRow {
        features: "behaviour parameters",
        rules: 4 + 5,
        rates: Rates {
            acc: (0.738 + 0.835) / 2.0 * 100.0,
            f1: (0.6507 + 0.8515) / 2.0 * 100.0,
            tpr: (0.5105 + 0.9061) / 2.0 * 100.0,
            fpr: 100.0 - (0.9464 + 0.7532) / 2.0 * 100.0,
            fnr: 100.0 - (0.5105 + 0.9061) / 2.0 * 100.0,
            tnr: (0.9464 + 0.7532) / 2.0 * 100.0,
        },
    },
    SkopeRow {
        features: "topological",
        rules: 11 + 9,
        rates: Rates {
            acc: (0.837 + 0.855) / 2.0 * 100.0,
            f1: (0.8137 + 0.8776) / 2.0 * 100.0,
            tpr: (0.8416 + 0.9012) / 2.0 * 100.0,
            fpr: 100.0 - (0.8336 + 0.7919) / 2.0 * 100.0,
            fnr: 100.0 - (0.8416 + 0.9012) / 2.0 * 100.0,
            tnr: (0.8336 + 0.7919) / 2.0 * 100.0,
        },
    },
];

/// Deadlock SkopeRules, in the text after Table 3: "18 rules, 88.6 % accuracy, 89 % F1-score,
/// 93 % TPR, and 84 % TNR" (FPR/FNR not given).
pub const DEADLOCK_SKOPE_RULES: usize = 18;
/// (ACC, F1, TPR, TNR) of the deadlock SkopeRules, in %.
pub const DEADLOCK_SKOPE: [(&str, f64); 4] =
    [("ACC", 88.6), ("F1", 89.0), ("TPR", 93.0), ("TNR", 84.0)];

/// One safety-region row: features, method, ρ_ε as printed, rates in %.
///
/// ```
/// use report::paper::{Method, TABLE2};
/// let cp: Vec<_> = TABLE2.iter().filter(|r| r.method == Method::Cp).collect();
/// assert_eq!(cp.len(), 2); // behaviour and topological
/// ```
#[derive(Debug, Clone, Copy)]
pub struct RegionRow {
    /// Feature set ("behaviour parameters" or "topological").
    pub features: &'static str,
    /// PS (probabilistic scaling), CP (conformal prediction) or classic (plain SVM).
    pub method: Method,
    /// The region's score offset ρ_ε, as printed (0 for the classic SVM).
    pub rho: f64,
    /// Rates in %, positive = +1 (no collision).
    pub rates: Rates,
}

/// Table 2 (`tab:safetyregionsComparison`, ε = 0.1), collision target.
pub const TABLE2: [RegionRow; 4] = [
    RegionRow {
        features: "behaviour parameters",
        method: Method::Ps,
        rho: 0.48,
        rates: Rates {
            acc: 77.9,
            f1: 77.0,
            tpr: 67.8,
            fpr: 9.9,
            fnr: 32.1,
            tnr: 90.1,
        },
    },
    RegionRow {
        features: "behaviour parameters",
        method: Method::Cp,
        rho: 0.44,
        rates: Rates {
            acc: 78.5,
            f1: 77.8,
            tpr: 69.0,
            fpr: 10.1,
            fnr: 31.0,
            tnr: 89.9,
        },
    },
    RegionRow {
        features: "topological",
        method: Method::Ps,
        rho: 0.42,
        rates: Rates {
            acc: 79.8,
            f1: 81.6,
            tpr: 74.3,
            fpr: 11.9,
            fnr: 25.7,
            tnr: 88.1,
        },
    },
    RegionRow {
        features: "topological",
        method: Method::Cp,
        rho: 0.21,
        rates: Rates {
            acc: 83.7,
            f1: 86.2,
            tpr: 84.1,
            fpr: 16.9,
            fnr: 15.9,
            tnr: 83.1,
        },
    },
];

/// The classic SVM before error control, in the text before Table 2 (collision target).
pub const CLASSIC_SVM: [RegionRow; 2] = [
    RegionRow {
        features: "behaviour parameters",
        method: Method::Classic,
        rho: 0.0,
        rates: Rates {
            acc: 78.2,
            f1: 80.6,
            tpr: 82.8,
            fpr: 27.3,
            fnr: 17.2,
            tnr: 72.7,
        },
    },
    RegionRow {
        features: "topological",
        method: Method::Classic,
        rho: 0.0,
        rates: Rates {
            acc: 85.0,
            f1: 88.1,
            tpr: 91.6,
            fpr: 25.0,
            fnr: 8.4,
            tnr: 75.0,
        },
    },
];

/// Deadlock safety regions, in the text after Table 3: (method, ρ_ε, ACC, F1, TPR, TNR); the
/// classic row has no ρ_ε printed (it is 0 by construction).
pub const DEADLOCK_REGIONS: [(Method, f64, f64, f64, f64, f64); 3] = [
    (Method::Classic, 0.0, 86.0, 82.3, 74.7, 94.7),
    (Method::Ps, -0.12, 87.2, 84.6, 80.1, 92.7),
    (Method::Cp, 0.17, 83.6, 77.9, 66.0, 97.3),
];

/// Confusion counts on the 1000 test rows (positive = +1 = safe), from the notebooks
/// (spec §9): (experiment, method, ρ_ε, TP, FP, TN, FN).
pub const REGION_COUNTS: [(&str, Method, f64, u32, u32, u32, u32); 9] = [
    ("behaviour", Method::Classic, 0.0, 452, 124, 330, 94),
    ("behaviour", Method::Ps, 0.478549, 370, 45, 409, 176),
    ("behaviour", Method::Cp, 0.440986, 377, 46, 408, 169),
    ("collision", Method::Classic, 0.0, 553, 99, 297, 51),
    ("collision", Method::Ps, 0.423407, 449, 47, 349, 155),
    ("collision", Method::Cp, 0.213132, 508, 67, 329, 96),
    ("deadlock", Method::Classic, 0.0, 327, 30, 532, 111),
    ("deadlock", Method::Ps, -0.119008, 351, 41, 521, 87),
    ("deadlock", Method::Cp, 0.168900, 289, 15, 547, 149),
];

/// SkopeRules confusion counts per model on test (spec §5.4): (experiment, target class,
/// rules, TP, FP, TN, FN); positive = the model's target class.
pub const SKOPE_COUNTS: [(&str, &str, usize, u32, u32, u32, u32); 6] = [
    ("behaviour", "collision", 4, 244, 28, 494, 234),
    ("behaviour", "no collision", 5, 473, 116, 362, 49),
    ("collision", "collision", 11, 356, 96, 481, 67),
    ("collision", "no collision", 9, 520, 88, 335, 57),
    ("deadlock", "deadlock", 11, 516, 65, 371, 48),
    ("deadlock", "no deadlock", 7, 414, 93, 471, 22),
];

/// One Table 3 row: anchors' union, covering and error in % against the method's labels and the
/// ground truth (covering = TP/(TP+FN), error = FP/(FP+TP), positive = +1).
///
/// ```
/// use report::paper::{Method, TABLE3};
/// assert!(TABLE3.iter().all(|r| matches!(r.method, Method::Ps | Method::Cp)));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct AnchorRow {
    /// Feature set ("behaviour parameters" or "topological").
    pub features: &'static str,
    /// The region whose border points were explained (PS or CP).
    pub method: Method,
    /// Distinct anchors in the union.
    pub anchors: usize,
    /// Covering against the region's labels, in %.
    pub method_coverage: f64,
    /// Error against the region's labels, in %.
    pub method_error: f64,
    /// Covering against the ground truth, in %.
    pub truth_coverage: f64,
    /// Error against the ground truth, in %.
    pub truth_error: f64,
}

/// Table 3 (`tab:anchorsComparison`), collision target.
pub const TABLE3: [AnchorRow; 4] = [
    AnchorRow {
        features: "behaviour parameters",
        method: Method::Ps,
        anchors: 5,
        method_coverage: 86.0,
        method_error: 36.0,
        truth_coverage: 73.0,
        truth_error: 29.0,
    },
    AnchorRow {
        features: "behaviour parameters",
        method: Method::Cp,
        anchors: 5,
        method_coverage: 85.0,
        method_error: 35.0,
        truth_coverage: 73.0,
        truth_error: 29.0,
    },
    AnchorRow {
        features: "topological",
        method: Method::Ps,
        anchors: 2,
        method_coverage: 79.0,
        method_error: 0.0,
        truth_coverage: 69.0,
        truth_error: 9.0,
    },
    AnchorRow {
        features: "topological",
        method: Method::Cp,
        anchors: 2,
        method_coverage: 100.0,
        method_error: 30.0,
        truth_coverage: 100.0,
        truth_error: 26.0,
    },
];

/// Deadlock anchors, in the text after the deadlock regions: 2 anchors for both methods;
/// PS: 91 % / 21 % (truth), 100 % / 22.5 % (method); CP: 91 % / 21 % (truth), 100 % / 40 % (method).
pub const DEADLOCK_ANCHORS: [AnchorRow; 2] = [
    AnchorRow {
        features: "topological",
        method: Method::Ps,
        anchors: 2,
        method_coverage: 100.0,
        method_error: 22.5,
        truth_coverage: 91.0,
        truth_error: 21.0,
    },
    AnchorRow {
        features: "topological",
        method: Method::Cp,
        anchors: 2,
        method_coverage: 100.0,
        method_error: 40.0,
        truth_coverage: 91.0,
        truth_error: 21.0,
    },
];

/// The anchors the paper prints (text after Table 3 and after the deadlock regions).
pub const ANCHORS_PRINTED: [(&str, Method, &str); 6] = [
    (
        "collision",
        Method::Ps,
        "meanEntropy > 2.68 OR medianEntropy > 2.68",
    ),
    (
        "collision",
        Method::Cp,
        "meanEntropy > 2.66 OR medianEntropy > 2.65",
    ),
    (
        "behaviour",
        Method::Ps,
        "Eta > 0.75, Tau <= 0.5, Tau <= 0.25, Tau <= 0.76, SafetyMargin > 0.08",
    ),
    (
        "behaviour",
        Method::Cp,
        "Eta > 0.75, Tau <= 0.5, Tau <= 0.25, Tau <= 0.76, SafetyMargin > 0.08",
    ),
    (
        "deadlock",
        Method::Ps,
        "meanEntropy <= 2.75 OR medianEntropy <= 2.75",
    ),
    (
        "deadlock",
        Method::Cp,
        "meanEntropy <= 2.75 OR medianEntropy <= 2.75",
    ),
];

/// The compliant rules, the paper's last paragraph of §5.3 (no metrics are given for them).
pub const COMPLIANT_RULES: [(Method, &str); 2] = [
    (
        Method::Ps,
        "2.68 <= meanEntropy <= 2.75 AND 2.68 <= medianEntropy <= 2.75",
    ),
    (
        Method::Cp,
        "2.66 <= meanEntropy <= 2.75 AND 2.65 <= medianEntropy <= 2.75",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    // The paper's text quotes Table 1 rounded: "84.6 % vs 78.6 %" accuracy, "87.1 % vs 70.8 %" TPR,
    // "12.9 % vs 29.2 %" FNR; the formulas above must give those values (hand check).
    #[test]
    fn table1_formulas_match_the_text() {
        assert!((TABLE1[1].rates.acc - 84.6).abs() < 0.05);
        assert!((TABLE1[0].rates.acc - 78.65).abs() < 1e-9);
        assert!((TABLE1[1].rates.tpr - 87.14).abs() < 1e-9);
        assert!((TABLE1[0].rates.fnr - 29.17).abs() < 1e-9);
        assert_eq!(TABLE1[1].rules, 20);
    }

    // Spec §9's counts must give Table 2's printed percentages (hand check of one row:
    // topological CP: ACC (508+329)/1000 = 83.7 %, TPR 508/604 = 84.1 %).
    #[test]
    fn region_counts_give_table2() {
        let (_, _, _, tp, fp, tn, fn_) = REGION_COUNTS[5];
        let (tp, fp, tn, fn_) = (tp as f64, fp as f64, tn as f64, fn_ as f64);
        assert!(((tp + tn) / 10.0 - TABLE2[3].rates.acc).abs() < 0.05);
        assert!((100.0 * tp / (tp + fn_) - TABLE2[3].rates.tpr).abs() < 0.05);
        assert!((100.0 * fp / (fp + tn) - TABLE2[3].rates.fpr).abs() < 0.05);
    }
}
