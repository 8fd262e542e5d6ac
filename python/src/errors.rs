//! How library errors reach Python.
//!
//! Every error of the SOM and assignment libraries becomes a [`SomkitError`], a subclass
//! of `ValueError` carrying the library's message, so `except ValueError` catches it.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    somkit,
    SomkitError,
    PyValueError,
    "An error reported by the somkit library (invalid data, parameters or model files). \
     A subclass of ValueError."
);

/// A SOM library error as a Python exception.
pub fn som_error(e: somkit::SomError) -> PyErr {
    SomkitError::new_err(e.to_string())
}

/// An assignment library error as a Python exception.
pub fn assign_error(e: somkit_assign::AssignError) -> PyErr {
    SomkitError::new_err(e.to_string())
}
