//! `toposafe._native`: the compiled half of the `toposafe` Python package. Each function wraps
//! one pipeline entry point; the package (`python/toposafe`) adds the DataFrames, the
//! scikit-learn-shaped classes and the tqdm bar. Long calls release the GIL and stop on Ctrl-C
//! (`bridge.rs`); errors are Python exceptions with the CLI's one-line message (`errors.rs`).

mod arrays;
mod bridge;
mod design;
mod errors;
mod estimators;
mod interop;
mod monitor;
mod reproduce;
mod simulate;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("RUNS_COLUMNS", vocab::schema::RUNS_COLUMNS.to_vec())?;
    m.add_function(wrap_pyfunction!(arrays::entropy_batch, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::features, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(estimators::calibrate, m)?)?;
    m.add_function(wrap_pyfunction!(estimators::load_split, m)?)?;
    m.add_function(wrap_pyfunction!(estimators::confusion, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(design::design, m)?)?;
    m.add_function(wrap_pyfunction!(interop::import_navground, m)?)?;
    m.add_function(wrap_pyfunction!(interop::export_navground, m)?)?;
    m.add_function(wrap_pyfunction!(monitor::fit_monitor, m)?)?;
    m.add_function(wrap_pyfunction!(monitor::fit_monitor_dataset, m)?)?;
    m.add_class::<monitor::MonitorModel>()?;
    m.add_class::<monitor::Online>()?;
    m.add_class::<estimators::KernelModel>()?;
    m.add_class::<estimators::Rule>()?;
    m.add_class::<estimators::SkopeModel>()?;
    m.add_class::<estimators::Explainer>()?;
    Ok(())
}
