//! Interpretable rules: rule algebra, SkopeRules (global rules) and Anchors (local rules).

pub mod anchors;
