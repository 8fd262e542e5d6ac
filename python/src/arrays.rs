//! numpy arrays in: checked once, read without copying where the layout allows.
//!
//! A C-contiguous array of the wanted element type (float32 for samples and codebooks,
//! float64 for points, int64 for indices) is read in place. Anything else that holds real
//! numbers — another float or integer dtype, a non-contiguous view, a nested list — is
//! converted once with `numpy.ascontiguousarray`. Other dtypes (complex, bool, strings,
//! objects) raise `TypeError`; a wrong number of dimensions or columns raises `ValueError`.

use numpy::{Element, PyArrayDescrMethods, PyArrayDyn, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::IntoPyDict;

/// Which kinds of numbers an array may hold before conversion.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Accept {
    /// Floats and integers.
    Real,
    /// Integers only (indices).
    Integer,
}

/// `obj` as a C-contiguous numpy array of element type `T` with `ndim` dimensions.
///
/// `name` and `layout` describe the argument in error messages, for example "data" and
/// "samples × features".
pub fn contiguous<'py, T: Element>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    ndim: usize,
    layout: &str,
    accept: Accept,
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let py = obj.py();
    if let Ok(arr) = obj.cast::<PyArrayDyn<T>>() {
        if arr.is_c_contiguous() && arr.ndim() == ndim {
            return Ok(arr.clone());
        }
    }
    let np = py.import("numpy")?;
    let arr = np.call_method1("asarray", (obj,)).map_err(|e| {
        PyValueError::new_err(format!("{name} cannot be read as a numpy array: {e}"))
    })?;
    let untyped = arr.cast::<PyUntypedArray>().map_err(|_| {
        PyTypeError::new_err(format!("{name} must be a numpy array or a nested sequence"))
    })?;
    let dtype = untyped.dtype();
    let kind = dtype.kind();
    let ok = match accept {
        Accept::Real => matches!(kind, b'f' | b'i' | b'u'),
        Accept::Integer => matches!(kind, b'i' | b'u'),
    };
    if !ok {
        let want = match accept {
            Accept::Real => "real numbers (a float or integer dtype)",
            Accept::Integer => "integers",
        };
        return Err(PyTypeError::new_err(format!(
            "{name} must hold {want}, got dtype {}",
            dtype.str()?
        )));
    }
    if untyped.ndim() != ndim {
        return Err(PyValueError::new_err(format!(
            "{name} must be a {ndim}-D array ({layout}), got shape {}",
            shape_text(untyped.shape())
        )));
    }
    // An overflow of the conversion (a float64 beyond the float32 range) is reported by
    // `read_f32` with the value and its place, not by a numpy warning.
    let quiet = np.call_method(
        "errstate",
        (),
        Some(&[("over", "ignore")].into_py_dict(py)?),
    )?;
    quiet.call_method0("__enter__")?;
    let converted = np.call_method(
        "ascontiguousarray",
        (arr,),
        Some(&[("dtype", numpy::dtype::<T>(py))].into_py_dict(py)?),
    );
    quiet.call_method1("__exit__", (py.None(), py.None(), py.None()))?;
    Ok(converted?.cast_into::<PyArrayDyn<T>>()?)
}

/// A shape as Python prints it: `(3, 4)`, `(5,)`.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Fails unless the last axis has `cols` entries.
pub fn require_cols(shape: &[usize], cols: usize, name: &str, layout: &str) -> PyResult<()> {
    if shape.last() != Some(&cols) {
        return Err(PyValueError::new_err(format!(
            "{name} must have {cols} columns ({layout}), got shape {}",
            shape_text(shape)
        )));
    }
    Ok(())
}

/// `obj` read as a C-contiguous float32 array (see [`contiguous`]), borrowed for reading.
///
/// A finite value that the conversion to float32 turned into an infinity (beyond about
/// ±3.4e38) is an error that names it, rather than an "infinite value" later on.
pub fn read_f32<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    ndim: usize,
    layout: &str,
) -> PyResult<numpy::PyReadonlyArrayDyn<'py, f32>> {
    let arr = readonly(
        contiguous::<f32>(obj, name, ndim, layout, Accept::Real)?,
        name,
    )?;
    if !arr.as_any().is(obj) {
        check_f32_range(obj, &arr, name)?;
    }
    Ok(arr)
}

/// Fails when a finite value of `source` became infinite in its float32 copy `converted`.
fn check_f32_range(
    source: &Bound<'_, PyAny>,
    converted: &numpy::PyReadonlyArrayDyn<'_, f32>,
    name: &str,
) -> PyResult<()> {
    let Some(p) = values(converted).iter().position(|v| v.is_infinite()) else {
        return Ok(());
    };
    let np = source.py().import("numpy")?;
    let original: f64 = np
        .call_method1("asarray", (source,))?
        .getattr("flat")?
        .get_item(p)?
        .extract()?;
    if !original.is_finite() {
        return Ok(());
    }
    let shape = converted.shape();
    let place = match shape {
        [_, cols] => format!("row {}, column {}", p / cols, p % cols),
        _ => format!("component {p}"),
    };
    Err(crate::errors::SomkitError::new_err(format!(
        "{name}: the value {original:e} at {place} is not a finite float32 (beyond \
         ±3.4e38, the range in which somkit computes); scale the data down"
    )))
}

/// A read borrow of an array, failing cleanly when Rust code is writing to it.
pub fn readonly<'py, T: Element>(
    arr: Bound<'py, PyArrayDyn<T>>,
    name: &str,
) -> PyResult<numpy::PyReadonlyArrayDyn<'py, T>> {
    use numpy::PyArrayMethods;
    arr.try_readonly()
        .map_err(|e| PyValueError::new_err(format!("{name} cannot be read: {e}")))
}

/// The contiguous values of a borrowed array.
pub fn values<'a, T: Element>(arr: &'a numpy::PyReadonlyArrayDyn<'_, T>) -> &'a [T] {
    arr.as_slice()
        .expect("contiguous() returns C-contiguous arrays")
}
