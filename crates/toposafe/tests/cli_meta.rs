//! The CLI's own surface: `--version` names the commit the binary was built from (checked
//! against `git rev-parse` of the checkout), `completions` writes a script for each shell that
//! names every subcommand, `man` writes a roff page.

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_toposafe");
const SUBCOMMANDS: [&str; 10] = [
    "entropy",
    "features",
    "simulate",
    "merge",
    "regions",
    "rules",
    "monitor",
    "reproduce",
    "completions",
    "man",
];

fn stdout(args: &[&str]) -> String {
    let out = Command::new(BIN).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn version_names_the_git_commit() {
    let v = stdout(&["--version"]);
    let git = Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()
        .filter(|o| o.status.success());
    match git {
        Some(o) => {
            let commit = String::from_utf8(o.stdout).unwrap();
            assert_eq!(
                v.trim(),
                format!(
                    "toposafe {} (commit {})",
                    env!("CARGO_PKG_VERSION"),
                    commit.trim()
                )
            );
        }
        // A source tree without git (a tarball): said so, not a made-up commit.
        None => assert!(v.contains("(unknown commit)"), "{v}"),
    }
}

#[test]
fn completions_and_man_page() {
    for (shell, marker) in [
        ("bash", "_toposafe()"),
        ("zsh", "#compdef toposafe"),
        ("fish", "complete -c toposafe"),
    ] {
        let script = stdout(&["completions", shell]);
        assert!(script.contains(marker), "{shell}");
        for sub in SUBCOMMANDS {
            assert!(script.contains(sub), "{shell}: {sub}");
        }
    }
    let man = stdout(&["man"]);
    assert!(man.contains(".TH toposafe 1"));
    for sub in SUBCOMMANDS {
        assert!(man.contains(sub), "man: {sub}");
    }
    let bad = Command::new(BIN)
        .args(["completions", "tcsh"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
}

/// Without a terminal (a Slurm log) progress is plain lines: the start, every 10 %, the end;
/// `-q` leaves stderr empty on success; the result is the same either way.
#[test]
fn progress_lines_in_a_log_and_quiet() {
    let dir = testkit::temp_dir("cli-progress");
    let run = |flag: Option<&str>, out: &str| {
        let mut c = Command::new(BIN);
        c.args([
            "simulate",
            "--preset",
            "collision",
            "--runs",
            "200",
            "--steps",
            "20",
        ]);
        if let Some(f) = flag {
            c.arg(f);
        }
        c.arg("--out").arg(dir.join(out));
        let o = c.output().unwrap();
        assert!(o.status.success());
        String::from_utf8(o.stderr).unwrap()
    };
    let log = run(None, "a");
    let lines: Vec<&str> = log.lines().collect();
    assert_eq!(lines[0], "simulate: started (200 to do)", "{log}");
    // A line at each 10 %: 20/200, 40/200, ... (the runs are fast: no 30 s line).
    for k in 1..10 {
        let want = format!("simulate: {}/200 ({} %), ", 20 * k, 10 * k);
        assert!(lines.iter().any(|l| l.starts_with(&want)), "{want}: {log}");
    }
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("simulate: done, 200/200 in ")),
        "{log}"
    );
    assert!(log.contains("simulate: shard 1/1 seeds 0..200"), "{log}");
    assert_eq!(run(Some("-q"), "b"), "");
    assert_eq!(
        std::fs::read(dir.join("a/runs.csv")).unwrap(),
        std::fs::read(dir.join("b/runs.csv")).unwrap()
    );
}
