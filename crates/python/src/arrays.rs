//! `entropy` and `features`: persistent entropy of point clouds and the topological features of
//! a positions array, through `pipeline::in_memory` (the code `toposafe entropy` and
//! `toposafe features` run).

use crate::{bridge, errors};
use numpy::{PyArray1, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The entropy options of the Python arguments.
pub fn options(infinite_bar: &str, round: Option<u32>) -> PyResult<pipeline::EntropyOptions> {
    let infinite_bar = match infinite_bar {
        "cap" => pipeline::InfiniteBar::Cap,
        "drop" => pipeline::InfiniteBar::Drop,
        other => {
            return Err(errors::value(format!(
                "infinite_bar {other:?}; expected \"cap\" (the paper's: capped at the cloud's diameter) or \"drop\""
            )));
        }
    };
    if round.is_some_and(|k| k > 15) {
        return Err(errors::value("round must be between 0 and 15 decimals"));
    }
    Ok(pipeline::EntropyOptions {
        infinite_bar,
        round,
    })
}

/// The (outer, inner) sizes and the coordinates of a C-contiguous float64 array of shape
/// (outer, inner, 2); `expected` says the shape in the error.
fn coordinates<'a>(
    points: &'a PyReadonlyArrayDyn<'_, f64>,
    what: &str,
    expected: &str,
) -> PyResult<((usize, usize), &'a [f64])> {
    let shape = points.shape();
    if shape.len() != 3 || shape[2] != 2 {
        return Err(errors::value(format!(
            "{what} of shape {shape:?}; expected {expected}"
        )));
    }
    let xy = points
        .as_slice()
        .map_err(|_| errors::value(format!("{what} must be a C-contiguous float64 array")))?;
    Ok(((shape[0], shape[1]), xy))
}

/// Entropy (nats) of `clouds` clouds of `n` points each, given as an array of shape
/// (clouds, n, 2).
#[pyfunction]
#[pyo3(signature = (points, infinite_bar, round, threads, callback))]
pub fn entropy_batch<'py>(
    py: Python<'py>,
    points: PyReadonlyArrayDyn<'py, f64>,
    infinite_bar: &str,
    round: Option<u32>,
    threads: usize,
    callback: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let opts = options(infinite_bar, round)?;
    let ((clouds, n), xy) = coordinates(
        &points,
        "points",
        "(n, 2) for one cloud or (clouds, n, 2) for a batch",
    )?;
    let values = bridge::run(py, threads, callback.as_ref(), |p| {
        pipeline::in_memory::entropy_batch(xy, clouds, n, &opts, p).map_err(errors::pipeline)
    })?;
    Ok(PyArray1::from_vec(py, values))
}

/// The per-step entropy series of a (steps, agents, 2) array and its statistics (a dict with the
/// runs table's column names).
#[pyfunction]
#[pyo3(signature = (positions, infinite_bar, round))]
pub fn features<'py>(
    py: Python<'py>,
    positions: PyReadonlyArrayDyn<'py, f64>,
    infinite_bar: &str,
    round: Option<u32>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyDict>)> {
    let opts = options(infinite_bar, round)?;
    let ((steps, agents), xy) = coordinates(&positions, "positions", "(steps, agents, 2)")?;
    let (series, s) = bridge::run(py, 1, None, |_| {
        pipeline::in_memory::features_of(xy, steps, agents, &opts).map_err(errors::pipeline)
    })?;
    let stats = PyDict::new(py);
    stats.set_item("steps", s.steps)?;
    // The statistics in the runs table's order and names (its columns from mean_entropy on).
    for (name, v) in vocab::schema::ENTROPY_COLUMNS.iter().zip(s.values()) {
        stats.set_item(*name, v)?;
    }
    Ok((PyArray1::from_vec(py, series), stats))
}
