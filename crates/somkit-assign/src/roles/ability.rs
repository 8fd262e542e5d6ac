//! Abilities, robots, tasks and qualification (eqs. 1–4 of Yang et al., ICONIP 2007).
//!
//! An ability set C = {c_1, …, c_n} names the unitary abilities (kick, speed, sensing, …)
//! and gives each a magnitude c_i (1 unless the abilities have measured scales). A robot has
//! a level r_i ≥ 0 for each ability (0: not possessed). A task has m stages (or
//! requirements), each a row t_s1..t_sn ≥ 0 (0: not needed), so its requirement matrix is
//! m × n. Its ability vector is A_t(s) = Σ_i t_si·c_i (eq. 3); the robot's is
//! A_r(s) = Σ_i r_si·c_i (eq. 4), where the robot's row for stage s holds its levels of
//! the abilities that stage needs ([`RobotRows::Relevant`], the default) or all of its
//! levels ([`RobotRows::All`]). The robot is qualified when A_r(s) ≥ A_t(s) for every
//! stage s in scope ([`Compare::StageSums`], the paper's test), or, stricter, when it has
//! every needed ability at the needed level ([`Compare::EveryAbility`]). The stages in
//! scope are those not yet finished ([`StageScope::Remaining`], default) or the current
//! one only ([`StageScope::Current`]).

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result, Role};
use crate::point::Point;

/// The unitary abilities and their magnitudes c_i.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AbilitySet {
    names: Vec<String>,
    magnitudes: Vec<f64>,
}

impl AbilitySet {
    /// Abilities with unit magnitudes (c_i = 1).
    ///
    /// ```
    /// use somkit_assign::roles::AbilitySet;
    /// let c = AbilitySet::new(["kick", "speed"])?;
    /// assert_eq!(c.len(), 2);
    /// assert_eq!(c.magnitudes(), &[1.0, 1.0]);
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn new<S: Into<String>>(names: impl IntoIterator<Item = S>) -> Result<Self> {
        let names: Vec<String> = names.into_iter().map(Into::into).collect();
        let magnitudes = vec![1.0; names.len()];
        AbilitySet::with_magnitudes(names, magnitudes)
    }

    /// Abilities with measured magnitudes c_i > 0.
    pub fn with_magnitudes(names: Vec<String>, magnitudes: Vec<f64>) -> Result<Self> {
        if names.is_empty() {
            return Err(AssignError::InvalidParameter {
                name: "abilities",
                value: "[]".into(),
                reason: "at least one ability is needed",
            });
        }
        if magnitudes.len() != names.len() {
            return Err(AssignError::AbilityCountMismatch {
                owner: "ability set",
                index: 0,
                got: magnitudes.len(),
                expected: names.len(),
            });
        }
        if let Some(i) = magnitudes.iter().position(|c| !(c.is_finite() && *c > 0.0)) {
            return Err(AssignError::BadAbility {
                owner: "ability set",
                index: 0,
                ability: i,
                value: magnitudes[i],
            });
        }
        Ok(AbilitySet { names, magnitudes })
    }

    /// Number of abilities n.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Always false: a set holds at least one ability.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The magnitudes c_i.
    pub fn magnitudes(&self) -> &[f64] {
        &self.magnitudes
    }

    /// Σ_i x_i·c_i, the ability value of one row (eqs. 1–4).
    pub fn value(&self, row: &[f64]) -> f64 {
        row.iter().zip(&self.magnitudes).map(|(x, c)| x * c).sum()
    }
}

/// A robot: where it is, where it faces, how fast it moves and what it can do.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoleRobot {
    /// Position.
    pub position: Point,
    /// Heading in radians (field frame).
    #[serde(default)]
    pub heading: f64,
    /// Top speed (distance per unit time), > 0.
    #[serde(default = "unit_speed")]
    pub speed: f64,
    /// Level of each ability of the set, ≥ 0 (0: not possessed).
    pub abilities: Vec<f64>,
}

fn unit_speed() -> f64 {
    1.0
}

/// A task (a role): where it is done, what it is worth and what each stage requires.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoleTask {
    /// A name for tables ("attacker").
    #[serde(default)]
    pub name: String,
    /// The pose's position: where a robot must go to take the role.
    pub position: Point,
    /// Its value, what the default reward pays.
    pub value: f64,
    /// Requirement rows, one per stage: m × n levels ≥ 0.
    pub stages: Vec<Vec<f64>>,
}

/// How a robot's ability vector is compared with a task's (eqs. 3–4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Compare {
    /// A_r(s) ≥ A_t(s) for every stage s in scope, with A(s) = Σ_i x_si·c_i (the paper's
    /// test; default).
    #[default]
    StageSums,
    /// r_i ≥ t_si for every ability i and stage s in scope (no ability makes up for another).
    EveryAbility,
}

/// Which of the robot's levels fill its row for a stage (r_si of eq. 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotRows {
    /// The levels of the abilities the stage needs, 0 elsewhere (default): an ability the
    /// task does not use adds nothing.
    #[default]
    Relevant,
    /// All of the robot's levels, in every row.
    All,
}

/// Which stages of a task a robot must be qualified for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StageScope {
    /// The current stage and every later one (default; a fresh task: all m rows).
    #[default]
    Remaining,
    /// The current stage only.
    Current,
}

/// The qualification test: each choice the paper leaves open, with its default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Qualification {
    /// How vectors are compared (default [`Compare::StageSums`]).
    #[serde(default)]
    pub compare: Compare,
    /// Which levels fill the robot's rows (default [`RobotRows::Relevant`]).
    #[serde(default)]
    pub robot_rows: RobotRows,
    /// Which stages count (default [`StageScope::Remaining`]).
    #[serde(default)]
    pub scope: StageScope,
}

/// Slack under which a robot still counts as meeting a requirement (rounding).
const QUALIFY_TOLERANCE: f64 = 1e-12;

impl Qualification {
    /// Whether `robot` is qualified for `task` at stage `stage` under the ability set `c`.
    ///
    /// ```
    /// use somkit_assign::roles::{AbilitySet, Compare, Qualification, RoleRobot, RoleTask};
    /// use somkit_assign::Point;
    /// let c = AbilitySet::new(["kick", "speed"])?;
    /// let robot = RoleRobot { position: Point::new(0.0, 0.0), heading: 0.0, speed: 1.0,
    ///                         abilities: vec![0.2, 0.9] };
    /// let task = RoleTask { name: "attacker".into(), position: Point::new(1.0, 0.0),
    ///                       value: 10.0, stages: vec![vec![0.5, 0.5]] };
    /// // 0.2 + 0.9 ≥ 0.5 + 0.5: qualified by the paper's sums…
    /// assert!(Qualification::default().qualified(&c, &robot, &task, 0));
    /// // …but its kick is too weak ability by ability.
    /// let strict = Qualification { compare: Compare::EveryAbility, ..Default::default() };
    /// assert!(!strict.qualified(&c, &robot, &task, 0));
    /// # Ok::<(), somkit_assign::AssignError>(())
    /// ```
    pub fn qualified(
        &self,
        c: &AbilitySet,
        robot: &RoleRobot,
        task: &RoleTask,
        stage: usize,
    ) -> bool {
        let rows = match self.scope {
            StageScope::Remaining => &task.stages[stage.min(task.stages.len() - 1)..],
            StageScope::Current => {
                let s = stage.min(task.stages.len() - 1);
                &task.stages[s..=s]
            }
        };
        rows.iter()
            .all(|need| self.meets(c, &robot.abilities, need))
    }

    fn meets(&self, c: &AbilitySet, have: &[f64], need: &[f64]) -> bool {
        match self.compare {
            Compare::EveryAbility => have
                .iter()
                .zip(need)
                .all(|(r, t)| *r + QUALIFY_TOLERANCE >= *t),
            Compare::StageSums => {
                let robot_value: f64 = have
                    .iter()
                    .zip(need)
                    .zip(c.magnitudes())
                    .map(|((r, t), ci)| match self.robot_rows {
                        RobotRows::Relevant if *t == 0.0 => 0.0,
                        _ => r * ci,
                    })
                    .sum();
                robot_value + QUALIFY_TOLERANCE >= c.value(need)
            }
        }
    }
}

/// A checked role-assignment instance: an ability set, K robots and M tasks, each task at
/// its current stage.
///
/// ```
/// use somkit_assign::roles::{AbilitySet, RoleInstance, RoleRobot, RoleTask};
/// use somkit_assign::Point;
/// let c = AbilitySet::new(["kick"])?;
/// let robot = RoleRobot { position: Point::new(0.0, 0.0), heading: 0.0, speed: 1.0,
///                         abilities: vec![f64::NAN] };
/// let task = RoleTask { name: "attacker".into(), position: Point::new(1.0, 0.0),
///                       value: 10.0, stages: vec![vec![0.5]] };
/// let err = RoleInstance::new(c, vec![robot], vec![task]).unwrap_err();
/// assert_eq!(err.to_string(), "robot 0 has an invalid value NaN for ability 0: \
///                              levels must be finite and non-negative");
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoleInstance {
    abilities: AbilitySet,
    robots: Vec<RoleRobot>,
    tasks: Vec<RoleTask>,
    stage: Vec<usize>,
}

impl RoleInstance {
    /// Checks and builds an instance, every task at stage 0.
    ///
    /// Errors on no robots or tasks, a task without stages, a level vector of the wrong
    /// length, a NaN, infinite or negative level, a non-finite position, heading or value,
    /// or a speed that is not finite and positive.
    pub fn new(
        abilities: AbilitySet,
        robots: Vec<RoleRobot>,
        tasks: Vec<RoleTask>,
    ) -> Result<Self> {
        if robots.is_empty() {
            return Err(AssignError::NoRobots);
        }
        if tasks.is_empty() {
            return Err(AssignError::NoTargets);
        }
        let n = abilities.len();
        for (i, r) in robots.iter().enumerate() {
            check_levels("robot", i, &r.abilities, n)?;
            check_point(Role::Robot, i, r.position)?;
            finite("robot heading", r.heading)?;
            if !(r.speed.is_finite() && r.speed > 0.0) {
                return Err(AssignError::InvalidParameter {
                    name: "robot speed",
                    value: r.speed.to_string(),
                    reason: "must be finite and positive",
                });
            }
        }
        for (j, t) in tasks.iter().enumerate() {
            if t.stages.is_empty() {
                return Err(AssignError::InvalidParameter {
                    name: "task stages",
                    value: format!("task {j} has none"),
                    reason: "every task needs at least one requirement row",
                });
            }
            for row in &t.stages {
                check_levels("task", j, row, n)?;
            }
            check_point(Role::Target, j, t.position)?;
            finite("task value", t.value)?;
        }
        let stage = vec![0; tasks.len()];
        Ok(RoleInstance {
            abilities,
            robots,
            tasks,
            stage,
        })
    }

    /// The ability set.
    pub fn abilities(&self) -> &AbilitySet {
        &self.abilities
    }

    /// The robots.
    pub fn robots(&self) -> &[RoleRobot] {
        &self.robots
    }

    /// The tasks.
    pub fn tasks(&self) -> &[RoleTask] {
        &self.tasks
    }

    /// Number of robots K.
    pub fn num_robots(&self) -> usize {
        self.robots.len()
    }

    /// Number of tasks M.
    pub fn num_tasks(&self) -> usize {
        self.tasks.len()
    }

    /// The current stage of task `j`.
    pub fn stage(&self, j: usize) -> usize {
        self.stage[j]
    }

    /// Moves task `j` to stage `s` (clamped to its last stage).
    pub fn set_stage(&mut self, j: usize, s: usize) {
        self.stage[j] = s.min(self.tasks[j].stages.len() - 1);
    }

    /// Whether robot `i` is qualified for task `j` at its current stage.
    pub fn qualified(&self, rule: &Qualification, i: usize, j: usize) -> bool {
        rule.qualified(
            &self.abilities,
            &self.robots[i],
            &self.tasks[j],
            self.stage[j],
        )
    }

    /// The same instance without the robots in `removed` (they broke down); the others keep
    /// their order. Errors when no robot is left.
    pub fn without_robots(&self, removed: &[usize]) -> Result<Self> {
        let robots: Vec<RoleRobot> = (0..self.robots.len())
            .filter(|i| !removed.contains(i))
            .map(|i| self.robots[i].clone())
            .collect();
        if robots.is_empty() {
            return Err(AssignError::NoRobots);
        }
        Ok(RoleInstance {
            robots,
            ..self.clone()
        })
    }

    /// The same instance with the robots at other positions (same count and order).
    pub fn with_robot_positions(&self, positions: &[Point]) -> Result<Self> {
        if positions.len() != self.robots.len() {
            return Err(AssignError::InvalidParameter {
                name: "positions",
                value: positions.len().to_string(),
                reason: "one position per robot is needed",
            });
        }
        let mut out = self.clone();
        for (i, (r, p)) in out.robots.iter_mut().zip(positions).enumerate() {
            check_point(Role::Robot, i, *p)?;
            r.position = *p;
        }
        Ok(out)
    }
}

fn check_levels(owner: &'static str, index: usize, levels: &[f64], n: usize) -> Result<()> {
    if levels.len() != n {
        return Err(AssignError::AbilityCountMismatch {
            owner,
            index,
            got: levels.len(),
            expected: n,
        });
    }
    match levels.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
        Some(ability) => Err(AssignError::BadAbility {
            owner,
            index,
            ability,
            value: levels[ability],
        }),
        None => Ok(()),
    }
}

fn check_point(role: Role, index: usize, p: Point) -> Result<()> {
    p.check(role, index)
}

fn finite(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(AssignError::InvalidParameter {
            name,
            value: v.to_string(),
            reason: "must be finite",
        })
    }
}

impl RoleInstance {
    /// The robots `robots` (at `positions`) and the tasks `tasks` of this instance, in
    /// those orders, the tasks at their current stages.
    pub fn select(&self, robots: &[usize], positions: &[Point], tasks: &[usize]) -> Result<Self> {
        let known = |role: Role, index: usize, count: usize| {
            if index < count {
                Ok(())
            } else {
                Err(AssignError::UnknownIndex {
                    role,
                    index,
                    count,
                    context: "the role instance".into(),
                })
            }
        };
        for &i in robots {
            known(Role::Robot, i, self.robots.len())?;
        }
        for &j in tasks {
            known(Role::Target, j, self.tasks.len())?;
        }
        let picked = RoleInstance::new(
            self.abilities.clone(),
            robots.iter().map(|&i| self.robots[i].clone()).collect(),
            tasks.iter().map(|&j| self.tasks[j].clone()).collect(),
        )?;
        let mut out = picked.with_robot_positions(positions)?;
        out.stage = tasks.iter().map(|&j| self.stage[j]).collect();
        Ok(out)
    }
}
