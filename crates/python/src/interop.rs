//! navground's recording format both ways, through `pipeline::import` and `pipeline::export`
//! (the functions the CLI's `import navground` / `export navground` run).

use crate::{bridge, errors};
use pyo3::prelude::*;
use std::path::PathBuf;

/// Imports a navground data.h5 (or its folder) into the runs-table folder `out`; returns
/// `(import.json's text, already_complete)`.
#[pyfunction]
#[pyo3(signature = (source, out, force, threads, callback))]
pub fn import_navground<'py>(
    py: Python<'py>,
    source: PathBuf,
    out: PathBuf,
    force: bool,
    threads: usize,
    callback: Option<Bound<'py, PyAny>>,
) -> PyResult<(String, bool)> {
    let done = bridge::run(py, threads, callback.as_ref(), |p| {
        pipeline::import::import_navground(&source, &out, force, p).map_err(errors::pipeline)
    })?;
    let json = serde_json::to_string(&done.manifest)
        .map_err(|e| errors::value(format!("import manifest: {e}")))?;
    Ok((json, done.already_complete))
}

/// Exports the `simulate` run directory `run_dir` as the navground recording `out`; returns
/// `(runs, bytes)`.
#[pyfunction]
#[pyo3(signature = (run_dir, out, force, threads, callback))]
pub fn export_navground<'py>(
    py: Python<'py>,
    run_dir: PathBuf,
    out: PathBuf,
    force: bool,
    threads: usize,
    callback: Option<Bound<'py, PyAny>>,
) -> PyResult<(usize, u64)> {
    let done = bridge::run(py, threads, callback.as_ref(), |p| {
        pipeline::export::export_navground(&run_dir, &out, force, p).map_err(errors::pipeline)
    })?;
    Ok((done.runs, done.bytes))
}
