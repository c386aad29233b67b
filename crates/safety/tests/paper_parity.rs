//! `--compat paper` with the paper's own fitted SVM reproduces the paper's thresholds and confusion
//! counts exactly. Expected values: docs/paper-pipeline.md §9 (from the paper's notebook outputs)
//! and the rho_eps stored in the exported svm_params.json (from the paper's pickles).

use safety::{
    FeatureSet, LabelMapping, Method, Outcome, RegionConfig, RegionsResult, SplitData,
    calibrate_and_evaluate, load_paper_model,
};

struct Case {
    exp: &'static str,
    label: Outcome,
    set: FeatureSet,
    ps: f64,
    cp: f64,
    /// (TP, FP, TN, FN) for classic, PS, CP.
    counts: [(u64, u64, u64, u64); 3],
}

const CASES: [Case; 3] = [
    Case {
        exp: "ExpTopologicalCollision",
        label: Outcome::Safe,
        set: FeatureSet::Topological,
        ps: 0.42340711216246857,
        cp: 0.21313178659477316,
        counts: [(553, 99, 297, 51), (449, 47, 349, 155), (508, 67, 329, 96)],
    },
    Case {
        exp: "ExpTopologicalDeadlock",
        label: Outcome::Efficient,
        set: FeatureSet::Topological,
        ps: -0.1190080326303154,
        cp: 0.16890016282061415,
        counts: [(327, 30, 532, 111), (351, 41, 521, 87), (289, 15, 547, 149)],
    },
    Case {
        exp: "ExpBehaviorCollision",
        label: Outcome::Safe,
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

/// The paper's split of `case.exp` with the case's features and target, under the paper's labels.
fn paper_data(case: &Case) -> SplitData {
    let dir = testkit::reference(&format!("paper-data/repo_csv/{}", case.exp));
    SplitData::from_paper_dir(&dir, case.set, case.label, LabelMapping::Paper).unwrap()
}

/// PS and CP thresholds within `tol` of the paper's (strictly), naming the experiment.
fn assert_thresholds(case: &Case, res: &RegionsResult, tol: f64) {
    for (method, got, want) in [
        ("PS", res.ps.rho_eps, case.ps),
        ("CP", res.cp.rho_eps, case.cp),
    ] {
        assert!((got - want).abs() < tol, "{} {method} {got}", case.exp);
    }
}

#[test]
fn paper_model_reproduces_paper_tables() {
    for case in CASES {
        let data = paper_data(&case);
        let model = load_paper_model(&testkit::reference(&format!(
            "paper-data/svm_models/{}_svm_params.json",
            case.exp
        )))
        .unwrap();
        assert_eq!(model.feature_names, data.feature_names);
        let res = calibrate_and_evaluate(&model, &data, &RegionConfig::paper(0.1)).unwrap();
        assert_eq!(res.ps.r, 250);
        assert_thresholds(&case, &res, 1e-9);
        for (m, want) in Method::ALL.iter().zip(case.counts) {
            let c = res.evaluation(*m).confusion;
            assert_eq!((c.tp, c.fp, c.tn, c.fn_), want, "{} {:?}", case.exp, m);
        }
    }
}

#[test]
fn refitted_svm_is_close_to_the_paper() {
    // Refit with libsvm (C = 0.15, gamma = 2, i.e. sigma 0.5, eta 0.3, tau 0.5) on the paper's
    // training split and labels: thresholds within 2e-3 and every count within 3 of §9.
    for case in CASES {
        let data = paper_data(&case);
        let t = std::time::Instant::now();
        let model = safety::fit_svm(
            &data.train.x,
            &data.train.y,
            &data.feature_names,
            &safety::SvmParams::PAPER,
            &safety::SolverOptions::default(),
        )
        .unwrap();
        let res = calibrate_and_evaluate(&model, &data, &RegionConfig::paper(0.1)).unwrap();
        eprintln!(
            "{}: {:?} ps {} cp {} b {} nsv {}",
            case.exp,
            t.elapsed(),
            res.ps.rho_eps,
            res.cp.rho_eps,
            model.b,
            model.support.len()
        );
        for (m, want) in Method::ALL.iter().zip(case.counts) {
            let c = res.evaluation(*m).confusion;
            eprintln!("  {:?} {:?} want {:?}", m, (c.tp, c.fp, c.tn, c.fn_), want);
        }
        assert_thresholds(&case, &res, 2e-3);
        for (m, want) in Method::ALL.iter().zip(case.counts) {
            let c = res.evaluation(*m).confusion;
            let got = [c.tp, c.fp, c.tn, c.fn_];
            let want = [want.0, want.1, want.2, want.3];
            for (g, w) in got.iter().zip(want) {
                assert!(
                    g.abs_diff(w) <= 3,
                    "{} {:?}: {got:?} vs {want:?}",
                    case.exp,
                    m
                );
            }
        }
    }
}

/// The paper's stored per-row predictions (`test_ps.csv` / `test_cp.csv`, column `y_conformal`)
/// equal our region membership with the paper's model. In the collision folder `test_ps.csv` holds
/// CP predictions (spec §13.3), so only CP is compared there.
#[test]
fn paper_model_reproduces_stored_test_predictions() {
    let cases = [
        (
            "ExpTopologicalCollision",
            Outcome::Safe,
            FeatureSet::Topological,
            false,
        ),
        (
            "ExpTopologicalDeadlock",
            Outcome::Efficient,
            FeatureSet::Topological,
            true,
        ),
        (
            "ExpBehaviorCollision",
            Outcome::Safe,
            FeatureSet::Behavior,
            true,
        ),
    ];
    for (exp, label, set, check_ps) in cases {
        let dir = testkit::reference(&format!("paper-data/repo_csv/{exp}"));
        let data = SplitData::from_paper_dir(&dir, set, label, LabelMapping::Paper).unwrap();
        let model = load_paper_model(&testkit::reference(&format!(
            "paper-data/svm_models/{exp}_svm_params.json"
        )))
        .unwrap();
        let res = calibrate_and_evaluate(&model, &data, &RegionConfig::paper(0.1)).unwrap();
        let mut files = vec![("test_cp.csv", Method::Cp)];
        if check_ps {
            files.push(("test_ps.csv", Method::Ps));
        }
        for (file, method) in files {
            let text = std::fs::read_to_string(dir.join(file)).unwrap();
            let mut lines = text.lines();
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            let (jt, jc) = (
                header.iter().position(|h| *h == "y_true").unwrap(),
                header.iter().position(|h| *h == "y_conformal").unwrap(),
            );
            let eval = res.evaluation(method);
            for (i, line) in lines.enumerate() {
                let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
                assert_eq!(
                    cells[jt],
                    f64::from(data.test.y[i]),
                    "{exp} {file} row {i} y_true"
                );
                assert_eq!(cells[jc] > 0.0, eval.in_region[i], "{exp} {file} row {i}");
            }
        }
    }
}
