//! safety::fit_svm against scikit-learn 1.6.1 `SVC` (venv `peers`, scripts/sklearn_ref.py) on small
//! subsets, one test per feature set. Both sides run libsvm's SMO with the same stopping tolerance,
//! so decision values agree to about that tolerance.

use safety::{
    Dataset, FeatureSet, KernelModel, LabelMapping, Outcome, ScoreModel, SolverOptions, Split,
    SplitData, SvmParams, fit_svm,
};
use std::fmt::Write as _;
use std::path::Path;

fn write_xy(path: &Path, names: &[String], x: &[Vec<f64>], y: Option<&[i8]>) {
    let mut s = names.join(",");
    if y.is_some() {
        s.push_str(",y");
    }
    s.push('\n');
    for (i, row) in x.iter().enumerate() {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        s.push_str(&cells.join(","));
        if let Some(y) = y {
            write!(s, ",{}", y[i]).unwrap();
        }
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

/// sklearn decision values on `test_x` after fitting on (train_x, train_y).
fn sklearn(
    tag: &str,
    names: &[String],
    train: (&[Vec<f64>], &[i8]),
    test_x: &[Vec<f64>],
    (c, gamma, w_pos, w_neg): (f64, f64, f64, f64),
    tol: f64,
) -> (Vec<f64>, usize) {
    let dir = testkit::temp_dir(tag);
    write_xy(&dir.join("train.csv"), names, train.0, Some(train.1));
    write_xy(&dir.join("points.csv"), names, test_x, None);
    let out = testkit::run_python(
        "peers",
        "scripts/sklearn_ref.py",
        &[
            dir.join("train.csv").to_str().unwrap(),
            dir.join("points.csv").to_str().unwrap(),
            &c.to_string(),
            &gamma.to_string(),
            &w_pos.to_string(),
            &w_neg.to_string(),
            &tol.to_string(),
        ],
    );
    let mut lines: Vec<&str> = out.lines().collect();
    let nsv = lines
        .pop()
        .unwrap()
        .strip_prefix("nsv ")
        .unwrap()
        .parse()
        .unwrap();
    (lines.iter().map(|l| l.parse().unwrap()).collect(), nsv)
}

/// Fits ours and sklearn's; checks |diff| <= `bound` and equal classes off the boundary band.
#[allow(clippy::too_many_arguments)]
fn compare(
    tag: &str,
    data: &SplitData,
    n_train: usize,
    n_test: usize,
    params: SvmParams,
    sk: (f64, f64, f64, f64),
    tol: f64,
    bound: f64,
) -> KernelModel {
    let (tx, ty) = (&data.train.x[..n_train], &data.train.y[..n_train]);
    let test_x = &data.test.x[..n_test];
    let opts = SolverOptions {
        tol,
        ..SolverOptions::default()
    };
    let model = fit_svm(tx, ty, &data.feature_names, &params, &opts).unwrap();
    let (reference, nsv) = sklearn(tag, &data.feature_names, (tx, ty), test_x, sk, tol);
    let ours = model.scores(test_x);
    let max = ours
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "{tag}: tol {tol}: max |diff| {max:e}, nsv {} vs {nsv}",
        model.support.len()
    );
    assert!(max <= bound, "{tag}: max |diff| {max} > {bound}");
    for (a, b) in ours.iter().zip(&reference) {
        if b.abs() > bound {
            assert_eq!(
                a > &0.0,
                b > &0.0,
                "{tag}: class differs at sklearn value {b}"
            );
        }
    }
    assert!(model.support.len().abs_diff(nsv) <= nsv / 50 + 2);
    model
}

fn paper_split(exp: &str, set: FeatureSet) -> SplitData {
    let dir = testkit::reference(&format!("paper-data/repo_csv/{exp}"));
    SplitData::from_paper_dir(&dir, set, Outcome::Safe, LabelMapping::Correct).unwrap()
}

#[test]
fn paper_parameters_are_svc_c_015_gamma_2() {
    // Hand calculation (spec §6.1): gamma = 1/(2 * 0.5^2) = 2; C+ = 0.3 (1 - 0.5) = C- = 0.3 * 0.5.
    let p = SvmParams::PAPER;
    assert_eq!(p.gamma(), 2.0);
    assert!((p.c_pos() - 0.15).abs() < 1e-15 && (p.c_neg() - 0.15).abs() < 1e-15);
}

#[test]
fn topological_matches_sklearn() {
    let data = paper_split("ExpTopologicalCollision", FeatureSet::Topological);
    let sk = (0.15, 2.0, 1.0, 1.0);
    compare("sk-topo", &data, 600, 300, SvmParams::PAPER, sk, 1e-3, 3e-3);
    compare(
        "sk-topo-tight",
        &data,
        600,
        300,
        SvmParams::PAPER,
        sk,
        1e-7,
        1e-5,
    );
}

#[test]
fn behavior_matches_sklearn_with_class_weights() {
    let data = paper_split("ExpBehaviorCollision", FeatureSet::Behavior);
    // tau 0.3: C+ = 0.3 * 0.7 = 0.21, C- = 0.3 * 0.3 = 0.09 = sklearn C 0.3, class_weight {1: .7, -1: .3}.
    let params = SvmParams::Adjustable {
        sigma: 0.5,
        eta: 0.3,
        tau: 0.3,
    };
    let sk = (0.3, 2.0, 0.7, 0.3);
    compare("sk-behav", &data, 600, 300, params, sk, 1e-3, 3e-3);
    compare("sk-behav-tight", &data, 600, 300, params, sk, 1e-7, 1e-5);
}

#[test]
fn extended_topological_matches_sklearn() {
    // A synthetic runs.csv in toposafe's format with the extended statistics (pseudo-random
    // features from a fixed xorshift stream; the label depends non-linearly on them).
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut csv = String::from(
        "seed,safety_margin,eta,tau,steps,collisions,deadlocks,mean_entropy,median_entropy,\
         std_entropy,iqr_entropy,range_entropy,p10_entropy,p25_entropy,p75_entropy,p90_entropy,\
         kurtosis_entropy,skewness_entropy,acf1_entropy\n",
    );
    for seed in 0..1000 {
        let f: Vec<f64> = (0..15).map(|_| next()).collect();
        let z = (3.0 * f[3]).sin() + f[4] * f[5] - 0.8 * f[10] + 0.3 * (next() - 0.5);
        let collisions = if z > 0.35 { 0 } else { 1 + (seed % 5) };
        write!(csv, "{seed},{},{},{},2000,{collisions},0", f[0], f[1], f[2]).unwrap();
        for v in &f[3..] {
            write!(csv, ",{v:?}").unwrap();
        }
        csv.push('\n');
    }
    let dir = testkit::temp_dir("sk-ext-data");
    std::fs::write(dir.join("runs.csv"), csv).unwrap();
    let ds = Dataset::load(&dir.join("runs.csv")).unwrap();
    let split = Split::random(ds.len(), 3, None).unwrap();
    let set = FeatureSet::TopologicalExtended;
    let data = SplitData::new(&ds, &split, set, Outcome::Safe, LabelMapping::Correct).unwrap();
    assert_eq!(data.feature_names.len(), 12);
    let params = SvmParams::Plain {
        c: 2.0,
        gamma: 0.5,
        weight_pos: 1.0,
        weight_neg: 1.5,
    };
    let sk = (2.0, 0.5, 1.0, 1.5);
    compare("sk-ext", &data, 400, 100, params, sk, 1e-3, 3e-3);
    compare("sk-ext-tight", &data, 400, 100, params, sk, 1e-7, 1e-5);
}

#[test]
fn full_paper_fit_matches_sklearn_and_the_papers_solution() {
    // sklearn SVC(C=0.15, gamma=2) on the paper's 4000 training rows (its buggy labels, as the paper
    // trained) against both our fit and the paper's exported OSQP solution (spec §6.1 equivalence).
    let dir = testkit::reference("paper-data/repo_csv/ExpTopologicalCollision");
    let data = SplitData::from_paper_dir(
        &dir,
        FeatureSet::Topological,
        Outcome::Safe,
        LabelMapping::Paper,
    )
    .unwrap();
    let ours = compare(
        "sk-full",
        &data,
        4000,
        1000,
        SvmParams::PAPER,
        (0.15, 2.0, 1.0, 1.0),
        1e-3,
        3e-3,
    );
    let paper = safety::load_paper_model(&testkit::reference(
        "paper-data/svm_models/ExpTopologicalCollision_svm_params.json",
    ))
    .unwrap();
    let max = data
        .test
        .x
        .iter()
        .map(|x| (ours.score(x) - paper.score(x)).abs())
        .fold(0.0, f64::max);
    eprintln!("ours vs paper's OSQP solution: max |diff| {max:e}");
    assert!(max < 3e-3);
}
