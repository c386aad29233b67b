//! `toposafe import navground` against the real navground 0.7.0 (pip, venv `navground070`):
//! recordings made by `scripts/navground_record.py` (navground's own `data.h5`) for HL and ORCA in
//! the Cross and Corridor scenarios. Expected values: the runs table `toposafe simulate
//! --semantics navground-0.7` writes for the same seeds (HL / Cross, byte for byte), and the
//! numbers `scripts/navground_h5_ref.py` computes from navground's poses with gudhi, numpy,
//! scipy and statsmodels (venv `peers`, h5py reading the file).

mod common;

use common::toposafe;

use std::path::{Path, PathBuf};
use std::process::Output;

fn config(name: &str) -> String {
    testkit::workspace_root()
        .join("crates/navsim/configs")
        .join(name)
        .display()
        .to_string()
}

/// Records `runs` x `steps` with navground 0.7.0; returns the data.h5 path.
fn record(dir: &Path, cfg: &str, runs: u32, steps: u32, extra: &[&str]) -> PathBuf {
    let (r, s, out) = (
        runs.to_string(),
        steps.to_string(),
        dir.display().to_string(),
    );
    let mut args = vec!["--config", cfg, "--runs", &r, "--steps", &s, "--out", &out];
    args.extend_from_slice(extra);
    let printed = testkit::run_python("navground070", "scripts/navground_record.py", &args);
    PathBuf::from(printed.trim())
}

fn import(src: &Path, out: &Path) -> Output {
    toposafe(&[
        "import",
        "navground",
        &src.display().to_string(),
        "--out",
        &out.display().to_string(),
    ])
}

fn import_ok(src: &Path, out: &Path) -> String {
    let o = import(src, out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read_to_string(out.join("runs.csv")).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// Checks every row of the imported `table` against the peer's numbers for `data`; returns the
/// (runs with a collision, runs with a deadlock).
fn check_against_peer(data: &Path, table: &str, params: &[&str]) -> (usize, usize) {
    let peer = testkit::run_python(
        "peers",
        "scripts/navground_h5_ref.py",
        &["runs", &data.display().to_string(), &params.join(",")],
    );
    let mut ours = table.lines();
    let header: Vec<&str> = ours.next().unwrap().split(',').collect();
    let mut want = vec!["seed"];
    want.extend_from_slice(params);
    want.extend(["steps", "collisions", "deadlocks"]);
    want.extend(vocab::schema::ENTROPY_COLUMNS);
    assert_eq!(header, want, "{}", data.display());
    let peer_rows: Vec<&str> = peer.lines().skip(1).collect();
    let ours: Vec<&str> = ours.collect();
    assert_eq!(ours.len(), peer_rows.len());
    let (mut collided, mut deadlocked) = (0, 0);
    for (o, p) in ours.iter().zip(&peer_rows) {
        let o: Vec<&str> = o.split(',').collect();
        let p: Vec<&str> = p.split(',').skip(1).collect();
        let n = 1 + params.len() + 3;
        for c in 0..n {
            let (a, b): (f64, f64) = (o[c].parse().unwrap(), p[c].parse().unwrap());
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "run {} column {}",
                o[0],
                header[c]
            );
        }
        collided += usize::from(o[n - 2] != "0");
        deadlocked += usize::from(o[n - 1] != "0");
        // mean .. p90: numpy's exact results; kurtosis, skewness, acf1: scipy / statsmodels
        // (FFT) formulas, agreement to 1e-12.
        for c in n..o.len() {
            let (a, b): (f64, f64) = (o[c].parse().unwrap(), p[c].parse().unwrap());
            if c < o.len() - 3 {
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "run {} {}: {a} vs {b}",
                    o[0],
                    header[c]
                );
            } else {
                assert!(close(a, b), "run {} {}: {a} vs {b}", o[0], header[c]);
            }
        }
    }
    (collided, deadlocked)
}

#[test]
fn hl_cross_recordings_import_to_the_rows_simulate_writes_and_gudhi_agrees() {
    let dir = testkit::temp_dir("import-hl-cross");
    let mut events = (0, 0);
    for (name, runs, steps) in [("collision.yaml", 20, 200), ("deadlock.yaml", 20, 300)] {
        let cfg = config(name);
        let data = record(&dir.join(format!("rec-{name}")), &cfg, runs, steps, &[]);
        let imported = import_ok(&data, &dir.join(format!("imp-{name}")));
        let simulated = common::simulate_v07(
            &cfg,
            &runs.to_string(),
            &steps.to_string(),
            &dir.join(format!("sim-{name}")),
        );
        assert_eq!(imported, simulated, "{name}: import vs simulate");
        let (c, d) = check_against_peer(&data, &imported, &vocab::schema::HL_PARAMETERS);
        events = (events.0 + c, events.1 + d);
        let parquet = dir.join(format!("imp-{name}/runs.parquet"));
        assert!(std::fs::read(parquet).unwrap().starts_with(b"PAR1"));
    }
    // The counts are compared on runs that have events, not only on zeros.
    assert!(events.0 > 0 && events.1 > 0, "{events:?}");
}

#[test]
fn orca_and_corridor_recordings_import_with_their_own_columns_as_gudhi_computes() {
    let dir = testkit::temp_dir("import-orca-corridor");
    let cfg = config("collision.yaml");
    let mut collided = 0;
    for (behavior, scenario, params) in [
        ("HL", "Corridor", &vocab::schema::HL_PARAMETERS[..]),
        ("ORCA", "Cross", &["safety_margin", "time_horizon"][..]),
        ("ORCA", "Corridor", &["safety_margin", "time_horizon"][..]),
    ] {
        let tag = format!("{behavior}-{scenario}");
        let data = record(
            &dir.join(format!("rec-{tag}")),
            &cfg,
            20,
            200,
            &["--behavior", behavior, "--scenario", scenario],
        );
        let table = import_ok(&data, &dir.join(format!("imp-{tag}")));
        collided += check_against_peer(&data, &table, params).0;
        let manifest: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join(format!("imp-{tag}/import.json"))).unwrap(),
        )
        .unwrap();
        assert_eq!(manifest["behavior"], behavior);
        assert_eq!(manifest["scenario"], scenario);
        assert_eq!(manifest["runs"], 20);
    }
    assert!(collided > 0);
}

#[test]
fn a_recording_without_worlds_has_no_parameter_columns_and_says_why() {
    let dir = testkit::temp_dir("import-no-world");
    let data = record(
        &dir.join("rec"),
        &config("collision.yaml"),
        3,
        40,
        &["--no-world"],
    );
    let out = dir.join("imp");
    let o = import(&data, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning:") && err.contains("record_world: true"),
        "{err}"
    );
    let table = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert!(
        table.starts_with("seed,steps,collisions,deadlocks,mean_entropy,"),
        "{table}"
    );
    let manifest = std::fs::read_to_string(out.join("import.json")).unwrap();
    assert!(
        manifest.contains("safety_margin, eta, tau not in the table"),
        "{manifest}"
    );
}

#[test]
fn reimporting_is_a_noop_and_another_recording_needs_force() {
    let dir = testkit::temp_dir("import-rerun");
    let cfg = config("collision.yaml");
    let a = record(&dir.join("a"), &cfg, 2, 30, &[]);
    let b = record(&dir.join("b"), &cfg, 3, 30, &[]);
    let out = dir.join("imp");
    let first = import_ok(&a, &out);
    let again = import(&a, &out);
    assert!(again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("nothing to do"));
    assert_eq!(
        std::fs::read_to_string(out.join("runs.csv")).unwrap(),
        first
    );
    let other = import(&b, &out);
    assert_eq!(other.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(out.join("runs.csv")).unwrap(),
        first
    );
    let forced = toposafe(&[
        "import",
        "navground",
        &b.display().to_string(),
        "--out",
        &out.display().to_string(),
        "--force",
    ]);
    assert!(forced.status.success());
    assert_eq!(
        std::fs::read_to_string(out.join("runs.csv"))
            .unwrap()
            .lines()
            .count(),
        4
    );
}

/// Exit 2, one line naming `file` (and `group` if given), and no output folder.
fn assert_refused(src: &Path, out: &Path, file: &str, group: Option<&str>, what: &str) {
    let o = import(src, out);
    let err = String::from_utf8_lossy(&o.stderr);
    let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("import:")).collect();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].contains(file) && lines[0].contains(what), "{err}");
    if let Some(g) = group {
        assert!(lines[0].contains(&format!("group {g}")), "{err}");
    }
    assert!(!out.exists(), "{}", out.display());
}

#[test]
fn bad_recordings_exit_2_naming_the_file_and_the_group() {
    let dir = testkit::temp_dir("import-bad");
    let fake = |case: &str| {
        let path = dir.join(format!("{case}.h5"));
        testkit::run_python(
            "peers",
            "scripts/navground_h5_ref.py",
            &["fake", &path.display().to_string(), case],
        );
        path
    };
    let p = fake("not-navground");
    assert_refused(
        &p,
        &dir.join("o1"),
        "not-navground.h5",
        None,
        "no run_<i> groups",
    );
    let p = fake("agents-change");
    assert_refused(
        &p,
        &dir.join("o2"),
        "agents-change.h5",
        Some("run_1"),
        "18 agents",
    );
    let p = fake("no-poses");
    assert_refused(
        &p,
        &dir.join("o3"),
        "no-poses.h5",
        Some("run_0"),
        "no `poses` dataset",
    );
    let real = record(&dir.join("rec"), &config("collision.yaml"), 2, 30, &[]);
    let bytes = std::fs::read(&real).unwrap();
    let truncated = dir.join("truncated.h5");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    assert_refused(
        &truncated,
        &dir.join("o4"),
        "truncated.h5",
        None,
        "truncated",
    );
    let text = dir.join("text.h5");
    std::fs::write(&text, "seed,steps\n0,1\n").unwrap();
    assert_refused(
        &text,
        &dir.join("o5"),
        "text.h5",
        None,
        "not a readable HDF5 file",
    );
    let no_pose = record(
        &dir.join("nopose"),
        &config("collision.yaml"),
        2,
        30,
        &["--no-pose"],
    );
    assert_refused(
        &no_pose,
        &dir.join("o6"),
        "data.h5",
        Some("run_0"),
        "record_pose: true",
    );
}

#[test]
fn regions_and_rules_run_on_an_imported_orca_experiment() {
    let dir = testkit::temp_dir("import-orca-analyses");
    let data = record(
        &dir.join("rec"),
        &config("collision.yaml"),
        200,
        200,
        &["--behavior", "ORCA"],
    );
    let table = import_ok(&data, &dir.join("imp"));
    let collided = table
        .lines()
        .skip(1)
        .filter(|l| l.split(',').nth(4) != Some("0"))
        .count();
    assert!(
        collided > 20 && collided < 180,
        "{collided} of 200 runs collide"
    );
    let runs = dir.join("imp/runs.csv").display().to_string();
    let regions = dir.join("regions").display().to_string();
    let o = toposafe(&[
        "-q",
        "regions",
        "--dataset",
        &runs,
        "--label",
        "safe",
        "--epsilon",
        "0.2",
        "--delta",
        "0.01",
        "--out",
        &regions,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("regions/regions.json").is_file());
    let skope = dir.join("skope").display().to_string();
    let o = toposafe(&[
        "-q",
        "rules",
        "skope",
        "--dataset",
        &runs,
        "--label",
        "safe",
        "--out",
        &skope,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // ORCA has no eta / tau: the behaviour features are refused, naming the column.
    let o = toposafe(&[
        "regions",
        "--dataset",
        &runs,
        "--label",
        "safe",
        "--features",
        "behavior",
        "--out",
        &dir.join("regions-b").display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("missing column `eta`"), "{err}");
}
