//! numpy arrays in and out: float32 C-contiguous input read in place (a
//! `MatrixRef` over numpy's buffer), results handed over without a copy;
//! sparse input as a CSR matrix's arrays.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use plan_core::{CoreError, Matrix, MatrixRef, PlanModel, SparseMatrix, StandardScaler};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use crate::error::to_py;

/// Samples from Python: a float32 C-contiguous 2-D array (read in place),
/// or a CSR matrix as `(indptr int64, indices int32, data float32,
/// (rows, cols))`, which the Python side makes of any scipy.sparse input.
pub(crate) enum Samples<'py> {
    /// A dense array.
    Dense(PyReadonlyArray2<'py, f32>),
    /// A CSR matrix (its arrays copied, checked).
    Sparse(SparseMatrix),
}

/// The samples `x` holds (see [`Samples`]).
fn samples<'py>(x: &Bound<'py, PyAny>) -> PyResult<Samples<'py>> {
    if let Ok(dense) = x.extract::<PyReadonlyArray2<'py, f32>>() {
        return Ok(Samples::Dense(dense));
    }
    type Csr<'py> = (
        PyReadonlyArray1<'py, i64>,
        PyReadonlyArray1<'py, i32>,
        PyReadonlyArray1<'py, f32>,
        (usize, usize),
    );
    let (indptr, indices, data, (rows, cols)) = x.extract::<Csr<'py>>().map_err(|_| {
        PyTypeError::new_err(
            "expected a float32 array, or a CSR matrix's (indptr int64, indices int32, \
             data float32, (rows, cols))",
        )
    })?;
    let indptr = indptr
        .as_slice()?
        .iter()
        .map(|&p| usize::try_from(p))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|_| PyTypeError::new_err("a CSR row offset is negative"))?;
    let indices = indices
        .as_slice()?
        .iter()
        .map(|&j| u32::try_from(j))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|_| PyTypeError::new_err("a CSR column index is negative"))?;
    let data = data.as_slice()?.to_vec();
    let x = SparseMatrix::from_csr(rows, cols, indptr, indices, data).map_err(to_py)?;
    Ok(Samples::Sparse(x))
}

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

/// `f` of the rows of `x` (a float32 array or CSR arrays), run with the GIL
/// released; its error becomes a `PlanError`.
pub(crate) fn with_rows<T: Send, E: std::fmt::Display + Send>(
    py: Python<'_>,
    x: &Bound<'_, PyAny>,
    f: impl FnOnce(Rows<'_>) -> Result<T, E> + Send,
) -> PyResult<T> {
    let samples = samples(x)?;
    let rows = Rows::of(&samples)?;
    py.detach(|| f(rows)).map_err(to_py)
}

/// [`Samples`] as the Rust side reads them (and can send to the threads
/// that run with the GIL released).
#[derive(Clone, Copy)]
pub(crate) enum Rows<'a> {
    /// Dense rows, read in numpy's buffer.
    Dense(MatrixRef<'a>),
    /// Sparse rows.
    Sparse(&'a SparseMatrix),
}

impl<'a> Rows<'a> {
    /// The rows of `samples`.
    pub(crate) fn of(samples: &'a Samples<'_>) -> PyResult<Self> {
        Ok(match samples {
            Samples::Dense(a) => Rows::Dense(view(a)?),
            Samples::Sparse(x) => Rows::Sparse(x),
        })
    }

    /// Number of features.
    pub(crate) fn cols(self) -> usize {
        match self {
            Rows::Dense(x) => x.cols(),
            Rows::Sparse(x) => x.cols(),
        }
    }

    /// `model`'s class probabilities of these rows.
    pub(crate) fn proba(self, model: &PlanModel) -> Result<Matrix, CoreError> {
        match self {
            Rows::Dense(x) => model.predict_proba_view(x),
            Rows::Sparse(x) => model.predict_proba_sparse(x),
        }
    }

    /// `model`'s class scores of these rows.
    pub(crate) fn logits(self, model: &PlanModel) -> Result<Matrix, CoreError> {
        match self {
            Rows::Dense(x) => model.logits_view(x),
            Rows::Sparse(x) => model.logits_sparse(x),
        }
    }

    /// A standard scaler fitted on these rows.
    pub(crate) fn scaler(self) -> Result<StandardScaler, CoreError> {
        match self {
            Rows::Dense(x) => StandardScaler::fit_view(x),
            Rows::Sparse(x) => StandardScaler::fit_sparse(x),
        }
    }

    /// `model` after the exact update with these rows (`targets` index its
    /// classes).
    pub(crate) fn update(self, model: &mut PlanModel, targets: &[usize]) -> Result<(), CoreError> {
        match self {
            Rows::Dense(x) => model.update_view(x, targets),
            Rows::Sparse(x) => model.update_sparse(x, targets),
        }
    }
}

/// A matrix as a new 2-D numpy array (its buffer moved, not copied).
pub(crate) fn to_numpy<'py>(py: Python<'py>, m: Matrix) -> PyResult<Bound<'py, PyArray2<f32>>> {
    let (rows, cols) = (m.rows(), m.cols());
    let a = Array2::from_shape_vec((rows, cols), m.into_vec()).map_err(to_py)?;
    Ok(a.into_pyarray(py))
}
