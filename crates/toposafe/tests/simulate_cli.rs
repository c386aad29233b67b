//! `toposafe simulate` end to end: exact regeneration of the paper's published datasets
//! (reference/paper-data/repo_csv/*/dataset.csv, made by navground 0.2.2), the
//! navground 0.2.2 position fixture, determinism across thread counts and batches, positions
//! formats, and bad input (exit 2, key path in the message, no output directory).

mod common;
use common::{assert_no_staging_left, toposafe};
use std::path::{Path, PathBuf};
use std::process::Output;

fn ok(args: &[&str]) -> Output {
    let o = toposafe(args);
    assert!(
        o.status.success(),
        "toposafe {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Rows of a CSV file as (header, rows of f64).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_owned).collect();
    let rows = r
        .records()
        .map(|rec| {
            rec.unwrap()
                .iter()
                .map(|s| s.parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

/// Our rows for seeds [start, start+runs) must equal the paper's dataset rows (row i = seed i) in
/// every published column.
fn check_paper(preset: &str, dataset: &str, start: u32, runs: u32, deadlocks: bool) {
    let out = testkit::temp_dir("sim-paper").join("out");
    ok(&[
        "simulate",
        "--preset",
        preset,
        "--run-index",
        &start.to_string(),
        "--runs",
        &runs.to_string(),
        "--threads",
        "2",
        "--quiet",
        "--out",
        p(&out),
    ]);
    let (h, ours) = read_csv(&out.join("runs.csv"));
    let (rh, paper) = read_csv(&testkit::reference(&format!(
        "paper-data/repo_csv/{dataset}/dataset.csv"
    )));
    let mut pairs = vec![
        ("safety_margin", "SafetyMargin"),
        ("eta", "Eta"),
        ("tau", "Tau"),
        ("collisions", "NumberOfCollisions"),
        ("mean_entropy", "meanEntropy"),
        ("median_entropy", "medianEntropy"),
        ("std_entropy", "stdsEntropy"),
        ("iqr_entropy", "iqrsEntropy"),
    ];
    if deadlocks {
        pairs.push(("deadlocks", "NumberOfDeadlocks"));
    }
    assert_eq!(ours.len(), runs as usize);
    let mut bad = Vec::new();
    for row in &ours {
        let seed = row[col(&h, "seed")] as usize;
        for (a, b) in &pairs {
            let (x, y) = (row[col(&h, a)], paper[seed][col(&rh, b)]);
            if x.to_bits() != y.to_bits() {
                bad.push(format!("seed {seed} {a}: ours {x} paper {y}"));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} differences, first: {:?}",
        bad.len(),
        &bad[..bad.len().min(10)]
    );
}

#[test]
fn regenerates_paper_collision_dataset_rows() {
    check_paper("collision", "ExpTopologicalCollision", 0, 200, false);
}

#[test]
fn regenerates_paper_deadlock_dataset_rows() {
    check_paper("deadlock", "ExpTopologicalDeadlock", 9800, 200, true);
}

/// Positions of seed 2 (collision config) equal navground 0.2.2's fixture
/// (fixtures/collision_run2_positions.csv, float32 values written in full), and the compact
/// binary holds the same numbers as the CSV.
#[test]
fn positions_match_navground_fixture_in_both_formats() {
    let dir = testkit::temp_dir("sim-pos");
    let (csv_out, bin_out) = (dir.join("csv"), dir.join("bin"));
    ok(&[
        "simulate",
        "--preset",
        "collision",
        "--run-index",
        "2",
        "--runs",
        "1",
        "--record-positions",
        "csv",
        "--quiet",
        "--out",
        p(&csv_out),
    ]);
    ok(&[
        "simulate",
        "--preset",
        "collision",
        "--run-index",
        "2",
        "--runs",
        "1",
        "--record-positions",
        "bin",
        "--quiet",
        "--out",
        p(&bin_out),
    ]);
    let (_, ours) = read_csv(&csv_out.join("positions/run_2.csv"));
    let (_, fixture) = read_csv(&testkit::reference(
        "paper-data/fixtures/collision_run2_positions.csv",
    ));
    assert_eq!(ours.len(), 2000 * 20);
    assert_eq!(ours.len(), fixture.len());
    for (a, b) in ours.iter().zip(&fixture) {
        assert_eq!(a[0], b[0]);
        assert_eq!(a[1], b[1]);
        assert_eq!(
            (a[2] as f32).to_bits(),
            (b[2] as f32).to_bits(),
            "x at step {} agent {}",
            a[0],
            a[1]
        );
        assert_eq!(
            (a[3] as f32).to_bits(),
            (b[3] as f32).to_bits(),
            "y at step {} agent {}",
            a[0],
            a[1]
        );
        // shortest f32 repr round-trips
        assert_eq!(a[2] as f32 as f64, b[2]);
    }
    let mut f = std::fs::File::open(bin_out.join("positions/run_2.bin")).unwrap();
    let bin = navsim::positions::read_compact(&mut f).unwrap();
    assert_eq!((bin.agents, bin.steps()), (20, 2000));
    for (k, xy) in bin.xy.iter().enumerate() {
        assert_eq!(xy[0] as f64, fixture[k][2]);
        assert_eq!(xy[1] as f64, fixture[k][3]);
    }
}

fn runs_csv(dir: &Path) -> String {
    std::fs::read_to_string(dir.join("runs.csv")).unwrap()
}

/// Output is a pure function of the seeds: 1 vs 2 threads give identical bytes, and run i alone
/// equals run i inside a batch (expected values: the same binary's other invocation).
#[test]
fn deterministic_across_threads_and_batches() {
    let dir = testkit::temp_dir("sim-det");
    for sem in ["navground-0.2", "navground-0.7"] {
        let (a, b, c) = (
            dir.join(format!("a{sem}")),
            dir.join(format!("b{sem}")),
            dir.join(format!("c{sem}")),
        );
        let common = [
            "simulate",
            "--preset",
            "deadlock",
            "--steps",
            "300",
            "--semantics",
            sem,
            "--quiet",
        ];
        ok(&[
            &common[..],
            &[
                "--runs",
                "8",
                "--run-index",
                "40",
                "--threads",
                "1",
                "--out",
                p(&a),
            ],
        ]
        .concat());
        ok(&[
            &common[..],
            &[
                "--runs",
                "8",
                "--run-index",
                "40",
                "--threads",
                "2",
                "--out",
                p(&b),
            ],
        ]
        .concat());
        ok(&[
            &common[..],
            &[
                "--runs",
                "1",
                "--run-index",
                "45",
                "--threads",
                "1",
                "--out",
                p(&c),
            ],
        ]
        .concat());
        let (ta, tb, tc) = (runs_csv(&a), runs_csv(&b), runs_csv(&c));
        assert_eq!(ta, tb);
        let row45 = ta.lines().find(|l| l.starts_with("45,")).unwrap();
        assert_eq!(tc.lines().nth(1).unwrap(), row45);
        assert!(a.join("runs.parquet").exists());
    }
}

#[test]
fn refuses_non_empty_out_unless_forced() {
    let dir = testkit::temp_dir("sim-force");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("keep.txt"), "x").unwrap();
    let args = [
        "simulate",
        "--runs",
        "1",
        "--steps",
        "10",
        "--quiet",
        "--out",
        p(&out),
    ];
    let o = toposafe(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(out.join("keep.txt").exists());
    // --force replaces only a run directory's own files: a foreign file is named and kept
    // (reliability issue; force_safety.rs checks the rest of the rule).
    let o = toposafe(&[&args[..], &["--force"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("keep.txt"));
    assert!(out.join("keep.txt").exists());
    std::fs::remove_file(out.join("keep.txt")).unwrap();
    ok(&[&args[..], &["--force"]].concat());
    assert!(out.join("runs.csv").exists());
}

#[test]
fn warns_on_known_but_unused_keys() {
    let dir = testkit::temp_dir("sim-warn");
    let cfg = dir.join("c.yaml");
    let yaml = navsim::config::COLLISION_YAML.replacen(
        "record_pose: true",
        "record_pose: true\nrecord_twist: true",
        1,
    );
    std::fs::write(&cfg, yaml).unwrap();
    let o = ok(&[
        "simulate",
        "--config",
        p(&cfg),
        "--runs",
        "1",
        "--steps",
        "5",
        "--quiet",
        "--out",
        p(&dir.join("o")),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning") && err.contains("`record_twist`"),
        "{err}"
    );
}

/// Bad input: exit 2, one line naming the key path (and the closest key for typos), no output.
#[test]
fn bad_input_table() {
    let base = navsim::config::COLLISION_YAML;
    let cases: Vec<(&str, String, &[&str])> = vec![
        (
            "malformed yaml",
            "steps: [1, 2\nscenario: {".to_string(),
            &["malformed YAML"],
        ),
        (
            "wrong type",
            base.replace("steps: 2000", "steps: many"),
            &["`steps`", "integer"],
        ),
        (
            "negative steps",
            base.replace("steps: 2000", "steps: -5"),
            &["`steps`", "non-negative"],
        ),
        (
            "negative number",
            base.replace("number: 20", "number: -3"),
            &["`scenario.groups[0].number`", "non-negative"],
        ),
        (
            "zero agents",
            base.replace("number: 20", "number: 0"),
            &["`scenario.groups`", "zero agents"],
        ),
        (
            "unknown scenario",
            base.replace("type: Cross", "type: Corridor"),
            &["`scenario.type`", "Corridor"],
        ),
        (
            "unknown behavior",
            base.replace("type: HL", "type: ORCA"),
            &["`scenario.groups[0].behavior.type`", "ORCA"],
        ),
        (
            "unknown kinematics",
            base.replace("type: 2WDiff", "type: Omni"),
            &["`scenario.groups[0].kinematics.type`", "Omni"],
        ),
        (
            "typo",
            base.replace("horizon: 5.0", "horizom: 5.0"),
            &[
                "`scenario.groups[0].behavior.horizom`",
                "did you mean `horizon`",
            ],
        ),
        (
            "typo top",
            base.replace("time_step: 0.1", "timestep: 0.1"),
            &["`timestep`", "did you mean `time_step`"],
        ),
        (
            "bad sampler",
            base.replacen("sampler: uniform", "sampler: normal", 1),
            &["behavior.tau.sampler", "normal"],
        ),
        (
            "sampler range",
            base.replacen("to: 1.0", "to: -1.0", 1),
            &["behavior.tau", "below"],
        ),
        (
            "negative radius",
            base.replace("radius: 0.08", "radius: -0.08"),
            &["`scenario.groups[0].radius`"],
        ),
        (
            "groups not a list",
            "scenario:\n  type: Cross\n  groups: 3\n".to_string(),
            &["`scenario.groups`", "list"],
        ),
        (
            "no scenario",
            "steps: 10\n".to_string(),
            &["`scenario`", "missing"],
        ),
    ];
    let dir = testkit::temp_dir("sim-bad");
    for (name, yaml, needles) in cases {
        let cfg = dir.join(format!("{}.yaml", name.replace(' ', "_")));
        std::fs::write(&cfg, &yaml).unwrap();
        let out: PathBuf = dir.join(format!("out_{}", name.replace(' ', "_")));
        let o = toposafe(&[
            "simulate",
            "--config",
            p(&cfg),
            "--runs",
            "1",
            "--steps",
            "5",
            "--quiet",
            "--out",
            p(&out),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert_eq!(
            err.trim().lines().count(),
            1,
            "{name}: one line expected: {err}"
        );
        assert!(err.contains(p(&cfg)), "{name}: file name missing: {err}");
        for n in needles {
            assert!(err.contains(n), "{name}: `{n}` missing in: {err}");
        }
        assert!(!out.exists(), "{name}: output directory written");
        assert_no_staging_left(&dir, name);
    }
    let o = toposafe(&[
        "simulate",
        "--config",
        "/nonexistent/x.yaml",
        "--out",
        p(&dir.join("o")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let o = toposafe(&[
        "simulate",
        "--semantics",
        "navground-0.5",
        "--out",
        p(&dir.join("o")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!dir.join("o").exists());
}

/// `--shard I/K` directories merged by `toposafe merge` give the unsharded runs.csv byte for byte,
/// and a finished shard is not silently redone.
#[test]
fn shards_merge_to_the_unsharded_table() {
    let dir = testkit::temp_dir("sim-shard");
    let common = [
        "simulate",
        "--preset",
        "collision",
        "--steps",
        "200",
        "--runs",
        "7",
        "--run-index",
        "3",
        "--quiet",
    ];
    let whole = dir.join("whole");
    ok(&[&common[..], &["--out", p(&whole)]].concat());
    let (s1, s2) = (dir.join("s1"), dir.join("s2"));
    ok(&[&common[..], &["--shard", "1/2", "--out", p(&s1)]].concat());
    ok(&[&common[..], &["--shard", "2/2", "--out", p(&s2)]].concat());
    // A requeued shard that had finished: a successful no-op (the rerun rule).
    let again = toposafe(&[&common[..], &["--shard", "2/2", "--out", p(&s2)]].concat());
    assert_eq!(again.status.code(), Some(0));
    let merged = dir.join("merged");
    ok(&["merge", p(&s1), p(&s2), "--out", p(&merged)]);
    assert_eq!(runs_csv(&merged), runs_csv(&whole));
    let bad = toposafe(
        &[
            &common[..],
            &["--shard", "3/2", "--out", p(&dir.join("s3"))],
        ]
        .concat(),
    );
    assert_eq!(bad.status.code(), Some(2));
}
