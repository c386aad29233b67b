//! `toposafe rules skope` end to end on the paper's topological collision split. Expected values:
//! the paper's shipped SkopeRules rule files and the notebook confusion matrices
//! (docs/paper-pipeline.md §5.3-5.4).

mod common;
use common::assert_bad_input;
use std::path::{Path, PathBuf};
use std::process::Output;

fn toposafe(args: &[&str]) -> Output {
    common::toposafe_sub(&["rules", "skope"], args)
}

/// The workspace root from this crate's manifest dir (robust to a testkit built elsewhere).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .unwrap()
        .to_path_buf()
}

fn exp(rel: &str) -> String {
    testkit::reference("paper-data/repo_csv/ExpTopologicalCollision")
        .join(rel)
        .display()
        .to_string()
}

fn temp_dir(tag: &str) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::SeqCst);
    let dir = root()
        .join("target/test-tmp")
        .join(format!("{tag}-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn out_dir(tag: &str) -> PathBuf {
    temp_dir(tag).join("out")
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn confusion(model: &serde_json::Value) -> [u64; 4] {
    let c = &model["test_confusion"];
    ["tp", "fp", "tn", "fn_"].map(|k| c[k].as_u64().unwrap())
}

const NAMES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];

/// The paper's rule file as canonical rule strings.
fn paper_rules(file: &str) -> Vec<String> {
    std::fs::read_to_string(exp(&format!("skope/{file}")))
        .unwrap()
        .lines()
        .filter(|l| !l.is_empty())
        .map(|l| {
            rules::Rule::parse_skope_line(l, &NAMES)
                .unwrap()
                .to_string()
        })
        .collect()
}

fn base_args(out: &Path) -> Vec<String> {
    [
        "--dataset",
        &exp("dataset.csv"),
        "--split-dir",
        &exp(""),
        "--label",
        "safe",
        "--features",
        "topological",
        "--out",
        out.to_str().unwrap(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn run(args: Vec<String>) -> Output {
    let refs: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
    toposafe(&refs)
}

fn metrics_rows(out: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(out.join("skope_metrics.csv"))
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

/// --compat paper reruns the paper's search and refit: the same 11 + 9 rules as its rule files, in
/// the same order, and the notebook's confusions (TP/FP/TN/FN 356/96/481/67 and 520/88/335/57),
/// hence Table 1's averaged row (ACC 0.846, F1 0.8457, 20 rules).
#[test]
fn compat_paper_reproduces_the_papers_rules_and_table() {
    let out = out_dir("skope-cli-paper");
    let mut args = base_args(&out);
    args.extend(["--compat".into(), "paper".into()]);
    let o = run(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc = json(&out.join("skope_rules.json"));
    let models = doc["models"].as_array().unwrap();
    assert_eq!(models[0]["model"], "bad_outcome");
    assert_eq!(models[0]["target_class"], "collision");
    let rules_of = |m: &serde_json::Value| -> Vec<String> {
        m["rules"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["rule"].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(
        rules_of(&models[0]),
        paper_rules("skope_rules_collisions.csv")
    );
    assert_eq!(
        rules_of(&models[1]),
        paper_rules("skope_rules_noncollisions.csv")
    );
    assert_eq!(confusion(&models[0]), [356, 96, 481, 67]);
    assert_eq!(confusion(&models[1]), [520, 88, 335, 57]);
    // Paper §5.2: best (precision_min, n_estimators, max_depth_duplication) = (.5,100,5) and (.6,100,5).
    assert_eq!(models[0]["best_params"]["precision_min"], 0.5);
    assert_eq!(models[1]["best_params"]["precision_min"], 0.6);
    let rows = metrics_rows(&out);
    assert_eq!(
        rows[0],
        ["model", "n_rules", "ACC", "F1", "TPR", "FPR", "FNR", "TNR"]
    );
    assert_eq!(rows[3][0], "average");
    assert_eq!(rows[3][1], "20");
    let acc: f64 = rows[3][2].parse().unwrap();
    assert!((acc - 0.846).abs() < 1e-12);
}

/// Evaluating the paper's own rule files gives the notebook's confusions.
#[test]
fn paper_rule_files_evaluate_to_the_notebook_confusions() {
    let out = out_dir("skope-cli-files");
    let mut args = base_args(&out);
    args.extend([
        "--rules-bad".into(),
        exp("skope/skope_rules_collisions.csv"),
        "--rules-good".into(),
        exp("skope/skope_rules_noncollisions.csv"),
    ]);
    let o = run(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc = json(&out.join("skope_rules.json"));
    assert_eq!(confusion(&doc["models"][0]), [356, 96, 481, 67]);
    assert_eq!(confusion(&doc["models"][1]), [520, 88, 335, 57]);
    let rows = metrics_rows(&out);
    assert_eq!(rows[1][..2], ["bad_outcome".to_string(), "11".to_string()]);
    let f1: f64 = rows[1][3].parse().unwrap();
    assert!((f1 - 0.8137).abs() < 5e-5, "{f1}");
}

/// A rule on an unknown feature: exit 2, one line naming file:line and the feature, no output.
#[test]
fn unknown_feature_in_rules_is_bad_input() {
    let dir = temp_dir("skope-cli-bad");
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "meanEntropy <= 2.66\nspeed > 3 and meanEntropy > 2\n").unwrap();
    let out = dir.join("out");
    let mut args = base_args(&out);
    args.extend([
        "--rules-bad".into(),
        bad.display().to_string(),
        "--rules-good".into(),
        exp("skope/skope_rules_noncollisions.csv"),
    ]);
    let o = run(args);
    assert_bad_input(&o, &["bad.txt:2", "unknown feature `speed`"], &out);
}

/// A dataset without rows and a rule file without rules are bad input (exit 2, no output).
#[test]
fn empty_inputs_are_bad_input() {
    let dir = temp_dir("skope-cli-empty");
    let runs = dir.join("runs.csv");
    std::fs::write(
        &runs,
        "seed,safety_margin,eta,tau,steps,collisions,deadlocks,mean_entropy,median_entropy,std_entropy,iqr_entropy\n",
    )
    .unwrap();
    let out = dir.join("out");
    let o = toposafe(&[
        "--dataset",
        runs.to_str().unwrap(),
        "--seed",
        "1",
        "--label",
        "safe",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_bad_input(&o, &[], &out);

    let empty = dir.join("empty.txt");
    std::fs::write(&empty, "# nothing\n\n").unwrap();
    let mut args = base_args(&out);
    args.extend([
        "--rules-bad".into(),
        empty.display().to_string(),
        "--rules-good".into(),
        empty.display().to_string(),
    ]);
    let o = run(args);
    assert_bad_input(&o, &["no rules"], &out);
}
