//! `toposafe monitor`: the online safety monitor (beyond the paper). `fit` simulates training and
//! calibration runs of an experiment and writes a versioned model directory; `eval` replays fresh
//! runs of the same experiment and reports, per epsilon, the miss rate against its guarantee, the
//! false alarms and the lead times. The method is `pipeline::monitor`.

use super::args::LabelArg;
use crate::progress::StageBars;
use anyhow::Result;
use clap::Subcommand;
use pipeline::monitor::{
    DatasetFit, ExperimentFit, MonitorModel, evaluate_dataset, evaluate_experiment,
    evaluations_csv, fit_dataset, fit_experiment,
};
use pipeline::runs::{ConfigSource, Preset};
use std::path::PathBuf;

/// Arguments of `toposafe monitor`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: MonitorCommand,
}

#[derive(Subcommand)]
enum MonitorCommand {
    /// Fit a monitor on simulated runs and calibrate its alarm threshold.
    Fit(FitArgs),
    /// Evaluate a monitor on fresh simulated runs at a sweep of epsilons.
    Eval(EvalArgs),
    /// Monitor one run online: positions in (CSV `step,agent,x,y` or JSON lines), one JSON line
    /// per checkpoint and per state change out.
    Run(RunArgs),
}

/// Arguments of `toposafe monitor run`.
#[derive(clap::Args)]
pub struct RunArgs {
    /// A model directory written by `monitor fit`.
    #[arg(long)]
    model: PathBuf,
    /// Positions file, or `-` for stdin.
    #[arg(long, default_value = "-")]
    input: PathBuf,
    /// Target miss rate of the alarm threshold (default: the model's).
    #[arg(long)]
    epsilon: Option<f64>,
    /// A malformed line is an error (exit 2) instead of being reported and skipped.
    #[arg(long)]
    strict: bool,
    /// Also follow the safety regions of a `toposafe regions --features topological` output
    /// directory: each checkpoint line says whether the running statistics are inside each
    /// region, and a line is written when one changes.
    #[arg(long)]
    regions: Option<PathBuf>,
}

/// Arguments of `toposafe monitor fit`.
#[derive(clap::Args)]
pub struct FitArgs {
    /// Experiment in navground's YAML schema (default: the paper's collision config).
    #[arg(long, conflicts_with_all = ["preset", "dataset"])]
    config: Option<PathBuf>,
    /// Recorded runs instead of simulated ones: a `toposafe simulate --record-positions` run
    /// directory; the first --train runs (default: half) train, the rest calibrate.
    #[arg(long, conflicts_with_all = ["preset", "calib", "steps", "semantics"])]
    dataset: Option<PathBuf>,
    /// One of the paper's configs: collision or deadlock.
    #[arg(long, value_enum)]
    preset: Option<super::simulate::Preset>,
    /// The outcome whose failure is the event: safe (collision), efficient (deadlock), compliant.
    #[arg(long, value_enum)]
    label: LabelArg,
    /// Training runs (seeds 0..N-1; default 500, with --dataset half of the recorded runs).
    #[arg(long)]
    train: Option<u32>,
    /// Calibration runs (the seeds after the training ones; default 500).
    #[arg(long)]
    calib: Option<u32>,
    /// Simulated time between checkpoints, in s (`10`, `10s` or `2.5s`).
    #[arg(long, default_value = "10", value_parser = parse_seconds)]
    every: f64,
    /// Steps of the sliding window of the windowed statistics.
    #[arg(long, default_value_t = 100)]
    window: usize,
    /// Target run-level miss rate: P(event and no alarm before it) <= epsilon.
    #[arg(long, default_value_t = 0.1)]
    epsilon: f64,
    /// Confidence: the miss guarantee holds with probability >= 1 - delta over the calibration runs.
    #[arg(long, default_value_t = 0.05)]
    delta: f64,
    /// Maximal steps per run (overrides the config's).
    #[arg(long)]
    steps: Option<u32>,
    /// navground semantics of the simulated runs: navground-0.2 (default) or navground-0.7 (to
    /// monitor runs of navground 0.7, e.g. with the Python probe `toposafe.navground.Monitor`).
    #[arg(long)]
    semantics: Option<pipeline::Semantics>,
    #[command(flatten)]
    output: Output,
}

/// The threads and the output directory of both subcommands.
#[derive(clap::Args)]
struct Output {
    /// Worker threads (0 = one per CPU).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Output directory (fit: model.json; eval: eval.json, eval.csv); refused if not empty
    /// unless --force.
    #[arg(long)]
    out: PathBuf,
    /// Replace an earlier result in --out (only its own files).
    #[arg(long)]
    force: bool,
}

/// Arguments of `toposafe monitor eval`.
#[derive(clap::Args)]
pub struct EvalArgs {
    /// A model directory written by `monitor fit`.
    #[arg(long)]
    model: PathBuf,
    /// Fresh runs to evaluate on.
    #[arg(long, default_value_t = 1000)]
    runs: u32,
    /// First seed of the fresh runs (default: right after the model's calibration seeds).
    #[arg(long)]
    run_index: Option<u32>,
    /// Replay recorded runs instead of simulating fresh ones: a `toposafe simulate
    /// --record-positions` run directory (all its runs).
    #[arg(long, conflicts_with_all = ["runs", "run_index"])]
    dataset: Option<PathBuf>,
    /// Epsilons to evaluate (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "0.02,0.05,0.1,0.2,0.3")]
    epsilon: Vec<f64>,
    #[command(flatten)]
    output: Output,
}

/// `10`, `10s`, `2.5 s` -> seconds (the checks on the value are the pipeline's).
fn parse_seconds(text: &str) -> std::result::Result<f64, String> {
    let t = text.trim();
    let number = t.strip_suffix('s').unwrap_or(t).trim_end();
    number
        .parse::<f64>()
        .map_err(|_| format!("{text:?}: expected seconds, e.g. 10 or 10s"))
}

pub fn run(args: Args) -> Result<()> {
    match args.command {
        MonitorCommand::Fit(a) => fit(a),
        MonitorCommand::Eval(a) => eval(a),
        MonitorCommand::Run(a) => run_online(a),
    }
}

fn fit(a: FitArgs) -> Result<()> {
    let source = match (&a.config, a.preset) {
        (Some(p), _) => ConfigSource::File(p.clone()),
        (None, Some(super::simulate::Preset::Deadlock)) => ConfigSource::Preset(Preset::Deadlock),
        (None, _) => ConfigSource::Preset(Preset::Collision),
    };
    let opts = ExperimentFit {
        source,
        steps: a.steps,
        semantics: a.semantics,
        label: a.label.into(),
        train: a.train.unwrap_or(500),
        calib: a.calib.unwrap_or(500),
        every_s: a.every,
        window_steps: a.window,
        epsilon: a.epsilon,
        delta: a.delta,
    };
    let dataset = a.dataset.as_ref().map(|dir| DatasetFit {
        dir: dir.clone(),
        label: a.label.into(),
        train: a.train,
        every_s: a.every,
        window_steps: a.window,
        epsilon: a.epsilon,
        delta: a.delta,
    });
    let pool = super::args::thread_pool(a.output.threads)?;
    let bars = StageBars::new();
    crate::rerun::write(
        "monitor fit",
        &a.output.out,
        a.output.force,
        &["model.json"],
        || {
            let model = pool.install(|| match &dataset {
                Some(d) => fit_dataset(d, &bars),
                None => fit_experiment(&opts, &bars),
            })?;
            let th = model.calibration.threshold(model.epsilon, model.delta);
            crate::progress::info(&format!(
                "monitor fit: {} support vectors; {} calibration runs ({} with an event); threshold at epsilon {}: {th:?}",
                model.svm.support.len(),
                model.calibration.n(),
                model.calibration.bad_extremes.len(),
                model.epsilon
            ));
            Ok(vec![("model.json", model.to_json()?.into_bytes())])
        },
    )?;
    crate::progress::info(&format!(
        "model: {}",
        a.output.out.join("model.json").display()
    ));
    Ok(())
}

fn eval(a: EvalArgs) -> Result<()> {
    let model = MonitorModel::load(&a.model)?;
    let run_index = a.run_index.unwrap_or(model.calib_seeds.1);
    let pool = super::args::thread_pool(a.output.threads)?;
    let bars = StageBars::new();
    let what = match model.label.as_str() {
        "safe" => "collision",
        "efficient" => "deadlock",
        _ => "collision or deadlock",
    };
    crate::rerun::write(
        "monitor eval",
        &a.output.out,
        a.output.force,
        &[
            "eval.json",
            "eval.csv",
            "lead_time.png",
            "lead_time.svg",
            "tradeoff.png",
            "tradeoff.svg",
        ],
        || {
            let evals = pool.install(|| match &a.dataset {
                Some(dir) => evaluate_dataset(&model, dir, &a.epsilon, &bars),
                None => evaluate_experiment(&model, a.runs, run_index, &a.epsilon, &bars),
            })?;
            for e in &evals {
                crate::progress::info(&format!(
                    "{:>12} epsilon {}: missed {}/{} runs ({:.3}, {}), false alarms {}/{} good runs, median lead {} s",
                    e.monitor,
                    e.epsilon,
                    e.missed,
                    e.runs,
                    e.miss_rate,
                    if e.guaranteed {
                        format!("bound {:.3}", e.miss_bound)
                    } else {
                        "NO GUARANTEE: too few calibration runs or too many early events for this epsilon".into()
                    },
                    e.false_alarm_runs,
                    e.runs - e.events,
                    e.median_lead_s
                        .map(|v| format!("{v:.1}"))
                        .unwrap_or("-".into())
                ));
            }
            let mut json = serde_json::to_string_pretty(&serde_json::json!({
                "model": a.model.display().to_string(),
                "run_index": if a.dataset.is_some() { serde_json::Value::Null } else { run_index.into() },
                "runs": if a.dataset.is_some() { serde_json::Value::Null } else { a.runs.into() },
                "dataset": a.dataset.as_ref().map(|d| d.display().to_string()),
                "evaluations": evals,
            }))?;
            json.push('\n');
            let mut files = vec![
                ("eval.json", json.into_bytes()),
                ("eval.csv", evaluations_csv(&evals).into_bytes()),
            ];
            let figs = report::monitor_figures::evaluation_figures(&evals, what, model.epsilon)
                .map_err(|e| pipeline::Error::Internal(format!("drawing the figures: {e}")))?;
            for f in figs {
                let (png, svg): (&'static str, &'static str) = match f.id.as_str() {
                    "lead_time" => ("lead_time.png", "lead_time.svg"),
                    _ => ("tradeoff.png", "tradeoff.svg"),
                };
                files.push((png, f.png));
                files.push((svg, f.svg.into_bytes()));
            }
            Ok(files)
        },
    )?;
    crate::progress::info(&format!(
        "evaluation: {}",
        a.output.out.join("eval.csv").display()
    ));
    Ok(())
}

fn run_online(a: RunArgs) -> Result<()> {
    use std::io::{BufRead, Write};
    let model = MonitorModel::load(&a.model)?;
    let mut online = pipeline::monitor::Online::new(&model, a.epsilon)?;
    if let Some(dir) = &a.regions {
        let regions = pipeline::monitor::StreamRegions::load(dir)?;
        for msg in &regions.skipped {
            eprintln!("warning: {msg}");
        }
        online = online.with_regions(regions);
    }
    if online.threshold() == pipeline::monitor::Threshold::Always {
        eprintln!(
            "warning: the model's calibration cannot certify epsilon {} (too few calibration runs, or too many events before the first checkpoint): every checkpoint alarms and the miss rate is not bounded",
            a.epsilon.unwrap_or(model.epsilon)
        );
    }
    let (input, name): (Box<dyn BufRead>, String) = if a.input.as_os_str() == "-" {
        (Box::new(std::io::stdin().lock()), "<stdin>".into())
    } else {
        let f = std::fs::File::open(&a.input).map_err(|e| {
            crate::exit::bad_input_msg(format!("{}: cannot read: {e}", a.input.display()))
        })?;
        (
            Box::new(std::io::BufReader::new(f)),
            a.input.display().to_string(),
        )
    };
    let mut reader = pipeline::monitor::StepReader::new(input, &name, a.strict);
    let mut out = std::io::stdout().lock();
    while let Some(points) = reader.next_step()? {
        for msg in reader.skipped.drain(..) {
            eprintln!("warning: {msg}");
        }
        let step = online.steps();
        if let Some(r) = online.push_step(&points)? {
            let c = &r.checkpoint;
            let mut line = serde_json::json!({
                "step": step,
                "time": c.time,
                "score": c.score,
                "alarm": r.alarm,
            });
            for (name, v) in model.features.iter().zip(&c.features) {
                line[name] = serde_json::json!(v);
            }
            if a.regions.is_some() {
                line["regions"] = r
                    .regions
                    .iter()
                    .map(|(m, inside)| (m.clone(), serde_json::json!(inside)))
                    .collect::<serde_json::Map<_, _>>()
                    .into();
            }
            writeln!(out, "{line}")?;
            for (m, inside) in &r.region_changes {
                writeln!(
                    out,
                    "{}",
                    serde_json::json!({"event": "region", "region": m, "inside": inside, "step": step, "time": c.time})
                )?;
            }
            if r.first_alarm {
                writeln!(
                    out,
                    "{}",
                    serde_json::json!({"event": "alarm", "step": step, "time": c.time})
                )?;
            }
            out.flush()?;
        }
    }
    for msg in reader.skipped.drain(..) {
        eprintln!("warning: {msg}");
    }
    Ok(())
}
