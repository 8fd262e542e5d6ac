//! Checked row-major `f64` matrices: the inputs, targets and centres of a network.

use crate::error::{RbfError, Result};

/// A borrowed, checked block of rows: at least one row, every value finite.
#[derive(Debug, Clone, Copy)]
pub struct Rows<'a> {
    values: &'a [f64],
    dim: usize,
}

impl<'a> Rows<'a> {
    /// Checks `values` as rows of `dim` columns; `what` names them in errors.
    ///
    /// ```
    /// use somkit_rbf::Rows;
    /// let x = Rows::new(&[0.0, 1.0, 2.0, 3.0], 2, "input")?;
    /// assert_eq!((x.len(), x.row(1)), (2, &[2.0, 3.0][..]));
    /// assert!(Rows::new(&[0.0, f64::NAN], 2, "input").is_err());
    /// # Ok::<(), somkit_rbf::RbfError>(())
    /// ```
    pub fn new(values: &'a [f64], dim: usize, what: &'static str) -> Result<Self> {
        if values.is_empty() {
            return Err(RbfError::EmptyData);
        }
        if dim == 0 || !values.len().is_multiple_of(dim) {
            return Err(RbfError::Ragged {
                len: values.len(),
                dim,
            });
        }
        if let Some(p) = values.iter().position(|v| !v.is_finite()) {
            return Err(RbfError::NonFinite {
                what,
                row: p / dim,
                col: p % dim,
                value: values[p],
            });
        }
        Ok(Rows { values, dim })
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.values.len() / self.dim
    }

    /// Always false: checked rows are never empty.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Columns per row.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &'a [f64] {
        &self.values[i * self.dim..(i + 1) * self.dim]
    }

    /// The flat values.
    pub fn values(&self) -> &'a [f64] {
        self.values
    }
}

/// ‖a − b‖².
#[inline]
pub(crate) fn squared_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}
