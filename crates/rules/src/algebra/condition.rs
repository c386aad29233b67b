//! One threshold condition on a named feature.

use super::format::python_float_repr;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Comparison of a condition: `Le` is `x <= t` (a CART left branch, an upper bound), `Gt` is
/// `x > t` (a right branch, a lower bound).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Op {
    #[serde(rename = "<=")]
    Le,
    #[serde(rename = ">")]
    Gt,
}

impl Op {
    /// The operator as printed in rules.
    pub fn symbol(self) -> &'static str {
        match self {
            Op::Le => "<=",
            Op::Gt => ">",
        }
    }

    /// Whether `value op threshold` holds (false for NaN).
    #[inline]
    pub fn holds(self, value: f64, threshold: f64) -> bool {
        match self {
            Op::Le => value <= threshold,
            Op::Gt => value > threshold,
        }
    }
}

/// `x[feature] op threshold`, where `feature` is the column index and `name` its display name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Condition {
    pub feature: usize,
    pub name: String,
    pub op: Op,
    pub threshold: f64,
}

impl Condition {
    pub fn new(feature: usize, name: impl Into<String>, op: Op, threshold: f64) -> Self {
        Condition {
            feature,
            name: name.into(),
            op,
            threshold,
        }
    }

    /// Whether the condition holds on `row` (false if the row is too short or the value is NaN).
    #[inline]
    pub fn holds(&self, row: &[f64]) -> bool {
        row.get(self.feature)
            .is_some_and(|&v| self.op.holds(v, self.threshold))
    }

    /// The condition with the opposite operator (the complement, up to NaN).
    pub fn negated(&self) -> Condition {
        let op = match self.op {
            Op::Le => Op::Gt,
            Op::Gt => Op::Le,
        };
        Condition { op, ..self.clone() }
    }

    /// Display with the threshold rounded to `decimals` (None = full Python-repr precision).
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
