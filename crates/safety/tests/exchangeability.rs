//! The exchangeability check between the training and calibration parts: a two-proportion z-test
//! of their shares of +1, and a warning when the calibration part has no bad outcome.

use safety::{
    EXCHANGEABILITY_LEVEL, ExchangeabilityWarning, FeatureSet, LabelMapping, Outcome, RegionConfig,
    SplitData, calibrate_and_evaluate, check_exchangeability, load_paper_model,
};

fn labels(n: usize, n_good: usize) -> Vec<i8> {
    (0..n).map(|i| if i < n_good { 1 } else { -1 }).collect()
}

#[test]
fn z_test_matches_a_hand_calculation() {
    // 60/100 vs 40/100: pooled 0.5, se = sqrt(0.25 * 0.02), z = 0.2 / se = 2 sqrt 2,
    // p = erfc(2) = 0.004677734981047266 (scipy.special.erfc(2); statrs agrees to ~4e-11).
    let check = check_exchangeability(&labels(100, 60), &labels(100, 40), 0.01).unwrap();
    let z = check.z.unwrap();
    assert!((z - 2.0 * 2f64.sqrt()).abs() < 1e-12, "{z}");
    let p = check.p_value.unwrap();
    assert!((p / 0.004677734981047266 - 1.0).abs() < 1e-9, "{p}");
    assert_eq!(
        check.warnings,
        vec![ExchangeabilityWarning::ClassRatesDiffer {
            train_rate: 0.6,
            calib_rate: 0.4,
            z,
            p_value: p,
            level: 0.01
        }]
    );
    // Same data at level 0.001: within sampling error.
    let check = check_exchangeability(&labels(100, 60), &labels(100, 40), 0.001).unwrap();
    assert!(check.warnings.is_empty());
    for level in [0.0, 1.0, f64::NAN] {
        assert!(check_exchangeability(&labels(10, 5), &labels(10, 5), level).is_err());
    }
}

#[test]
fn calibration_without_bad_outcomes_is_reported() {
    let check = check_exchangeability(&labels(100, 50), &labels(30, 30), 0.01).unwrap();
    assert!(
        check
            .warnings
            .contains(&ExchangeabilityWarning::NoBadOutcomeInCalibration { n_calib: 30 })
    );
    assert!(
        check.warnings[..]
            .iter()
            .any(|w| matches!(w, ExchangeabilityWarning::ClassRatesDiffer { .. }))
    );
    let text = check
        .warnings
        .iter()
        .map(|w| w.to_string())
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        text.contains("no bad outcome") && text.contains("no guarantee"),
        "{text}"
    );
    // All one class in both parts: no test statistic, no rate warning.
    let check = check_exchangeability(&labels(20, 20), &labels(30, 30), 0.01).unwrap();
    assert_eq!((check.z, check.p_value), (None, None));
    assert_eq!(check.warnings.len(), 1);
    // Empty parts do not fail the check.
    let check = check_exchangeability(&[], &labels(3, 1), 0.01).unwrap();
    assert_eq!((check.train.good_rate, check.z), (None, None));
}

fn paper_data() -> SplitData {
    SplitData::from_paper_dir(
        &testkit::reference("paper-data/repo_csv/ExpTopologicalCollision"),
        FeatureSet::Topological,
        Outcome::Safe,
        LabelMapping::Paper,
    )
    .unwrap()
}

#[test]
fn calibrate_and_evaluate_reports_the_check() {
    let model = load_paper_model(&testkit::reference(
        "paper-data/svm_models/ExpTopologicalCollision_svm_params.json",
    ))
    .unwrap();
    let mut data = paper_data();
    let r = calibrate_and_evaluate(&model, &data, &RegionConfig::paper(0.1)).unwrap();
    // The paper's random split: 2340 / 4000 vs 2885 / 5000 good, well within sampling error.
    let x = &r.exchangeability;
    assert_eq!(
        (x.train.n, x.train.n_good, x.calib.n, x.calib.n_good),
        (4000, 2340, 5000, 2885)
    );
    assert_eq!(x.level, EXCHANGEABILITY_LEVEL);
    assert!(x.p_value.unwrap() > 0.1 && x.warnings.is_empty(), "{x:?}");
    let json = serde_json::to_value(x).unwrap();
    assert_eq!(json["calib"]["n_good"], 2885);
    assert_eq!(json["warnings"], serde_json::json!([]));

    // Drop every bad outcome from the calibration part: both warnings, serialised with a tag.
    let good: Vec<usize> = (0..data.calib.len())
        .filter(|&i| data.calib.y[i] > 0)
        .collect();
    let c = &data.calib;
    data.calib = safety::PartData {
        rows: good.iter().map(|&i| c.rows[i]).collect(),
        run_ids: good.iter().map(|&i| c.run_ids[i]).collect(),
        x: good.iter().map(|&i| c.x[i].clone()).collect(),
        y: good.iter().map(|&i| c.y[i]).collect(),
    };
    let r = calibrate_and_evaluate(&model, &data, &RegionConfig::correct(0.1, 1e-6)).unwrap();
    let kinds: Vec<String> = serde_json::to_value(&r.exchangeability).unwrap()["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["kind"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        kinds,
        ["class_rates_differ", "no_bad_outcome_in_calibration"]
    );
}
