//! `toposafe monitor run --regions DIR` follows the safety regions of `toposafe regions` online.
//! At a run's last checkpoint the running statistics are the whole run's, so they must equal the
//! run's row of runs.csv exactly (written by `simulate`), and the inside / outside of each region
//! must be the region stage's own prediction for that run (predictions.csv of `regions`). Bad
//! input: regions on other features -> exit 2 naming them.

mod common;
use common::{toposafe, toposafe_ok as ok};

#[test]
fn regions_followed_online_match_the_region_stage() {
    let dir = testkit::temp_dir("monitor-regions");
    let p = |s: &str| dir.join(s).display().to_string();
    ok(&[
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "120",
        "--steps",
        "200",
        "--record-positions",
        "csv",
        "--quiet",
        "--out",
        &p("sim"),
    ]);
    let runs_csv = p("sim/runs.csv");
    ok(&[
        "regions",
        "--dataset",
        &runs_csv,
        "--label",
        "safe",
        "--epsilon",
        "0.3",
        "--out",
        &p("reg"),
    ]);
    ok(&[
        "monitor",
        "fit",
        "--preset",
        "collision",
        "--label",
        "safe",
        "--train",
        "40",
        "--calib",
        "40",
        "--steps",
        "200",
        "--every",
        "5",
        "--window",
        "30",
        "--epsilon",
        "0.3",
        "--out",
        &p("m"),
    ]);
    let rows: Vec<Vec<String>> = std::fs::read_to_string(&runs_csv)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    let predictions = std::fs::read_to_string(dir.join("reg/predictions.csv")).unwrap();
    let mut checked = 0;
    // Every test-split run (12 of 120, with all three regions disagreeing on some).
    for line in predictions.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let seed: usize = f[0].parse().unwrap();
        let want: Vec<bool> = f[3..6].iter().map(|v| *v == "1").collect();
        let out = ok(&[
            "monitor",
            "run",
            "--model",
            &p("m"),
            "--regions",
            &p("reg"),
            "--input",
            &p(&format!("sim/positions/run_{seed}.csv")),
        ]);
        let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .filter(|v: &serde_json::Value| v.get("score").is_some())
            .collect();
        let last = lines.last().unwrap();
        assert_eq!(last["step"], 199);
        // runs.csv columns 7..11: mean, median, std, iqr of the whole series.
        for (k, name) in [
            "mean_entropy",
            "median_entropy",
            "std_entropy",
            "iqr_entropy",
        ]
        .iter()
        .enumerate()
        {
            let csv: f64 = rows[seed][7 + k].parse().unwrap();
            assert_eq!(last[*name].as_f64().unwrap(), csv, "run {seed} {name}");
        }
        let got: Vec<bool> = ["classic", "ps", "cp"]
            .iter()
            .map(|m| last["regions"][m].as_bool().unwrap())
            .collect();
        assert_eq!(got, want, "run {seed}");
        checked += 1;
    }
    assert_eq!(checked, 12);

    // Regions on the behaviour parameters cannot be followed from positions.
    ok(&[
        "regions",
        "--dataset",
        &runs_csv,
        "--label",
        "safe",
        "--epsilon",
        "0.3",
        "--features",
        "behavior",
        "--out",
        &p("reg-b"),
    ]);
    let out = toposafe(&[
        "monitor",
        "run",
        "--model",
        &p("m"),
        "--regions",
        &p("reg-b"),
        "--input",
        &p("sim/positions/run_0.csv"),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("features") && err.contains("safety_margin"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}
