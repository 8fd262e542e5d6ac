//! How library errors, and any panic, reach Python.
//!
//! Every error of the SOM and assignment libraries becomes a [`SomkitError`], a subclass
//! of `ValueError` carrying the library's message, so `except ValueError` catches it.
//!
//! No Rust panic may reach Python as pyo3's `PanicException` (a `BaseException` that
//! `except Exception` does not catch): every entry point runs its body in [`guard`], which
//! turns a panic into a `SomkitError` that names the panic's message and place. The panic
//! hook installed by [`install_panic_hook`] keeps that text for the error instead of
//! printing it on standard error (a library never prints).

use std::panic::{self, AssertUnwindSafe};
use std::sync::Mutex;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::PyErr;
use rayon::prelude::*;

create_exception!(
    somkit,
    SomkitError,
    PyValueError,
    "An error reported by the somkit library (invalid data, parameters or model files). \
     A subclass of ValueError."
);

/// A SOM library error as a Python exception.
pub fn som_error(e: somkit::SomError) -> PyErr {
    SomkitError::new_err(e.to_string())
}

/// An assignment library error as a Python exception.
pub fn assign_error(e: somkit_assign::AssignError) -> PyErr {
    SomkitError::new_err(e.to_string())
}

/// The message and place of the latest panic, kept by the hook for [`guard`].
static LAST_PANIC: Mutex<Option<String>> = Mutex::new(None);

/// Replaces the default panic hook (which prints) by one that keeps the panic's text.
///
/// The hook is this extension module's own: each Rust extension links its own standard
/// library, so other extensions in the process keep theirs.
pub fn install_panic_hook() {
    panic::set_hook(Box::new(|info| {
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let text = format!("{}{place}", payload_text(info.payload()));
        *LAST_PANIC.lock().unwrap_or_else(|e| e.into_inner()) = Some(text);
    }));
}

fn payload_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    }
}

/// Runs the body of an entry point, turning a panic into a [`SomkitError`].
///
/// A panic is a bug in somkit or an input beyond what it supports; the error says so and
/// carries the panic's message and place.
pub fn guard<T>(body: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match panic::catch_unwind(AssertUnwindSafe(body)) {
        Ok(result) => result,
        Err(payload) => {
            let text = LAST_PANIC
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .take()
                .unwrap_or_else(|| payload_text(&*payload));
            Err(SomkitError::new_err(format!(
                "internal error in somkit's native core (a bug, or an input beyond the \
                 supported range): {text}"
            )))
        }
    }
}

/// Panics inside the guard, on this thread or (with `in_worker`) on a worker thread of the
/// parallel pool: the tests check that the panic arrives as a `SomkitError`.
#[pyfunction]
#[pyo3(signature = (in_worker = false))]
pub fn _panic(py: Python<'_>, in_worker: bool) -> PyResult<()> {
    guard(|| {
        py.detach(|| {
            if in_worker {
                (0..4).into_par_iter().for_each(|i| {
                    if i == 3 {
                        panic!("a panic on a worker thread");
                    }
                });
            } else {
                panic!("a panic on the calling thread");
            }
        });
        Ok(())
    })
}
