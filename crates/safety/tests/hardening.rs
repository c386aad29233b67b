//! Inputs that used to be accepted silently and produce a different model or NaN numbers: the
//! paper's exported SVM with fewer rows than it declares, and finite but extreme parameters or
//! feature values. Each must be a typed error naming what is wrong and the valid range, or be
//! computed correctly.

use safety::{
    Error, KernelModel, PsIndex, QuantileRule, RegionConfig, ScoreModel, SolverOptions, SvmParams,
    conformal, fit_svm, load_paper_model, load_paper_model_from_readers, probabilistic_scaling,
};
use std::path::PathBuf;

const EXP: &str = "ExpBehaviorCollision";

fn reference_model() -> (PathBuf, String, String) {
    let params = testkit::reference(&format!("paper-data/svm_models/{EXP}_svm_params.json"));
    let json = std::fs::read_to_string(&params).unwrap();
    let alpha =
        std::fs::read_to_string(params.with_file_name(format!("{EXP}_train_alpha.csv"))).unwrap();
    (params, json, alpha)
}

/// Writes the pair into a fresh folder and loads it through the path-based loader.
fn load_pair(tag: &str, json: &str, alpha: &str) -> safety::Result<KernelModel> {
    let dir = testkit::temp_dir(tag);
    std::fs::write(dir.join(format!("{EXP}_svm_params.json")), json).unwrap();
    std::fs::write(dir.join(format!("{EXP}_train_alpha.csv")), alpha).unwrap();
    load_paper_model(&dir.join(format!("{EXP}_svm_params.json")))
}

fn from_strings(json: &str, alpha: &str) -> safety::Result<KernelModel> {
    load_paper_model_from_readers(
        "m_svm_params.json",
        json.as_bytes(),
        "m_train_alpha.csv",
        alpha.as_bytes(),
    )
}

fn set_key(json: &str, key: &str, value: serde_json::Value) -> String {
    let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
    v[key] = value;
    v.to_string()
}

#[test]
fn truncated_alpha_file_is_rejected_with_both_counts() {
    let (_, json, alpha) = reference_model();
    let truncated: String = alpha
        .lines()
        .take(1 + 99)
        .map(|l| format!("{l}\n"))
        .collect();
    let err = load_pair("truncated-alpha", &json, &truncated)
        .unwrap_err()
        .to_string();
    assert!(err.contains(&format!("{EXP}_train_alpha.csv")), "{err}");
    assert!(err.contains("4000") && err.contains("99"), "{err}");
    let err = from_strings(&json, &truncated).unwrap_err().to_string();
    assert!(
        err.starts_with("m_train_alpha.csv") && err.contains("4000"),
        "{err}"
    );
    // The untouched pair still loads.
    assert_eq!(from_strings(&json, &alpha).unwrap().support.len(), 4000);
}

#[test]
fn declared_counts_and_features_must_match_the_alpha_file() {
    let (_, json, alpha) = reference_model();
    // No declared row count: nothing to check the alpha file against.
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v.as_object_mut().unwrap().remove("n_train");
    let err = from_strings(&v.to_string(), &alpha)
        .unwrap_err()
        .to_string();
    assert!(err.contains("n_train"), "{err}");
    let err = from_strings(&set_key(&json, "n_train", 4001.into()), &alpha)
        .unwrap_err()
        .to_string();
    assert!(err.contains("4001") && err.contains("4000"), "{err}");
    let err = from_strings(&set_key(&json, "n_train", 1.5.into()), &alpha)
        .unwrap_err()
        .to_string();
    assert!(err.contains("n_train"), "{err}");
    // A feature column the params file does not declare.
    let extra: String = alpha
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 0 {
                format!("{l},meanEntropy\n")
            } else {
                format!("{l},0.5\n")
            }
        })
        .collect();
    let err = from_strings(&json, &extra).unwrap_err().to_string();
    assert!(err.contains("meanEntropy"), "{err}");
    // A feature declared twice.
    let twice = set_key(
        &json,
        "features",
        serde_json::json!(["SafetyMargin", "Eta", "Eta"]),
    );
    let err = from_strings(&twice, &alpha).unwrap_err().to_string();
    assert!(err.contains("Eta"), "{err}");
}

#[test]
fn paper_model_with_extreme_sigma_or_eta_is_rejected() {
    let (_, json, alpha) = reference_model();
    for sigma in [1e-200, 1e200] {
        let err = from_strings(&set_key(&json, "sigma", sigma.into()), &alpha)
            .unwrap_err()
            .to_string();
        assert!(err.contains("sigma") && err.contains("gamma"), "{err}");
    }
    for eta in [0.0, -0.3] {
        let err = from_strings(&set_key(&json, "eta", eta.into()), &alpha)
            .unwrap_err()
            .to_string();
        assert!(err.contains("eta"), "{err}");
    }
    // Dual variables whose sum overflows: rho_bar would reach +-inf.
    let json2 = set_key(&set_key(&json, "n_train", 2.into()), "eta", 1.0.into());
    let big = "SafetyMargin,Eta,Tau,y,alpha\n0.1,0.2,0.3,1,1e308\n0.1,0.2,0.3,1,1e308\n";
    let err = from_strings(&json2, big).unwrap_err().to_string();
    assert!(err.contains("alpha"), "{err}");
}

fn toy() -> (Vec<Vec<f64>>, Vec<i8>, Vec<String>) {
    let x: Vec<Vec<f64>> = (0..40)
        .map(|i| vec![i as f64 / 40.0, ((i * 7) % 40) as f64 / 40.0])
        .collect();
    let y = x
        .iter()
        .map(|r| if r[0] + r[1] > 1.0 { -1 } else { 1 })
        .collect();
    (x, y, vec!["a".into(), "b".into()])
}

fn parameter_name(e: &Error) -> Option<&str> {
    match e {
        Error::Parameter { name, .. } => Some(name),
        _ => None,
    }
}

#[test]
fn svm_parameters_whose_kernel_or_bounds_cannot_be_computed_are_rejected() {
    let (x, y, names) = toy();
    let opts = SolverOptions::default();
    let fit = |p: SvmParams| fit_svm(&x, &y, &names, &p, &opts);
    let adjustable = |sigma, eta, tau| SvmParams::Adjustable { sigma, eta, tau };
    for sigma in [1e-200, 1e200] {
        let e = fit(adjustable(sigma, 0.3, 0.5)).unwrap_err();
        assert_eq!(parameter_name(&e), Some("sigma"), "{e}");
        assert!(e.to_string().contains("gamma"), "{e}");
    }
    // eta (1 - tau) underflows to 0.
    let e = fit(adjustable(0.5, 5e-324, 0.5)).unwrap_err();
    assert!(e.to_string().contains("eta"), "{e}");
    for tau in [f64::NAN, 0.0, 1.0] {
        let e = fit(adjustable(0.5, 0.3, tau)).unwrap_err();
        assert_eq!(parameter_name(&e), Some("tau"), "{e}");
    }
    let plain = |c, gamma, weight_pos| SvmParams::Plain {
        c,
        gamma,
        weight_pos,
        weight_neg: 1.0,
    };
    let e = fit(plain(1e200, 2.0, 1e200)).unwrap_err(); // C * weight = inf
    assert!(e.to_string().contains("C"), "{e}");
    for gamma in [f64::INFINITY, f64::NAN, 0.0] {
        let e = fit(plain(1.0, gamma, 1.0)).unwrap_err();
        assert_eq!(parameter_name(&e), Some("gamma"), "{e}");
    }
    for cache_mb in [f64::NAN, -1.0] {
        let o = SolverOptions { cache_mb, ..opts };
        let e = fit_svm(&x, &y, &names, &SvmParams::PAPER, &o).unwrap_err();
        assert_eq!(parameter_name(&e), Some("cache_mb"), "{e}");
    }
}

#[test]
fn training_features_whose_squared_distances_overflow_are_rejected() {
    let (mut x, y, names) = toy();
    x[3][1] = 1e308;
    x[5][1] = -1e308;
    let e = fit_svm(&x, &y, &names, &SvmParams::PAPER, &SolverOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("row 3") && msg.contains("`b`") && msg.contains("1e308"),
        "{msg}"
    );
    // Ragged rows would silently pad the support vectors.
    let (mut x, y, names) = toy();
    x[7].pop();
    let e = fit_svm(&x, &y, &names, &SvmParams::PAPER, &SolverOptions::default()).unwrap_err();
    assert!(e.to_string().contains("row 7"), "{e}");
}

#[test]
fn extreme_points_are_scored_not_nan() {
    let (x, y, names) = toy();
    let model = fit_svm(&x, &y, &names, &SvmParams::PAPER, &SolverOptions::default()).unwrap();
    for p in [
        [1e308, -1e308],
        [-1e308, 1e308],
        [1e308, 1e308],
        [0.5, 1e308],
    ] {
        let s = model.score(&p);
        assert!(s.is_finite(), "{p:?} -> {s}");
        assert_eq!(s, model.b, "far from every support vector rho_bar is b");
    }
}

#[test]
fn non_finite_calibration_scores_are_errors_not_nan_thresholds() {
    let scores = [0.3, f64::NAN, -0.2, 0.1, -0.5, 0.7, -0.1, 0.2, 0.4, -0.3];
    let y = [1, -1, -1, 1, -1, 1, -1, 1, 1, -1];
    let e = conformal(&scores, &y, 0.5, QuantileRule::NumpyLinear).unwrap_err();
    assert!(e.to_string().contains("row 1"), "{e}");
    let e = probabilistic_scaling(&scores, &y, 0.5, PsIndex::Paper).unwrap_err();
    assert!(e.to_string().contains("row 1"), "{e}");
    let mut inf = scores;
    inf[1] = f64::NEG_INFINITY;
    assert!(conformal(&inf, &y, 0.5, QuantileRule::NumpyLinear).is_err());
    // Scores and labels of different lengths would be silently truncated.
    assert!(conformal(&scores[2..], &y, 0.5, QuantileRule::OrderStatistic).is_err());
    assert!(probabilistic_scaling(&scores[2..], &y, 0.5, PsIndex::Paper).is_err());
}

/// A model whose score overflows for some inputs.
struct Overflowing;
impl ScoreModel for Overflowing {
    fn score(&self, x: &[f64]) -> f64 {
        f64::MAX * (1.0 + x[0])
    }
}

#[test]
fn calibrate_and_evaluate_rejects_a_model_with_non_finite_scores() {
    let dir = testkit::reference("paper-data/repo_csv/ExpBehaviorCollision");
    let data = safety::SplitData::from_paper_dir(
        &dir,
        safety::FeatureSet::Behavior,
        safety::Outcome::Safe,
        safety::LabelMapping::Paper,
    )
    .unwrap();
    let e =
        safety::calibrate_and_evaluate(&Overflowing, &data, &RegionConfig::paper(0.1)).unwrap_err();
    assert!(e.to_string().contains("inf"), "{e}");
}
