//! The cluster deployment on a real Slurm (Debian's slurm-wlm + munge, a one-node cluster on
//! localhost started by `deploy/slurm/localhost.sh`): `deploy/slurm/sweep.sbatch` as an array
//! job of 4 shards and `deploy/slurm/merge.sbatch` after it. One shard is killed with `scancel`
//! once it has finished a chunk and requeued with `scontrol requeue`: it must resume (its log
//! says so, Slurm counts the restart) and the merged runs.csv must be byte-identical to one
//! local `toposafe simulate` of the same runs. Where the daemons cannot start the test says
//! "SKIPPED" with the reason (on stderr and in `target/slurm-test.status`, which `.ci/run`
//! prints); with `TOPOSAFE_REQUIRE_SLURM=1` it fails instead.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const RUNS: &str = "520"; // 4 shards of 130 runs: three 64-run chunks each (64 + 64 + 2)

struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new("bash")
            .arg(testkit::workspace_root().join("deploy/slurm/localhost.sh"))
            .arg("stop")
            .arg(&self.dir)
            .output();
    }
}

impl Cluster {
    fn cmd(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    fn run(&self, program: &str, args: &[&str]) -> String {
        let out = testkit::run_ok(self.cmd(program).args(args));
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    }

    /// `JobState=` of every task of `job` (`scontrol show job -o`).
    fn states(&self, job: &str) -> Vec<String> {
        self.run("scontrol", &["show", "job", "-o", job])
            .lines()
            .filter_map(|l| {
                l.split_whitespace()
                    .find_map(|kv| kv.strip_prefix("JobState="))
                    .map(str::to_string)
            })
            .collect()
    }

    fn wait_done(&self, job: &str, timeout: Duration) {
        let t = Instant::now();
        loop {
            let s = self.states(job);
            if !s.is_empty() && s.iter().all(|s| s == "COMPLETED") {
                return;
            }
            let failed = s.iter().any(|s| {
                ![
                    "PENDING",
                    "RUNNING",
                    "COMPLETING",
                    "COMPLETED",
                    "CONFIGURING",
                    "REQUEUED",
                ]
                .contains(&s.as_str())
            });
            assert!(!failed, "job {job}: {s:?}");
            assert!(
                t.elapsed() < timeout,
                "job {job} not done in {timeout:?}: {s:?}"
            );
            std::thread::sleep(Duration::from_millis(200));
        }
    }
}

fn start(dir: &Path) -> Result<Cluster, String> {
    let out: Output = Command::new("bash")
        .arg(testkit::workspace_root().join("deploy/slurm/localhost.sh"))
        .arg("start")
        .arg(dir)
        .output()
        .map_err(|e| e.to_string())?;
    let cluster = Cluster {
        dir: dir.to_path_buf(),
        conf: dir.join("slurm.conf"),
    };
    if out.status.success() {
        Ok(cluster)
    } else {
        Err(String::from_utf8_lossy(&out.stderr).trim().to_string())
    }
}

#[test]
fn sweep_array_killed_shard_requeued_and_merge_on_a_real_slurm_cluster() {
    let dir = testkit::temp_dir("slurm");
    let cluster = match start(&dir.join("cluster")) {
        Ok(c) => c,
        Err(why) if std::env::var_os("TOPOSAFE_REQUIRE_SLURM").is_none() => {
            let line = format!("SKIPPED slurm_cluster: the Slurm daemons cannot start here: {why}");
            eprintln!("{line}");
            let _ = std::fs::write(status_file(), line + "\n");
            return;
        }
        Err(why) => panic!("TOPOSAFE_REQUIRE_SLURM is set but Slurm cannot start: {why}"),
    };
    let root = testkit::workspace_root();
    let bin = env!("CARGO_BIN_EXE_toposafe");
    let out = dir.join("sweep");
    let sbatch = |args: &[&str]| -> String {
        let o = testkit::run_ok(
            cluster
                .cmd("sbatch")
                .current_dir(&dir)
                .env("TOPOSAFE", bin)
                .env("TOPOSAFE_HOME", &root)
                .args(args),
        );
        String::from_utf8_lossy(&o.stdout).trim().to_string()
    };
    let sweep_script = root.join("deploy/slurm/sweep.sbatch").display().to_string();
    let out_s = out.display().to_string();
    let job = sbatch(&[
        "--parsable",
        "--array=1-4",
        "--cpus-per-task=1",
        "--mem=200M",
        "--open-mode=append",
        "--output=sweep-%A_%a.out",
        &sweep_script,
        &out_s,
        "--preset",
        "collision",
        "--runs",
        RUNS,
    ]);
    // Kill shard 1 once it has finished a chunk, then requeue it.
    let shard1 = out.join("shard-00001");
    let t = Instant::now();
    while common::stored_chunks(&shard1) == 0 {
        assert!(
            t.elapsed() < Duration::from_secs(120),
            "shard 1 wrote no chunk"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let task1 = format!("{job}_1");
    cluster.run("scancel", &["--signal=KILL", "--full", &task1]);
    let t = Instant::now();
    loop {
        let s = cluster.states(&task1);
        if s.iter().any(|s| s != "RUNNING" && s != "COMPLETING") {
            break;
        }
        assert!(
            t.elapsed() < Duration::from_secs(60),
            "shard 1 not killed: {s:?}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let killed_state = cluster.states(&task1);
    assert!(
        killed_state
            .iter()
            .all(|s| s == "FAILED" || s == "CANCELLED"),
        "shard 1 after scancel --signal=KILL: {killed_state:?} (it finished before the kill?)"
    );
    cluster.run("scontrol", &["requeue", &task1]);
    // Slurm holds a requeued job back for a while (BeginTime); release it now.
    cluster.run(
        "scontrol",
        &["update", &format!("jobid={task1}"), "StartTime=now"],
    );
    cluster.wait_done(&job, Duration::from_secs(300));
    let merge_script = root.join("deploy/slurm/merge.sbatch").display().to_string();
    let merge = sbatch(&[
        "--parsable",
        // Per task: after a kill Slurm keeps the array's afterok "never satisfied", even once
        // the requeued task has completed.
        &format!("--dependency=afterok:{job}_1:{job}_2:{job}_3:{job}_4"),
        "--mem=200M",
        "--output=merge-%j.out",
        &merge_script,
        &out_s,
    ]);
    cluster.wait_done(&merge, Duration::from_secs(120));
    // Slurm counted the restart, and the requeued shard resumed from its chunks.
    let shown = cluster.run("scontrol", &["show", "job", "-o", &task1]);
    assert!(shown.contains("Restarts=1"), "{shown}");
    let log = std::fs::read_to_string(dir.join(format!("sweep-{job}_1.out"))).unwrap();
    assert!(
        log.contains("simulate: resuming") && log.contains(": 64 of 130 runs already done"),
        "{log}"
    );
    // The merged table is one local run's, byte for byte.
    let local = dir.join("local");
    testkit::run_ok(Command::new(bin).args([
        "-q",
        "simulate",
        "--preset",
        "collision",
        "--runs",
        RUNS,
        "--out",
        &local.display().to_string(),
    ]));
    let merged = std::fs::read(out.join("merged/runs.csv")).unwrap();
    assert_eq!(merged, std::fs::read(local.join("runs.csv")).unwrap());
    assert_eq!(merged.iter().filter(|&&b| b == b'\n').count(), 521);
    let _ = std::fs::write(
        status_file(),
        "ran slurm_cluster: 4-shard array, a killed and requeued shard resumed, merge identical to a local run\n",
    );
}

fn status_file() -> PathBuf {
    testkit::workspace_root().join("target/slurm-test.status")
}
