//! `Som.cluster` and `Som.explore`: the map's clusters (`somkit::cluster`) and the
//! self-contained explorer page (`somkit-explore`). The methods themselves sit in
//! `som.rs` and call these.

use std::path::{Path, PathBuf};

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use somkit::{ClusterCount, ClusterMethod, Clustering, Named, Samples, Som};
use somkit_explore::{Explorer, ImageShape, PageFacts};

use crate::errors::SomkitError;

/// A clustering of the map's units: `k` clusters numbered by their lowest unit, the cluster
/// of every unit (and of every sample, when data was given), and how k was chosen.
#[pyclass(name = "Clusters", module = "somkit", frozen)]
pub struct PyClusters {
    clustering: Clustering,
    samples: Option<Vec<i64>>,
    method: &'static str,
}

#[pymethods]
impl PyClusters {
    /// Number of clusters.
    #[getter]
    fn k(&self) -> usize {
        self.clustering.clusters.k()
    }

    /// `"ward"` or `"kmeans"`.
    #[getter]
    fn method(&self) -> &'static str {
        self.method
    }

    /// The cluster of every unit (int64, row-major).
    #[getter]
    fn units<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let ids: Vec<i64> = self
            .clustering
            .clusters
            .of_units()
            .iter()
            .map(|&c| c as i64)
            .collect();
        PyArray1::from_vec(py, ids)
    }

    /// The cluster of every sample (its best-matching unit's), or None without data.
    #[getter]
    fn samples<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<i64>>> {
        self.samples
            .as_ref()
            .map(|s| PyArray1::from_slice(py, s))
    }

    /// Davies–Bouldin index of the clustering (None for a single cluster).
    #[getter]
    fn davies_bouldin(&self) -> Option<f64> {
        self.clustering.davies_bouldin
    }

    /// Every k tried and its Davies–Bouldin index.
    #[getter]
    fn tried(&self) -> Vec<(usize, Option<f64>)> {
        self.clustering.tried.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Clusters(k={}, method={:?}, davies_bouldin={:?})",
            self.k(),
            self.method,
            self.clustering.davies_bouldin
        )
    }
}

/// The clustering `k` (a number, or None for the k from 2 to `k_max` of lowest
/// Davies–Bouldin index) and `method` ask for, with the samples' clusters when `data` is
/// given.
pub fn cluster(
    som: &Som,
    k: Option<usize>,
    method: &str,
    k_max: usize,
    seed: u64,
    data: Option<&Samples>,
) -> PyResult<PyClusters> {
    let count = match k {
        Some(k) => ClusterCount::Fixed(k),
        None => ClusterCount::DaviesBouldin { min: 2, max: k_max },
    };
    let method: ClusterMethod = method
        .parse()
        .map_err(|e: somkit::UnknownName| SomkitError::new_err(e.to_string()))?;
    let clustering = method.fit(som, count, seed);
    let clustering = clustering.map_err(crate::errors::som_error)?;
    let samples = match data {
        Some(d) => {
            let bmus = som.bmus(d).map_err(crate::errors::som_error)?;
            let ids = clustering.clusters.of_samples(&bmus);
            Some(ids.into_iter().map(i64::from).collect())
        }
        None => None,
    };
    Ok(PyClusters {
        clustering,
        samples,
        method: method.name(),
    })
}

/// What the page shows beside the map and the data.
pub struct PageOptions {
    pub labels: Option<Vec<String>>,
    pub feature_names: Option<Vec<String>>,
    /// (height, width) or (height, width, 3).
    pub image_shape: Option<Vec<usize>>,
    pub title: Option<String>,
    pub neighbours: usize,
    pub rank_samples: usize,
    pub seed: u64,
}

/// Renders the page of `som` with `data` and writes it to `path` (a temporary sibling,
/// then renamed, so no half-written page is ever seen).
pub fn explore(som: &Som, data: &Samples, options: &PageOptions, path: &Path) -> PyResult<PageFacts> {
    let mut explorer = Explorer::new(som, data)
        .neighbours(options.neighbours)
        .rank_samples(options.rank_samples)
        .seed(options.seed);
    if let Some(title) = &options.title {
        explorer = explorer.title(title.clone());
    }
    if let Some(labels) = &options.labels {
        explorer = explorer.labels(labels);
    }
    if let Some(names) = &options.feature_names {
        explorer = explorer.feature_names(names);
    }
    if let Some(shape) = &options.image_shape {
        explorer = explorer.images(image_shape(shape)?);
    }
    let page = explorer
        .render()
        .map_err(|e| SomkitError::new_err(e.to_string()))?;
    write_atomic(path, page.html().as_bytes())?;
    Ok(*page.facts())
}

fn image_shape(shape: &[usize]) -> PyResult<ImageShape> {
    match shape {
        [h, w] => Ok(ImageShape::grey(*w, *h)),
        [h, w, 3] => Ok(ImageShape::rgb(*w, *h)),
        _ => Err(SomkitError::new_err(format!(
            "image_shape must be (height, width) or (height, width, 3), not {shape:?}"
        ))),
    }
}

fn write_atomic(path: &Path, bytes: &[u8]) -> PyResult<()> {
    let name = path
        .file_name()
        .ok_or_else(|| SomkitError::new_err(format!("{} is not a file name", path.display())))?;
    let tmp: PathBuf = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let io = |e: std::io::Error| {
        pyo3::exceptions::PyOSError::new_err(format!("cannot write {}: {e}", path.display()))
    };
    std::fs::write(&tmp, bytes).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })
}

/// The page's facts as a dict: `path`, `bytes`, `units`, `samples`, `clusters`.
pub fn facts_dict<'py>(py: Python<'py>, facts: &PageFacts, path: &Path) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("path", path.to_string_lossy().into_owned())?;
    d.set_item("bytes", facts.bytes)?;
    d.set_item("units", facts.units)?;
    d.set_item("samples", facts.samples)?;
    d.set_item("clusters", facts.clusters)?;
    Ok(d)
}
