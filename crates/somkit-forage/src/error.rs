//! The error type of the foraging crate.

use somkit_assign::AssignError;
use thiserror::Error;

/// What kind of item a scenario error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    /// A robot's start cell.
    Robot,
    /// A target's cell.
    Target,
    /// An obstacle cell.
    Obstacle,
}

impl std::fmt::Display for Item {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Item::Robot => "robot",
            Item::Target => "target",
            Item::Obstacle => "obstacle",
        })
    }
}

/// Everything that can go wrong when reading or checking a scenario, checking parameters
/// or planning.
///
/// Scenario errors are reported when the scenario is checked and parameter errors when a
/// configuration is checked, both before any step runs.
///
/// ```
/// use somkit_forage::Scenario;
/// let err = Scenario::from_json(
///     r#"{"width": 4, "height": 4, "robots": [[0, 0]], "targets": [[2, 2]], "obstacles": [[2, 2]]}"#,
/// ).unwrap_err();
/// assert_eq!(err.to_string(), "target 0 at (2, 2) lies on an obstacle");
/// ```
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum ForageError {
    /// The workspace is empty or too large.
    #[error("the workspace {width} x {height} is not usable: {reason}")]
    InvalidWorkspace {
        /// W.
        width: i64,
        /// H.
        height: i64,
        /// Why.
        reason: &'static str,
    },
    /// The scenario has no robots.
    #[error("the scenario has no robots: at least one is needed")]
    NoRobots,
    /// The scenario has no targets.
    #[error("the scenario has no targets: at least one is needed")]
    NoTargets,
    /// An item lies outside the grid 0..=W x 0..=H.
    #[error("{item} {index} at ({x}, {y}) lies outside the grid 0..={width} x 0..={height}")]
    OutsideGrid {
        /// Robot, target or obstacle.
        item: Item,
        /// Its index in its list.
        index: usize,
        /// Its x.
        x: i64,
        /// Its y.
        y: i64,
        /// W.
        width: i32,
        /// H.
        height: i32,
    },
    /// A robot or a target lies on an obstacle.
    #[error("{item} {index} at ({x}, {y}) lies on an obstacle")]
    OnObstacle {
        /// Robot or target.
        item: Item,
        /// Its index.
        index: usize,
        /// Its x.
        x: i32,
        /// Its y.
        y: i32,
    },
    /// A robot starts on a target (it would be found before the first step).
    #[error("robot {robot} starts on target {target} at ({x}, {y})")]
    RobotOnTarget {
        /// The robot.
        robot: usize,
        /// The target.
        target: usize,
        /// The cell's x.
        x: i32,
        /// The cell's y.
        y: i32,
    },
    /// Two targets or two obstacles share a cell.
    #[error("{item}s {first} and {second} share the cell ({x}, {y})")]
    SharedCell {
        /// Target or obstacle.
        item: Item,
        /// The first index.
        first: usize,
        /// The second index.
        second: usize,
        /// The cell's x.
        x: i32,
        /// The cell's y.
        y: i32,
    },
    /// A breakdown names a robot the scenario does not have, or one robot twice.
    #[error("breakdown {index} names robot {robot}: {reason}")]
    BadBreakdown {
        /// Index of the breakdown.
        index: usize,
        /// The robot it names.
        robot: usize,
        /// Why it is rejected.
        reason: String,
    },
    /// A parameter is out of its range.
    #[error("parameter {name} = {value} is invalid: {reason}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: String,
        /// The rule it breaks.
        reason: &'static str,
    },
    /// A scenario file is not valid JSON of the scenario's form.
    #[error("the scenario is not valid JSON of the expected form: {0}")]
    Json(String),
    /// A random layout cannot place all its items.
    #[error("a {cells}-cell grid cannot hold {items} distinct items")]
    LayoutTooDense {
        /// Cells in the grid.
        cells: usize,
        /// Robot starts, targets and obstacles to place.
        items: usize,
    },
    /// The K-neuron SOM gives every robot one target, so it needs K ≥ M.
    #[error(
        "the K-neuron SOM gives each robot one target and cannot cover {targets} targets with \
         {robots} robots: use the K·M-neuron SOM (or the automatic choice)"
    )]
    KNeuronCannotCover {
        /// Working robots.
        robots: usize,
        /// Targets to cover.
        targets: usize,
    },
    /// An unknown experiment or method name.
    #[error("unknown {what} '{name}': expected one of {expected}")]
    UnknownName {
        /// "experiment" or "method".
        what: &'static str,
        /// The name given.
        name: String,
        /// The names accepted.
        expected: String,
    },
    /// An assignment solver failed.
    #[error("assignment: {0}")]
    Assign(#[from] AssignError),
}

/// The result type of this crate.
pub type Result<T, E = ForageError> = std::result::Result<T, E>;
