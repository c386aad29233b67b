//! CART against scikit-learn 1.3.0's DecisionTreeClassifier / DecisionTreeRegressor (xai venv):
//! identical tree structure, split features, thresholds (bit for bit) and node sizes.

mod skope_common;
use rules::skope::cart::{Criterion, Tree, TreeParams};
use rules::skope::numpy_rng::RandR;
use skope_common::*;

/// Deterministic test data: `n` rows of `p` features; `grid` > 0 rounds values to multiples of
/// 1/grid (creating ties), 0 keeps them distinct.
fn data(n: usize, p: usize, grid: f64, seed: u64) -> (Vec<Vec<f64>>, Vec<bool>) {
    let mut s = seed;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut x = Vec::new();
    let mut y = Vec::new();
    for _ in 0..n {
        let mut r: Vec<f64> = (0..p).map(|_| next() * 3.0 - 1.0).collect();
        if grid > 0.0 {
            r.iter_mut().for_each(|v| *v = (*v * grid).round() / grid);
        }
        let score = r[0] - 0.5 * r[1] + 0.3 * next();
        y.push(score > 0.4);
        x.push(r);
    }
    (x, y)
}

fn compare(criterion: Criterion, max_depth: Option<usize>, grid: f64, seed: u32, n: usize) {
    let p = 3;
    let (x, y) = data(n, p, grid, 7 + seed as u64);
    let names: Vec<String> = (0..p).map(|j| format!("f{j}")).collect();
    let dir = testkit::temp_dir("skope-cart");
    let path = dir.join("d.csv");
    write_csv(&path, &names, &x, &y);
    let crit = match criterion {
        Criterion::Gini => "gini",
        Criterion::SquaredError => "squared_error",
    };
    let md = max_depth.map(|d| d.to_string());
    let s = seed.to_string();
    let mut args = vec![
        "cart",
        "--data",
        path.to_str().unwrap(),
        "--criterion",
        crit,
        "--seed",
        &s,
    ];
    if let Some(d) = &md {
        args.extend(["--max-depth", d]);
    }
    let r = skope_ref(&args);
    let cols: Vec<Vec<f32>> = (0..p)
        .map(|j| x.iter().map(|r| r[j] as f32).collect())
        .collect();
    let col_refs: Vec<&[f32]> = cols.iter().map(|c| c.as_slice()).collect();
    let yv: Vec<f64> = y.iter().map(|&b| b as u8 as f64).collect();
    let params = TreeParams {
        criterion,
        max_depth,
        min_samples_split: 2,
        max_features: p,
    };
    let tree = Tree::fit(
        &col_refs,
        &yv,
        &vec![1.0; n],
        params,
        RandR::for_tree_seed(seed),
    );
    let ints = |k: &str| -> Vec<i64> {
        r[k].as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_i64().unwrap())
            .collect()
    };
    let thresholds = floats(&r["threshold"]);
    let (feature, left, right, sizes) = (
        ints("feature"),
        ints("left"),
        ints("right"),
        ints("n_node_samples"),
    );
    assert_eq!(tree.nodes.len(), feature.len(), "node count");
    for (k, node) in tree.nodes.iter().enumerate() {
        assert_eq!(node.n_samples as i64, sizes[k], "node {k} size");
        match node.split {
            None => assert_eq!(feature[k], -2, "node {k} should be a leaf"),
            Some((f, t)) => {
                assert_eq!(f as i64, feature[k], "node {k} feature");
                assert_eq!(t, thresholds[k], "node {k} threshold");
                assert_eq!(node.left as i64, left[k], "node {k} left");
                assert_eq!(node.right as i64, right[k], "node {k} right");
            }
        }
    }
}

/// Distinct values (no ties): the structure must not depend on the RNG at all.
#[test]
fn classifier_matches_sklearn_without_ties() {
    compare(Criterion::Gini, Some(4), 0.0, 0, 60);
    compare(Criterion::Gini, None, 0.0, 3, 40);
}

#[test]
fn regressor_matches_sklearn_without_ties() {
    compare(Criterion::SquaredError, Some(4), 0.0, 0, 60);
    compare(Criterion::SquaredError, None, 0.0, 5, 40);
}

/// Values on a coarse grid (many ties between features and positions): tie-breaks follow
/// scikit-learn's random feature order, reproduced from `random_state`.
#[test]
fn trees_match_sklearn_with_ties() {
    for seed in [0, 1, 42] {
        compare(Criterion::Gini, Some(3), 2.0, seed, 80);
        compare(Criterion::SquaredError, Some(3), 2.0, seed, 80);
    }
}
