//! `toposafe regions` end to end. Expected paper numbers: docs/paper-pipeline.md §9 (the paper's
//! notebook outputs) and the exported svm_params.json (the paper's pickles).

mod common;
use common::{paper, read};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::Output;

fn toposafe(args: &[&str]) -> Output {
    common::toposafe_sub(&["regions"], args)
}

/// A synthetic runs.csv in toposafe's format: `n` runs whose collisions depend on the entropy mean.
fn synthetic_runs(n: usize, mutate: impl Fn(usize, &mut Vec<String>)) -> String {
    let mut s = String::from(
        "seed,safety_margin,eta,tau,steps,collisions,deadlocks,mean_entropy,median_entropy,std_entropy,iqr_entropy\n",
    );
    let mut state = 12345u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for i in 0..n {
        let (sm, eta, tau) = (0.1 * next(), next(), next());
        let mean = 2.6 + 0.2 * next();
        let noise = next();
        let collisions = if mean + 0.05 * noise < 2.7 {
            1 + i % 7
        } else {
            0
        };
        let deadlocks = if eta > 0.7 { 3 } else { 0 };
        let mut cells: Vec<String> = vec![
            i.to_string(),
            format!("{sm:?}"),
            format!("{eta:?}"),
            format!("{tau:?}"),
            "2000".into(),
            collisions.to_string(),
            deadlocks.to_string(),
            format!("{mean:?}"),
            format!("{:?}", mean + 0.01 * (next() - 0.5)),
            format!("{:?}", 0.02 + 0.02 * next()),
            format!("{:?}", 0.03 + 0.03 * next()),
        ];
        mutate(i, &mut cells);
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

#[test]
fn paper_model_reproduces_topological_collisions() {
    let out = testkit::temp_dir("regions-paper");
    let o = toposafe(&[
        "--dataset",
        &paper("repo_csv/ExpTopologicalCollision/dataset.csv"),
        "--split-dir",
        &paper("repo_csv/ExpTopologicalCollision"),
        "--label",
        "safe",
        "--features",
        "topological",
        "--compat",
        "paper",
        "--model-from",
        &paper("svm_models/ExpTopologicalCollision_svm_params.json"),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let regions: serde_json::Value =
        serde_json::from_str(&read(&out.join("regions.json"))).unwrap();
    assert!((regions["ps"]["rho_eps"].as_f64().unwrap() - 0.42340711216246857).abs() < 1e-9);
    assert!((regions["cp"]["rho_eps"].as_f64().unwrap() - 0.21313178659477316).abs() < 1e-9);
    assert_eq!(regions["ps"]["r"], 250);
    assert_eq!(regions["n_train"], 4000);
    assert_eq!(regions["n_calib"], 5000);
    assert_eq!(regions["n_test"], 1000);
    let csv = read(&out.join("metrics.csv"));
    let rows: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(
        rows[0].join(","),
        "method,TP,FP,TN,FN,ACC,F1,PPV,NPV,TPR,TNR,FPR,FNR"
    );
    // §9: topological collision classic / PSR / CSR counts and ACC.
    let want = [
        ("classic", "553", "99", "297", "51", 0.850),
        ("ps", "449", "47", "349", "155", 0.798),
        ("cp", "508", "67", "329", "96", 0.837),
    ];
    for (row, w) in rows[1..].iter().zip(want) {
        assert_eq!(
            (row[0], row[1], row[2], row[3], row[4]),
            (w.0, w.1, w.2, w.3, w.4)
        );
        assert!((row[5].parse::<f64>().unwrap() - w.5).abs() < 1e-12);
    }
    let preds = read(&out.join("predictions.csv"));
    assert_eq!(
        preds.lines().next().unwrap(),
        "run,label,score,classic,ps,cp"
    );
    assert_eq!(preds.lines().count(), 1001);
    // The paper's test split starts with run 7 of split_run_indices.csv? Check against that file.
    let map = read(&testkit::reference(
        "paper-data/repo_csv/ExpTopologicalCollision/split_run_indices.csv",
    ));
    let first_test_run = map
        .lines()
        .find(|l| l.starts_with("test,0,"))
        .unwrap()
        .rsplit(',')
        .next()
        .unwrap()
        .to_string();
    let first_pred = preds.lines().nth(1).unwrap();
    assert_eq!(first_pred.split(',').next().unwrap(), first_test_run);
    assert!(out.join("model.json").exists() && out.join("metrics.md").exists());
}

#[test]
fn default_mode_on_a_toposafe_runs_table() {
    let dir = testkit::temp_dir("regions-default");
    std::fs::write(dir.join("runs.csv"), synthetic_runs(600, |_, _| {})).unwrap();
    let out = dir.join("out");
    let o = toposafe(&[
        "--dataset",
        dir.join("runs.csv").to_str().unwrap(),
        "--seed",
        "4",
        "--label",
        "safe",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let regions: serde_json::Value =
        serde_json::from_str(&read(&out.join("regions.json"))).unwrap();
    assert_eq!(regions["n_train"], 240);
    assert_eq!(regions["n_test"], 60);
    assert_eq!(regions["n_calib"], 300);
    assert_eq!(regions["ps"]["delta"], 1e-6);
    // CP k = ceil(301 * 0.9) = 271 (hand calculation).
    assert_eq!(regions["cp"]["k"], 271);
    let preds = read(&out.join("predictions.csv"));
    assert_eq!(preds.lines().count(), 61);
    // Same seed, same bytes.
    let out2 = dir.join("out2");
    let o = toposafe(&[
        "--dataset",
        dir.join("runs.csv").to_str().unwrap(),
        "--seed",
        "4",
        "--label",
        "safe",
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(preds, read(&out2.join("predictions.csv")));
}

#[test]
fn bad_input_is_exit_2_with_location_and_no_output() {
    let dir = testkit::temp_dir("regions-bad");
    let write = |name: &str, text: String| -> String {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let good = write("good.csv", synthetic_runs(400, |_, _| {}));
    let single = write("single.csv", synthetic_runs(400, |_, c| c[5] = "0".into()));
    let nan = write(
        "nan.csv",
        synthetic_runs(400, |i, c| {
            if i == 17 {
                c[7] = "nan".into()
            }
        }),
    );
    let nocol = write(
        "nocol.csv",
        synthetic_runs(400, |_, _| {})
            .lines()
            .map(|l| {
                let mut v: Vec<&str> = l.split(',').collect();
                v.remove(8);
                v.join(",") + "\n"
            })
            .collect(),
    );
    // Paper-format splits from the paper's collision dataset: an empty test.csv, and a calib.csv
    // whose 4th data row (line 5) has an Eta no run has.
    let src = testkit::reference("paper-data/repo_csv/ExpTopologicalCollision");
    let mk_split = |name: &str, edit: &dyn Fn(&str, String) -> String| -> String {
        let d = dir.join(name);
        std::fs::create_dir_all(&d).unwrap();
        for part in ["train", "test", "calib"] {
            let text = read(&src.join(format!("{part}.csv")));
            std::fs::write(d.join(format!("{part}.csv")), edit(part, text)).unwrap();
        }
        d.display().to_string()
    };
    let empty_split = mk_split("empty", &|part, text| {
        if part == "test" {
            text.lines().next().unwrap().to_string() + "\n"
        } else {
            text
        }
    });
    let bad_split = mk_split("mismatch", &|part, text| {
        if part != "calib" {
            return text;
        }
        let mut out = String::new();
        for (i, line) in text.lines().enumerate() {
            if i == 4 {
                let mut v: Vec<String> = line.split(',').map(String::from).collect();
                v[1] = "0.123456789".into();
                writeln!(out, "{}", v.join(",")).unwrap();
            } else {
                writeln!(out, "{line}").unwrap();
            }
        }
        out
    });
    let paper_ds = paper("repo_csv/ExpTopologicalCollision/dataset.csv");
    let paper_dir = src.display().to_string();
    let behav_model = paper("svm_models/ExpBehaviorCollision_svm_params.json");
    // (case, args, substrings the one-line error must contain)
    let cases: Vec<(&str, Vec<&str>, Vec<&str>)> = vec![
        (
            "single class",
            vec!["--dataset", &single, "--label", "safe"],
            vec!["train", "single class"],
        ),
        (
            "empty split",
            vec![
                "--dataset",
                &paper_ds,
                "--split-dir",
                &empty_split,
                "--label",
                "safe",
            ],
            vec!["test.csv", "no data rows"],
        ),
        (
            "missing column",
            vec!["--dataset", &nocol, "--label", "safe"],
            vec!["nocol.csv", "median_entropy"],
        ),
        (
            "nan feature",
            vec!["--dataset", &nan, "--label", "safe"],
            vec!["nan.csv:19", "mean_entropy"],
        ),
        (
            "eps > 1",
            vec!["--dataset", &good, "--label", "safe", "--epsilon", "1.5"],
            vec!["--epsilon"],
        ),
        (
            "eps = 0",
            vec!["--dataset", &good, "--label", "safe", "--epsilon", "0"],
            vec!["--epsilon"],
        ),
        (
            "split mismatch",
            vec![
                "--dataset",
                &paper_ds,
                "--split-dir",
                &bad_split,
                "--label",
                "safe",
            ],
            vec!["calib.csv:5", "Eta"],
        ),
        (
            "model features",
            vec![
                "--dataset",
                &paper_ds,
                "--split-dir",
                &paper_dir,
                "--label",
                "safe",
                "--model-from",
                &behav_model,
            ],
            vec!["model features"],
        ),
        (
            "calibration too small",
            vec!["--dataset", &good, "--label", "safe", "--delta", "1e-40"],
            vec!["calibration set too small"],
        ),
        (
            "no deadlock column",
            vec!["--dataset", &paper_ds, "--label", "efficient"],
            vec!["NumberOfDeadlocks"],
        ),
        (
            "bad tau",
            vec!["--dataset", &good, "--label", "safe", "--tau", "1.0"],
            vec!["tau"],
        ),
    ];
    for (i, (case, mut args, needles)) in cases.into_iter().enumerate() {
        let out: PathBuf = dir.join(format!("out{i}"));
        let out_s = out.display().to_string();
        args.extend(["--out", &out_s]);
        let o = toposafe(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{case}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{case}: {err}");
        for n in needles {
            assert!(err.contains(n), "{case}: `{n}` not in {err}");
        }
        assert!(!out.exists(), "{case}: output written");
    }
}

#[test]
fn paper_compat_refit_is_close_to_the_paper() {
    // Refitted libsvm under --compat paper on the paper's collision split: rho_eps within 2e-3 and
    // every count within 3 of spec §9 (paper: PS 0.42341, CP 0.21313).
    let out = testkit::temp_dir("regions-refit");
    let o = toposafe(&[
        "--dataset",
        &paper("repo_csv/ExpTopologicalCollision/dataset.csv"),
        "--split-dir",
        &paper("repo_csv/ExpTopologicalCollision"),
        "--label",
        "safe",
        "--compat",
        "paper",
        "--sigma",
        "0.5",
        "--eta",
        "0.3",
        "--tau",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let regions: serde_json::Value =
        serde_json::from_str(&read(&out.join("regions.json"))).unwrap();
    assert!((regions["ps"]["rho_eps"].as_f64().unwrap() - 0.42341).abs() < 2e-3);
    assert!((regions["cp"]["rho_eps"].as_f64().unwrap() - 0.21313).abs() < 2e-3);
    let want = [
        ("classic", [553, 99, 297, 51]),
        ("ps", [449, 47, 349, 155]),
        ("cp", [508, 67, 329, 96]),
    ];
    for (m, w) in want {
        for (k, v) in ["TP", "FP", "TN", "FN"].iter().zip(w) {
            let got = regions["test"][m][k].as_u64().unwrap();
            assert!(got.abs_diff(v) <= 3, "{m} {k}: {got} vs {v}");
        }
    }
    let model: serde_json::Value = serde_json::from_str(&read(&out.join("model.json"))).unwrap();
    assert_eq!(model["model"]["source"], "libsvm");
    assert_eq!(model["model"]["gamma"], 2.0);
}
