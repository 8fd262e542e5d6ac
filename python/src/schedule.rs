//! `somkit.Schedule`: how the learning rate α(t) and the radius σ(t) change with time.

use pyo3::prelude::*;
use somkit::Schedule;

/// A value that changes with training time t = 0 … T − 1.
///
/// Build one with `Schedule.constant(v)`, `Schedule.linear(start, end)`,
/// `Schedule.exponential(start, tau)` (start·exp(−t/τ)) or `Schedule.inverse(start, tau)`
/// (start/(1 + t/τ), MiniSom's "asymptotic decay" with τ = T/2). Wherever a schedule is
/// expected, a plain number means a constant.
#[pyclass(name = "Schedule", module = "somkit", frozen, eq)]
#[derive(Clone, Copy, PartialEq)]
pub struct PySchedule {
    pub inner: Schedule,
}

#[pymethods]
impl PySchedule {
    /// The same value throughout.
    #[staticmethod]
    fn constant(value: f64) -> Self {
        PySchedule {
            inner: Schedule::constant(value),
        }
    }

    /// Linear from `start` at t = 0 towards `end` at t = T.
    #[staticmethod]
    fn linear(start: f64, end: f64) -> Self {
        PySchedule {
            inner: Schedule::linear(start, end),
        }
    }

    /// start · exp(−t/τ).
    #[staticmethod]
    fn exponential(start: f64, tau: f64) -> Self {
        PySchedule {
            inner: Schedule::exponential(start, tau),
        }
    }

    /// start / (1 + t/τ).
    #[staticmethod]
    fn inverse(start: f64, tau: f64) -> Self {
        PySchedule {
            inner: Schedule::inverse(start, tau),
        }
    }

    /// The value at time `t` of `total`.
    fn value(&self, t: usize, total: usize) -> f64 {
        self.inner.value(t, total)
    }

    /// The value at t = 0.
    #[getter]
    fn start(&self) -> f64 {
        self.inner.start()
    }

    /// Pickling rebuilds the schedule from its constructor and parameters.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (f64, f64))> {
        let (name, a, b) = match self.inner {
            Schedule::Constant(v) => ("_constant2", v, 0.0),
            Schedule::Linear { start, end } => ("linear", start, end),
            Schedule::Exponential { start, tau } => ("exponential", start, tau),
            Schedule::Inverse { start, tau } => ("inverse", start, tau),
        };
        Ok((py.get_type::<PySchedule>().getattr(name)?, (a, b)))
    }

    /// `constant` with an ignored second argument, for pickling.
    #[staticmethod]
    fn _constant2(value: f64, _unused: f64) -> Self {
        Self::constant(value)
    }

    fn __repr__(&self) -> String {
        match self.inner {
            Schedule::Constant(v) => format!("Schedule.constant({v})"),
            Schedule::Linear { start, end } => format!("Schedule.linear({start}, {end})"),
            Schedule::Exponential { start, tau } => {
                format!("Schedule.exponential({start}, {tau})")
            }
            Schedule::Inverse { start, tau } => format!("Schedule.inverse({start}, {tau})"),
        }
    }
}
