//! SkopeRules against the real skope-rules 1.0.1 (xai venv, scripts/skope_ref.py) on the paper's
//! topological collision split (fit on train, predict on test).

mod skope_common;
use rules::skope::{OobMode, SkopeParams, SkopeRules};
use skope_common::*;

fn compare(oob: OobMode, n_estimators: usize, mdd: Option<usize>, precision_min: f64) {
    let (x, y) = paper_split("ExpTopologicalCollision", "train");
    let names = names(&TOPO);
    let dir = testkit::temp_dir("skope-parity");
    let train = dir.join("train.csv");
    write_csv(&train, &names, &x, &y);
    let (tx, ty) = paper_split("ExpTopologicalCollision", "test");
    let test = dir.join("test.csv");
    write_csv(&test, &names, &tx, &ty);
    let ne = n_estimators.to_string();
    let pm = precision_min.to_string();
    let mut args = vec![
        "fit",
        "--train",
        train.to_str().unwrap(),
        "--test",
        test.to_str().unwrap(),
        "--oob",
        if oob == OobMode::PaperMirror {
            "pypi"
        } else {
            "fixed"
        },
        "--n-estimators",
        &ne,
        "--precision-min",
        &pm,
    ];
    let md = mdd.map(|d| d.to_string());
    if let Some(d) = &md {
        args.extend(["--max-depth-duplication", d]);
    }
    let reference = skope_ref(&args);
    let params = SkopeParams {
        n_estimators,
        max_depth_duplication: mdd,
        precision_min,
        oob,
        ..SkopeParams::default()
    };
    let ours = SkopeRules::fit(&x, &y, &names, &params).unwrap();
    let theirs = reference["rules"].as_array().unwrap();
    let ours_txt: Vec<String> = ours
        .rules
        .iter()
        .map(|r| {
            format!(
                "{} | {} | {} | {}",
                r.rule, r.precision, r.recall, r.support
            )
        })
        .collect();
    let theirs_txt: Vec<String> = theirs
        .iter()
        .map(|r| {
            let rule = rules::Rule::parse(r[0].as_str().unwrap(), &names).unwrap();
            format!("{} | {} | {} | {}", rule, float(&r[1]), float(&r[2]), r[3])
        })
        .collect();
    assert_eq!(ours_txt, theirs_txt);
    let their_pred: Vec<bool> = reference["test_pred"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_i64().unwrap() == 1)
        .collect();
    assert_eq!(ours.predict(&tx).unwrap(), their_pred, "test predictions");
}

/// The paper's refit configuration for the collision model (precision_min 0.5, 100 trees,
/// max_depth_duplication 5) with the PyPI build's mirrored "OOB" rows: identical rules, scores and
/// supports as skope-rules (whose output also equals the paper's shipped rule file).
#[test]
fn same_rules_as_skope_rules_paper_mirror() {
    compare(OobMode::PaperMirror, 100, Some(5), 0.5);
}

/// Same with true OOB rows (skope-rules with boolean masks), 10 trees, no de-duplication.
#[test]
fn same_rules_as_skope_rules_true_oob() {
    compare(OobMode::OutOfBag, 10, None, 0.6);
}
