//! (a) Initial state and (b) teacher-forced stepping against the real navground 0.2.2 and 0.7.0.
//!
//! (a) `scripts/navground_initial.py` prints navground's sampled (σ, η, τ) and initial poses for
//! seeds 0-49 of both paper configs; ours must equal them bit for bit.
//! (b) `scripts/navground_dump.py` (docs/navground-dump-format.md) records navground's full
//! per-step state. Before every step our continuous state (poses, twists, last commands with their
//! frame) is reset to navground's previous row, one step is simulated and compared bit for bit
//! with navground's next row: poses, twists, commands and their frame, stuck-since times and the
//! set of colliding pairs. Discrete state (waypoint index, action, target) is navsim's own.

use navsim::{ExperimentConfig, Semantics};
use std::collections::BTreeSet;
use std::path::PathBuf;

fn paper_config_path(sm: &str) -> PathBuf {
    let name = if sm == "0.1" {
        "ExpTopologicalCollision"
    } else {
        "ExpTopologicalDeadlock"
    };
    testkit::reference(&format!(
        "paper-data/repo_csv/{name}/configTopological.yaml"
    ))
}

fn config(sm: &str) -> ExperimentConfig {
    if sm == "0.1" {
        ExperimentConfig::paper_collision()
    } else {
        ExperimentConfig::paper_deadlock()
    }
}

fn venv(sem: Semantics) -> &'static str {
    match sem {
        Semantics::V022 => "navground022",
        Semantics::V070 => "navground070",
    }
}

fn hex(s: &str) -> u32 {
    u32::from_str_radix(s.trim_start_matches("0x"), 16).unwrap()
}

fn initial_state(sem: Semantics, sm: &str) {
    let cfg = config(sm);
    let path = paper_config_path(sm);
    let out = testkit::run_python(
        venv(sem),
        "scripts/navground_initial.py",
        &["--config", path.to_str().unwrap(), "--seeds", "0-49"],
    );
    let mut rows = 0;
    let mut current: Option<(u32, navsim::World, navsim::SampledParams)> = None;
    for line in out.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let seed: u32 = f[0].parse().unwrap();
        let agent: usize = f[1].parse().unwrap();
        if current.as_ref().map(|c| c.0) != Some(seed) {
            let (w, p) = navsim::init_world(&cfg, seed, sem);
            current = Some((seed, w, p));
        }
        let (_, w, p) = current.as_ref().unwrap();
        let ours = [
            p.safety_margin,
            p.eta,
            p.tau,
            w.agents[agent].pos[0],
            w.agents[agent].pos[1],
            w.agents[agent].theta,
        ];
        let theirs: Vec<u32> = f[2..8].iter().map(|s| hex(s)).collect();
        assert_eq!(
            ours.map(f32::to_bits).to_vec(),
            theirs,
            "{sem} sm {sm} seed {seed} agent {agent}"
        );
        rows += 1;
    }
    assert_eq!(rows, 50 * 20);
}

#[test]
fn initial_state_v022() {
    initial_state(Semantics::V022, "0.1");
    initial_state(Semantics::V022, "0.5");
}

#[test]
fn initial_state_v070() {
    initial_state(Semantics::V070, "0.1");
    initial_state(Semantics::V070, "0.5");
}

const K: usize = 28;

struct Dump {
    rows: usize,
    n: usize,
    state: Vec<f32>,
    collisions: Vec<BTreeSet<(u16, u16)>>,
}

impl Dump {
    fn at(&self, row: usize, agent: usize, field: usize) -> f32 {
        self.state[(row * self.n + agent) * K + field]
    }
}

fn dump(sem: Semantics, sm: &str, seed: u32) -> Dump {
    let out = testkit::temp_dir("ngdump");
    let tag = if sem == Semantics::V022 {
        "v022"
    } else {
        "v070"
    };
    let path = paper_config_path(sm);
    testkit::run_python(
        venv(sem),
        "scripts/navground_dump.py",
        &[
            "--version-tag",
            tag,
            "--config",
            path.to_str().unwrap(),
            "--seeds",
            &seed.to_string(),
            "--name",
            "x",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let dir = out.join(format!("{tag}_x_seed{seed}"));
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("meta.json")).unwrap()).unwrap();
    let rows = meta["rows"].as_u64().unwrap() as usize;
    let n = meta["n_agents"].as_u64().unwrap() as usize;
    assert_eq!(meta["K"].as_u64().unwrap() as usize, K);
    let bytes = std::fs::read(dir.join("state.f32")).unwrap();
    let state: Vec<f32> = bytes
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(state.len(), rows * n * K);
    let mut collisions = vec![BTreeSet::new(); rows];
    for line in std::fs::read_to_string(dir.join("collisions.csv"))
        .unwrap()
        .lines()
        .skip(1)
    {
        let f: Vec<usize> = line.split(',').map(|s| s.parse().unwrap()).collect();
        collisions[f[0]].insert((f[1] as u16, f[2] as u16));
    }
    Dump {
        rows,
        n,
        state,
        collisions,
    }
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a == 0.0 && b == 0.0)
}

fn teacher_forced(sem: Semantics, sm: &str, seed: u32) {
    let d = dump(sem, sm, seed);
    let cfg = config(sm);
    let (mut w, _) = navsim::init_world(&cfg, seed, sem);
    assert_eq!(w.agents.len(), d.n);
    let mut collision_records = 0;
    for k in 1..d.rows {
        for (i, a) in w.agents.iter_mut().enumerate() {
            a.pos = [d.at(k - 1, i, 0), d.at(k - 1, i, 1)];
            a.theta = d.at(k - 1, i, 2);
            a.vel = [d.at(k - 1, i, 3), d.at(k - 1, i, 4)];
            a.w = d.at(k - 1, i, 5);
            a.cmd = [d.at(k - 1, i, 7), d.at(k - 1, i, 8), d.at(k - 1, i, 9)];
            a.cmd_abs = d.at(k - 1, i, 10) == 0.0;
        }
        w.update();
        for (i, a) in w.agents.iter().enumerate() {
            let ours = [
                a.pos[0], a.pos[1], a.theta, a.vel[0], a.vel[1], a.w, a.cmd[0], a.cmd[1], a.cmd[2],
            ];
            let idx = [0, 1, 2, 3, 4, 5, 7, 8, 9];
            for (v, &f) in ours.iter().zip(&idx) {
                assert!(
                    same(*v, d.at(k, i, f)),
                    "{sem} sm {sm} seed {seed} step {k} agent {i} field {f}: ours {v} navground {}",
                    d.at(k, i, f)
                );
            }
            assert_eq!(
                a.cmd_abs,
                d.at(k, i, 10) == 0.0,
                "{sem} seed {seed} step {k} agent {i}: command frame"
            );
            assert!(
                same(a.stuck_since, d.at(k, i, 15)),
                "{sem} sm {sm} seed {seed} step {k} agent {i}: stuck since ours {} navground {}",
                a.stuck_since,
                d.at(k, i, 15)
            );
        }
        let ours: BTreeSet<(u16, u16)> = w.step_collisions.iter().copied().collect();
        assert_eq!(
            ours, d.collisions[k],
            "{sem} sm {sm} seed {seed} step {k}: colliding pairs"
        );
        collision_records += ours.len();
        let terminated = cfg.terminate_when_all_idle_or_stuck && w.all_stuck();
        assert_eq!(
            terminated,
            k + 1 == d.rows && d.rows - 1 < cfg.steps as usize,
            "{sem} seed {seed}: early termination at step {k}"
        );
    }
    eprintln!(
        "{sem} sm {sm} seed {seed}: {} steps, {collision_records} collision records compared",
        d.rows - 1
    );
}

#[test]
fn teacher_forced_v022_sigma01() {
    teacher_forced(Semantics::V022, "0.1", 2);
    teacher_forced(Semantics::V022, "0.1", 5);
}

#[test]
fn teacher_forced_v022_sigma05() {
    teacher_forced(Semantics::V022, "0.5", 1);
    teacher_forced(Semantics::V022, "0.5", 2);
}

#[test]
fn teacher_forced_v070_sigma01() {
    teacher_forced(Semantics::V070, "0.1", 2);
    teacher_forced(Semantics::V070, "0.1", 5);
}

#[test]
fn teacher_forced_v070_sigma05() {
    teacher_forced(Semantics::V070, "0.5", 1);
    teacher_forced(Semantics::V070, "0.5", 2);
}
