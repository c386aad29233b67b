//! Test support shared by every crate's tests: paths to the vendored `reference/` data and the cached Python
//! venvs that hold the reference peers (gudhi, scikit-learn, navground, skope-rules, anchor-exp).
//!
//! The venvs are created on first use by `scripts/pyenv.sh NAME` (pinned requirements in
//! `scripts/requirements-NAME.txt`) under `target/pyenv/NAME` and reused afterwards. They are never a
//! runtime dependency of toposafe: only tests and bench scripts call them.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The workspace root (the folder holding the top-level `Cargo.toml`). Taken from the run-time
/// `CARGO_MANIFEST_DIR` (cargo sets it to `crates/<crate>` when it runs a test), so a build of this
/// crate reused from another checkout still points at the checkout under test.
pub fn workspace_root() -> PathBuf {
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")));
    manifest
        .ancestors()
        .nth(2)
        .expect("crates live in crates/<name>")
        .to_path_buf()
}

/// The vendored reference data: `reference/` at the workspace root (override with
/// `TOPOSAFE_REFERENCE`). Everything in it ships with the repository; `reference/README.md` gives
/// each file's provenance and licence situation.
pub fn reference_dir() -> PathBuf {
    if let Ok(dir) = std::env::var("TOPOSAFE_REFERENCE") {
        return PathBuf::from(dir);
    }
    workspace_root().join("reference")
}

/// `reference/<rel>`.
pub fn reference(rel: &str) -> PathBuf {
    reference_dir().join(rel)
}

/// Path of the Python interpreter of venv `name`, creating the venv (once, under a file lock) if
/// needed. Panics with the script's output (see [`run_ok`]) if the venv cannot be made: a test that
/// needs a peer must fail loudly, never skip silently.
pub fn python(name: &str) -> PathBuf {
    let root = workspace_root();
    let py = root
        .join("target")
        .join("pyenv")
        .join(name)
        .join("bin")
        .join("python");
    let ready = root.join("target").join("pyenv").join(name).join(".ready");
    if ready.exists() && py.exists() {
        return py;
    }
    run_ok(
        Command::new("bash")
            .arg(root.join("scripts").join("pyenv.sh"))
            .arg(name),
    );
    py
}

/// Runs `script` (a path relative to the workspace root) with venv `name`'s Python and the given
/// arguments; returns stdout. Panics as [`run_ok`] on failure.
pub fn run_python(name: &str, script: &str, args: &[&str]) -> String {
    let out = run_ok(
        Command::new(python(name))
            .arg(workspace_root().join(script))
            .args(args),
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// Runs `cmd` to the end and returns its output. Panics unless it exits successfully, showing the
/// command, its exit status, stdout and stderr.
///
/// ```
/// use std::process::Command;
/// let out = testkit::run_ok(Command::new("sh").args(["-c", "echo hi"]));
/// assert_eq!(out.stdout, b"hi\n");
/// ```
pub fn run_ok(cmd: &mut Command) -> Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// A fresh temporary directory under `target/test-tmp` (kept for inspection, unique per call).
pub fn temp_dir(tag: &str) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = workspace_root()
        .join("target")
        .join("test-tmp")
        .join(format!(
            "{tag}-{}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create temp dir");
    dir
}
