//! Task assignment on numpy arrays: robots and targets are `K × 2` and `M × 2` arrays.
//!
//! The functions return plain dicts; the Python module `somkit.assign` turns them into
//! dataclasses.

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use somkit_assign::enumerate::{self, EnumerationOptions};
use somkit_assign::som::{KNeuronParams, KNeuronSom, Scaling};
use somkit_assign::{exact, random, Assignment, Instance, Point};

use crate::arrays::{contiguous, readonly, require_cols, values, Accept};
use crate::errors::{assign_error, guard};

/// Points from a `n × 2` array.
fn points(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<Point>> {
    let layout = "one (x, y) row per point";
    let arr = readonly(contiguous::<f64>(obj, name, 2, layout, Accept::Real)?, name)?;
    require_cols(arr.shape(), 2, name, layout)?;
    Ok(values(&arr)
        .chunks_exact(2)
        .map(|p| Point::new(p[0], p[1]))
        .collect())
}

/// The instance of robots, targets and optional demands.
fn instance(
    robots: &Bound<'_, PyAny>,
    targets: &Bound<'_, PyAny>,
    demands: Option<Vec<usize>>,
) -> PyResult<Instance> {
    let inst = Instance::new(points(robots, "robots")?, points(targets, "targets")?)
        .map_err(assign_error)?;
    match demands {
        Some(d) => inst.with_demands(d).map_err(assign_error),
        None => Ok(inst),
    }
}

/// An assignment as an int64 array.
fn targets_array<'py>(py: Python<'py>, a: &Assignment) -> Bound<'py, PyArray1<i64>> {
    PyArray1::from_vec(py, a.targets().iter().map(|&t| t as i64).collect())
}

/// A polyline as an `n × 2` float64 array.
fn polyline<'py>(py: Python<'py>, pts: &[Point]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = pts.iter().flat_map(|p| [p.x, p.y]).collect();
    PyArray1::from_vec(py, flat).reshape([pts.len(), 2])
}

/// The cheapest assignment: `{"assignment", "cost"}`.
#[pyfunction]
#[pyo3(signature = (robots, targets, demands = None))]
fn assign_exact<'py>(
    py: Python<'py>,
    robots: &Bound<'py, PyAny>,
    targets: &Bound<'py, PyAny>,
    demands: Option<Vec<usize>>,
) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let inst = instance(robots, targets, demands)?;
        let sol = py.detach(|| exact::solve(&inst)).map_err(assign_error)?;
        let d = PyDict::new(py);
        d.set_item("assignment", targets_array(py, &sol.assignment))?;
        d.set_item("cost", sol.cost)?;
        Ok(d)
    })
}

/// The K-neuron SOM of Zhu & Yang (2006); `None` parameters take the library defaults, and
/// `converge=False` runs exactly `max_epochs` epochs.
#[pyfunction]
#[pyo3(signature = (
    robots, targets, demands = None, *, preset = None, beta = None, alpha = None, g0 = None,
    radius = None, eta = None, epsilon = None, converge = true, max_epochs = None,
    scaling = None, seed = 0, record_trajectories = true
))]
#[allow(clippy::too_many_arguments)]
fn assign_som<'py>(
    py: Python<'py>,
    robots: &Bound<'py, PyAny>,
    targets: &Bound<'py, PyAny>,
    demands: Option<Vec<usize>>,
    preset: Option<&str>,
    beta: Option<f64>,
    alpha: Option<f64>,
    g0: Option<f64>,
    radius: Option<f64>,
    eta: Option<f64>,
    epsilon: Option<f64>,
    converge: bool,
    max_epochs: Option<usize>,
    scaling: Option<&str>,
    seed: u64,
    record_trajectories: bool,
) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let mut p = match preset {
            None | Some("paper") | Some("default") => KNeuronParams::default(),
            Some("report") => KNeuronParams::report_preset(),
            Some(other) => {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "unknown preset '{other}': expected 'paper' (the defaults of Zhu & Yang, \
                     as the command line calls them) or 'report'"
                )))
            }
        };
        p.beta = beta.unwrap_or(p.beta);
        p.alpha = alpha.unwrap_or(p.alpha);
        p.g0 = g0.unwrap_or(p.g0);
        p.radius = radius.unwrap_or(p.radius);
        p.eta = eta.unwrap_or(p.eta);
        if let Some(e) = epsilon {
            p.epsilon = Some(e);
        }
        if !converge {
            p.epsilon = None;
        }
        p.max_epochs = max_epochs.unwrap_or(p.max_epochs);
        if let Some(s) = scaling {
            p.scaling = match s {
                "unit_box" | "unitbox" => Scaling::UnitBox,
                "raw" => Scaling::Raw,
                other => {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "unknown scaling '{other}': expected 'unit_box' or 'raw'"
                    )))
                }
            };
        }
        p.seed = seed;
        p.record_trajectories = record_trajectories;
        let inst = instance(robots, targets, demands)?;
        let solver = KNeuronSom::new(p).map_err(assign_error)?;
        let out = py.detach(|| solver.solve(&inst)).map_err(assign_error)?;
        let d = PyDict::new(py);
        d.set_item("assignment", targets_array(py, &out.assignment))?;
        d.set_item("cost", out.cost)?;
        d.set_item("travelled", out.travelled)?;
        d.set_item("epochs", out.epochs)?;
        d.set_item("converged", out.converged)?;
        d.set_item("nearest_feasible", out.nearest_feasible)?;
        let trajectories = out
            .trajectories
            .iter()
            .map(|t| polyline(py, t))
            .collect::<PyResult<Vec<_>>>()?;
        d.set_item("trajectories", trajectories)?;
        match &out.completion {
            Some(c) => {
                let cd = PyDict::new(py);
                cd.set_item("robots_moved", c.robots_moved)?;
                cd.set_item("extra_length", c.extra_length)?;
                d.set_item("completion", cd)?;
            }
            None => d.set_item("completion", py.None())?,
        }
        Ok(d)
    })
}

/// A uniformly random arrangement (among those meeting the demands) and the expected cost
/// of one.
#[pyfunction]
#[pyo3(signature = (robots, targets, seed = 0, demands = None))]
fn assign_random<'py>(
    py: Python<'py>,
    robots: &Bound<'py, PyAny>,
    targets: &Bound<'py, PyAny>,
    seed: u64,
    demands: Option<Vec<usize>>,
) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let inst = instance(robots, targets, demands)?;
        let a = random::random_assignment(&inst, seed).map_err(assign_error)?;
        let expected = random::expected_random_cost(&inst).map_err(assign_error)?;
        let d = PyDict::new(py);
        d.set_item("cost", a.cost(&inst))?;
        d.set_item("assignment", targets_array(py, &a))?;
        d.set_item("expected_cost", expected)?;
        Ok(d)
    })
}

/// Every arrangement: count, min, max, mean, variance, histogram and ranks of `queries`.
#[pyfunction]
#[pyo3(signature = (robots, targets, *, bins = 100, range = None, queries = None, limit = None, demands = None))]
#[allow(clippy::too_many_arguments)]
fn assign_enumerate<'py>(
    py: Python<'py>,
    robots: &Bound<'py, PyAny>,
    targets: &Bound<'py, PyAny>,
    bins: usize,
    range: Option<(f64, f64)>,
    queries: Option<Vec<Vec<usize>>>,
    limit: Option<u128>,
    demands: Option<Vec<usize>>,
) -> PyResult<Bound<'py, PyDict>> {
    guard(|| {
        let inst = instance(robots, targets, demands)?;
        let mut opts = EnumerationOptions::default().bins(bins);
        if let Some((lo, hi)) = range {
            opts = opts.range(lo, hi);
        }
        if let Some(l) = limit {
            opts = opts.limit(l);
        }
        for q in queries.unwrap_or_default() {
            let a = Assignment::new(q);
            a.check(&inst).map_err(assign_error)?;
            opts = opts.query(a);
        }
        let e = py
            .detach(|| enumerate::enumerate(&inst, &opts))
            .map_err(assign_error)?;
        let d = PyDict::new(py);
        d.set_item("count", e.count)?;
        d.set_item("min", e.min)?;
        d.set_item("max", e.max)?;
        d.set_item("mean", e.mean)?;
        d.set_item("variance", e.variance)?;
        d.set_item("std_dev", e.std_dev)?;
        d.set_item("argmin", targets_array(py, &e.argmin))?;
        d.set_item("argmax", targets_array(py, &e.argmax))?;
        d.set_item("resolution", e.resolution)?;
        let h = PyDict::new(py);
        h.set_item("lo", e.histogram.lo)?;
        h.set_item("hi", e.histogram.hi)?;
        h.set_item("counts", PyArray1::from_slice(py, &e.histogram.counts))?;
        h.set_item("edges", PyArray1::from_vec(py, e.histogram.edges()))?;
        h.set_item("underflow", e.histogram.underflow)?;
        h.set_item("overflow", e.histogram.overflow)?;
        d.set_item("histogram", h)?;
        let ranks = e
            .ranks
            .iter()
            .map(|r| {
                let rd = PyDict::new(py);
                rd.set_item("assignment", targets_array(py, &r.assignment))?;
                rd.set_item("cost", r.cost)?;
                rd.set_item("cheaper", r.cheaper)?;
                rd.set_item("equal", r.equal)?;
                rd.set_item("count", r.count)?;
                rd.set_item("percentile", r.percentile())?;
                Ok(rd)
            })
            .collect::<PyResult<Vec<_>>>()?;
        d.set_item("ranks", ranks)?;
        Ok(d)
    })
}

/// The number of arrangements M!·S(K, M), or None when it exceeds 2¹²⁸.
#[pyfunction]
fn arrangement_count(robots: usize, targets: usize) -> PyResult<Option<u128>> {
    guard(|| Ok(enumerate::arrangement_count(robots, targets)))
}

/// Adds the assignment functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(assign_exact, m)?)?;
    m.add_function(wrap_pyfunction!(assign_som, m)?)?;
    m.add_function(wrap_pyfunction!(assign_random, m)?)?;
    m.add_function(wrap_pyfunction!(assign_enumerate, m)?)?;
    m.add_function(wrap_pyfunction!(arrangement_count, m)?)?;
    Ok(())
}
