//! `simulate --out DIR` never loses a result and never shares its folder (reliability issue):
//! `--force` on an existing DIR builds the new run in the staging folder `.DIR.staging` beside it
//! and swaps it in only when complete, so a SIGKILL leaves DIR byte for byte as it was, and the
//! same `--force` command resumes the staging folder; two processes on one `--out` are refused
//! ("in use by pid N", the lock `.DIR.lock` beside it; a dead holder's lock is taken over); a
//! staging folder is removed only when it holds no manifest and its lock is free; an `--out` under
//! a regular file is exit 2 naming the path, before any simulation. Expected values: the same
//! binary's uninterrupted run into a fresh folder (the property is "an interruption changes
//! nothing"; the rows themselves are checked against the paper in simulate_cli.rs), and the
//! hand-made fixtures' own bytes.

mod common;
use common::{stored_chunks, wait_for};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_toposafe");

/// A sweep long enough to be interrupted after its first 64-run chunk (a few seconds on one
/// thread), short enough for the test to take seconds.
const LONG: [&str; 10] = [
    "simulate",
    "--preset",
    "collision",
    "--runs",
    "150",
    "--steps",
    "500",
    "--threads",
    "1",
    "--quiet",
];

const SMALL: [&str; 7] = [
    "simulate",
    "--preset",
    "collision",
    "--runs",
    "4",
    "--steps",
    "20",
];

fn cmd(args: &[&str], extra: &[&str], out: &Path) -> Command {
    let mut c = Command::new(BIN);
    c.args(args).args(extra).arg("--out").arg(out);
    c
}

fn run(args: &[&str], extra: &[&str], out: &Path) -> Output {
    cmd(args, extra, out).output().expect("run toposafe")
}

fn ok(args: &[&str], extra: &[&str], out: &Path) -> Output {
    let o = run(args, extra, out);
    assert!(
        o.status.success(),
        "{args:?} {extra:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Every file under `dir` (relative path -> bytes).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, into: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, into);
            } else {
                into.insert(
                    p.strip_prefix(root).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    let mut m = BTreeMap::new();
    walk(dir, dir, &mut m);
    m
}

/// Panics naming the files that differ between two snapshots (not their bytes).
fn assert_same(a: &BTreeMap<PathBuf, Vec<u8>>, b: &BTreeMap<PathBuf, Vec<u8>>, what: &str) {
    let names = |m: &BTreeMap<PathBuf, Vec<u8>>| m.keys().cloned().collect::<Vec<_>>();
    assert_eq!(names(a), names(b), "{what}: other files");
    for (name, bytes) in a {
        assert!(b[name] == *bytes, "{what}: {} differs", name.display());
    }
}

fn kill(mut child: Child) {
    child.kill().unwrap(); // SIGKILL on unix
    child.wait().unwrap();
}

#[test]
fn force_killed_keeps_the_old_run_and_resumes_from_staging() {
    let dir = testkit::temp_dir("out-force-kill");
    let fresh = dir.join("fresh");
    ok(&LONG, &[], &fresh);

    let out = dir.join("runs");
    ok(&SMALL, &["--quiet"], &out);
    let before = snapshot(&out);
    assert!(before.contains_key(Path::new("runs.csv")));

    let staging = dir.join(".runs.staging");
    let mut child = cmd(&LONG, &["--force"], &out)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // Killed once its first chunk is stored (in the staging folder; a run that replaced DIR in
    // place would store it in DIR itself).
    wait_for(&mut child, "a chunk was stored", || {
        stored_chunks(&staging) + stored_chunks(&out) > 0
    });
    kill(child);
    assert_same(
        &snapshot(&out),
        &before,
        "the old run directory is untouched by the interrupted --force",
    );
    assert!(stored_chunks(&staging) > 0, "the staging folder is kept");

    let o = ok(&LONG, &["--force"], &out);
    assert!(
        stderr(&o).contains("already done"),
        "the rerun resumed the staging folder: {}",
        stderr(&o)
    );
    assert!(!staging.exists(), "the staging folder became DIR");
    assert_same(
        &snapshot(&out),
        &snapshot(&fresh),
        "the resumed --force run vs an uninterrupted run into a fresh folder",
    );
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names.iter().all(|n| !n.starts_with('.')),
        "nothing hidden left beside DIR: {names:?}"
    );
}

#[test]
fn a_second_process_on_the_same_out_is_refused() {
    let dir = testkit::temp_dir("out-lock");
    let out = dir.join("runs");
    let child = cmd(&LONG, &[], &out).stderr(Stdio::null()).spawn().unwrap();
    let pid = child.id();
    let mut child = child;
    wait_for(&mut child, "its manifest was written", || {
        out.join("manifest.json").is_file()
    });
    for extra in [&[][..], &["--force"][..]] {
        let o = run(&LONG, extra, &out);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {e}");
        assert!(
            e.contains(&format!("in use by pid {pid}")),
            "{extra:?}: {e}"
        );
        assert!(e.contains(out.to_str().unwrap()), "{e}");
        assert_eq!(e.trim().lines().count(), 1, "one line: {e}");
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the first run is still running"
    );
    kill(child);
    assert!(!dir.join(".runs.staging").exists(), "no staging was made");

    // The dead holder's lock is taken over: the same command resumes and completes.
    ok(&LONG, &[], &out);
    assert!(out.join("runs.csv").is_file());
    assert!(!dir.join(".runs.lock").exists(), "the lock is released");

    // A lock file naming a pid that does not exist is stale too.
    let other = dir.join("other");
    std::fs::write(dir.join(".other.lock"), "4194999").unwrap();
    ok(&SMALL, &["--quiet"], &other);
    assert!(!dir.join(".other.lock").exists());
}

#[test]
fn stale_staging_folders_are_removed_only_without_a_manifest() {
    let dir = testkit::temp_dir("out-stale");
    let out = dir.join("runs");
    ok(&SMALL, &["--quiet"], &out);
    let before = snapshot(&out);

    // A staging folder without a manifest (no request recorded: nothing to resume) is removed.
    let staging = dir.join(".runs.staging");
    std::fs::create_dir_all(staging.join("chunks")).unwrap();
    std::fs::write(staging.join("chunks/junk.csv"), "x").unwrap();
    ok(&SMALL, &["--quiet", "--force"], &out);
    assert!(
        !staging.exists(),
        "a staging folder without a manifest is cleared"
    );
    assert_same(&snapshot(&out), &before, "same request, same result");

    // One holding another request's interrupted work is kept, and the --force refused, naming it.
    std::fs::create_dir_all(staging.join("chunks")).unwrap();
    std::fs::write(staging.join("staging.json"), "another request").unwrap();
    std::fs::write(staging.join("chunks/00000000000000000000.csv"), "0,1\n").unwrap();
    let kept = snapshot(&staging);
    let o = run(&SMALL, &["--quiet", "--force"], &out);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains(staging.to_str().unwrap()), "{e}");
    assert_same(&snapshot(&staging), &kept, "its work is kept");
    assert_same(&snapshot(&out), &before, "DIR is untouched");
}

#[test]
fn an_out_under_a_regular_file_is_bad_input() {
    let dir = testkit::temp_dir("out-bad-path");
    let file = dir.join("somefile");
    std::fs::write(&file, "mine").unwrap();
    let bad = file.join("sub");
    for extra in [&[][..], &["--force"][..]] {
        let t0 = Instant::now();
        let o = run(
            &[
                "simulate",
                "--preset",
                "collision",
                "--runs",
                "100000",
                "--quiet",
            ],
            extra,
            &bad,
        );
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {e}");
        assert!(e.contains(file.to_str().unwrap()), "the path is named: {e}");
        assert_eq!(e.trim().lines().count(), 1, "one line: {e}");
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "refused before any simulation"
        );
    }
    // merge too, with valid shards.
    let shard = dir.join("shard");
    ok(&SMALL, &["--quiet"], &shard);
    let o = Command::new(BIN)
        .args(["merge", shard.to_str().unwrap(), "--out"])
        .arg(&bad)
        .output()
        .unwrap();
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains(file.to_str().unwrap()), "{e}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "mine");
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "nothing else written: {names:?}");
}
