//! Rule algebra: threshold conditions on named features, conjunctive rules in canonical form, rule
//! sets (disjunctions), their evaluation on feature matrices, and the paper's rule metrics.
//!
//! Conventions: a condition is `x[feature] <= threshold` or `x[feature] > threshold` (the two ops
//! CART and the paper use; NaN satisfies neither). Labels are ±1 with +1 = the good outcome
//! (safe / efficient / compliant); metrics are computed against a chosen positive class.

mod condition;
mod data;
mod error;
mod format;
mod metrics;
mod parse;
mod rule;
mod rule_set;

pub use condition::{Condition, Op};
pub use data::{FlatRows, Rows};
pub use error::RuleError;
pub use format::python_float_repr;
pub use metrics::{
    Confusion, RuleMetrics, Z as RULE_ZERO_DIVISION, confusion_from_flags, confusion_from_pm1,
    rule_metrics,
};
pub use rule::{Interval, Rule};
pub use rule_set::RuleSet;
