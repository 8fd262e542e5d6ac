//! The benefit of eq. 5: b(r, k) = f(rewd) − f(cost) when robot r is qualified for task k
//! and the reward covers the cost, 0 otherwise.
//!
//! Reward and cost are pluggable: anything implementing [`Reward`] or [`Cost`], closures
//! included. The defaults are those proposed for robot soccer: the task's value as the
//! reward ([`TaskValue`]) and a travel cost a·distance/speed + b·|heading error| +
//! c·distance ([`TravelCost`]: time to the pose, turning, and distance as the energy proxy).

use std::f64::consts::PI;

use crate::error::{AssignError, Result};

use super::ability::{Qualification, RoleInstance};

/// What a robot earns by doing a task, f(rewd).
pub trait Reward {
    /// The reward of robot `robot` for task `task`.
    fn reward(&self, inst: &RoleInstance, robot: usize, task: usize) -> f64;
}

/// What doing a task costs a robot, f(cost).
pub trait Cost {
    /// The cost of task `task` to robot `robot`.
    fn cost(&self, inst: &RoleInstance, robot: usize, task: usize) -> f64;
}

impl<F: Fn(&RoleInstance, usize, usize) -> f64> Reward for F {
    fn reward(&self, inst: &RoleInstance, robot: usize, task: usize) -> f64 {
        self(inst, robot, task)
    }
}

/// The task's value as the reward (the role priority in robot soccer).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TaskValue;

impl Reward for TaskValue {
    fn reward(&self, inst: &RoleInstance, _robot: usize, task: usize) -> f64 {
        inst.tasks()[task].value
    }
}

/// a·‖robot − pose‖/speed + b·|heading error| + c·‖robot − pose‖, where the heading error
/// is the turn (in [0, π]) that makes the robot face the pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TravelCost {
    /// Weight a of the travel time (default 1).
    pub time: f64,
    /// Weight b of the heading error in radians (default 0.5: a turn rate of 2 rad per
    /// time unit).
    pub heading: f64,
    /// Weight c of the distance, the energy proxy (default 0).
    pub energy: f64,
}

impl Default for TravelCost {
    fn default() -> Self {
        TravelCost {
            time: 1.0,
            heading: 0.5,
            energy: 0.0,
        }
    }
}

impl Cost for TravelCost {
    fn cost(&self, inst: &RoleInstance, robot: usize, task: usize) -> f64 {
        let r = &inst.robots()[robot];
        let goal = inst.tasks()[task].position;
        let d = r.position.distance(goal);
        let turn = if d > 0.0 {
            let bearing = (goal.y - r.position.y).atan2(goal.x - r.position.x);
            wrap(bearing - r.heading).abs()
        } else {
            0.0
        };
        self.time * d / r.speed + self.heading * turn + self.energy * d
    }
}

/// The angle wrapped to (−π, π].
pub fn wrap(a: f64) -> f64 {
    let mut x = a.rem_euclid(2.0 * PI);
    if x > PI {
        x -= 2.0 * PI;
    }
    x
}

/// A cost given as a closure (closures cannot implement both traits at once).
pub struct CostFn<F>(pub F);

impl<F: Fn(&RoleInstance, usize, usize) -> f64> Cost for CostFn<F> {
    fn cost(&self, inst: &RoleInstance, robot: usize, task: usize) -> f64 {
        (self.0)(inst, robot, task)
    }
}

/// The benefit model: qualification, reward and cost.
pub struct Benefit<'a> {
    /// The qualification test.
    pub qualification: Qualification,
    /// f(rewd).
    pub reward: &'a dyn Reward,
    /// f(cost).
    pub cost: &'a dyn Cost,
}

impl Default for Benefit<'static> {
    fn default() -> Self {
        const VALUE: TaskValue = TaskValue;
        const TRAVEL: TravelCost = TravelCost {
            time: 1.0,
            heading: 0.5,
            energy: 0.0,
        };
        Benefit {
            qualification: Qualification::default(),
            reward: &VALUE,
            cost: &TRAVEL,
        }
    }
}

impl Benefit<'_> {
    /// The K × M benefits and qualifications of an instance. Errors when a reward or cost
    /// is not finite.
    ///
    /// ```
    /// use somkit_assign::roles::{AbilitySet, Benefit, RoleInstance, RoleRobot, RoleTask};
    /// use somkit_assign::Point;
    /// let c = AbilitySet::new(["kick"])?;
    /// let robot = |x: f64, kick: f64| RoleRobot { position: Point::new(x, 0.0), heading: 0.0,
    ///                                             speed: 1.0, abilities: vec![kick] };
    /// let task = RoleTask { name: "attacker".into(), position: Point::new(3.0, 0.0),
    ///                       value: 10.0, stages: vec![vec![0.5]] };
    /// let inst = RoleInstance::new(c, vec![robot(0.0, 0.9), robot(2.0, 0.1)], vec![task])?;
    /// let b = Benefit::default().matrix(&inst)?;
    /// assert_eq!(b.benefit(0, 0), 10.0 - 3.0); // reward 10, 3 time units away
    /// assert_eq!(b.benefit(1, 0), 0.0);        // closer, but cannot kick
    /// assert!(!b.qualified(1, 0));
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn matrix(&self, inst: &RoleInstance) -> Result<BenefitMatrix> {
        let (k, m) = (inst.num_robots(), inst.num_tasks());
        let mut benefit = Vec::with_capacity(k * m);
        let mut qualified = Vec::with_capacity(k * m);
        for i in 0..k {
            for j in 0..m {
                let rewd = self.reward.reward(inst, i, j);
                let cost = self.cost.cost(inst, i, j);
                for (what, value) in [("reward", rewd), ("cost", cost)] {
                    if !value.is_finite() {
                        return Err(AssignError::NonFiniteBenefit {
                            what,
                            robot: i,
                            task: j,
                            value,
                        });
                    }
                }
                let q = inst.qualified(&self.qualification, i, j);
                qualified.push(q);
                benefit.push(if q && rewd >= cost { rewd - cost } else { 0.0 });
            }
        }
        Ok(BenefitMatrix {
            robots: k,
            tasks: m,
            benefit,
            qualified,
        })
    }
}

/// Benefits b(r, k) ≥ 0 and qualifications of every robot–task pair.
#[derive(Debug, Clone, PartialEq)]
pub struct BenefitMatrix {
    robots: usize,
    tasks: usize,
    benefit: Vec<f64>,
    qualified: Vec<bool>,
}

impl BenefitMatrix {
    /// A matrix from row-major values (K × M); benefits must be finite and ≥ 0.
    pub fn new(
        robots: usize,
        tasks: usize,
        benefit: Vec<f64>,
        qualified: Vec<bool>,
    ) -> Result<Self> {
        if robots.checked_mul(tasks) != Some(benefit.len()) || benefit.len() != qualified.len() {
            return Err(AssignError::BadShape {
                rows: robots,
                cols: tasks,
                len: benefit.len(),
                reason: "benefits and qualifications need robots x tasks values each",
            });
        }
        if let Some(p) = benefit.iter().position(|b| !(b.is_finite() && *b >= 0.0)) {
            return Err(AssignError::NonFiniteBenefit {
                what: "benefit",
                robot: p / tasks,
                task: p % tasks,
                value: benefit[p],
            });
        }
        Ok(BenefitMatrix {
            robots,
            tasks,
            benefit,
            qualified,
        })
    }

    /// Number of robots K.
    pub fn robots(&self) -> usize {
        self.robots
    }

    /// Number of tasks M.
    pub fn tasks(&self) -> usize {
        self.tasks
    }

    /// b(i, j).
    pub fn benefit(&self, i: usize, j: usize) -> f64 {
        self.benefit[i * self.tasks + j]
    }

    /// Whether robot i is qualified for task j.
    pub fn qualified(&self, i: usize, j: usize) -> bool {
        self.qualified[i * self.tasks + j]
    }

    /// Tasks that no robot is qualified for.
    pub fn unqualifiable_tasks(&self) -> Vec<usize> {
        (0..self.tasks)
            .filter(|&j| !(0..self.robots).any(|i| self.qualified(i, j)))
            .collect()
    }
}
