//! Requests the machine cannot hold are refused before allocating (reliability issue): on bd16ed5
//! `--steps 4294967295`, `--runs 4294967295` and `number: 4294967295` aborted the process (exit 134,
//! no `error:` line). Now each is exit 2 with one line giving the memory estimate, and nothing is
//! written. Expected values: the exit code and message shape (the estimate itself is
//! `pipeline::limits::sweep_bytes`, documented there).

mod common;
use common::assert_bad_input;
use std::process::Command;

fn simulate(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .arg("simulate")
        .args(args)
        .args(["--quiet", "--out"])
        .arg(dir.join("out"))
        .output()
        .unwrap()
}

#[test]
fn huge_sweeps_are_refused_with_an_estimate() {
    let dir = testkit::temp_dir("limits");
    let o = simulate(
        &dir,
        &[
            "--preset",
            "collision",
            "--runs",
            "1",
            "--steps",
            "4294967295",
            "--threads",
            "1",
        ],
    );
    assert_bad_input(&o, &["GiB of memory"], &dir.join("out"));
    let o = simulate(
        &dir,
        &[
            "--preset",
            "collision",
            "--runs",
            "4294967295",
            "--steps",
            "5",
        ],
    );
    assert_bad_input(&o, &["GiB of memory"], &dir.join("out"));
    let cfg = dir.join("many.yaml");
    let yaml = navsim::config::COLLISION_YAML.replacen("number: 20", "number: 4294967295", 1);
    assert_ne!(yaml, navsim::config::COLLISION_YAML);
    std::fs::write(&cfg, yaml).unwrap();
    let o = simulate(
        &dir,
        &[
            "--config",
            cfg.to_str().unwrap(),
            "--runs",
            "1",
            "--steps",
            "5",
        ],
    );
    assert_bad_input(&o, &["GiB of memory"], &dir.join("out"));
}

#[test]
fn absurd_thread_counts_are_refused() {
    let dir = testkit::temp_dir("limits-threads");
    let o = simulate(
        &dir,
        &[
            "--preset",
            "collision",
            "--runs",
            "1",
            "--steps",
            "5",
            "--threads",
            "100000",
        ],
    );
    assert_bad_input(&o, &["--threads 100000"], &dir.join("out"));
}
