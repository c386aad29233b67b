//! CART decision trees with scikit-learn 1.3 semantics (`DecisionTreeClassifier` with Gini,
//! `DecisionTreeRegressor` with squared error, best splitter, depth-first growth).
//!
//! As in scikit-learn the tree is grown on `float32` copies of the features; a threshold is the
//! midpoint `a/2 + b/2` (in f64) of two consecutive distinct float32 values (distinct = more than
//! 1e-7 apart), and is stored as f64. Features are visited in a random order drawn with
//! scikit-learn's `rand_r`, which only matters for ties between features; the first best split
//! found wins (strict improvement). Rows with weight 0 are excluded, which is how bagging without
//! replacement hands a tree its rows.
//!
//! Targets: classification expects y ∈ {0, 1}; regression any real y. Sums are accumulated in a
//! fixed order, so ties are broken exactly as scikit-learn does whenever the weighted sums are
//! integers (unit weights and 0/1 targets, the SkopeRules case).

use super::numpy_rng::RandR;

const FEATURE_THRESHOLD: f64 = 1e-7;
const EPSILON: f64 = f64::EPSILON;

/// Split criterion.
///
/// ```
/// use rules::skope::cart::{Criterion, Tree, TreeParams};
/// use rules::skope::numpy_rng::RandR;
/// // Regression on y = 1, 1, 3, 3: the split between x = 2 and 3 leaves two pure leaves,
/// // means 1 and 3.
/// let x: &[f32] = &[1.0, 2.0, 3.0, 4.0];
/// let params = TreeParams {
///     criterion: Criterion::SquaredError,
///     max_depth: None,
///     min_samples_split: 2,
///     max_features: 1,
/// };
/// let tree = Tree::fit(
///     &[x],
///     &[1.0, 1.0, 3.0, 3.0],
///     &[1.0; 4],
///     params,
///     RandR::new(1),
/// );
/// let root = &tree.nodes[0];
/// assert_eq!(
///     (root.split, root.value, root.impurity),
///     (Some((0, 2.5)), 2.0, 1.0)
/// ); // variance 1
/// assert_eq!((tree.nodes[1].value, tree.nodes[2].value), (1.0, 3.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// Gini impurity on two classes {0, 1} (classification tree).
    Gini,
    /// Mean squared error (regression tree).
    SquaredError,
}

/// Growth limits of one tree.
///
/// ```
/// use rules::skope::cart::{Criterion, Tree, TreeParams};
/// use rules::skope::numpy_rng::RandR;
/// let x: &[f32] = &[1.0, 2.0, 3.0, 4.0];
/// let y = [0.0, 1.0, 0.0, 1.0];
/// let stump = TreeParams {
///     criterion: Criterion::Gini,
///     max_depth: Some(1),
///     min_samples_split: 2,
///     max_features: 1,
/// };
/// assert_eq!(
///     Tree::fit(&[x], &y, &[1.0; 4], stump, RandR::new(1)).depth(),
///     1
/// );
/// // Nodes with fewer than 5 rows are leaves: the root of 4 rows is not split.
/// let no_split = TreeParams {
///     min_samples_split: 5,
///     ..stump
/// };
/// assert_eq!(
///     Tree::fit(&[x], &y, &[1.0; 4], no_split, RandR::new(1))
///         .nodes
///         .len(),
///     1
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TreeParams {
    /// Gini for a classification tree, squared error for a regression tree.
    pub criterion: Criterion,
    /// None = unlimited depth.
    pub max_depth: Option<usize>,
    /// A node with fewer rows is a leaf (scikit-learn `min_samples_split`, ≥ 2).
    pub min_samples_split: usize,
    /// Number of features examined per split (scikit-learn `max_features_`, 1..=n_features).
    pub max_features: usize,
}

/// One node; `split` is None for a leaf.
///
/// ```
/// use rules::skope::cart::{Criterion, Tree, TreeParams};
/// use rules::skope::numpy_rng::RandR;
/// // Classes 0, 0, 1, 1 at x = 1, 2, 3, 4; the last row has weight 0 (out of the bag).
/// let x: &[f32] = &[1.0, 2.0, 3.0, 4.0];
/// let params = TreeParams {
///     criterion: Criterion::Gini,
///     max_depth: None,
///     min_samples_split: 2,
///     max_features: 1,
/// };
/// let tree = Tree::fit(
///     &[x],
///     &[0.0, 0.0, 1.0, 1.0],
///     &[1.0, 1.0, 1.0, 0.0],
///     params,
///     RandR::new(1),
/// );
/// let root = &tree.nodes[0];
/// // 3 rows reach the root: Gini 1 - (2/3)^2 - (1/3)^2 = 4/9; class-1 fraction 1/3.
/// assert_eq!((root.n_samples, root.weighted_n_samples), (3, 3.0));
/// assert!((root.impurity - 4.0 / 9.0).abs() < 1e-15 && (root.value - 1.0 / 3.0).abs() < 1e-15);
/// assert_eq!(root.split, Some((0, 2.5)));
/// let (left, right) = (&tree.nodes[root.left], &tree.nodes[root.right]);
/// assert_eq!(
///     (left.n_samples, left.value, right.n_samples, right.value),
///     (2, 0.0, 1, 1.0)
/// );
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// (feature column, threshold): rows with `x <= threshold` go to `left`, others to `right`.
    pub split: Option<(usize, f64)>,
    /// Index in [`Tree::nodes`] of the `x <= threshold` child (meaningless for a leaf).
    pub left: usize,
    /// Index in [`Tree::nodes`] of the `x > threshold` child (meaningless for a leaf).
    pub right: usize,
    /// Rows with non-zero weight reaching the node.
    pub n_samples: usize,
    /// Sum of their weights (bagging multiplicities).
    pub weighted_n_samples: f64,
    /// The criterion's impurity of the node (Gini index, or weighted variance of y).
    pub impurity: f64,
    /// Classification: weighted fraction of class 1; regression: weighted mean of y.
    pub value: f64,
}

/// A fitted tree; node 0 is the root, nodes are numbered in depth-first (left first) order.
///
/// ```
/// use rules::skope::cart::{Criterion, Tree, TreeParams};
/// use rules::skope::numpy_rng::RandR;
/// let x: &[f32] = &[1.0, 2.0, 3.0, 4.0];
/// let params = TreeParams {
///     criterion: Criterion::Gini,
///     max_depth: None,
///     min_samples_split: 2,
///     max_features: 1,
/// };
/// let tree = Tree::fit(
///     &[x],
///     &[0.0, 0.0, 1.0, 1.0],
///     &[1.0; 4],
///     params,
///     RandR::new(1),
/// );
/// // Root, then its left child, then its right child (depth-first, left first).
/// assert_eq!(tree.nodes.len(), 3);
/// assert_eq!((tree.nodes[0].left, tree.nodes[0].right), (1, 2));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Tree {
    /// The nodes, root first.
    pub nodes: Vec<Node>,
}

struct Stats {
    w: f64,
    /// Classification: weighted counts of class 0 and 1; regression: [Σ w·y, Σ w·y²].
    s: [f64; 2],
}

impl Stats {
    fn zero() -> Self {
        Stats {
            w: 0.0,
            s: [0.0; 2],
        }
    }

    fn add(&mut self, criterion: Criterion, w: f64, y: f64) {
        self.w += w;
        match criterion {
            Criterion::Gini => self.s[if y > 0.5 { 1 } else { 0 }] += w,
            Criterion::SquaredError => {
                self.s[0] += w * y;
                self.s[1] += w * y * y;
            }
        }
    }

    fn sub(total: &Stats, left: &Stats) -> Stats {
        Stats {
            w: total.w - left.w,
            s: [total.s[0] - left.s[0], total.s[1] - left.s[1]],
        }
    }

    fn impurity(&self, criterion: Criterion) -> f64 {
        match criterion {
            Criterion::Gini => {
                let sq = self.s[0] * self.s[0] + self.s[1] * self.s[1];
                1.0 - sq / (self.w * self.w)
            }
            Criterion::SquaredError => {
                let m = self.s[0] / self.w;
                self.s[1] / self.w - m * m
            }
        }
    }

    fn value(&self, criterion: Criterion) -> f64 {
        match criterion {
            Criterion::Gini => self.s[1] / self.w,
            Criterion::SquaredError => self.s[0] / self.w,
        }
    }
}

fn proxy(criterion: Criterion, left: &Stats, right: &Stats) -> f64 {
    match criterion {
        Criterion::Gini => -right.w * right.impurity(criterion) - left.w * left.impurity(criterion),
        Criterion::SquaredError => {
            left.s[0] * left.s[0] / left.w + right.s[0] * right.s[0] / right.w
        }
    }
}

struct Best {
    pos: usize,
    feature: usize,
    threshold: f64,
    proxy: f64,
}

struct Splitter<'a> {
    x: &'a [&'a [f32]],
    y: &'a [f64],
    w: &'a [f64],
    params: TreeParams,
    samples: Vec<usize>,
    features: Vec<usize>,
    constant_features: Vec<usize>,
    rng: RandR,
    total_weight: f64,
    buf: Vec<(f32, usize)>,
}

struct SplitResult {
    pos: usize,
    feature: usize,
    threshold: f64,
    impurity_left: f64,
    impurity_right: f64,
    improvement: f64,
}

impl Splitter<'_> {
    fn node_stats(&self, start: usize, end: usize) -> Stats {
        let mut st = Stats::zero();
        for &i in &self.samples[start..end] {
            st.add(self.params.criterion, self.w[i], self.y[i]);
        }
        st
    }

    /// scikit-learn's `node_split_best`. Returns None when no valid split exists.
    fn split(
        &mut self,
        start: usize,
        end: usize,
        impurity: f64,
        total: &Stats,
        n_constant: &mut usize,
    ) -> Option<SplitResult> {
        let crit = self.params.criterion;
        let n_features = self.features.len();
        let n_known_constants = *n_constant;
        let mut n_total_constants = n_known_constants;
        let mut f_i = n_features;
        let mut n_visited = 0usize;
        let mut n_found_constants = 0usize;
        let mut n_drawn_constants = 0usize;
        let mut best: Option<Best> = None;
        let mut best_proxy = f64::NEG_INFINITY;

        while f_i > n_total_constants
            && (n_visited < self.params.max_features
                || n_visited <= n_found_constants + n_drawn_constants)
        {
            n_visited += 1;
            let mut f_j = self
                .rng
                .rand_int(n_drawn_constants, f_i - n_found_constants);
            if f_j < n_known_constants {
                self.features.swap(n_drawn_constants, f_j);
                n_drawn_constants += 1;
                continue;
            }
            f_j += n_found_constants;
            let feature = self.features[f_j];
            let col = self.x[feature];
            self.buf.clear();
            self.buf
                .extend(self.samples[start..end].iter().map(|&i| (col[i], i)));
            self.buf
                .sort_unstable_by(|a, b| a.0.partial_cmp(&b.0).expect("no NaN features"));
            let n = self.buf.len();
            if (self.buf[n - 1].0 as f64) <= (self.buf[0].0 as f64) + FEATURE_THRESHOLD {
                self.features.swap(f_j, n_total_constants);
                n_found_constants += 1;
                n_total_constants += 1;
                continue;
            }
            f_i -= 1;
            self.features.swap(f_i, f_j);

            let mut left = Stats::zero();
            let mut p = 0usize;
            while p < n {
                while p + 1 < n
                    && (self.buf[p + 1].0 as f64) <= (self.buf[p].0 as f64) + FEATURE_THRESHOLD
                {
                    let i = self.buf[p].1;
                    left.add(crit, self.w[i], self.y[i]);
                    p += 1;
                }
                let p_prev = p;
                let i = self.buf[p].1;
                left.add(crit, self.w[i], self.y[i]);
                p += 1;
                if p >= n {
                    continue;
                }
                let right = Stats::sub(total, &left);
                let current = proxy(crit, &left, &right);
                if current > best_proxy {
                    best_proxy = current;
                    let a = self.buf[p_prev].0 as f64;
                    let b = self.buf[p].0 as f64;
                    let mut threshold = a / 2.0 + b / 2.0;
                    if threshold == b || threshold.is_infinite() {
                        threshold = a;
                    }
                    best = Some(Best {
                        pos: start + p,
                        feature,
                        threshold,
                        proxy: current,
                    });
                }
            }
        }

        self.features[..n_known_constants]
            .copy_from_slice(&self.constant_features[..n_known_constants]);
        let (dst, src) = (n_known_constants, n_known_constants + n_found_constants);
        self.constant_features[dst..src].copy_from_slice(&self.features[dst..src]);
        *n_constant = n_total_constants;

        let best = best?;
        debug_assert!(best.proxy == best_proxy);
        let col = self.x[best.feature];
        let slice = &mut self.samples[start..end];
        let (mut l, r): (Vec<usize>, Vec<usize>) = slice
            .iter()
            .partition(|&&i| (col[i] as f64) <= best.threshold);
        let pos = start + l.len();
        debug_assert_eq!(pos, best.pos);
        l.extend(r);
        slice.copy_from_slice(&l);
        let left = self.node_stats(start, pos);
        let right = Stats::sub(total, &left);
        let il = left.impurity(crit);
        let ir = right.impurity(crit);
        let improvement = (total.w / self.total_weight)
            * (impurity - right.w / total.w * ir - left.w / total.w * il);
        Some(SplitResult {
            pos,
            feature: best.feature,
            threshold: best.threshold,
            impurity_left: il,
            impurity_right: ir,
            improvement,
        })
    }
}

/// A node waiting to be grown: (start, end, depth, parent, is_left, impurity, n_constant_features).
type StackRecord = (usize, usize, usize, Option<usize>, bool, f64, usize);

impl Tree {
    /// Fits a tree on the rows with positive weight. `x` is column-major float32 (`x[j][i]` =
    /// feature j of row i), `y` and `weights` have one entry per row, `rng` is the splitter's
    /// `rand_r` state (see [`RandR::for_tree_seed`]). Panics on NaN features (callers validate).
    ///
    /// ```
    /// use rules::skope::cart::{Criterion, Tree, TreeParams};
    /// use rules::skope::numpy_rng::RandR;
    /// // Two columns; only the second separates the classes 0, 0, 1, 1.
    /// let (a, b): (&[f32], &[f32]) = (&[5.0, 1.0, 4.0, 2.0], &[0.0, 0.25, 0.75, 1.0]);
    /// let params = TreeParams {
    ///     criterion: Criterion::Gini,
    ///     max_depth: None,
    ///     min_samples_split: 2,
    ///     max_features: 2,
    /// };
    /// let tree = Tree::fit(
    ///     &[a, b],
    ///     &[0.0, 0.0, 1.0, 1.0],
    ///     &[1.0; 4],
    ///     params,
    ///     RandR::new(1),
    /// );
    /// // Threshold = midpoint 0.25/2 + 0.75/2 of the two neighbouring values.
    /// assert_eq!(tree.nodes[0].split, Some((1, 0.5)));
    /// assert_eq!(tree.depth(), 1);
    /// ```
    pub fn fit(x: &[&[f32]], y: &[f64], weights: &[f64], params: TreeParams, rng: RandR) -> Tree {
        let n_features = x.len();
        let samples: Vec<usize> = (0..y.len()).filter(|&i| weights[i] != 0.0).collect();
        let total_weight: f64 = samples.iter().map(|&i| weights[i]).sum();
        let mut sp = Splitter {
            x,
            y,
            w: weights,
            params,
            samples,
            features: (0..n_features).collect(),
            constant_features: vec![0; n_features],
            rng,
            total_weight,
            buf: Vec::new(),
        };
        let max_depth = params.max_depth.unwrap_or(usize::MAX);
        let mut nodes: Vec<Node> = Vec::new();
        let mut stack: Vec<StackRecord> =
            vec![(0, sp.samples.len(), 0, None, false, f64::INFINITY, 0)];
        let mut first = true;
        while let Some((start, end, depth, parent, is_left, mut impurity, mut n_const)) =
            stack.pop()
        {
            let n_node = end - start;
            let stats = sp.node_stats(start, end);
            let mut is_leaf = depth >= max_depth || n_node < params.min_samples_split || n_node < 2;
            if first {
                impurity = stats.impurity(params.criterion);
                first = false;
            }
            is_leaf = is_leaf || impurity <= EPSILON;
            let mut split = None;
            if !is_leaf {
                split = sp.split(start, end, impurity, &stats, &mut n_const);
                match &split {
                    Some(s) if s.pos < end && s.improvement + EPSILON >= 0.0 => {}
                    _ => is_leaf = true,
                }
            }
            let id = nodes.len();
            nodes.push(Node {
                split: None,
                left: 0,
                right: 0,
                n_samples: n_node,
                weighted_n_samples: stats.w,
                impurity,
                value: stats.value(params.criterion),
            });
            if let Some(p) = parent {
                if is_left {
                    nodes[p].left = id;
                } else {
                    nodes[p].right = id;
                }
            }
            if !is_leaf {
                let s = split.expect("checked above");
                nodes[id].split = Some((s.feature, s.threshold));
                stack.push((
                    s.pos,
                    end,
                    depth + 1,
                    Some(id),
                    false,
                    s.impurity_right,
                    n_const,
                ));
                stack.push((
                    start,
                    s.pos,
                    depth + 1,
                    Some(id),
                    true,
                    s.impurity_left,
                    n_const,
                ));
            }
        }
        Tree { nodes }
    }

    /// Leaf reached by a float64 row compared as float32, as scikit-learn's `apply` does.
    ///
    /// ```
    /// use rules::skope::cart::{Criterion, Tree, TreeParams};
    /// use rules::skope::numpy_rng::RandR;
    /// let x: &[f32] = &[1.0, 2.0, 3.0, 4.0];
    /// let params = TreeParams {
    ///     criterion: Criterion::Gini,
    ///     max_depth: None,
    ///     min_samples_split: 2,
    ///     max_features: 1,
    /// };
    /// let tree = Tree::fit(
    ///     &[x],
    ///     &[0.0, 0.0, 1.0, 1.0],
    ///     &[1.0; 4],
    ///     params,
    ///     RandR::new(1),
    /// );
    /// // Split x <= 2.5: node 1 on the left, node 2 on the right.
    /// assert_eq!(
    ///     [0.0, 2.5, 2.6, 10.0].map(|v| tree.apply(&[v])),
    ///     [1, 1, 2, 2]
    /// );
    /// ```
    pub fn apply(&self, row: &[f64]) -> usize {
        let mut k = 0;
        while let Some((f, t)) = self.nodes[k].split {
            k = if (row[f] as f32 as f64) <= t {
                self.nodes[k].left
            } else {
                self.nodes[k].right
            };
        }
        k
    }

    /// Maximum depth of a leaf (0 for a single leaf).
    ///
    /// ```
    /// use rules::skope::cart::{Criterion, Tree, TreeParams};
    /// use rules::skope::numpy_rng::RandR;
    /// let x: &[f32] = &[1.0, 2.0, 3.0, 4.0];
    /// let params = TreeParams {
    ///     criterion: Criterion::Gini,
    ///     max_depth: None,
    ///     min_samples_split: 2,
    ///     max_features: 1,
    /// };
    /// // Classes 0, 1, 0, 1 need more than one split; a pure node is a single leaf.
    /// assert!(
    ///     Tree::fit(
    ///         &[x],
    ///         &[0.0, 1.0, 0.0, 1.0],
    ///         &[1.0; 4],
    ///         params,
    ///         RandR::new(1)
    ///     )
    ///     .depth()
    ///         >= 2
    /// );
    /// assert_eq!(
    ///     Tree::fit(&[x], &[1.0; 4], &[1.0; 4], params, RandR::new(1)).depth(),
    ///     0
    /// );
    /// ```
    pub fn depth(&self) -> usize {
        fn rec(t: &Tree, k: usize) -> usize {
            match t.nodes[k].split {
                None => 0,
                Some(_) => 1 + rec(t, t.nodes[k].left).max(rec(t, t.nodes[k].right)),
            }
        }
        rec(self, 0)
    }
}
