//! The figures of a reproduction, drawn from the pipeline's analysis: pair plots, example runs,
//! the safety regions with their anchors, and event rates against the behaviour parameters.

use crate::Figure;
use crate::plots::{self, Boundary, Outcome as PlotOutcome, PairPlot, Rect, RegionPlane, Series};
use crate::reproduction::FigureSlot;
use navsim::{ExperimentConfig, Semantics};
use pipeline::Progress;
use pipeline::reproduce::anchors::AnchorsOut;
use pipeline::reproduce::specs::SimSet;
use pipeline::reproduce::{Fitted, Prepared};
use pipeline::results::{Features, Method, MethodLabel, Missing, Stage, Target};
use safety::{Dataset, Feature, LabelMapping, Outcome, ScoreModel};

const ENTROPY_NAMES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];
const ENTROPY_FEATURES: [Feature; 4] = [
    Feature::MeanEntropy,
    Feature::MedianEntropy,
    Feature::StdEntropy,
    Feature::IqrEntropy,
];

fn slot(title: &str, f: std::result::Result<Figure, Missing>) -> FigureSlot {
    FigureSlot {
        title: title.to_string(),
        figure: Stage::from_result(f),
    }
}

/// A figure that cannot be drawn for want of data.
fn not_run(reason: &str) -> Missing {
    Missing::NotRun(reason.to_string())
}

/// A figure whose data or drawing failed.
fn failed(e: impl std::fmt::Display) -> Missing {
    Missing::Failed(e.to_string())
}

/// Every figure of the report, in order.
pub fn figures(
    prepared: &[Prepared],
    fitted: &[std::result::Result<(Fitted, String), Missing>],
    anchors: &[std::result::Result<Vec<AnchorsOut>, Missing>],
    pb: &dyn Progress,
) -> Vec<FigureSlot> {
    let mut out = Vec::new();
    // Pair plots (the paper's Fig. 6), one per target, on the whole dataset.
    for target in [Target::Safe, Target::Efficient, Target::Compliant] {
        let title = format!("Entropy statistics by class, target {}", target.name());
        let f = prepared
            .iter()
            .find(|p| p.spec.target == target && p.spec.features == Features::Topological)
            .ok_or_else(|| not_run("no topological experiment for this target"))
            .and_then(|p| pair_plot_of(p, &title));
        out.push(slot(&title, f));
        pb.inc(1);
    }
    // Example runs: per-step entropy series and one step's barcode.
    let (series, cloud) = example_runs(prepared);
    out.push(slot("Persistent entropy of example runs", series));
    pb.inc(1);
    out.push(slot(
        "Point cloud, barcode and persistence diagram of one step",
        cloud,
    ));
    pb.inc(1);
    // Safety regions in the meanEntropy-medianEntropy plane.
    for ((p, fit), anch) in prepared.iter().zip(fitted).zip(anchors) {
        if p.spec.features != Features::Topological {
            continue;
        }
        let title = format!("Safety regions, target {}", p.spec.target.name());
        let f = match fit {
            Ok((f, _)) => region_figure(p, f, anch.as_ref().ok(), &title),
            Err(e) => Err(e.after("no SVM: ")),
        };
        out.push(slot(&title, f));
    }
    pb.inc(1);
    // Event rates against the behaviour parameters.
    for (which, title) in [
        (
            SimSet::Collision,
            "Event rates against σ, η, τ: collision config (σ ≤ 0.1 m)",
        ),
        (
            SimSet::Deadlock,
            "Event rates against σ, η, τ: deadlock config (σ ≤ 0.5 m)",
        ),
    ] {
        let f = prepared
            .iter()
            .find(|p| p.spec.sim == which)
            .ok_or_else(|| not_run("no dataset"))
            .and_then(|p| rates_figure(&p.dataset, which, title));
        out.push(slot(title, f));
    }
    pb.inc(1);
    out
}

fn pair_plot_of(p: &Prepared, title: &str) -> std::result::Result<Figure, Missing> {
    let ds = &p.dataset;
    let rows: Vec<usize> = (0..ds.len()).collect();
    let y = ds
        .labels(p.spec.label(), LabelMapping::Correct, &rows)
        .map_err(failed)?;
    let good: Vec<bool> = y.iter().map(|&v| v > 0).collect();
    let mut cols: Vec<(&str, &[f64])> = Vec::new();
    for (name, f) in ENTROPY_NAMES.iter().zip(ENTROPY_FEATURES) {
        cols.push((
            name,
            ds.column(f)
                .ok_or_else(|| failed(format!("dataset has no {name}")))?,
        ));
    }
    let bad = p.spec.target.bad_outcome();
    let id = format!("pairplot_{}", p.spec.target.name());
    plots::pair_plot(
        &id,
        title,
        &format!(
            "Pairwise scatter plots of the four entropy statistics over all {} runs of the dataset \
             ({}), green = +1 (no {bad}), red = −1 ({bad}); the scatter panels show at most 1500 \
             runs per class (every k-th), the diagonal shows per-class Gaussian KDEs (Scott's \
             factor, as scipy) of all runs. Compare the paper's Fig. 6.",
            ds.len(),
            p.source
        ),
        &PairPlot {
            features: cols,
            good: &good,
            good_label: &format!("no {bad}"),
            bad_label: bad,
            max_points_per_class: 1500,
        },
    )
    .map_err(failed)
}

/// Re-simulates three example runs (first collision-free and first collision run of the collision
/// dataset, first deadlock run of the deadlock dataset) with positions, for the per-step figures.
fn example_runs(
    prepared: &[Prepared],
) -> (
    std::result::Result<Figure, Missing>,
    std::result::Result<Figure, Missing>,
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
    let mut series = Vec::new();
    let mut cloud: Option<(Vec<[f64; 2]>, u32)> = None;
    for (sim, label, good, what, cfg) in picks {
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
            let k = (points.len() / 2) as u32;
            cloud = Some((points[k as usize].clone(), seed));
        }
        series.push(Series {
            label: format!(
                "run {seed} ({what}: {} collision records, {} deadlocked agents, σ = {:.3} m)",
                outcome.collisions.len(),
                outcome.deadlocks,
                outcome.params.safety_margin
            ),
            values,
        });
    }
    let series_fig = if series.is_empty() {
        Err(not_run("no example run found in the datasets"))
    } else {
        plots::entropy_series(
            "entropy_series",
            "Persistent entropy per step of example runs",
            "H0 Vietoris-Rips persistent entropy (infinite bar capped at the diameter, rounded to 4 decimals) at every recorded step, of example runs re-simulated here with positions (navsim, navground 0.2.2 semantics, the same seeds as the datasets). A deadlocked run may end early (navground stops when every agent is stuck).",
            "persistent entropy (nats)",
            &series,
        )
        .map_err(failed)
    };
    let cloud_fig = match cloud {
        None => Err(not_run("no example run found in the datasets")),
        Some((pts, seed)) => {
            let bc = topo::h0_barcode(&pts);
            let deaths: Vec<f64> = bc.finite.iter().map(|b| b.death).collect();
            let pe = topo::persistent_entropy(&pts, &opts);
            plots::cloud_barcode(
                "cloud_barcode",
                &format!("Run {seed}, middle step"),
                "The 20 robots' positions at the middle recorded step of the collision-free example run, the H0 barcode of their Vietoris-Rips filtration (finite bars = Euclidean MST edge lengths; the infinite bar capped at the cloud's diameter, as the paper does) and the persistence diagram. Compare the paper's Fig. 3.",
                &pts,
                &deaths,
                bc.diameter,
                pe,
            )
            .map_err(failed)
        }
    };
    (series_fig, cloud_fig)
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

fn region_figure(
    p: &Prepared,
    f: &Fitted,
    anchors: Option<&Vec<AnchorsOut>>,
    title: &str,
) -> std::result::Result<Figure, Missing> {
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
    const N: usize = 90;
    let gx = plots::kde::linspace(x0, x1, N);
    let gy = plots::kde::linspace(y0, y1, N);
    let grid: Vec<Vec<f64>> = gy
        .iter()
        .flat_map(|&y| gx.iter().map(move |&x| vec![x, y, m2, m3]))
        .collect();
    let score = f.model.scores(&grid);
    let points: Vec<(f64, f64, bool)> = test
        .x
        .iter()
        .zip(&test.y)
        .map(|(r, &y)| (r[0], r[1], y > 0))
        .collect();
    let boundaries = f
        .regions
        .evaluations
        .iter()
        .map(|e| Boundary {
            label: match e.region.method {
                Method::Classic => "classic SVM boundary".to_string(),
                m => format!("{} boundary", m.label()),
            },
            level: e.region.rho,
        })
        .collect();
    // Anchors projected on the plane; anchors with the same projection (differing only in their
    // stdsEntropy / iqrsEntropy bounds) share one rectangle.
    type Bounds = (Option<f64>, Option<f64>);
    let mut groups: Vec<(Method, Bounds, Bounds, usize, bool)> = Vec::new();
    let mut other_features = false;
    for a in anchors.into_iter().flatten() {
        for r in &a.rules {
            let iv = r.intervals();
            let extra = iv.iter().any(|i| i.feature > 1);
            other_features |= extra;
            let get = |j: usize| {
                iv.iter()
                    .find(|i| i.feature == j)
                    .map_or((None, None), |i| (i.lower, i.upper))
            };
            let (x, y) = (get(0), get(1));
            match groups
                .iter_mut()
                .find(|g| g.0 == a.result.method && g.1 == x && g.2 == y)
            {
                Some(g) => {
                    g.3 += 1;
                    g.4 |= extra;
                }
                None => groups.push((a.result.method, x, y, 1, extra)),
            }
        }
    }
    let bound_text = |name: &str, (lo, hi): Bounds| match (lo, hi) {
        (Some(l), Some(u)) => Some(format!("{l:.2} < {name} <= {u:.2}")),
        (Some(l), None) => Some(format!("{name} > {l:.2}")),
        (None, Some(u)) => Some(format!("{name} <= {u:.2}")),
        (None, None) => None,
    };
    const MAX_RECTS: usize = 8;
    let shown_groups = groups.len().min(MAX_RECTS);
    let rects: Vec<Rect> = groups
        .iter()
        .take(MAX_RECTS)
        .map(|(method, x, y, n, extra)| {
            let proj: Vec<String> = [
                bound_text("meanEntropy", *x),
                bound_text("medianEntropy", *y),
            ]
            .into_iter()
            .flatten()
            .collect();
            let proj = if proj.is_empty() {
                "no bound in this plane".to_string()
            } else {
                proj.join(" and ")
            };
            Rect {
                label: format!(
                    "{}: {n} anchor{}: {proj}{}",
                    method.label(),
                    if *n == 1 { "" } else { "s" },
                    if *extra { " (+ std/IQR bounds)" } else { "" }
                ),
                x: *x,
                y: *y,
            }
        })
        .collect();
    if groups.len() > shown_groups {
        other_features = true;
    }
    let anchor_note = match anchors {
        None => "Anchors: not run.".to_string(),
        Some(_) if rects.is_empty() => "No border anchor with output +1.".to_string(),
        Some(_) if other_features => format!("Rectangles: the anchors' bounds on meanEntropy and medianEntropy, anchors with the same bounds in this plane merged (their bounds on the other two features are not drawn){}.", if groups.len() > shown_groups { format!("; the first {shown_groups} of {} rectangles are drawn", groups.len()) } else { String::new() }),
        Some(_) => "Rectangles: the anchors of the border points (each the region of the plane its rule covers).".to_string(),
    };
    plots::region_plane(
        &format!("regions_{}", p.spec.target.name()),
        title,
        &format!(
            "Test points ({}) in the meanEntropy-medianEntropy plane, green = +1, red = −1 (labels as \
             the SVM saw them). Lines: where the SVM score ρ̄ equals each method's ρ_ε (the region is \
             the side with larger score), evaluated on a {N}×{N} grid with stdsEntropy = {m2:.4} and \
             iqrsEntropy = {m3:.4} fixed at their test medians, so a point's colour and side can \
             disagree when its other two features are far from those medians. {anchor_note}",
            p.source
        ),
        &RegionPlane {
            x_name: "meanEntropy",
            y_name: "medianEntropy",
            grid_x: &gx,
            grid_y: &gy,
            score: &score,
            boundaries,
            points: &points,
            rects,
            max_points: 1000,
        },
    )
    .map_err(failed)
}

fn rates_figure(ds: &Dataset, which: SimSet, title: &str) -> std::result::Result<Figure, Missing> {
    let col = |f: Feature| {
        ds.column(f)
            .ok_or_else(|| failed(format!("dataset has no {f:?}")))
    };
    let (sigma, eta, tau) = (
        col(Feature::SafetyMargin)?,
        col(Feature::Eta)?,
        col(Feature::Tau)?,
    );
    let rows: Vec<usize> = (0..ds.len()).collect();
    let flags = |label: Outcome| -> std::result::Result<Vec<bool>, Missing> {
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
    let mut outcomes = vec![PlotOutcome {
        name: "collision (≥ 1 contact step)",
        happened: &collided,
    }];
    if let Some(d) = &deadlocked {
        outcomes.push(PlotOutcome {
            name: "deadlock (≥ 1 agent stuck)",
            happened: d,
        });
    }
    let id = match which {
        SimSet::Deadlock => "rates_deadlock_config",
        _ => "rates_collision_config",
    };
    plots::rates_vs_params(
        id,
        title,
        &format!(
            "Fraction of the {} runs with each event, in 10 equal-width bins of each parameter \
             (σ = safety margin in m, η and τ in s).",
            ds.len()
        ),
        &[
            ("σ, safety margin (m)", sigma),
            ("η (s)", eta),
            ("τ (s)", tau),
        ],
        &outcomes,
        10,
    )
    .map_err(failed)
}
