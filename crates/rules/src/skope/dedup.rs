//! skope-rules' semantic de-duplication: a recursive 3-way clustering of the rules on their most
//! frequent feature (upper-bounded / lower-bounded / not used), keeping the best-F1 rule per cluster.

use super::scored::ScoredRule;
use crate::algebra::Op;

/// The generic column name skope-rules orders and counts terms by.
fn generic(col: usize) -> String {
    format!("__C__{col}")
}

/// Terms of a rule as skope-rules lists them: canonical string order of (generic name, op).
fn term_features(r: &ScoredRule) -> Vec<usize> {
    if r.rule.is_empty() {
        return vec![r.always_col.unwrap_or(0)];
    }
    let mut terms: Vec<(String, Op, usize)> = r
        .rule
        .conditions()
        .iter()
        .map(|c| (generic(c.feature), c.op, c.feature))
        .collect();
    terms.sort_by(|a, b| (&a.0, a.1).cmp(&(&b.0, b.1)));
    terms.into_iter().map(|t| t.2).collect()
}

fn has(r: &ScoredRule, col: usize, op: Op) -> bool {
    r.rule
        .conditions()
        .iter()
        .any(|c| c.feature == col && c.op == op)
}

fn split(
    group: Vec<ScoredRule>,
    depth: usize,
    used: &mut Vec<usize>,
    leaves: &mut Vec<Vec<ScoredRule>>,
) {
    if group.is_empty() {
        return;
    }
    if depth == 0 {
        leaves.push(group);
        return;
    }
    let mut counts: Vec<(usize, usize)> = Vec::new();
    for r in &group {
        for f in term_features(r) {
            if used.contains(&f) {
                continue;
            }
            match counts.iter_mut().find(|(g, _)| *g == f) {
                Some(e) => e.1 += 1,
                None => counts.push((f, 1)),
            }
        }
    }
    let Some(best) = counts
        .iter()
        .fold(None::<(usize, usize)>, |acc, &(f, n)| match acc {
            Some((_, m)) if m >= n => acc,
            _ => Some((f, n)),
        })
        .map(|(f, _)| f)
    else {
        leaves.push(group);
        return;
    };
    let (mut g1, mut g2, mut g3) = (Vec::new(), Vec::new(), Vec::new());
    for r in group {
        if has(&r, best, Op::Le) {
            g1.push(r);
        } else if has(&r, best, Op::Gt) {
            g2.push(r);
        } else {
            g3.push(r);
        }
    }
    used.push(best);
    for g in [g1, g2, g3] {
        split(g, depth - 1, used, leaves);
    }
    used.pop();
}

/// Keeps, from every cluster of depth `max_depth_duplication`, its first rule of largest F1.
pub(crate) fn deduplicate(rules: Vec<ScoredRule>, max_depth_duplication: usize) -> Vec<ScoredRule> {
    let mut leaves = Vec::new();
    split(rules, max_depth_duplication, &mut Vec::new(), &mut leaves);
    leaves
        .into_iter()
        .map(|g| {
            let mut best = 0;
            for (k, r) in g.iter().enumerate() {
                if r.f1() > g[best].f1() {
                    best = k;
                }
            }
            g.into_iter().nth(best).expect("non-empty cluster")
        })
        .collect()
}
