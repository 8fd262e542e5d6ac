//! Role re-assignment in the simulator: the master agent's "reallocate roles".
//!
//! A [`RolePlanner`] plays the roles of a [`RoleInstance`] as the targets of a
//! [`crate::simulate::Scenario`] (target j is task j; the scenario's robots are the
//! instance's robots, in order). The simulator asks it again whenever something changes:
//! a robot breaks down (it leaves the team) or a task enters a new stage
//! ([`crate::simulate::Event::Stage`]: its requirements change, so who is qualified
//! changes). Each time it assigns the open roles to the robots still free, at their
//! current positions, with its [`RoleMethod`], and keeps a record of the plan.
//!
//! Every open role must get a robot (the simulator's plans cover every open target). With
//! [`Unqualified::Zero`] that always works when there are robots enough; with
//! [`Unqualified::Forbidden`] a role that no free robot may take ends the run with an
//! error naming the role.

use serde::Serialize;

use crate::error::{AssignError, Result};
use crate::plan::{Plan, Problem};
use crate::simulate::Planner;
use crate::som::KNeuronParams;

use super::ability::{Qualification, RoleInstance};
use super::benefit::{Benefit, Cost, Reward, TaskValue, TravelCost};
use super::compare::RoleMethod;
use super::solve::Unqualified;

/// One plan of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RolePlan {
    /// The stage of every task when the plan was made.
    pub stages: Vec<usize>,
    /// (robot, task) pairs, by scenario indices.
    pub pairs: Vec<(usize, usize)>,
    /// Total benefit of the plan.
    pub benefit: f64,
    /// Unqualified robots on roles.
    pub unqualified: usize,
}

/// Assigns roles at every change of a simulation.
pub struct RolePlanner {
    instance: RoleInstance,
    method: RoleMethod,
    qualification: Qualification,
    reward: Box<dyn Reward>,
    cost: Box<dyn Cost>,
    unqualified: Unqualified,
    som: KNeuronParams,
    history: Vec<RolePlan>,
}

impl RolePlanner {
    /// A planner for the roles of `instance` with `method`, the default benefit (task value
    /// minus [`TravelCost`]) and [`Unqualified::Zero`].
    pub fn new(instance: RoleInstance, method: RoleMethod) -> Self {
        RolePlanner {
            instance,
            method,
            qualification: Qualification::default(),
            reward: Box::new(TaskValue),
            cost: Box::new(TravelCost::default()),
            unqualified: Unqualified::Zero,
            som: KNeuronParams::default(),
            history: Vec::new(),
        }
    }

    /// Sets the qualification rule.
    pub fn qualification(mut self, rule: Qualification) -> Self {
        self.qualification = rule;
        self
    }

    /// Sets the reward and the cost.
    pub fn benefit(mut self, reward: Box<dyn Reward>, cost: Box<dyn Cost>) -> Self {
        self.reward = reward;
        self.cost = cost;
        self
    }

    /// Sets what unqualified pairs may do.
    pub fn unqualified(mut self, rule: Unqualified) -> Self {
        self.unqualified = rule;
        self
    }

    /// Sets the SOM parameters (plan number c runs with seed `seed + c`).
    pub fn som(mut self, params: KNeuronParams) -> Self {
        self.som = params;
        self
    }

    /// The plans made so far.
    pub fn history(&self) -> &[RolePlan] {
        &self.history
    }

    /// The instance, with the tasks' current stages.
    pub fn instance(&self) -> &RoleInstance {
        &self.instance
    }
}

impl Planner for RolePlanner {
    fn name(&self) -> String {
        format!("roles: {}", self.method.name())
    }

    fn plan(&mut self, problem: &Problem) -> Result<Plan> {
        if let Some(j) = (0..problem.num_targets()).find(|&j| problem.need(j) != 1) {
            return Err(AssignError::InvalidScenario {
                reason: format!(
                    "role {} needs {} robots, but a role takes one",
                    problem.target_ids()[j],
                    problem.need(j)
                ),
            });
        }
        let (robots, tasks) = (problem.robot_ids(), problem.target_ids());
        let inst = self.instance.select(robots, problem.robots(), tasks)?;
        let benefit = Benefit {
            qualification: self.qualification,
            reward: self.reward.as_ref(),
            cost: self.cost.as_ref(),
        };
        let b = benefit.matrix(&inst)?;
        let name = |q: usize| inst.tasks()[q].name.clone();
        self.unqualified
            .check(&b, &name)
            .map_err(|e| global_task(e, tasks))?;
        let seed = self.som.seed.wrapping_add(self.history.len() as u64);
        let a = self
            .method
            .assign(&inst, &b, self.unqualified, &self.som, seed)?;
        let robot_of = a.robot_of(tasks.len());
        if let Some(q) = robot_of.iter().position(Option::is_none) {
            return Err(AssignError::InvalidPlan {
                reason: format!(
                    "{} left role {} ({}) without a robot it may take",
                    self.method.name(),
                    tasks[q],
                    name(q)
                ),
            });
        }
        self.history.push(RolePlan {
            stages: (0..self.instance.num_tasks())
                .map(|j| self.instance.stage(j))
                .collect(),
            pairs: a.pairs().map(|(i, q)| (robots[i], tasks[q])).collect(),
            benefit: a.total_benefit(&b),
            unqualified: a.unqualified(&b),
        });
        Ok(Plan::new(
            a.task_of
                .iter()
                .map(|t| t.iter().copied().collect())
                .collect(),
        ))
    }

    fn task_stage(&mut self, target: usize, stage: usize) {
        if target < self.instance.num_tasks() {
            self.instance.set_stage(target, stage);
        }
    }
}

/// The error with the task named by its scenario index.
fn global_task(e: AssignError, tasks: &[usize]) -> AssignError {
    match e {
        AssignError::NoQualifiedRobot { task, name } => AssignError::NoQualifiedRobot {
            task: tasks[task],
            name,
        },
        other => other,
    }
}
