//! Every Rust error reaches Python as one exception type, `PlanError` (a
//! `ValueError`, so scikit-learn's checks and users' `except ValueError`
//! see bad input as bad input), carrying the Rust message.

use pyo3::PyErr;
use pyo3::exceptions::PyValueError;

pyo3::create_exception!(
    _plan_ene,
    PlanError,
    PyValueError,
    "Bad input or a failed operation in PLAN/ENE; the message is the Rust library's."
);

/// The Python exception of any of the workspace's errors.
pub(crate) fn to_py(e: impl std::fmt::Display) -> PyErr {
    PlanError::new_err(e.to_string())
}
