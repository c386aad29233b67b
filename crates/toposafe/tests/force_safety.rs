//! `--force` never loses a user's data (reliability issue): the issue's own reproduction
//! (`mkdir d && cd d && touch notes.txt && toposafe simulate ... --force --out .`) deleted the
//! working directory; now `--out` may not be the working directory or one of its parents, and
//! `--force` refuses a folder holding a file toposafe did not write, naming it. Expected values:
//! the file is still there with its contents (a hand-made fixture).

use std::process::Command;

fn toposafe(cwd: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("run toposafe")
}

#[test]
fn simulate_and_merge_refuse_the_working_directory() {
    let d = testkit::temp_dir("force-dot");
    std::fs::write(d.join("notes.txt"), "mine").unwrap();
    let sim = [
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "2",
        "--steps",
        "5",
        "--quiet",
        "--force",
        "--out",
    ];
    for out in [".", "..", "./"] {
        let mut a = sim.to_vec();
        a.push(out);
        let o = toposafe(&d, &a);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{out}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains("working directory"), "{e}");
        assert_eq!(e.trim().lines().count(), 1, "one line: {e}");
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
    let base = [
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "2",
        "--steps",
        "5",
        "--quiet",
    ];
    let run = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        a.push("--out");
        a.push(out.to_str().unwrap());
        toposafe(&d, &a)
    };
    assert!(run(&[]).status.success());
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = run(&["--force"]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("notes.txt"));
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    assert!(
        out.join("runs.csv").is_file(),
        "the earlier result is untouched"
    );
    // Without the foreign file, --force redoes the run.
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    let o = run(&["--force"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
