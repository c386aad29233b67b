//! The report of `toposafe design`: `design.md` and the figures of P(target) on 2-D slices of the
//! searched box through the chosen box's centre, with the box and the search runs drawn.

use crate::Figure;
use crate::error::Error;
use crate::plots::{Boundary, Rect, RegionPlane, region_plane};
use pipeline::design::Design;
use std::fmt::Write;

/// Grid points per axis of a slice.
const SLICE_GRID: usize = 41;

/// The box as a rule over the runs-table columns, e.g.
/// `0.1000 <= safety_margin <= 0.1500 and 0.0000 <= eta <= 1.0000`.
///
/// See [`design_markdown`] for an example.
pub fn box_rule(d: &Design) -> String {
    d.dimensions
        .iter()
        .enumerate()
        .map(|(k, dim)| {
            format!(
                "{:.4} <= {} <= {:.4}",
                d.chosen.lo[k], dim.name, d.chosen.hi[k]
            )
        })
        .collect::<Vec<_>>()
        .join(" and ")
}

/// `design.md`: the target, the box as a rule, its verification (pass or fail), the rounds, and
/// what the bound means.
///
/// ```
/// use pipeline::design::{Dimension, DesignOptions, Oracle, design};
/// struct Half(Vec<Dimension>);
/// impl Oracle for Half {
///     fn dimensions(&self) -> &[Dimension] { &self.0 }
///     fn target(&self, x: &[f64], _: u32) -> pipeline::Result<bool> { Ok(x[0] < 0.5) }
///     fn describe(&self) -> String { "x below 0.5".into() }
/// }
/// let o = Half(vec![Dimension { name: "x".into(), unit: "m".into(), from: 0.0, to: 1.0 }]);
/// let opts = DesignOptions { budget: 100, round: 50, verify: 100, ..Default::default() };
/// let d = design(&o, &opts, &pipeline::Silent).unwrap();
/// let md = report::design::design_markdown(&d);
/// assert!(md.contains("**found**") && md.contains("<= x <="), "{md}");
/// ```
pub fn design_markdown(d: &Design) -> String {
    let v = &d.verification;
    let mut s = String::new();
    let _ = writeln!(s, "# Design: {}\n", d.target);
    let _ = writeln!(
        s,
        "Status: **{}**. Box (volume {:.4} of the sampled box):\n\n    {}\n",
        d.status,
        d.chosen.volume,
        box_rule(d)
    );
    let _ = writeln!(
        s,
        "Verification: {} of {} fresh runs drawn uniformly in the box met the target (rate {:.4}); \
         one-sided Clopper-Pearson lower bound {:.4} at {} % confidence, against the required {:.4}: **{}**.\n",
        v.successes,
        v.runs,
        v.rate,
        v.lower_bound,
        v.confidence * 100.0,
        v.required,
        if v.passed { "pass" } else { "fail" }
    );
    let _ = writeln!(
        s,
        "Search: {} runs in {} rounds ({:?}), design seed {}. The surrogate predicted an average rate of {:.4} in the box, \
         so a pass probability of {:.3} for the verification (which needs {} of {} runs to certify {:.2}); the box maximised \
         volume x that probability. {} search runs fell inside it, {} met the target (they sit where the search looked, \
         so their rate is not the box's).\n",
        d.search_runs.len(),
        d.rounds.len(),
        d.options.strategy,
        d.options.seed,
        d.chosen.predicted_rate,
        d.chosen.pass_probability,
        v.needed,
        v.runs,
        v.required,
        d.chosen.search_runs_inside.0,
        d.chosen.search_runs_inside.1
    );
    let _ = writeln!(
        s,
        "| round | runs | met the target | bandwidths |\n|---|---|---|---|"
    );
    for r in &d.rounds {
        let bw = if r.bandwidths.is_empty() {
            "uniform".to_string()
        } else {
            r.bandwidths
                .iter()
                .map(|b| format!("{b}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(s, "| {} | {} | {} | {bw} |", r.round, r.runs, r.positives);
    }
    let _ = writeln!(s, "\nSearched parameters:\n");
    for dim in &d.dimensions {
        let _ = writeln!(
            s,
            "- `{}` ({}): sampled in [{}, {}]",
            dim.name, dim.unit, dim.from, dim.to
        );
    }
    let _ = writeln!(s);
    for n in &d.notes {
        let _ = writeln!(s, "- {n}");
    }
    s
}

/// One figure per pair of searched parameters (none for a single parameter): the surrogate's
/// P(target) on the plane through the box's centre, its 1 - ε and required-rate level sets, the
/// search runs (projected) and the box. Ids `slice_<x>_<y>`.
///
/// ```
/// use pipeline::design::{Dimension, DesignOptions, Oracle, design};
/// struct Disc(Vec<Dimension>);
/// impl Oracle for Disc {
///     fn dimensions(&self) -> &[Dimension] { &self.0 }
///     fn target(&self, x: &[f64], _: u32) -> pipeline::Result<bool> { Ok(x[0] + x[1] < 1.0) }
///     fn describe(&self) -> String { "x + y < 1".into() }
/// }
/// let dim = |n: &str| Dimension { name: n.into(), unit: "s".into(), from: 0.0, to: 1.0 };
/// let o = Disc(vec![dim("x"), dim("y")]);
/// let opts = DesignOptions { budget: 100, round: 50, verify: 100, grid: 8, ..Default::default() };
/// let d = design(&o, &opts, &pipeline::Silent).unwrap();
/// let figs = report::design::slice_figures(&d).unwrap();
/// assert_eq!(figs.len(), 1);
/// assert_eq!(figs[0].id, "slice_x_y");
/// ```
pub fn slice_figures(d: &Design) -> Result<Vec<Figure>, Error> {
    let n = d.dimensions.len();
    if n < 2 {
        return Ok(Vec::new());
    }
    let s = d.surrogate();
    let centre: Vec<f64> = (0..n)
        .map(|k| 0.5 * (d.chosen.unit.lo[k] + d.chosen.unit.hi[k]))
        .collect();
    let grid: Vec<f64> = (0..SLICE_GRID)
        .map(|i| i as f64 / (SLICE_GRID - 1) as f64)
        .collect();
    let mut figs = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let (da, db) = (&d.dimensions[a], &d.dimensions[b]);
            let pts: Vec<Vec<f64>> = grid
                .iter()
                .flat_map(|&v| {
                    let c = centre.clone();
                    grid.iter().map(move |&u| {
                        let mut p = c.clone();
                        p[a] = u;
                        p[b] = v;
                        p
                    })
                })
                .collect();
            let score: Vec<f64> = s.at_all(&pts).iter().map(|e| e.p).collect();
            let gx: Vec<f64> = grid.iter().map(|u| da.at(*u)).collect();
            let gy: Vec<f64> = grid.iter().map(|u| db.at(*u)).collect();
            let runs: Vec<(f64, f64, bool)> = d
                .search_runs
                .iter()
                .map(|r| (r.point[a], r.point[b], r.target))
                .collect();
            let others: Vec<String> = (0..n)
                .filter(|k| *k != a && *k != b)
                .map(|k| {
                    format!(
                        "{} = {:.3}",
                        d.dimensions[k].name,
                        d.dimensions[k].at(centre[k])
                    )
                })
                .collect();
            let input = RegionPlane {
                x_name: &format!("{} ({})", da.name, da.unit),
                y_name: &format!("{} ({})", db.name, db.unit),
                grid_x: &gx,
                grid_y: &gy,
                score: &score,
                boundaries: vec![
                    Boundary {
                        label: format!("P = {:.2} (1 - ε)", d.verification.required),
                        level: d.verification.required,
                    },
                    Boundary {
                        label: format!("P = {:.3} (the level the search follows)", d.required_rate),
                        level: d.required_rate,
                    },
                ],
                points: &runs,
                rects: vec![Rect {
                    label: format!("box ({})", d.status),
                    x: (Some(d.chosen.lo[a]), Some(d.chosen.hi[a])),
                    y: (Some(d.chosen.lo[b]), Some(d.chosen.hi[b])),
                }],
                max_points: 2000,
                point_name: "search run",
            };
            let id = format!("slice_{}_{}", da.name, db.name);
            let title = format!("P(target) over {} and {}", da.name, db.name);
            let caption = format!(
                "The surrogate's P(target) on the plane {}{}: its level sets, the search runs (projected; green met the target) and the chosen box.",
                if others.is_empty() {
                    "of the two parameters"
                } else {
                    "through the box's centre, "
                },
                others.join(", ")
            );
            figs.push(region_plane(&id, &title, &caption, &input)?);
        }
    }
    Ok(figs)
}
