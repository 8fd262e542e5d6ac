//! The error type of the depot routing module.

use std::path::PathBuf;

use thiserror::Error;

use crate::error::AssignError;

/// What is wrong with a solution (a set of routes) for an instance.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Defect {
    /// The number of routes is not the number of salesmen.
    RouteCount {
        /// Salesmen of the instance.
        expected: usize,
        /// Routes given.
        found: usize,
    },
    /// A route names a node that does not exist.
    UnknownNode {
        /// Index of the route.
        route: usize,
        /// The node named.
        node: usize,
    },
    /// A route passes through the depot between its two ends.
    DepotInside {
        /// Index of the route.
        route: usize,
        /// Position of the depot among the route's cities.
        position: usize,
    },
    /// A route's number of cities is outside the instance's bounds.
    RouteSize {
        /// Index of the route.
        route: usize,
        /// Cities it visits.
        size: usize,
        /// Fewest allowed.
        min: usize,
        /// Most allowed.
        max: usize,
    },
    /// Cities visited by no route (at most the first 10 are listed).
    Unvisited {
        /// The cities (node indices, depot = 0).
        cities: Vec<usize>,
        /// How many there are in all.
        count: usize,
    },
    /// Cities visited more than once (at most the first 10 are listed).
    Duplicate {
        /// The cities (node indices, depot = 0).
        cities: Vec<usize>,
        /// How many there are in all.
        count: usize,
    },
}

impl std::fmt::Display for Defect {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Defect::RouteCount { expected, found } => {
                write!(f, "{found} routes for {expected} salesmen")
            }
            Defect::UnknownNode { route, node } => {
                write!(f, "route {route} names node {node}, which does not exist")
            }
            Defect::DepotInside { route, position } => write!(
                f,
                "route {route} passes through the depot at position {position}"
            ),
            Defect::RouteSize {
                route,
                size,
                min,
                max,
            } => write!(
                f,
                "route {route} visits {size} cities, outside the bounds {min}..={max}"
            ),
            Defect::Unvisited { cities, count } => {
                write!(f, "{count} cities unvisited {cities:?}")
            }
            Defect::Duplicate { cities, count } => {
                write!(f, "{count} cities visited more than once {cities:?}")
            }
        }
    }
}

/// Everything that can go wrong when reading, checking or solving a depot routing instance.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum MtspError {
    /// A file could not be read. The system's error is printed in the message and kept as
    /// a value, not chained as a source.
    #[error("cannot read {}: {error}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the system said.
        error: std::io::Error,
    },
    /// The text could not be read in its format.
    #[error("cannot parse the {format} file at line {line}: {message}")]
    Parse {
        /// "MILS instance", "MILS certificate", "TSPLIB problem" or "TSPLIB tour".
        format: &'static str,
        /// 1-based line number (0: the file as a whole, e.g. a missing section).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The instance cannot be solved as given.
    #[error("invalid instance: {reason}")]
    InvalidInstance {
        /// What is wrong.
        reason: String,
    },
    /// A solution does not fit its instance.
    #[error("invalid solution: {0}")]
    InvalidSolution(Defect),
    /// A parameter is out of its allowed range.
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// Its value, as text.
        value: String,
        /// The allowed range or the reason.
        reason: &'static str,
    },
    /// An error of the assignment crate's planners (the K·M-neuron SOM).
    #[error(transparent)]
    Assign(#[from] AssignError),
}

/// Shorthand for results of this module.
pub type Result<T, E = MtspError> = std::result::Result<T, E>;

/// A parse error of `format` at 1-based `line`.
pub(crate) fn parse_error(
    format: &'static str,
    line: usize,
    message: impl Into<String>,
) -> MtspError {
    MtspError::Parse {
        format,
        line,
        message: message.into(),
    }
}
