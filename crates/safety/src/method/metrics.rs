//! Rates of a region's confusion counts as `metrics.csv` writes them. Positive class = +1 = the
//! good outcome (safe / efficient / compliant): a point predicted positive is inside the safety
//! region. A rate with a zero denominator is NaN here (`metrics.csv` documents it).

pub use vocab::Confusion;
use vocab::ZeroDivision;

const Z: ZeroDivision = ZeroDivision::Nan;

/// The eight rates in `metrics.csv` column order: ACC, F1, PPV, NPV, TPR, TNR, FPR, FNR.
///
/// ```
/// let c = safety::Confusion { tp: 3, fp: 1, tn: 4, fn_: 2 };
/// assert_eq!(safety::metrics::rates(&c)[2], ("PPV", 0.75));
/// ```
pub fn rates(c: &Confusion) -> [(&'static str, f64); 8] {
    [
        ("ACC", c.accuracy(Z)),
        ("F1", c.f1(Z)),
        ("PPV", c.precision(Z)),
        ("NPV", c.npv(Z)),
        ("TPR", c.tpr(Z)),
        ("TNR", c.tnr(Z)),
        ("FPR", c.fpr(Z)),
        ("FNR", c.fnr(Z)),
    ]
}

/// FP / N: the joint rate P(y = -1 and x in region) that PS and CP guarantee <= eps.
pub fn joint_bad_in_region(c: &Confusion) -> f64 {
    c.joint_fp_rate(Z)
}

/// FP / (TP + FP): P(y = -1 | x in region), as the paper's text writes the guarantee.
pub fn bad_given_region(c: &Confusion) -> f64 {
    c.fdr(Z)
}
