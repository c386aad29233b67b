//! Helpers shared by the toposafe CLI test binaries (each one uses `mod common;`).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output};
use std::time::{Duration, Instant};

/// How many chunks of the run directory `dir` carry their checksum (`chunks/*.sha256`).
pub fn stored_chunks(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("chunks"))
        .map(|d| {
            d.filter(|e| {
                e.as_ref()
                    .unwrap()
                    .path()
                    .extension()
                    .is_some_and(|x| x == "sha256")
            })
            .count()
        })
        .unwrap_or(0)
}

/// Runs the built `toposafe` binary with `args` and captures its output.
pub fn toposafe(args: &[&str]) -> Output {
    toposafe_sub(&[], args)
}

/// Runs the built `toposafe` binary with `args`, asserting success (stderr in the message).
pub fn toposafe_ok(args: &[&str]) -> Output {
    let out = toposafe(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Runs `toposafe <sub…> <args…>` (e.g. `sub = ["rules", "skope"]`) and captures its output.
pub fn toposafe_sub(sub: &[&str], args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(sub)
        .args(args)
        .output()
        .expect("run toposafe")
}

/// `path` as a command-line argument.
pub fn arg(path: &Path) -> String {
    path.display().to_string()
}

/// `toposafe -q simulate --config CFG --runs N --steps S --semantics navground-0.7 --out OUT`,
/// asserting success; returns the runs.csv it wrote.
pub fn simulate_v07(cfg: &str, runs: &str, steps: &str, out: &Path) -> String {
    toposafe_ok(&[
        "-q",
        "simulate",
        "--config",
        cfg,
        "--runs",
        runs,
        "--steps",
        steps,
        "--semantics",
        "navground-0.7",
        "--out",
        &arg(out),
    ]);
    read(&out.join("runs.csv"))
}

/// Writes `bytes` to `dir/name` and returns that path.
pub fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// The path of `reference/paper-data/<rel>` as a string argument.
pub fn paper(rel: &str) -> String {
    testkit::reference(&format!("paper-data/{rel}"))
        .display()
        .to_string()
}

/// The text of `path`, panicking with the path on failure.
pub fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Bad input without the output check: exit code 2 and stderr one `error: ` line naming every
/// one of `needles`.
pub fn assert_one_line_error(o: &Output, needles: &[&str]) {
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "exit 2 expected; stderr: {e}");
    assert!(e.starts_with("error: "), "an `error: ` line: {e}");
    for n in needles {
        assert!(e.contains(n), "stderr names {n:?}: {e}");
    }
    assert_eq!(e.lines().count(), 1, "one line: {e}");
}

/// Bad input: exit code 2, stderr one `error: ` line naming every one of `needles`, and no
/// `--out` folder `out` written.
pub fn assert_bad_input(o: &Output, needles: &[&str], out: &Path) {
    assert_one_line_error(o, needles);
    assert!(
        !out.exists(),
        "no output on bad input: {} exists",
        out.display()
    );
}

/// Waits until `ready` holds while `child` runs (panics if it ends first or after 120 s).
pub fn wait_for(child: &mut Child, what: &str, ready: impl Fn() -> bool) {
    wait_for_every(child, what, Duration::from_millis(5), ready);
}

/// [`wait_for`], checking `ready` every `every` (a test that kills the child as soon as `ready`
/// holds depends on this interval for how far the child got).
pub fn wait_for_every(child: &mut Child, what: &str, every: Duration, ready: impl Fn() -> bool) {
    let t0 = Instant::now();
    while !ready() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before {what}"
        );
        assert!(
            t0.elapsed() < Duration::from_secs(120),
            "no {what} in 120 s"
        );
        std::thread::sleep(every);
    }
}

/// No `*partial*` staging folder is left in `dir` (beside an output); `what` labels the failure.
pub fn assert_no_staging_left(dir: &Path, what: &str) {
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("partial"))
        .collect();
    assert!(leftovers.is_empty(), "{what}: staging left: {leftovers:?}");
}
