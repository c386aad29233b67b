//! `reproduce` killed with SIGKILL part way through its simulations, then rerun with the same
//! command, resumes from its staging folder (`.<out>.staging`, see `pipeline::outdir`) and gives
//! the same report tables, byte for byte, as an uninterrupted run. Expected values: the
//! uninterrupted run of the same binary (the property under test is "interruption changes
//! nothing"; the tables' agreement with the paper is checked by `reproduce_published.rs`).

mod common;
use common::wait_for_every;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

const ARGS: [&str; 5] = ["reproduce", "--runs", "200", "--threads", "2"];

fn run_to_end(out: &Path) -> String {
    let o = testkit::run_ok(
        Command::new(env!("CARGO_BIN_EXE_toposafe"))
            .args(ARGS)
            .arg("--out")
            .arg(out),
    );
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn tables(out: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(out.join("tables"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| !p.to_string_lossy().contains("timing"))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn killed_then_rerun_gives_the_uninterrupted_tables() {
    let dir = testkit::temp_dir("reproduce-resume");
    let whole = dir.join("whole");
    run_to_end(&whole);

    let out = dir.join("resumed");
    let staging = dir.join(".resumed.staging");
    let mut child = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(ARGS)
        .arg("--out")
        .arg(&out)
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    // Kill once the first chunk of the collision runs is stored with its checksum (or the
    // deadlock runs started), so that the rerun has verified work to resume from.
    let progress = || {
        let chunks = staging.join("data/collision/chunks");
        std::fs::read_dir(&chunks).is_ok_and(|d| {
            d.flatten()
                .any(|e| e.file_name().to_string_lossy().ends_with(".sha256"))
        }) || staging.join("data/deadlock").exists()
    };
    wait_for_every(&mut child, "progress", Duration::from_millis(20), progress);
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    assert!(!out.exists(), "no output folder after the kill");
    assert!(
        staging.join("staging.json").is_file(),
        "the staging folder is kept"
    );

    let err = run_to_end(&out);
    assert!(err.contains("resuming"), "{err}");
    // The simulations continue from their verified chunks (killed during the collision runs; a
    // chunk caught mid-write fails its checksum and is redone) or reuse the complete, verified
    // collision runs (killed later), instead of starting over.
    assert!(
        err.lines().any(|l| (l.starts_with("resuming: ")
            && l.ends_with(" of 200 runs already done"))
            || l.ends_with("collision/runs.csv: complete and verified; reused")
            || l.ends_with("its checksum does not match (an interrupted write or an edit); its runs are simulated again")),
        "{err}"
    );
    assert!(!staging.exists(), "the staging folder became the output");
    let (a, b) = (tables(&whole), tables(&out));
    assert!(!a.is_empty());
    assert_eq!(
        a.iter().map(|t| &t.0).collect::<Vec<_>>(),
        b.iter().map(|t| &t.0).collect::<Vec<_>>()
    );
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        assert!(x == y, "tables/{name} differs after the interruption");
    }
}
