//! Names and values from Python turned into the library's configuration types. The names
//! are the library's own ([`somkit::Named`]).

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use somkit::{
    Init, InitMethod, Kernel, Mode, Named, Neighbourhood, Order, TimeUnit, Topology, VectorDistance,
};

use crate::schedule::PySchedule;

fn unknown(what: &str, name: &str, allowed: &str) -> PyErr {
    PyValueError::new_err(format!(
        "unknown {what} '{name}': expected one of {allowed}"
    ))
}

/// A choice of the library read by any of its names (case, `-`, `_` and spaces aside); an
/// unknown name is a `ValueError` that lists the names.
fn named<T: Named>(name: &str) -> PyResult<T> {
    T::from_name(name).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// "rectangular" or "hexagonal".
pub fn topology(name: &str) -> PyResult<Topology> {
    named(name)
}

/// The name Python sees for a topology.
pub fn topology_name(t: Topology) -> &'static str {
    t.name()
}

/// "euclidean", "manhattan", "chebyshev" or "cosine".
pub fn distance(name: &str) -> PyResult<VectorDistance> {
    named(name)
}

/// The name Python sees for a distance.
pub fn distance_name(d: VectorDistance) -> &'static str {
    d.name()
}

/// A kernel name with an optional cut-off in multiples of σ.
pub fn neighbourhood(name: &str, cutoff: Option<f64>) -> PyResult<Neighbourhood> {
    let h = Neighbourhood::new(named::<Kernel>(name)?);
    match cutoff {
        Some(c) => h.with_cutoff(c).map_err(crate::errors::som_error),
        None => Ok(h),
    }
}

/// "online" or "batch".
pub fn mode(name: &str) -> PyResult<Mode> {
    named(name)
}

/// "shuffled" or "sequential".
pub fn order(name: &str) -> PyResult<Order> {
    named(name)
}

/// "iteration" or "epoch".
pub fn time_unit(name: &str) -> PyResult<TimeUnit> {
    named(name)
}

/// A schedule argument: a [`PySchedule`] or a number (a constant schedule).
pub fn schedule(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<somkit::Schedule> {
    if let Ok(s) = obj.cast::<PySchedule>() {
        return Ok(s.get().inner);
    }
    match obj.extract::<f64>() {
        Ok(v) => Ok(somkit::Schedule::constant(v)),
        Err(_) => Err(PyTypeError::new_err(format!(
            "{name} must be a somkit.Schedule or a number, got {}",
            obj.get_type().name()?
        ))),
    }
}

/// An initialisation: "pca", "uniform", "samples", a number (every weight that value) or
/// a vector (every unit that vector).
pub fn init(obj: &Bound<'_, PyAny>) -> PyResult<Init> {
    if let Ok(name) = obj.extract::<String>() {
        // A constant initialisation is given by its value, not by name.
        return match InitMethod::from_name(&name) {
            Ok(method) if method != InitMethod::Constant => Ok(method.with_value(0.0)),
            _ => Err(unknown(
                "initialisation",
                &name,
                "'pca', 'uniform', 'samples', a number or a vector",
            )),
        };
    }
    if let Ok(v) = obj.extract::<f64>() {
        return Ok(Init::Constant(v as f32));
    }
    let arr = crate::arrays::read_f32(obj, "init", 1, "one value per feature")?;
    Ok(Init::ConstantVector(crate::arrays::values(&arr).to_vec()))
}
