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
fn force_replaces_only_toposafes_own_results() {
    let dir = testkit::temp_dir("reproduce-force");
    let out = dir.join("r");
    // A folder with a file toposafe did not write: --force refuses it, naming the file, and
    // leaves everything in place (reliability issue: --force never deletes a user's file).
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = reproduce(
        &["--from-published", &published(), "--runs", "400", "--force"],
        &out,
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("notes.txt"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    // A folder holding an earlier result is replaced as a whole, only once the new one is done.
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    std::fs::write(out.join("report.html"), "an earlier report").unwrap();
    std::fs::create_dir_all(out.join("tables")).unwrap();
    std::fs::write(out.join("tables/stale.csv"), "x").unwrap();
    let o = reproduce(
        &["--from-published", &published(), "--runs", "400", "--force"],
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("report.html").is_file());
    assert_ne!(
        std::fs::read_to_string(out.join("report.html")).unwrap(),
        "an earlier report"
    );
    assert!(
        !out.join("tables/stale.csv").exists(),
        "the old result was replaced, not merged"
    );
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        leftovers,
        vec![std::ffi::OsString::from("r")],
        "no staging left behind"
    );
}

/// `--out .` (or a parent of the working directory) would replace the user's folder: refused
/// before anything is written, whatever `--force` says.
#[test]
fn out_of_the_working_directory_is_refused() {
    let dir = testkit::temp_dir("reproduce-dot");
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    for out in [".", ".."] {
        let o = Command::new(env!("CARGO_BIN_EXE_toposafe"))
            .current_dir(&dir)
            .args([
                "reproduce",
                "--from-published",
                "--runs",
                "300",
                "--force",
                "--out",
                out,
            ])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("working directory"), "{}", stderr(&o));
    }
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("notes.txt")]);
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
fn too_few_runs_and_too_many_threads_are_bad_input() {
    let dir = testkit::temp_dir("reproduce-args");
    let out = dir.join("r");
    // (--threads 0 means one per core, as in every command.)
    for args in [&["--runs", "5"][..], &["--threads", "100000"][..]] {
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
