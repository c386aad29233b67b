//! `toposafe reproduce` on bad input: exit code 2, one clear line, and no output written; an
//! existing report is never silently overwritten; an interrupted run leaves no complete-looking
//! report.

use std::path::Path;
use std::process::{Command, Output};
use std::time::Duration;

fn reproduce(args: &[&str], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .arg("reproduce")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .expect("run toposafe")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn published() -> String {
    testkit::reference("paper-data").display().to_string()
}

#[test]
fn refuses_a_folder_holding_another_report() {
    let dir = testkit::temp_dir("reproduce-exists");
    let out = dir.join("old");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("report.html"), "an earlier report").unwrap();
    let o = reproduce(&["--from-published", &published(), "--runs", "300"], &out);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("holds another run's results") && e.contains("--force"),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "one line: {e}");
    assert_eq!(
        std::fs::read_to_string(out.join("report.html")).unwrap(),
        "an earlier report"
    );
}

#[test]
fn force_replaces_the_folder() {
    let dir = testkit::temp_dir("reproduce-force");
    let out = dir.join("r");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("stale.txt"), "x").unwrap();
    let o = reproduce(
        &["--from-published", &published(), "--runs", "400", "--force"],
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("report.html").is_file());
    assert!(
        !out.join("stale.txt").exists(),
        "the old folder was replaced, not merged"
    );
}

#[test]
fn missing_published_folder_is_bad_input() {
    let dir = testkit::temp_dir("reproduce-nodata");
    let out = dir.join("r");
    let o = reproduce(
        &["--from-published", dir.join("nope").to_str().unwrap()],
        &out,
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("repo_csv"), "{}", stderr(&o));
    assert!(!out.exists());
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "nothing written"
    );
}

#[test]
fn too_few_runs_and_zero_threads_are_bad_input() {
    let dir = testkit::temp_dir("reproduce-args");
    let out = dir.join("r");
    for args in [&["--runs", "5"][..], &["--threads", "0"][..]] {
        let o = reproduce(args, &out);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!out.exists());
    }
}

// Kill a run part way: the output folder must not exist (the report is built in a hidden
// staging folder and renamed at the very end).
#[test]
fn interrupted_run_leaves_no_report() {
    let dir = testkit::temp_dir("reproduce-kill");
    let out = dir.join("r");
    let mut child = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args([
            "reproduce",
            "--from-published",
            &published(),
            "--threads",
            "1",
            "--out",
        ])
        .arg(&out)
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    std::thread::sleep(Duration::from_millis(2500));
    let finished = child.try_wait().unwrap().is_some();
    assert!(!finished, "the full published run takes longer than 2.5 s");
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!out.exists(), "no output folder after an interrupted run");
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        assert!(
            !p.join("report.html").exists(),
            "{} looks like a complete report",
            p.display()
        );
    }
}
