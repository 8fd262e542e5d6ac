//! The exact optimum, by reduction to a linear assignment problem.
//!
//! With K ≥ M robots, one target per robot and every target j reached by at least n_j
//! robots (n_j = 1 without demands), the problem is an assignment problem on a K × K
//! matrix: target j's column is repeated n_j times, and each of the K − Σn_j remaining
//! columns costs min_j d(i, j) for robot i (a robot on such a "free" column goes to its
//! nearest target). With exactly n_j robots per target, the remaining columns cost 0 and
//! the robots on them stay idle. Both are solved in O(K³) by [`lap::solve`]; the problem is
//! polynomial, not NP-complete.
//!
//! [`linear_sum_assignment`] solves any cost matrix directly, with scipy's semantics:
//! rectangular, minimised or maximised, infinite entries forbidding a pair ([`costs`]).

pub mod costs;
pub mod lap;

pub use costs::{linear_sum_assignment, Costs, Goal};
pub use lap::{CostMatrix, LapSolution};

use crate::assignment::Assignment;
use crate::error::Result;
use crate::instance::Instance;

/// An assignment together with its straight-line cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The target of each robot.
    pub assignment: Assignment,
    /// Total straight-line distance.
    pub cost: f64,
}

/// A robot-to-target allocation where some robots may stay idle (exact demands).
#[derive(Debug, Clone, PartialEq)]
pub struct Allocation {
    /// The target of each robot, `None` for an idle robot.
    pub targets: Vec<Option<usize>>,
    /// Total straight-line distance of the robots that move.
    pub cost: f64,
}

#[derive(Clone, Copy, PartialEq)]
enum Objective {
    Min,
    Max,
}

/// The cheapest assignment: each robot one target, every target j at least n_j robots.
///
/// Errors when there are fewer robots than targets or the demands exceed the robots.
///
/// ```
/// use somkit_assign::{exact, Instance, Point};
/// let inst = Instance::new(
///     vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(5.0, 0.0)],
///     vec![Point::new(0.0, 1.0), Point::new(5.0, 1.0)],
/// )?;
/// let s = exact::solve(&inst)?;
/// assert_eq!(s.assignment.targets(), &[0, 0, 1]);
/// assert!((s.cost - (1.0 + 2f64.sqrt() + 1.0)).abs() < 1e-12);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn solve(inst: &Instance) -> Result<Solution> {
    solve_objective(inst, Objective::Min)
}

/// The most expensive feasible assignment (same constraints as [`solve`]); with [`solve`]
/// it brackets every arrangement's cost.
pub fn solve_max(inst: &Instance) -> Result<Solution> {
    solve_objective(inst, Objective::Max)
}

fn solve_objective(inst: &Instance, obj: Objective) -> Result<Solution> {
    inst.check_cover()?;
    let k = inst.num_robots();
    let m = inst.num_targets();
    let slots = slot_targets(inst);
    let sign = if obj == Objective::Min { 1.0 } else { -1.0 };
    // Best target for a robot on a free column.
    let free_target: Vec<usize> = (0..k)
        .map(|i| {
            let mut best = 0;
            for j in 1..m {
                let (dj, db) = (inst.distance(i, j), inst.distance(i, best));
                if (obj == Objective::Min && dj < db) || (obj == Objective::Max && dj > db) {
                    best = j;
                }
            }
            best
        })
        .collect();
    let mut data = Vec::with_capacity(k * k);
    for (i, &free) in free_target.iter().enumerate() {
        data.extend(slots.iter().map(|&j| sign * inst.distance(i, j)));
        let free_cost = sign * inst.distance(i, free);
        data.extend(std::iter::repeat_n(free_cost, k - slots.len()));
    }
    let rowsol = lap::solve_square(k, &data);
    let targets: Vec<usize> = rowsol
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            if c < slots.len() {
                slots[c]
            } else {
                free_target[i]
            }
        })
        .collect();
    let assignment = Assignment::new(targets);
    let cost = assignment.cost(inst);
    Ok(Solution { assignment, cost })
}

/// The cheapest allocation where target j gets exactly n_j robots (1 without demands) and
/// the other robots stay idle.
///
/// ```
/// use somkit_assign::{exact, Instance, Point};
/// let inst = Instance::new(
///     vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(5.0, 0.0)],
///     vec![Point::new(0.0, 1.0), Point::new(5.0, 1.0)],
/// )?;
/// let a = exact::solve_exact_demands(&inst)?;
/// assert_eq!(a.targets, vec![Some(0), None, Some(1)]);
/// assert_eq!(a.cost, 2.0);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn solve_exact_demands(inst: &Instance) -> Result<Allocation> {
    inst.check_cover()?;
    let k = inst.num_robots();
    let slots = slot_targets(inst);
    let mut data = Vec::with_capacity(k * k);
    for i in 0..k {
        data.extend(slots.iter().map(|&j| inst.distance(i, j)));
        data.extend(std::iter::repeat_n(0.0, k - slots.len()));
    }
    let rowsol = lap::solve_square(k, &data);
    let targets: Vec<Option<usize>> = rowsol
        .iter()
        .map(|&c| (c < slots.len()).then(|| slots[c]))
        .collect();
    let cost = targets
        .iter()
        .enumerate()
        .filter_map(|(i, t)| t.map(|j| inst.distance(i, j)))
        .sum();
    Ok(Allocation { targets, cost })
}

/// Target j repeated n_j times.
fn slot_targets(inst: &Instance) -> Vec<usize> {
    (0..inst.num_targets())
        .flat_map(|j| std::iter::repeat_n(j, inst.demand(j)))
        .collect()
}
