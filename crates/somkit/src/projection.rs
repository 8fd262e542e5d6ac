//! Linear projection of samples onto their leading principal components, for plots beside
//! the map (the same components that linear initialisation spans the grid over).
//!
//! ```
//! use somkit::projection::Projection;
//! use somkit::Samples;
//! // Points on the line y = 2x: the first axis carries all the variance.
//! let values = [0.0f32, 0.0, 1.0, 2.0, 2.0, 4.0, 3.0, 6.0];
//! let data = Samples::new(&values, 2)?;
//! let pca = Projection::pca(&data, 2)?;
//! assert!(pca.variances()[1] < 1e-6 * pca.variances()[0]);
//! let xy = pca.project_all(&data);
//! assert!((xy[2] - xy[0] - 5f32.sqrt()).abs() < 1e-5); // one step along the line
//! # Ok::<(), somkit::SomError>(())
//! ```

use rayon::prelude::*;

use crate::data::Samples;
use crate::error::{Result, SomError};
use crate::init::principal_components;

/// The mean and leading principal axes of a data set.
#[derive(Debug, Clone, PartialEq)]
pub struct Projection {
    mean: Vec<f32>,
    axes: Vec<Vec<f64>>,
    variances: Vec<f64>,
}

impl Projection {
    /// The `components` leading principal axes of `data` (1 up to the dimension; missing
    /// values count as the feature mean).
    pub fn pca(data: &Samples, components: usize) -> Result<Self> {
        if components == 0 || components > data.dim() {
            return Err(SomError::param(
                "components",
                components,
                "must be between 1 and the data's dimension",
            ));
        }
        let (mean, pairs) = principal_components(data, components);
        let (variances, axes) = pairs.into_iter().unzip();
        Ok(Projection {
            mean,
            axes,
            variances,
        })
    }

    /// The variance along each axis (the covariance's eigenvalues), largest first.
    pub fn variances(&self) -> &[f64] {
        &self.variances
    }

    /// The coordinates of one vector on the axes (a missing component counts as the mean).
    pub fn project(&self, x: &[f32]) -> Vec<f64> {
        self.axes
            .iter()
            .map(|axis| {
                x.iter()
                    .zip(&self.mean)
                    .zip(axis)
                    .filter(|((v, _), _)| !v.is_nan())
                    .map(|((v, m), a)| (*v as f64 - *m as f64) * a)
                    .sum()
            })
            .collect()
    }

    /// The coordinates of every sample, `samples × components`, row-major.
    pub fn project_all(&self, data: &Samples) -> Vec<f32> {
        (0..data.len())
            .into_par_iter()
            .flat_map_iter(|i| self.project(data.row(i)).into_iter().map(|v| v as f32))
            .collect()
    }
}
