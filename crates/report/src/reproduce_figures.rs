//! The figures of a reproduction, drawn from their data
//! ([`pipeline::reproduce::figure_data::FigureData`], computed by the pipeline): pair plots,
//! example runs, the safety regions with their anchors, and event rates against the behaviour
//! parameters. This module only chooses titles, captions and labels and draws; [`figures`] is
//! its entry point.

use crate::Figure;
use crate::plots::{self, Boundary, Outcome as PlotOutcome, PairPlot, Rect, RegionPlane, Series};
use crate::reproduction::FigureSlot;
use crate::results::{Method, Stage, Target};
use pipeline::reproduce::figure_data::{
    Bounds, ExampleRun, FigureData, MiddleStep, PairPlotData, RatesData, RegionPlaneData,
};
use pipeline::reproduce::specs::SimSet;

/// A slot from the figure's data: `draw` when there is data (a drawing error fails the figure),
/// else the data's reason.
fn slot<T>(
    title: &str,
    data: &Stage<T>,
    draw: impl FnOnce(&T) -> Result<Figure, crate::Error>,
) -> FigureSlot {
    FigureSlot {
        title: title.to_string(),
        figure: match data {
            Stage::Done(d) => match draw(d) {
                Ok(f) => Stage::Done(f),
                Err(e) => Stage::Failed(e.to_string()),
            },
            Stage::NotRun(r) => Stage::NotRun(r.clone()),
            Stage::Failed(r) => Stage::Failed(r.clone()),
        },
    }
}

/// Every figure of the report, in order, drawn from `data`.
///
/// ```
/// use pipeline::reproduce::figure_data::FigureData;
/// use pipeline::results::Stage;
/// let data = FigureData {
///     pair_plots: vec![],
///     example_runs: Stage::NotRun("no example run found in the datasets".into()),
///     middle_step: Stage::NotRun("no example run found in the datasets".into()),
///     regions: vec![],
///     rates: vec![],
/// };
/// let slots = report::reproduce_figures::figures(&data);
/// assert_eq!(slots.len(), 2);
/// assert_eq!(slots[0].title, "Persistent entropy of example runs");
/// ```
pub fn figures(data: &FigureData) -> Vec<FigureSlot> {
    let mut out = Vec::new();
    for f in &data.pair_plots {
        let title = format!("Entropy statistics by class, target {}", f.target.name());
        out.push(slot(&title, &f.data, |d| pair_plot(f.target, d, &title)));
    }
    out.push(slot(
        "Persistent entropy of example runs",
        &data.example_runs,
        |runs| entropy_series(runs),
    ));
    out.push(slot(
        "Point cloud, barcode and persistence diagram of one step",
        &data.middle_step,
        cloud_barcode,
    ));
    for f in &data.regions {
        let title = format!("Safety regions, target {}", f.target.name());
        out.push(slot(&title, &f.data, |d| region_plane(f.target, d, &title)));
    }
    for f in &data.rates {
        let title = match f.config {
            SimSet::Deadlock => "Event rates against σ, η, τ: deadlock config (σ ≤ 0.5 m)",
            _ => "Event rates against σ, η, τ: collision config (σ ≤ 0.1 m)",
        };
        out.push(slot(title, &f.data, |d| rates(f.config, d, title)));
    }
    out
}

fn pair_plot(target: Target, d: &PairPlotData, title: &str) -> Result<Figure, crate::Error> {
    let bad = target.bad_outcome();
    let id = format!("pairplot_{}", target.name());
    plots::pair_plot(
        &id,
        title,
        &format!(
            "Pairwise scatter plots of the four entropy statistics over all {} runs of the dataset \
             ({}), green = +1 (no {bad}), red = −1 ({bad}); the scatter panels show at most 1500 \
             runs per class (every k-th), the diagonal shows per-class Gaussian KDEs (Scott's \
             factor, as scipy) of all runs. Compare the paper's Fig. 6.",
            d.good.len(),
            d.source
        ),
        &PairPlot {
            features: d
                .columns
                .iter()
                .map(|c| (c.name.as_str(), c.values.as_slice()))
                .collect(),
            good: &d.good,
            good_label: &format!("no {bad}"),
            bad_label: bad,
            max_points_per_class: 1500,
        },
    )
}

fn entropy_series(runs: &[ExampleRun]) -> Result<Figure, crate::Error> {
    let series: Vec<Series> = runs
        .iter()
        .map(|r| Series {
            label: format!(
                "run {} ({}: {} collision records, {} deadlocked agents, σ = {:.3} m)",
                r.seed, r.kind, r.collision_records, r.deadlocked_agents, r.safety_margin
            ),
            values: r.entropy.clone(),
        })
        .collect();
    plots::entropy_series(
        "entropy_series",
        "Persistent entropy per step of example runs",
        "H0 Vietoris-Rips persistent entropy (infinite bar capped at the diameter, rounded to 4 decimals) at every recorded step, of example runs re-simulated here with positions (navsim, navground 0.2.2 semantics, the same seeds as the datasets). A deadlocked run may end early (navground stops when every agent is stuck).",
        "persistent entropy (nats)",
        &series,
    )
}

fn cloud_barcode(m: &MiddleStep) -> Result<Figure, crate::Error> {
    plots::cloud_barcode(
        "cloud_barcode",
        &format!("Run {}, middle step", m.seed),
        "The 20 robots' positions at the middle recorded step of the collision-free example run, the H0 barcode of their Vietoris-Rips filtration (finite bars = Euclidean MST edge lengths; the infinite bar capped at the cloud's diameter, as the paper does) and the persistence diagram. Compare the paper's Fig. 3.",
        &m.points,
        &m.deaths,
        m.diameter,
        m.entropy,
    )
}

/// At most this many anchor rectangles are drawn per region figure.
const MAX_RECTS: usize = 8;

fn bound_text(name: &str, b: Bounds) -> Option<String> {
    match (b.lower, b.upper) {
        (Some(l), Some(u)) => Some(format!("{l:.2} < {name} <= {u:.2}")),
        (Some(l), None) => Some(format!("{name} > {l:.2}")),
        (None, Some(u)) => Some(format!("{name} <= {u:.2}")),
        (None, None) => None,
    }
}

fn region_plane(target: Target, d: &RegionPlaneData, title: &str) -> Result<Figure, crate::Error> {
    let boundaries = d
        .boundaries
        .iter()
        .map(|b| Boundary {
            label: match b.method {
                Method::Classic => "classic SVM boundary".to_string(),
                m => format!("{} boundary", m.label()),
            },
            level: b.rho,
        })
        .collect();
    let groups = d.anchors.as_ref().map_or(&[][..], |a| &a.rects[..]);
    let mut other_features = d.anchors.as_ref().is_some_and(|a| a.other_features);
    let shown_groups = groups.len().min(MAX_RECTS);
    let rects: Vec<Rect> = groups
        .iter()
        .take(MAX_RECTS)
        .map(|g| {
            let proj: Vec<String> = [
                bound_text("meanEntropy", g.x),
                bound_text("medianEntropy", g.y),
            ]
            .into_iter()
            .flatten()
            .collect();
            let proj = if proj.is_empty() {
                "no bound in this plane".to_string()
            } else {
                proj.join(" and ")
            };
            let n = g.anchors;
            Rect {
                label: format!(
                    "{}: {n} anchor{}: {proj}{}",
                    g.method.label(),
                    if n == 1 { "" } else { "s" },
                    if g.other_bounds {
                        " (+ std/IQR bounds)"
                    } else {
                        ""
                    }
                ),
                x: (g.x.lower, g.x.upper),
                y: (g.y.lower, g.y.upper),
            }
        })
        .collect();
    if groups.len() > shown_groups {
        other_features = true;
    }
    let finite = |v: f64| v.is_finite().then_some(v);
    let mut rects = rects;
    rects.extend(d.boxes.iter().map(|b| Rect {
        label: b.label.clone(),
        x: (finite(b.lo[0]), finite(b.hi[0])),
        y: (finite(b.lo[1]), finite(b.hi[1])),
    }));
    let box_note = if d.boxes.is_empty() {
        String::new()
    } else {
        " The compliant box rules (table compliant_box) are drawn as rectangles: the box fitted on the training part and the boxes calibrated by PS and CP.".to_string()
    };
    let anchor_note = match d.anchors {
        None => "Anchors: not run.".to_string(),
        Some(_) if rects.is_empty() => "No border anchor with output +1.".to_string(),
        Some(_) if other_features => format!("Rectangles: the anchors' bounds on meanEntropy and medianEntropy, anchors with the same bounds in this plane merged (their bounds on the other two features are not drawn){}.", if groups.len() > shown_groups { format!("; the first {shown_groups} of {} rectangles are drawn", groups.len()) } else { String::new() }),
        Some(_) => "Rectangles: the anchors of the border points (each the region of the plane its rule covers).".to_string(),
    };
    let points: Vec<(f64, f64, bool)> = d.points.iter().map(|p| (p.x, p.y, p.good)).collect();
    let (m2, m3) = (d.std_median, d.iqr_median);
    plots::region_plane(
        &format!("regions_{}", target.name()),
        title,
        &format!(
            "Test points ({}) in the meanEntropy-medianEntropy plane, green = +1, red = −1 (labels as \
             the SVM saw them). Lines: where the SVM score ρ̄ equals each method's ρ_ε (the region is \
             the side with larger score), evaluated on a {}×{} grid with stdsEntropy = {m2:.4} and \
             iqrsEntropy = {m3:.4} fixed at their test medians, so a point's colour and side can \
             disagree when its other two features are far from those medians. {anchor_note}{box_note}",
            d.source,
            d.grid_x.len(),
            d.grid_y.len()
        ),
        &RegionPlane {
            x_name: "meanEntropy",
            y_name: "medianEntropy",
            grid_x: &d.grid_x,
            grid_y: &d.grid_y,
            score: &d.score,
            boundaries,
            points: &points,
            rects,
            max_points: 1000,
            point_name: "test point",
        },
    )
}

fn rates(config: SimSet, d: &RatesData, title: &str) -> Result<Figure, crate::Error> {
    let mut outcomes = vec![PlotOutcome {
        name: "collision (≥ 1 contact step)",
        happened: &d.collided,
    }];
    if let Some(dl) = &d.deadlocked {
        outcomes.push(PlotOutcome {
            name: "deadlock (≥ 1 agent stuck)",
            happened: dl,
        });
    }
    let id = match config {
        SimSet::Deadlock => "rates_deadlock_config",
        _ => "rates_collision_config",
    };
    plots::rates_vs_params(
        id,
        title,
        &format!(
            "Fraction of the {} runs with each event, in 10 equal-width bins of each parameter \
             (σ = safety margin in m, η and τ in s).",
            d.collided.len()
        ),
        &[
            ("σ, safety margin (m)", &d.sigma[..]),
            ("η (s)", &d.eta[..]),
            ("τ (s)", &d.tau[..]),
        ],
        &outcomes,
        10,
    )
}
