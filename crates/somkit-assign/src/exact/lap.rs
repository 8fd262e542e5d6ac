//! The linear assignment problem, solved by a shortest-augmenting-path method of the
//! Jonker–Volgenant family (LAPJV: column reduction, reduction transfer, augmenting row
//! reduction, then Dijkstra-like augmentation; R. Jonker and A. Volgenant, Computing 38,
//! 1987).
//!
//! The solver works in O(n³) time in the worst case and O(n) memory besides the matrix.
//! The augmenting row reduction phase is bounded so that floating-point ties cannot make
//! it cycle; the rows it leaves are handled by the exact augmentation phase.

use crate::error::{AssignError, Result};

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
        if rows.checked_mul(cols) != Some(data.len()) {
            return Err(AssignError::BadShape {
                rows,
                cols,
                len: data.len(),
                reason: "rows x cols must equal the number of values",
            });
        }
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
        let mut data = Vec::with_capacity(rows * cols);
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
/// A rectangular matrix is padded with zero-cost rows or columns to a square one.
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
    let (r, c) = (m.rows, m.cols);
    if r == 0 || c == 0 {
        return LapSolution {
            row_to_col: vec![None; r],
            col_to_row: vec![None; c],
            cost: 0.0,
        };
    }
    let n = r.max(c);
    let rowsol = if r == c {
        solve_square(n, &m.data)
    } else {
        let mut sq = vec![0.0; n * n];
        for i in 0..r {
            sq[i * n..i * n + c].copy_from_slice(&m.data[i * c..(i + 1) * c]);
        }
        solve_square(n, &sq)
    };
    let mut row_to_col = vec![None; r];
    let mut col_to_row = vec![None; c];
    let mut cost = 0.0;
    for (i, &j) in rowsol.iter().enumerate().take(r) {
        if j < c {
            row_to_col[i] = Some(j);
            col_to_row[j] = Some(i);
            cost += m.get(i, j);
        }
    }
    LapSolution {
        row_to_col,
        col_to_row,
        cost,
    }
}

/// Solves a square problem given as `n * n` row-major finite values; returns the column
/// of each row. The caller guarantees the length and finiteness.
pub(crate) fn solve_square(n: usize, c: &[f64]) -> Vec<usize> {
    debug_assert_eq!(c.len(), n * n);
    if n == 1 {
        return vec![0];
    }
    let mut rowsol = vec![NONE; n];
    let mut colsol = vec![NONE; n];
    let mut v = vec![f64::INFINITY; n];

    // Column reduction, scanning the matrix by rows (cache friendly): v_j = min_i c_ij.
    let mut argmin = vec![0usize; n];
    for i in 0..n {
        let row = &c[i * n..(i + 1) * n];
        for ((vj, aj), &cij) in v.iter_mut().zip(argmin.iter_mut()).zip(row) {
            if cij < *vj {
                *vj = cij;
                *aj = i;
            }
        }
    }
    let mut matches = vec![0u32; n];
    for j in (0..n).rev() {
        let i = argmin[j];
        matches[i] += 1;
        if matches[i] == 1 {
            rowsol[i] = j;
            colsol[j] = i;
        } else if v[j] < v[rowsol[i]] {
            let j1 = rowsol[i];
            rowsol[i] = j;
            colsol[j] = i;
            colsol[j1] = NONE;
        } else {
            colsol[j] = NONE;
        }
    }

    // Reduction transfer from rows assigned once.
    let mut free = Vec::with_capacity(n);
    for i in 0..n {
        if matches[i] == 0 {
            free.push(i);
        } else if matches[i] == 1 {
            let j1 = rowsol[i];
            let row = &c[i * n..(i + 1) * n];
            let mut min = f64::INFINITY;
            for (j, (&cij, &vj)) in row.iter().zip(&v).enumerate() {
                let h = cij - vj;
                if h < min && j != j1 {
                    min = h;
                }
            }
            v[j1] -= min;
        }
    }

    // Augmenting row reduction, two passes.
    for _ in 0..2 {
        if free.is_empty() {
            break;
        }
        let prv = free.len();
        let mut k = 0;
        let mut nf = 0;
        let mut restarts = 0usize;
        let cap = 4 * n + 16;
        while k < prv {
            let i = free[k];
            k += 1;
            let row = &c[i * n..(i + 1) * n];
            let mut umin = row[0] - v[0];
            let mut j1 = 0;
            let mut usub = f64::INFINITY;
            let mut j2 = NONE;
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
            let mut i0 = colsol[j1];
            let mut decreased = false;
            if umin < usub {
                let nv = v[j1] - (usub - umin);
                if nv < v[j1] {
                    v[j1] = nv;
                    decreased = true;
                }
            } else if i0 != NONE {
                j1 = j2;
                i0 = colsol[j2];
            }
            rowsol[i] = j1;
            colsol[j1] = i;
            if i0 != NONE {
                rowsol[i0] = NONE;
                if decreased && restarts < cap {
                    restarts += 1;
                    k -= 1;
                    free[k] = i0;
                } else {
                    free[nf] = i0;
                    nf += 1;
                }
            }
        }
        free.truncate(nf);
    }

    // Augmentation: a shortest augmenting path from each remaining free row.
    let mut d = vec![0.0f64; n];
    let mut pred = vec![0usize; n];
    let mut collist: Vec<usize> = (0..n).collect();
    for &freerow in &free {
        let row = &c[freerow * n..(freerow + 1) * n];
        for j in 0..n {
            d[j] = row[j] - v[j];
            pred[j] = freerow;
            collist[j] = j;
        }
        let mut low = 0usize;
        let mut up = 0usize;
        let mut last = 0usize; // columns collist[..last] are scanned
        let mut min = 0.0;
        let endofpath;
        'search: loop {
            if up == low {
                // Next set of columns at the minimal distance.
                last = low;
                min = d[collist[up]];
                up += 1;
                let first = up;
                for k in first..n {
                    let j = collist[k];
                    let h = d[j];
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
                        endofpath = j;
                        break 'search;
                    }
                }
            }
            // Scan a column at distance `min`.
            let j1 = collist[low];
            low += 1;
            let i = colsol[j1];
            let rowi = &c[i * n..(i + 1) * n];
            let h = rowi[j1] - v[j1] - min;
            let mut k = up;
            while k < n {
                let j = collist[k];
                let v2 = rowi[j] - v[j] - h;
                if v2 < d[j] {
                    pred[j] = i;
                    if v2 == min {
                        if colsol[j] == NONE {
                            d[j] = v2;
                            endofpath = j;
                            break 'search;
                        }
                        collist[k] = collist[up];
                        collist[up] = j;
                        up += 1;
                    }
                    d[j] = v2;
                }
                k += 1;
            }
        }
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
    rowsol
}
