//! Role assignment by maximum benefit: the exact optimum and the greedy rule.
//!
//! Each robot takes at most one role and each role at most one robot. Unqualified pairs
//! either count with benefit 0 and may fill a role ([`Unqualified::Zero`], eq. 5 as
//! written; the default) or may never be chosen ([`Unqualified::Forbidden`]).
//!
//! - [`exact`]: among the assignments that fill as many roles as the allowed pairs permit,
//!   one with the largest total benefit. With [`Unqualified::Zero`] every pair is allowed
//!   and has b ≥ 0, so this is simply the maximum total benefit, with min(K, M) roles
//!   filled. It is a linear assignment problem on −b, solved by [`crate::exact::lap`];
//!   forbidden pairs cost more than any benefit can make up, so the solver uses one only
//!   where no allowed pair can fill the role, and such a pair is then dropped.
//! - [`greedy`]: the largest remaining benefit first (ties to the lower robot, then task
//!   index), until no allowed pair is left: the common robot-soccer practice.

use serde::{Deserialize, Serialize};

use crate::error::{AssignError, Result};
use crate::exact::{lap, CostMatrix};

use super::benefit::BenefitMatrix;

/// What unqualified robot–role pairs may do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Unqualified {
    /// Benefit 0, and they may fill a role (eq. 5 as written; default).
    #[default]
    Zero,
    /// Never chosen: a role no free qualified robot can take stays empty.
    Forbidden,
}

impl Unqualified {
    /// Whether the pair (i, j) may be chosen.
    pub fn allows(self, b: &BenefitMatrix, i: usize, j: usize) -> bool {
        self == Unqualified::Zero || b.qualified(i, j)
    }

    /// With [`Unqualified::Forbidden`], errors when some task has no qualified robot at
    /// all (it could never be served); with [`Unqualified::Zero`] never.
    pub fn check(self, b: &BenefitMatrix, names: &dyn Fn(usize) -> String) -> Result<()> {
        if self == Unqualified::Forbidden {
            if let Some(&task) = b.unqualifiable_tasks().first() {
                return Err(AssignError::NoQualifiedRobot {
                    task,
                    name: names(task),
                });
            }
        }
        Ok(())
    }
}

/// Which role each robot took.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RoleAssignment {
    /// The task of each robot, `None` when it has none.
    pub task_of: Vec<Option<usize>>,
}

impl RoleAssignment {
    /// The robot of each of `tasks` tasks, `None` when the role is empty.
    pub fn robot_of(&self, tasks: usize) -> Vec<Option<usize>> {
        let mut out = vec![None; tasks];
        for (i, t) in self.task_of.iter().enumerate() {
            if let Some(j) = *t {
                out[j] = Some(i);
            }
        }
        out
    }

    /// Σ b over the chosen pairs.
    pub fn total_benefit(&self, b: &BenefitMatrix) -> f64 {
        self.pairs().map(|(i, j)| b.benefit(i, j)).sum()
    }

    /// The chosen (robot, task) pairs.
    pub fn pairs(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.task_of
            .iter()
            .enumerate()
            .filter_map(|(i, t)| t.map(|j| (i, j)))
    }

    /// Number of roles filled.
    pub fn filled(&self) -> usize {
        self.pairs().count()
    }

    /// Chosen pairs whose robot is not qualified.
    pub fn unqualified(&self, b: &BenefitMatrix) -> usize {
        self.pairs().filter(|&(i, j)| !b.qualified(i, j)).count()
    }

    /// Tasks that end without a qualified robot (empty, or taken by an unqualified one).
    pub fn tasks_without_qualified(&self, b: &BenefitMatrix) -> usize {
        self.robot_of(b.tasks())
            .iter()
            .enumerate()
            .filter(|(j, r)| !r.is_some_and(|i| b.qualified(i, *j)))
            .count()
    }

    /// Checks the shape: one entry per robot, tasks in range, no task taken twice.
    pub fn check(&self, b: &BenefitMatrix) -> Result<()> {
        let bad = |reason: String| Err(AssignError::InvalidAssignment { reason });
        if self.task_of.len() != b.robots() {
            return bad(format!(
                "{} entries for {} robots",
                self.task_of.len(),
                b.robots()
            ));
        }
        let mut taken = vec![false; b.tasks()];
        for (i, j) in self.pairs() {
            if j >= b.tasks() {
                return bad(format!("robot {i} takes task {j} of {}", b.tasks()));
            }
            if std::mem::replace(&mut taken[j], true) {
                return bad(format!("task {j} is taken twice"));
            }
        }
        Ok(())
    }
}

/// The assignment with the most roles filled by allowed pairs and, among those, the largest
/// total benefit (see the module documentation).
///
/// ```
/// use somkit_assign::roles::{solve, BenefitMatrix, Unqualified};
/// // Robot 0 is qualified for both roles, robot 1 for role 0 only.
/// let b = BenefitMatrix::new(2, 2, vec![5.0, 4.0, 3.0, 0.0],
///                            vec![true, true, true, false])?;
/// let a = solve::exact(&b, Unqualified::Forbidden);
/// assert_eq!(a.task_of, vec![Some(1), Some(0)]); // 4 + 3 beats 5 alone
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn exact(b: &BenefitMatrix, unqualified: Unqualified) -> RoleAssignment {
    let task_of =
        most_allowed_then_cheapest(b.robots(), b.tasks(), &|i, j| -b.benefit(i, j), &|i, j| {
            unqualified.allows(b, i, j)
        });
    RoleAssignment { task_of }
}

/// A matching of rows to columns with the most allowed pairs and, among those, the least
/// total cost; disallowed pairs are never returned.
///
/// A disallowed pair costs more than the costs of all rows can differ by, so the linear
/// assignment solver takes one only where no allowed pair can fill the column (or row),
/// and it is then dropped.
pub(crate) fn most_allowed_then_cheapest(
    rows: usize,
    cols: usize,
    cost: &dyn Fn(usize, usize) -> f64,
    allowed: &dyn Fn(usize, usize) -> bool,
) -> Vec<Option<usize>> {
    let spread: f64 = (0..rows)
        .map(|i| (0..cols).map(|j| cost(i, j).abs()).fold(0.0, f64::max))
        .sum();
    let disallowed_cost = 1.0 + 2.0 * spread;
    let matrix = CostMatrix::from_fn(rows, cols, |i, j| {
        if allowed(i, j) {
            cost(i, j)
        } else {
            disallowed_cost
        }
    })
    .expect("costs are finite");
    lap::solve(&matrix)
        .row_to_col
        .iter()
        .enumerate()
        .map(|(i, c)| c.filter(|&j| allowed(i, j)))
        .collect()
}

/// Largest benefit first among the allowed pairs of free robots and free roles, until none
/// is left.
///
/// ```
/// use somkit_assign::roles::{solve, BenefitMatrix, Unqualified};
/// let b = BenefitMatrix::new(2, 2, vec![5.0, 4.0, 3.0, 0.0],
///                            vec![true, true, true, false])?;
/// // Greedy takes 5 first and then has nothing allowed for robot 1.
/// assert_eq!(solve::greedy(&b, Unqualified::Forbidden).task_of, vec![Some(0), None]);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn greedy(b: &BenefitMatrix, unqualified: Unqualified) -> RoleAssignment {
    let (k, m) = (b.robots(), b.tasks());
    let mut pairs: Vec<(usize, usize)> = (0..k)
        .flat_map(|i| (0..m).map(move |j| (i, j)))
        .filter(|&(i, j)| unqualified.allows(b, i, j))
        .collect();
    // Stable sort: equal benefits keep the (robot, task) order.
    pairs.sort_by(|&(a, c), &(d, e)| b.benefit(d, e).total_cmp(&b.benefit(a, c)));
    let mut task_of = vec![None; k];
    let mut taken = vec![false; m];
    for (i, j) in pairs {
        if task_of[i].is_none() && !taken[j] {
            task_of[i] = Some(j);
            taken[j] = true;
        }
    }
    RoleAssignment { task_of }
}
