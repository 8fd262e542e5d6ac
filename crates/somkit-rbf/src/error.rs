//! The error type of the RBF crate.

use thiserror::Error;

/// Everything that can go wrong when fitting or using an RBF network.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum RbfError {
    /// There are no training samples.
    #[error("the training set is empty: at least one sample is needed")]
    EmptyData,
    /// Values do not make whole rows of the stated dimension.
    #[error("{len} values do not make rows of dimension {dim}")]
    Ragged {
        /// Number of values.
        len: usize,
        /// The dimension.
        dim: usize,
    },
    /// Inputs and targets disagree on the number of samples.
    #[error("{inputs} input rows but {targets} target rows")]
    RowMismatch {
        /// Input rows.
        inputs: usize,
        /// Target rows.
        targets: usize,
    },
    /// A sample has the wrong dimension for the network.
    #[error("the {what} has dimension {got}, the network expects {expected}")]
    DimensionMismatch {
        /// "input", "target" or "codebook".
        what: &'static str,
        /// Dimension given.
        got: usize,
        /// Dimension expected.
        expected: usize,
    },
    /// A value is NaN or infinite.
    #[error("{what} row {row}, column {col} is not finite: {value}")]
    NonFinite {
        /// "input", "target" or "centre".
        what: &'static str,
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// The value.
        value: f64,
    },
    /// A parameter is out of its range.
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Its value, as text.
        value: String,
        /// The allowed range.
        reason: &'static str,
    },
    /// More centres were asked for than there are distinct samples.
    #[error("{centres} centres were asked for, but the data has only {distinct} distinct samples")]
    TooFewSamples {
        /// Centres asked for.
        centres: usize,
        /// Distinct samples.
        distinct: usize,
    },
    /// The regularised normal equations are not positive definite.
    #[error(
        "the least-squares system is not positive definite with lambda = {lambda}: raise lambda"
    )]
    IllConditioned {
        /// The regularisation in force.
        lambda: f64,
    },
    /// No unit responds to any training sample: the widths are far too narrow for the
    /// distances between samples and centres.
    #[error("the widths are too narrow for the data: the largest unit response on the training set is {largest:e}; use a data-based width (Width::DataSpread) or a larger fixed width")]
    NarrowWidths {
        /// The largest entry of the response matrix.
        largest: f64,
    },
    /// A class label list does not match the samples.
    #[error("{labels} labels for {samples} samples")]
    LabelMismatch {
        /// Labels given.
        labels: usize,
        /// Samples.
        samples: usize,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = RbfError> = std::result::Result<T, E>;
