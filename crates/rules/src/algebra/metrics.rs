//! Confusion counts of a rule (or rule set) against labels, and the paper's rule metrics.
//!
//! "Positive" means "the rule fires" on the prediction side and "the label is the positive class"
//! on the truth side. The counts are the shared [`vocab::Confusion`].

use super::error::RuleError;
use serde::{Deserialize, Serialize};

pub use vocab::Confusion;
use vocab::ZeroDivision;

/// The 0/0 rule of every rule ratio: a zero denominator gives 0 (scikit-learn's
/// `zero_division=0`), e.g. the coverage of a rule on data without a positive row.
pub const Z: ZeroDivision = ZeroDivision::Zero;

/// Counts from predicted flags (rule fires) and true flags (row is of the positive class); the two
/// must have the same length.
///
/// ```
/// use rules::confusion_from_flags;
/// // (fires, positive): (T,T) TP, (F,T) FN, (T,F) FP.
/// let c = confusion_from_flags(&[true, false, true], &[true, true, false]).unwrap();
/// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (1, 1, 0, 1));
/// assert_eq!(
///     confusion_from_flags(&[true, false], &[true, true, false]).unwrap_err().to_string(),
///     "2 predictions but 3 labels"
/// );
/// ```
pub fn confusion_from_flags(predicted: &[bool], actual: &[bool]) -> Result<Confusion, RuleError> {
    if predicted.len() != actual.len() {
        return Err(RuleError::LengthMismatch {
            predictions: predicted.len(),
            labels: actual.len(),
        });
    }
    Ok(Confusion::from_flags(predicted, actual))
}

/// Counts against ±1 labels, `positive` being +1 or −1 (the class the rule is meant to scope).
/// Errors on any label other than ±1.
///
/// ```
/// use rules::confusion_from_pm1;
/// // A rule scoping the bad outcome: positive = -1.
/// let fired = [true, true, true, false];
/// let c = confusion_from_pm1(&fired, &[-1i8, -1, 1, 1], -1).unwrap();
/// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (2, 1, 1, 0));
/// // Float labels work too; anything but +1 / -1 is an error.
/// let err = confusion_from_pm1(&fired, &[1.0, 0.0, -1.0, 1.0], 1.0).unwrap_err();
/// assert_eq!(err.to_string(), "label at row 1 is 0, expected +1 or -1");
/// ```
pub fn confusion_from_pm1<T: Copy + Into<f64>>(
    predicted: &[bool],
    labels: &[T],
    positive: T,
) -> Result<Confusion, RuleError> {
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
    confusion_from_flags(predicted, &actual)
}

/// The paper's rule metrics of `c`: coverage C = TP/(TP+FN), error E = FP/(TN+FP), relevance
/// C·(1 − E), precision, and the union code's "error" FP/(FP+TP); fractions in [0, 1], 0 for a
/// zero denominator ([`RULE_ZERO_DIVISION`](crate::RULE_ZERO_DIVISION)).
///
/// ```
/// use rules::{Condition, Op, Rule, confusion_from_pm1, rule_metrics};
///
/// // Labels ±1, +1 = the good outcome; the rule scopes the +1 class.
/// let x = vec![vec![0.1], vec![0.6], vec![0.9], vec![0.7], vec![0.2]];
/// let y = [1, 1, -1, 1, -1];
/// let rule = Rule::single(Condition::new(0, "x", Op::Gt, 0.5));
/// let fired = rule.evaluate(&x).unwrap(); // rows 1, 2, 3
/// let c = confusion_from_pm1(&fired, &y, 1).unwrap();
/// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (2, 1, 1, 1));
/// let m = rule_metrics(&c);
/// assert_eq!((m.coverage, m.error_fpr, m.relevance), (2.0 / 3.0, 0.5, 1.0 / 3.0));
/// assert_eq!((m.precision, m.error_fdr), (2.0 / 3.0, 1.0 / 3.0));
/// ```
pub fn rule_metrics(c: &Confusion) -> RuleMetrics {
    let coverage = c.tpr(Z);
    let error_fpr = c.fpr(Z);
    RuleMetrics {
        confusion: *c,
        coverage,
        error_fpr,
        relevance: coverage * (1.0 - error_fpr),
        precision: c.precision(Z),
        error_fdr: c.fdr(Z),
    }
}

/// The paper's rule metrics with their confusion counts.
///
/// ```
/// use rules::{Confusion, rule_metrics};
/// // TP 3, FP 1, TN 3, FN 1: C = 3/4, E = 1/4, relevance 3/4 * 3/4, precision 3/4, FDR 1/4.
/// let m = rule_metrics(&Confusion { tp: 3, fp: 1, tn: 3, fn_: 1 });
/// assert_eq!((m.coverage, m.error_fpr, m.relevance), (0.75, 0.25, 0.5625));
/// assert_eq!((m.precision, m.error_fdr), (0.75, 0.25));
/// // A rule that never fires on data without positives: every ratio is 0/0 = 0.
/// let none = rule_metrics(&Confusion { tp: 0, fp: 0, tn: 5, fn_: 0 });
/// assert_eq!((none.coverage, none.precision, none.error_fdr), (0.0, 0.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RuleMetrics {
    /// The counts the ratios are computed from (positive = the class the rule scopes).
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
