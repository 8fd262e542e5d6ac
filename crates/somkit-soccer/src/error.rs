//! The error type of the soccer crate.

use thiserror::Error;

/// Everything that can go wrong in the shooting experiment.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum SoccerError {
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
    /// Data collection produced no successful shot to learn from.
    #[error("the training set is empty: none of the {trials} collection trials scored")]
    EmptyTrainingSet {
        /// Trials run.
        trials: usize,
    },
    /// The RBF network could not be fitted.
    #[error("RBF network: {0}")]
    Rbf(#[from] somkit_rbf::RbfError),
    /// The supervised SOM could not be trained.
    #[error("supervised SOM: {0}")]
    Som(#[from] somkit::SomError),
    /// Calibration found no defender speed that gives the target rate.
    #[error("no defender speed in [{low}, {high}] m/s gives a random-shot success rate of {target}: the rates there are {rate_low} and {rate_high}")]
    CalibrationOutOfRange {
        /// Lowest speed tried.
        low: f64,
        /// Highest speed tried.
        high: f64,
        /// Target rate.
        target: f64,
        /// Rate at `low`.
        rate_low: f64,
        /// Rate at `high`.
        rate_high: f64,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = SoccerError> = std::result::Result<T, E>;
