//! The one rerun rule of the result commands (issue 15): the same request into a complete result
//! is a no-op with exit 0 that says so (`--threads`, `-q` and `--force` do not count), another
//! request (an option, an input file's bytes) is exit 2 naming the difference, and `--force`
//! replaces the result. Checked on `regions` and `features`; every result command goes through
//! the same `toposafe::rerun::write`.

mod common;

use common::{arg, toposafe};

use std::path::Path;
use std::process::Output;

fn ok(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn refused(o: &Output, what: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(what) && err.contains("--force"), "{err}");
}

#[test]
fn regions_rerun_is_a_noop_and_another_request_is_refused_naming_it() {
    let dir = testkit::temp_dir("rerun-regions");
    let runs = dir.join("runs");
    ok(&toposafe(&[
        "-q",
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "300",
        "--steps",
        "800",
        "--out",
        &arg(&runs),
    ]));
    let dataset = arg(&runs.join("runs.csv"));
    let out = dir.join("regions");
    let regions = |extra: &[&str]| {
        let mut a = vec![
            "regions",
            "--dataset",
            &dataset,
            "--label",
            "safe",
            "--epsilon",
            "0.2",
            "--delta",
            "0.01",
            "--out",
        ];
        let o = arg(&out);
        a.push(&o);
        a.extend_from_slice(extra);
        toposafe(&a)
    };
    ok(&regions(&[]));
    let snapshot = |d: &Path| -> Vec<(String, Vec<u8>)> {
        let mut v: Vec<_> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| {
                let p = e.unwrap().path();
                (
                    p.file_name().unwrap().to_string_lossy().into_owned(),
                    std::fs::read(&p).unwrap(),
                )
            })
            .collect();
        v.sort();
        v
    };
    let first = snapshot(&out);
    assert!(first.iter().any(|(n, _)| n == "request.json"));
    // The same request, with options that do not change the result: a no-op.
    let err = ok(&regions(&["-q"]));
    assert!(err.is_empty(), "{err}");
    let err = ok(&regions(&[]));
    assert!(
        err.contains("already holds this result") && err.contains("nothing to do"),
        "{err}"
    );
    assert_eq!(snapshot(&out), first);
    // Another option: refused, naming it; the result is kept.
    let o = toposafe(&[
        "regions",
        "--dataset",
        &dataset,
        "--label",
        "safe",
        "--epsilon",
        "0.25",
        "--delta",
        "0.01",
        "--out",
        &arg(&out),
    ]);
    refused(&o, "--epsilon 0.2");
    assert_eq!(snapshot(&out), first);
    // The input's bytes changed (another sweep written over it): refused, naming the file.
    ok(&toposafe(&[
        "-q",
        "simulate",
        "--preset",
        "collision",
        "--runs",
        "300",
        "--run-index",
        "7",
        "--steps",
        "800",
        "--force",
        "--out",
        &arg(&runs),
    ]));
    refused(&regions(&[]), "runs.csv changed since");
    assert_eq!(snapshot(&out), first);
    // --force replaces it.
    ok(&regions(&["--force"]));
    assert_ne!(snapshot(&out), first);
    ok(&regions(&[]));
}

#[test]
fn features_follows_the_same_rule() {
    let dir = testkit::temp_dir("rerun-features");
    let pos = dir.join("pos.csv");
    std::fs::write(&pos, "step,agent,x,y\n0,0,0,0\n0,1,1,0\n1,0,0,0\n1,1,2,0\n").unwrap();
    let out = dir.join("f");
    let run = |extra: &[&str]| {
        let (p, o) = (arg(&pos), arg(&out));
        let mut a = vec!["features", "--positions", &p, "--out", &o];
        a.extend_from_slice(extra);
        toposafe(&a)
    };
    ok(&run(&[]));
    let summary = std::fs::read(out.join("summary.json")).unwrap();
    assert!(ok(&run(&[])).contains("nothing to do"));
    refused(&run(&["--no-round"]), "its options were");
    std::fs::write(&pos, "step,agent,x,y\n0,0,0,0\n0,1,3,0\n").unwrap();
    refused(&run(&[]), "pos.csv changed since");
    assert_eq!(std::fs::read(out.join("summary.json")).unwrap(), summary);
    ok(&run(&["--force"]));
}

#[test]
fn reproduce_rerun_is_a_noop_and_other_runs_are_refused_naming_them() {
    let dir = testkit::temp_dir("rerun-reproduce");
    let out = arg(&dir.join("r"));
    let reproduce = |runs: &str| {
        toposafe(&[
            "reproduce",
            "--from-published",
            "--runs",
            runs,
            "--out",
            &out,
        ])
    };
    ok(&reproduce("300"));
    let report = std::fs::read(dir.join("r/report.html")).unwrap();
    assert!(ok(&reproduce("300")).contains("nothing to do"));
    assert_eq!(std::fs::read(dir.join("r/report.html")).unwrap(), report);
    refused(&reproduce("200"), "runs 300");
    assert_eq!(std::fs::read(dir.join("r/report.html")).unwrap(), report);
}
