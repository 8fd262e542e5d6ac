//! The error type of the assignment crate.

use thiserror::Error;

/// Which set of points a coordinate belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A robot's start position.
    Robot,
    /// A target's position.
    Target,
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Role::Robot => "robot",
            Role::Target => "target",
        })
    }
}

/// Everything that can go wrong when reading, checking or solving an assignment instance.
///
/// Instance errors are reported when the instance is built, parameter errors when a
/// configuration is checked, both before any work starts.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum AssignError {
    /// The instance has no robots.
    #[error("the instance has no robots: at least one is needed")]
    NoRobots,
    /// The instance has no targets.
    #[error("the instance has no targets: at least one is needed")]
    NoTargets,
    /// One target per robot with every target covered needs at least as many robots as targets.
    #[error(
        "{robots} robots cannot cover {targets} targets when each robot takes one target (K < M)"
    )]
    TooFewRobots {
        /// Number of robots K.
        robots: usize,
        /// Number of targets M.
        targets: usize,
    },
    /// The operation needs as many robots as targets.
    #[error("this needs K = M, but there are {robots} robots and {targets} targets")]
    NotSquare {
        /// Number of robots K.
        robots: usize,
        /// Number of targets M.
        targets: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("{role} {index} has a non-finite coordinate ({x}, {y})")]
    NonFiniteCoordinate {
        /// Robot or target.
        role: Role,
        /// Index of the point.
        index: usize,
        /// Its x coordinate.
        x: f64,
        /// Its y coordinate.
        y: f64,
    },
    /// A coordinate is finite but beyond ±[`crate::point::COORDINATE_BOUND`], where squared
    /// distances could overflow.
    #[error("{role} {index} has the coordinate {axis} = {value:e}, beyond ±{bound:e}, the largest coordinate magnitude (squared distances must stay finite in f64): rescale the coordinates")]
    CoordinateOutOfRange {
        /// Robot or target.
        role: Role,
        /// Index of the point.
        index: usize,
        /// `'x'` or `'y'`.
        axis: char,
        /// The coordinate.
        value: f64,
        /// The bound, [`crate::point::COORDINATE_BOUND`].
        bound: f64,
    },
    /// The demand list does not have one entry per target.
    #[error("{demands} demands were given for {targets} targets: one per target is needed")]
    DemandCountMismatch {
        /// Number of demands given.
        demands: usize,
        /// Number of targets.
        targets: usize,
    },
    /// A target asks for no robot at all.
    #[error("target {target} has demand 0: every demand must be at least 1")]
    ZeroDemand {
        /// Index of the target.
        target: usize,
    },
    /// The demands add up to more robots than there are.
    #[error("the demands add up to {total} robots but there are only {robots}")]
    DemandsExceedRobots {
        /// Sum of all demands.
        total: u128,
        /// Number of robots K.
        robots: usize,
    },
    /// The text could not be read as an instance.
    #[error("cannot parse the instance ({format}) at line {line}: {message}")]
    Parse {
        /// "JSON" or "CSV".
        format: &'static str,
        /// 1-based line number (0 when unknown).
        line: usize,
        /// What is wrong.
        message: String,
    },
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
    /// A cost matrix has the wrong shape.
    #[error("invalid cost matrix shape: {rows} x {cols} with {len} values ({reason})")]
    BadShape {
        /// Rows asked for.
        rows: usize,
        /// Columns asked for.
        cols: usize,
        /// Values given.
        len: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A cost is NaN or infinite.
    #[error("cost matrix entry ({row}, {col}) is not finite: {value}")]
    NonFiniteCost {
        /// Row index.
        row: usize,
        /// Column index.
        col: usize,
        /// The value.
        value: f64,
    },
    /// A cost matrix entry cannot be optimised: NaN, or the infinity that is not the
    /// forbidden-pair marker of the goal.
    #[error("the cost matrix contains invalid numeric entries: entry ({row}, {col}) is {value} ({reason})")]
    InvalidCost {
        /// Row index.
        row: usize,
        /// Column index.
        col: usize,
        /// The value.
        value: f64,
        /// Why it is refused.
        reason: &'static str,
    },
    /// Every assignment of the cost matrix uses a forbidden (infinite) entry.
    #[error("the cost matrix is infeasible: every assignment of {pairs} pairs uses a forbidden (infinite) entry")]
    InfeasibleCosts {
        /// Number of pairs an assignment has, min(rows, cols).
        pairs: usize,
    },
    /// An assignment does not fit the instance.
    #[error("invalid assignment: {reason}")]
    InvalidAssignment {
        /// What is wrong.
        reason: String,
    },
    /// The enumeration would visit more arrangements than the limit allows.
    #[error("the enumeration has {count} arrangements, more than the limit {limit}; raise the limit to run it")]
    TooManyArrangements {
        /// Number of arrangements, as text (it may exceed u128).
        count: String,
        /// The limit in force.
        limit: u128,
    },
    /// A target needs more distinct robots than can still serve it.
    #[error("target {target} needs {need} more distinct robots but only {available} can serve it")]
    TargetNeedsTooMany {
        /// Index of the target (in the problem at hand).
        target: usize,
        /// Distinct robots it still needs.
        need: usize,
        /// Robots that may serve it.
        available: usize,
    },
    /// A plan does not fit its problem.
    #[error("invalid plan: {reason}")]
    InvalidPlan {
        /// What is wrong.
        reason: String,
    },
    /// Robots barred from targets are only meaningful when a robot may serve several targets.
    #[error("barred robot-target pairs need the routing regime, not the assignment regime")]
    BarredInAssignment,
    /// The problem is too large for an exhaustive search.
    #[error("{what} has {size}, more than the limit {limit} of the exhaustive search")]
    TooLargeForEnumeration {
        /// What is counted.
        what: &'static str,
        /// Its size, as text.
        size: String,
        /// The limit in force.
        limit: u128,
    },
    /// A scenario names a robot or target that does not exist.
    #[error("{context} names {role} {index}, but there are only {count} {role}s")]
    UnknownIndex {
        /// Robot or target.
        role: Role,
        /// The index named.
        index: usize,
        /// How many there are.
        count: usize,
        /// Where it was named, e.g. "the breakdown event at step 40".
        context: String,
    },
    /// An ability level, requirement or magnitude is NaN, infinite or negative.
    #[error("{owner} {index} has an invalid value {value} for ability {ability}: levels must be finite and non-negative")]
    BadAbility {
        /// "robot", "task" or "ability set".
        owner: &'static str,
        /// Index of the robot or task (0 for the ability set).
        index: usize,
        /// Index of the ability.
        ability: usize,
        /// The value.
        value: f64,
    },
    /// A vector of abilities does not have one entry per ability of the set.
    #[error("{owner} {index} lists {got} ability values, but the ability set has {expected}")]
    AbilityCountMismatch {
        /// "robot" or "task".
        owner: &'static str,
        /// Index of the robot or task.
        index: usize,
        /// Entries given.
        got: usize,
        /// Abilities in the set.
        expected: usize,
    },
    /// No robot at all is qualified for a task, and unqualified pairs are forbidden.
    #[error("no robot is qualified for task {task} ({name}) and unqualified pairs are forbidden")]
    NoQualifiedRobot {
        /// Index of the task.
        task: usize,
        /// Its name.
        name: String,
    },
    /// A reward, cost or benefit came out NaN or infinite.
    #[error("the {what} of robot {robot} for task {task} is not finite: {value}")]
    NonFiniteBenefit {
        /// "reward" or "cost".
        what: &'static str,
        /// The robot.
        robot: usize,
        /// The task.
        task: usize,
        /// The value.
        value: f64,
    },
    /// A scenario is inconsistent in a way no other variant names.
    #[error("invalid scenario: {reason}")]
    InvalidScenario {
        /// What is wrong.
        reason: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = AssignError> = std::result::Result<T, E>;
