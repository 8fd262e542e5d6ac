//! The assignment problem of a given cost matrix: rectangular, forbidden pairs, either goal.
//!
//! [`linear_sum_assignment`] takes a dense `rows × cols` matrix and assigns min(rows, cols)
//! pairs, each row and each column at most once, at minimum (or maximum) total cost. It
//! prepares the matrix for the [`super::lap`] solver in four steps:
//!
//! 1. **Check**: a NaN is an error; so is −∞ when minimising (+∞ when maximising), which
//!    would make the total unbounded. The other infinity marks a *forbidden* pair.
//! 2. **Orient**: a tall matrix is transposed, so the solver always has rows ≤ columns, and
//!    maximising negates every entry.
//! 3. **Bound**: forbidden entries become a finite M larger than the cost of any assignment
//!    that avoids them, M = max + (r + 1)·(span + 1) for r assigned rows; when the entries
//!    are so large that sums of a few times n of them could overflow, every entry is first
//!    multiplied by a power of two (exact, so the optimum is unchanged).
//! 4. **Solve and verify**: an optimal assignment that uses a forbidden pair proves that
//!    none avoids them all: the matrix is infeasible.
//!
//! The rules, and the errors' wording, are those of scipy's
//! `scipy.optimize.linear_sum_assignment`.

use std::borrow::Cow;

use crate::error::{AssignError, Result};

use super::lap::{self, LapSolution};

/// Whether the total cost is minimised or maximised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Goal {
    /// The cheapest assignment; +∞ marks a forbidden pair.
    #[default]
    Minimise,
    /// The dearest assignment; −∞ marks a forbidden pair.
    Maximise,
}

impl Goal {
    /// The infinity that marks a forbidden pair under this goal.
    fn forbidden(self) -> f64 {
        match self {
            Goal::Minimise => f64::INFINITY,
            Goal::Maximise => f64::NEG_INFINITY,
        }
    }

    /// +1 or −1: the factor that turns this goal into minimisation.
    fn sign(self) -> f64 {
        match self {
            Goal::Minimise => 1.0,
            Goal::Maximise => -1.0,
        }
    }
}

/// A borrowed dense cost matrix: `rows × cols` values, row-major.
///
/// ```
/// use somkit_assign::exact::Costs;
/// let values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
/// let c = Costs::new(2, 3, &values)?;
/// assert_eq!(c.get(1, 0), 4.0);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Costs<'a> {
    rows: usize,
    cols: usize,
    values: &'a [f64],
}

impl<'a> Costs<'a> {
    /// A view of `values` as `rows × cols`; checks only the length (the entries are checked
    /// by [`linear_sum_assignment`], which knows the goal).
    pub fn new(rows: usize, cols: usize, values: &'a [f64]) -> Result<Self> {
        check_shape(rows, cols, values.len())?;
        Ok(Costs::from_parts(rows, cols, values))
    }

    pub(crate) fn from_parts(rows: usize, cols: usize, values: &'a [f64]) -> Self {
        Costs { rows, cols, values }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Entry (i, j).
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.values[i * self.cols + j]
    }
}

/// Fails unless `rows × cols` equals `len`.
pub(crate) fn check_shape(rows: usize, cols: usize, len: usize) -> Result<()> {
    if rows.checked_mul(cols) != Some(len) {
        return Err(AssignError::BadShape {
            rows,
            cols,
            len,
            reason: "rows x cols must equal the number of values",
        });
    }
    Ok(())
}

/// The optimal assignment of a cost matrix, with scipy's rules.
///
/// min(rows, cols) pairs are assigned, each row and column at most once, minimising (or
/// maximising) the sum of their entries. +∞ (−∞ when maximising) marks a forbidden pair.
///
/// Errors: [`AssignError::InvalidCost`] for a NaN or the other infinity,
/// [`AssignError::InfeasibleCosts`] when every assignment of min(rows, cols) pairs uses a
/// forbidden one.
///
/// ```
/// use somkit_assign::exact::{linear_sum_assignment, Costs, Goal};
/// let inf = f64::INFINITY;
/// let values = [10.0, inf, inf, inf, inf, 1.0, inf, 7.0, inf];
/// let s = linear_sum_assignment(Costs::new(3, 3, &values)?, Goal::Minimise)?;
/// assert_eq!(s.row_to_col, vec![Some(0), Some(2), Some(1)]);
/// assert_eq!(s.cost, 18.0);
/// let tall = [1.0, 2.0, 4.0, 3.0, 0.0, 9.0];
/// let s = linear_sum_assignment(Costs::new(3, 2, &tall)?, Goal::Maximise)?;
/// assert_eq!(s.row_to_col, vec![None, Some(0), Some(1)]);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn linear_sum_assignment(costs: Costs<'_>, goal: Goal) -> Result<LapSolution> {
    let survey = Survey::of(costs.values, goal.forbidden());
    if survey.bad {
        return Err(invalid_entry(costs, goal));
    }
    let solution = solve_surveyed(costs, goal, &survey);
    if survey.forbidden && uses_a_forbidden_pair(costs, goal, &solution) {
        return Err(AssignError::InfeasibleCosts {
            pairs: costs.rows.min(costs.cols),
        });
    }
    Ok(solution)
}

/// Solves a matrix of finite entries (the forbidden marker aside) as the solver requires.
pub(crate) fn solve_finite(costs: Costs<'_>, goal: Goal) -> LapSolution {
    let survey = Survey::of(costs.values, goal.forbidden());
    solve_surveyed(costs, goal, &survey)
}

/// What one pass over the entries finds.
struct Survey {
    /// The largest magnitude of a finite entry (0 when there is none).
    largest: f64,
    /// Whether some entry is the forbidden marker.
    forbidden: bool,
    /// Whether some entry is NaN or the other infinity.
    bad: bool,
}

impl Survey {
    /// One pass over the entries (eight lanes at a time, so that it vectorises), and a
    /// second one only when some entry is not finite.
    fn of(values: &[f64], marker: f64) -> Self {
        const LANES: usize = 8;
        let mut largest = [0.0f64; LANES];
        let mut non_finite = [0u64; LANES];
        let mut visit = |lane: usize, v: f64| {
            let a = v.abs();
            let finite = a < f64::INFINITY;
            let a = if finite { a } else { 0.0 };
            largest[lane] = if a > largest[lane] { a } else { largest[lane] };
            non_finite[lane] += u64::from(!finite);
        };
        let chunks = values.chunks_exact(LANES);
        let rest = chunks.remainder();
        for chunk in chunks {
            for (lane, &v) in chunk.iter().enumerate() {
                visit(lane, v);
            }
        }
        for (lane, &v) in rest.iter().enumerate() {
            visit(lane, v);
        }
        let any_non_finite = non_finite.iter().any(|&n| n > 0);
        Survey {
            largest: largest.iter().fold(0.0, |m, &a| if a > m { a } else { m }),
            forbidden: any_non_finite && values.contains(&marker),
            bad: any_non_finite && values.iter().any(|&v| !v.is_finite() && v != marker),
        }
    }

    /// A power of two that brings the entries within f64::MAX / (16 (n + 2)³), so that no
    /// price or path length of the solver (sums of at most n² entries or n values of M) can
    /// overflow. Only entries beyond about 1e290 are scaled at all.
    fn scale(&self, n: usize) -> f64 {
        let n = n as f64 + 2.0;
        let limit = f64::MAX / (16.0 * n * n * n);
        if self.largest <= limit {
            return 1.0;
        }
        let halvings = (self.largest / limit).log2().ceil() as i32;
        2f64.powi(-halvings)
    }

    /// A cost above that of every assignment of `r` pairs without a forbidden one (their
    /// entries lie in [−L, L]): M = L + (r + 1)·(2L + 1), in the scaled units.
    fn forbidden_cost(&self, r: usize, scale: f64) -> f64 {
        let l = self.largest * scale;
        l + (r as f64 + 1.0) * (2.0 * l + 1.0)
    }
}

/// The error naming the first NaN or wrong-signed infinity.
fn invalid_entry(costs: Costs<'_>, goal: Goal) -> AssignError {
    let p = costs
        .values
        .iter()
        .position(|&v| v.is_nan() || (v.is_infinite() && v != goal.forbidden()))
        .unwrap_or(0);
    let value = costs.values[p];
    AssignError::InvalidCost {
        row: p / costs.cols,
        col: p % costs.cols,
        value,
        reason: match (value.is_nan(), goal) {
            (true, _) => "NaN is not a cost",
            (false, Goal::Minimise) => {
                "when minimising only +inf (a forbidden pair) may be infinite"
            }
            (false, Goal::Maximise) => {
                "when maximising only -inf (a forbidden pair) may be infinite"
            }
        },
    }
}

/// Whether an assigned pair is forbidden.
fn uses_a_forbidden_pair(costs: Costs<'_>, goal: Goal, s: &LapSolution) -> bool {
    s.row_to_col
        .iter()
        .enumerate()
        .any(|(i, j)| j.is_some_and(|j| costs.get(i, j) == goal.forbidden()))
}

/// Solves a matrix without NaN or wrong-signed infinity; never fails (with no feasible
/// assignment, forbidden pairs are used).
fn solve_surveyed(costs: Costs<'_>, goal: Goal, survey: &Survey) -> LapSolution {
    let (rows, cols) = (costs.rows, costs.cols);
    let mut row_to_col = vec![None; rows];
    let mut col_to_row = vec![None; cols];
    if rows > 0 && cols > 0 {
        let transposed = rows > cols;
        let work = working_matrix(costs, goal, survey, transposed);
        let (r, c) = (rows.min(cols), rows.max(cols));
        let sol = if r == c {
            lap::solve_square(r, &work)
        } else {
            lap::solve_wide(r, c, &work)
        };
        for (a, &b) in sol.iter().enumerate() {
            let (i, j) = if transposed { (b, a) } else { (a, b) };
            row_to_col[i] = Some(j);
            col_to_row[j] = Some(i);
        }
    }
    let cost = row_to_col
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.map(|j| costs.get(i, j)))
        .sum();
    LapSolution {
        row_to_col,
        col_to_row,
        cost,
    }
}

/// The matrix the solver sees: rows ≤ columns, minimised, finite and bounded; borrowed
/// when the costs are that already.
fn working_matrix<'a>(
    costs: Costs<'a>,
    goal: Goal,
    survey: &Survey,
    transposed: bool,
) -> Cow<'a, [f64]> {
    let r = costs.rows.min(costs.cols);
    let c = costs.rows.max(costs.cols);
    let scale = survey.scale(c);
    if !transposed && goal == Goal::Minimise && !survey.forbidden && scale == 1.0 {
        return Cow::Borrowed(costs.values);
    }
    let (sign, marker) = (goal.sign(), goal.forbidden());
    let big = survey.forbidden_cost(r, scale);
    let entry = |v: f64| if v == marker { big } else { sign * v * scale };
    if transposed {
        let mut t = Vec::with_capacity(r * c);
        for j in 0..r {
            t.extend((0..c).map(|i| entry(costs.get(i, j))));
        }
        Cow::Owned(t)
    } else {
        Cow::Owned(costs.values.iter().map(|&v| entry(v)).collect())
    }
}
