//! numpy arrays in and out: float32 C-contiguous input read in place (a
//! `MatrixRef` over numpy's buffer), results handed over without a copy.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use plan_core::{Matrix, MatrixRef};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use crate::error::to_py;

/// A view of a float32 C-contiguous 2-D array, without a copy. Other
/// layouts are the caller's to convert (the Python side does it once).
pub(crate) fn view<'a>(a: &'a PyReadonlyArray2<'_, f32>) -> PyResult<MatrixRef<'a>> {
    let [rows, cols] = [a.shape()[0], a.shape()[1]];
    // `as_slice` also takes Fortran order, whose values it would give in
    // the wrong order for a row-major matrix: C order only.
    let c_order = a.is_c_contiguous().then_some(()).ok_or(());
    let data = c_order
        .and_then(|()| a.as_slice().map_err(|_| ()))
        .map_err(|()| {
            PyTypeError::new_err(
                "expected a C-contiguous float32 array; convert it with \
             numpy.ascontiguousarray(x, dtype=numpy.float32)",
            )
        })?;
    MatrixRef::new(rows, cols, data).map_err(to_py)
}

/// A matrix as a new 2-D numpy array (its buffer moved, not copied).
pub(crate) fn to_numpy<'py>(py: Python<'py>, m: Matrix) -> PyResult<Bound<'py, PyArray2<f32>>> {
    let (rows, cols) = (m.rows(), m.cols());
    let a = Array2::from_shape_vec((rows, cols), m.into_vec()).map_err(to_py)?;
    Ok(a.into_pyarray(py))
}
