//! Interpretable rules: rule algebra, SkopeRules (global rules) and Anchors (local rules).

pub mod algebra;
pub mod anchors;
pub mod skope;

pub use algebra::{
    Condition, Confusion, FlatRows, Op, RULE_ZERO_DIVISION, Rows, Rule, RuleError, RuleMetrics,
    RuleSet, confusion_from_flags, confusion_from_pm1, rule_metrics,
};
