//! The paper's local-rule procedure after explaining the border points: keep the +1 anchors,
//! de-duplicate them, OR them, and measure the union.

use super::discretizer::two_decimals;
use super::error::AnchorError;
use super::explainer::Explanation;
use crate::algebra::RULE_ZERO_DIVISION as Z;
use crate::algebra::{Condition, Confusion, FlatRows, Rows, Rule, RuleSet};
use serde::Serialize;

/// Which thresholds the union uses.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::Explanation;
/// use rules::anchors::union::{Thresholds, distinct_anchors};
/// let explanation = |rule: &str| Explanation {
///     label: 1,
///     rule: Rule::parse(rule, &["x"]).unwrap(),
///     names: vec![],
///     precision: 1.0,
///     coverage: 0.5,
///     prefix_precision: vec![1.0],
///     prefix_coverage: vec![0.5],
///     valid: true,
///     validation: None,
///     n_samples: 100,
/// };
/// // Two anchors that differ only beyond the second decimal (0.4875 prints as 0.49).
/// let explained = [(0, explanation("x > 0.4875")), (1, explanation("x > 0.49"))];
/// assert_eq!(distinct_anchors(&explained, Thresholds::Exact).len(), 2);
/// assert_eq!(distinct_anchors(&explained, Thresholds::TwoDecimals).len(), 1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Thresholds {
    /// The exact cut values (training quartiles).
    Exact,
    /// The cut values re-typed from anchor-exp's 2-decimal display, as the paper coded its unions.
    TwoDecimals,
}

/// The rule with every threshold rounded to 2 decimals (Python `float('%.2f' % t)`).
///
/// ```
/// use rules::Rule;
/// use rules::anchors::union::retype_two_decimals;
/// let rule = Rule::parse("x > 0.4875 and y <= 2.675175", &["x", "y"]).unwrap();
/// assert_eq!(retype_two_decimals(&rule).to_string(), "x > 0.49 and y <= 2.68");
/// ```
pub fn retype_two_decimals(rule: &Rule) -> Rule {
    Rule::new(
        rule.conditions()
            .iter()
            .map(|c| Condition::new(c.feature, c.name.clone(), c.op, two_decimals(c.threshold))),
    )
}

/// One distinct anchor of the border points.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::Explanation;
/// use rules::anchors::union::{Thresholds, distinct_anchors};
/// let explanation = |precision: f64, coverage: f64, valid: bool| Explanation {
///     label: 1,
///     rule: Rule::parse("x > 0.5", &["x"]).unwrap(),
///     names: vec!["x > 0.50".into()],
///     precision,
///     coverage,
///     prefix_precision: vec![precision],
///     prefix_coverage: vec![coverage],
///     valid,
///     validation: None,
///     n_samples: 100,
/// };
/// let explained = [(3, explanation(1.0, 0.5, true)), (8, explanation(0.5, 0.25, false))];
/// let d = &distinct_anchors(&explained, Thresholds::Exact)[0];
/// assert_eq!((d.count, d.valid, d.points.clone()), (2, 1, vec![3, 8]));
/// assert_eq!((d.precision, d.coverage), (0.75, 0.375)); // (1 + 0.5) / 2, (0.5 + 0.25) / 2
/// assert_eq!(d.display, "x > 0.50");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DistinctAnchor {
    /// The anchor (canonical, with the chosen thresholds).
    pub rule: Rule,
    /// anchor-exp's display of its first occurrence (2-decimal thresholds).
    pub display: String,
    /// How many explained points got it.
    pub count: usize,
    /// How many of those met the precision threshold (the others are the search's fallback).
    pub valid: usize,
    /// Those points (indices into the explained set's original numbering).
    pub points: Vec<usize>,
    /// Mean of the per-point precision estimates.
    pub precision: f64,
    /// Mean of the per-point coverage estimates.
    pub coverage: f64,
}

/// The distinct non-empty anchors of the explanations labelled +1, in order of first
/// appearance; two anchors are the same when their canonical rules (with the chosen thresholds)
/// are equal, whatever the order of their predicates. `explained` pairs a point index with its
/// explanation.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::Explanation;
/// use rules::anchors::union::{Thresholds, distinct_anchors};
/// let explanation = |label: i8, rule: &str| Explanation {
///     label,
///     rule: Rule::parse(rule, &["x", "y"]).unwrap(),
///     names: vec![],
///     precision: 1.0,
///     coverage: 0.5,
///     prefix_precision: vec![],
///     prefix_coverage: vec![],
///     valid: true,
///     validation: None,
///     n_samples: 100,
/// };
/// let explained = [
///     (0, explanation(1, "x > 0.5 and y <= 1")),
///     (1, explanation(1, "true")),      // the empty anchor: skipped
///     (2, explanation(-1, "x <= 0.2")), // a -1 anchor: skipped
///     (3, explanation(1, "y <= 1 and x > 0.5")), // the first one again
/// ];
/// let anchors = distinct_anchors(&explained, Thresholds::Exact);
/// assert_eq!(anchors.len(), 1);
/// assert_eq!(anchors[0].points, [0, 3]);
/// ```
pub fn distinct_anchors(
    explained: &[(usize, Explanation)],
    thresholds: Thresholds,
) -> Vec<DistinctAnchor> {
    let mut out: Vec<DistinctAnchor> = Vec::new();
    for (point, e) in explained {
        if e.label != 1 || e.rule.is_empty() {
            continue;
        }
        let rule = match thresholds {
            Thresholds::Exact => e.rule.clone(),
            Thresholds::TwoDecimals => retype_two_decimals(&e.rule),
        };
        match out.iter_mut().find(|d| d.rule == rule) {
            Some(d) => {
                d.count += 1;
                d.valid += e.valid as usize;
                d.points.push(*point);
                d.precision += e.precision;
                d.coverage += e.coverage;
            }
            None => out.push(DistinctAnchor {
                rule,
                display: e.display(),
                count: 1,
                valid: e.valid as usize,
                points: vec![*point],
                precision: e.precision,
                coverage: e.coverage,
            }),
        }
    }
    for d in &mut out {
        d.precision /= d.count as f64;
        d.coverage /= d.count as f64;
    }
    out
}

/// The logical OR of the distinct anchors.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::Explanation;
/// use rules::anchors::union::{Thresholds, distinct_anchors, union_of};
/// let explanation = |rule: &str| Explanation {
///     label: 1,
///     rule: Rule::parse(rule, &["x"]).unwrap(),
///     names: vec![],
///     precision: 1.0,
///     coverage: 0.5,
///     prefix_precision: vec![],
///     prefix_coverage: vec![],
///     valid: true,
///     validation: None,
///     n_samples: 100,
/// };
/// let explained = [(0, explanation("x > 0.7")), (1, explanation("x <= 0.1"))];
/// let union = union_of(&distinct_anchors(&explained, Thresholds::Exact));
/// assert_eq!(union.to_string(), "(x > 0.7) or (x <= 0.1)");
/// assert_eq!([0.0, 0.5, 0.9].map(|v| union.fires(&[v])), [true, false, true]);
/// ```
pub fn union_of(anchors: &[DistinctAnchor]) -> RuleSet {
    RuleSet::new(anchors.iter().map(|a| a.rule.clone()).collect())
}

/// Metrics of a rule (set) against ±1 labels, positive = +1 (safe / efficient / compliant):
/// "the rule fires" is the prediction +1.
///
/// ```
/// use rules::{Rule, RuleSet};
/// use rules::anchors::union::evaluate;
/// // x = 0.1, 0.6, 0.9, 0.4, 0.8 with labels +1, +1, -1, -1, +1; the union x > 0.5 fires on
/// // rows 1, 2, 4: TP 2 (rows 1, 4), FP 1 (row 2), TN 1 (row 3), FN 1 (row 0).
/// let set = RuleSet::new(vec![Rule::parse("x > 0.5", &["x"]).unwrap()]);
/// let m = evaluate(&set, &[0.1, 0.6, 0.9, 0.4, 0.8], 1, &[1, 1, -1, -1, 1]).unwrap();
/// let c = m.confusion;
/// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (2, 1, 1, 1));
/// assert_eq!((m.coverage, m.error_fpr, m.error_fdr), (2.0 / 3.0, 0.5, 1.0 / 3.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct UnionMetrics {
    /// TP, FP, TN, FN of "the rule fires" against the labels.
    pub confusion: Confusion,
    /// TP/(TP+FN).
    pub coverage: f64,
    /// TP/(TP+FP).
    pub precision: f64,
    /// FP/(TN+FP), the paper's definition of error.
    pub error_fpr: f64,
    /// FP/(FP+TP), what the paper's union code printed as "error".
    pub error_fdr: f64,
}

impl UnionMetrics {
    /// The metrics of the counts `c`; a 0/0 ratio is 0 ([`RULE_ZERO_DIVISION`](crate::RULE_ZERO_DIVISION)).
    ///
    /// ```
    /// use rules::anchors::union::UnionMetrics;
    /// // 8 true positives, 2 false positives, 5 true negatives, 0 false negatives.
    /// let m = UnionMetrics::from_confusion(vocab::Confusion { tp: 8, fp: 2, tn: 5, fn_: 0 });
    /// assert_eq!((m.coverage, m.precision, m.error_fdr), (1.0, 0.8, 0.2));
    /// assert!((m.error_fpr - 2.0 / 7.0).abs() < 1e-15);
    /// ```
    pub fn from_confusion(c: Confusion) -> Self {
        UnionMetrics {
            confusion: c,
            coverage: c.tpr(Z),
            precision: c.precision(Z),
            error_fpr: c.fpr(Z),
            error_fdr: c.fdr(Z),
        }
    }
}

/// Evaluates `set` on the rows of `data` (row-major, `n_features` columns) against `labels`
/// (+1 = positive; any other value, including a region's 0 on a tie, counts as negative).
///
/// ```
/// use rules::{Rule, RuleSet};
/// use rules::anchors::union::evaluate;
/// // x = 0.1, 0.6, 0.9, 0.4 with labels +1, +1, -1, 0 (a tie of the region: negative);
/// // x > 0.5 fires on rows 1 and 2: TP 1, FP 1, TN 1, FN 1.
/// let set = RuleSet::new(vec![Rule::parse("x > 0.5", &["x"]).unwrap()]);
/// let m = evaluate(&set, &[0.1, 0.6, 0.9, 0.4], 1, &[1, 1, -1, 0]).unwrap();
/// assert_eq!((m.precision, m.error_fpr), (0.5, 0.5));
/// assert!(evaluate(&set, &[0.1, 0.6], 1, &[1]).is_err()); // one label per row
/// ```
pub fn evaluate(
    set: &RuleSet,
    data: &[f64],
    n_features: usize,
    labels: &[i8],
) -> Result<UnionMetrics, AnchorError> {
    let rows = FlatRows::new(data, n_features)?;
    if rows.n_rows() == 0 {
        return Err(AnchorError::EmptyTrain);
    }
    if labels.len() != rows.n_rows() {
        return Err(AnchorError::LabelCount {
            what: "evaluation labels",
            got: labels.len(),
            expected: rows.n_rows(),
        });
    }
    let fired = set.evaluate(&rows)?;
    let actual: Vec<bool> = labels.iter().map(|&l| l == 1).collect();
    Ok(UnionMetrics::from_confusion(
        crate::algebra::confusion_from_flags(&fired, &actual)?,
    ))
}

/// The paper's compliant (safe and efficient) rule: the conjunction of the lower bounds (`>`) of
/// every safe anchor with the upper bounds (`<=`) of every efficient anchor, the tightest bound
/// per feature kept (the paper writes it `2.68 <= meanEntropy <= 2.75 and ...`; the anchors'
/// lower bounds are strict, and so is this rule's).
///
/// ```
/// use rules::Rule;
/// use rules::anchors::union::compliant_rule;
/// let names = ["meanEntropy", "medianEntropy"];
/// let parse = |s: &str| Rule::parse(s, &names).unwrap();
/// // The safe anchors give the lower bounds, the efficient ones the upper bounds.
/// let safe = [
///     parse("meanEntropy > 2.68"),
///     parse("medianEntropy > 2.68 and medianEntropy <= 2.9"),
/// ];
/// let efficient = [
///     parse("meanEntropy <= 2.75 and meanEntropy > 2.1"),
///     parse("medianEntropy <= 2.75"),
/// ];
/// assert_eq!(
///     compliant_rule(&safe, &efficient).display_interval(Some(2)),
///     "2.68 < meanEntropy <= 2.75 and 2.68 < medianEntropy <= 2.75"
/// );
/// ```
pub fn compliant_rule(safe: &[Rule], efficient: &[Rule]) -> Rule {
    use crate::algebra::Op;
    let lower = safe
        .iter()
        .flat_map(|r| r.conditions().iter().filter(|c| c.op == Op::Gt).cloned());
    let upper = efficient
        .iter()
        .flat_map(|r| r.conditions().iter().filter(|c| c.op == Op::Le).cloned());
    Rule::new(lower.chain(upper))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::Op;

    fn c(f: usize, name: &str, op: Op, t: f64) -> Condition {
        Condition::new(f, name, op, t)
    }

    // The paper's combination (§11 of the pipeline spec, and the paper's text): safe anchors
    // meanE > 2.68, medianE > 2.68; efficient meanE <= 2.75, medianE <= 2.75.
    #[test]
    fn compliant_rule_is_the_papers_box() {
        let safe = [
            Rule::single(c(0, "meanEntropy", Op::Gt, 2.68)),
            Rule::single(c(1, "medianEntropy", Op::Gt, 2.68)),
        ];
        let eff = [
            Rule::single(c(0, "meanEntropy", Op::Le, 2.75)),
            Rule::single(c(1, "medianEntropy", Op::Le, 2.75)),
        ];
        let r = compliant_rule(&safe, &eff);
        assert_eq!(
            r.display_interval(Some(2)),
            "2.68 < meanEntropy <= 2.75 and 2.68 < medianEntropy <= 2.75"
        );
    }

    // Hand-counted confusion: rows x = 0.1, 0.6, 0.9, 0.4 with labels +1, +1, −1, 0 (tie = negative);
    // rule x > 0.5 fires on rows 1 and 2 → TP 1, FP 1, TN 1, FN 1.
    #[test]
    fn evaluate_counts_by_hand() {
        let set = RuleSet::new(vec![Rule::single(c(0, "x", Op::Gt, 0.5))]);
        let m = evaluate(&set, &[0.1, 0.6, 0.9, 0.4], 1, &[1, 1, -1, 0]).unwrap();
        assert_eq!(
            (
                m.confusion.tp,
                m.confusion.fp,
                m.confusion.tn,
                m.confusion.fn_
            ),
            (1, 1, 1, 1)
        );
        assert_eq!(m.error_fpr, 0.5);
        assert_eq!(m.error_fdr, 0.5);
    }
}
