//! Interpretable rules: rule algebra, SkopeRules (global rules) and Anchors (local rules).
//!
//! Conventions shared by the three modules: a condition is `x[feature] <= t` or `x[feature] > t`
//! (NaN satisfies neither); labels are ±1 with +1 = the good outcome (safe / efficient /
//! compliant), and every metric names its positive class (SkopeRules: the class the model scopes;
//! Anchors' unions: +1). Ratios with a zero denominator are 0 ([`RULE_ZERO_DIVISION`]).
//! Thresholds are in the unit of their feature (nats for entropy features).
//!
//! - [`algebra`]: [`Condition`], [`Rule`] (a canonical conjunction), [`RuleSet`] (a disjunction),
//!   their evaluation on [`Rows`] and the paper's [`rule_metrics`].
//! - [`skope`]: [`skope::SkopeRules`] (skope-rules 1.0.1, bit for bit) and the paper's search.
//! - [`anchors`]: [`anchors::AnchorExplainer`] (anchor-exp 0.0.2.0 semantics) and the paper's
//!   union of the border points' anchors ([`anchors::union`]).

#![warn(missing_docs)]

pub mod algebra;
pub mod anchors;
pub mod skope;

pub use algebra::{
    Condition, Confusion, FlatRows, Op, RULE_ZERO_DIVISION, Rows, Rule, RuleError, RuleMetrics,
    RuleSet, confusion_from_flags, confusion_from_pm1, rule_metrics,
};
