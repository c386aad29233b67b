//! A disjunction of rules.

use super::data::Rows;
use super::error::RuleError;
use super::rule::Rule;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A logical OR of rules (in the given order; duplicates are allowed, they change nothing).
/// The empty set never fires.
///
/// ```
/// use rules::{Rule, RuleSet};
///
/// let names = ["x", "y"];
/// let set = RuleSet::new(vec![
///     Rule::parse("x > 1", &names).unwrap(),
///     Rule::parse("y <= 0 and x > 0", &names).unwrap(),
/// ]);
/// let rows = vec![vec![2.0, 5.0], vec![0.5, -1.0], vec![0.5, 5.0]];
/// assert_eq!(set.evaluate(&rows).unwrap(), [true, true, false]);
/// assert_eq!(set.votes(&[2.0, -1.0]), 2);
/// assert_eq!(set.to_string(), "(x > 1.0) or (x > 0.0 and y <= 0.0)");
/// assert!(!RuleSet::default().fires(&[2.0, 5.0]));
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct RuleSet {
    /// The disjuncts, in evaluation and display order.
    pub rules: Vec<Rule>,
}

impl RuleSet {
    /// The OR of `rules`, kept as given (no de-duplication).
    pub fn new(rules: Vec<Rule>) -> Self {
        RuleSet { rules }
    }

    /// Number of rules.
    pub fn len(&self) -> usize {
        self.rules.len()
    }

    /// Whether the set has no rule (and so never fires).
    pub fn is_empty(&self) -> bool {
        self.rules.is_empty()
    }

    /// Adds a rule unless an equal (canonical) rule is already present; returns whether it was added.
    pub fn insert_unique(&mut self, rule: Rule) -> bool {
        if self.rules.contains(&rule) {
            false
        } else {
            self.rules.push(rule);
            true
        }
    }

    /// Whether at least one rule fires on `row`.
    #[inline]
    pub fn fires(&self, row: &[f64]) -> bool {
        self.rules.iter().any(|r| r.fires(row))
    }

    /// Number of rules firing on `row` (skope-rules' `rules_vote`).
    pub fn votes(&self, row: &[f64]) -> usize {
        self.rules.iter().filter(|r| r.fires(row)).count()
    }

    /// Checks every rule against a data width.
    pub fn check_width(&self, n_features: usize) -> Result<(), RuleError> {
        self.rules
            .iter()
            .try_for_each(|r| r.check_width(n_features))
    }

    /// OR-prediction for every row of `data`.
    pub fn evaluate<R: Rows + ?Sized>(&self, data: &R) -> Result<Vec<bool>, RuleError> {
        if let Some(w) = data.width()? {
            self.check_width(w)?;
        }
        Ok((0..data.n_rows())
            .map(|i| self.fires(data.row(i)))
            .collect())
    }
}

impl fmt::Display for RuleSet {
    /// Rules in parentheses joined by ` or ` (`false` when empty).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.rules.is_empty() {
            return f.write_str("false");
        }
        let parts: Vec<String> = self.rules.iter().map(|r| format!("({r})")).collect();
        f.write_str(&parts.join(" or "))
    }
}
