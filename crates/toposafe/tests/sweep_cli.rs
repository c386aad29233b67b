//! Sweeps that survive crashes and clusters (issue 7): SIGKILL + resume, the scheduler entrypoint
//! with Slurm's and Kubernetes' index variables, and the deployment files' syntax.
//!
//! The reference in every comparison is an uninterrupted, unsharded `toposafe simulate` of the same
//! seeds (whose rows are themselves checked against the paper's dataset in simulate_cli.rs).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;
use testkit::run_ok;

const BIN: &str = env!("CARGO_BIN_EXE_toposafe");

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// A small sweep: enough runs for several 64-run chunks, short runs so the test stays quick.
const SWEEP: [&str; 9] = [
    "simulate",
    "--preset",
    "deadlock",
    "--runs",
    "400",
    "--steps",
    "300",
    "--quiet",
    "--threads",
];

fn simulate(out: &Path, extra: &[&str]) -> Command {
    let mut cmd = Command::new(BIN);
    cmd.args(SWEEP).arg("1").args(extra).arg("--out").arg(out);
    cmd
}

fn reference(dir: &Path) -> PathBuf {
    let whole = dir.join("whole");
    run_ok(&mut simulate(&whole, &[]));
    whole
}

fn read(path: PathBuf) -> Vec<u8> {
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Killed with SIGKILL at several moments — once early (maybe before any chunk), then at moments
/// drawn from a seeded generator after the first chunks were stored — a rerun of the same command
/// into the same directory completes it, and the result is identical to an uninterrupted run,
/// every run exactly once. A rerun after a kill that followed a stored chunk must resume.
#[test]
fn sigkill_then_rerun_resumes_to_the_uninterrupted_result() {
    let dir = testkit::temp_dir("sweep-kill");
    let whole = reference(&dir);
    let expected = read(whole.join("runs.csv"));
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15; // xorshift64: reproducible "random" moments
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let plans: Vec<(usize, u64)> = vec![(0, 150), (1, next() % 400), (3, next() % 400)];
    let mut resumed_runs = 0;
    for (k, (chunks_first, extra_ms)) in plans.into_iter().enumerate() {
        let out = dir.join(format!("killed-{k}"));
        let mut child = simulate(&out, &[])
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn simulate");
        let chunk_dir = out.join("chunks");
        let count = || {
            std::fs::read_dir(&chunk_dir)
                .map(|d| d.count())
                .unwrap_or(0)
        };
        while count() < chunks_first && child.try_wait().unwrap().is_none() {
            std::thread::sleep(Duration::from_millis(5));
        }
        std::thread::sleep(Duration::from_millis(extra_ms));
        let finished_early = child.try_wait().unwrap().is_some();
        let _ = child.kill(); // SIGKILL on unix
        let _ = child.wait();
        if finished_early {
            continue;
        }
        assert!(
            !out.join("runs.csv").exists(),
            "a killed run left a runs.csv that looks complete"
        );
        let rerun = run_ok(&mut simulate(&out, &[]));
        let resumed = String::from_utf8_lossy(&rerun.stderr).contains("already done");
        resumed_runs += usize::from(resumed);
        assert!(
            resumed || chunks_first == 0,
            "kill {k} followed a stored chunk, but the rerun did not resume"
        );
        assert_eq!(
            read(out.join("runs.csv")),
            expected,
            "rerun after kill {k} differs from the uninterrupted run"
        );
    }
    assert!(
        resumed_runs > 0,
        "no kill interrupted the sweep after a stored chunk"
    );
}

/// A directory holding another sweep is refused, naming the difference; nothing in it changes.
#[test]
fn rerun_with_a_different_config_is_refused() {
    let dir = testkit::temp_dir("sweep-other");
    let out = dir.join("run");
    let mut child = simulate(&out, &[]).stderr(Stdio::null()).spawn().unwrap();
    std::thread::sleep(Duration::from_millis(300));
    let _ = child.kill();
    let _ = child.wait();
    let before = read(out.join("manifest.json"));
    let other = Command::new(BIN)
        .args([
            "simulate",
            "--preset",
            "collision",
            "--runs",
            "400",
            "--steps",
            "300",
        ])
        .args(["--quiet", "--out", p(&out)])
        .output()
        .unwrap();
    assert_eq!(other.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&other.stderr);
    assert!(
        msg.contains("different run") && msg.contains("config"),
        "{msg}"
    );
    assert_eq!(read(out.join("manifest.json")), before);
}

fn entrypoint() -> PathBuf {
    testkit::workspace_root().join("deploy/entrypoint.sh")
}

/// The deployments' shared entrypoint maps each scheduler's index variables to `--shard I/K`; the
/// shards it writes merge (through the same entrypoint) to the unsharded runs.csv, byte for byte,
/// and to a Parquet file equal in content.
#[test]
fn entrypoint_shards_from_scheduler_variables_merge_to_the_unsharded_run() {
    let dir = testkit::temp_dir("sweep-entrypoint");
    let whole = reference(&dir);
    type Task = Vec<(&'static str, String)>;
    let schedulers: [(&str, Vec<Task>); 2] = [
        // Slurm job array submitted as --array=1-3
        (
            "slurm",
            (1..=3)
                .map(|i| {
                    vec![
                        ("SLURM_ARRAY_TASK_ID", i.to_string()),
                        ("SLURM_ARRAY_TASK_COUNT", "3".to_string()),
                    ]
                })
                .collect(),
        ),
        // Kubernetes Indexed Job with completions: 4
        (
            "k8s",
            (0..4)
                .map(|i| {
                    vec![
                        ("JOB_COMPLETION_INDEX", i.to_string()),
                        ("SHARD_COUNT", "4".to_string()),
                    ]
                })
                .collect(),
        ),
    ];
    for (name, tasks) in schedulers {
        let root = dir.join(name);
        for env in tasks {
            let mut cmd = Command::new("bash");
            cmd.arg(entrypoint())
                .args(["shard", p(&root)])
                .args(&SWEEP[1..])
                .arg("1")
                .env("TOPOSAFE", BIN)
                .env_remove("SLURM_ARRAY_TASK_ID")
                .env_remove("JOB_COMPLETION_INDEX")
                .env_remove("SHARD_INDEX");
            for (k, v) in env {
                cmd.env(k, v);
            }
            run_ok(&mut cmd);
        }
        run_ok(
            Command::new("bash")
                .arg(entrypoint())
                .args(["merge", p(&root)])
                .env("TOPOSAFE", BIN),
        );
        let merged = root.join("merged");
        assert_eq!(
            read(merged.join("runs.csv")),
            read(whole.join("runs.csv")),
            "{name}: merged runs.csv differs from the unsharded run"
        );
        assert_eq!(
            parquet_rows(&merged.join("runs.parquet")),
            parquet_rows(&whole.join("runs.parquet")),
            "{name}: merged Parquet differs in content"
        );
    }
}

/// Every column of a Parquet file as text (schema + values), to compare content, not bytes.
fn parquet_rows(path: &Path) -> Vec<String> {
    use parquet::file::reader::{FileReader, SerializedFileReader};
    let file = std::fs::File::open(path).unwrap();
    let reader = SerializedFileReader::new(file).unwrap();
    let mut rows = vec![format!("{:?}", reader.metadata().file_metadata().schema())];
    for row in reader.get_row_iter(None).unwrap() {
        rows.push(row.unwrap().to_string());
    }
    rows
}

/// An index outside 1..K and a missing count are refused by the entrypoint with exit 2.
#[test]
fn entrypoint_rejects_bad_indices() {
    for env in [
        vec![("SHARD_INDEX", "5"), ("SHARD_COUNT", "4")],
        vec![("SLURM_ARRAY_TASK_ID", "2")],
        vec![],
    ] {
        let mut cmd = Command::new("bash");
        cmd.arg(entrypoint())
            .args(["shard", "/nonexistent/x"])
            .env("TOPOSAFE", BIN)
            .env_remove("SLURM_ARRAY_TASK_ID")
            .env_remove("SLURM_ARRAY_TASK_COUNT")
            .env_remove("JOB_COMPLETION_INDEX")
            .env_remove("SHARD_INDEX")
            .env_remove("SHARD_COUNT");
        for (k, v) in &env {
            cmd.env(k, v);
        }
        let out = cmd.output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{env:?}");
    }
}

/// The deployment files parse: shell scripts with `bash -n`, Kubernetes manifests as YAML with the
/// fields the Indexed Job needs, and SHARD_COUNT equal to `completions`.
#[test]
fn deployment_files_are_well_formed() {
    let root = testkit::workspace_root().join("deploy");
    for script in ["entrypoint.sh", "slurm/sweep.sbatch", "slurm/merge.sbatch"] {
        run_ok(Command::new("bash").arg("-n").arg(root.join(script)));
    }
    let job: serde_json::Value =
        serde_saphyr::from_str(&std::fs::read_to_string(root.join("k8s/sweep-job.yaml")).unwrap())
            .expect("sweep-job.yaml is YAML");
    assert_eq!(job["kind"], "Job");
    assert_eq!(job["spec"]["completionMode"], "Indexed");
    let completions = job["spec"]["completions"].as_u64().unwrap();
    let env = &job["spec"]["template"]["spec"]["containers"][0]["env"];
    let count = env
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["name"] == "SHARD_COUNT")
        .expect("SHARD_COUNT set");
    assert_eq!(count["value"].as_str().unwrap(), completions.to_string());
    let merge: serde_json::Value =
        serde_saphyr::from_str(&std::fs::read_to_string(root.join("k8s/merge-job.yaml")).unwrap())
            .expect("merge-job.yaml is YAML");
    assert_eq!(
        merge["spec"]["template"]["spec"]["containers"][0]["args"][0],
        "merge"
    );
    let containerfile = std::fs::read_to_string(root.join("k8s/Containerfile")).unwrap();
    assert!(containerfile.contains("cargo build --release --locked -p toposafe"));
    assert!(containerfile.contains("ENTRYPOINT [\"/usr/local/bin/entrypoint.sh\"]"));
}

/// The rerun rule for a finished run directory (a requeued cluster job that had finished): the
/// same command again is a successful no-op that says so and touches nothing; an edited runs.csv
/// or a missing positions file of the complete run is exit 2 naming it; another request is exit
/// 2 naming the difference.
#[test]
fn rerunning_a_finished_run_is_a_verified_no_op() {
    let dir = testkit::temp_dir("sweep-rerun");
    let out = dir.join("run");
    let cmd = |extra: &[&str]| {
        let mut c = Command::new(BIN);
        c.args([
            "simulate",
            "--preset",
            "collision",
            "--runs",
            "70",
            "--steps",
            "40",
        ])
        .args(extra)
        .arg("--out")
        .arg(&out);
        c.output().unwrap()
    };
    let pos = ["--record-positions", "bin"];
    assert!(cmd(&pos).status.success());
    let csv = read(out.join("runs.csv"));
    let modified = std::fs::metadata(out.join("runs.csv"))
        .unwrap()
        .modified()
        .unwrap();
    let again = cmd(&pos);
    assert_eq!(again.status.code(), Some(0));
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(
        err.contains("already holds this complete run") && err.contains("nothing to do"),
        "{err}"
    );
    assert_eq!(read(out.join("runs.csv")), csv);
    assert_eq!(
        std::fs::metadata(out.join("runs.csv"))
            .unwrap()
            .modified()
            .unwrap(),
        modified
    );
    // Another request into the same directory: refused, naming the difference.
    let other = cmd(&["--record-positions", "csv"]);
    assert_eq!(other.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&other.stderr).contains("different run"));
    // A positions file of the complete run is gone.
    std::fs::remove_file(out.join("positions/run_69.bin")).unwrap();
    let gone = cmd(&pos);
    assert_eq!(gone.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&gone.stderr).contains("run_69.bin: missing"));
    // runs.csv edited after the run.
    let mut edited = csv.clone();
    edited.extend_from_slice(b"\n");
    std::fs::write(out.join("runs.csv"), edited).unwrap();
    let bad = cmd(&pos);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("does not match the checksum"), "{err}");
}
