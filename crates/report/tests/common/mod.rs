//! A synthetic report exercising every block and figure kind (deterministic data from a small
//! linear congruential generator, so no RNG crate is needed).

#![allow(dead_code)]

use report::plots::{self, Boundary, Outcome, PairPlot, Rect, RegionPlane, Series};
use report::{Cell, ComparisonTable, Measured, Provenance, Report, Section, StageTiming, Table};

pub struct Lcg(u64);

impl Lcg {
    pub fn new(seed: u64) -> Self {
        Lcg(seed)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Approximately normal (sum of 12 uniforms − 6).
    pub fn normal(&mut self) -> f64 {
        (0..12).map(|_| self.uniform()).sum::<f64>() - 6.0
    }
}

/// 600 synthetic runs: four entropy-like statistics whose mean shifts with the class.
pub struct Synthetic {
    pub features: Vec<Vec<f64>>,
    pub good: Vec<bool>,
    pub sigma: Vec<f64>,
    pub eta: Vec<f64>,
    pub tau: Vec<f64>,
    pub collided: Vec<bool>,
    pub deadlocked: Vec<bool>,
}

pub fn synthetic(n: usize) -> Synthetic {
    let mut r = Lcg::new(7);
    let mut s = Synthetic {
        features: vec![Vec::new(); 4],
        good: Vec::new(),
        sigma: Vec::new(),
        eta: Vec::new(),
        tau: Vec::new(),
        collided: Vec::new(),
        deadlocked: Vec::new(),
    };
    for _ in 0..n {
        let sigma = 0.1 * r.uniform();
        let good = r.uniform() < 0.3 + 6.0 * sigma;
        let shift = if good { 0.02 } else { -0.02 };
        let mean = 2.68 + shift + 0.015 * r.normal();
        s.features[0].push(mean);
        s.features[1].push(mean + 0.01 * r.normal());
        s.features[2].push(0.035 + 0.008 * r.normal());
        s.features[3].push(0.05 + 0.012 * r.normal());
        s.good.push(good);
        s.sigma.push(sigma);
        s.eta.push(r.uniform());
        s.tau.push(r.uniform());
        s.collided.push(!good);
        s.deadlocked.push(r.uniform() < 2.0 * sigma);
    }
    s
}

pub const NAMES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];

pub fn build_report() -> Report {
    let s = synthetic(600);
    let mut tables = Section::new("tables", "Tables");
    let mut cmp = ComparisonTable::new("table1", "Table 1 (synthetic)", &["features", "metric"]);
    cmp.row(
        &["topological", "ACC"],
        Some(84.6),
        Measured::Value(84.1),
        1,
    );
    cmp.row(
        &["topological", "F1"],
        Some(84.6),
        Measured::NotRun("rules crate missing".into()),
        1,
    );
    cmp.row(&["compliant", "ACC"], None, Measured::Value(80.0), 1);
    cmp.note("paper values: Table 1 of the paper");
    tables.table(cmp.finish());
    let mut t = Table::new("counts", "Counts <b>escaped</b>", &["method", "TP", "rate"]);
    t.push(vec![
        Cell::text("PS | x"),
        Cell::Int(449),
        Cell::num(0.7434, 4),
    ])
    .unwrap();
    tables.table(t);
    tables.rules(
        "SkopeRules (synthetic)",
        vec!["meanEntropy <= 2.66 AND medianEntropy <= 2.65".into()],
    );
    tables.not_run("Anchors", "the rules crate has no Anchors API yet");

    let mut figs = Section::new("figures", "Figures");
    let cols: Vec<(&str, &[f64])> = NAMES
        .iter()
        .copied()
        .zip(s.features.iter().map(|c| c.as_slice()))
        .collect();
    figs.figure(
        plots::pair_plot(
            "pairplot_safe",
            "Entropy statistics by class (synthetic)",
            "Synthetic data.",
            &PairPlot {
                features: cols,
                good: &s.good,
                good_label: "no collision",
                bad_label: "collision",
                max_points_per_class: 400,
            },
        )
        .unwrap(),
    );
    let mut r = Lcg::new(3);
    let series: Vec<Series> = ["safe run", "collision run", "deadlock run"]
        .iter()
        .enumerate()
        .map(|(k, name)| Series {
            label: name.to_string(),
            values: (0..400)
                .map(|i| {
                    2.65 + 0.03 * k as f64 + 0.02 * (i as f64 / 40.0).sin() + 0.003 * r.normal()
                })
                .collect(),
        })
        .collect();
    figs.figure(
        plots::entropy_series(
            "entropy_series",
            "Persistent entropy per step (synthetic)",
            "Synthetic.",
            "persistent entropy",
            &series,
        )
        .unwrap(),
    );
    let points: Vec<[f64; 2]> = (0..20)
        .map(|_| [4.0 * r.uniform() - 2.0, 4.0 * r.uniform() - 2.0])
        .collect();
    let deaths: Vec<f64> = (0..19).map(|i| 0.2 + 0.05 * i as f64).collect();
    figs.figure(
        plots::cloud_barcode(
            "cloud_barcode",
            "One step (synthetic)",
            "Synthetic.",
            &points,
            &deaths,
            3.9,
            2.7511,
        )
        .unwrap(),
    );
    let gx = plots::kde::linspace(2.6, 2.75, 60);
    let gy = plots::kde::linspace(2.6, 2.78, 60);
    let score: Vec<f64> = gy
        .iter()
        .flat_map(|y| {
            gx.iter()
                .map(move |x| 40.0 * (x - 2.67) + 20.0 * (y - 2.67))
        })
        .collect();
    let pts: Vec<(f64, f64, bool)> = (0..s.good.len())
        .map(|i| (s.features[0][i], s.features[1][i], s.good[i]))
        .collect();
    figs.figure(
        plots::region_plane(
            "regions_safe",
            "Safety regions (synthetic)",
            "Synthetic score.",
            &RegionPlane {
                x_name: "meanEntropy",
                y_name: "medianEntropy",
                grid_x: &gx,
                grid_y: &gy,
                score: &score,
                boundaries: vec![
                    Boundary {
                        label: "classic".into(),
                        level: 0.0,
                    },
                    Boundary {
                        label: "PS".into(),
                        level: 0.42,
                    },
                    Boundary {
                        label: "CP".into(),
                        level: 0.21,
                    },
                ],
                points: &pts,
                rects: vec![Rect {
                    label: "anchor: meanEntropy > 2.68".into(),
                    x: (Some(2.68), None),
                    y: (None, None),
                }],
                max_points: 1000,
                point_name: "test point",
            },
        )
        .unwrap(),
    );
    figs.figure(
        plots::rates_vs_params(
            "rates",
            "Event rates (synthetic)",
            "Synthetic.",
            &[("σ (m)", &s.sigma), ("η (s)", &s.eta), ("τ (s)", &s.tau)],
            &[
                Outcome {
                    name: "collision",
                    happened: &s.collided,
                },
                Outcome {
                    name: "deadlock",
                    happened: &s.deadlocked,
                },
            ],
            10,
        )
        .unwrap(),
    );
    Report {
        title: "toposafe report (synthetic test data)".into(),
        summary: vec!["Synthetic data only; no number here is a result.".into()],
        sections: vec![tables, figs],
        provenance: Provenance {
            tool: "toposafe".into(),
            version: "0.1.0".into(),
            git_commit: "unknown".into(),
            command: "test".into(),
            config: serde_json::json!({"runs": 600}),
            seeds: "synthetic".into(),
            threads: 1,
            started_unix: 0,
            stages: vec![StageTiming {
                stage: "figures".into(),
                seconds: 0.5,
                status: "ok".into(),
            }],
            wall_time_s: 0.5,
        },
    }
}

/// Writes the report's files under `dir`.
pub fn write_report(report: &Report, dir: &std::path::Path) {
    for f in report.files().unwrap() {
        let p = dir.join(&f.path);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, f.bytes).unwrap();
    }
}
