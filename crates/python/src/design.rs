//! `design`: `pipeline::design` on a config (the function `toposafe design` runs), returned as
//! design.json's text.

use crate::simulate::source;
use crate::{bridge, errors};
use pipeline::design::{DesignOptions, SimulatorOracle, Strategy, Target};
use pipeline::runs::{Overrides, load_experiment};
use pyo3::prelude::*;
use std::path::PathBuf;

/// Designs a box of behaviour parameters; returns design.json's text.
#[pyfunction]
#[pyo3(signature = (kind, value, name, target, region_from, region_method, rule_from, epsilon, confidence, budget, round, verify, seed, strategy, grid, steps, semantics, threads, callback))]
#[allow(clippy::too_many_arguments)]
pub fn design<'py>(
    py: Python<'py>,
    kind: &str,
    value: &str,
    name: &str,
    target: &str,
    region_from: Option<PathBuf>,
    region_method: &str,
    rule_from: Option<PathBuf>,
    epsilon: f64,
    confidence: f64,
    budget: usize,
    round: usize,
    verify: usize,
    seed: u64,
    strategy: &str,
    grid: usize,
    steps: Option<u32>,
    semantics: Option<&str>,
    threads: usize,
    callback: Option<Bound<'py, PyAny>>,
) -> PyResult<String> {
    let label = vocab::Outcome::from_name(target).ok_or_else(|| {
        errors::value(format!(
            "target {target:?}; expected \"safe\", \"efficient\" or \"compliant\""
        ))
    })?;
    let strategy = match strategy {
        "adaptive" => Strategy::Adaptive,
        "uniform" => Strategy::Uniform,
        other => {
            return Err(errors::value(format!(
                "strategy {other:?}; expected \"adaptive\" or \"uniform\""
            )));
        }
    };
    let over = Overrides {
        steps,
        ..Default::default()
    };
    let e = load_experiment(&source(kind, value, name)?, over).map_err(errors::pipeline)?;
    let sem = match semantics {
        Some(s) => s.parse::<pipeline::Semantics>().map_err(errors::value)?,
        None => e.config.semantics.unwrap_or_default(),
    };
    let t = Target::of_request(
        label,
        region_from.as_deref().map(|d| (d, region_method)),
        rule_from.as_deref(),
    )
    .map_err(errors::pipeline)?;
    let oracle = SimulatorOracle::new(e.config.clone(), sem, t)
        .map_err(|err| errors::pipeline(pipeline::Error::BadInput(format!("{}: {err}", e.name))))?;
    let opts = DesignOptions {
        epsilon,
        confidence,
        budget,
        round,
        verify,
        seed,
        strategy,
        grid,
        ..DesignOptions::default()
    };
    let d = bridge::run(py, threads, callback.as_ref(), |p| {
        pipeline::design::design(&oracle, &opts, p).map_err(errors::pipeline)
    })?;
    d.to_json().map_err(errors::pipeline)
}
