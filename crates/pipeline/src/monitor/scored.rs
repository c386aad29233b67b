//! One run as any monitor scored it (a time series of scores, larger = safer, and its event), the
//! calibration extremes taken from such runs, and the evaluation of a monitor on them at a sweep
//! of epsilons. The entropy monitor and both baselines go through the same code, so their miss
//! rates, false alarms and lead times are counted alike.

use super::data::MonitoredRun;
use super::model::{Calibration, Threshold};
use super::stream::RunReplay;

/// A run scored by a monitor: `(time s, score)` in time order (an alarm at time t fires when
/// the score there is at or below the threshold), its event time, and the hours of simulated
/// time it covers.
#[derive(Debug, Clone, PartialEq)]
pub struct Scored {
    /// (time s, score), in time order.
    pub scores: Vec<(f64, f64)>,
    /// The run's event time (s), None for a good run.
    pub event: Option<f64>,
    /// Simulated hours of the run (steps x time step / 3600).
    pub hours: f64,
}

impl Scored {
    /// The entropy monitor's checkpoints of a replayed run.
    pub fn of_replay(r: &RunReplay, run: &MonitoredRun) -> Scored {
        Scored {
            scores: r
                .checkpoints
                .iter()
                .filter_map(|c| c.score.map(|s| (c.time, s)))
                .collect(),
            event: run.event,
            hours: run_hours(run),
        }
    }

    /// The minimum score strictly before the event (None for a good run or when no score came
    /// before the event).
    pub fn extreme_before_event(&self) -> Option<f64> {
        let t = self.event?;
        self.scores
            .iter()
            .take_while(|(time, _)| *time < t)
            .map(|&(_, s)| s)
            .reduce(f64::min)
    }

    /// Time (s) of the first score that alarms at `threshold`.
    pub fn first_alarm(&self, threshold: Threshold) -> Option<f64> {
        self.scores
            .iter()
            .find(|&&(_, s)| threshold.alarms(s))
            .map(|&(t, _)| t)
    }
}

/// Simulated hours of `run`.
pub(super) fn run_hours(run: &MonitoredRun) -> f64 {
    run.series.len() as f64 * run.time_step / 3600.0
}

impl Calibration {
    /// The calibration extremes of scored runs: good runs counted, each run with an event
    /// contributing its extreme score before the event.
    ///
    /// ```
    /// use pipeline::monitor::{Calibration, Scored};
    /// let good = Scored { scores: vec![(1.0, -5.0)], event: None, hours: 1.0 };
    /// // Scores before the event at 2.5 s: 0.3 and -0.2 (the one at 3 s comes after it).
    /// let bad = Scored { scores: vec![(1.0, 0.3), (2.0, -0.2), (3.0, -9.0)], event: Some(2.5), hours: 1.0 };
    /// let early = Scored { scores: vec![(1.0, 0.3)], event: Some(0.5), hours: 1.0 };
    /// let c = Calibration::of(&[good, bad, early]);
    /// assert_eq!(c, Calibration { n_good: 1, bad_extremes: vec![Some(-0.2), None] });
    /// ```
    pub fn of(runs: &[Scored]) -> Calibration {
        let mut c = Calibration::default();
        for r in runs {
            match r.event {
                None => c.n_good += 1,
                Some(_) => c.bad_extremes.push(r.extreme_before_event()),
            }
        }
        c
    }
}

/// A monitor's record on a set of runs at one epsilon.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Evaluation {
    /// Which monitor: `entropy` (ours), `min_distance` or `params` (the baselines).
    pub monitor: String,
    /// The target miss rate.
    pub epsilon: f64,
    /// The threshold used ("never", "always" or the value).
    pub threshold: String,
    /// False when the threshold is "always": the calibration runs could not certify epsilon (too
    /// few runs for it, or more events before the monitor's first score than epsilon allows);
    /// every run then alarms at its first score and the miss rate is not bounded by epsilon.
    pub guaranteed: bool,
    /// Runs evaluated.
    pub runs: usize,
    /// Runs with an event.
    pub events: usize,
    /// Runs with an event and no alarm strictly before it.
    pub missed: usize,
    /// missed / runs: what epsilon bounds.
    pub miss_rate: f64,
    /// The binomial bound the miss rate may reach by chance: eps + 2.33 sqrt(eps (1 - eps) / n).
    pub miss_bound: f64,
    /// Runs without event that alarmed.
    pub false_alarm_runs: usize,
    /// false_alarm_runs / runs without event (0 when there is none).
    pub false_alarm_rate: f64,
    /// False alarms per hour of simulated time of the runs without event.
    pub false_alarms_per_hour: f64,
    /// Median time (s) from the first alarm to the event, over detected events (None if none).
    pub median_lead_s: Option<f64>,
    /// 10th percentile of the lead time (s).
    pub p10_lead_s: Option<f64>,
    /// Every detected event's lead time (s), ascending.
    pub lead_times_s: Vec<f64>,
}

/// Evaluates one monitor (`name`, thresholds from `calibration` at confidence `delta`) on
/// scored runs at each epsilon.
///
/// ```
/// use pipeline::monitor::{Calibration, Scored, evaluate_scored};
/// // Calibration: 8 good runs, 2 with events whose extremes were 0.1 and 0.4.
/// let cal = Calibration { n_good: 8, bad_extremes: vec![Some(0.1), Some(0.4)] };
/// let runs = [
///     // An event at 30 s, the score drops to 0.2 at 10 s: detected 20 s ahead at threshold 0.4.
///     Scored { scores: vec![(10.0, 0.2), (20.0, 0.9)], event: Some(30.0), hours: 0.01 },
///     // A good run whose score never reaches 0.4.
///     Scored { scores: vec![(10.0, 0.5), (20.0, 0.6)], event: None, hours: 0.01 },
/// ];
/// // eps 0.5, delta 0.2 on n = 10: BinomialCDF(3; 10, 0.5) = 0.172 <= 0.2 < CDF(4) = 0.377,
/// // so r = 4 > the 2 runs with events: no alarm is needed (hand calculation).
/// let e = &evaluate_scored("toy", &cal, 0.2, &runs, &[0.5])[0];
/// assert_eq!((e.threshold.as_str(), e.missed, e.false_alarm_runs), ("never", 1, 0));
/// // eps 0.2: BinomialCDF(0; 10, 0.2) = 0.107 <= 0.2 < CDF(1) = 0.376, r = 1: the worst, 0.4.
/// let e = &evaluate_scored("toy", &cal, 0.2, &runs, &[0.2])[0];
/// assert_eq!((e.threshold.as_str(), e.missed, e.lead_times_s.clone()), ("0.4", 0, vec![20.0]));
/// ```
pub fn evaluate_scored(
    name: &str,
    calibration: &Calibration,
    delta: f64,
    runs: &[Scored],
    epsilons: &[f64],
) -> Vec<Evaluation> {
    epsilons
        .iter()
        .map(|&eps| {
            let th = calibration.threshold(eps, delta);
            let mut leads = Vec::new();
            let (mut events, mut missed, mut false_alarms, mut good, mut good_hours) =
                (0, 0, 0, 0, 0.0);
            for r in runs {
                let alarm = r.first_alarm(th);
                match r.event {
                    Some(t) => {
                        events += 1;
                        match alarm.filter(|&a| a < t) {
                            Some(a) => leads.push(t - a),
                            None => missed += 1,
                        }
                    }
                    None => {
                        good += 1;
                        good_hours += r.hours;
                        if alarm.is_some() {
                            false_alarms += 1;
                        }
                    }
                }
            }
            leads.sort_by(f64::total_cmp);
            let n = runs.len().max(1) as f64;
            let pct =
                |q: f64| (!leads.is_empty()).then(|| vocab::numpy::percentile_sorted(&leads, q));
            Evaluation {
                monitor: name.to_string(),
                epsilon: eps,
                threshold: match th {
                    Threshold::Never => "never".into(),
                    Threshold::Always => "always".into(),
                    Threshold::At(v) => format!("{v}"),
                },
                guaranteed: th != Threshold::Always,
                runs: runs.len(),
                events,
                missed,
                miss_rate: missed as f64 / n,
                miss_bound: eps + 2.33 * (eps * (1.0 - eps) / n).sqrt(),
                false_alarm_runs: false_alarms,
                false_alarm_rate: if good == 0 {
                    0.0
                } else {
                    false_alarms as f64 / good as f64
                },
                false_alarms_per_hour: if good_hours > 0.0 {
                    false_alarms as f64 / good_hours
                } else {
                    0.0
                },
                median_lead_s: pct(50.0),
                p10_lead_s: pct(10.0),
                lead_times_s: leads,
            }
        })
        .collect()
}

/// `eval.csv`: one row per monitor and epsilon (empty lead cells when nothing was detected).
///
/// ```
/// use pipeline::monitor::{Calibration, Scored, evaluate_scored, evaluations_csv};
/// let cal = Calibration { n_good: 1, bad_extremes: vec![] };
/// let runs = [Scored { scores: vec![(1.0, 0.0)], event: None, hours: 1.0 }];
/// let csv = evaluations_csv(&evaluate_scored("toy", &cal, 0.5, &runs, &[0.5]));
/// assert_eq!(csv.lines().nth(1), Some("toy,0.5,never,true,1,0,0,0,1.665,0,0,0,,"));
/// ```
pub fn evaluations_csv(evals: &[Evaluation]) -> String {
    let mut csv = String::from(
        "monitor,epsilon,threshold,guaranteed,runs,events,missed,miss_rate,miss_bound,false_alarm_runs,false_alarm_rate,false_alarms_per_hour,median_lead_s,p10_lead_s\n",
    );
    let opt = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
    for e in evals {
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            e.monitor,
            e.epsilon,
            e.threshold,
            e.guaranteed,
            e.runs,
            e.events,
            e.missed,
            e.miss_rate,
            e.miss_bound,
            e.false_alarm_runs,
            e.false_alarm_rate,
            e.false_alarms_per_hour,
            opt(e.median_lead_s),
            opt(e.p10_lead_s)
        ));
    }
    csv
}
