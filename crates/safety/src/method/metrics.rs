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
///
/// ```
/// use safety::{Confusion, metrics::joint_bad_in_region};
/// // 1 bad run inside the region out of 10 test runs.
/// assert_eq!(
///     joint_bad_in_region(&Confusion {
///         tp: 3,
///         fp: 1,
///         tn: 4,
///         fn_: 2
///     }),
///     0.1
/// );
/// assert!(joint_bad_in_region(&Confusion::default()).is_nan()); // 0/0
/// ```
pub fn joint_bad_in_region(c: &Confusion) -> f64 {
    c.joint_fp_rate(Z)
}

/// FP / (TP + FP): P(y = -1 | x in region), as the paper's text writes the guarantee.
///
/// ```
/// use safety::{Confusion, metrics::bad_given_region};
/// // 1 bad run among the 4 runs inside the region.
/// assert_eq!(
///     bad_given_region(&Confusion {
///         tp: 3,
///         fp: 1,
///         tn: 4,
///         fn_: 2
///     }),
///     0.25
/// );
/// // An empty region (no point predicted +1): 0/0 is NaN.
/// assert!(
///     bad_given_region(&Confusion {
///         tp: 0,
///         fp: 0,
///         tn: 4,
///         fn_: 2
///     })
///     .is_nan()
/// );
/// ```
pub fn bad_given_region(c: &Confusion) -> f64 {
    c.fdr(Z)
}
