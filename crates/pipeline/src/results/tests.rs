//! Round trips of the saved results.

use super::*;

// Spec §9, topological collision CP: TP 508, FP 67, TN 329, FN 96 gives ACC 0.837,
// F1 0.8617, TPR 0.8411, FPR 0.1692 (hand-checked in the spec's table).
#[test]
fn rates_from_counts() {
    let c = Counts {
        tp: 508,
        fp: 67,
        tn: 329,
        fn_: 96,
    };
    let r = rates_pct(&c);
    assert!((r[0] - 83.7).abs() < 1e-9);
    assert!((r[1] - 86.17).abs() < 0.005);
    assert!((r[2] - 84.11).abs() < 0.005);
    assert!((r[3] - 16.92).abs() < 0.005);
    assert!((error_fdr(&c) - 67.0 / 575.0).abs() < 1e-15);
}

// results.json round trip: every variant of Stage, a NaN threshold (written "NaN", read back
// NaN) and a 17-digit one (bit for bit); the re-written text equals the first.
#[test]
fn results_json_round_trip_is_exact() {
    let region = |method, rho| RegionResult {
        method,
        rho,
        counts: Counts {
            tp: 1,
            fp: 2,
            tn: 3,
            fn_: 4,
        },
    };
    let r = Results {
        source: "test".into(),
        compat_paper: false,
        experiments: vec![Experiment {
            target: Target::Efficient,
            features: Features::Behaviour,
            data: "d".into(),
            skope: Stage::Failed("failed: x".into()),
            regions: Stage::Done(RegionsResult {
                model: "m".into(),
                regions: vec![
                    region(Method::Ps, f64::NAN),
                    region(Method::Cp, -0.15650505492974953),
                ],
            }),
            anchors: Stage::NotRun("no SVM: y".into()),
        }],
        compliant_rules: Stage::Done(vec![]),
        compliant: Stage::NotRun("not analysed".into()),
        gaps: vec![],
    };
    let text = r.to_json().unwrap();
    assert!(text.contains("\"rho\": \"NaN\""), "{text}");
    assert!(text.contains("\"method\": \"cp\""), "{text}");
    let back = Results::from_json(&text).unwrap();
    assert_eq!(back.to_json().unwrap(), text);
    let regions = back.experiments[0].regions.as_done().unwrap();
    assert!(regions.method(Method::Ps).unwrap().rho.is_nan());
    assert_eq!(
        regions.method(Method::Cp).unwrap().rho.to_bits(),
        (-0.15650505492974953f64).to_bits()
    );
    assert!(back.experiments[0].skope.is_failed());
    let other = text.replace("toposafe reproduce 1:", "toposafe reproduce 0:");
    assert!(Results::from_json(&other).unwrap_err().is_bad_input());
}

// Spec §5.4: topological collision average ACC (0.837 + 0.855) / 2 = 0.846.
#[test]
fn skope_average_is_unweighted_mean() {
    let m = |tp, fp, tn, fn_| SkopeModel {
        target_class: String::new(),
        params: String::new(),
        rules: vec![String::new()],
        counts: Counts { tp, fp, tn, fn_ },
    };
    let s = SkopeResult {
        models: vec![m(356, 96, 481, 67), m(520, 88, 335, 57)],
    };
    assert!((s.mean_rates_pct().unwrap()[0] - 84.6).abs() < 1e-9);
    assert_eq!(s.n_rules(), 2);
}
