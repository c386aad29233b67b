//! The fitted SkopeRules model: rule aggregation over trees, filtering, de-duplication, ranking,
//! and OR prediction.

use super::bank::TreeBank;
use super::dedup::deduplicate;
use super::error::SkopeError;
use super::matrix::Matrix;
use super::params::SkopeParams;
use super::scored::ScoredRule;
use crate::algebra::{Rows, RuleError, RuleSet};
use serde::Serialize;
use std::collections::HashMap;

/// Identity of an aggregated rule: canonical bounds plus the select-all column.
type RuleKey = (Vec<(usize, crate::algebra::Op, u64)>, Option<usize>);

/// A fitted SkopeRules model (binary; the target class is `true` in the labels it was fitted on).
///
/// ```
/// use rules::skope::{SkopeParams, SkopeRules};
///
/// // 40 rows: x = 0..39 and an irrelevant feature; the target class is x >= 20.
/// let names = vec!["x".to_string(), "noise".to_string()];
/// let rows: Vec<Vec<f64>> = (0..40).map(|i| vec![i as f64, ((i * 7) % 10) as f64]).collect();
/// let y: Vec<bool> = rows.iter().map(|r| r[0] >= 20.0).collect();
///
/// // skope-rules' defaults (10 trees of depth 3 per ensemble, random_state 12).
/// let model = SkopeRules::fit(&rows, &y, &names, &SkopeParams::default()).unwrap();
/// let best = &model.rules[0];
/// assert_eq!(best.rule.to_string(), "x > 19.0");
/// assert_eq!((best.precision, best.recall, best.f1()), (1.0, 1.0, 1.0));
/// // Prediction is the OR of the kept rules.
/// assert_eq!(model.predict(&rows).unwrap(), y);
///
/// // With de-duplication only one rule per cluster survives.
/// let dedup = SkopeParams { max_depth_duplication: Some(2), ..SkopeParams::default() };
/// let model = SkopeRules::fit(&rows, &y, &names, &dedup).unwrap();
/// assert_eq!(model.rules.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SkopeRules {
    /// Kept rules, best first (F1 descending).
    pub rules: Vec<ScoredRule>,
    /// Names of the training columns, in column order.
    pub feature_names: Vec<String>,
}

fn validate(x: &Matrix, y: &[bool]) -> Result<(), SkopeError> {
    if y.len() != x.n_rows {
        return Err(SkopeError::LengthMismatch {
            rows: x.n_rows,
            labels: y.len(),
        });
    }
    let positives = y.iter().filter(|&&b| b).count();
    if positives == 0 || positives == y.len() {
        return Err(SkopeError::OneClass {
            positives,
            rows: y.len(),
        });
    }
    Ok(())
}

impl SkopeRules {
    /// Fits on rows `x` (named columns) with target flags `y` (`true` = the class the rules scope).
    ///
    /// ```
    /// use rules::skope::{SkopeParams, SkopeRules};
    /// let names = vec!["x".to_string(), "noise".to_string()];
    /// let rows: Vec<Vec<f64>> = (0..40).map(|i| vec![i as f64, ((i * 7) % 10) as f64]).collect();
    /// let y: Vec<bool> = rows.iter().map(|r| r[0] >= 20.0).collect();
    /// let params = SkopeParams { precision_min: 0.8, recall_min: 0.3, ..SkopeParams::default() };
    /// let model = SkopeRules::fit(&rows, &y, &names, &params).unwrap();
    /// // Every kept rule passed both thresholds; the best F1 comes first.
    /// assert!(model.rules.iter().all(|r| r.precision >= 0.8 && r.recall >= 0.3));
    /// assert!(model.rules.windows(2).all(|w| w[0].f1() >= w[1].f1()));
    /// assert!(SkopeRules::fit(&rows, &y[..10], &names, &params).is_err()); // one label per row
    /// ```
    pub fn fit<R: Rows + ?Sized>(
        x: &R,
        y: &[bool],
        feature_names: &[String],
        params: &SkopeParams,
    ) -> Result<SkopeRules, SkopeError> {
        let m = Matrix::new(x, feature_names)?;
        Self::fit_matrix(&m, y, feature_names, params)
    }

    pub(crate) fn fit_matrix(
        m: &Matrix,
        y: &[bool],
        feature_names: &[String],
        params: &SkopeParams,
    ) -> Result<SkopeRules, SkopeError> {
        validate(m, y)?;
        let bank = TreeBank::build(m, y, feature_names, params)?;
        Ok(Self::from_bank(&bank, params, feature_names))
    }

    /// Aggregation, filtering, de-duplication and ranking over the first `params.n_estimators`
    /// trees of each ensemble of `bank`.
    pub(crate) fn from_bank(bank: &TreeBank, params: &SkopeParams, names: &[String]) -> SkopeRules {
        let mut index: HashMap<RuleKey, usize> = HashMap::new();
        let mut kept: Vec<ScoredRule> = Vec::new();
        for tr in bank.rules(params.n_estimators) {
            if !(tr.precision >= params.precision_min && tr.recall >= params.recall_min) {
                continue;
            }
            let key = (tr.rule.key(), tr.always_col);
            match index.get(&key) {
                Some(&k) => {
                    let e = &mut kept[k];
                    e.support += 1;
                    let c = e.support as f64;
                    e.recall += 1.0 / c * (tr.recall - e.recall);
                    e.precision += 1.0 / c * (tr.precision - e.precision);
                }
                None => {
                    index.insert(key, kept.len());
                    kept.push(ScoredRule {
                        rule: tr.rule.clone(),
                        precision: tr.precision,
                        recall: tr.recall,
                        support: 1,
                        always_col: tr.always_col,
                    });
                }
            }
        }
        kept.sort_by(|a, b| {
            (b.precision, b.recall)
                .partial_cmp(&(a.precision, a.recall))
                .expect("finite scores")
        });
        if let Some(d) = params.max_depth_duplication {
            kept = deduplicate(kept, d);
        }
        kept.sort_by(|a, b| b.f1().partial_cmp(&a.f1()).expect("finite scores"));
        SkopeRules {
            rules: kept,
            feature_names: names.to_vec(),
        }
    }

    /// The kept rules as an OR.
    ///
    /// ```
    /// use rules::Rule;
    /// use rules::skope::{ScoredRule, SkopeRules};
    /// let scored = |rule: &str, precision: f64| ScoredRule {
    ///     rule: Rule::parse(rule, &["x"]).unwrap(),
    ///     precision,
    ///     recall: 0.5,
    ///     support: 1,
    ///     always_col: None,
    /// };
    /// let model = SkopeRules {
    ///     rules: vec![scored("x > 5", 0.9), scored("x <= 1", 0.6)],
    ///     feature_names: vec!["x".into()],
    /// };
    /// assert_eq!(model.rule_set().to_string(), "(x > 5.0) or (x <= 1.0)");
    /// ```
    pub fn rule_set(&self) -> RuleSet {
        RuleSet::new(self.rules.iter().map(|r| r.rule.clone()).collect())
    }

    /// `true` iff at least one kept rule fires (skope-rules `predict`).
    ///
    /// ```
    /// use rules::Rule;
    /// use rules::skope::{ScoredRule, SkopeRules};
    /// let scored = |rule: &str, precision: f64| ScoredRule {
    ///     rule: Rule::parse(rule, &["x"]).unwrap(),
    ///     precision,
    ///     recall: 0.5,
    ///     support: 1,
    ///     always_col: None,
    /// };
    /// let model = SkopeRules {
    ///     rules: vec![scored("x > 5", 0.9), scored("x <= 1", 0.6)],
    ///     feature_names: vec!["x".into()],
    /// };
    /// let rows = vec![vec![0.0], vec![3.0], vec![7.0]];
    /// assert_eq!(model.predict(&rows).unwrap(), [true, false, true]);
    /// ```
    pub fn predict<R: Rows + ?Sized>(&self, x: &R) -> Result<Vec<bool>, RuleError> {
        self.rule_set().evaluate(x)
    }

    /// Sum of the precisions of the firing rules (skope-rules `decision_function`).
    ///
    /// ```
    /// use rules::Rule;
    /// use rules::skope::{ScoredRule, SkopeRules};
    /// let scored = |rule: &str, precision: f64| ScoredRule {
    ///     rule: Rule::parse(rule, &["x"]).unwrap(),
    ///     precision,
    ///     recall: 0.5,
    ///     support: 1,
    ///     always_col: None,
    /// };
    /// let model = SkopeRules {
    ///     rules: vec![scored("x > 5", 0.75), scored("x > 8", 0.5), scored("x <= 1", 0.25)],
    ///     feature_names: vec!["x".into()],
    /// };
    /// // x = 0: only `x <= 1` fires; x = 3: none; x = 9: `x > 5` and `x > 8`, 0.75 + 0.5.
    /// let rows = vec![vec![0.0], vec![3.0], vec![9.0]];
    /// assert_eq!(model.decision_function(&rows).unwrap(), [0.25, 0.0, 1.25]);
    /// ```
    pub fn decision_function<R: Rows + ?Sized>(&self, x: &R) -> Result<Vec<f64>, RuleError> {
        let set = self.rule_set();
        if let Some(w) = x.width()? {
            set.check_width(w)?;
        }
        Ok((0..x.n_rows())
            .map(|i| {
                let row = x.row(i);
                self.rules
                    .iter()
                    .filter(|r| r.rule.fires(row))
                    .map(|r| r.precision)
                    .sum()
            })
            .collect())
    }
}
