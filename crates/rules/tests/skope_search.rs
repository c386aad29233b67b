//! The paper's randomised search: sampler and CV against scikit-learn / skope-rules.

mod skope_common;
use rules::skope::{
    Config, OobMode, SearchParams, SearchSpace, SkopeParams, kfold, sample_configs, search,
};
use skope_common::*;

/// Reference: docs/paper-pipeline.md §5.2 lists the 10 configurations the paper's
/// RandomizedSearchCV(random_state=25) sampled, as (precision_min, n_estimators, mdd).
#[test]
fn paper_sampler_draws_the_papers_ten_configurations() {
    let got: Vec<(f64, usize, usize)> = sample_configs(&SearchSpace::paper(), 10, 25)
        .iter()
        .map(|c| {
            (
                c.precision_min,
                c.n_estimators,
                c.max_depth_duplication.unwrap(),
            )
        })
        .collect();
    let want = [
        (0.9, 10, 3),
        (0.7, 100, 2),
        (0.8, 100, 2),
        (0.9, 100, 3),
        (0.7, 50, 2),
        (0.6, 100, 5),
        (0.7, 100, 3),
        (0.5, 10, 5),
        (0.5, 100, 5),
        (0.5, 100, 7),
    ];
    assert_eq!(got, want);
}

/// Hand-worked: KFold(5) on 12 rows has test folds of sizes 3, 3, 2, 2, 2.
#[test]
fn kfold_is_unshuffled_sklearn_kfold() {
    assert_eq!(kfold(12, 5), vec![0..3, 3..6, 6..8, 8..10, 10..12]);
}

/// A small search (3 draws of a 2×2×3 grid, first 1000 paper training rows, both OOB modes)
/// gives the same sampled configurations, the same mean CV F1 bit for bit, the same best and the
/// same refitted rules as RandomizedSearchCV over skope-rules.
#[test]
fn small_search_matches_randomized_search_cv() {
    let (x, y) = paper_split("ExpTopologicalCollision", "train");
    let (x, y) = (&x[..1000], &y[..1000]);
    let names = names(&TOPO);
    let dir = testkit::temp_dir("skope-search");
    let train = dir.join("train.csv");
    write_csv(&train, &names, x, y);
    for (oob, flag) in [(OobMode::PaperMirror, "pypi"), (OobMode::OutOfBag, "fixed")] {
        let reference = skope_ref(&[
            "search",
            "--train",
            train.to_str().unwrap(),
            "--oob",
            flag,
            "--grid",
            "small",
            "--n-iter",
            "3",
        ]);
        let params = SearchParams {
            base: SkopeParams {
                oob,
                ..SkopeParams::default()
            },
            space: SearchSpace {
                n_estimators: vec![5, 10],
                max_depth_duplication: vec![Some(2), Some(3)],
                precision_min: vec![0.5, 0.6, 0.7],
            },
            n_iter: 3,
            ..SearchParams::default()
        };
        let ours = search(x, y, &names, &params).unwrap();
        let their_configs: Vec<Config> = reference["cv_params"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Config {
                n_estimators: p["n_estimators"].as_u64().unwrap() as usize,
                max_depth_duplication: Some(p["max_depth_duplication"].as_u64().unwrap() as usize),
                precision_min: p["precision_min"].as_f64().unwrap(),
            })
            .collect();
        assert_eq!(ours.configs, their_configs, "{flag}");
        let their_f1 = floats(&reference["cv_mean_f1"]);
        assert_eq!(ours.cv_mean_f1, their_f1, "{flag}");
        let their_rules: Vec<String> = reference["rules"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                rules::Rule::parse(r[0].as_str().unwrap(), &names)
                    .unwrap()
                    .to_string()
            })
            .collect();
        let our_rules: Vec<String> = ours
            .model
            .rules
            .iter()
            .map(|r| r.rule.to_string())
            .collect();
        assert_eq!(our_rules, their_rules, "{flag}");
    }
}
