//! Computing the [`FigureData`] of an analysis.

use super::*;
use crate::progress::Progress;
use crate::reproduce::anchors::AnchorsOut;
use crate::reproduce::{Analysis, Fitted, Prepared};
use crate::results::{Features, Missing};
use navsim::{ExperimentConfig, Semantics};
use safety::{Dataset, Feature, LabelMapping, Outcome, ScoreModel};

const ENTROPY_NAMES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];
const ENTROPY_FEATURES: [Feature; 4] = [
    Feature::MeanEntropy,
    Feature::MedianEntropy,
    Feature::StdEntropy,
    Feature::IqrEntropy,
];
/// Grid nodes per axis of the region figures.
pub const GRID: usize = 90;

fn not_run(reason: &str) -> Missing {
    Missing::NotRun(reason.to_string())
}

fn failed(e: impl std::fmt::Display) -> Missing {
    Missing::Failed(e.to_string())
}

/// The data of every figure (re-simulating three example runs), reporting 7 steps to `pb`.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{Request, Stages, analyse, figure_data::figure_data};
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let staging = tempfile::tempdir().unwrap();
/// let req = Request {
///     compat: vocab::Compat::Paper,
///     runs: 300,
///     subset: true,
///     published: Some(&published),
///     split_seed: 0,
///     staging: staging.path(),
/// };
/// let analysis = analyse(&req, &mut Stages::new(&pipeline::Silent)).unwrap();
/// let data = figure_data(&analysis, &pipeline::Silent);
/// assert_eq!(data.pair_plots.len(), 3);
/// assert_eq!(data.example_runs.as_done().unwrap().len(), 3); // re-simulated with positions
/// let m = data.middle_step.as_done().unwrap();
/// assert_eq!((m.points.len(), m.deaths.len()), (20, 19)); // 20 robots, 19 MST edges
/// assert_eq!(data.regions.len(), 3);
/// ```
pub fn figure_data(a: &Analysis, pb: &dyn Progress) -> FigureData {
    let prepared = &a.prepared;
    let pair_plots = [Target::Safe, Target::Efficient, Target::Compliant]
        .into_iter()
        .map(|target| {
            let data = prepared
                .iter()
                .find(|p| p.spec.target == target && p.spec.features == Features::Topological)
                .ok_or_else(|| not_run("no topological experiment for this target"))
                .and_then(pair_plot_of);
            pb.inc(1);
            TargetFigure {
                target,
                data: Stage::from_result(data),
            }
        })
        .collect();
    let (example_runs, middle_step) = example_runs(prepared);
    pb.inc(2);
    let regions = prepared
        .iter()
        .zip(&a.fitted)
        .zip(&a.anchors)
        .filter(|((p, _), _)| p.spec.features == Features::Topological)
        .map(|((p, fit), anch)| TargetFigure {
            target: p.spec.target,
            data: Stage::from_result(match fit {
                Ok((f, _)) => region_plane(p, f, anch.as_ref().ok()).map(|mut d| {
                    if p.spec.target == Target::Compliant {
                        d.boxes = compliant_boxes(&a.results);
                    }
                    d
                }),
                Err(e) => Err(e.after("no SVM: ")),
            }),
        })
        .collect();
    pb.inc(1);
    let rates = [SimSet::Collision, SimSet::Deadlock]
        .into_iter()
        .map(|config| ConfigFigure {
            config,
            data: Stage::from_result(
                prepared
                    .iter()
                    .find(|p| p.spec.sim == config)
                    .ok_or_else(|| not_run("no dataset"))
                    .and_then(|p| rates_of(&p.dataset)),
            ),
        })
        .collect();
    pb.inc(1);
    FigureData {
        pair_plots,
        example_runs: Stage::from_result(example_runs),
        middle_step: Stage::from_result(middle_step),
        regions,
        rates,
    }
}

fn pair_plot_of(p: &Prepared) -> Result<PairPlotData, Missing> {
    let ds = &p.dataset;
    let rows: Vec<usize> = (0..ds.len()).collect();
    let y = ds
        .labels(p.spec.label(), LabelMapping::Correct, &rows)
        .map_err(failed)?;
    let mut columns = Vec::new();
    for (name, f) in ENTROPY_NAMES.iter().zip(ENTROPY_FEATURES) {
        let values = ds
            .column(f)
            .ok_or_else(|| failed(format!("dataset has no {name}")))?;
        columns.push(Column {
            name: name.to_string(),
            values: values.to_vec(),
        });
    }
    Ok(PairPlotData {
        source: p.source.clone(),
        columns,
        good: y.iter().map(|&v| v > 0).collect(),
    })
}

/// Re-simulates three example runs (first collision-free and first collision run of the collision
/// dataset, first deadlock run of the deadlock dataset) with positions.
fn example_runs(
    prepared: &[Prepared],
) -> (
    Result<Vec<ExampleRun>, Missing>,
    Result<MiddleStep, Missing>,
) {
    let find = |sim: SimSet, label: Outcome, good: bool| -> Option<u32> {
        let p = prepared.iter().find(|p| {
            p.spec.sim == sim
                || (sim == SimSet::Collision && p.spec.folder == "ExpTopologicalCollision")
        })?;
        let ds = &p.dataset;
        let rows: Vec<usize> = (0..ds.len()).collect();
        let y = ds.labels(label, LabelMapping::Correct, &rows).ok()?;
        let i = y.iter().position(|&v| (v > 0) == good)?;
        u32::try_from(ds.run_ids[i]).ok()
    };
    let picks = [
        (
            SimSet::Collision,
            Outcome::Safe,
            true,
            "collision-free",
            ExperimentConfig::paper_collision(),
        ),
        (
            SimSet::Collision,
            Outcome::Safe,
            false,
            "collision",
            ExperimentConfig::paper_collision(),
        ),
        (
            SimSet::Deadlock,
            Outcome::Efficient,
            false,
            "deadlock",
            ExperimentConfig::paper_deadlock(),
        ),
    ];
    let sem = Semantics::default();
    let opts = topo::EntropyOptions::paper();
    let mut runs = Vec::new();
    let mut cloud: Option<(Vec<[f64; 2]>, u32)> = None;
    for (sim, label, good, kind, cfg) in picks {
        let Some(seed) = find(sim, label, good) else {
            continue;
        };
        let mut values = Vec::new();
        let mut points = Vec::new();
        let mut ws = topo::EntropyWorkspace::new();
        let outcome = navsim::run_with(&cfg, seed, sem, |_, w| {
            let pts: Vec<[f64; 2]> = w
                .agents
                .iter()
                .map(|a| [a.pos[0] as f64, a.pos[1] as f64])
                .collect();
            values.push(ws.persistent_entropy(&pts, &opts));
            points.push(pts);
        });
        if cloud.is_none() && !points.is_empty() {
            let k = points.len() / 2;
            cloud = Some((points[k].clone(), seed));
        }
        runs.push(ExampleRun {
            seed,
            kind: kind.to_string(),
            collision_records: outcome.collisions.len(),
            deadlocked_agents: outcome.deadlocks,
            safety_margin: outcome.params.safety_margin,
            entropy: values,
        });
    }
    let none = || not_run("no example run found in the datasets");
    let runs = if runs.is_empty() {
        Err(none())
    } else {
        Ok(runs)
    };
    let middle = cloud.ok_or_else(none).map(|(points, seed)| {
        let bc = topo::h0_barcode(&points);
        MiddleStep {
            seed,
            deaths: bc.finite.iter().map(|b| b.death).collect(),
            diameter: bc.diameter,
            entropy: topo::persistent_entropy(&points, &opts),
            points,
        }
    });
    (runs, middle)
}

/// numpy's median of `v` (NaN when empty). The features are finite by construction (the data
/// loaders reject anything else), so nothing is dropped.
fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    if s.is_empty() {
        f64::NAN
    } else {
        vocab::numpy::median_sorted(&s)
    }
}

/// `n` evenly spaced points from `lo` to `hi` inclusive (`lo + (hi - lo)·i/(n - 1)`; not numpy's
/// step-then-multiply rounding). Shared with `report::plots::kde`.
///
/// ```
/// use pipeline::reproduce::figure_data::linspace;
/// assert_eq!(linspace(0.0, 1.0, 5), [0.0, 0.25, 0.5, 0.75, 1.0]);
/// assert_eq!(linspace(2.0, 3.0, 1), [2.0]);
/// ```
pub fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

fn region_plane(
    p: &Prepared,
    f: &Fitted,
    anchors: Option<&Vec<AnchorsOut>>,
) -> Result<RegionPlaneData, Missing> {
    let test = &p.data.test;
    if test.x.is_empty() || test.x[0].len() != 4 {
        return Err(failed("expects the four entropy statistics"));
    }
    let col = |j: usize| -> Vec<f64> { test.x.iter().map(|r| r[j]).collect() };
    let (xs, ys) = (col(0), col(1));
    let (m2, m3) = (median(&col(2)), median(&col(3)));
    let range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let ((x0, x1), (y0, y1)) = (range(&xs), range(&ys));
    let gx = linspace(x0, x1, GRID);
    let gy = linspace(y0, y1, GRID);
    let grid: Vec<Vec<f64>> = gy
        .iter()
        .flat_map(|&y| gx.iter().map(move |&x| vec![x, y, m2, m3]))
        .collect();
    let score = f.model.scores(&grid);
    let points = test
        .x
        .iter()
        .zip(&test.y)
        .map(|(r, &y)| PlanePoint {
            x: r[0],
            y: r[1],
            good: y > 0,
        })
        .collect();
    let boundaries = f
        .regions
        .evaluations
        .iter()
        .map(|e| Level {
            method: e.region.method,
            rho: e.region.rho,
        })
        .collect();
    Ok(RegionPlaneData {
        source: p.source.clone(),
        grid_x: gx,
        grid_y: gy,
        score,
        std_median: m2,
        iqr_median: m3,
        points,
        boundaries,
        anchors: anchors.map(|a| anchor_rects(a)),
        boxes: Vec::new(),
    })
}

/// The compliant box rule and its calibrated versions (default mode), when they were found.
fn compliant_boxes(results: &crate::results::Results) -> Vec<PlaneBox> {
    let Stage::Done(a) = &results.compliant else {
        return Vec::new();
    };
    let plane = |label: String, r: &crate::results::BoxRule| PlaneBox {
        label,
        lo: [r.lo[0], r.lo[1]],
        hi: [r.hi[0], r.hi[1]],
    };
    let mut out = Vec::new();
    if let Stage::Done(r) = &a.box_rule {
        out.push(plane("compliant box (training part)".into(), r));
    }
    if let Stage::Done(list) = &a.calibrated {
        for c in list {
            out.push(plane(
                format!("box calibrated by {}", c.method.label()),
                &c.rule,
            ));
        }
    }
    out
}

/// The anchors projected on the plane; anchors with the same projection (differing only in their
/// stdsEntropy / iqrsEntropy bounds) share one rectangle.
fn anchor_rects(anchors: &[AnchorsOut]) -> AnchorRects {
    let mut rects: Vec<AnchorRect> = Vec::new();
    let mut other_features = false;
    for a in anchors {
        for r in &a.rules {
            let iv = r.intervals();
            let extra = iv.iter().any(|i| i.feature > 1);
            other_features |= extra;
            let get = |j: usize| {
                iv.iter().find(|i| i.feature == j).map_or(
                    Bounds {
                        lower: None,
                        upper: None,
                    },
                    |i| Bounds {
                        lower: i.lower,
                        upper: i.upper,
                    },
                )
            };
            let (x, y) = (get(0), get(1));
            match rects
                .iter_mut()
                .find(|g| g.method == a.result.method && g.x == x && g.y == y)
            {
                Some(g) => {
                    g.anchors += 1;
                    g.other_bounds |= extra;
                }
                None => rects.push(AnchorRect {
                    method: a.result.method,
                    anchors: 1,
                    x,
                    y,
                    other_bounds: extra,
                }),
            }
        }
    }
    AnchorRects {
        rects,
        other_features,
    }
}

fn rates_of(ds: &Dataset) -> Result<RatesData, Missing> {
    let col = |f: Feature| {
        ds.column(f)
            .map(<[f64]>::to_vec)
            .ok_or_else(|| failed(format!("dataset has no {f:?}")))
    };
    let (sigma, eta, tau) = (
        col(Feature::SafetyMargin)?,
        col(Feature::Eta)?,
        col(Feature::Tau)?,
    );
    let rows: Vec<usize> = (0..ds.len()).collect();
    let flags = |label: Outcome| -> Result<Vec<bool>, Missing> {
        Ok(ds
            .labels(label, LabelMapping::Correct, &rows)
            .map_err(failed)?
            .iter()
            .map(|&v| v < 0)
            .collect())
    };
    let collided = flags(Outcome::Safe)?;
    let deadlocked = if ds.has_counts_for(Outcome::Efficient) {
        Some(flags(Outcome::Efficient)?)
    } else {
        None
    };
    Ok(RatesData {
        sigma,
        eta,
        tau,
        collided,
        deadlocked,
    })
}
