//! All trees of a SkopeRules fit, grown once and with every rule scored on its tree's evaluation
//! rows. A fit with fewer estimators uses a prefix of each ensemble (see `ensemble_seeds`), so the
//! hyper-parameter search grows the trees of each fold only once.

use super::bagging::{BagSpec, draw_tree, ensemble_seeds};
use super::cart::{Criterion, Tree, TreeParams};
use super::error::SkopeError;
use super::matrix::Matrix;
use super::params::{MaxSamples, OobMode, SkopeParams};
use crate::algebra::{Condition, Op, Rule};
use rayon::prelude::*;

/// One rule of one tree with its precision and recall on that tree's evaluation rows.
#[derive(Debug, Clone)]
pub(crate) struct TreeRule {
    pub rule: Rule,
    /// For the select-all rule of a tree without split: the tree's first column (skope-rules
    /// writes it `__C__k == __C__k`, which makes rules of different k distinct).
    pub always_col: Option<usize>,
    pub precision: f64,
    pub recall: f64,
}

/// Trees of one ensemble (classification or regression, one depth), in seed order.
pub(crate) struct Ensemble {
    pub trees: Vec<Option<Vec<TreeRule>>>,
}

/// Every ensemble, in skope-rules order: classification ensembles of every depth, then
/// regression ensembles of every depth.
pub(crate) struct TreeBank {
    pub ensembles: Vec<Ensemble>,
}

pub(crate) fn resolve_max_samples(p: &SkopeParams, n: usize) -> Result<usize, SkopeError> {
    match p.max_samples {
        MaxSamples::Count(k) => Ok(k.min(n)),
        MaxSamples::Fraction(f) => {
            if !(f > 0.0 && f <= 1.0) {
                return Err(SkopeError::Param(format!(
                    "max_samples must be in (0, 1], got {f}"
                )));
            }
            Ok((f * n as f64) as usize)
        }
    }
}

fn fraction_count(f: f64, n: usize, what: &str) -> Result<usize, SkopeError> {
    if !(f > 0.0 && f <= 1.0) {
        return Err(SkopeError::Param(format!(
            "{what} must be in (0, 1], got {f}"
        )));
    }
    Ok(((f * n as f64) as usize).max(1))
}

fn tree_rules(tree: &Tree, cols: &[usize], names: &[String]) -> Vec<(Rule, Option<usize>)> {
    fn rec(
        t: &Tree,
        k: usize,
        path: &mut Vec<Condition>,
        cols: &[usize],
        names: &[String],
        out: &mut Vec<(Rule, Option<usize>)>,
    ) {
        match t.nodes[k].split {
            None => out.push((Rule::new(path.iter().cloned()), None)),
            Some((f, thr)) => {
                let col = cols[f];
                path.push(Condition::new(col, names[col].clone(), Op::Le, thr));
                rec(t, t.nodes[k].left, path, cols, names, out);
                path.pop();
                path.push(Condition::new(col, names[col].clone(), Op::Gt, thr));
                rec(t, t.nodes[k].right, path, cols, names, out);
                path.pop();
            }
        }
    }
    let mut out = Vec::new();
    rec(tree, 0, &mut Vec::new(), cols, names, &mut out);
    if out.len() == 1 && out[0].0.is_empty() {
        out[0].1 = Some(cols[0]);
    }
    out
}

/// skope-rules' `_eval_rule_perf` on the rows `eval` (repetitions count).
fn score(rule: &Rule, x: &Matrix, y: &[bool], eval: &[usize]) -> (f64, f64) {
    let mut covered = 0usize;
    let mut tp = 0usize;
    let mut pos = 0usize;
    for &i in eval {
        let yi = y[i];
        pos += yi as usize;
        if rule.fires(x.row(i)) {
            covered += 1;
            tp += yi as usize;
        }
    }
    if covered <= 1 || tp == 0 {
        return (0.0, 0.0);
    }
    (tp as f64 / covered as f64, tp as f64 / pos as f64)
}

impl TreeBank {
    /// Grows `params.n_estimators` trees per ensemble on (x, y) and scores their rules.
    pub fn build(
        x: &Matrix,
        y: &[bool],
        names: &[String],
        params: &SkopeParams,
    ) -> Result<TreeBank, SkopeError> {
        if params.min_samples_split < 2 {
            return Err(SkopeError::Param(
                "min_samples_split must be at least 2".into(),
            ));
        }
        if params.max_depths.is_empty() {
            return Err(SkopeError::Param("max_depth list is empty".into()));
        }
        let n = x.n_rows;
        let spec = BagSpec {
            n_rows: n,
            n_features: x.n_features,
            max_samples: resolve_max_samples(params, n)?,
            max_features: fraction_count(
                params.max_samples_features,
                x.n_features,
                "max_samples_features",
            )?,
            bootstrap: params.bootstrap,
            bootstrap_features: params.bootstrap_features,
        };
        let tree_max_features_of =
            |k: usize| fraction_count(params.max_features, k, "max_features");
        tree_max_features_of(spec.max_features)?;
        let seeds = ensemble_seeds(params.seed, params.n_estimators);
        let y_num: Vec<f64> = y.iter().map(|&b| b as u8 as f64).collect();
        let mut jobs = Vec::new();
        for criterion in [Criterion::Gini, Criterion::SquaredError] {
            for &depth in &params.max_depths {
                jobs.push((criterion, depth));
            }
        }
        let ensembles = jobs
            .iter()
            .map(|&(criterion, max_depth)| {
                let trees = seeds
                    .par_iter()
                    .map(|&s| {
                        let draw = draw_tree(&spec, s);
                        let mut w = vec![0.0; n];
                        for &i in &draw.samples {
                            w[i] += 1.0;
                        }
                        let cols: Vec<&[f32]> = draw
                            .features
                            .iter()
                            .map(|&j| x.cols[j].as_slice())
                            .collect();
                        let tp = TreeParams {
                            criterion,
                            max_depth,
                            min_samples_split: params.min_samples_split,
                            max_features: tree_max_features_of(cols.len()).unwrap_or(1),
                        };
                        let tree = Tree::fit(&cols, &y_num, &w, tp, draw.splitter_rng());
                        let eval: Vec<usize> = match params.oob {
                            OobMode::PaperMirror => {
                                if draw.features.len() <= 1 {
                                    return None;
                                }
                                draw.samples.iter().map(|&i| n - 1 - i).collect()
                            }
                            OobMode::OutOfBag => {
                                let oob: Vec<usize> = (0..n).filter(|&i| w[i] == 0.0).collect();
                                if oob.is_empty() {
                                    draw.samples.clone()
                                } else {
                                    oob
                                }
                            }
                        };
                        let rules = tree_rules(&tree, &draw.features, names)
                            .into_iter()
                            .map(|(rule, always_col)| {
                                let (precision, recall) = score(&rule, x, y, &eval);
                                TreeRule {
                                    rule,
                                    always_col,
                                    precision,
                                    recall,
                                }
                            })
                            .collect();
                        Some(rules)
                    })
                    .collect();
                Ensemble { trees }
            })
            .collect();
        Ok(TreeBank { ensembles })
    }

    /// The scored rules of the first `n_estimators` trees of every ensemble, in skope-rules order.
    pub fn rules(&self, n_estimators: usize) -> impl Iterator<Item = &TreeRule> {
        self.ensembles.iter().flat_map(move |e| {
            e.trees
                .iter()
                .take(n_estimators)
                .flatten()
                .flat_map(|rules| rules.iter())
        })
    }
}
