//! `reproduce`: the paper end to end into a folder, through `report::reproduction::reproduce`
//! (the function the CLI's `reproduce` runs), with the package's progress and Ctrl-C.

use crate::{bridge, errors};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use report::reproduction::{Options, reproduce as run_reproduce};

/// Runs a reproduction; returns a dict: `report_dir`, `published`, `resumed`, `seconds`,
/// `failed` (the failed stages) and `summary` (the lines the CLI prints).
#[pyfunction]
#[pyo3(signature = (out, runs, from_published, published_dir, compat, force, threads, split_seed, callback))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    out: std::path::PathBuf,
    runs: Option<u32>,
    from_published: bool,
    published_dir: Option<std::path::PathBuf>,
    compat: Option<&str>,
    force: bool,
    threads: Option<usize>,
    split_seed: u64,
    callback: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let compat = match compat {
        None => vocab::Compat::Correct,
        Some("paper") => vocab::Compat::Paper,
        Some(other) => {
            return Err(errors::value(format!(
                "compat {other:?}; expected None (the correct method) or \"paper\""
            )));
        }
    };
    let opts = Options {
        compat,
        runs,
        threads,
        out,
        from_published: from_published.then_some(published_dir),
        force,
        split_seed,
        command: "toposafe.reproduce (Python)".into(),
    };
    // The reproduction builds its own pool of `threads`.
    let done = bridge::run(py, 0, callback.as_ref(), |p| {
        run_reproduce(&opts, p).map_err(errors::report)
    })?;
    let d = PyDict::new(py);
    d.set_item("report_dir", done.report_dir.clone())?;
    d.set_item("published", done.published)?;
    d.set_item("resumed", done.resumed)?;
    d.set_item("already_complete", done.already_complete)?;
    d.set_item("seconds", done.seconds)?;
    d.set_item(
        "failed",
        done.written
            .failed_stages()
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>(),
    )?;
    d.set_item("summary", done.written.summary_lines(done.seconds))?;
    Ok(d)
}
