//! One threshold condition on a named feature.

use super::format::python_float_repr;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Comparison of a condition: `Le` is `x <= t` (a CART left branch, an upper bound), `Gt` is
/// `x > t` (a right branch, a lower bound).
///
/// ```
/// use rules::Op;
/// assert!(Op::Le.holds(1.0, 1.0) && !Op::Gt.holds(1.0, 1.0)); // a tie goes left (<=)
/// assert!(!Op::Le.holds(f64::NAN, 1.0) && !Op::Gt.holds(f64::NAN, 1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Op {
    /// `x <= threshold`; serialised as `"<="`.
    #[serde(rename = "<=")]
    Le,
    /// `x > threshold`; serialised as `">"`.
    #[serde(rename = ">")]
    Gt,
}

impl Op {
    /// The operator as printed in rules.
    ///
    /// ```
    /// use rules::Op;
    /// assert_eq!((Op::Le.symbol(), Op::Gt.symbol()), ("<=", ">"));
    /// ```
    pub fn symbol(self) -> &'static str {
        match self {
            Op::Le => "<=",
            Op::Gt => ">",
        }
    }

    /// Whether `value op threshold` holds (false for NaN).
    ///
    /// ```
    /// use rules::Op;
    /// assert!(Op::Le.holds(2.5, 2.68));
    /// assert!(Op::Gt.holds(2.7, 2.68));
    /// assert!(!Op::Gt.holds(2.68, 2.68)); // strict
    /// ```
    #[inline]
    pub fn holds(self, value: f64, threshold: f64) -> bool {
        match self {
            Op::Le => value <= threshold,
            Op::Gt => value > threshold,
        }
    }
}

/// `x[feature] op threshold`, where `feature` is the column index and `name` its display name.
/// A NaN value satisfies neither `<=` nor `>`, so a condition and its [`negated`](Self::negated)
/// form are complements only on non-NaN values.
///
/// ```
/// use rules::{Condition, Op};
///
/// let c = Condition::new(1, "meanEntropy", Op::Gt, 2.68);
/// assert!(c.holds(&[0.0, 2.7]));
/// assert!(!c.holds(&[0.0, 2.68])); // strict
/// assert!(!c.holds(&[0.0, f64::NAN]) && !c.negated().holds(&[0.0, f64::NAN]));
/// assert!(!c.holds(&[0.0])); // the row has no column 1
/// assert_eq!(c.to_string(), "meanEntropy > 2.68");
/// assert_eq!(c.negated().display_with(Some(1)), "meanEntropy <= 2.7");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Condition {
    /// Column index of the feature in the rows the condition is evaluated on.
    pub feature: usize,
    /// Display name of the feature (only used for printing; evaluation uses `feature`).
    pub name: String,
    /// The comparison.
    pub op: Op,
    /// The threshold, in the feature's unit; finite for every parsed or fitted rule.
    pub threshold: f64,
}

impl Condition {
    /// `x[feature] op threshold`, printed with `name`.
    ///
    /// ```
    /// use rules::{Condition, Op};
    /// let c = Condition::new(2, "tau", Op::Le, 0.5);
    /// assert_eq!((c.feature, c.name.as_str(), c.op, c.threshold), (2, "tau", Op::Le, 0.5));
    /// ```
    pub fn new(feature: usize, name: impl Into<String>, op: Op, threshold: f64) -> Self {
        Condition {
            feature,
            name: name.into(),
            op,
            threshold,
        }
    }

    /// Whether the condition holds on `row` (false if the row is too short or the value is NaN).
    ///
    /// ```
    /// use rules::{Condition, Op};
    /// let c = Condition::new(1, "eta", Op::Le, 0.5);
    /// assert!(c.holds(&[9.0, 0.5])); // x[1] = 0.5 <= 0.5
    /// assert!(!c.holds(&[9.0, 0.6]));
    /// assert!(!c.holds(&[0.1])); // no column 1
    /// ```
    #[inline]
    pub fn holds(&self, row: &[f64]) -> bool {
        row.get(self.feature)
            .is_some_and(|&v| self.op.holds(v, self.threshold))
    }

    /// The condition with the opposite operator (the complement, up to NaN).
    ///
    /// ```
    /// use rules::{Condition, Op};
    /// let c = Condition::new(0, "x", Op::Le, 1.0);
    /// assert_eq!(c.negated(), Condition::new(0, "x", Op::Gt, 1.0));
    /// // On non-NaN values exactly one of the two holds.
    /// for v in [0.0, 1.0, 2.0] {
    ///     assert!(c.holds(&[v]) != c.negated().holds(&[v]));
    /// }
    /// ```
    pub fn negated(&self) -> Condition {
        let op = match self.op {
            Op::Le => Op::Gt,
            Op::Gt => Op::Le,
        };
        Condition { op, ..self.clone() }
    }

    /// Display with the threshold rounded to `decimals` (None = full Python-repr precision).
    ///
    /// ```
    /// use rules::{Condition, Op};
    /// let c = Condition::new(0, "meanEntropy", Op::Gt, 2.675175);
    /// assert_eq!(c.display_with(None), "meanEntropy > 2.675175");
    /// assert_eq!(c.display_with(Some(2)), "meanEntropy > 2.68");
    /// assert_eq!(
    ///     Condition::new(0, "x", Op::Le, 3.0).display_with(None),
    ///     "x <= 3.0"
    /// ); // Python repr
    /// ```
    pub fn display_with(&self, decimals: Option<usize>) -> String {
        format!(
            "{} {} {}",
            self.name,
            self.op.symbol(),
            fmt_value(self.threshold, decimals)
        )
    }
}

pub(crate) fn fmt_value(v: f64, decimals: Option<usize>) -> String {
    match decimals {
        Some(d) => format!("{v:.d$}"),
        None => python_float_repr(v),
    }
}

impl fmt::Display for Condition {
    /// `name op threshold`, e.g. `meanEntropy > 2.68`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.display_with(None))
    }
}
