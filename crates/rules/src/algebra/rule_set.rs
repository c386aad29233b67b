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
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// let r = Rule::parse("x > 1", &["x"]).unwrap();
    /// let set = RuleSet::new(vec![r.clone(), r]);
    /// assert_eq!(set.len(), 2); // duplicates are kept
    /// ```
    pub fn new(rules: Vec<Rule>) -> Self {
        RuleSet { rules }
    }

    /// Number of rules.
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// assert_eq!(RuleSet::new(vec![Rule::always()]).len(), 1);
    /// ```
    pub fn len(&self) -> usize {
        self.rules.len()
    }

    /// Whether the set has no rule (and so never fires).
    ///
    /// ```
    /// use rules::RuleSet;
    /// let empty = RuleSet::default();
    /// assert!(empty.is_empty() && !empty.fires(&[1.0]));
    /// assert_eq!(empty.to_string(), "false");
    /// ```
    pub fn is_empty(&self) -> bool {
        self.rules.is_empty()
    }

    /// Adds a rule unless an equal (canonical) rule is already present; returns whether it was added.
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// let mut set = RuleSet::default();
    /// assert!(set.insert_unique(Rule::parse("x > 1 and x <= 2", &["x"]).unwrap()));
    /// // The same canonical rule written differently is not added again.
    /// assert!(!set.insert_unique(Rule::parse("x <= 2 and x > 1", &["x"]).unwrap()));
    /// assert_eq!(set.len(), 1);
    /// ```
    pub fn insert_unique(&mut self, rule: Rule) -> bool {
        if self.rules.contains(&rule) {
            false
        } else {
            self.rules.push(rule);
            true
        }
    }

    /// Whether at least one rule fires on `row`.
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// let set = RuleSet::new(vec![
    ///     Rule::parse("x > 1", &["x"]).unwrap(),
    ///     Rule::parse("x <= -1", &["x"]).unwrap(),
    /// ]);
    /// assert_eq!(
    ///     [-2.0, 0.0, 2.0].map(|v| set.fires(&[v])),
    ///     [true, false, true]
    /// );
    /// ```
    #[inline]
    pub fn fires(&self, row: &[f64]) -> bool {
        self.rules.iter().any(|r| r.fires(row))
    }

    /// Number of rules firing on `row` (skope-rules' `rules_vote`).
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// let names = ["x"];
    /// let set = RuleSet::new(vec![
    ///     Rule::parse("x > 1", &names).unwrap(),
    ///     Rule::parse("x > 2", &names).unwrap(),
    ///     Rule::parse("x <= 0", &names).unwrap(),
    /// ]);
    /// assert_eq!([0.0, 1.5, 3.0].map(|v| set.votes(&[v])), [1, 1, 2]);
    /// ```
    pub fn votes(&self, row: &[f64]) -> usize {
        self.rules.iter().filter(|r| r.fires(row)).count()
    }

    /// Checks every rule against a data width.
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// let set = RuleSet::new(vec![
    ///     Rule::parse("x > 1", &["x", "y"]).unwrap(),
    ///     Rule::parse("y > 1", &["x", "y"]).unwrap(),
    /// ]);
    /// assert!(set.check_width(2).is_ok());
    /// assert!(set.check_width(1).is_err()); // the second rule uses column 1
    /// ```
    pub fn check_width(&self, n_features: usize) -> Result<(), RuleError> {
        self.rules
            .iter()
            .try_for_each(|r| r.check_width(n_features))
    }

    /// OR-prediction for every row of `data`.
    ///
    /// ```
    /// use rules::{Rule, RuleSet};
    /// let names = ["x", "y"];
    /// let set = RuleSet::new(vec![
    ///     Rule::parse("x > 1", &names).unwrap(),
    ///     Rule::parse("y > 1", &names).unwrap(),
    /// ]);
    /// let rows = vec![vec![2.0, 0.0], vec![0.0, 2.0], vec![0.0, 0.0]];
    /// assert_eq!(set.evaluate(&rows).unwrap(), [true, true, false]);
    /// assert!(set.evaluate(&vec![vec![2.0]]).is_err()); // rows narrower than the rules
    /// ```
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
