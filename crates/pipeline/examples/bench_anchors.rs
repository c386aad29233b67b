//! Times the Anchors explanations of a region's border points inside the process (data loading,
//! SVM scoring and border selection excluded), for `scripts/bench_anchors.sh`, which runs
//! anchor-exp on the same points in the same invocation and prints the ratio.
//!
//! usage: bench_anchors SPLIT_DIR SVM_JSON LABEL FEATURES METHOD COMPAT REPEATS
//!   SPLIT_DIR   the paper's experiment folder (dataset.csv and the split files)
//!   SVM_JSON    its exported SVM (`<exp>_svm_params.json`)
//!   LABEL       safe | efficient;  FEATURES topological | behavior;  METHOD ps | cp
//!   COMPAT      paper (anchor-exp's settings, as the bench's peer) | default (valid anchors)
//! Prints one line per repeat, `repeat R points N seconds S`, then the border points as CSV rows
//! `point,<features...>` (for the peer).

use pipeline::border_anchors::{AnchorSettings, explain_border, region_border};
use pipeline::regions::{ModelSource, model_for, region_config};
use rules::anchors::AnchorExplainer;
use safety::{FeatureSet, Method, Outcome, SplitData};
use std::time::Instant;
use vocab::Compat;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    assert_eq!(
        a.len(),
        8,
        "usage: bench_anchors SPLIT_DIR SVM_JSON LABEL FEATURES METHOD COMPAT REPEATS"
    );
    let label = match a[3].as_str() {
        "safe" => Outcome::Safe,
        "efficient" => Outcome::Efficient,
        other => panic!("label {other}: safe or efficient"),
    };
    let features = match a[4].as_str() {
        "topological" => FeatureSet::Topological,
        "behavior" => FeatureSet::Behavior,
        other => panic!("features {other}: topological or behavior"),
    };
    let method = match a[5].as_str() {
        "ps" => Method::Ps,
        "cp" => Method::Cp,
        other => panic!("method {other}: ps or cp"),
    };
    let compat = match a[6].as_str() {
        "paper" => Compat::Paper,
        "default" => Compat::Correct,
        other => panic!("compat {other}: paper or default"),
    };
    let repeats: usize = a[7].parse().expect("repeats");
    let data = SplitData::from_paper_dir(a[1].as_ref(), features, label, compat.svm_labels(label))
        .expect("split data");
    let model = model_for(&ModelSource::File(a[2].clone().into()), &data).expect("model");
    let regions = safety::calibrate_and_evaluate(&model, &data, &region_config(compat, 0.1, 1e-6))
        .expect("regions");
    let rho = match method {
        Method::Ps => regions.ps.rho_eps,
        _ => regions.cp.rho_eps,
    };
    let region = region_border(
        &model,
        rho,
        compat.is_paper(),
        &data.train.x,
        &regions.test_scores,
        0.05,
    )
    .expect("border points");
    let (clf, border) = (region.classifier, region.border);
    let train: Vec<f64> = data.train.x.iter().flatten().copied().collect();
    let explainer = AnchorExplainer::new(data.feature_names.clone(), &train).expect("explainer");
    let mut settings = AnchorSettings::new(compat, None, None, None).expect("settings");
    settings.for_features(data.feature_names.len());
    for r in 0..repeats {
        // A fresh explainer each repeat: its grid is fitted inside the timed call, as in a run.
        let explainer = explainer.clone();
        let t = Instant::now();
        let found = explain_border(
            &explainer,
            &data.test.x,
            &border,
            &clf,
            &settings,
            &train,
            0,
        )
        .expect("anchors");
        let s = t.elapsed().as_secs_f64();
        println!("repeat {r} points {} seconds {s:.6}", found.explained.len());
    }
    println!("point,{}", data.feature_names.join(","));
    for (k, &i) in border.iter().enumerate() {
        let row: Vec<String> = data.test.x[i].iter().map(|v| format!("{v:?}")).collect();
        println!("{k},{}", row.join(","));
    }
}
