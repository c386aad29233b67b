//! Inputs at the edge of what can be computed (issue 10): they must be computed, not refused,
//! and give finite results; and the three independent paths to a run's features agree. The
//! malformed inputs that must be refused are the table in `hardening.rs`.

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_toposafe");

fn collision_yaml() -> String {
    std::fs::read_to_string(testkit::workspace_root().join("crates/navsim/configs/collision.yaml"))
        .expect("embedded collision config")
}

fn yaml_with(from: &str, to: &str) -> Vec<u8> {
    let base = collision_yaml();
    assert!(base.contains(from), "collision.yaml has `{from}`");
    base.replacen(from, to, 1).into_bytes()
}

/// The compact binary, the CSV and the .npy positions of the same run give the same features, all equal
/// the statistics that `simulate` put in runs.csv for that run (three independent paths: binary
/// reader, CSV reader, .npy reader, in-simulation entropy).
#[test]
fn compact_and_csv_positions_give_the_runs_table_features() {
    let dir = testkit::temp_dir("positions-roundtrip");
    let mut summaries = Vec::new();
    for fmt in ["bin", "csv", "npy"] {
        let out = dir.join(fmt);
        testkit::run_ok(
            Command::new(BIN)
                .args([
                    "simulate",
                    "--preset",
                    "collision",
                    "--runs",
                    "1",
                    "--run-index",
                    "7",
                    "--steps",
                    "120",
                    "--quiet",
                ])
                .args(["--record-positions", fmt, "--out"])
                .arg(&out),
        );
        // The positions file (its run_7.events.json sits beside it).
        let pos = out.join("positions").join(format!("run_7.{fmt}"));
        let feat = testkit::run_ok(
            Command::new(BIN)
                .args(["features", "--positions"])
                .arg(&pos),
        );
        let summary: serde_json::Value = serde_json::from_slice(&feat.stdout).unwrap();
        let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
        let mut lines = runs.lines();
        let cols: Vec<&str> = lines.next().unwrap().split(',').collect();
        let vals: Vec<&str> = lines.next().unwrap().split(',').collect();
        for key in [
            "mean_entropy",
            "median_entropy",
            "std_entropy",
            "iqr_entropy",
        ] {
            let i = cols.iter().position(|c| *c == key).unwrap();
            let table: f64 = vals[i].parse().unwrap();
            let from_features = summary[key].as_f64().unwrap();
            assert!(
                (table - from_features).abs() <= 1e-12 * table.abs().max(1.0),
                "{fmt} {key}: runs.csv {table} vs features {from_features}"
            );
        }
        summaries.push(summary);
    }
    assert_eq!(summaries[0], summaries[1]);
}

/// Values at the edge that f32 can still compute are not refused: a side of 1e6 m, a target margin
/// just below side/2, the largest f32 side. Each simulates with exit 0, finite positions and finite
/// entropy statistics (kurtosis and skewness may be NaN: documented for a constant series).
#[test]
fn large_but_computable_configs_simulate_with_finite_output() {
    let dir = testkit::temp_dir("hardening-edge");
    let edges = [
        ("side: 4", "side: 1e6"),
        ("side: 4", "side: 3.4e38"),
        ("target_margin: 0.1", "target_margin: 1.9999"),
        ("time_step: 0.1", "time_step: 1e10"),
    ];
    for (k, (from, to)) in edges.iter().enumerate() {
        let cfg = dir.join(format!("edge{k}.yaml"));
        std::fs::write(&cfg, yaml_with(from, to)).unwrap();
        let out = dir.join(format!("out{k}"));
        testkit::run_ok(
            Command::new(BIN)
                .args(["simulate", "--config"])
                .arg(&cfg)
                .args(["--runs", "2", "--steps", "80", "--quiet"])
                .args(["--record-positions", "csv", "--out"])
                .arg(&out),
        );
        for entry in std::fs::read_dir(out.join("positions")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "csv") {
                continue; // run_<seed>.events.json
            }
            let text = std::fs::read_to_string(path).unwrap();
            for line in text.lines().skip(1) {
                for v in line.split(',').skip(2) {
                    let x: f32 = v.parse().unwrap();
                    assert!(x.is_finite(), "{to}: position {line}");
                }
            }
        }
        let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
        let mut lines = runs.lines();
        let cols: Vec<&str> = lines.next().unwrap().split(',').collect();
        for line in lines {
            for (c, v) in cols.iter().zip(line.split(',')) {
                if !matches!(*c, "kurtosis_entropy" | "skewness_entropy") {
                    let x: f64 = v.parse().unwrap();
                    assert!(x.is_finite(), "{to}: {c} = {v}");
                }
            }
        }
    }
}
