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
///
/// ```
/// use rules::Rule;
/// use rules::algebra::Interval;
/// let rule = Rule::parse("x > 1 and x <= 3", &["x"]).unwrap();
/// let expected = Interval { feature: 0, name: "x".into(), lower: Some(1.0), upper: Some(3.0) };
/// assert_eq!(rule.intervals(), [expected]); // 1 < x <= 3
/// ```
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
    ///
    /// ```
    /// use rules::Rule;
    /// let t = Rule::always();
    /// assert!(t.fires(&[]) && t.fires(&[f64::NAN]));
    /// assert_eq!(t.to_string(), "true");
    /// ```
    pub fn always() -> Self {
        Rule::default()
    }

    /// Canonicalises any list of conditions (redundant bounds are dropped, order is normalised).
    ///
    /// ```
    /// use rules::{Condition, Op, Rule};
    /// let rule = Rule::new([
    ///     Condition::new(0, "x", Op::Le, 3.0),
    ///     Condition::new(0, "x", Op::Gt, 0.0),
    ///     Condition::new(0, "x", Op::Le, 2.0), // tighter than 3: kept
    /// ]);
    /// // One upper and one lower bound per feature, `<=` first.
    /// assert_eq!(rule.to_string(), "x <= 2.0 and x > 0.0");
    /// ```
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
    ///
    /// ```
    /// use rules::{Condition, Op, Rule};
    /// let rule = Rule::single(Condition::new(0, "x", Op::Gt, 0.5));
    /// assert_eq!((rule.len(), rule.to_string()), (1, "x > 0.5".to_string()));
    /// ```
    pub fn single(c: Condition) -> Self {
        Rule {
            conditions: vec![c],
        }
    }

    /// The canonical conditions.
    ///
    /// ```
    /// use rules::{Condition, Op, Rule};
    /// let rule = Rule::parse("y <= 1 and x > 0", &["x", "y"]).unwrap();
    /// // Sorted by feature index: x (column 0) first.
    /// assert_eq!(rule.conditions()[0], Condition::new(0, "x", Op::Gt, 0.0));
    /// assert_eq!(rule.conditions()[1], Condition::new(1, "y", Op::Le, 1.0));
    /// ```
    pub fn conditions(&self) -> &[Condition] {
        &self.conditions
    }

    /// Number of canonical conditions (at most two per feature).
    ///
    /// ```
    /// use rules::Rule;
    /// // Two lower bounds on x collapse into the tighter one.
    /// assert_eq!(Rule::parse("x > 1 and x > 2 and x <= 5", &["x"]).unwrap().len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        self.conditions.len()
    }

    /// Whether this is the always-firing rule `true`.
    ///
    /// ```
    /// use rules::Rule;
    /// assert!(Rule::always().is_empty());
    /// assert!(!Rule::parse("x > 1", &["x"]).unwrap().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.conditions.is_empty()
    }

    /// The conjunction of two rules.
    ///
    /// ```
    /// use rules::Rule;
    /// let names = ["x", "y"];
    /// let a = Rule::parse("x > 1", &names).unwrap();
    /// let b = Rule::parse("x > 2 and y <= 0", &names).unwrap();
    /// assert_eq!(a.and(&b).to_string(), "x > 2.0 and y <= 0.0");
    /// ```
    pub fn and(&self, other: &Rule) -> Rule {
        Rule::new(self.conditions.iter().chain(&other.conditions).cloned())
    }

    /// Adds one condition (canonicalising).
    ///
    /// ```
    /// use rules::{Condition, Op, Rule};
    /// let rule = Rule::parse("x > 1", &["x"]).unwrap().with(Condition::new(0, "x", Op::Le, 4.0));
    /// assert_eq!(rule.to_string(), "x <= 4.0 and x > 1.0");
    /// ```
    pub fn with(&self, c: Condition) -> Rule {
        Rule::new(self.conditions.iter().cloned().chain(std::iter::once(c)))
    }

    /// Per-feature intervals in feature order.
    ///
    /// ```
    /// use rules::Rule;
    /// let rule = Rule::parse("y <= 0 and x > 1 and x <= 3", &["x", "y"]).unwrap();
    /// let bounds: Vec<_> = rule
    ///     .intervals()
    ///     .iter()
    ///     .map(|i| (i.feature, i.lower, i.upper))
    ///     .collect();
    /// assert_eq!(bounds, [(0, Some(1.0), Some(3.0)), (1, None, Some(0.0))]);
    /// ```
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
    ///
    /// ```
    /// use rules::Rule;
    /// assert!(Rule::parse("x > 1 and x <= 3", &["x"]).unwrap().is_satisfiable());
    /// assert!(!Rule::parse("x > 3 and x <= 1", &["x"]).unwrap().is_satisfiable());
    /// assert!(!Rule::parse("x > 1 and x <= 1", &["x"]).unwrap().is_satisfiable()); // 1 < x <= 1
    /// ```
    pub fn is_satisfiable(&self) -> bool {
        self.intervals()
            .iter()
            .all(|i| !matches!((i.lower, i.upper), (Some(l), Some(u)) if l >= u))
    }

    /// Largest feature index used (None for the empty rule).
    ///
    /// ```
    /// use rules::Rule;
    /// assert_eq!(Rule::parse("y <= 0", &["x", "y"]).unwrap().max_feature(), Some(1));
    /// assert_eq!(Rule::always().max_feature(), None);
    /// ```
    pub fn max_feature(&self) -> Option<usize> {
        self.conditions.iter().map(|c| c.feature).max()
    }

    /// Whether every condition holds on `row` (a too-short row or NaN value fails the condition).
    ///
    /// ```
    /// use rules::Rule;
    /// let rule = Rule::parse("0.5 < x <= 1.5", &["x"]).unwrap();
    /// assert_eq!([0.5, 1.0, 1.5, 2.0].map(|v| rule.fires(&[v])), [false, true, true, false]);
    /// assert!(!rule.fires(&[])); // too short a row
    /// ```
    #[inline]
    pub fn fires(&self, row: &[f64]) -> bool {
        self.conditions.iter().all(|c| c.holds(row))
    }

    /// Checks that every feature used exists in data with `n_features` columns.
    ///
    /// ```
    /// use rules::Rule;
    /// let rule = Rule::parse("y <= 0", &["x", "y"]).unwrap();
    /// assert!(rule.check_width(2).is_ok());
    /// assert_eq!(
    ///     rule.check_width(1).unwrap_err().to_string(),
    ///     "rule uses feature `y` (column 1) but the data has 1 columns"
    /// );
    /// ```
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
    ///
    /// ```
    /// use rules::{FlatRows, Rule};
    /// let rule = Rule::parse("x > 0.5 and y <= 1", &["x", "y"]).unwrap();
    /// let rows = FlatRows::new(&[0.9, 1.0, 0.9, 2.0, 0.1, 0.0], 2).unwrap();
    /// assert_eq!(rule.evaluate(&rows).unwrap(), [true, false, false]);
    /// ```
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
    ///
    /// ```
    /// use rules::Rule;
    /// let rule = Rule::parse(
    ///     "medianEntropy <= 2.754 and meanEntropy > 2.6789",
    ///     &["meanEntropy", "medianEntropy"],
    /// )
    /// .unwrap();
    /// assert_eq!(
    ///     rule.display_with(Some(2)),
    ///     "meanEntropy > 2.68 and medianEntropy <= 2.75"
    /// );
    /// assert_eq!(
    ///     rule.display_with(None),
    ///     "meanEntropy > 2.6789 and medianEntropy <= 2.754"
    /// );
    /// assert_eq!(Rule::always().display_with(Some(2)), "true");
    /// ```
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
    ///
    /// ```
    /// use rules::Rule;
    /// let names = ["meanEntropy", "medianEntropy"];
    /// let rule = Rule::parse(
    ///     "meanEntropy > 2.68 and meanEntropy <= 2.75 and medianEntropy > 2.6",
    ///     &names,
    /// )
    /// .unwrap();
    /// assert_eq!(
    ///     rule.display_interval(Some(2)),
    ///     "2.68 < meanEntropy <= 2.75 and medianEntropy > 2.60"
    /// );
    /// ```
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
    ///
    /// ```
    /// use rules::{Op, Rule};
    /// let a = Rule::parse("x > 1 and y <= 2", &["x", "y"]).unwrap();
    /// let b = Rule::parse("y <= 2 and x > 1", &["x", "y"]).unwrap();
    /// assert_eq!(a.key(), b.key()); // the same canonical rule
    /// assert_eq!(a.key()[0], (0, Op::Gt, 1.0f64.to_bits()));
    /// ```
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
