//! `--force` never loses a user's data (reliability issue): the issue's own reproduction
//! (`mkdir d && cd d && touch notes.txt && toposafe simulate ... --force --out .`) deleted the
//! working directory; now `--out` may not be the working directory or one of its parents, and
//! `--force` refuses a folder holding a file toposafe did not write, naming it. Expected values:
//! the file is still there with its contents (a hand-made fixture).

mod common;
use common::assert_one_line_error;
use std::path::Path;
use std::process::{Command, Output};

fn toposafe(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("run toposafe")
}

/// Refused: exit code 2 and stderr naming `needle`.
#[track_caller]
fn assert_refused(o: &Output, needle: &str) {
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains(needle), "stderr names {needle:?}: {e}");
}

/// `--force` on the folder `out` holding the user's `notes.txt` ("mine"): refused naming the
/// file, which is untouched.
#[track_caller]
fn assert_foreign_file_kept(o: &Output, out: &Path) {
    assert_refused(o, "notes.txt");
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
}

/// A quick simulate (2 collision runs of 5 steps), `--out` not given yet.
const SMALL_SIMULATE: [&str; 8] = [
    "simulate",
    "--preset",
    "collision",
    "--runs",
    "2",
    "--steps",
    "5",
    "--quiet",
];

#[test]
fn simulate_and_merge_refuse_the_working_directory() {
    let d = testkit::temp_dir("force-dot");
    std::fs::write(d.join("notes.txt"), "mine").unwrap();
    for out in [".", "..", "./"] {
        let mut a = SMALL_SIMULATE.to_vec();
        a.extend(["--force", "--out", out]);
        let o = toposafe(&d, &a);
        assert_one_line_error(&o, &["working directory"]);
    }
    let o = toposafe(&d, &["merge", "x", "--out", ".", "--force"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(d.join("notes.txt")).unwrap(),
        "mine"
    );
}

#[test]
fn force_refuses_a_folder_with_foreign_files() {
    let d = testkit::temp_dir("force-foreign");
    let out = d.join("runs");
    let run = |extra: &[&str]| {
        let mut a = SMALL_SIMULATE.to_vec();
        a.extend_from_slice(extra);
        a.push("--out");
        a.push(out.to_str().unwrap());
        toposafe(&d, &a)
    };
    assert!(run(&[]).status.success());
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = run(&["--force"]);
    assert_foreign_file_kept(&o, &out);
    assert!(
        out.join("runs.csv").is_file(),
        "the earlier result is untouched"
    );
    // Without the foreign file, --force redoes the run.
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    let o = run(&["--force"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// The analysis commands follow the same rule (reliability issue): a non-empty `--out` is refused
/// before any work unless `--force`; `--force` replaces the result as a whole once the new one is
/// complete, and never a folder holding a foreign file.
#[test]
fn analysis_commands_refuse_a_non_empty_out_and_replace_whole_results() {
    let d = testkit::temp_dir("force-analysis");
    let exp = testkit::reference("paper-data/repo_csv/ExpTopologicalCollision");
    let out = d.join("regions");
    let regions = |extra: &[&str]| {
        let mut a = vec![
            "regions".to_string(),
            "--dataset".into(),
            exp.join("dataset.csv").display().to_string(),
            "--split-dir".into(),
            exp.display().to_string(),
            "--label".into(),
            "safe".into(),
            "--out".into(),
            out.display().to_string(),
        ];
        a.extend(extra.iter().map(|s| s.to_string()));
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        toposafe(&d, &a)
    };
    assert!(regions(&[]).status.success());
    let first = std::fs::read(out.join("metrics.csv")).unwrap();
    let o = regions(&[]);
    assert_refused(&o, "--force");
    assert!(regions(&["--force"]).status.success());
    assert_eq!(
        std::fs::read(out.join("metrics.csv")).unwrap(),
        first,
        "same result"
    );
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = regions(&["--force"]);
    assert_foreign_file_kept(&o, &out);
    // An --out that is a file is noticed before the fit.
    let file = d.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let o = toposafe(
        &d,
        &[
            "rules",
            "skope",
            "--dataset",
            exp.join("dataset.csv").to_str().unwrap(),
            "--split-dir",
            exp.to_str().unwrap(),
            "--label",
            "safe",
            "--out",
            file.to_str().unwrap(),
        ],
    );
    assert_refused(&o, "is a file");
    let leftovers: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(
        leftovers
            .iter()
            .all(|n| !n.to_string_lossy().contains("staging")),
        "no staging folder left: {leftovers:?}"
    );
}
