//! `toposafe design`: a box of behaviour parameters with a verified target rate, chosen before
//! deployment (the method lives in `pipeline::design`, the report in `report::design`).

use crate::progress::StageBars;
use anyhow::Result;
use pipeline::Semantics;
use pipeline::design::{DesignOptions, SimulatorOracle, Strategy, Target};
use pipeline::runs::{self, ConfigSource, Overrides};
use std::path::PathBuf;

/// The run's good outcome to aim for (+1).
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum Label {
    /// No collision.
    Safe,
    /// No deadlock.
    Efficient,
    /// Neither.
    Compliant,
}

/// Where the search runs go.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum StrategyFlag {
    /// A uniform first round, then runs near the level set.
    Adaptive,
    /// Every run uniform (a plain sweep of the same size).
    Uniform,
}

/// Arguments of `toposafe design`.
#[derive(clap::Args)]
pub struct Args {
    /// Experiment in navground's YAML schema; its sampled HL parameters (safety_margin, eta, tau
    /// with `once: true`) span the searched box.
    #[arg(long, conflicts_with = "preset", required_unless_present = "preset")]
    pub config: Option<PathBuf>,
    /// One of the paper's configs: collision or deadlock.
    #[arg(long, value_enum)]
    pub preset: Option<super::simulate::Preset>,
    /// The good outcome: safe (no collision), efficient (no deadlock) or compliant (neither).
    #[arg(long, value_enum)]
    pub target: Label,
    /// Aim instead for "the run's entropy statistics land inside a region" of this
    /// `toposafe regions --features topological` output (fitted for the same --target).
    #[arg(long, value_name = "DIR", conflicts_with = "rule_from")]
    pub region_from: Option<PathBuf>,
    /// Which region of --region-from: classic, ps or cp.
    #[arg(long, default_value = "cp", value_parser = ["classic", "ps", "cp"])]
    pub region_method: String,
    /// Aim instead for "the run satisfies this rule": the file's first line, over the runs-table
    /// columns (e.g. `median_entropy <= 2.77`, or a skope-rules `RULE k: IF ... THEN ...` line).
    #[arg(long, value_name = "FILE")]
    pub rule_from: Option<PathBuf>,
    /// The box must have a verified target rate of at least 1 - epsilon.
    #[arg(long, default_value_t = 0.1)]
    pub epsilon: f64,
    /// Confidence of the verified (Clopper-Pearson) lower bound.
    #[arg(long, default_value_t = 0.99)]
    pub confidence: f64,
    /// Search simulations.
    #[arg(long, default_value_t = 600)]
    pub budget: usize,
    /// Simulations per round.
    #[arg(long, default_value_t = 100)]
    pub round: usize,
    /// Verification simulations, uniform in the chosen box (on top of --budget).
    #[arg(long, default_value_t = 400)]
    pub verify: usize,
    /// Design seed (points and simulator seeds are drawn from it).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// adaptive (default) or uniform (the sweep baseline).
    #[arg(long, value_enum, default_value = "adaptive")]
    pub strategy: StrategyFlag,
    /// Box edges lie on a grid of this many cells per parameter.
    #[arg(long, default_value_t = 16)]
    pub grid: usize,
    /// Maximal steps per run (overrides the config's).
    #[arg(long)]
    pub steps: Option<u32>,
    /// navground semantics: navground-0.2 (default) or navground-0.7.
    #[arg(long)]
    pub semantics: Option<Semantics>,
    /// Run a config whose keys toposafe does not implement anyway.
    #[arg(long)]
    pub allow_unsupported: bool,
    /// Output folder: design.json, design.md, search_runs.csv, verification_runs.csv, slice
    /// figures (PNG + SVG).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Replace an earlier result in --out (only toposafe's own files).
    #[arg(long)]
    pub force: bool,
    /// Worker threads (0 = one per CPU). Output does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

/// Files `design` owns in --out.
const OWNED: [&str; 11] = [
    "design.json",
    "design.md",
    "search_runs.csv",
    "verification_runs.csv",
    "slice_safety_margin_eta.png",
    "slice_safety_margin_eta.svg",
    "slice_safety_margin_tau.png",
    "slice_safety_margin_tau.svg",
    "slice_eta_tau.png",
    "slice_eta_tau.svg",
    "request.json",
];

pub fn run(a: Args) -> Result<()> {
    let source = match (&a.config, a.preset) {
        (Some(path), _) => ConfigSource::File(path.clone()),
        (None, Some(super::simulate::Preset::Collision)) => {
            ConfigSource::Preset(runs::Preset::Collision)
        }
        (None, _) => ConfigSource::Preset(runs::Preset::Deadlock),
    };
    let e = runs::load_experiment(
        &source,
        Overrides {
            steps: a.steps,
            allow_unsupported: a.allow_unsupported,
            ..Default::default()
        },
    )?;
    for (path, message) in &e.warnings {
        eprintln!("warning: {}: key `{path}`: {message}", e.name);
    }
    let sem = a.semantics.or(e.config.semantics).unwrap_or_default();
    let label = match a.target {
        Label::Safe => vocab::Outcome::Safe,
        Label::Efficient => vocab::Outcome::Efficient,
        Label::Compliant => vocab::Outcome::Compliant,
    };
    let target = Target::of_request(
        label,
        a.region_from
            .as_deref()
            .map(|d| (d, a.region_method.as_str())),
        a.rule_from.as_deref(),
    )?;
    let oracle = SimulatorOracle::new(e.config.clone(), sem, target)
        .map_err(|err| pipeline::Error::BadInput(format!("{}: {err}", e.name)))?;
    let opts = DesignOptions {
        epsilon: a.epsilon,
        confidence: a.confidence,
        budget: a.budget,
        round: a.round,
        verify: a.verify,
        seed: a.seed,
        strategy: match a.strategy {
            StrategyFlag::Adaptive => Strategy::Adaptive,
            StrategyFlag::Uniform => Strategy::Uniform,
        },
        grid: a.grid,
        ..DesignOptions::default()
    };
    let pool = super::args::thread_pool(a.threads)?;
    let bars = StageBars::new();
    let mut summary = None;
    crate::rerun::write("design", &a.out, a.force, &OWNED, || {
        let d = pool.install(|| pipeline::design::design(&oracle, &opts, &bars))?;
        let mut files: Vec<(&'static str, Vec<u8>)> = vec![
            ("design.json", d.to_json()?.into_bytes()),
            (
                "design.md",
                report::design::design_markdown(&d).into_bytes(),
            ),
            ("search_runs.csv", d.runs_csv(false).into_bytes()),
            ("verification_runs.csv", d.runs_csv(true).into_bytes()),
        ];
        let figs = pool
            .install(|| report::design::slice_figures(&d))
            .map_err(|err| pipeline::Error::Internal(format!("drawing the figures: {err}")))?;
        for f in figs {
            // The slice ids are slice_<a>_<b> of the searched HL parameters, all in OWNED.
            let named = |ext: &str| {
                OWNED
                    .iter()
                    .copied()
                    .find(|n| *n == format!("{}.{ext}", f.id))
            };
            if let (Some(png), Some(svg)) = (named("png"), named("svg")) {
                files.push((png, f.png));
                files.push((svg, f.svg.into_bytes()));
            }
        }
        summary = Some(format!(
            "design: {} — box {} (volume {:.4}); verified {} of {} runs, lower bound {:.4} at {} % against {:.4}: {}",
            d.status,
            report::design::box_rule(&d),
            d.chosen.volume,
            d.verification.successes,
            d.verification.runs,
            d.verification.lower_bound,
            d.verification.confidence * 100.0,
            d.verification.required,
            if d.verification.passed {
                "pass"
            } else {
                "fail"
            }
        ));
        Ok(files)
    })?;
    if let Some(s) = summary {
        crate::progress::info(&s);
    }
    crate::progress::info(&format!("design: {}", a.out.join("design.md").display()));
    Ok(())
}
