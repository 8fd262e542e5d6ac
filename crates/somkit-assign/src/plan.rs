//! Plans: which robot visits which targets, and in which order.
//!
//! A [`Problem`] is what a planner is asked at one moment: robots at their current
//! positions, the targets still open with how many more *distinct* robots each needs, and
//! the robots barred from a target (those that already served it). A [`Plan`] gives every
//! robot an ordered route of targets: an open path from the robot's position, with no
//! return. Target j appears in exactly `need(j)` routes, at most once in each.
//!
//! Two regimes:
//! - [`Regime::Assignment`]: each robot takes at most one target (K ≥ Σ need; the exact
//!   optimum is an assignment problem, see [`crate::exact`]); robots left over stay idle.
//! - [`Regime::Routing`]: a robot may serve several targets (a multiple travelling
//!   salesmen problem with open paths, see [`crate::routing`]); only each single target's
//!   need must not exceed the robots that may serve it.

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result, Role};
use crate::instance::{check_demands, Instance};
use crate::point::{check_points, Point};

/// Whether a robot takes one target or may serve several.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// Each robot takes at most one target; needs add up to at most the number of robots.
    Assignment,
    /// A robot may serve several targets in turn.
    Routing,
}

impl Regime {
    /// The most targets one route may hold (1, or unbounded).
    pub fn route_capacity(self) -> usize {
        match self {
            Regime::Assignment => 1,
            Regime::Routing => usize::MAX,
        }
    }

    /// Assignment when the robots cover the total demand one target each, routing otherwise.
    ///
    /// ```
    /// use somkit_assign::plan::Regime;
    /// assert_eq!(Regime::for_counts(10, 8), Regime::Assignment);
    /// assert_eq!(Regime::for_counts(3, 30), Regime::Routing);
    /// ```
    pub fn for_counts(robots: usize, total_need: u128) -> Regime {
        if robots as u128 >= total_need {
            Regime::Assignment
        } else {
            Regime::Routing
        }
    }
}

impl std::fmt::Display for Regime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Regime::Assignment => "assignment",
            Regime::Routing => "routing",
        })
    }
}

/// A planning problem: robots, open targets, their needs, barred pairs and the regime.
///
/// Robot and target ids are the caller's names for them (a simulation's global indices);
/// they default to 0..K and 0..M and let a planner with state (a warm network) recognise
/// the same robot or target between calls.
///
/// ```
/// use somkit_assign::plan::{Problem, Regime};
/// use somkit_assign::Point;
/// let p = Problem::new(
///     vec![Point::new(0.0, 0.0)],
///     vec![Point::new(1.0, 0.0), Point::new(2.0, 0.0)],
///     vec![1, 1],
///     Regime::Routing,
/// )?;
/// assert_eq!((p.num_robots(), p.num_targets()), (1, 2));
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    robots: Vec<Point>,
    targets: Vec<Point>,
    need: Vec<usize>,
    regime: Regime,
    /// Row-major K × M, true where robot i may not serve target j.
    barred: Vec<bool>,
    robot_ids: Vec<usize>,
    target_ids: Vec<usize>,
}

impl Problem {
    /// A problem; checks coordinates, needs (each ≥ 1) and feasibility in the regime.
    pub fn new(
        robots: Vec<Point>,
        targets: Vec<Point>,
        need: Vec<usize>,
        regime: Regime,
    ) -> Result<Self> {
        if robots.is_empty() {
            return Err(AssignError::NoRobots);
        }
        check_points(Role::Robot, &robots)?;
        check_points(Role::Target, &targets)?;
        check_demands(&need, &targets)?;
        let (k, m) = (robots.len(), targets.len());
        let p = Problem {
            robots,
            targets,
            need,
            regime,
            barred: vec![false; k * m],
            robot_ids: (0..k).collect(),
            target_ids: (0..m).collect(),
        };
        p.check_feasible()?;
        Ok(p)
    }

    /// The problem of a static instance: robots at their starts, need n_j, in the regime
    /// [`Regime::for_counts`] picks.
    ///
    /// ```
    /// use somkit_assign::{plan::{Problem, Regime}, generate::Generator};
    /// let p = Problem::from_instance(&Generator::new(3, 30).generate(1)?)?;
    /// assert_eq!(p.regime(), Regime::Routing);
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn from_instance(inst: &Instance) -> Result<Self> {
        let regime = Regime::for_counts(inst.num_robots(), inst.total_demand());
        Self::from_instance_in(inst, regime)
    }

    /// The problem of a static instance in a given regime.
    pub fn from_instance_in(inst: &Instance, regime: Regime) -> Result<Self> {
        let need = (0..inst.num_targets()).map(|j| inst.demand(j)).collect();
        Problem::new(
            inst.robots().to_vec(),
            inst.targets().to_vec(),
            need,
            regime,
        )
    }

    /// The same problem with robot `i` barred from target `j` for every pair given (routing
    /// regime only); checks feasibility again.
    pub fn with_barred(mut self, pairs: &[(usize, usize)]) -> Result<Self> {
        if pairs.is_empty() {
            return Ok(self);
        }
        if self.regime == Regime::Assignment {
            return Err(AssignError::BarredInAssignment);
        }
        let m = self.targets.len();
        for &(i, j) in pairs {
            self.check_index(Role::Robot, i, "a barred pair")?;
            self.check_index(Role::Target, j, "a barred pair")?;
            self.barred[i * m + j] = true;
        }
        self.check_feasible()?;
        Ok(self)
    }

    /// The same problem with the caller's ids for robots and targets.
    pub fn with_ids(mut self, robot_ids: Vec<usize>, target_ids: Vec<usize>) -> Result<Self> {
        if robot_ids.len() != self.robots.len() || target_ids.len() != self.targets.len() {
            return Err(AssignError::InvalidParameter {
                name: "ids",
                value: format!(
                    "{} robot ids, {} target ids",
                    robot_ids.len(),
                    target_ids.len()
                ),
                reason: "one id per robot and one per target are needed",
            });
        }
        self.robot_ids = robot_ids;
        self.target_ids = target_ids;
        Ok(self)
    }

    fn check_index(&self, role: Role, index: usize, context: &str) -> Result<()> {
        let count = match role {
            Role::Robot => self.robots.len(),
            Role::Target => self.targets.len(),
        };
        if index >= count {
            return Err(AssignError::UnknownIndex {
                role,
                index,
                count,
                context: context.to_string(),
            });
        }
        Ok(())
    }

    fn check_feasible(&self) -> Result<()> {
        let k = self.robots.len();
        match self.regime {
            Regime::Assignment => {
                let total = self.total_need();
                if total > k as u128 {
                    return Err(AssignError::DemandsExceedRobots { total, robots: k });
                }
            }
            Regime::Routing => {
                for j in 0..self.targets.len() {
                    let available = (0..k).filter(|&i| self.may_serve(i, j)).count();
                    if self.need[j] > available {
                        return Err(AssignError::TargetNeedsTooMany {
                            target: j,
                            need: self.need[j],
                            available,
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Robot positions.
    pub fn robots(&self) -> &[Point] {
        &self.robots
    }

    /// Target positions.
    pub fn targets(&self) -> &[Point] {
        &self.targets
    }

    /// Number of robots K.
    pub fn num_robots(&self) -> usize {
        self.robots.len()
    }

    /// Number of targets M.
    pub fn num_targets(&self) -> usize {
        self.targets.len()
    }

    /// Distinct robots target `j` needs.
    pub fn need(&self, j: usize) -> usize {
        self.need[j]
    }

    /// All needs.
    pub fn needs(&self) -> &[usize] {
        &self.need
    }

    /// Sum of the needs.
    pub fn total_need(&self) -> u128 {
        self.need.iter().map(|&n| n as u128).sum()
    }

    /// The regime.
    pub fn regime(&self) -> Regime {
        self.regime
    }

    /// Whether robot `i` may serve target `j` (it is not barred from it).
    #[inline]
    pub fn may_serve(&self, i: usize, j: usize) -> bool {
        !self.barred[i * self.targets.len() + j]
    }

    /// Whether any pair is barred.
    pub fn has_barred(&self) -> bool {
        self.barred.iter().any(|&b| b)
    }

    /// The caller's id of each robot.
    pub fn robot_ids(&self) -> &[usize] {
        &self.robot_ids
    }

    /// The caller's id of each target.
    pub fn target_ids(&self) -> &[usize] {
        &self.target_ids
    }

    /// Distance from robot `i` to target `j`.
    #[inline]
    pub fn robot_distance(&self, i: usize, j: usize) -> f64 {
        self.robots[i].distance(self.targets[j])
    }

    /// Distance between targets `a` and `b`.
    #[inline]
    pub fn target_distance(&self, a: usize, b: usize) -> f64 {
        self.targets[a].distance(self.targets[b])
    }

    /// Bounding box of robots and targets: (lower-left, upper-right).
    pub fn bounding_box(&self) -> (Point, Point) {
        let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
        let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in self.robots.iter().chain(&self.targets) {
            lo.x = lo.x.min(p.x);
            lo.y = lo.y.min(p.y);
            hi.x = hi.x.max(p.x);
            hi.y = hi.y.max(p.y);
        }
        (lo, hi)
    }

    /// Length of an open path from robot `i` through `route` in order.
    pub fn route_length(&self, i: usize, route: &[usize]) -> f64 {
        let mut at = self.robots[i];
        let mut len = 0.0;
        for &j in route {
            let t = self.targets[j];
            len += at.distance(t);
            at = t;
        }
        len
    }
}

/// One ordered route of targets per robot.
///
/// ```
/// use somkit_assign::plan::{Plan, Problem, Regime};
/// use somkit_assign::Point;
/// let p = Problem::new(
///     vec![Point::new(0.0, 0.0)],
///     vec![Point::new(1.0, 0.0), Point::new(3.0, 0.0)],
///     vec![1, 1],
///     Regime::Routing,
/// )?;
/// let plan = Plan::new(vec![vec![0, 1]]);
/// plan.check(&p)?;
/// assert_eq!(plan.lengths(&p), vec![3.0]);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Plan {
    routes: Vec<Vec<usize>>,
}

impl Plan {
    /// A plan from one route per robot.
    pub fn new(routes: Vec<Vec<usize>>) -> Self {
        Plan { routes }
    }

    /// K empty routes.
    pub fn empty(robots: usize) -> Self {
        Plan {
            routes: vec![Vec::new(); robots],
        }
    }

    /// The routes.
    pub fn routes(&self) -> &[Vec<usize>] {
        &self.routes
    }

    /// The route of robot `i`.
    pub fn route(&self, i: usize) -> &[usize] {
        &self.routes[i]
    }

    /// The routes, by value.
    pub fn into_routes(self) -> Vec<Vec<usize>> {
        self.routes
    }

    /// Checks the plan against a problem: one route per robot, valid target indices, no
    /// target twice in a route, no barred pair, at most one target per route in the
    /// assignment regime, and target j in exactly `need(j)` routes.
    pub fn check(&self, p: &Problem) -> Result<()> {
        let bad = |reason: String| Err(AssignError::InvalidPlan { reason });
        if self.routes.len() != p.num_robots() {
            return bad(format!(
                "{} routes for {} robots",
                self.routes.len(),
                p.num_robots()
            ));
        }
        let m = p.num_targets();
        let mut count = vec![0usize; m];
        let cap = p.regime().route_capacity();
        for (i, route) in self.routes.iter().enumerate() {
            if route.len() > cap {
                return bad(format!(
                    "robot {i} has {} targets in the assignment regime",
                    route.len()
                ));
            }
            for (pos, &j) in route.iter().enumerate() {
                if j >= m {
                    return bad(format!("robot {i} visits target {j} of {m}"));
                }
                if route[..pos].contains(&j) {
                    return bad(format!("robot {i} visits target {j} twice"));
                }
                if !p.may_serve(i, j) {
                    return bad(format!("robot {i} is barred from target {j}"));
                }
                count[j] += 1;
            }
        }
        for (j, &c) in count.iter().enumerate() {
            if c != p.need(j) {
                return bad(format!(
                    "target {j} is in {c} routes but needs {}",
                    p.need(j)
                ));
            }
        }
        Ok(())
    }

    /// Whether [`Plan::check`] passes.
    pub fn is_valid(&self, p: &Problem) -> bool {
        self.check(p).is_ok()
    }

    /// Length of each robot's open path.
    pub fn lengths(&self, p: &Problem) -> Vec<f64> {
        self.routes
            .iter()
            .enumerate()
            .map(|(i, r)| p.route_length(i, r))
            .collect()
    }

    /// Total length of all routes.
    pub fn total_length(&self, p: &Problem) -> f64 {
        self.lengths(p).iter().sum()
    }

    /// Length of the longest route.
    pub fn max_length(&self, p: &Problem) -> f64 {
        self.lengths(p).into_iter().fold(0.0, f64::max)
    }
}

/// Workload balance of path lengths: the longest over the mean of the robots that travel
/// at all (positive length); `None` when none does. 1 is perfect balance.
///
/// ```
/// use somkit_assign::plan::balance;
/// assert_eq!(balance(&[2.0, 1.0, 0.0]), Some(2.0 / 1.5));
/// assert_eq!(balance(&[0.0]), None);
/// ```
pub fn balance(lengths: &[f64]) -> Option<f64> {
    let active: Vec<f64> = lengths.iter().copied().filter(|&l| l > 0.0).collect();
    if active.is_empty() {
        return None;
    }
    let mean = active.iter().sum::<f64>() / active.len() as f64;
    let max = active.iter().copied().fold(0.0, f64::max);
    Some(max / mean)
}
