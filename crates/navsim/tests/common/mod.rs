//! Readers for the navground reference runs in `reference/navground` (converted from
//! .npz by `scripts/npz_to_bin.py` through the `peers` venv's numpy).
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};

pub struct Array {
    pub dims: Vec<usize>,
    pub f32: Vec<f32>,
    pub f64: Vec<f64>,
}

/// Arrays of one npz file.
pub fn load_npz(npz: &Path) -> HashMap<String, Array> {
    let out = testkit::temp_dir("npz").join("a.bin");
    testkit::run_python(
        "peers",
        "scripts/npz_to_bin.py",
        &[npz.to_str().unwrap(), out.to_str().unwrap()],
    );
    let b = std::fs::read(&out).unwrap();
    assert_eq!(&b[..8], b"NPZBIN1\0");
    let u32at = |o: usize| u32::from_le_bytes(b[o..o + 4].try_into().unwrap()) as usize;
    let n = u32at(8);
    let mut o = 12;
    let mut m = HashMap::new();
    for _ in 0..n {
        let l = u32at(o);
        o += 4;
        let name = String::from_utf8(b[o..o + l].to_vec()).unwrap();
        o += l;
        let code = b[o];
        o += 1;
        let nd = u32at(o);
        o += 4;
        let dims: Vec<usize> = (0..nd).map(|k| u32at(o + 4 * k)).collect();
        o += 4 * nd;
        let count: usize = dims.iter().product();
        let size = [4, 8, 2, 4, 1][code as usize];
        let raw = &b[o..o + count * size];
        o += count * size;
        let (f32v, f64v) = match code {
            0 => (
                raw.chunks_exact(4)
                    .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
                    .collect(),
                vec![],
            ),
            1 => (
                vec![],
                raw.chunks_exact(8)
                    .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
                    .collect(),
            ),
            _ => (vec![], vec![]),
        };
        m.insert(
            name,
            Array {
                dims,
                f32: f32v,
                f64: f64v,
            },
        );
    }
    m
}

/// `reference/navground/v<ver>_sm<sm>_seeds0-2`.
pub fn ref_dir(ver: &str, sm: &str) -> PathBuf {
    testkit::reference(&format!("navground/v{ver}_sm{sm}_seeds0-2"))
}

/// One line of `runs.jsonl`.
pub fn run_json(ver: &str, sm: &str, seed: u32) -> serde_json::Value {
    let text = std::fs::read_to_string(ref_dir(ver, sm).join("runs.jsonl")).unwrap();
    text.lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap())
        .find(|v| v["seed"].as_u64() == Some(seed as u64))
        .unwrap()
}

pub fn config(sm: &str) -> navsim::ExperimentConfig {
    match sm {
        "0.1" => navsim::ExperimentConfig::paper_collision(),
        "0.5" => navsim::ExperimentConfig::paper_deadlock(),
        _ => unreachable!(),
    }
}

pub fn semantics(ver: &str) -> navsim::Semantics {
    if ver == "0.2.2" {
        navsim::Semantics::V022
    } else {
        navsim::Semantics::V070
    }
}

/// The bits of every agent's pose `(x, y, θ)` at every step of runs `seeds` of each config, in
/// both semantics (for comparing whole runs under two computation paths).
pub fn poses(configs: &[navsim::ExperimentConfig], seeds: std::ops::Range<u32>) -> Vec<u32> {
    let mut all = Vec::new();
    for cfg in configs {
        for sem in [navsim::Semantics::V022, navsim::Semantics::V070] {
            for seed in seeds.clone() {
                navsim::run_with(cfg, seed, sem, |_, w| {
                    all.extend(
                        w.agents
                            .iter()
                            .flat_map(|a| [a.pos[0], a.pos[1], a.theta].map(f32::to_bits)),
                    );
                });
            }
        }
    }
    all
}
