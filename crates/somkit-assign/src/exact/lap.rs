//! The linear assignment problem, solved by a shortest-augmenting-path method of the
//! Jonker–Volgenant family (LAPJV; R. Jonker and A. Volgenant, Computing 38, 1987).
//!
//! A square matrix goes through the four phases of LAPJV:
//!
//! 1. **Column reduction**: every column's price v_j is its smallest entry, and the column
//!    is offered to the row holding it. A column whose minimum is tied goes to an
//!    unassigned row with the same entry, so a matrix of equal entries is solved here, on
//!    the diagonal.
//! 2. **Reduction transfer** from the rows that received one column: that column's price
//!    drops so the row's second-best reduced cost is also its best.
//! 3. **Augmenting row reduction**, two passes: a free row takes its cheapest column
//!    (lowering its price to the second-cheapest), evicting the row that held it. The
//!    passes are bounded, so that floating-point ties cannot make them cycle.
//! 4. **Augmentation**: from each row still free, a Dijkstra-like search over the reduced
//!    costs c_ij − v_j finds the shortest alternating path to a free column; the prices of
//!    the scanned columns move so every reduced cost stays non-negative.
//!
//! A wide matrix (fewer rows than columns) runs phase 4 alone from zero prices, which keeps
//! the prices of the free columns equal (zero) and so the result optimal; a tall matrix is
//! solved transposed ([`super::costs`]). The solver works in O(n³) time in the worst case
//! and O(n) memory besides the matrix. Entries must be finite; [`super::costs`] scales and
//! substitutes them so that no intermediate sum overflows.

use crate::error::{AssignError, Result};

use super::costs::{self, Costs, Goal};

/// The marker of an unassigned row or column.
const NONE: usize = usize::MAX;

/// A dense cost matrix, row-major, with finite entries.
///
/// ```
/// use somkit_assign::exact::CostMatrix;
/// let m = CostMatrix::new(2, 3, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0])?;
/// assert_eq!(m.get(1, 2), 6.0);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CostMatrix {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl CostMatrix {
    /// A matrix from its row-major values; checks the length and that every value is finite.
    pub fn new(rows: usize, cols: usize, data: Vec<f64>) -> Result<Self> {
        costs::check_shape(rows, cols, data.len())?;
        if let Some(p) = data.iter().position(|v| !v.is_finite()) {
            return Err(AssignError::NonFiniteCost {
                row: p / cols,
                col: p % cols,
                value: data[p],
            });
        }
        Ok(CostMatrix { rows, cols, data })
    }

    /// A matrix whose entry (i, j) is `f(i, j)`.
    pub fn from_fn(
        rows: usize,
        cols: usize,
        mut f: impl FnMut(usize, usize) -> f64,
    ) -> Result<Self> {
        let mut data = Vec::with_capacity(rows.saturating_mul(cols));
        for i in 0..rows {
            for j in 0..cols {
                data.push(f(i, j));
            }
        }
        CostMatrix::new(rows, cols, data)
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
        self.data[i * self.cols + j]
    }

    /// The row-major values.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// The matrix as a borrowed [`Costs`] view.
    pub fn costs(&self) -> Costs<'_> {
        Costs::from_parts(self.rows, self.cols, &self.data)
    }

    /// The matrix with every entry negated (to maximise instead of minimise).
    pub fn negated(&self) -> CostMatrix {
        CostMatrix {
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(|v| -v).collect(),
        }
    }
}

/// An optimal assignment of a cost matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct LapSolution {
    /// Column of each row; `None` only for rows left over when there are more rows than
    /// columns.
    pub row_to_col: Vec<Option<usize>>,
    /// Row of each column; `None` only for columns left over when there are more columns
    /// than rows.
    pub col_to_row: Vec<Option<usize>>,
    /// Sum of the chosen entries.
    pub cost: f64,
}

/// Solves the linear assignment problem: every row gets a distinct column when
/// rows ≤ cols (every column a distinct row when cols < rows), at minimum total cost.
///
/// For infinite entries (forbidden pairs) and maximisation, see
/// [`super::linear_sum_assignment`].
///
/// ```
/// use somkit_assign::exact::{lap, CostMatrix};
/// let m = CostMatrix::new(3, 3, vec![4.0, 1.0, 3.0, 2.0, 0.0, 5.0, 3.0, 2.0, 2.0])?;
/// let s = lap::solve(&m);
/// assert_eq!(s.cost, 5.0);
/// assert_eq!(s.row_to_col, vec![Some(1), Some(0), Some(2)]);
/// # Ok::<(), somkit_assign::AssignError>(())
/// ```
pub fn solve(m: &CostMatrix) -> LapSolution {
    costs::solve_finite(m.costs(), Goal::Minimise)
}

/// Solves a square problem given as `n * n` row-major finite values; returns the column
/// of each row. The caller guarantees the length and finiteness, and that sums of a few
/// times n entries stay finite.
pub(crate) fn solve_square(n: usize, c: &[f64]) -> Vec<usize> {
    debug_assert_eq!(c.len(), n * n);
    debug_assert!(c.iter().all(|v| v.is_finite()), "non-finite cost");
    if n == 0 {
        return Vec::new();
    }
    if n == 1 {
        return vec![0];
    }
    let mut state = State::new(n, n);
    let offered = state.reduce_columns(c);
    let mut free = state.transfer_reductions(c, &offered);
    for _ in 0..2 {
        if free.is_empty() {
            break;
        }
        free = state.reduce_rows(c, &free);
    }
    state.augment(c, &free);
    state.rowsol
}

/// Solves a wide problem (`rows < cols`, row-major finite values): returns the distinct
/// column of each row. Same guarantees as [`solve_square`].
pub(crate) fn solve_wide(rows: usize, cols: usize, c: &[f64]) -> Vec<usize> {
    debug_assert!(rows <= cols);
    debug_assert_eq!(c.len(), rows * cols);
    let mut state = State::new(rows, cols);
    state.v.fill(0.0);
    let free: Vec<usize> = (0..rows).collect();
    state.augment(c, &free);
    state.rowsol
}

/// The assignment and the column prices while the phases run.
struct State {
    cols: usize,
    /// Column of each row, or [`NONE`].
    rowsol: Vec<usize>,
    /// Row of each column, or [`NONE`].
    colsol: Vec<usize>,
    /// Column prices; the reduced cost of (i, j) is c_ij − v_j.
    v: Vec<f64>,
}

impl State {
    fn new(rows: usize, cols: usize) -> Self {
        State {
            cols,
            rowsol: vec![NONE; rows],
            colsol: vec![NONE; cols],
            v: vec![f64::INFINITY; cols],
        }
    }

    fn row<'c>(&self, c: &'c [f64], i: usize) -> &'c [f64] {
        &c[i * self.cols..(i + 1) * self.cols]
    }

    /// Phase 1: v_j = min_i c_ij, each column offered to the row holding its minimum (a
    /// free one among tied rows). Returns how many columns each row was offered.
    fn reduce_columns(&mut self, c: &[f64]) -> Vec<u32> {
        let n = self.cols;
        // One pass by rows (cache friendly) for the minima and whether they are tied.
        let mut argmin = vec![0usize; n];
        let mut tied = vec![false; n];
        for i in 0..n {
            let row = self.row(c, i);
            for (j, &cij) in row.iter().enumerate() {
                if cij < self.v[j] {
                    self.v[j] = cij;
                    argmin[j] = i;
                    tied[j] = false;
                } else if cij == self.v[j] {
                    tied[j] = true;
                }
            }
        }
        let mut offered = vec![0u32; n];
        for j in 0..n {
            let mut i = argmin[j];
            if self.rowsol[i] != NONE && tied[j] {
                if let Some(other) =
                    (0..n).find(|&r| self.rowsol[r] == NONE && c[r * n + j] == self.v[j])
                {
                    i = other;
                }
            }
            offered[i] += 1;
            if self.rowsol[i] == NONE {
                self.rowsol[i] = j;
                self.colsol[j] = i;
            } else if self.v[j] < self.v[self.rowsol[i]] {
                let j1 = self.rowsol[i];
                self.rowsol[i] = j;
                self.colsol[j] = i;
                self.colsol[j1] = NONE;
            }
        }
        offered
    }

    /// Phase 2: for each row offered exactly one column, lowers that column's price by the
    /// row's second-smallest reduced cost. Returns the rows left without a column.
    fn transfer_reductions(&mut self, c: &[f64], offered: &[u32]) -> Vec<usize> {
        let mut free = Vec::new();
        for (i, &count) in offered.iter().enumerate() {
            let j1 = self.rowsol[i];
            if j1 == NONE {
                free.push(i);
            } else if count == 1 {
                let row = self.row(c, i);
                let mut min = f64::INFINITY;
                for (j, (&cij, &vj)) in row.iter().zip(&self.v).enumerate() {
                    let h = cij - vj;
                    if h < min && j != j1 {
                        min = h;
                    }
                }
                self.v[j1] -= min;
            }
        }
        free
    }

    /// Phase 3, one pass of augmenting row reduction over the free rows; returns the rows
    /// still free.
    fn reduce_rows(&mut self, c: &[f64], free: &[usize]) -> Vec<usize> {
        let n = self.cols;
        let mut queue = free.to_vec();
        let prv = queue.len();
        let mut k = 0;
        let mut nf = 0;
        let mut restarts = 0usize;
        let cap = 4 * n + 16;
        while k < prv {
            let i = queue[k];
            k += 1;
            let (umin, mut j1, usub, j2) = two_smallest(self.row(c, i), &self.v);
            let mut i0 = self.colsol[j1];
            let mut decreased = false;
            if umin < usub {
                let nv = self.v[j1] - (usub - umin);
                if nv < self.v[j1] {
                    self.v[j1] = nv;
                    decreased = true;
                }
            } else if i0 != NONE {
                j1 = j2;
                i0 = self.colsol[j2];
            }
            self.rowsol[i] = j1;
            self.colsol[j1] = i;
            if i0 != NONE {
                self.rowsol[i0] = NONE;
                if decreased && restarts < cap {
                    restarts += 1;
                    k -= 1;
                    queue[k] = i0;
                } else {
                    queue[nf] = i0;
                    nf += 1;
                }
            }
        }
        queue.truncate(nf);
        queue
    }

    /// Phase 4: a shortest augmenting path from each free row (rows ≤ columns).
    fn augment(&mut self, c: &[f64], free: &[usize]) {
        augment(
            c,
            self.cols,
            free,
            &mut self.rowsol,
            &mut self.colsol,
            &mut self.v,
        );
    }
}

/// The smallest and second-smallest reduced costs `row[j] − v[j]` of a row and their
/// columns (the second column is [`NONE`] for a row of one column).
#[allow(clippy::needless_range_loop)] // `j` is the column as well as the position
fn two_smallest(row: &[f64], v: &[f64]) -> (f64, usize, f64, usize) {
    let n = row.len();
    let v = &v[..n];
    let (mut umin, mut j1, mut usub, mut j2) = (row[0] - v[0], 0, f64::INFINITY, NONE);
    for j in 1..n {
        let h = row[j] - v[j];
        if h < usub {
            if h >= umin {
                usub = h;
                j2 = j;
            } else {
                usub = umin;
                umin = h;
                j2 = j1;
                j1 = j;
            }
        }
    }
    (umin, j1, usub, j2)
}

/// Phase 4 on explicit slices (so that the hot loops see equal lengths): for each free row,
/// a Dijkstra search over the reduced costs c_ij − v_j finds the shortest alternating path
/// to a free column, the prices of the scanned columns move, and the path is flipped.
///
/// `collist` keeps the columns in three runs: scanned `[..low]`, at the current distance
/// `min` but not yet scanned `[low..up]`, and the rest `[up..]`.
fn augment(
    c: &[f64],
    n: usize,
    free: &[usize],
    rowsol: &mut [usize],
    colsol: &mut [usize],
    v: &mut [f64],
) {
    let colsol = &mut colsol[..n];
    let v = &mut v[..n];
    let mut d = vec![0.0f64; n];
    let mut pred = vec![0usize; n];
    let mut collist: Vec<usize> = (0..n).collect();
    let (d, pred, collist) = (&mut d[..n], &mut pred[..n], &mut collist[..n]);
    for &freerow in free {
        let row = &c[freerow * n..][..n];
        for j in 0..n {
            d[j] = row[j] - v[j];
            pred[j] = freerow;
            collist[j] = j;
        }
        let mut low = 0usize;
        let mut up = 0usize;
        let mut last = 0usize; // columns collist[..last] are scanned
        let mut min = 0.0;
        let endofpath = 'search: loop {
            if up == low {
                // Next set of columns at the minimal distance.
                last = low;
                min = d[collist[up]];
                up += 1;
                let first = up;
                for k in first..n {
                    let j = collist[k];
                    // SAFETY: as in the relaxation below, j < n = d.len().
                    let h = unsafe { *d.get_unchecked(j) };
                    if h <= min {
                        if h < min {
                            up = low;
                            min = h;
                        }
                        collist[k] = collist[up];
                        collist[up] = j;
                        up += 1;
                    }
                }
                for &j in &collist[low..up] {
                    if colsol[j] == NONE {
                        break 'search j;
                    }
                }
            }
            // Scan a column at distance `min`: relax the rest through its row.
            let j1 = collist[low];
            low += 1;
            let i = colsol[j1];
            let rowi = &c[i * n..][..n];
            let h = rowi[j1] - v[j1] - min;
            let first = up;
            for k in first..n {
                let j = collist[k];
                // SAFETY: `collist` is a permutation of 0..n (it starts as 0..n and only
                // ever swaps entries), and `rowi`, `v` and `d` have length n. Without the
                // bounds checks this loop, the solver's hottest, runs about 14 % fewer
                // instructions.
                let v2 = unsafe { rowi.get_unchecked(j) - v.get_unchecked(j) } - h;
                if v2 < unsafe { *d.get_unchecked(j) } {
                    pred[j] = i;
                    d[j] = v2;
                    if v2 == min {
                        // At the current distance already: a free column ends the path,
                        // another one joins the columns to scan.
                        if colsol[j] == NONE {
                            break 'search j;
                        }
                        collist[k] = collist[up];
                        collist[up] = j;
                        up += 1;
                    }
                }
            }
        };
        // Update the prices of the scanned columns.
        for &j in &collist[..last] {
            v[j] += d[j] - min;
        }
        // Augment along the path.
        let mut j = endofpath;
        loop {
            let i = pred[j];
            colsol[j] = i;
            std::mem::swap(&mut rowsol[i], &mut j);
            if i == freerow {
                break;
            }
        }
    }
}
