//! `somkit.Som`: a self-organizing map, its training, and what a trained map does.

use std::ops::ControlFlow;

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyTuple};
use rayon::prelude::*;
use somkit::{EpochReport, MissingPolicy, Observer, Record, Samples, Som, TrainConfig, VectorDistance};

use crate::arrays::{read_f32, values};
use crate::config;
use crate::errors::{guard, som_error, SomkitError};
use crate::explore;
use crate::grid::PyGrid;
use crate::report::{PyQuality, PyTrainReport};

/// Units × dimension above which the distances to one sample are computed in parallel.
const PARALLEL_DISTANCES: usize = 1 << 18;

/// A self-organizing map: a grid, a codebook of `units × dim` float32 weights and the
/// distance used to find best-matching units.
///
/// Data passed to any method is an `N × dim` array. A C-contiguous float32 array is read
/// in place; any other real dtype or layout is converted once per call. NaN is an error
/// unless `allow_missing=True`, which treats it as a missing component. The GIL is
/// released while the map trains or searches best-matching units.
#[pyclass(name = "Som", module = "somkit")]
#[derive(Clone)]
pub struct PySom {
    pub inner: Som,
}

/// Best-matching units (int64) and their distances (float64), one per sample.
type UnitsAndDistances<'py> = (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<f64>>);

/// Label classes and the `units × classes` vote counts.
type ClassesAndCounts<'py> = (Vec<String>, Bound<'py, PyArray2<u64>>);

/// Checked samples from a borrowed buffer.
fn samples(values: &[f32], dim: usize, allow_missing: bool) -> somkit::Result<Samples<'_>> {
    Samples::checked(values, dim, MissingPolicy::allowing(allow_missing))
}

/// Refuses a sample with an infinite component, a NaN unless `allow_missing`, or a finite
/// component beyond `somkit::data::max_magnitude(x.len())`, where squared distances could
/// overflow.
fn check_sample(x: &[f32], allow_missing: bool) -> PyResult<()> {
    let bound = somkit::data::max_magnitude(x.len());
    let bad = x
        .iter()
        .position(|v| v.abs() > bound || (v.is_nan() && !allow_missing));
    match bad {
        None => Ok(()),
        Some(c) if x[c].is_nan() => Err(SomkitError::new_err(format!(
            "x has a missing value (NaN) at component {c}; pass allow_missing=True to skip \
             missing components"
        ))),
        Some(c) if x[c].is_infinite() => Err(SomkitError::new_err(format!(
            "x has an infinite value at component {c}"
        ))),
        Some(c) => Err(SomkitError::new_err(format!(
            "x has the value {:e} at component {c}, beyond ±{bound:e}, the largest magnitude \
             for data of dimension {} (squared distances must stay finite in float32): \
             rescale the data",
            x[c],
            x.len()
        ))),
    }
}

/// The shape of a 2-D data array as (rows, columns).
fn rows_cols(shape: &[usize]) -> (usize, usize) {
    (shape[0], shape[1])
}

/// Stops training between epochs when Python has a pending signal (Ctrl-C).
#[derive(Default)]
struct Interrupt {
    error: Option<PyErr>,
}

impl Observer for Interrupt {
    fn on_epoch(&mut self, _report: &EpochReport) -> ControlFlow<()> {
        Python::attach(|py| match py.check_signals() {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        })
    }
}

/// Training options shared by `train` and `train_presentations`.
struct Options<'a, 'py> {
    learning_rate: Option<&'a Bound<'py, PyAny>>,
    radius: Option<&'a Bound<'py, PyAny>>,
    neighbourhood: &'a str,
    cutoff: Option<f64>,
    time_unit: Option<&'a str>,
}

impl Options<'_, '_> {
    /// Applies the options to a configuration.
    fn apply(&self, mut c: TrainConfig) -> PyResult<TrainConfig> {
        if let Some(lr) = self.learning_rate {
            c = c.learning_rate(config::schedule(lr, "learning_rate")?);
        }
        if let Some(r) = self.radius {
            c = c.radius(config::schedule(r, "radius")?);
        }
        c = c.neighbourhood(config::neighbourhood(self.neighbourhood, self.cutoff)?);
        if let Some(t) = self.time_unit {
            c = c.time_unit(config::time_unit(t)?);
        }
        Ok(c)
    }
}

impl PySom {
    fn wrap(inner: Som) -> Self {
        PySom { inner }
    }

    /// A copy with another vector distance (the codebook is copied).
    fn with_distance_of(&self, distance: VectorDistance) -> Som {
        self.inner.clone().with_distance(distance)
    }
}

#[pymethods]
impl PySom {
    /// A map on `grid` with the given `units × dim` codebook.
    #[new]
    #[pyo3(signature = (grid, codebook, distance = "euclidean"))]
    fn new(grid: &PyGrid, codebook: &Bound<'_, PyAny>, distance: &str) -> PyResult<Self> {
        guard(|| {
            let cb = read_f32(codebook, "codebook", 2, "units × dim")?;
            let (units, dim) = rows_cols(cb.shape());
            if units != grid.inner.len() {
                return Err(PyValueError::new_err(format!(
                    "codebook has {units} rows but the grid has {} units",
                    grid.inner.len()
                )));
            }
            let som = Som::new(grid.inner, dim, values(&cb).to_vec()).map_err(som_error)?;
            Ok(Self::wrap(som.with_distance(config::distance(distance)?)))
        })
    }

    /// A map on `grid` initialised from `data`.
    ///
    /// `init` is "pca" (the plane of the two leading principal components, scaled by the
    /// square roots of their eigenvalues), "uniform" (random in the data's bounding box),
    /// "samples" (random samples), a number (every weight that value) or a vector (every
    /// unit that vector). `seed` fixes the random initialisations.
    #[staticmethod]
    #[pyo3(signature = (grid, data, init = None, seed = 0, distance = "euclidean", allow_missing = false))]
    fn initialised(
        py: Python<'_>,
        grid: &PyGrid,
        data: &Bound<'_, PyAny>,
        init: Option<&Bound<'_, PyAny>>,
        seed: u64,
        distance: &str,
        allow_missing: bool,
    ) -> PyResult<Self> {
        guard(|| {
            let init = match init {
                Some(obj) => config::init(obj)?,
                None => somkit::Init::Pca,
            };
            let distance = config::distance(distance)?;
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let g = grid.inner;
            let som = py
                .detach(|| {
                    let data = samples(x, dim, allow_missing)?;
                    Som::initialised(g, &data, &init, seed)
                })
                .map_err(som_error)?;
            Ok(Self::wrap(som.with_distance(distance)))
        })
    }

    /// Reads a map saved with `save` (or by the somkit library and command line).
    #[staticmethod]
    fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        guard(|| {
            let som = py.detach(|| Som::load(&path)).map_err(som_error)?;
            Ok(Self::wrap(som))
        })
    }

    /// Reads a map from the bytes of `to_bytes`.
    #[staticmethod]
    fn from_bytes(data: &[u8]) -> PyResult<Self> {
        guard(|| Ok(Self::wrap(Som::from_bytes(data).map_err(som_error)?)))
    }

    /// Writes the map (grid, distance, codebook bit for bit, label votes) to `path`.
    fn save(&self, py: Python<'_>, path: std::path::PathBuf) -> PyResult<()> {
        guard(|| {
            let som = &self.inner;
            py.detach(|| som.save(&path)).map_err(som_error)
        })
    }

    /// The map in the versioned, checksummed model format.
    fn to_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        guard(|| Ok(PyBytes::new(py, &self.inner.to_bytes())))
    }

    /// Pickling goes through the model format.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        guard(|| {
            let from_bytes = py.get_type::<PySom>().getattr("from_bytes")?;
            let args = PyTuple::new(py, [self.to_bytes(py)?])?;
            PyTuple::new(py, [from_bytes, args.into_any()])
        })
    }

    /// An independent copy of the map.
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    /// The grid.
    #[getter]
    fn grid(&self) -> PyGrid {
        PyGrid {
            inner: *self.inner.grid(),
        }
    }

    /// Dimension of the codebook vectors.
    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// Number of units.
    #[getter]
    fn units(&self) -> usize {
        self.inner.units()
    }

    /// The distance used to find best-matching units: "euclidean", "manhattan",
    /// "chebyshev" or "cosine". Settable.
    #[getter]
    fn get_distance(&self) -> &'static str {
        config::distance_name(self.inner.distance())
    }

    #[setter]
    fn set_distance(&mut self, name: &str) -> PyResult<()> {
        guard(|| {
            let d = config::distance(name)?;
            self.inner = self.with_distance_of(d);
            Ok(())
        })
    }

    /// A copy of the codebook, a `units × dim` float32 array. Assign a new array of the
    /// same shape to replace it (label votes are kept).
    #[getter]
    fn get_codebook<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        guard(|| {
            PyArray1::from_slice(py, self.inner.codebook())
                .reshape([self.inner.units(), self.inner.dim()])
        })
    }

    #[setter]
    fn set_codebook(&mut self, codebook: &Bound<'_, PyAny>) -> PyResult<()> {
        guard(|| {
            let cb = read_f32(codebook, "codebook", 2, "units × dim")?;
            let shape = rows_cols(cb.shape());
            if shape != (self.inner.units(), self.inner.dim()) {
                return Err(PyValueError::new_err(format!(
                    "codebook must have shape ({}, {}), got ({}, {})",
                    self.inner.units(),
                    self.inner.dim(),
                    shape.0,
                    shape.1
                )));
            }
            let mut som = Som::new(*self.inner.grid(), self.inner.dim(), values(&cb).to_vec())
                .map_err(som_error)?
                .with_distance(self.inner.distance());
            if let Some(labels) = self.inner.labels() {
                som.set_labels(labels.clone()).map_err(som_error)?;
            }
            self.inner = som;
            Ok(())
        })
    }

    /// The codebook vector of one unit (a copy).
    fn weights<'py>(&self, py: Python<'py>, unit: usize) -> PyResult<Bound<'py, PyArray1<f32>>> {
        guard(|| {
            if unit >= self.inner.units() {
                return Err(PyIndexError::new_err(format!(
                    "unit {unit} is out of range for a map of {} units",
                    self.inner.units()
                )));
            }
            Ok(PyArray1::from_slice(py, self.inner.weights(unit)))
        })
    }

    /// Trains the map on `data` (an `N × dim` array).
    ///
    /// `mode` is "online" (sample by sample: w ← w + α(t)·h(d, σ(t))·(x − w)) or "batch"
    /// (Kohonen's batch map: every epoch each unit becomes the h-weighted mean of the
    /// data). `learning_rate` (online only) and `radius` are `Schedule`s or numbers;
    /// by default α falls linearly from 0.5 to 0.01 and σ from half the larger grid side
    /// to 1. `neighbourhood` is "gaussian", "bubble", "mexican_hat" or "triangle", with an
    /// optional `cutoff` in multiples of σ. `order` is "shuffled" (a new seeded permutation
    /// each epoch) or "sequential". `time_unit` is "iteration" (online default: t counts
    /// presentations) or "epoch". With `start_epoch`/`stop_epoch` only those epochs of the
    /// run are trained, so a run can be split and resumed with identical results.
    /// `record_quality` and `record_distortion` measure the map after every epoch.
    #[pyo3(signature = (
        data, epochs, *, mode = "online", learning_rate = None, radius = None,
        neighbourhood = "gaussian", cutoff = None, order = "shuffled", time_unit = None,
        seed = 0, record_quality = false, record_distortion = false, allow_missing = false,
        start_epoch = None, stop_epoch = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn train(
        &mut self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        epochs: usize,
        mode: &str,
        learning_rate: Option<&Bound<'_, PyAny>>,
        radius: Option<&Bound<'_, PyAny>>,
        neighbourhood: &str,
        cutoff: Option<f64>,
        order: &str,
        time_unit: Option<&str>,
        seed: u64,
        record_quality: bool,
        record_distortion: bool,
        allow_missing: bool,
        start_epoch: Option<usize>,
        stop_epoch: Option<usize>,
    ) -> PyResult<PyTrainReport> {
        guard(|| {
            let base = match config::mode(mode)? {
                somkit::Mode::Online => TrainConfig::online(epochs),
                somkit::Mode::Batch => TrainConfig::batch(epochs),
            };
            let options = Options {
                learning_rate,
                radius,
                neighbourhood,
                cutoff,
                time_unit,
            };
            let cfg = options
                .apply(base)?
                .order(config::order(order)?)
                .seed(seed)
                .record(Record {
                    quality: record_quality,
                    distortion: record_distortion,
                });
            let trainer = cfg.check(self.inner.grid()).map_err(som_error)?;
            let range = start_epoch.unwrap_or(0)..stop_epoch.unwrap_or(epochs);
            if range.start > range.end {
                return Err(PyValueError::new_err(format!(
                    "start_epoch {} is after stop_epoch {} (which defaults to epochs): the epochs trained run from \
                     start_epoch (included) to stop_epoch (excluded)",
                    range.start, range.end
                )));
            }
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &mut self.inner;
            let mut interrupt = Interrupt::default();
            let report = py
                .detach(|| {
                    let data = samples(x, dim, allow_missing)?;
                    trainer.train_epochs(som, &data, range, &mut interrupt)
                })
                .map_err(som_error)?;
            if let Some(e) = interrupt.error {
                return Err(e);
            }
            Ok(report.into())
        })
    }

    /// Online training over an explicit sequence of sample indices: sample
    /// `presentations[s]` is presented at step `s`.
    ///
    /// With `time_unit="iteration"` the schedules run over t = s of T = len(presentations);
    /// with "epoch" over t = s // N of T = ceil(len / N). This reproduces MiniSom's `train`
    /// exactly when given its index sequence.
    #[pyo3(signature = (
        data, presentations, *, learning_rate = None, radius = None,
        neighbourhood = "gaussian", cutoff = None, time_unit = "iteration",
        allow_missing = false
    ))]
    #[allow(clippy::too_many_arguments)]
    fn train_presentations(
        &mut self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        presentations: &Bound<'_, PyAny>,
        learning_rate: Option<&Bound<'_, PyAny>>,
        radius: Option<&Bound<'_, PyAny>>,
        neighbourhood: &str,
        cutoff: Option<f64>,
        time_unit: &str,
        allow_missing: bool,
    ) -> PyResult<PyTrainReport> {
        guard(|| {
            let options = Options {
                learning_rate,
                radius,
                neighbourhood,
                cutoff,
                time_unit: Some(time_unit),
            };
            let trainer = options
                .apply(TrainConfig::online(1))?
                .check(self.inner.grid())
                .map_err(som_error)?;
            let idx = crate::arrays::contiguous::<i64>(
                presentations,
                "presentations",
                1,
                "one sample index per step",
                crate::arrays::Accept::Integer,
            )?;
            let idx = crate::arrays::readonly(idx, "presentations")?;
            let order: Vec<usize> = values(&idx)
                .iter()
                .map(|&i| {
                    usize::try_from(i).map_err(|_| {
                        PyValueError::new_err(format!("presentation index {i} is negative"))
                    })
                })
                .collect::<PyResult<_>>()?;
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &mut self.inner;
            let report = py
                .detach(|| {
                    let data = samples(x, dim, allow_missing)?;
                    trainer.train_presentations(som, &data, &order, &mut ())
                })
                .map_err(som_error)?;
            Ok(report.into())
        })
    }

    /// Best-matching unit and distance of every sample: `(units, distances)`, an int64
    /// and a float64 array of length N. Ties go to the lowest unit index.
    #[pyo3(signature = (data, allow_missing = false))]
    fn bmus<'py>(
        &self,
        py: Python<'py>,
        data: &Bound<'py, PyAny>,
        allow_missing: bool,
    ) -> PyResult<UnitsAndDistances<'py>> {
        guard(|| {
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &self.inner;
            let bmus = py
                .detach(|| som.bmus(&samples(x, dim, allow_missing)?))
                .map_err(som_error)?;
            let units: Vec<i64> = bmus.iter().map(|b| b.unit as i64).collect();
            let dist: Vec<f64> = bmus.iter().map(|b| b.distance).collect();
            Ok((PyArray1::from_vec(py, units), PyArray1::from_vec(py, dist)))
        })
    }

    /// Best-matching unit of one sample (a vector of length dim): `(unit, distance)`. A NaN
    /// is an error unless `allow_missing=True`, which skips missing components (as `bmus`).
    #[pyo3(signature = (x, allow_missing = false))]
    fn bmu(
        &self,
        py: Python<'_>,
        x: &Bound<'_, PyAny>,
        allow_missing: bool,
    ) -> PyResult<(usize, f64)> {
        guard(|| {
            let arr = read_f32(x, "x", 1, "one sample")?;
            let v = values(&arr);
            check_sample(v, allow_missing)?;
            let som = &self.inner;
            let b = if v.len() * som.units() >= PARALLEL_DISTANCES {
                py.detach(|| som.bmu(v))
            } else {
                som.bmu(v)
            }
            .map_err(som_error)?;
            Ok((b.unit, b.distance))
        })
    }

    /// Distance from one sample to every unit's codebook vector (float64, length units),
    /// measured with the map's distance. The sample must be complete: a NaN is an error
    /// (`bmu(x, allow_missing=True)` skips missing components).
    fn distances<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        guard(|| {
            let arr = read_f32(x, "x", 1, "one sample")?;
            let v = values(&arr);
            let som = &self.inner;
            if v.len() != som.dim() {
                return Err(PyValueError::new_err(format!(
                    "x has {} components, the map's dimension is {}",
                    v.len(),
                    som.dim()
                )));
            }
            check_sample(v, false)?;
            let metric = som.distance();
            let one = |k: usize| metric.distance(v, som.weights(k));
            let out: Vec<f64> = if v.len() * som.units() >= PARALLEL_DISTANCES {
                py.detach(|| (0..som.units()).into_par_iter().map(one).collect())
            } else {
                (0..som.units()).map(one).collect()
            };
            Ok(PyArray1::from_vec(py, out))
        })
    }

    /// How many samples each unit wins (the activation response), uint64 of length units.
    #[pyo3(signature = (data, allow_missing = false))]
    fn hit_map<'py>(
        &self,
        py: Python<'py>,
        data: &Bound<'py, PyAny>,
        allow_missing: bool,
    ) -> PyResult<Bound<'py, PyArray1<u64>>> {
        guard(|| {
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &self.inner;
            let hits = py
                .detach(|| som.hit_map(&samples(x, dim, allow_missing)?))
                .map_err(som_error)?;
            Ok(PyArray1::from_vec(py, hits))
        })
    }

    /// The U-matrix: every unit's mean distance (the map's distance) to its grid
    /// neighbours, float64 of length units.
    fn u_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        guard(|| {
            let som = &self.inner;
            let u = py.detach(|| som.u_matrix());
            Ok(PyArray1::from_vec(py, u))
        })
    }

    /// Component plane `feature`: that component of every unit (float32, length units).
    fn component_plane<'py>(
        &self,
        py: Python<'py>,
        feature: usize,
    ) -> PyResult<Bound<'py, PyArray1<f32>>> {
        guard(|| {
            let plane = self.inner.component_plane(feature).map_err(som_error)?;
            Ok(PyArray1::from_vec(py, plane))
        })
    }

    /// Quantization error, topographic error and loss on `data`; with `topology=True`
    /// also the topographic product, trustworthiness and neighbourhood preservation for
    /// `neighbours` neighbours (on a subset of `max_samples` samples seeded by `seed` above
    /// that size) and the Kaski–Lagus combined error.
    #[pyo3(signature = (data, allow_missing = false, topology = false, neighbours = 10, max_samples = 2000, seed = 0))]
    fn quality(
        &self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        allow_missing: bool,
        topology: bool,
        neighbours: usize,
        max_samples: usize,
        seed: u64,
    ) -> PyResult<PyQuality> {
        guard(|| {
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &self.inner;
            let settings = somkit::TopologySettings {
                neighbours,
                max_samples,
                seed,
            };
            let q = py
                .detach(|| {
                    let data = samples(x, dim, allow_missing)?;
                    if topology {
                        som.quality_with_topology(&data, &settings)
                    } else {
                        som.quality(&data)
                    }
                })
                .map_err(som_error)?;
            Ok(q.into())
        })
    }

    /// Mean distance between each sample and its best-matching unit.
    #[pyo3(signature = (data, allow_missing = false))]
    fn quantization_error(
        &self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        allow_missing: bool,
    ) -> PyResult<f64> {
        Ok(self
            .quality(py, data, allow_missing, false, 10, 2000, 0)?
            .quantization_error)
    }

    /// Share of samples whose best and second-best units are not grid neighbours.
    #[pyo3(signature = (data, allow_missing = false))]
    fn topographic_error(
        &self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        allow_missing: bool,
    ) -> PyResult<f64> {
        Ok(self
            .quality(py, data, allow_missing, false, 10, 2000, 0)?
            .topographic_error)
    }

    /// The energy a SOM minimises, Σᵢ Σₖ h(bmu(i), k; σ)·‖xᵢ − wₖ‖².
    #[pyo3(signature = (data, sigma, neighbourhood = "gaussian", cutoff = None, allow_missing = false))]
    fn distortion(
        &self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        sigma: f64,
        neighbourhood: &str,
        cutoff: Option<f64>,
        allow_missing: bool,
    ) -> PyResult<f64> {
        guard(|| {
            let h = config::neighbourhood(neighbourhood, cutoff)?;
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &self.inner;
            py.detach(|| som.distortion(&samples(x, dim, allow_missing)?, &h, sigma))
                .map_err(som_error)
        })
    }

    /// Counts, for every unit, the labels of the samples it wins and keeps the votes in
    /// the map. Labels are compared as text (`str(label)`).
    #[pyo3(signature = (data, labels, allow_missing = false))]
    fn vote_labels(
        &mut self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        labels: &Bound<'_, PyAny>,
        allow_missing: bool,
    ) -> PyResult<()> {
        guard(|| {
            let labels: Vec<String> = labels
                .try_iter()?
                .map(|l| l.and_then(|l| Ok(l.str()?.to_string())))
                .collect::<PyResult<_>>()?;
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &mut self.inner;
            py.detach(|| som.vote_labels(&samples(x, dim, allow_missing)?, &labels))
                .map_err(som_error)
        })
    }

    /// The class of every sample: its best-matching unit's majority label, or the nearest
    /// labelled unit's when its own won no labelled sample. Needs `vote_labels` first.
    #[pyo3(signature = (data, allow_missing = false))]
    fn classify(
        &self,
        py: Python<'_>,
        data: &Bound<'_, PyAny>,
        allow_missing: bool,
    ) -> PyResult<Vec<String>> {
        guard(|| {
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &self.inner;
            py.detach(|| som.classify(&samples(x, dim, allow_missing)?))
                .map_err(som_error)
        })
    }

    /// The label votes: `(classes, counts)` with `counts` a `units × classes` uint64
    /// array, or None before `vote_labels`.
    #[getter]
    fn label_votes<'py>(&self, py: Python<'py>) -> PyResult<Option<ClassesAndCounts<'py>>> {
        guard(|| {
            let Some(votes) = self.inner.labels() else {
                return Ok(None);
            };
            let classes = votes.classes().to_vec();
            let counts =
                PyArray1::from_slice(py, votes.counts()).reshape([votes.units(), classes.len()])?;
            Ok(Some((classes, counts)))
        })
    }

    /// Clusters of the map's units: `k` of them (None: the k from 2 to `k_max` of lowest
    /// Davies–Bouldin index) by `method` — `"ward"` (agglomerative, merging only grid
    /// neighbours, so every cluster is a contiguous region) or `"kmeans"` (on the
    /// codebook, seeded by `seed`). With `data`, also the cluster of every sample.
    #[pyo3(signature = (k = None, method = "ward", data = None, k_max = 10, seed = 0, allow_missing = false))]
    #[allow(clippy::too_many_arguments)]
    fn cluster(
        &self,
        py: Python<'_>,
        k: Option<usize>,
        method: &str,
        data: Option<&Bound<'_, PyAny>>,
        k_max: usize,
        seed: u64,
        allow_missing: bool,
    ) -> PyResult<explore::PyClusters> {
        guard(|| {
            let arr = data
                .map(|d| read_f32(d, "data", 2, "samples × features"))
                .transpose()?;
            let x = arr.as_ref().map(|a| (values(a), rows_cols(a.shape()).1));
            let som = &self.inner;
            py.detach(|| {
                let data = x
                    .map(|(v, dim)| samples(v, dim, allow_missing))
                    .transpose()
                    .map_err(som_error)?;
                explore::cluster(som, k, method, k_max, seed, data.as_ref())
            })
        })
    }

    /// Writes the map explorer to `path`: one self-contained HTML file (script, style and
    /// data inline; works offline, opened from disk) with the map's cells coloured by
    /// U-matrix, hits, component planes, clusters or labels, the samples of each cell, a
    /// PCA scatter with brushing, cluster borders with k set in the page, and the quality
    /// measures. `labels`: one per sample (compared as text); `image_shape`: (height,
    /// width) or (height, width, 3) to draw samples as images. Returns a dict: `path`,
    /// `bytes`, `units`, `samples`, `clusters` (the k the page opens with).
    #[pyo3(signature = (
        data, labels = None, path = std::path::PathBuf::from("explore.html"), image_shape = None,
        title = None, feature_names = None, neighbours = 10, rank_samples = 2000, seed = 0,
        allow_missing = false
    ))]
    #[allow(clippy::too_many_arguments)]
    fn explore<'py>(
        &self,
        py: Python<'py>,
        data: &Bound<'py, PyAny>,
        labels: Option<&Bound<'py, PyAny>>,
        path: std::path::PathBuf,
        image_shape: Option<Vec<usize>>,
        title: Option<String>,
        feature_names: Option<Vec<String>>,
        neighbours: usize,
        rank_samples: usize,
        seed: u64,
        allow_missing: bool,
    ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        guard(|| {
            let labels: Option<Vec<String>> = labels
                .map(|l| {
                    l.try_iter()?
                        .map(|l| l.and_then(|l| Ok(l.str()?.to_string())))
                        .collect::<PyResult<_>>()
                })
                .transpose()?;
            let options = explore::PageOptions {
                labels,
                feature_names,
                image_shape,
                title,
                neighbours,
                rank_samples,
                seed,
            };
            let arr = read_f32(data, "data", 2, "samples × features")?;
            let (_, dim) = rows_cols(arr.shape());
            let x = values(&arr);
            let som = &self.inner;
            let facts = py.detach(|| {
                let data = samples(x, dim, allow_missing).map_err(som_error)?;
                explore::explore(som, &data, &options, &path)
            })?;
            explore::facts_dict(py, &facts, &path)
        })
    }

    fn __repr__(&self) -> String {
        let g = self.inner.grid();
        format!(
            "Som({} x {} {}{}, dim={}, distance={:?})",
            g.rows(),
            g.cols(),
            config::topology_name(g.topology()),
            if g.is_toroidal() { " toroidal" } else { "" },
            self.inner.dim(),
            config::distance_name(self.inner.distance())
        )
    }
}
