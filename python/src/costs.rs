//! The assignment problem of a cost matrix, with scipy's semantics.
//!
//! The Python wrapper `somkit.assign.linear_sum_assignment` converts the argument to a
//! C-contiguous float64 matrix with scipy's rules and messages; this function reads it in
//! place, solves it with the GIL released and returns scipy's pair of index arrays.

use numpy::{PyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;
use somkit_assign::exact::{self, Costs, Goal};

use crate::arrays::{contiguous, readonly, values, Accept};
use crate::errors::{assign_error, guard};

/// Row and column indices (int64) of the optimal pairs.
type Pairs<'py> = (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<i64>>);

/// The optimal assignment of a `rows × cols` float64 matrix: `(row_ind, col_ind)`, sorted
/// by row, min(rows, cols) pairs. +inf (-inf when maximising) marks a forbidden pair.
#[pyfunction]
#[pyo3(signature = (cost_matrix, maximize = false))]
fn linear_sum_assignment<'py>(
    py: Python<'py>,
    cost_matrix: &Bound<'py, PyAny>,
    maximize: bool,
) -> PyResult<Pairs<'py>> {
    guard(|| {
        let name = "cost_matrix";
        let arr = contiguous::<f64>(cost_matrix, name, 2, "rows × columns", Accept::Real)?;
        let arr = readonly(arr, name)?;
        let (rows, cols) = (arr.shape()[0], arr.shape()[1]);
        let costs = Costs::new(rows, cols, values(&arr)).map_err(assign_error)?;
        let goal = if maximize {
            Goal::Maximise
        } else {
            Goal::Minimise
        };
        let solution = py
            .detach(|| exact::linear_sum_assignment(costs, goal))
            .map_err(assign_error)?;
        let (row_ind, col_ind): (Vec<i64>, Vec<i64>) = solution
            .row_to_col
            .iter()
            .enumerate()
            .filter_map(|(i, j)| j.map(|j| (i as i64, j as i64)))
            .unzip();
        Ok((
            PyArray1::from_vec(py, row_ind),
            PyArray1::from_vec(py, col_ind),
        ))
    })
}

/// Adds the cost-matrix function to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(linear_sum_assignment, m)?)
}
