//! Checked views of training data: N samples of dimension D, row-major `f32`.
//!
//! ```
//! use somkit::Samples;
//! let values = [0.0, 1.0, 2.0, 3.0];
//! let data = Samples::new(&values, 2).unwrap();
//! assert_eq!(data.len(), 2);
//! assert_eq!(data.row(1), &[2.0, 3.0]);
//! // A NaN is an error naming its place, unless missing values are allowed.
//! let bad = [0.0, f32::NAN];
//! assert!(Samples::new(&bad, 2).is_err());
//! assert_eq!(Samples::with_missing(&bad, 2).unwrap().missing_rows(), &[0]);
//! ```

use crate::error::{Result, SomError};

/// Whether NaN values are an error or are treated as missing components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MissingPolicy {
    /// A NaN is an error naming its row and column (the default).
    #[default]
    Reject,
    /// A NaN is a missing component: distances skip it and rescale by D/(D − missing),
    /// updates leave it untouched.
    Skip,
}

/// A validated, borrowed block of samples.
#[derive(Debug, Clone)]
pub struct Samples<'a> {
    values: &'a [f32],
    dim: usize,
    missing_rows: Vec<usize>,
}

impl<'a> Samples<'a> {
    /// Checks `values` (row-major, `dim` columns): not empty, a whole number of rows,
    /// every value finite.
    pub fn new(values: &'a [f32], dim: usize) -> Result<Samples<'a>> {
        check_shape(values, dim)?;
        if let Some(pos) = values.iter().position(|v| !v.is_finite()) {
            let (row, col) = (pos / dim, pos % dim);
            return Err(if values[pos].is_nan() {
                SomError::MissingValue { row, col }
            } else {
                SomError::InfiniteValue { row, col }
            });
        }
        Ok(Samples {
            values,
            dim,
            missing_rows: Vec::new(),
        })
    }

    /// Checks `values` allowing NaN as a missing component (infinities are still errors,
    /// and so is a row with every component missing).
    pub fn with_missing(values: &'a [f32], dim: usize) -> Result<Samples<'a>> {
        check_shape(values, dim)?;
        let mut missing_rows = Vec::new();
        for (row, x) in values.chunks_exact(dim).enumerate() {
            let mut missing = 0;
            for (col, v) in x.iter().enumerate() {
                if v.is_nan() {
                    missing += 1;
                } else if v.is_infinite() {
                    return Err(SomError::InfiniteValue { row, col });
                }
            }
            if missing == dim {
                return Err(SomError::AllMissing { row });
            }
            if missing > 0 {
                missing_rows.push(row);
            }
        }
        Ok(Samples {
            values,
            dim,
            missing_rows,
        })
    }

    /// Checks `values` under the given missing-value policy.
    pub fn checked(values: &'a [f32], dim: usize, policy: MissingPolicy) -> Result<Samples<'a>> {
        match policy {
            MissingPolicy::Reject => Samples::new(values, dim),
            MissingPolicy::Skip => Samples::with_missing(values, dim),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.values.len() / self.dim
    }

    /// Always false: checked samples are never empty.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Dimension of every sample.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The flat row-major values.
    pub fn values(&self) -> &'a [f32] {
        self.values
    }

    /// Sample `i`.
    pub fn row(&self, i: usize) -> &'a [f32] {
        &self.values[i * self.dim..(i + 1) * self.dim]
    }

    /// Indices of the rows that hold at least one missing value, in increasing order.
    pub fn missing_rows(&self) -> &[usize] {
        &self.missing_rows
    }

    /// Whether any value is missing.
    pub fn has_missing(&self) -> bool {
        !self.missing_rows.is_empty()
    }

    /// Whether row `i` holds a missing value.
    pub fn row_has_missing(&self, i: usize) -> bool {
        self.missing_rows.binary_search(&i).is_ok()
    }
}

fn check_shape(values: &[f32], dim: usize) -> Result<()> {
    if dim == 0 {
        return Err(SomError::ZeroDimension);
    }
    if values.is_empty() {
        return Err(SomError::EmptyData);
    }
    if !values.len().is_multiple_of(dim) {
        return Err(SomError::RaggedData {
            len: values.len(),
            dim,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_place() {
        let v = [1.0, 2.0, 3.0, f32::NAN, 5.0, 6.0];
        assert_eq!(
            Samples::new(&v, 3).unwrap_err(),
            SomError::MissingValue { row: 1, col: 0 }
        );
        let v = [1.0, f32::INFINITY];
        assert_eq!(
            Samples::new(&v, 1).unwrap_err(),
            SomError::InfiniteValue { row: 1, col: 0 }
        );
        assert_eq!(Samples::new(&[], 3).unwrap_err(), SomError::EmptyData);
        assert_eq!(
            Samples::new(&[1.0; 5], 2).unwrap_err(),
            SomError::RaggedData { len: 5, dim: 2 }
        );
        assert_eq!(
            Samples::new(&[1.0], 0).unwrap_err(),
            SomError::ZeroDimension
        );
        let v = [f32::NAN, f32::NAN, 1.0, 2.0];
        assert_eq!(
            Samples::with_missing(&v, 2).unwrap_err(),
            SomError::AllMissing { row: 0 }
        );
    }
}
