//! Names and values from Python turned into the library's configuration types.

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use somkit::{Init, Kernel, Mode, Neighbourhood, Order, TimeUnit, Topology, VectorDistance};

use crate::schedule::PySchedule;

/// Lower-case with `-` and spaces read as `_`, so "Mexican-Hat" and "mexican_hat" agree.
fn normalise(name: &str) -> String {
    name.trim().to_ascii_lowercase().replace(['-', ' '], "_")
}

fn unknown(what: &str, name: &str, allowed: &str) -> PyErr {
    PyValueError::new_err(format!(
        "unknown {what} '{name}': expected one of {allowed}"
    ))
}

/// "rectangular" or "hexagonal".
pub fn topology(name: &str) -> PyResult<Topology> {
    match normalise(name).as_str() {
        "rectangular" | "rect" => Ok(Topology::Rectangular),
        "hexagonal" | "hex" => Ok(Topology::Hexagonal),
        _ => Err(unknown("topology", name, "'rectangular', 'hexagonal'")),
    }
}

/// The name Python sees for a topology.
pub fn topology_name(t: Topology) -> &'static str {
    match t {
        Topology::Rectangular => "rectangular",
        Topology::Hexagonal => "hexagonal",
    }
}

/// "euclidean", "manhattan", "chebyshev" or "cosine".
pub fn distance(name: &str) -> PyResult<VectorDistance> {
    match normalise(name).as_str() {
        "euclidean" => Ok(VectorDistance::Euclidean),
        "manhattan" => Ok(VectorDistance::Manhattan),
        "chebyshev" => Ok(VectorDistance::Chebyshev),
        "cosine" => Ok(VectorDistance::Cosine),
        _ => Err(unknown(
            "distance",
            name,
            "'euclidean', 'manhattan', 'chebyshev', 'cosine'",
        )),
    }
}

/// The name Python sees for a distance.
pub fn distance_name(d: VectorDistance) -> &'static str {
    match d {
        VectorDistance::Euclidean => "euclidean",
        VectorDistance::Manhattan => "manhattan",
        VectorDistance::Chebyshev => "chebyshev",
        VectorDistance::Cosine => "cosine",
    }
}

/// A kernel name with an optional cut-off in multiples of σ.
pub fn neighbourhood(name: &str, cutoff: Option<f64>) -> PyResult<Neighbourhood> {
    let kernel = match normalise(name).as_str() {
        "gaussian" => Kernel::Gaussian,
        "bubble" => Kernel::Bubble,
        "mexican_hat" => Kernel::MexicanHat,
        "triangle" => Kernel::Triangle,
        _ => {
            return Err(unknown(
                "neighbourhood",
                name,
                "'gaussian', 'bubble', 'mexican_hat', 'triangle'",
            ))
        }
    };
    let h = Neighbourhood::new(kernel);
    match cutoff {
        Some(c) => h.with_cutoff(c).map_err(crate::errors::som_error),
        None => Ok(h),
    }
}

/// "online" or "batch".
pub fn mode(name: &str) -> PyResult<Mode> {
    match normalise(name).as_str() {
        "online" => Ok(Mode::Online),
        "batch" => Ok(Mode::Batch),
        _ => Err(unknown("training mode", name, "'online', 'batch'")),
    }
}

/// "shuffled" or "sequential".
pub fn order(name: &str) -> PyResult<Order> {
    match normalise(name).as_str() {
        "shuffled" | "random" => Ok(Order::Shuffled),
        "sequential" => Ok(Order::Sequential),
        _ => Err(unknown(
            "presentation order",
            name,
            "'shuffled', 'sequential'",
        )),
    }
}

/// "iteration" or "epoch".
pub fn time_unit(name: &str) -> PyResult<TimeUnit> {
    match normalise(name).as_str() {
        "iteration" | "iterations" => Ok(TimeUnit::Iteration),
        "epoch" | "epochs" => Ok(TimeUnit::Epoch),
        _ => Err(unknown("time unit", name, "'iteration', 'epoch'")),
    }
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
        return match normalise(&name).as_str() {
            "pca" | "linear" => Ok(Init::Pca),
            "uniform" | "random" => Ok(Init::Uniform),
            "samples" | "sample" => Ok(Init::Samples),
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
