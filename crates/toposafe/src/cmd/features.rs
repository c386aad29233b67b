//! `toposafe features`: per-step persistent entropy of a recorded positions file and the run's
//! statistics (the paper's topological features), in the paper's mode by default.

use super::entropy::{InfiniteBarArg, parse_finite, parse_index, read_csv};
use crate::exit::bad_input_msg;
use crate::output::write_atomic;
use anyhow::Result;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use topo::{EntropyOptions, SeriesStats, series_stats};

/// Arguments of `toposafe features`.
#[derive(clap::Args)]
pub struct Args {
    /// Positions file: CSV with header `step,agent,x,y`, one robot position per row; every step
    /// must hold agents 0..n-1 exactly once, steps numbered 0, 1, 2, ...
    #[arg(long, value_name = "FILE")]
    pub positions: PathBuf,
    /// Write DIR/entropy.csv (`step,entropy`) and DIR/summary.json; without it the summary JSON
    /// goes to stdout and no entropy series is written.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Cap the infinite bar at the cloud's diameter (paper), or drop it.
    #[arg(long, value_enum, default_value = "cap")]
    pub infinite_bar: InfiniteBarArg,
    /// Round each per-step entropy to K decimals (numpy's rule; default 4, the paper's).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(0..=15), conflicts_with = "no_round")]
    pub round: Option<u32>,
    /// Keep full precision per step.
    #[arg(long)]
    pub no_round: bool,
}

/// Loads a positions file as one point per agent (in agent order) per step (steps 0, 1, ...):
/// CSV `step,agent,x,y`, or navsim's compact binary (recognised by its magic header
/// `NAVPOS1\0`, see `navsim::positions`). Errors are bad input naming the file and line (CSV) or
/// byte offset (binary).
pub fn load_positions(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let mut head = [0u8; 8];
    let is_compact = std::fs::File::open(path)
        .and_then(|mut f| std::io::Read::read_exact(&mut f, &mut head))
        .is_ok()
        && &head == navsim::positions::MAGIC;
    if is_compact {
        load_positions_compact(path)
    } else {
        load_positions_csv(path)
    }
}

fn load_positions_compact(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let file = path.display();
    let bytes =
        std::fs::read(path).map_err(|e| bad_input_msg(format!("{file}: cannot read: {e}")))?;
    let positions = navsim::positions::read_compact(&mut bytes.as_slice())
        .map_err(|e| bad_input_msg(format!("{file}: compact positions file: {e}")))?;
    if positions.agents == 0 || positions.steps() == 0 {
        return Err(bad_input_msg(format!(
            "{file}: compact positions file holds no positions"
        )));
    }
    let header = navsim::positions::MAGIC.len() + 8;
    for (i, xy) in positions.xy.iter().enumerate() {
        if !(xy[0].is_finite() && xy[1].is_finite()) {
            let (step, agent) = (i / positions.agents, i % positions.agents);
            return Err(bad_input_msg(format!(
                "{file}: byte {}: step {step}, agent {agent}: coordinate is not a finite number",
                header + i * 8
            )));
        }
    }
    Ok((0..positions.steps())
        .map(|k| {
            positions
                .step(k)
                .iter()
                .map(|p| [f64::from(p[0]), f64::from(p[1])])
                .collect()
        })
        .collect())
}

fn load_positions_csv(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let file = path.display();
    let rows = read_csv(path, &["step", "agent", "x", "y"])?;
    // step -> (agent, point, line)
    let mut by_step: BTreeMap<u64, Vec<(u64, [f64; 2], u64)>> = BTreeMap::new();
    for row in &rows {
        let step = parse_index(path, row, 0, "step")?;
        let agent = parse_index(path, row, 1, "agent")?;
        let p = [
            parse_finite(path, row, 2, "x")?,
            parse_finite(path, row, 3, "y")?,
        ];
        by_step.entry(step).or_default().push((agent, p, row.line));
    }
    let n_agents = by_step.values().map(Vec::len).max().unwrap_or(0) as u64;
    let mut steps = Vec::with_capacity(by_step.len());
    for (k, (step, mut agents)) in by_step.into_iter().enumerate() {
        let expected = k as u64;
        if step != expected {
            return Err(bad_input_msg(format!(
                "{file}: step {expected} is missing (steps must run 0, 1, 2, ...; next found is {step})"
            )));
        }
        agents.sort_by_key(|a| (a.0, a.2));
        for w in agents.windows(2) {
            if w[0].0 == w[1].0 {
                return Err(bad_input_msg(format!(
                    "{file}: line {}: duplicate row for step {step}, agent {} (first at line {})",
                    w[1].2, w[0].0, w[0].2
                )));
            }
        }
        if let Some(missing) = (0..n_agents)
            .zip(&agents)
            .find(|(i, a)| *i != a.0)
            .map(|(i, _)| i)
        {
            return Err(bad_input_msg(format!(
                "{file}: step {step} has no row for agent {missing} (every step needs agents 0..{})",
                n_agents - 1
            )));
        }
        if (agents.len() as u64) < n_agents {
            return Err(bad_input_msg(format!(
                "{file}: step {step} has no row for agent {} (every step needs agents 0..{})",
                agents.len(),
                n_agents - 1
            )));
        }
        steps.push(agents.into_iter().map(|a| a.1).collect());
    }
    Ok(steps)
}

/// `summary.json`: the statistics of the per-step entropy series (keys in this order; NaN, e.g.
/// the kurtosis of a constant series, is written as null).
#[derive(Serialize)]
struct Summary {
    steps: usize,
    mean_entropy: f64,
    median_entropy: f64,
    std_entropy: f64,
    iqr_entropy: f64,
    range_entropy: f64,
    p10_entropy: f64,
    p25_entropy: f64,
    p75_entropy: f64,
    p90_entropy: f64,
    kurtosis_entropy: f64,
    skewness_entropy: f64,
    acf1_entropy: f64,
}

impl From<SeriesStats> for Summary {
    fn from(s: SeriesStats) -> Self {
        Summary {
            steps: s.steps,
            mean_entropy: s.mean,
            median_entropy: s.median,
            std_entropy: s.std,
            iqr_entropy: s.iqr,
            range_entropy: s.range,
            p10_entropy: s.p10,
            p25_entropy: s.p25,
            p75_entropy: s.p75,
            p90_entropy: s.p90,
            kurtosis_entropy: s.kurtosis,
            skewness_entropy: s.skewness,
            acf1_entropy: s.acf1,
        }
    }
}

pub fn run(args: Args) -> Result<()> {
    let positions = load_positions(&args.positions)?;
    let opts = EntropyOptions {
        infinite_bar: args.infinite_bar.into(),
        round: if args.no_round {
            None
        } else {
            Some(args.round.unwrap_or(4))
        },
    };
    let mut ws = topo::EntropyWorkspace::new();
    let series: Vec<f64> = positions
        .iter()
        .map(|pts| ws.persistent_entropy(pts, &opts))
        .collect();
    let mut summary = serde_json::to_string_pretty(&Summary::from(series_stats(&series)))?;
    summary.push('\n');
    match &args.out {
        None => print!("{summary}"),
        Some(dir) => {
            let mut csv = String::from("step,entropy\n");
            for (k, pe) in series.iter().enumerate() {
                writeln!(csv, "{k},{pe}")?;
            }
            write_atomic(&dir.join("entropy.csv"), csv.as_bytes())?;
            write_atomic(&dir.join("summary.json"), summary.as_bytes())?;
        }
    }
    Ok(())
}
