//! The Python package (crates/python) end to end: builds its wheel with maturin into the cached
//! venv `python` (scripts/requirements-python.txt), then runs its pytest suite
//! (crates/python/tests/python) and the example script, so that `cargo test --workspace` fails
//! when a Python test fails. The suite compares the package with this crate's CLI (passed as
//! `TOPOSAFE_CLI`) and with the peers (gudhi and scikit-learn in the same venv, skope-rules
//! 1.0.1 in the `xai` venv).
//!
//! The wheel is built with cargo's dev profile at opt-level 2, the settings of the test profile
//! this suite's own build used, so maturin reuses the compiled dependencies instead of building
//! them again (about 10 s instead of 4 minutes on 2 cores).

use std::path::Path;
use std::process::Command;

/// Builds the wheel and installs it into the venv (once per test binary; the lock keeps two
/// test processes from installing at the same time).
fn install_wheel(python: &Path, root: &Path) {
    let venv_bin = python.parent().unwrap();
    let wheels = root.join("target").join("python-wheels");
    let _ = std::fs::remove_dir_all(&wheels);
    testkit::run_ok(
        Command::new(venv_bin.join("maturin"))
            .current_dir(root.join("crates/python"))
            .args([
                "build",
                "--locked",
                "--profile",
                "dev",
                "--strip",
                "--quiet",
                "-o",
            ])
            .arg(&wheels)
            .env("CARGO_PROFILE_DEV_OPT_LEVEL", "2"),
    );
    let wheel = std::fs::read_dir(&wheels)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "whl"))
        .expect("maturin wrote a wheel");
    testkit::run_ok(
        Command::new(python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--no-deps",
                "--force-reinstall",
            ])
            .args(["--disable-pip-version-check"])
            .arg(&wheel),
    );
}

#[test]
fn pytest_suite_and_example() {
    let root = testkit::workspace_root();
    let python = testkit::python("python");
    let xai = testkit::python("xai");
    install_wheel(&python, &root);
    let tmp = testkit::temp_dir("pytest");
    let cli = env!("CARGO_BIN_EXE_toposafe");
    let envs = [
        ("TOPOSAFE_CLI", cli.to_string()),
        ("TOPOSAFE_XAI_PYTHON", xai.display().to_string()),
        ("TOPOSAFE_ROOT", root.display().to_string()),
        ("MPLBACKEND", "Agg".to_string()),
    ];
    let out = Command::new(&python)
        .current_dir(&tmp)
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider", "--basetemp"])
        .arg(tmp.join("basetemp"))
        .arg(root.join("crates/python/tests/python"))
        .envs(envs.iter().map(|(k, v)| (k, v)))
        .output()
        .expect("running pytest");
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}");
    assert!(
        out.status.success(),
        "pytest failed ({}):\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    testkit::run_ok(
        Command::new(&python)
            .current_dir(&tmp)
            .arg(root.join("examples/python/quickstart.py"))
            .arg(tmp.join("example"))
            .envs(envs.iter().map(|(k, v)| (k, v))),
    );
    assert!(tmp.join("example/region.png").is_file());
}
