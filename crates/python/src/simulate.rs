//! `simulate`: a navground experiment (a file, YAML text or a preset) run in memory through
//! `pipeline::in_memory::simulate_runs`, returned as the runs table's columns and, when asked,
//! each run's positions.

use crate::{bridge, errors};
use numpy::{PyArray1, PyArrayMethods};
use pipeline::in_memory::{Column, runs_columns, simulate_runs};
use pipeline::runs::{ConfigSource, Overrides, Preset, load_experiment};
use pyo3::prelude::*;
use pyo3::types::PyList;

/// The config source of the package's (kind, value): `"path"`, `"yaml"` (a YAML or JSON string,
/// named `name`) or `"preset"`.
pub(crate) fn source(kind: &str, value: &str, name: &str) -> PyResult<ConfigSource> {
    Ok(match kind {
        "path" => ConfigSource::File(value.into()),
        "yaml" => ConfigSource::Text {
            yaml: value.to_string(),
            name: name.to_string(),
        },
        "preset" => ConfigSource::Preset(match value {
            "collision" => Preset::Collision,
            "deadlock" => Preset::Deadlock,
            other => {
                return Err(errors::value(format!(
                    "unknown preset {other:?}; expected \"collision\" (sigma_max 0.1) or \"deadlock\" (sigma_max 0.5)"
                )));
            }
        }),
        other => return Err(errors::value(format!("unknown config kind {other:?}"))),
    })
}

/// Columns `[(name, array)]` of the runs table, the positions (one float32 array of shape
/// (steps, agents, 2) per run) or None, and the config's warnings (ignored keys).
type Simulated<'py> = (
    Vec<(&'static str, Bound<'py, PyAny>)>,
    Option<Bound<'py, PyList>>,
    Vec<String>,
);

/// Simulates an experiment.
#[pyfunction]
#[pyo3(signature = (kind, value, name, runs, run_index, threads, semantics, steps, record_positions, allow_unsupported, callback))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    kind: &str,
    value: &str,
    name: &str,
    runs: Option<u32>,
    run_index: Option<u32>,
    threads: usize,
    semantics: Option<&str>,
    steps: Option<u32>,
    record_positions: bool,
    allow_unsupported: bool,
    callback: Option<Bound<'py, PyAny>>,
) -> PyResult<Simulated<'py>> {
    let source = source(kind, value, name)?;
    let over = Overrides {
        runs,
        run_index,
        steps,
        allow_unsupported,
    };
    let experiment = load_experiment(&source, over).map_err(errors::pipeline)?;
    let sem = match semantics {
        Some(s) => s.parse::<pipeline::Semantics>().map_err(errors::value)?,
        None => experiment.config.semantics.unwrap_or_default(),
    };
    let cfg = &experiment.config;
    let results = bridge::run(py, threads, callback.as_ref(), |p| {
        simulate_runs(cfg, sem, record_positions, p).map_err(errors::pipeline)
    })?;
    let (rows, positions): (Vec<_>, Vec<_>) = results.into_iter().unzip();
    let columns = runs_columns(&rows)
        .into_iter()
        .map(|(name, col)| {
            let array = match col {
                Column::Int(v) => PyArray1::from_vec(py, v).into_any(),
                Column::Float(v) => PyArray1::from_vec(py, v).into_any(),
            };
            (name, array)
        })
        .collect();
    let positions = if record_positions {
        let list = PyList::empty(py);
        for pos in positions.into_iter().flatten() {
            let (steps, agents) = (pos.steps(), pos.agents);
            let flat: Vec<f32> = pos.xy.into_iter().flatten().collect();
            list.append(PyArray1::from_vec(py, flat).reshape([steps, agents, 2])?)?;
        }
        Some(list)
    } else {
        None
    };
    let warnings = experiment
        .warnings
        .iter()
        .map(|(path, message)| format!("{}: key `{path}`: {message}", experiment.name))
        .collect();
    Ok((columns, positions, warnings))
}
