//! The pipeline's and the report's errors as Python exceptions, with the CLI's one-line message:
//! bad input -> `ValueError` (`FileNotFoundError` when a named file does not exist), a cancelled
//! call -> `KeyboardInterrupt`, anything else -> `RuntimeError`.

use pyo3::PyErr;
use pyo3::exceptions::{PyFileNotFoundError, PyKeyboardInterrupt, PyRuntimeError, PyValueError};

/// The text the OS gives a missing file, as `std::io::Error` formats it (ENOENT).
const NOT_FOUND: &str = "No such file or directory (os error 2)";

/// A pipeline error as a Python exception.
pub fn pipeline(e: pipeline::Error) -> PyErr {
    match e {
        pipeline::Error::BadInput(m) if m.contains(NOT_FOUND) => PyFileNotFoundError::new_err(m),
        pipeline::Error::BadInput(m) => PyValueError::new_err(m),
        pipeline::Error::Cancelled => PyKeyboardInterrupt::new_err("cancelled"),
        pipeline::Error::Internal(m) => PyRuntimeError::new_err(m),
    }
}

/// A report error as a Python exception (its pipeline errors as [`pipeline`]).
pub fn report(e: report::Error) -> PyErr {
    match e {
        report::Error::Pipeline(p) | report::Error::Write(p) => pipeline(p),
        other => PyRuntimeError::new_err(other.to_string()),
    }
}

/// A bad argument of a binding (shape, dtype, option value) as `ValueError`.
pub fn value(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}
