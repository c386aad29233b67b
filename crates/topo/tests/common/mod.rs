//! Shared helpers of the topo integration tests: a seeded generator, a distinct-point count and CSV
//! writers for the peer scripts.
#![allow(dead_code)]

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// SplitMix64: a tiny seeded generator, so every test input is a pure function of its seed.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
}

/// How many distinct points `pts` holds (equal when every coordinate has the same bits).
pub fn distinct_count(pts: &[[f64; 2]]) -> usize {
    let mut v: Vec<(u64, u64)> = pts
        .iter()
        .map(|p| (p[0].to_bits(), p[1].to_bits()))
        .collect();
    v.sort();
    v.dedup();
    v.len()
}

/// Writes named clouds as `cloud,x,y` (shortest round-trip floats, so Python reads the same bits).
pub fn write_clouds(path: &Path, clouds: &[(String, Vec<[f64; 2]>)]) {
    let mut s = String::from("cloud,x,y\n");
    for (name, pts) in clouds {
        for p in pts {
            writeln!(s, "{name},{:?},{:?}", p[0], p[1]).unwrap();
        }
    }
    std::fs::write(path, s).unwrap();
}

pub fn fixture(name: &str) -> PathBuf {
    testkit::reference(&format!("paper-data/fixtures/{name}"))
}

/// Reads the fixture positions `step,agent,x,y` into per-step clouds (rows are step-major,
/// agent-ordered in the fixture files).
pub fn fixture_positions(name: &str) -> Vec<Vec<[f64; 2]>> {
    let mut rdr = csv::Reader::from_path(fixture(name)).unwrap();
    let mut steps: Vec<Vec<[f64; 2]>> = Vec::new();
    for rec in rdr.records() {
        let rec = rec.unwrap();
        let step: usize = rec[0].parse().unwrap();
        let agent: usize = rec[1].parse().unwrap();
        if steps.len() <= step {
            steps.resize(step + 1, Vec::new());
        }
        assert_eq!(steps[step].len(), agent);
        steps[step].push([rec[2].parse().unwrap(), rec[3].parse().unwrap()]);
    }
    steps
}
