//! A conjunctive rule in canonical form.

use super::condition::{Condition, Op, fmt_value};
use super::data::Rows;
use super::error::RuleError;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A conjunction ("and") of conditions, always kept in canonical form: per feature at most one
/// upper bound (`<=`, the smallest one given) and one lower bound (`>`, the largest one given),
/// sorted by (feature index, op) with `<=` before `>`. Two rules are equal iff they are the same
/// set of bounds. The empty rule is `true` (fires everywhere).
///
/// ```
/// use rules::{Condition, Op, Rule};
///
/// let names = ["meanEntropy", "medianEntropy"];
/// let rule = Rule::parse("meanEntropy > 2.68 and medianEntropy <= 2.75 and meanEntropy > 2.6", &names)
///     .unwrap();
/// // Canonical: the looser lower bound 2.6 is dropped, conditions sorted by feature.
/// assert_eq!(rule.to_string(), "meanEntropy > 2.68 and medianEntropy <= 2.75");
/// assert_eq!(rule, Rule::new([
///     Condition::new(1, "medianEntropy", Op::Le, 2.75),
///     Condition::new(0, "meanEntropy", Op::Gt, 2.68),
/// ]));
///
/// // Evaluation on rows of feature values: every condition must hold; NaN fails.
/// let rows = vec![vec![2.7, 2.7], vec![2.7, 2.8], vec![2.5, 2.7], vec![f64::NAN, 2.7]];
/// assert_eq!(rule.evaluate(&rows).unwrap(), [true, false, false, false]);
/// // A rule that uses a column the data lacks is an error, not a silent `false`.
/// assert!(rule.evaluate(&vec![vec![2.7]]).is_err());
/// assert!(Rule::always().fires(&[]));
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(from = "Vec<Condition>", into = "Vec<Condition>")]
pub struct Rule {
    conditions: Vec<Condition>,
}

/// The bounds a rule puts on one feature: `lower < x <= upper` (either side may be absent).
#[derive(Debug, Clone, PartialEq)]
pub struct Interval {
    /// Column index of the feature.
    pub feature: usize,
    /// Display name of the feature.
    pub name: String,
    /// Strict lower bound (`x > lower`).
    pub lower: Option<f64>,
    /// Inclusive upper bound (`x <= upper`).
    pub upper: Option<f64>,
}

impl Rule {
    /// The rule that always fires (no condition).
    pub fn always() -> Self {
        Rule::default()
    }

    /// Canonicalises any list of conditions (redundant bounds are dropped, order is normalised).
    pub fn new(conditions: impl IntoIterator<Item = Condition>) -> Self {
        let mut out: Vec<Condition> = Vec::new();
        for c in conditions {
            match out
                .iter_mut()
                .find(|o| o.feature == c.feature && o.op == c.op)
            {
                Some(o) => {
                    let tighter = match c.op {
                        Op::Le => c.threshold < o.threshold,
                        Op::Gt => c.threshold > o.threshold,
                    };
                    if tighter {
                        o.threshold = c.threshold;
                    }
                }
                None => out.push(c),
            }
        }
        out.sort_by_key(|c| (c.feature, c.op));
        Rule { conditions: out }
    }

    /// A rule with a single condition.
    pub fn single(c: Condition) -> Self {
        Rule {
            conditions: vec![c],
        }
    }

    /// The canonical conditions.
    pub fn conditions(&self) -> &[Condition] {
        &self.conditions
    }

    /// Number of canonical conditions (at most two per feature).
    pub fn len(&self) -> usize {
        self.conditions.len()
    }

    /// Whether this is the always-firing rule `true`.
    pub fn is_empty(&self) -> bool {
        self.conditions.is_empty()
    }

    /// The conjunction of two rules.
    pub fn and(&self, other: &Rule) -> Rule {
        Rule::new(self.conditions.iter().chain(&other.conditions).cloned())
    }

    /// Adds one condition (canonicalising).
    pub fn with(&self, c: Condition) -> Rule {
        Rule::new(self.conditions.iter().cloned().chain(std::iter::once(c)))
    }

    /// Per-feature intervals in feature order.
    pub fn intervals(&self) -> Vec<Interval> {
        let mut out: Vec<Interval> = Vec::new();
        for c in &self.conditions {
            if out.last().is_none_or(|i| i.feature != c.feature) {
                out.push(Interval {
                    feature: c.feature,
                    name: c.name.clone(),
                    lower: None,
                    upper: None,
                });
            }
            let last = out.last_mut().expect("pushed above");
            match c.op {
                Op::Le => last.upper = Some(c.threshold),
                Op::Gt => last.lower = Some(c.threshold),
            }
        }
        out
    }

    /// False if some feature's bounds leave an empty interval (`lower >= upper`).
    pub fn is_satisfiable(&self) -> bool {
        self.intervals()
            .iter()
            .all(|i| !matches!((i.lower, i.upper), (Some(l), Some(u)) if l >= u))
    }

    /// Largest feature index used (None for the empty rule).
    pub fn max_feature(&self) -> Option<usize> {
        self.conditions.iter().map(|c| c.feature).max()
    }

    /// Whether every condition holds on `row` (a too-short row or NaN value fails the condition).
    #[inline]
    pub fn fires(&self, row: &[f64]) -> bool {
        self.conditions.iter().all(|c| c.holds(row))
    }

    /// Checks that every feature used exists in data with `n_features` columns.
    pub fn check_width(&self, n_features: usize) -> Result<(), RuleError> {
        match self.conditions.iter().find(|c| c.feature >= n_features) {
            Some(c) => Err(RuleError::FeatureOutOfRange {
                name: c.name.clone(),
                feature: c.feature,
                n_features,
            }),
            None => Ok(()),
        }
    }

    /// Fires-flag for every row of `data`.
    pub fn evaluate<R: Rows + ?Sized>(&self, data: &R) -> Result<Vec<bool>, RuleError> {
        let width = data.width()?;
        if let Some(w) = width {
            self.check_width(w)?;
        }
        Ok((0..data.n_rows())
            .map(|i| self.fires(data.row(i)))
            .collect())
    }

    /// Paper style with thresholds rounded to `decimals` (None = full precision):
    /// `meanEntropy > 2.68 and medianEntropy <= 2.75`; the empty rule prints `true`.
    pub fn display_with(&self, decimals: Option<usize>) -> String {
        if self.conditions.is_empty() {
            return "true".into();
        }
        self.conditions
            .iter()
            .map(|c| c.display_with(decimals))
            .collect::<Vec<_>>()
            .join(" and ")
    }

    /// Interval form, one term per feature: `2.68 < meanEntropy <= 2.75`, `meanEntropy <= 2.75`
    /// or `meanEntropy > 2.68`, joined by ` and ` (the lower bound is strict, as in the paper).
    pub fn display_interval(&self, decimals: Option<usize>) -> String {
        if self.conditions.is_empty() {
            return "true".into();
        }
        self.intervals()
            .iter()
            .map(|i| match (i.lower, i.upper) {
                (Some(l), Some(u)) => format!(
                    "{} < {} <= {}",
                    fmt_value(l, decimals),
                    i.name,
                    fmt_value(u, decimals)
                ),
                (None, Some(u)) => format!("{} <= {}", i.name, fmt_value(u, decimals)),
                (Some(l), None) => format!("{} > {}", i.name, fmt_value(l, decimals)),
                (None, None) => unreachable!("an interval has at least one bound"),
            })
            .collect::<Vec<_>>()
            .join(" and ")
    }

    /// A hashable identity of the canonical rule (feature, op, threshold bits).
    pub fn key(&self) -> Vec<(usize, Op, u64)> {
        self.conditions
            .iter()
            .map(|c| (c.feature, c.op, c.threshold.to_bits()))
            .collect()
    }
}

impl From<Vec<Condition>> for Rule {
    fn from(v: Vec<Condition>) -> Self {
        Rule::new(v)
    }
}

impl From<Rule> for Vec<Condition> {
    fn from(r: Rule) -> Self {
        r.conditions
    }
}

impl fmt::Display for Rule {
    /// Paper style with full-precision thresholds.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.display_with(None))
    }
}
