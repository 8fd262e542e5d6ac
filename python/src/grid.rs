//! `somkit.Grid`: where the units of a map sit.

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyIndexError;
use pyo3::prelude::*;
use somkit::{Grid, Topology};

use crate::config;
use crate::errors::{guard, som_error};

/// The constructor arguments of a grid: rows, cols, topology, toroidal.
type GridArgs = (usize, usize, &'static str, bool);

/// A rectangular or hexagonal, planar or toroidal grid of `rows × cols` units.
///
/// Units are numbered row-major: unit `r * cols + c` sits at row `r`, column `c`.
/// Rectangular grids give each unit 8 neighbours; hexagonal grids shift odd rows right by
/// one half and space rows √3/2 apart, so that all 6 neighbours are at distance 1.
/// Toroidal grids wrap both axes (a toroidal hexagonal grid needs an even number of rows).
#[pyclass(name = "Grid", module = "somkit", frozen, eq, hash)]
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct PyGrid {
    pub inner: Grid,
}

impl PyGrid {
    fn check_unit(&self, unit: usize) -> PyResult<()> {
        if unit >= self.inner.len() {
            return Err(PyIndexError::new_err(format!(
                "unit {unit} is out of range for a grid of {} units",
                self.inner.len()
            )));
        }
        Ok(())
    }
}

#[pymethods]
impl PyGrid {
    /// A grid of `rows × cols` units; `topology` is "rectangular" or "hexagonal".
    #[new]
    #[pyo3(signature = (rows, cols, topology = "rectangular", toroidal = false))]
    fn new(rows: usize, cols: usize, topology: &str, toroidal: bool) -> PyResult<Self> {
        guard(|| {
            let t = config::topology(topology)?;
            Ok(PyGrid {
                inner: Grid::new(rows, cols, t, toroidal).map_err(som_error)?,
            })
        })
    }

    /// A one-dimensional map (a chain) of `units` units.
    #[staticmethod]
    fn line(units: usize) -> PyResult<Self> {
        guard(|| {
            Ok(PyGrid {
                inner: Grid::line(units).map_err(som_error)?,
            })
        })
    }

    /// Number of rows.
    #[getter]
    fn rows(&self) -> usize {
        self.inner.rows()
    }

    /// Number of columns.
    #[getter]
    fn cols(&self) -> usize {
        self.inner.cols()
    }

    /// "rectangular" or "hexagonal".
    #[getter]
    fn topology(&self) -> &'static str {
        config::topology_name(self.inner.topology())
    }

    /// Whether distances wrap around.
    #[getter]
    fn toroidal(&self) -> bool {
        self.inner.is_toroidal()
    }

    /// Number of units, rows × cols.
    #[getter]
    fn units(&self) -> usize {
        self.inner.len()
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    /// The unit at `row`, `col`.
    fn index(&self, row: usize, col: usize) -> PyResult<usize> {
        if row >= self.inner.rows() || col >= self.inner.cols() {
            return Err(PyIndexError::new_err(format!(
                "({row}, {col}) is outside the {} x {} grid",
                self.inner.rows(),
                self.inner.cols()
            )));
        }
        Ok(self.inner.index(row, col))
    }

    /// The (row, column) of a unit.
    fn coords(&self, unit: usize) -> PyResult<(usize, usize)> {
        self.check_unit(unit)?;
        Ok(self.inner.coords(unit))
    }

    /// The unit's position in the plane, (x, y).
    fn position(&self, unit: usize) -> PyResult<(f64, f64)> {
        self.check_unit(unit)?;
        Ok(self.inner.position(unit))
    }

    /// Every unit's position in the plane, a `units × 2` float64 array of (x, y).
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        guard(|| {
            let flat: Vec<f64> = (0..self.inner.len())
                .flat_map(|k| {
                    let (x, y) = self.inner.position(k);
                    [x, y]
                })
                .collect();
            PyArray1::from_vec(py, flat).reshape([self.inner.len(), 2])
        })
    }

    /// Grid distance between two units (wrapping on toroidal grids).
    fn distance(&self, a: usize, b: usize) -> PyResult<f64> {
        guard(|| {
            self.check_unit(a)?;
            self.check_unit(b)?;
            Ok(self.inner.distance(a, b))
        })
    }

    /// Whether two distinct units are grid neighbours.
    fn are_neighbours(&self, a: usize, b: usize) -> PyResult<bool> {
        guard(|| {
            self.check_unit(a)?;
            self.check_unit(b)?;
            Ok(self.inner.are_neighbours(a, b))
        })
    }

    /// The neighbours of a unit, in increasing order.
    fn neighbours(&self, unit: usize) -> PyResult<Vec<usize>> {
        guard(|| {
            self.check_unit(unit)?;
            Ok(self.inner.neighbours(unit))
        })
    }

    /// How many neighbours every unit has (8 inside a rectangular grid, 6 hexagonal).
    fn neighbour_counts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<i64>>> {
        guard(|| {
            let counts: Vec<i64> = (0..self.inner.len())
                .map(|k| self.inner.neighbours(k).len() as i64)
                .collect();
            Ok(PyArray1::from_vec(py, counts))
        })
    }

    /// The largest distance between two units.
    fn diameter(&self) -> PyResult<f64> {
        guard(|| Ok(self.inner.diameter()))
    }

    /// Pickling rebuilds the grid from its parameters.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, GridArgs)> {
        Ok((
            py.get_type::<PyGrid>().into_any(),
            (
                self.inner.rows(),
                self.inner.cols(),
                config::topology_name(self.inner.topology()),
                self.inner.is_toroidal(),
            ),
        ))
    }

    fn __repr__(&self) -> String {
        let t = match self.inner.topology() {
            Topology::Rectangular => "rectangular",
            Topology::Hexagonal => "hexagonal",
        };
        format!(
            "Grid({}, {}, topology={t:?}, toroidal={})",
            self.inner.rows(),
            self.inner.cols(),
            if self.inner.is_toroidal() {
                "True"
            } else {
                "False"
            }
        )
    }
}
