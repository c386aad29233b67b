//! The union of the border points' anchors, simplified: only valid anchors, no anchor that another
//! contains, and the smallest set that covers the training rows the full union covers (exact search, greedy beyond a budget),
//! capped (the rest reported, never silently lost).

use super::error::AnchorError;
use super::explainer::Explanation;
use super::union::{DistinctAnchor, Thresholds, distinct_anchors};
use crate::algebra::{FlatRows, Rule, RuleSet};
use serde::Serialize;

/// Whether every point of `inner`'s box lies in `outer`'s (per feature, `inner`'s interval inside
/// `outer`'s; a feature `outer` does not bound is unbounded).
///
/// ```
/// use rules::Rule;
/// use rules::anchors::simplify::box_contains;
/// let names = ["x", "y"];
/// let r = |s: &str| Rule::parse(s, &names).unwrap();
/// assert!(box_contains(&r("x > 1"), &r("x > 2 and y <= 0")));
/// assert!(!box_contains(&r("x > 2 and y <= 0"), &r("x > 1")));
/// assert!(!box_contains(&r("x > 1 and x <= 3"), &r("x > 2"))); // x may exceed 3
/// assert!(box_contains(&r("x > 1"), &r("x > 1")));
/// ```
pub fn box_contains(outer: &Rule, inner: &Rule) -> bool {
    let inner_iv = inner.intervals();
    outer.intervals().iter().all(|o| {
        let Some(i) = inner_iv.iter().find(|i| i.feature == o.feature) else {
            return false;
        };
        let lower_ok = o.lower.is_none_or(|ol| i.lower.is_some_and(|il| il >= ol));
        let upper_ok = o.upper.is_none_or(|ou| i.upper.is_some_and(|iu| iu <= ou));
        lower_ok && upper_ok
    })
}

/// Why an anchor is not in the simplified union.
///
/// ```
/// use rules::anchors::simplify::DropReason;
/// let r = DropReason::ContainedIn { by: 0 };
/// assert_eq!(serde_json::to_string(&r).unwrap(), r#"{"reason":"contained_in","by":0}"#);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum DropReason {
    /// Its box lies inside the box of anchor `by` (an index into the input list).
    ContainedIn {
        /// The containing anchor.
        by: usize,
    },
    /// Every training row it covers is covered by the kept anchors.
    Redundant,
    /// Needed to cover every training row the full union covers, but beyond the cap.
    OverCap {
        /// Training rows only it (of the greedy order) would have added.
        train_rows_lost: usize,
    },
}

/// The result of [`simplify`]: indices into the input rules.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::simplify::simplify;
/// let r = |s: &str| Rule::parse(s, &["x"]).unwrap();
/// let s = simplify(&[r("x > 2"), r("x > 1")], &[0.0, 1.5, 2.5], 1, Some(5)).unwrap();
/// assert_eq!((s.kept, s.covered_full, s.covered_kept), (vec![1], 2, 2));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Simplified {
    /// The anchors of the simplified union, in greedy order (most training rows first).
    pub kept: Vec<usize>,
    /// Per kept anchor, the training rows it adds to those before it.
    pub added_rows: Vec<usize>,
    /// The other anchors, with the reason (in input order).
    pub dropped: Vec<(usize, DropReason)>,
    /// Training rows the union of all the input anchors covers.
    pub covered_full: usize,
    /// Training rows the kept anchors cover.
    pub covered_kept: usize,
}

/// Simplifies the union of `rules`: (1) drop every rule whose box another rule's box contains
/// (reported with the first maximal container); (2) greedy set cover of the training rows
/// (`train`, row-major, `n_features` columns) the remaining union covers: repeatedly keep the rule
/// adding the most uncovered rows (ties: the earlier rule) until none adds a row; (3) keep at most
/// `max_anchors` (None: no cap), the later ones reported with the rows they would add. When no rule
/// covers any training row the first remaining rule is kept, so a non-empty input gives a
/// non-empty union.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::simplify::{DropReason, simplify};
/// let r = |s: &str| Rule::parse(s, &["x", "y"]).unwrap();
/// let rules = [r("x > 5"), r("x > 6 and y <= 1"), r("y > 8"), r("x <= 1")];
/// // Training rows (x, y): 3 with x > 5, 1 with y > 8, 2 with x <= 1.
/// let train = [6.0, 0.0, 7.0, 0.5, 9.0, 9.0, 2.0, 9.0, 0.0, 0.0, 1.0, 3.0];
/// let s = simplify(&rules, &train, 2, Some(2)).unwrap();
/// assert_eq!(s.kept, [0, 3]); // x > 5 (3 rows), then x <= 1 (2 rows)
/// assert_eq!(s.added_rows, [3, 2]);
/// assert_eq!(
///     s.dropped,
///     [(1, DropReason::ContainedIn { by: 0 }), (2, DropReason::OverCap { train_rows_lost: 1 })]
/// );
/// assert_eq!((s.covered_full, s.covered_kept), (6, 5));
/// ```
pub fn simplify(
    rules: &[Rule],
    train: &[f64],
    n_features: usize,
    max_anchors: Option<usize>,
) -> Result<Simplified, AnchorError> {
    let rows = FlatRows::new(train, n_features)?;
    let mut dropped: Vec<(usize, DropReason)> = Vec::new();
    let contained = |i: usize, j: usize| i != j && box_contains(&rules[j], &rules[i]);
    let maximal: Vec<usize> = (0..rules.len())
        .filter(|&i| !(0..rules.len()).any(|j| contained(i, j)))
        .collect();
    for i in 0..rules.len() {
        if !maximal.contains(&i) {
            let by = *maximal
                .iter()
                .find(|&&j| contained(i, j))
                .expect("a finite partial order has a maximal element above every element");
            dropped.push((i, DropReason::ContainedIn { by }));
        }
    }
    let fired: Vec<Vec<bool>> = maximal
        .iter()
        .map(|&i| rules[i].evaluate(&rows))
        .collect::<Result<_, _>>()?;
    let n_rows = train.len() / n_features.max(1);
    let covered_full = (0..n_rows).filter(|&r| fired.iter().any(|f| f[r])).count();
    // The greedy cover (most uncovered rows first, ties to the earlier): the exact search below
    // replaces it where it is not the smallest.
    let mut order: Vec<(usize, usize)> = greedy_order(&fired, &[]);
    if order.is_empty() && !maximal.is_empty() {
        order.push((0, 0));
    }
    let cap = max_anchors.unwrap_or(usize::MAX);
    if let Some(best) = exact_cover(&fired, covered_full, order.len(), cap) {
        order = greedy_order(&fired, &best);
    }
    for (k, &i) in maximal.iter().enumerate() {
        if !order.iter().any(|(o, _)| *o == k) {
            dropped.push((i, DropReason::Redundant));
        }
    }
    for &(k, g) in order.iter().skip(cap) {
        dropped.push((maximal[k], DropReason::OverCap { train_rows_lost: g }));
    }
    order.truncate(cap);
    dropped.sort_by_key(|(i, _)| *i);
    let covered_kept = (0..n_rows)
        .filter(|&r| order.iter().any(|&(k, _)| fired[k][r]))
        .count();
    Ok(Simplified {
        kept: order.iter().map(|&(k, _)| maximal[k]).collect(),
        added_rows: order.iter().map(|&(_, g)| g).collect(),
        dropped,
        covered_full,
        covered_kept,
    })
}

/// Bit sets of the training rows each anchor fires on.
fn bitsets(fired: &[Vec<bool>]) -> Vec<Vec<u64>> {
    fired
        .iter()
        .map(|f| {
            let mut b = vec![0u64; f.len().div_ceil(64)];
            for (r, &on) in f.iter().enumerate() {
                if on {
                    b[r / 64] |= 1 << (r % 64);
                }
            }
            b
        })
        .collect()
}

/// Calls `visit` on every k-subset of 0..n in lexicographic order until it returns true.
fn each_subset(n: usize, k: usize, visit: &mut impl FnMut(&[usize]) -> bool) -> bool {
    let mut idx: Vec<usize> = (0..k).collect();
    if k > n {
        return false;
    }
    loop {
        if visit(&idx) {
            return true;
        }
        let Some(i) = (0..k).rev().find(|&i| idx[i] != i + n - k) else {
            return false;
        };
        idx[i] += 1;
        for j in i + 1..k {
            idx[j] = idx[j - 1] + 1;
        }
    }
}

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

/// Subsets searched at most by [`exact_cover`] (beyond, the greedy cover stands).
const EXACT_BUDGET: f64 = 2e6;

/// The exact answer where the greedy cover may not be it: the fewest anchors covering all
/// `covered_full` rows when fewer than `greedy_len` can (the greedy cover is only a ln n
/// approximation), or, when every cover needs more than `cap`, the `cap` anchors that cover the
/// most rows. None when the greedy result is already optimal or the search would exceed
/// [`EXACT_BUDGET`] subsets. Ties: the lexicographically first subset (deterministic).
fn exact_cover(
    fired: &[Vec<bool>],
    covered_full: usize,
    greedy_len: usize,
    cap: usize,
) -> Option<Vec<usize>> {
    let n = fired.len();
    let sets = bitsets(fired);
    let words = sets.first().map_or(0, Vec::len);
    let count = |idx: &[usize]| -> usize {
        (0..words)
            .map(|w| {
                idx.iter()
                    .fold(0u64, |acc, &k| acc | sets[k][w])
                    .count_ones() as usize
            })
            .sum()
    };
    let budget: f64 = (1..greedy_len.min(cap + 1)).map(|k| binomial(n, k)).sum();
    if budget > EXACT_BUDGET {
        return None;
    }
    for k in 1..greedy_len.min(cap + 1) {
        let mut found = Vec::new();
        if each_subset(n, k, &mut |idx| {
            let full = count(idx) == covered_full;
            if full {
                found = idx.to_vec();
            }
            full
        }) {
            return Some(found);
        }
    }
    if greedy_len <= cap || binomial(n, cap) > EXACT_BUDGET {
        return None;
    }
    // No cover within the cap: the cap-subset covering the most rows.
    let mut best: Option<(usize, Vec<usize>)> = None;
    each_subset(n, cap, &mut |idx| {
        let c = count(idx);
        if best.as_ref().is_none_or(|(b, _)| c > *b) {
            best = Some((c, idx.to_vec()));
        }
        false
    });
    best.map(|(_, idx)| idx)
}

/// `members` (positions into `fired`) in greedy order, each with the rows it adds to those before,
/// then the other anchors greedily while they add rows (those are the ones over the cap).
fn greedy_order(fired: &[Vec<bool>], members: &[usize]) -> Vec<(usize, usize)> {
    let n_rows = fired.first().map_or(0, Vec::len);
    let mut covered = vec![false; n_rows];
    let mut order = Vec::new();
    greedy_from(fired, members.to_vec(), &mut covered, &mut order, false);
    let rest: Vec<usize> = (0..fired.len()).filter(|k| !members.contains(k)).collect();
    greedy_from(fired, rest, &mut covered, &mut order, true);
    order
}

fn greedy_from(
    fired: &[Vec<bool>],
    mut left: Vec<usize>,
    covered: &mut [bool],
    order: &mut Vec<(usize, usize)>,
    stop_at_zero: bool,
) {
    let n_rows = covered.len();
    while !left.is_empty() {
        let gain = |k: usize| (0..n_rows).filter(|&r| fired[k][r] && !covered[r]).count();
        let (pos, g) = left
            .iter()
            .enumerate()
            .map(|(p, &k)| (p, gain(k)))
            .fold(None::<(usize, usize)>, |best, (p, g)| match best {
                Some((_, bg)) if bg >= g => best,
                _ => Some((p, g)),
            })
            .expect("non-empty");
        if stop_at_zero && g == 0 {
            break;
        }
        let k = left.remove(pos);
        for (r, c) in covered.iter_mut().enumerate() {
            *c |= fired[k][r];
        }
        order.push((k, g));
    }
}

/// How the border points' anchors become one union.
///
/// ```
/// use rules::anchors::simplify::UnionPolicy;
/// use rules::anchors::union::Thresholds;
/// let p = UnionPolicy::paper();
/// assert_eq!((p.thresholds, p.valid_only, p.max_anchors), (Thresholds::TwoDecimals, false, None));
/// let d = UnionPolicy::default();
/// assert_eq!((d.thresholds, d.valid_only, d.simplify, d.max_anchors), (Thresholds::Exact, true, true, Some(5)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct UnionPolicy {
    /// Exact cut values, or the paper's 2-decimal re-typing.
    pub thresholds: Thresholds,
    /// Only valid anchors enter (false: anchor-exp's fallbacks too, as in the paper).
    pub valid_only: bool,
    /// Drop contained and redundant anchors ([`simplify`]); false keeps every distinct anchor.
    pub simplify: bool,
    /// At most this many anchors after simplification (None: no cap).
    pub max_anchors: Option<usize>,
}

impl Default for UnionPolicy {
    fn default() -> Self {
        UnionPolicy {
            thresholds: Thresholds::Exact,
            valid_only: true,
            simplify: true,
            max_anchors: Some(5),
        }
    }
}

impl UnionPolicy {
    /// The paper's union: every distinct non-empty +1 anchor (fallbacks included), 2-decimal
    /// thresholds, no simplification.
    ///
    /// ```
    /// use rules::anchors::simplify::UnionPolicy;
    /// assert!(!UnionPolicy::paper().simplify);
    /// ```
    pub fn paper() -> Self {
        UnionPolicy {
            thresholds: Thresholds::TwoDecimals,
            valid_only: false,
            simplify: false,
            max_anchors: None,
        }
    }
}

/// The union of the explained points' anchors under a policy.
///
/// See [`build_union`] for an example.
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltUnion {
    /// Every distinct non-empty +1 anchor that may enter (valid ones only under `valid_only`).
    pub anchors: Vec<DistinctAnchor>,
    /// Indices into `anchors` of the union's members, in union order.
    pub kept: Vec<usize>,
    /// The simplification (None when the policy does not simplify).
    pub simplified: Option<Simplified>,
    /// Explained +1 points whose anchor is not valid (none under the paper's policy).
    pub invalid_points: Vec<usize>,
    /// The union: the OR of the kept anchors.
    pub set: RuleSet,
}

/// Builds the union of `explained` (point index, explanation) under `policy`; `train` (row-major,
/// `n_features` columns) are the training rows the simplification covers.
///
/// ```
/// use rules::Rule;
/// use rules::anchors::Explanation;
/// use rules::anchors::simplify::{UnionPolicy, build_union};
/// let e = |rule: &str, valid: bool| Explanation {
///     label: 1,
///     rule: Rule::parse(rule, &["x"]).unwrap(),
///     names: vec![],
///     precision: 1.0,
///     coverage: 0.5,
///     prefix_precision: vec![],
///     prefix_coverage: vec![],
///     valid,
///     validation: None,
///     n_samples: 100,
/// };
/// let explained = [(0, e("x > 2", true)), (1, e("x > 1", true)), (2, e("x > 0", false))];
/// let train = [0.5, 1.5, 2.5];
/// let u = build_union(&explained, &UnionPolicy::default(), &train, 1).unwrap();
/// assert_eq!(u.invalid_points, [2]); // never enters the union
/// assert_eq!(u.set.to_string(), "(x > 1.0)"); // x > 2 lies inside x > 1
/// let paper = build_union(&explained, &UnionPolicy::paper(), &train, 1).unwrap();
/// assert_eq!(paper.set.len(), 3);
/// ```
pub fn build_union(
    explained: &[(usize, Explanation)],
    policy: &UnionPolicy,
    train: &[f64],
    n_features: usize,
) -> Result<BuiltUnion, AnchorError> {
    let mut invalid_points = Vec::new();
    let entering: Vec<(usize, Explanation)> = explained
        .iter()
        .filter(|(i, e)| {
            let keep = !policy.valid_only || e.valid;
            if !keep && e.label == 1 {
                invalid_points.push(*i);
            }
            keep
        })
        .cloned()
        .collect();
    let anchors = distinct_anchors(&entering, policy.thresholds);
    let rules: Vec<Rule> = anchors.iter().map(|a| a.rule.clone()).collect();
    let (kept, simplified) = if policy.simplify {
        let s = simplify(&rules, train, n_features, policy.max_anchors)?;
        (s.kept.clone(), Some(s))
    } else {
        let n = rules.len().min(policy.max_anchors.unwrap_or(usize::MAX));
        ((0..n).collect(), None)
    };
    let set = RuleSet::new(kept.iter().map(|&k| rules[k].clone()).collect());
    Ok(BuiltUnion {
        anchors,
        kept,
        simplified,
        invalid_points,
        set,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    // Hand-made set-cover instance where greedy is not optimal. Rows (x, y): r1 (1, 1), r2 (2, 1),
    // r3 (3, 2), r4 (4, 2), r5 (5, 1), r6 (6, 2). A = x <= 4 covers r1-r4 (4 rows), B = y <= 1
    // covers r1, r2, r5, C = y > 1 covers r3, r4, r6. Greedy takes A, then B and C (3 anchors);
    // B and C alone cover all six rows.
    #[test]
    fn the_smallest_cover_not_the_greedy_one() {
        let names = ["x", "y"];
        let r = |s: &str| Rule::parse(s, &names).unwrap();
        let rules = [r("x <= 4"), r("y <= 1"), r("y > 1")];
        let train = [1.0, 1.0, 2.0, 1.0, 3.0, 2.0, 4.0, 2.0, 5.0, 1.0, 6.0, 2.0];
        let s = simplify(&rules, &train, 2, Some(5)).unwrap();
        assert_eq!(s.kept.len(), 2, "{s:?}");
        let mut kept = s.kept.clone();
        kept.sort();
        assert_eq!(kept, [1, 2]);
        assert_eq!((s.covered_full, s.covered_kept), (6, 6));
        assert_eq!(s.dropped, [(0, DropReason::Redundant)]);
        // Capped at 1: the single anchor covering most rows (A, 4 rows); the cover needs 2 more.
        let one = simplify(&rules, &train, 2, Some(1)).unwrap();
        assert_eq!((one.kept.clone(), one.covered_kept), (vec![0], 4));
        assert!(
            one.dropped
                .iter()
                .all(|(_, d)| matches!(d, DropReason::OverCap { .. }))
        );
    }
}
