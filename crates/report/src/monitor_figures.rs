//! The figures of a monitor evaluation (`toposafe monitor eval`): lead times at one epsilon and
//! the miss / false-alarm trade-off over the sweep, each monitor (the entropy monitor and its
//! baselines) in its own colour.

use crate::Figure;
use crate::error::Error;
use crate::plots::{Labelled, lead_time_histogram, miss_vs_false_alarms};
use pipeline::monitor::Evaluation;

/// Width (s) of a lead-time bin.
pub const LEAD_BIN_S: f64 = 5.0;

fn monitors(evals: &[Evaluation]) -> Vec<&str> {
    let mut names: Vec<&str> = Vec::new();
    for e in evals {
        if !names.contains(&e.monitor.as_str()) {
            names.push(&e.monitor);
        }
    }
    names
}

/// `lead_time` (at the sweep's epsilon closest to `epsilon`) and `tradeoff`. `what` names the
/// event in captions ("collision", "deadlock", ...). Errors when `evals` is empty.
///
/// ```
/// use pipeline::monitor::{Calibration, Scored, evaluate_scored};
/// let cal = Calibration { n_good: 80, bad_extremes: (0..20).map(|i| Some(i as f64 / 20.0)).collect() };
/// let runs: Vec<Scored> = (0..20)
///     .map(|i| Scored { scores: vec![(5.0, i as f64 / 20.0)], event: Some(40.0), hours: 0.05 })
///     .collect();
/// let evals = evaluate_scored("entropy", &cal, 0.05, &runs, &[0.1, 0.2]);
/// let figs = report::monitor_figures::evaluation_figures(&evals, "collision", 0.1).unwrap();
/// assert_eq!(figs.iter().map(|f| f.id.as_str()).collect::<Vec<_>>(), ["lead_time", "tradeoff"]);
/// ```
pub fn evaluation_figures(
    evals: &[Evaluation],
    what: &str,
    epsilon: f64,
) -> Result<Vec<Figure>, Error> {
    let Some(eps) = evals
        .iter()
        .map(|e| e.epsilon)
        .min_by(|a, b| (a - epsilon).abs().total_cmp(&(b - epsilon).abs()))
    else {
        return Err(Error::data("monitor evaluation", "no evaluation"));
    };
    let names = monitors(evals);
    let leads: Vec<Labelled<f64>> = names
        .iter()
        .filter_map(|&m| {
            evals
                .iter()
                .find(|e| e.monitor == m && e.epsilon == eps)
                .map(|e| Labelled {
                    label: m.to_string(),
                    values: e.lead_times_s.clone(),
                })
        })
        .collect();
    let curves: Vec<Labelled<(f64, f64)>> = names
        .iter()
        .map(|&m| Labelled {
            label: m.to_string(),
            values: evals
                .iter()
                .filter(|e| e.monitor == m)
                .map(|e| (e.false_alarm_rate, e.miss_rate))
                .collect(),
        })
        .collect();
    let mut figs = Vec::new();
    if leads.iter().any(|g| !g.values.is_empty()) {
        figs.push(lead_time_histogram(
            "lead_time",
            &format!("Warning lead time before a {what}, epsilon {eps}"),
            &format!(
                "Time from each monitor's first alarm to the {what}, over the detected events of the evaluation runs, bins of {LEAD_BIN_S} s."
            ),
            &leads,
            LEAD_BIN_S,
        )?);
    }
    let sweep: Vec<String> = evals
        .iter()
        .filter(|e| e.monitor == names[0])
        .map(|e| e.epsilon.to_string())
        .collect();
    figs.push(miss_vs_false_alarms(
        "tradeoff",
        &format!("Missed {what}s against false alarms"),
        &format!(
            "One point per epsilon ({}), one curve per monitor; every monitor's threshold comes from the same calibration rule, lower left is better.",
            sweep.join(", ")
        ),
        &curves,
    )?);
    Ok(figs)
}
