//! The dataset type every loader returns: N samples of dimension D, row-major `f32`.

use crate::error::{DatasetError, Result};

/// N samples of dimension D, stored row-major as `f32`, with optional feature names and
/// per-row labels.
///
/// Missing values are stored as NaN; the loaders only mark them, the consumer decides
/// whether they are allowed. The parts always fit together: `values().len() == rows() *
/// dim()`, the labels (if any) number `rows()` and the feature names (if any) number `dim()`.
/// Equality compares values with `==`, so two datasets holding NaN are never equal.
///
/// ```
/// use somkit_io::Dataset;
///
/// let data = Dataset::new(vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 2, 3)?
///     .with_labels(vec!["black".into(), "white".into()])?;
/// assert_eq!(data.rows(), 2);
/// assert_eq!(data.row(1), &[1.0, 1.0, 1.0]);
/// assert_eq!(data.labels().unwrap()[0], "black");
/// # Ok::<(), somkit_io::DatasetError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    values: Vec<f32>,
    rows: usize,
    dim: usize,
    feature_names: Option<Vec<String>>,
    labels: Option<Vec<String>>,
}

/// The parts of a [`Dataset`], taken apart by [`Dataset::into_parts`].
#[derive(Debug, Clone, PartialEq)]
pub struct DatasetParts {
    /// Row-major values, `rows × dim` of them.
    pub values: Vec<f32>,
    /// Number of samples.
    pub rows: usize,
    /// Dimension of each sample.
    pub dim: usize,
    /// One name per feature, if known.
    pub feature_names: Option<Vec<String>>,
    /// One label per row, if known.
    pub labels: Option<Vec<String>>,
}

impl Dataset {
    /// A dataset of `rows` samples of dimension `dim` from row-major `values`.
    ///
    /// Fails if `dim` is 0 or `values.len() != rows * dim`.
    ///
    /// ```
    /// let data = somkit_io::Dataset::new(vec![1.0, 2.0], 1, 2)?;
    /// assert_eq!(data.dim(), 2);
    /// # Ok::<(), somkit_io::DatasetError>(())
    /// ```
    pub fn new(values: Vec<f32>, rows: usize, dim: usize) -> Result<Self, DatasetError> {
        if dim == 0 {
            return Err(DatasetError::ZeroDimension);
        }
        if rows.checked_mul(dim) != Some(values.len()) {
            return Err(DatasetError::LengthMismatch {
                len: values.len(),
                rows,
                dim,
            });
        }
        Ok(Self {
            values,
            rows,
            dim,
            feature_names: None,
            labels: None,
        })
    }

    /// A dataset from a loader, whose parts fit by construction.
    pub(crate) fn from_loader(
        values: Vec<f32>,
        rows: usize,
        dim: usize,
        feature_names: Option<Vec<String>>,
        labels: Option<Vec<String>>,
    ) -> Self {
        debug_assert!(dim > 0 && values.len() == rows * dim);
        debug_assert!(labels.as_ref().is_none_or(|l| l.len() == rows));
        debug_assert!(feature_names.as_ref().is_none_or(|n| n.len() == dim));
        Self {
            values,
            rows,
            dim,
            feature_names,
            labels,
        }
    }

    /// The same dataset with one label per row.
    ///
    /// ```
    /// let data = somkit_io::Dataset::new(vec![1.0, 2.0], 2, 1)?
    ///     .with_labels(vec!["a".into(), "b".into()])?;
    /// assert_eq!(data.labels().unwrap(), ["a", "b"]);
    /// # Ok::<(), somkit_io::DatasetError>(())
    /// ```
    pub fn with_labels(mut self, labels: Vec<String>) -> Result<Self, DatasetError> {
        if labels.len() != self.rows {
            return Err(DatasetError::LabelCount {
                labels: labels.len(),
                rows: self.rows,
            });
        }
        self.labels = Some(labels);
        Ok(self)
    }

    /// The same dataset with one name per feature.
    ///
    /// ```
    /// let data = somkit_io::Dataset::new(vec![1.0, 2.0], 1, 2)?
    ///     .with_feature_names(vec!["x".into(), "y".into()])?;
    /// assert_eq!(data.feature_names().unwrap(), ["x", "y"]);
    /// # Ok::<(), somkit_io::DatasetError>(())
    /// ```
    pub fn with_feature_names(mut self, names: Vec<String>) -> Result<Self, DatasetError> {
        if names.len() != self.dim {
            return Err(DatasetError::FeatureNameCount {
                names: names.len(),
                dim: self.dim,
            });
        }
        self.feature_names = Some(names);
        Ok(self)
    }

    /// All values, row-major (`rows × dim`).
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// Number of samples.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Dimension of each sample.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Whether the dataset holds no samples.
    pub fn is_empty(&self) -> bool {
        self.rows == 0
    }

    /// The values of sample `index`.
    ///
    /// # Panics
    /// If `index >= rows()`, as slice indexing does.
    pub fn row(&self, index: usize) -> &[f32] {
        assert!(
            index < self.rows,
            "row index {index} out of range for {} rows",
            self.rows
        );
        &self.values[index * self.dim..(index + 1) * self.dim]
    }

    /// The samples in order, each as a slice of `dim()` values.
    ///
    /// ```
    /// let data = somkit_io::Dataset::new(vec![1.0, 2.0, 3.0, 4.0], 2, 2)?;
    /// let sums: Vec<f32> = data.iter_rows().map(|r| r.iter().sum()).collect();
    /// assert_eq!(sums, [3.0, 7.0]);
    /// # Ok::<(), somkit_io::DatasetError>(())
    /// ```
    pub fn iter_rows(&self) -> std::slice::ChunksExact<'_, f32> {
        self.values.chunks_exact(self.dim)
    }

    /// One name per feature, if the source had them (a CSV header).
    pub fn feature_names(&self) -> Option<&[String]> {
        self.feature_names.as_deref()
    }

    /// One label per row, if the source had them (a label column or a labels file).
    pub fn labels(&self) -> Option<&[String]> {
        self.labels.as_deref()
    }

    /// Number of missing values (NaN).
    ///
    /// ```
    /// let data = somkit_io::Dataset::new(vec![1.0, f32::NAN], 1, 2)?;
    /// assert_eq!(data.missing_count(), 1);
    /// # Ok::<(), somkit_io::DatasetError>(())
    /// ```
    pub fn missing_count(&self) -> usize {
        self.values.iter().filter(|v| v.is_nan()).count()
    }

    /// The values, giving up the rest.
    pub fn into_values(self) -> Vec<f32> {
        self.values
    }

    /// All parts, by value.
    ///
    /// ```
    /// let parts = somkit_io::Dataset::new(vec![1.0, 2.0], 2, 1)?.into_parts();
    /// assert_eq!((parts.rows, parts.dim), (2, 1));
    /// # Ok::<(), somkit_io::DatasetError>(())
    /// ```
    pub fn into_parts(self) -> DatasetParts {
        DatasetParts {
            values: self.values,
            rows: self.rows,
            dim: self.dim,
            feature_names: self.feature_names,
            labels: self.labels,
        }
    }
}
