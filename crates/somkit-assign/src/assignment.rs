//! An assignment: one target index per robot.

use crate::error::{AssignError, Result};
use crate::instance::Instance;

/// One target index per robot: `targets()[i]` is the target robot `i` goes to.
///
/// ```
/// use somkit_assign::{Assignment, Instance, Point};
/// let inst = Instance::new(
///     vec![Point::new(0.0, 0.0), Point::new(4.0, 0.0)],
///     vec![Point::new(0.0, 3.0), Point::new(4.0, 3.0)],
/// )?;
/// let a = Assignment::new(vec![0, 1]);
/// a.check(&inst)?;
/// assert_eq!(a.cost(&inst), 6.0);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Assignment(Vec<usize>);

impl Assignment {
    /// An assignment from one target index per robot (checked against an instance by
    /// [`Assignment::check`]).
    pub fn new(targets: Vec<usize>) -> Self {
        Assignment(targets)
    }

    /// The target of each robot.
    pub fn targets(&self) -> &[usize] {
        &self.0
    }

    /// The target of robot `i`.
    pub fn target_of(&self, i: usize) -> usize {
        self.0[i]
    }

    /// The target indices, by value.
    pub fn into_vec(self) -> Vec<usize> {
        self.0
    }

    /// Number of robots.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Whether there are no robots.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Number of robots on each of `m` targets (indices ≥ m are ignored).
    pub fn counts(&self, m: usize) -> Vec<usize> {
        let mut c = vec![0; m];
        for &t in &self.0 {
            if t < m {
                c[t] += 1;
            }
        }
        c
    }

    /// Total straight-line distance from every robot to its target.
    ///
    /// The assignment must fit the instance (see [`Assignment::check`]).
    pub fn cost(&self, inst: &Instance) -> f64 {
        self.0
            .iter()
            .enumerate()
            .map(|(i, &j)| inst.distance(i, j))
            .sum()
    }

    /// Checks that the assignment is feasible: one valid target per robot, and every target
    /// j reached by at least n_j robots (1 without demands).
    pub fn check(&self, inst: &Instance) -> Result<()> {
        self.check_shape(inst)?;
        let counts = self.counts(inst.num_targets());
        for (j, &c) in counts.iter().enumerate() {
            let need = inst.demand(j);
            if c < need {
                return Err(AssignError::InvalidAssignment {
                    reason: format!("target {j} gets {c} robots but needs {need}"),
                });
            }
        }
        Ok(())
    }

    /// Whether [`Assignment::check`] passes.
    pub fn is_feasible(&self, inst: &Instance) -> bool {
        self.check(inst).is_ok()
    }

    /// Checks the length and the target indices only.
    pub fn check_shape(&self, inst: &Instance) -> Result<()> {
        if self.0.len() != inst.num_robots() {
            return Err(AssignError::InvalidAssignment {
                reason: format!("{} entries for {} robots", self.0.len(), inst.num_robots()),
            });
        }
        if let Some((i, &t)) = self
            .0
            .iter()
            .enumerate()
            .find(|(_, &t)| t >= inst.num_targets())
        {
            return Err(AssignError::InvalidAssignment {
                reason: format!(
                    "robot {i} goes to target {t}, but there are only {} targets",
                    inst.num_targets()
                ),
            });
        }
        Ok(())
    }
}

impl From<Vec<usize>> for Assignment {
    fn from(v: Vec<usize>) -> Self {
        Assignment(v)
    }
}

impl AsRef<[usize]> for Assignment {
    fn as_ref(&self) -> &[usize] {
        &self.0
    }
}
