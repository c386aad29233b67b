//! Records the git commit the binary is built from, for `toposafe --version`
//! (`TOPOSAFE_GIT_COMMIT`: 12 hex digits, or "unknown commit" outside a git checkout).

use std::path::Path;
use std::process::Command;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let git = root.join(".git");
    // Rebuild when HEAD moves: HEAD itself (a checkout), the branch it names, packed refs.
    println!("cargo:rerun-if-changed={}", git.join("HEAD").display());
    println!(
        "cargo:rerun-if-changed={}",
        git.join("packed-refs").display()
    );
    let head = std::fs::read_to_string(git.join("HEAD")).unwrap_or_default();
    if let Some(r) = head.trim().strip_prefix("ref: ") {
        println!("cargo:rerun-if-changed={}", git.join(r).display());
    }
    let commit = Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .current_dir(&root)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| format!("commit {}", s.trim()))
        .unwrap_or_else(|| "unknown commit".into());
    println!("cargo:rustc-env=TOPOSAFE_GIT_COMMIT={commit}");
}
