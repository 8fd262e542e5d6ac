//! The native core of the `somkit` Python package: `somkit._native`.
//!
//! Thin bindings over the `somkit` and `somkit-assign` libraries. Arrays come in as numpy
//! arrays (read in place when they are C-contiguous of the right dtype, converted once
//! otherwise), the GIL is released for every piece of real work, and every library error
//! becomes a `somkit.SomkitError` (a `ValueError`). The pure-Python package on top adds the
//! MiniSom-compatible class and the assignment dataclasses.

mod arrays;
mod assign;
mod config;
mod costs;
mod errors;
mod explore;
mod grid;
mod report;
mod schedule;
mod som;

use pyo3::prelude::*;

/// Self-organizing maps and multi-robot task assignment (native core).
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<grid::PyGrid>()?;
    m.add_class::<schedule::PySchedule>()?;
    m.add_class::<som::PySom>()?;
    m.add_class::<report::PyQuality>()?;
    m.add_class::<explore::PyClusters>()?;
    m.add_class::<report::PyEpochReport>()?;
    m.add_class::<report::PyTrainReport>()?;
    m.add("SomkitError", m.py().get_type::<errors::SomkitError>())?;
    errors::install_panic_hook();
    m.add_function(wrap_pyfunction!(errors::_panic, m)?)?;
    assign::register(m)?;
    costs::register(m)?;
    Ok(())
}
