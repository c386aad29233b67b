//! Interpretable rules: rule algebra, SkopeRules (global rules) and Anchors (local rules).

pub mod algebra;
pub mod anchors;
pub mod skope;

pub use algebra::{
    Condition, Confusion, FlatRows, Op, Rows, Rule, RuleError, RuleMetrics, RuleSet,
};
