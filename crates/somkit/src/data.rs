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
//! // So is a finite value too large for f32 squared distances in this dimension.
//! assert_eq!(somkit::data::max_magnitude(2), 1.6e18);
//! assert!(Samples::new(&[1e20, 0.0], 2).is_err());
//! ```
//!
//! # The numeric range
//!
//! Distances are computed in `f32`, the type of the data, to keep the kernels fast. A
//! squared distance of two vectors of dimension D whose components lie within ±B is at
//! most 4·D·B², so every data value and every codebook weight must lie within
//! [`max_magnitude`]`(D)` = √(`f32::MAX` / (64·D)), rounded down to two significant digits
//! (1.6e18 for D = 2, 1.3e18 for D = 3, 8.2e16 for D = 784). Then every squared distance,
//! norm and dot product of the best-matching-unit search stays at most `f32::MAX`/16, so a
//! weight may also wander a little beyond the bound during an epoch without overflow.
//! The check is made once, where data enter ([`Samples::new`], [`Samples::with_missing`])
//! and where a codebook is made ([`crate::Som::new`]); the kernels do not check again.

use std::sync::OnceLock;

use crate::error::{Result, SomError};

/// The largest magnitude of a data value or codebook weight in dimension `dim`:
/// √(`f32::MAX` / (64·`dim`)), rounded down to two significant digits (see the
/// [module documentation](self)). `dim` 0 is treated as 1.
///
/// ```
/// use somkit::data::max_magnitude;
/// assert_eq!(max_magnitude(1), 2.3e18);
/// assert_eq!(max_magnitude(3), 1.3e18);
/// assert_eq!(max_magnitude(784), 8.2e16);
/// ```
pub fn max_magnitude(dim: usize) -> f32 {
    let exact = (f32::MAX as f64 / (64.0 * dim.max(1) as f64)).sqrt();
    let unit = 10f64.powi(exact.log10().floor() as i32 - 1);
    let rounded = (exact / unit).floor() * unit;
    // The nearest f32 of a two-digit decimal may lie just above it; step down if so.
    let b = rounded as f32;
    if b as f64 > exact {
        b.next_down()
    } else {
        b
    }
}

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

impl MissingPolicy {
    /// [`MissingPolicy::Skip`] when missing values are allowed, [`MissingPolicy::Reject`]
    /// otherwise: the policy of an `allow_missing` flag.
    pub fn allowing(allow_missing: bool) -> MissingPolicy {
        if allow_missing {
            MissingPolicy::Skip
        } else {
            MissingPolicy::Reject
        }
    }
}

/// A validated, borrowed block of samples.
#[derive(Debug, Clone)]
pub struct Samples<'a> {
    values: &'a [f32],
    dim: usize,
    missing_rows: Vec<usize>,
    /// The values' signs, found at the first request (every online epoch asks).
    signs: OnceLock<ValueSigns>,
    /// The values' fingerprint, found at the first request (see [`crate::BestMatches`]).
    fingerprint: OnceLock<u64>,
}

/// What online training needs to know of the values' signs (see `train::clearance`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ValueSigns {
    /// Every value is +0 or positive (no −0, no missing value).
    pub non_negative: bool,
    /// Some value is exactly 0 (read only when `non_negative`).
    pub any_zero: bool,
    /// The least positive value, +∞ when there is none (read only when `non_negative`).
    pub least_positive: f32,
}

impl ValueSigns {
    fn of(values: &[f32]) -> Self {
        let mut signs = ValueSigns {
            non_negative: true,
            any_zero: false,
            least_positive: f32::INFINITY,
        };
        for &v in values {
            if !(v >= 0.0 && v.is_sign_positive()) {
                signs.non_negative = false;
                break;
            }
            if v == 0.0 {
                signs.any_zero = true;
            } else if v < signs.least_positive {
                signs.least_positive = v;
            }
        }
        signs
    }
}

impl<'a> Samples<'a> {
    /// Checks `values` (row-major, `dim` columns): not empty, a whole number of rows,
    /// every value finite and within [`max_magnitude`]`(dim)`.
    pub fn new(values: &'a [f32], dim: usize) -> Result<Samples<'a>> {
        check_shape(values, dim)?;
        let bound = max_magnitude(dim);
        // One comparison per value: NaN, ±inf and finite values beyond the bound all fail
        // `|v| <= bound`; only then is the cause told apart.
        if let Some(pos) = values.iter().position(|v| v.is_nan() || v.abs() > bound) {
            let (row, col) = (pos / dim, pos % dim);
            return Err(if values[pos].is_nan() {
                SomError::MissingValue { row, col }
            } else if values[pos].is_infinite() {
                SomError::InfiniteValue { row, col }
            } else {
                SomError::ValueOutOfRange {
                    row,
                    col,
                    value: values[pos],
                    bound,
                    dim,
                }
            });
        }
        Ok(Samples {
            values,
            dim,
            missing_rows: Vec::new(),
            signs: OnceLock::new(),
            fingerprint: OnceLock::new(),
        })
    }

    /// Checks `values` allowing NaN as a missing component (infinities and values beyond
    /// [`max_magnitude`]`(dim)` are still errors, and so is a row with every component
    /// missing).
    pub fn with_missing(values: &'a [f32], dim: usize) -> Result<Samples<'a>> {
        check_shape(values, dim)?;
        let bound = max_magnitude(dim);
        let mut missing_rows = Vec::new();
        for (row, x) in values.chunks_exact(dim).enumerate() {
            let mut missing = 0;
            for (col, v) in x.iter().enumerate() {
                if v.is_nan() {
                    missing += 1;
                } else if v.is_infinite() {
                    return Err(SomError::InfiniteValue { row, col });
                } else if v.abs() > bound {
                    return Err(SomError::ValueOutOfRange {
                        row,
                        col,
                        value: *v,
                        bound,
                        dim,
                    });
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
            signs: OnceLock::new(),
            fingerprint: OnceLock::new(),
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

    /// The values' signs (computed once per `Samples`).
    pub(crate) fn signs(&self) -> ValueSigns {
        *self.signs.get_or_init(|| ValueSigns::of(self.values))
    }

    /// The fingerprint of the values (computed once per `Samples`).
    pub(crate) fn fingerprint(&self) -> u64 {
        *self
            .fingerprint
            .get_or_init(|| crate::matches::fingerprint(self.values))
    }

    /// Whether any value is missing.
    pub fn has_missing(&self) -> bool {
        !self.missing_rows.is_empty()
    }

    /// Whether row `i` holds a missing value.
    pub fn row_has_missing(&self, i: usize) -> bool {
        self.missing_rows.binary_search(&i).is_ok()
    }

    /// The policy these samples pass: [`MissingPolicy::Skip`] when a value is missing,
    /// [`MissingPolicy::Reject`] otherwise. Samples derived from these (scaled, joined)
    /// are checked again under it.
    pub fn policy(&self) -> MissingPolicy {
        MissingPolicy::allowing(self.has_missing())
    }

    /// The bounding box: per column the smallest and the largest value that is not
    /// missing (+∞ and −∞ for a column with no value).
    pub fn bounds(&self) -> (Vec<f32>, Vec<f32>) {
        let dim = self.dim;
        let mut lo = vec![f32::INFINITY; dim];
        let mut hi = vec![f32::NEG_INFINITY; dim];
        for x in self.values.chunks_exact(dim) {
            for c in 0..dim {
                if !x[c].is_nan() {
                    lo[c] = lo[c].min(x[c]);
                    hi[c] = hi[c].max(x[c]);
                }
            }
        }
        (lo, hi)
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
    fn signs_by_hand() {
        let signs = |v: &[f32]| Samples::new(v, 1).unwrap().signs();
        let s = signs(&[0.5, 0.0, 0.25, 3.0]);
        assert!(s.non_negative && s.any_zero);
        assert_eq!(s.least_positive, 0.25);
        let s = signs(&[0.5, 2.0]);
        assert!(s.non_negative && !s.any_zero);
        assert_eq!(s.least_positive, 0.5);
        assert!(!signs(&[0.5, -0.0, 1.0]).non_negative);
        assert!(!signs(&[0.0, -1.0]).non_negative);
        let s = signs(&[0.0, 0.0]);
        assert!(s.non_negative && s.any_zero && s.least_positive == f32::INFINITY);
    }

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

    #[test]
    fn values_beyond_the_bound_name_value_bound_and_place() {
        let b = max_magnitude(2);
        let v = [0.0, 1.0, -b, b, 3e38, 0.0];
        let err = SomError::ValueOutOfRange {
            row: 2,
            col: 0,
            value: 3e38,
            bound: b,
            dim: 2,
        };
        assert_eq!(Samples::new(&v, 2).unwrap_err(), err);
        assert_eq!(Samples::with_missing(&v, 2).unwrap_err(), err);
        assert!(Samples::new(&v[..4], 2).is_ok());
        assert!(Samples::with_missing(&[f32::NAN, -b], 2).is_ok());
        assert_eq!(
            err.to_string(),
            "the value 3e38 at row 2, column 0 is beyond ±1.6e18, the largest magnitude \
             for data of dimension 2 (squared distances must stay finite in f32): rescale \
             the data"
        );
    }

    #[test]
    fn the_bound_keeps_squared_distances_finite() {
        for dim in [1, 2, 3, 10, 784, 100_000, 1 << 30, usize::MAX] {
            let b = max_magnitude(dim) as f64;
            assert!(
                b > 0.0 && 4.0 * dim as f64 * b * b <= f32::MAX as f64 / 16.0,
                "{dim}"
            );
            // Two significant digits: at most 11 % below the exact value.
            let exact = (f32::MAX as f64 / (64.0 * dim as f64)).sqrt();
            assert!(b >= 0.89 * exact, "{dim}: {b} against {exact}");
        }
        assert_eq!(max_magnitude(0), max_magnitude(1));
    }
}
