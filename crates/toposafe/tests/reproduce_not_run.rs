//! `toposafe reproduce` keeps "not run by design" apart from failures (docs/reproduce.md, "Not run
//! and failed"): stages that cannot run for want of data (`--runs 20`: calibration sets too small
//! for the PS guarantee, hence no SVM for Anchors and no compliant rule) leave a complete report,
//! exit 0 and are listed in the summary; a stage that fails (here the paper's exported deadlock
//! SVM, corrupted in a copy of the published data: the upfront checks only see that the file
//! exists, the regions stage reads it) exits 1, publishes nothing and leaves the partial report,
//! marked incomplete, in the staging folder whose path it prints.

use std::path::Path;
use std::process::{Command, Output};

fn reproduce(args: &[&str], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .arg("reproduce")
        .args(args)
        .args(["--threads", "2", "--out"])
        .arg(out)
        .output()
        .expect("run toposafe")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn too_few_runs_is_not_run_by_design_and_exits_0() {
    let dir = testkit::temp_dir("reproduce-by-design");
    let out = dir.join("r");
    let o = reproduce(&["--runs", "20"], &out);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{e}");
    assert!(e.contains("not run (by design)"), "{e}");
    assert!(
        e.contains("SVM / PS / CP regions (safe / topological): failed: calibration set too small"),
        "{e}"
    );
    assert!(
        e.contains("compliant rule: failed: calibration set too small"),
        "{e}"
    );
    assert!(
        !e.contains("stage(s) failed") && !e.contains("error:"),
        "{e}"
    );
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        !md.contains("INCOMPLETE"),
        "a by-design not-run is complete"
    );
    assert!(!dir.join(".r.staging").exists(), "published");
}

/// Copies the published data's experiment folders and exported SVMs (not the fixtures).
fn copy_published(to: &Path) {
    let from = testkit::reference("paper-data");
    for sub in [
        "repo_csv/ExpTopologicalCollision",
        "repo_csv/ExpBehaviorCollision",
        "repo_csv/ExpTopologicalDeadlock",
        "svm_models",
    ] {
        std::fs::create_dir_all(to.join(sub)).unwrap();
        for f in std::fs::read_dir(from.join(sub)).unwrap() {
            let f = f.unwrap().path();
            if f.is_file() {
                std::fs::copy(&f, to.join(sub).join(f.file_name().unwrap())).unwrap();
            }
        }
    }
}

#[test]
fn a_failed_stage_exits_1_and_keeps_the_partial_report_unpublished() {
    let dir = testkit::temp_dir("reproduce-failed");
    let data = dir.join("data");
    copy_published(&data);
    std::fs::write(
        data.join("svm_models/ExpTopologicalDeadlock_svm_params.json"),
        "{ this is not JSON",
    )
    .unwrap();
    let out = dir.join("r");
    let o = reproduce(
        &[
            "--from-published",
            data.to_str().unwrap(),
            "--compat",
            "paper",
            "--runs",
            "300",
        ],
        &out,
    );
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("SVM / PS / CP regions (efficient / topological)"),
        "{e}"
    );
    assert!(e.contains("ExpTopologicalDeadlock_svm_params.json"), "{e}");
    let staging = dir.join(".r.staging");
    let partial = staging.join("report.html");
    assert!(
        e.contains(&partial.display().to_string()),
        "prints the partial report's path: {e}"
    );
    assert!(!out.exists(), "nothing published");
    let md = std::fs::read_to_string(staging.join("report.md")).unwrap();
    let first = md.lines().find(|l| !l.is_empty() && !l.starts_with('#'));
    assert!(
        first.is_some_and(|l| l.starts_with("INCOMPLETE REPORT")),
        "{first:?}"
    );
    // The other experiments ran: the collision regions are in the partial report.
    assert!(
        md.contains("| collision | PS | TP |"),
        "collision PS counts"
    );
    assert!(md.contains("not run: failed: "), "the failed cell says why");
}
