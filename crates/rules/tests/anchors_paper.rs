//! The paper's border anchors (`--compat paper` settings) on its own splits and exported SVMs.
//!
//! Reference: the distinct border anchors the paper reports (paper.tex §5 and Table 3; the
//! anchors CSVs in reference/paper-data/repo_csv/*/anchors/, summarised in
//! docs/paper-pipeline.md §10.2). The SVM here is evaluated from the exported dual solution
//! (reference/paper-data/svm_models), independently of the safety crate.

mod skope_common;

use rules::anchors::border::border_points;
use rules::anchors::union::{Thresholds, distinct_anchors};
use rules::anchors::{AnchorConfig, AnchorExplainer, Classifier};
use skope_common::read_columns;
use std::collections::BTreeSet;

const FEATURES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];

/// rho_bar(x) = b + eta * sum_i alpha_i y_i exp(-|x_i - x|^2 / (2 sigma^2)), predict = sign(rho_bar - rho_eps).
struct PaperSvm {
    sv: Vec<f64>,
    coef: Vec<f64>,
    b: f64,
    gamma: f64,
    rho_eps: f64,
}

impl PaperSvm {
    fn load(exp: &str, method: &str) -> Self {
        let dir = testkit::reference("paper-data/svm_models");
        let params: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join(format!("{exp}_svm_params.json"))).unwrap(),
        )
        .unwrap();
        let sigma = params["sigma"].as_f64().unwrap();
        let eta = params["eta"].as_f64().unwrap();
        let path = dir.join(format!("{exp}_train_alpha.csv"));
        let sv = read_columns(&path, &FEATURES);
        let ya = read_columns(&path, &["y", "alpha"]);
        let coef = ya.chunks(2).map(|p| eta * p[0] * p[1]).collect();
        PaperSvm {
            sv,
            coef,
            b: params["b"].as_f64().unwrap(),
            gamma: 1.0 / (2.0 * sigma * sigma),
            rho_eps: params["rho_eps"][method].as_f64().unwrap(),
        }
    }

    fn margin(&self, x: &[f64]) -> f64 {
        let mut s = self.b;
        for (row, c) in self.sv.chunks_exact(4).zip(&self.coef) {
            let d2: f64 = row.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
            s += c * (-self.gamma * d2).exp();
        }
        s - self.rho_eps
    }
}

impl Classifier for PaperSvm {
    fn predict(&self, rows: &[f64], n: usize, out: &mut Vec<i8>) {
        out.clear();
        out.extend(rows.chunks_exact(n).map(|x| {
            let m = self.margin(x);
            if m > 0.0 {
                1
            } else if m < 0.0 {
                -1
            } else {
                0
            }
        }));
    }
}

/// Test rows for which the paper's run found a non-empty anchor (the rows its anchors CSV lists).
fn paper_nonempty_rows(exp: &str, method: &str) -> BTreeSet<usize> {
    let tag = if method == "ps" { "psr" } else { "csr" };
    let path = testkit::reference(&format!(
        "paper-data/repo_csv/{exp}/anchors/anchors-{tag}.csv"
    ));
    read_columns(&path, &["Index"])
        .iter()
        .map(|&v| v as usize)
        .collect()
}

/// (number of border points, distinct border anchors over all of them, distinct border anchors
/// over the border points the paper's run did not leave empty).
fn border_anchor_set(
    exp: &str,
    method: &str,
    seed: u64,
) -> (usize, BTreeSet<String>, BTreeSet<String>) {
    let dir = testkit::reference(&format!("paper-data/repo_csv/{exp}"));
    let train = read_columns(&dir.join("train.csv"), &FEATURES);
    let test = read_columns(&dir.join("test.csv"), &FEATURES);
    let svm = PaperSvm::load(exp, method);
    let margins: Vec<f64> = test.chunks_exact(4).map(|x| svm.margin(x)).collect();
    let labels: Vec<i8> = margins
        .iter()
        .map(|&m| if m > 0.0 { 1 } else { -1 })
        .collect();
    let border = border_points(&margins, &labels, 0.05).unwrap();
    let points: Vec<f64> = border
        .iter()
        .flat_map(|&i| test[i * 4..i * 4 + 4].to_vec())
        .collect();
    let names = FEATURES.iter().map(|s| s.to_string()).collect();
    let explainer = AnchorExplainer::new(names, &train).unwrap();
    let exps = explainer
        .explain_many(&points, &svm, &AnchorConfig::paper(), seed)
        .unwrap();
    for (i, e) in border.iter().zip(&exps) {
        eprintln!(
            "{exp} {method} x[{i}] {:?} prec {:.3} cov {:.4} n {}",
            e.display(),
            e.precision,
            e.coverage,
            e.n_samples
        );
    }
    let explained: Vec<_> = border.iter().copied().zip(exps).collect();
    let distinct = |items: &[(usize, rules::anchors::Explanation)]| -> BTreeSet<String> {
        distinct_anchors(items, Thresholds::TwoDecimals)
            .into_iter()
            .map(|d| d.rule.display_with(Some(2)))
            .collect()
    };
    let keep = paper_nonempty_rows(exp, method);
    let paper_points: Vec<_> = explained
        .iter()
        .filter(|(i, _)| keep.contains(i))
        .cloned()
        .collect();
    (border.len(), distinct(&explained), distinct(&paper_points))
}

fn set(items: &[&str]) -> BTreeSet<String> {
    items.iter().map(|s| s.to_string()).collect()
}

/// `n` border points whose distinct anchors are exactly `want`, over all of them and over the ones
/// the paper's run explained (seed 0).
#[track_caller]
fn assert_border_anchors(exp: &str, method: &str, n: usize, want: &[&str]) {
    let (got_n, all, on_paper_points) = border_anchor_set(exp, method, 0);
    assert_eq!(got_n, n);
    let want = set(want);
    assert_eq!(all, want);
    assert_eq!(on_paper_points, want);
}

// Paper: collision PS anchors meanEntropy > 2.68, medianEntropy > 2.68 (22 border points, none
// empty in the paper's run).
#[test]
fn collision_ps_border_anchors() {
    assert_border_anchors(
        "ExpTopologicalCollision",
        "ps",
        22,
        &["meanEntropy > 2.68", "medianEntropy > 2.68"],
    );
}

// Paper: collision CP anchors meanEntropy > 2.66, medianEntropy > 2.65 (19 border points; 4 got
// an empty anchor in the paper's run, among them test row 341). Row 341 has
// medianEntropy = 2.6752 > the median cut 2.675175, and the real anchor-exp gives it
// `medianEntropy > 2.68` in 3 of 3 runs (scripts/anchors_ref.py, see docs/rules-anchors.md); the
// paper's set lacks that anchor only because its run happened to return the empty anchor there
// (probability ≈ 0.1). So the paper's set is compared on the points the paper did explain, and the
// full set is the paper's plus that anchor.
#[test]
fn collision_cp_border_anchors() {
    let (n, all, on_paper_points) = border_anchor_set("ExpTopologicalCollision", "cp", 0);
    assert_eq!(n, 19);
    assert_eq!(
        on_paper_points,
        set(&["meanEntropy > 2.66", "medianEntropy > 2.65"])
    );
    assert_eq!(
        all,
        set(&[
            "meanEntropy > 2.66",
            "medianEntropy > 2.65",
            "medianEntropy > 2.68"
        ])
    );
}

// Paper: deadlock PS anchors meanEntropy <= 2.75, medianEntropy <= 2.75 (11 border points).
#[test]
fn deadlock_ps_border_anchors() {
    assert_border_anchors(
        "ExpTopologicalDeadlock",
        "ps",
        11,
        &["meanEntropy <= 2.75", "medianEntropy <= 2.75"],
    );
}

// Paper: deadlock CP, one conjunctive anchor meanEntropy <= 2.75 AND medianEntropy <= 2.75 (7
// border points; the paper's CSV lists it in both predicate orders, which is one rule).
#[test]
fn deadlock_cp_border_anchor() {
    let (n, all, _) = border_anchor_set("ExpTopologicalDeadlock", "cp", 0);
    assert_eq!(n, 7);
    assert_eq!(all, set(&["meanEntropy <= 2.75 and medianEntropy <= 2.75"]));
}
