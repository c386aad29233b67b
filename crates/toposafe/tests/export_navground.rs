//! `toposafe export navground`: a simulate run directory as navground's data.h5. Expected values
//! come from the real navground 0.7.0 (pip, venv `navground070`): it records the same config and
//! seeds itself (`scripts/navground_record.py`), and its own reader
//! (`navground.sim.RecordedExperiment`, `scripts/navground_compare_recordings.py`) must find the
//! two files' runs identical, poses, collisions and deadlocks bit for bit.

mod common;

use common::{arg, toposafe};

use std::path::{Path, PathBuf};
use std::process::Output;

fn config(name: &str) -> String {
    arg(&testkit::workspace_root()
        .join("crates/navsim/configs")
        .join(name))
}

fn export(run_dir: &Path, out: &Path, extra: &[&str]) -> Output {
    let (d, o) = (arg(run_dir), arg(out));
    let mut args = vec!["export", "navground", &d, "--out", &o];
    args.extend_from_slice(extra);
    toposafe(&args)
}

#[test]
fn navgrounds_reader_finds_the_export_identical_to_navgrounds_own_recording() {
    let dir = testkit::temp_dir("export-navground");
    for (name, runs, steps) in [
        ("collision.yaml", "10", "200"),
        ("deadlock.yaml", "10", "300"),
    ] {
        let cfg = config(name);
        let rec = dir.join(format!("rec-{name}"));
        let printed = testkit::run_python(
            "navground070",
            "scripts/navground_record.py",
            &[
                "--config",
                &cfg,
                "--runs",
                runs,
                "--steps",
                steps,
                "--out",
                &arg(&rec),
            ],
        );
        let theirs = PathBuf::from(printed.trim());
        let sim = dir.join(format!("sim-{name}"));
        common::simulate_v07(&cfg, runs, steps, &sim);
        let ours = dir.join(format!("{name}.h5"));
        let o = export(&sim, &ours, &[]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let cmp = testkit::run_python(
            "navground070",
            "scripts/navground_compare_recordings.py",
            &[&arg(&ours), &arg(&theirs)],
        );
        assert_eq!(cmp.trim(), format!("identical: {runs} runs"), "{name}");
        // Importing the export gives simulate's table back, but for the parameter columns
        // (toposafe writes no world YAML).
        let imp = dir.join(format!("imp-{name}"));
        let o = toposafe(&[
            "-q",
            "import",
            "navground",
            &arg(&ours),
            "--out",
            &arg(&imp),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let drop_params = |t: String| -> Vec<String> {
            t.lines()
                .map(|l| {
                    let f: Vec<&str> = l.split(',').collect();
                    [&f[..1], &f[4..]].concat().join(",")
                })
                .collect()
        };
        let simulated = std::fs::read_to_string(sim.join("runs.csv")).unwrap();
        let imported = std::fs::read_to_string(imp.join("runs.csv")).unwrap();
        assert_eq!(imported.lines().collect::<Vec<_>>(), drop_params(simulated));
    }
}

#[test]
fn export_refuses_overwrites_foreign_files_and_edited_run_directories() {
    let dir = testkit::temp_dir("export-bad");
    let sim = dir.join("sim");
    common::simulate_v07(&config("collision.yaml"), "2", "20", &sim);
    let out = dir.join("data.h5");
    assert!(export(&sim, &out, &[]).status.success());
    let first = std::fs::read(&out).unwrap();
    // Deterministic: the same directory exports to the same bytes.
    assert!(export(&sim, &out, &["--force"]).status.success());
    assert_eq!(std::fs::read(&out).unwrap(), first);
    let one_line = |o: &Output, what: &str| {
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("export:")).collect();
        assert!(lines.len() == 1 && lines[0].contains(what), "{err}");
    };
    // The same directory again: a no-op; another directory over it: refused without --force.
    let again = export(&sim, &out, &[]);
    assert!(again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("nothing to do"));
    let other = dir.join("other");
    common::simulate_v07(&config("collision.yaml"), "3", "20", &other);
    one_line(&export(&other, &out, &[]), "pass --force");
    assert_eq!(std::fs::read(&out).unwrap(), first);
    let foreign = dir.join("notes.h5");
    std::fs::write(&foreign, "my notes\n").unwrap();
    one_line(
        &export(&sim, &foreign, &["--force"]),
        "not a data.h5 that toposafe exported",
    );
    assert_eq!(std::fs::read(&foreign).unwrap(), b"my notes\n");
    // An edited runs.csv (one collision count changed) is refused naming the run.
    let csv = std::fs::read_to_string(sim.join("runs.csv")).unwrap();
    let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
    let mut f: Vec<String> = lines[2].split(',').map(str::to_string).collect();
    f[5] = (f[5].parse::<u64>().unwrap() + 1).to_string();
    lines[2] = f.join(",");
    std::fs::write(sim.join("runs.csv"), lines.join("\n") + "\n").unwrap();
    let fresh = dir.join("fresh.h5");
    one_line(&export(&sim, &fresh, &[]), "run 1 differs");
    assert!(!fresh.exists());
    one_line(&export(&dir.join("nowhere"), &fresh, &[]), "config.yaml");
    // `simulate --navground-h5 FILE`: the same export once the run is complete; a foreign FILE
    // is refused before anything is simulated.
    let (sim2, h5) = (dir.join("sim2"), dir.join("sim2.h5"));
    let cfg = config("collision.yaml");
    let o = toposafe(&[
        "-q",
        "simulate",
        "--config",
        &cfg,
        "--runs",
        "2",
        "--steps",
        "20",
        "--semantics",
        "navground-0.7",
        "--out",
        &arg(&sim2),
        "--navground-h5",
        &arg(&h5),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::read(&h5).unwrap() == first,
        "simulate --navground-h5 differs from export"
    );
    let sim3 = dir.join("sim3");
    let o = toposafe(&[
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "2",
        "--steps",
        "20",
        "--out",
        &arg(&sim3),
        "--navground-h5",
        &arg(&foreign),
    ]);
    one_line(&o, "not a data.h5 that toposafe exported");
    assert!(!sim3.exists());
}
