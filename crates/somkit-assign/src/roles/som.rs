//! The K-neuron SOM for roles, with qualification masks.
//!
//! The dynamics are those of [`crate::som::kneuron`]: one neuron per robot, starting at
//! the robot; the roles' positions (poses) are presented in a new random order every
//! epoch; the winner is the nearest neuron that has not won yet in the epoch. With
//! [`SomMask::Qualified`] (the default) a neuron may win or learn a role only when its
//! robot is qualified for it; [`SomMask::None`] is the plain SOM, blind to abilities. A
//! presentation without a free eligible neuron is skipped (so M > K works: in each epoch
//! some roles find no neuron).
//!
//! The SOM knows positions, not benefits. After the dynamics a robot that sits on a role
//! it may take keeps it (the lower robot index first); the roles still empty go to the
//! robots still free by the least extra travel from where the dynamics left them,
//! honouring [`Unqualified`] and filling as many roles as allowed pairs permit.

use crate::error::Result;
use crate::point::{polyline_length, Point};
use crate::som::kneuron::dynamics;
use crate::som::{KNeuronParams, KNeuronSom};

use super::ability::RoleInstance;
use super::benefit::BenefitMatrix;
use super::solve::{most_allowed_then_cheapest, RoleAssignment, Unqualified};

/// Which pairs the SOM's dynamics allow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SomMask {
    /// A neuron wins and learns only the roles its robot is qualified for (default).
    #[default]
    Qualified,
    /// Every neuron may win every role (the plain K-neuron SOM).
    None,
}

/// Work-unit distance under which a neuron sits on a role.
const ON_ROLE: f64 = 1e-9;

/// The result of a role SOM run.
#[derive(Debug, Clone, PartialEq)]
pub struct RoleSomOutcome {
    /// The role of each robot.
    pub assignment: RoleAssignment,
    /// Per robot, its start and its position after every epoch, ending on its role (or
    /// where the dynamics left it when it has none).
    pub trajectories: Vec<Vec<Point>>,
    /// Epochs run.
    pub epochs: usize,
    /// Whether the run stopped because no weight moved more than ε.
    pub converged: bool,
    /// Robots the completion sent to a role after the dynamics.
    pub completed: usize,
    /// Total length of the trajectories.
    pub travelled: f64,
}

/// A checked role SOM.
#[derive(Debug, Clone, PartialEq)]
pub struct RoleSom {
    params: KNeuronParams,
    mask: SomMask,
}

impl RoleSom {
    /// A role SOM with checked K-neuron parameters.
    pub fn new(params: KNeuronParams, mask: SomMask) -> Result<Self> {
        KNeuronSom::new(params.clone())?;
        Ok(RoleSom { params, mask })
    }

    /// The parameters.
    pub fn params(&self) -> &KNeuronParams {
        &self.params
    }

    /// The mask.
    pub fn mask(&self) -> SomMask {
        self.mask
    }

    /// Runs the SOM on an instance with its benefit matrix (for qualifications).
    ///
    /// ```
    /// use somkit_assign::roles::{generate::RoleGenerator, Benefit, RoleSom, SomMask, Unqualified};
    /// use somkit_assign::som::KNeuronParams;
    /// let inst = RoleGenerator::new(5, 5).generate(7)?;
    /// let b = Benefit::default().matrix(&inst)?;
    /// let out = RoleSom::new(KNeuronParams::default(), SomMask::Qualified)?
    ///     .solve(&inst, &b, Unqualified::Forbidden)?;
    /// assert_eq!(out.assignment.unqualified(&b), 0);
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn solve(
        &self,
        inst: &RoleInstance,
        b: &BenefitMatrix,
        unqualified: Unqualified,
    ) -> Result<RoleSomOutcome> {
        let robots: Vec<Point> = inst.robots().iter().map(|r| r.position).collect();
        let roles: Vec<Point> = inst.tasks().iter().map(|t| t.position).collect();
        let unit = self.params.scaling.unit(bounding_box(&robots, &roles));
        let eligible = |i: usize, j: usize| self.mask == SomMask::None || b.qualified(i, j);
        let run = dynamics(
            &self.params,
            &robots,
            &roles,
            (0..roles.len()).collect(),
            unit,
            &eligible,
        );
        let mut trajectories = run.trajectories;
        let finals: Vec<Point> = trajectories
            .iter()
            .map(|t| *t.last().expect("a trajectory has its start"))
            .collect();
        let (task_of, completed) =
            read_roles(&finals, &roles, unit, &|i, j| unqualified.allows(b, i, j));
        for (traj, t) in trajectories.iter_mut().zip(&task_of) {
            if let Some(j) = *t {
                let last = traj.last_mut().expect("a trajectory has its start");
                if last.distance(roles[j]) <= ON_ROLE * unit {
                    *last = roles[j];
                } else {
                    traj.push(roles[j]);
                }
            }
        }
        let travelled = trajectories.iter().map(|t| polyline_length(t)).sum();
        Ok(RoleSomOutcome {
            assignment: RoleAssignment { task_of },
            trajectories,
            epochs: run.epochs,
            converged: run.converged,
            completed,
            travelled,
        })
    }
}

/// Robots on a role they may take keep it; the rest are matched by least extra travel.
fn read_roles(
    finals: &[Point],
    roles: &[Point],
    unit: f64,
    allowed: &dyn Fn(usize, usize) -> bool,
) -> (Vec<Option<usize>>, usize) {
    let mut task_of = vec![None; finals.len()];
    let mut taken = vec![false; roles.len()];
    for (i, p) in finals.iter().enumerate() {
        let on = (0..roles.len())
            .find(|&j| !taken[j] && allowed(i, j) && p.distance(roles[j]) <= ON_ROLE * unit);
        if let Some(j) = on {
            task_of[i] = Some(j);
            taken[j] = true;
        }
    }
    let free_robots: Vec<usize> = (0..finals.len())
        .filter(|&i| task_of[i].is_none())
        .collect();
    let open_roles: Vec<usize> = (0..roles.len()).filter(|&j| !taken[j]).collect();
    if free_robots.is_empty() || open_roles.is_empty() {
        return (task_of, 0);
    }
    let matched = most_allowed_then_cheapest(
        free_robots.len(),
        open_roles.len(),
        &|a, c| finals[free_robots[a]].distance(roles[open_roles[c]]),
        &|a, c| allowed(free_robots[a], open_roles[c]),
    );
    let mut completed = 0;
    for (a, c) in matched.into_iter().enumerate() {
        if let Some(c) = c {
            task_of[free_robots[a]] = Some(open_roles[c]);
            completed += 1;
        }
    }
    (task_of, completed)
}

fn bounding_box(a: &[Point], b: &[Point]) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in a.iter().chain(b) {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    (lo, hi)
}
