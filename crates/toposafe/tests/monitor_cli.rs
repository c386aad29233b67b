//! `toposafe monitor fit` / `eval` end to end on a small experiment (the statistical guarantee
//! itself is crates/pipeline/tests/monitor_guarantee.rs), and its bad input: exit 2, one line,
//! nothing written. Expected values: the file formats documented in pipeline::monitor::model.

mod common;
use common::assert_bad_input;
use std::process::{Command, Output};

fn toposafe(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .arg("monitor")
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn fit_then_eval_and_bad_input() {
    let dir = testkit::temp_dir("monitor-cli");
    let model = dir.join("model");
    let out = toposafe(&[
        "fit",
        "--preset",
        "collision",
        "--label",
        "safe",
        "--train",
        "80",
        "--calib",
        "80",
        "--steps",
        "300",
        "--every",
        "5s", // seconds, with or without the unit
        "--window",
        "50",
        "--out",
        model.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(model.join("model.json")).unwrap()).unwrap();
    assert_eq!(
        (json["format"].as_str(), json["version"].as_u64()),
        (Some("toposafe-monitor"), Some(2))
    );
    assert_eq!(json["calib_seeds"], serde_json::json!([80, 160]));
    let n_calib = json["calibration"]["n_good"].as_u64().unwrap()
        + json["calibration"]["bad_extremes"]
            .as_array()
            .unwrap()
            .len() as u64;
    assert_eq!(n_calib, 80);

    let eval = dir.join("eval");
    let out = toposafe(&[
        "eval",
        "--model",
        model.to_str().unwrap(),
        "--runs",
        "60",
        "--epsilon",
        "0.1,0.3",
        "--out",
        eval.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(eval.join("eval.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with(
        "monitor,epsilon,threshold,guaranteed,runs,events,missed,miss_rate,miss_bound,"
    ));
    // Ours and the two baselines, at both epsilons, on the same 60 runs.
    let keys: Vec<String> = lines[1..]
        .iter()
        .map(|l| l.split(',').take(2).collect::<Vec<_>>().join(","))
        .collect();
    assert_eq!(
        keys,
        [
            "entropy,0.1",
            "entropy,0.3",
            "min_distance,0.1",
            "min_distance,0.3",
            "params,0.1",
            "params,0.3"
        ]
    );
    assert!(lines[1..].iter().all(|l| l.split(',').nth(4) == Some("60")));
    for f in ["tradeoff.png", "tradeoff.svg"] {
        assert!(std::fs::metadata(eval.join(f)).unwrap().len() > 1000, "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(eval.join("eval.json")).unwrap()).unwrap();
    assert_eq!(json["evaluations"].as_array().unwrap().len(), 6);

    // Online: a recorded run's positions streamed through the model: one JSON line per checkpoint
    // (300 steps of 0.1 s, every 5 s: 6), plus one line at the first alarm if any.
    let sim = dir.join("sim");
    let s = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args([
            "simulate",
            "--preset",
            "collision",
            "--runs",
            "1",
            "--run-index",
            "500",
            "--steps",
            "300",
        ])
        .args([
            "--record-positions",
            "csv",
            "--quiet",
            "--out",
            sim.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(s.status.success(), "{}", String::from_utf8_lossy(&s.stderr));
    let pos = sim.join("positions/run_500.csv");
    let out = toposafe(&[
        "run",
        "--model",
        model.to_str().unwrap(),
        "--input",
        pos.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let checkpoints: Vec<&serde_json::Value> =
        lines.iter().filter(|l| l.get("score").is_some()).collect();
    assert_eq!(checkpoints.len(), 6);
    assert_eq!(checkpoints[0]["step"], 49);
    assert!(lines.iter().filter(|l| l.get("event").is_some()).count() <= 1);
    // A truncated stream: step 1 has 5 of the 20 agents.
    let text = std::fs::read_to_string(&pos).unwrap();
    let cut: Vec<&str> = text.lines().take(1 + 20 + 5).collect();
    std::fs::write(dir.join("cut.csv"), cut.join("\n") + "\n").unwrap();
    let out = toposafe(&[
        "run",
        "--model",
        model.to_str().unwrap(),
        "--input",
        dir.join("cut.csv").to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("step 1: 5 agents; expected 20 as in step 0")
    );

    // Fresh runs only: the model's own seeds are refused.
    let out = toposafe(&[
        "eval",
        "--model",
        model.to_str().unwrap(),
        "--run-index",
        "100",
        "--runs",
        "10",
        "--out",
        dir.join("e2").to_str().unwrap(),
    ]);
    assert_bad_input(
        &out,
        &["overlaps the model's training and calibration seeds 0..160"],
        &dir.join("e2"),
    );
    // A model of another version.
    let old = dir.join("old");
    std::fs::create_dir_all(&old).unwrap();
    let text = std::fs::read_to_string(model.join("model.json")).unwrap();
    std::fs::write(
        old.join("model.json"),
        text.replacen("\"version\": 2", "\"version\": 1", 1),
    )
    .unwrap();
    let out = toposafe(&[
        "eval",
        "--model",
        old.to_str().unwrap(),
        "--out",
        dir.join("e3").to_str().unwrap(),
    ]);
    assert_bad_input(
        &out,
        &["version 1; expected a toposafe-monitor model of version 2"],
        &dir.join("e3"),
    );
    // A model with other features, for eval and for run.
    let other = dir.join("other");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::write(
        other.join("model.json"),
        text.replacen("\"time_fraction\"", "\"time_s\"", 1),
    )
    .unwrap();
    let out = toposafe(&[
        "eval",
        "--model",
        other.to_str().unwrap(),
        "--out",
        dir.join("e4").to_str().unwrap(),
    ]);
    assert_bad_input(&out, &["features", "time_s", "expected"], &dir.join("e4"));
    let out = toposafe(&["run", "--model", other.to_str().unwrap(), "--input", "-"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("time_s"));
    // Bad options, before any simulation.
    let out = toposafe(&[
        "fit",
        "--label",
        "safe",
        "--epsilon",
        "1.5",
        "--train",
        "4",
        "--calib",
        "4",
        "--steps",
        "20",
        "--out",
        dir.join("m2").to_str().unwrap(),
    ]);
    assert_bad_input(&out, &["epsilon"], &dir.join("m2"));
    let out = toposafe(&[
        "fit",
        "--label",
        "safe",
        "--train",
        "1",
        "--out",
        dir.join("m3").to_str().unwrap(),
    ]);
    assert_bad_input(
        &out,
        &["expected at least 2 training runs"],
        &dir.join("m3"),
    );
}
