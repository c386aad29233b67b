//! `monitor fit --dataset` / `monitor eval --dataset` on runs recorded by `simulate
//! --record-positions`: the model fitted from the recorded runs is byte-identical to the one
//! fitted by simulating the same experiment and seeds, and the evaluation of recorded fresh runs
//! (CSV positions, read back through f32) equals the evaluation that simulates them. Bad input:
//! the model's own training runs, a run without its events file, a directory that is no run
//! directory -> exit 2 naming the file, nothing written.

mod common;
use common::{assert_bad_input, toposafe, toposafe_ok};

fn ok(args: &[&str]) {
    toposafe_ok(args);
}

#[test]
fn recorded_runs_give_the_simulated_model_and_evaluation() {
    let dir = testkit::temp_dir("monitor-dataset");
    let p = |s: &str| dir.join(s).display().to_string();
    let fit = [
        "--label",
        "safe",
        "--every",
        "5",
        "--window",
        "30",
        "--epsilon",
        "0.3",
    ];
    ok(&[
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "120",
        "--steps",
        "200",
        "--record-positions",
        "bin",
        "--quiet",
        "--out",
        &p("rec"),
    ]);
    let rec = p("rec");
    let mut a = vec!["monitor", "fit", "--dataset", &rec, "--train", "60"];
    a.extend(fit);
    let m_ds = p("m-ds");
    a.extend(["--out", &m_ds]);
    ok(&a);
    let mut a = vec![
        "monitor",
        "fit",
        "--preset",
        "collision",
        "--train",
        "60",
        "--calib",
        "60",
        "--steps",
        "200",
    ];
    a.extend(fit);
    let m_sim = p("m-sim");
    a.extend(["--out", &m_sim]);
    ok(&a);
    let read = |f: &str| std::fs::read(dir.join(f)).unwrap();
    assert_eq!(read("m-ds/model.json"), read("m-sim/model.json"));

    ok(&[
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "50",
        "--run-index",
        "120",
        "--steps",
        "200",
        "--record-positions",
        "csv",
        "--quiet",
        "--out",
        &p("fresh"),
    ]);
    ok(&[
        "monitor",
        "eval",
        "--model",
        &m_sim,
        "--dataset",
        &p("fresh"),
        "--out",
        &p("e-ds"),
    ]);
    ok(&[
        "monitor",
        "eval",
        "--model",
        &m_sim,
        "--runs",
        "50",
        "--out",
        &p("e-sim"),
    ]);
    assert_eq!(read("e-ds/eval.csv"), read("e-sim/eval.csv"));

    // The model's own runs.
    let out = toposafe(&[
        "monitor",
        "eval",
        "--model",
        &m_sim,
        "--dataset",
        &p("rec"),
        "--out",
        &p("e1"),
    ]);
    assert_bad_input(
        &out,
        &["run 0 is one of the model's training and calibration seeds 0..120"],
        &dir.join("e1"),
    );
    // A run without its events.
    std::fs::remove_file(dir.join("fresh/positions/run_130.events.json")).unwrap();
    let out = toposafe(&[
        "monitor",
        "eval",
        "--model",
        &m_sim,
        "--dataset",
        &p("fresh"),
        "--out",
        &p("e2"),
    ]);
    assert_bad_input(
        &out,
        &["run_130.events.json", "simulate --record-positions"],
        &dir.join("e2"),
    );
    // Not a run directory.
    let out = toposafe(&[
        "monitor",
        "fit",
        "--dataset",
        &p("fresh/positions"),
        "--label",
        "safe",
        "--out",
        &p("m3"),
    ]);
    assert_bad_input(&out, &["no runs.csv"], &dir.join("m3"));
}
