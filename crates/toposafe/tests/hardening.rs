//! Input hardening across every command (issue 7): a table of malformed inputs, each of which must
//! give exit code 2, exactly one stderr line `error: ...` naming the location, and no output.
//!
//! Expected substrings are the locations (file, line, key path, column or flag) that a user needs
//! to find the mistake; they were chosen by hand from the input each case builds.

use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_toposafe");

fn collision_yaml() -> String {
    std::fs::read_to_string(testkit::workspace_root().join("crates/navsim/configs/collision.yaml"))
        .expect("embedded collision config")
}

fn paper(rel: &str) -> PathBuf {
    testkit::reference(&format!("paper-data/repo_csv/{rel}"))
}

fn head_lines(path: &Path, n: usize) -> String {
    let text = std::fs::read_to_string(path).expect("reference file");
    text.lines().take(n).map(|l| format!("{l}\n")).collect()
}

/// One malformed-input case: files to create in a fresh directory, the command line (`{dir}` is
/// replaced by that directory, `{out}` by an output path that must not appear), and a substring
/// the one-line message must contain.
struct Case {
    name: &'static str,
    files: Vec<(&'static str, Vec<u8>)>,
    args: Vec<String>,
    expect: &'static str,
}

fn case(
    name: &'static str,
    files: Vec<(&'static str, Vec<u8>)>,
    args: &str,
    expect: &'static str,
) -> Case {
    Case {
        name,
        files,
        args: args.split_whitespace().map(str::to_owned).collect(),
        expect,
    }
}

fn yaml_with(from: &str, to: &str) -> Vec<u8> {
    let base = collision_yaml();
    assert!(base.contains(from), "collision.yaml has `{from}`");
    base.replacen(from, to, 1).into_bytes()
}

fn cases() -> Vec<Case> {
    let dataset = paper("ExpTopologicalCollision/dataset.csv");
    let ds_head = head_lines(&dataset, 400);
    let ds_lines: Vec<&str> = ds_head.lines().collect();
    let header = ds_lines[0];
    let with_line = |k: usize, f: &dyn Fn(&str) -> String| -> Vec<u8> {
        ds_lines
            .iter()
            .enumerate()
            .map(|(i, l)| if i == k { f(l) } else { l.to_string() } + "\n")
            .collect::<String>()
            .into_bytes()
    };
    let sim = "simulate --config {dir}/exp.yaml --runs 2 --quiet --out {out}";
    let regions =
        "regions --dataset {dir}/ds.csv --seed 0 --label safe --features topological --out {out}";
    vec![
        // --- YAML experiment configs (simulate) ---
        case(
            "yaml syntax error",
            vec![("exp.yaml", b"steps: [1, 2\n".to_vec())],
            sim,
            "line 1",
        ),
        case(
            "yaml wrong type",
            vec![("exp.yaml", yaml_with("steps: 2000", "steps: many"))],
            sim,
            "steps",
        ),
        case(
            "yaml unknown key",
            vec![("exp.yaml", yaml_with("steps: 2000", "stepz: 2000"))],
            sim,
            "did you mean `steps`",
        ),
        case(
            "yaml nested unknown key",
            vec![("exp.yaml", yaml_with("wheel_axis:", "wheel_axes:"))],
            sim,
            "wheel_axes",
        ),
        case(
            "yaml negative count",
            vec![("exp.yaml", yaml_with("steps: 2000", "steps: -5"))],
            sim,
            "steps",
        ),
        case(
            "yaml huge count",
            vec![(
                "exp.yaml",
                yaml_with("steps: 2000", "steps: 99999999999999"),
            )],
            sim,
            "steps",
        ),
        case(
            "yaml zero agents",
            vec![("exp.yaml", yaml_with("number: 20", "number: 0"))],
            sim,
            "scenario.groups",
        ),
        // extreme but finite values: what f32 cannot compute is refused, naming key and range
        // Each value alone is in range, but together they overflow f32 during the run: found
        // at the first non-finite position (radius 3e38 m: the agents' margins overflow).
        case(
            "yaml radius that overflows in the run",
            vec![("exp.yaml", yaml_with("radius: 0.08", "radius: 3e38"))],
            sim,
            "run 0: step 0: agent 0's position is not a finite 32-bit number",
        ),
        case(
            "yaml time step that overflows in the run",
            vec![("exp.yaml", yaml_with("time_step: 0.1", "time_step: 3e37"))],
            sim,
            "position is not a finite 32-bit number",
        ),
        case(
            "yaml side 0",
            vec![("exp.yaml", yaml_with("side: 4", "side: 0"))],
            sim,
            "key `scenario.side`: 0 is out of range: expected a finite length > 0",
        ),
        case(
            "yaml side beyond f32",
            vec![("exp.yaml", yaml_with("side: 4", "side: 1e39"))],
            sim,
            "key `scenario.side`: 1e39 is out of range: expected a finite length > 0 (at most 3.4e38",
        ),
        case(
            "yaml radius beyond f32",
            vec![("exp.yaml", yaml_with("radius: 0.08", "radius: 1e39"))],
            sim,
            "key `scenario.groups[0].radius`: 1e39 is out of range: expected a finite length >= 0 (at most 3.4e38",
        ),
        case(
            "yaml time_step beyond f32",
            vec![("exp.yaml", yaml_with("time_step: 0.1", "time_step: 1e39"))],
            sim,
            "key `time_step`: 1e39 is out of range: expected a finite duration > 0 (at most 3.4e38",
        ),
        case(
            "yaml target_margin at side/2",
            vec![(
                "exp.yaml",
                yaml_with("target_margin: 0.1", "target_margin: 2"),
            )],
            sim,
            "key `scenario.target_margin`: 2 is out of range: with 20 agents expected a length < side/2 = 2",
        ),
        case(
            "yaml target_margin beyond side/2",
            vec![(
                "exp.yaml",
                yaml_with("target_margin: 0.1", "target_margin: 2.5"),
            )],
            sim,
            "key `scenario.target_margin`: 2.5 is out of range",
        ),
        case(
            "yaml unknown behaviour",
            vec![("exp.yaml", yaml_with("type: HL", "type: ORCA2"))],
            sim,
            "behavior",
        ),
        case(
            "yaml unknown scenario",
            vec![("exp.yaml", yaml_with("type: Cross", "type: Corridor"))],
            sim,
            "scenario",
        ),
        case(
            "yaml not utf-8",
            vec![("exp.yaml", b"steps: \xff\xfe\n".to_vec())],
            sim,
            "exp.yaml",
        ),
        case(
            "yaml empty",
            vec![("exp.yaml", Vec::new())],
            sim,
            "exp.yaml",
        ),
        case("config missing file", vec![], sim, "exp.yaml"),
        case(
            "negative run count flag",
            vec![("exp.yaml", collision_yaml().into_bytes())],
            "simulate --config {dir}/exp.yaml --runs -3 --out {out}",
            "-3",
        ),
        // --- runs tables / datasets (regions) ---
        case(
            "dataset empty",
            vec![("ds.csv", Vec::new())],
            regions,
            "ds.csv",
        ),
        case(
            "dataset missing column",
            vec![(
                "ds.csv",
                ds_head
                    .replace("NumberOfCollisions", "Collisions")
                    .into_bytes(),
            )],
            regions,
            "ds.csv",
        ),
        case(
            "dataset ragged row",
            vec![("ds.csv", with_line(5, &|l| format!("{l},7")))],
            regions,
            "ds.csv:6",
        ),
        case(
            "dataset NaN feature",
            vec![(
                "ds.csv",
                with_line(7, &|l| {
                    let mut f: Vec<&str> = l.split(',').collect();
                    f[4] = "nan";
                    f.join(",")
                }),
            )],
            regions,
            "ds.csv:8",
        ),
        case(
            "dataset non-numeric",
            vec![(
                "ds.csv",
                with_line(9, &|l| {
                    let mut f: Vec<&str> = l.split(',').collect();
                    f[5] = "abc";
                    f.join(",")
                }),
            )],
            regions,
            "ds.csv:10",
        ),
        case(
            "dataset duplicate column",
            vec![("ds.csv", {
                let mut t = format!("{header},meanEntropy\n");
                for l in &ds_lines[1..] {
                    t.push_str(&format!("{l},1\n"));
                }
                t.into_bytes()
            })],
            regions,
            "meanEntropy",
        ),
        case(
            "dataset not utf-8",
            vec![("ds.csv", {
                let mut b = ds_head.clone().into_bytes();
                b.extend_from_slice(b"\xff\xfe,1,2,3,4,5,6,7\n");
                b
            })],
            regions,
            "ds.csv",
        ),
        case(
            "epsilon out of range",
            vec![("ds.csv", ds_head.clone().into_bytes())],
            &format!("{regions} --epsilon 1.5"),
            "--epsilon",
        ),
        case(
            "split does not match dataset",
            vec![
                ("ds.csv", std::fs::read(&dataset).unwrap()),
                ("split/train.csv", {
                    let t = head_lines(&paper("ExpTopologicalCollision/train.csv"), 30);
                    let mut lines: Vec<String> = t.lines().map(str::to_owned).collect();
                    let mut f: Vec<String> = lines[4].split(',').map(str::to_owned).collect();
                    f[0] = "9.99".into();
                    f[1] = "9.99".into();
                    lines[4] = f.join(",");
                    (lines.join("\n") + "\n").into_bytes()
                }),
                (
                    "split/test.csv",
                    std::fs::read(paper("ExpTopologicalCollision/test.csv")).unwrap(),
                ),
                (
                    "split/calib.csv",
                    std::fs::read(paper("ExpTopologicalCollision/calib.csv")).unwrap(),
                ),
            ],
            "regions --dataset {dir}/ds.csv --split-dir {dir}/split --label safe --features topological --out {out}",
            "train.csv:5",
        ),
        case(
            "rules skope on empty dataset",
            vec![("ds.csv", format!("{header}\n").into_bytes())],
            "rules skope --dataset {dir}/ds.csv --seed 0 --label safe --features topological --out {out}",
            "ds.csv",
        ),
        case(
            "rules anchors on NaN dataset",
            vec![(
                "ds.csv",
                with_line(3, &|l| {
                    let mut f: Vec<&str> = l.split(',').collect();
                    f[6] = "NaN";
                    f.join(",")
                }),
            )],
            "rules anchors --dataset {dir}/ds.csv --seed 0 --label safe --features topological --out {out}",
            "ds.csv:4",
        ),
        // --- point clouds and positions (entropy, features) ---
        case(
            "points extra column",
            vec![("p.csv", b"cloud,x,y,z\na,0,0,0\n".to_vec())],
            "entropy --points {dir}/p.csv",
            "p.csv",
        ),
        case(
            "points inf",
            vec![("p.csv", b"cloud,x,y\na,0,0\na,inf,1\n".to_vec())],
            "entropy --points {dir}/p.csv",
            "line 3, column 2",
        ),
        case(
            "positions missing agent",
            vec![(
                "pos.csv",
                b"step,agent,x,y\n0,0,0,0\n0,1,1,1\n1,0,0,0\n".to_vec(),
            )],
            "features --positions {dir}/pos.csv --out {out}",
            "pos.csv",
        ),
        case(
            "positions truncated binary",
            vec![("pos.bin", {
                let mut b = b"NAVPOS1\0".to_vec();
                b.extend_from_slice(&20u32.to_le_bytes());
                b.extend_from_slice(&10u32.to_le_bytes());
                b.extend_from_slice(&[0u8; 24]);
                b
            })],
            "features --positions {dir}/pos.bin --out {out}",
            "pos.bin",
        ),
        case(
            "positions binary with trailing bytes",
            vec![("pos.bin", {
                // 1 agent, 1 step: 8 bytes of coordinates, then 3 bytes nothing declares.
                let mut b = b"NAVPOS1\0".to_vec();
                b.extend_from_slice(&1u32.to_le_bytes());
                b.extend_from_slice(&1u32.to_le_bytes());
                b.extend_from_slice(&[0u8; 8]);
                b.extend_from_slice(b"xyz");
                b
            })],
            "features --positions {dir}/pos.bin --out {out}",
            "pos.bin",
        ),
        // --- endless inputs (issue 10): refused at the line or size bound, not read until the
        // memory is gone ---
        case(
            "dataset is /dev/zero",
            vec![],
            "regions --dataset /dev/zero --seed 0 --label safe --out {out}",
            "/dev/zero",
        ),
        case(
            "config is /dev/zero",
            vec![],
            "simulate --config /dev/zero --runs 1 --out {out}",
            "/dev/zero",
        ),
        case(
            "points are /dev/zero",
            vec![],
            "entropy --points /dev/zero",
            "/dev/zero",
        ),
        case(
            "positions are /dev/zero",
            vec![],
            "features --positions /dev/zero --out {out}",
            "/dev/zero",
        ),
        case(
            "given rules are /dev/zero",
            vec![],
            &format!(
                "rules skope --dataset {} --split-dir {} --label safe --rules-bad /dev/zero --rules-good /dev/zero --out {{out}}",
                dataset.display(),
                dataset.parent().unwrap().display()
            ),
            "/dev/zero",
        ),
        // --- exported SVMs (regions --model-from) ---
        case(
            "model alpha file truncated",
            vec![
                (
                    "m/ExpTopologicalCollision_svm_params.json",
                    std::fs::read(testkit::reference(
                        "paper-data/svm_models/ExpTopologicalCollision_svm_params.json",
                    ))
                    .unwrap(),
                ),
                (
                    "m/ExpTopologicalCollision_train_alpha.csv",
                    head_lines(
                        &testkit::reference(
                            "paper-data/svm_models/ExpTopologicalCollision_train_alpha.csv",
                        ),
                        100,
                    )
                    .into_bytes(),
                ),
            ],
            &format!(
                "regions --dataset {} --split-dir {} --label safe --model-from {{dir}}/m/ExpTopologicalCollision_svm_params.json --out {{out}}",
                dataset.display(),
                dataset.parent().unwrap().display()
            ),
            "n_train = 4000",
        ),
        case(
            "sigma with infinite gamma",
            vec![],
            &format!(
                "regions --dataset {} --split-dir {} --label safe --sigma 1e-200 --out {{out}}",
                dataset.display(),
                dataset.parent().unwrap().display()
            ),
            "sigma",
        ),
        // --- output paths: refused before the work (a fit would take seconds), naming the file ---
        case(
            "regions --out under a regular file",
            vec![("afile", b"x".to_vec())],
            &format!(
                "regions --dataset {} --split-dir {} --label safe --out {{dir}}/afile/sub",
                dataset.display(),
                dataset.parent().unwrap().display()
            ),
            "afile",
        ),
        case(
            "rules skope --out under a regular file",
            vec![("afile", b"x".to_vec())],
            &format!(
                "rules skope --dataset {} --split-dir {} --label safe --out {{dir}}/afile/sub",
                dataset.display(),
                dataset.parent().unwrap().display()
            ),
            "afile",
        ),
        case(
            "features --out is a regular file",
            vec![
                ("afile", b"x".to_vec()),
                ("pos.csv", b"step,agent,x,y\n0,0,0,0\n0,1,1,1\n".to_vec()),
            ],
            "features --positions {dir}/pos.csv --out {dir}/afile",
            "afile",
        ),
        // --- merge ---
        case(
            "merge a non-run directory",
            vec![("notarun/x.txt", b"x".to_vec())],
            "merge {dir}/notarun --out {out}",
            "notarun",
        ),
    ]
}

#[test]
fn malformed_inputs_exit_2_with_one_located_line_and_no_output() {
    let mut failures = Vec::new();
    for (k, c) in cases().into_iter().enumerate() {
        let dir = testkit::temp_dir(&format!("hardening-{k}"));
        for (name, bytes) in &c.files {
            let path = dir.join(name);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, bytes).unwrap();
        }
        let out = dir.join("out");
        let args: Vec<String> = c
            .args
            .iter()
            .map(|a| {
                a.replace("{dir}", dir.to_str().unwrap())
                    .replace("{out}", out.to_str().unwrap())
            })
            .collect();
        let run = Command::new(BIN)
            .args(&args)
            .output()
            .expect("run toposafe");
        let stderr = String::from_utf8_lossy(&run.stderr);
        let lines: Vec<&str> = stderr
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with("warning"))
            .collect();
        let problems: Vec<String> = [
            (run.status.code() != Some(2)).then(|| format!("exit {:?}", run.status.code())),
            (lines.len() != 1 || !lines[0].starts_with("error: "))
                .then(|| format!("stderr is not one `error:` line: {stderr:?}")),
            (!stderr.contains(c.expect))
                .then(|| format!("message lacks `{}`: {stderr:?}", c.expect)),
            out.exists().then(|| "output was written".to_string()),
            (!run.stdout.is_empty()).then(|| "stdout not empty".to_string()),
        ]
        .into_iter()
        .flatten()
        .collect();
        if !problems.is_empty() {
            failures.push(format!("{}: {}", c.name, problems.join("; ")));
        }
    }
    assert!(
        failures.is_empty(),
        "{} case(s) failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
