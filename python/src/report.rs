//! What training and measuring return: `Quality`, `EpochReport`, `TrainReport`.

use pyo3::prelude::*;

/// A map's quality on a data set, from one best-matching-unit search.
#[pyclass(name = "Quality", module = "somkit", frozen, get_all)]
#[derive(Clone)]
pub struct PyQuality {
    /// Mean distance between a sample and its best-matching unit.
    pub quantization_error: f64,
    /// Share of samples whose best and second-best units are not grid neighbours.
    pub topographic_error: f64,
    /// The euclidean norm of all residuals, √Σᵢ‖xᵢ − w_bmu(i)‖².
    pub loss: f64,
    /// Topographic product (0 is best); None unless measured with `topology=True`.
    pub topographic_product: Option<f64>,
    /// Trustworthiness for `neighbours` neighbours (1 is best); None unless measured.
    pub trustworthiness: Option<f64>,
    /// Neighbourhood preservation for `neighbours` neighbours (1 is best); None unless
    /// measured.
    pub neighbourhood_preservation: Option<f64>,
    /// The k of the two rank measures; None unless measured.
    pub neighbours: Option<usize>,
    /// The samples the two rank measures compared (all, or a seeded subset).
    pub rank_samples: Option<usize>,
    /// Kaski–Lagus combined error (lower is better); None unless measured.
    pub combined_error: Option<f64>,
}

impl From<somkit::Quality> for PyQuality {
    fn from(q: somkit::Quality) -> Self {
        let t = q.topology;
        PyQuality {
            quantization_error: q.quantization_error,
            topographic_error: q.topographic_error,
            loss: q.loss,
            topographic_product: t.map(|t| t.topographic_product),
            trustworthiness: t.map(|t| t.trustworthiness),
            neighbourhood_preservation: t.map(|t| t.neighbourhood_preservation),
            neighbours: t.map(|t| t.neighbours),
            rank_samples: t.map(|t| t.samples),
            combined_error: t.map(|t| t.combined_error),
        }
    }
}

#[pymethods]
impl PyQuality {
    fn __repr__(&self) -> String {
        let mut text = format!(
            "Quality(quantization_error={}, topographic_error={}, loss={}",
            self.quantization_error, self.topographic_error, self.loss
        );
        if let (Some(p), Some(t), Some(n), Some(k), Some(c)) = (
            self.topographic_product,
            self.trustworthiness,
            self.neighbourhood_preservation,
            self.neighbours,
            self.combined_error,
        ) {
            text += &format!(
                ", topographic_product={p}, trustworthiness={t}, \
                 neighbourhood_preservation={n}, neighbours={k}, combined_error={c}"
            );
        }
        text + ")"
    }
}

/// Measurements after one epoch.
#[pyclass(name = "EpochReport", module = "somkit", frozen, get_all)]
#[derive(Clone)]
pub struct PyEpochReport {
    /// The epoch just finished, counted from 1.
    pub epoch: usize,
    /// Total epochs of the run.
    pub epochs: usize,
    /// Learning rate at the end of the epoch (online training; 0 in batch).
    pub learning_rate: f64,
    /// Radius σ at the end of the epoch.
    pub sigma: f64,
    /// Quality after the epoch, when recorded.
    pub quality: Option<PyQuality>,
    /// Distortion at the epoch's σ, when recorded.
    pub distortion: Option<f64>,
}

#[pymethods]
impl PyEpochReport {
    fn __repr__(&self) -> String {
        format!(
            "EpochReport(epoch={}, epochs={}, learning_rate={}, sigma={}, quality={}, distortion={})",
            self.epoch,
            self.epochs,
            self.learning_rate,
            self.sigma,
            self.quality
                .as_ref()
                .map_or("None".to_string(), |q| q.__repr__()),
            self.distortion.map_or("None".to_string(), |d| d.to_string())
        )
    }
}

/// What a training call did.
#[pyclass(name = "TrainReport", module = "somkit", frozen, get_all)]
pub struct PyTrainReport {
    /// Epochs completed by this call.
    pub epochs_run: usize,
    /// One report per completed epoch.
    pub history: Vec<PyEpochReport>,
    /// Whether the run was stopped early (by a KeyboardInterrupt between epochs).
    pub stopped: bool,
}

impl From<somkit::TrainReport> for PyTrainReport {
    fn from(r: somkit::TrainReport) -> Self {
        PyTrainReport {
            epochs_run: r.epochs_run,
            stopped: r.stopped,
            history: r
                .history
                .into_iter()
                .map(|e| PyEpochReport {
                    epoch: e.epoch,
                    epochs: e.epochs,
                    learning_rate: e.learning_rate,
                    sigma: e.sigma,
                    quality: e.quality.map(PyQuality::from),
                    distortion: e.distortion,
                })
                .collect(),
        }
    }
}

#[pymethods]
impl PyTrainReport {
    fn __repr__(&self) -> String {
        format!(
            "TrainReport(epochs_run={}, stopped={}, history=[{} epochs])",
            self.epochs_run,
            if self.stopped { "True" } else { "False" },
            self.history.len()
        )
    }
}
