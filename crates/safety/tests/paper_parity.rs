//! `--compat paper` with the paper's own fitted SVM reproduces the paper's thresholds and confusion
//! counts exactly. Expected values: specs/paper-pipeline.md §9 (from the paper's notebook outputs)
//! and the rho_eps stored in the exported svm_params.json (from the paper's pickles).

use safety::{
    Dataset, FeatureSet, Label, LabelMapping, Method, RegionConfig, Split, SplitData,
    calibrate_and_evaluate, load_paper_model,
};

struct Case {
    exp: &'static str,
    label: Label,
    set: FeatureSet,
    ps: f64,
    cp: f64,
    /// (TP, FP, TN, FN) for classic, PS, CP.
    counts: [(usize, usize, usize, usize); 3],
}

const CASES: [Case; 3] = [
    Case {
        exp: "ExpTopologicalCollision",
        label: Label::Safe,
        set: FeatureSet::Topological,
        ps: 0.42340711216246857,
        cp: 0.21313178659477316,
        counts: [(553, 99, 297, 51), (449, 47, 349, 155), (508, 67, 329, 96)],
    },
    Case {
        exp: "ExpTopologicalDeadlock",
        label: Label::Efficient,
        set: FeatureSet::Topological,
        ps: -0.1190080326303154,
        cp: 0.16890016282061415,
        counts: [(327, 30, 532, 111), (351, 41, 521, 87), (289, 15, 547, 149)],
    },
    Case {
        exp: "ExpBehaviorCollision",
        label: Label::Safe,
        set: FeatureSet::Behavior,
        ps: 0.47854911531010635,
        cp: 0.440985514276655,
        counts: [
            (452, 124, 330, 94),
            (370, 45, 409, 176),
            (377, 46, 408, 169),
        ],
    },
];

#[test]
fn paper_model_reproduces_paper_tables() {
    for case in CASES {
        let dir = testkit::reference(&format!("paper-data/repo_csv/{}", case.exp));
        let ds = Dataset::load(&dir.join("dataset.csv")).unwrap();
        let split = Split::from_dir(&dir, &ds).unwrap();
        let data = SplitData::new(&ds, &split, case.set, case.label, LabelMapping::Paper).unwrap();
        let model = load_paper_model(&testkit::reference(&format!(
            "paper-data/svm_models/{}_svm_params.json",
            case.exp
        )))
        .unwrap();
        assert_eq!(model.feature_names, data.feature_names);
        let res = calibrate_and_evaluate(&model, &data, &RegionConfig::paper(0.1)).unwrap();
        assert_eq!(res.ps.r, 250);
        assert!(
            (res.ps.rho_eps - case.ps).abs() < 1e-9,
            "{} PS {}",
            case.exp,
            res.ps.rho_eps
        );
        assert!(
            (res.cp.rho_eps - case.cp).abs() < 1e-9,
            "{} CP {}",
            case.exp,
            res.cp.rho_eps
        );
        for (m, want) in Method::ALL.iter().zip(case.counts) {
            let c = res.evaluation(*m).confusion;
            assert_eq!((c.tp, c.fp, c.tn, c.fn_), want, "{} {:?}", case.exp, m);
        }
    }
}
