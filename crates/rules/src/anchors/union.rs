//! The paper's local-rule procedure after explaining the border points: keep the +1 anchors,
//! de-duplicate them, OR them, and measure the union.

use super::discretizer::two_decimals;
use super::error::AnchorError;
use super::explainer::Explanation;
use crate::algebra::RULE_ZERO_DIVISION as Z;
use crate::algebra::{Condition, Confusion, FlatRows, Rows, Rule, RuleSet};
use serde::Serialize;

/// Which thresholds the union uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Thresholds {
    /// The exact cut values (training quartiles).
    Exact,
    /// The cut values re-typed from anchor-exp's 2-decimal display, as the paper coded its unions.
    TwoDecimals,
}

/// The rule with every threshold rounded to 2 decimals (Python `float('%.2f' % t)`).
pub fn retype_two_decimals(rule: &Rule) -> Rule {
    Rule::new(
        rule.conditions()
            .iter()
            .map(|c| Condition::new(c.feature, c.name.clone(), c.op, two_decimals(c.threshold))),
    )
}

/// One distinct anchor of the border points.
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
pub fn union_of(anchors: &[DistinctAnchor]) -> RuleSet {
    RuleSet::new(anchors.iter().map(|a| a.rule.clone()).collect())
}

/// Metrics of a rule (set) against ±1 labels, positive = +1 (safe / efficient / compliant):
/// "the rule fires" is the prediction +1.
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
