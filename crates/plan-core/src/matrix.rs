//! A dense, row-major `f32` matrix with explicit shape.

use serde::{Deserialize, Serialize};

use crate::error::CoreError;

/// A dense row-major matrix: rows are samples (or classes), columns are
/// features. Its shape is checked at construction, so every consumer can
/// trust `data.len() == rows · cols`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "MatrixParts")]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<f32>,
}

#[derive(Deserialize)]
struct MatrixParts {
    rows: usize,
    cols: usize,
    data: Vec<f32>,
}

impl TryFrom<MatrixParts> for Matrix {
    type Error = CoreError;
    fn try_from(p: MatrixParts) -> Result<Self, CoreError> {
        Matrix::new(p.rows, p.cols, p.data)
    }
}

impl Matrix {
    /// A matrix from row-major data; an error when `data.len() != rows·cols`.
    pub fn new(rows: usize, cols: usize, data: Vec<f32>) -> Result<Self, CoreError> {
        check_shape(rows, cols, data.len())?;
        Ok(Self { rows, cols, data })
    }

    /// A matrix of zeros; an error when `rows × cols` overflows.
    pub fn zeros(rows: usize, cols: usize) -> Result<Self, CoreError> {
        Ok(Self {
            rows,
            cols,
            data: vec![0.0; checked_len(rows, cols)?],
        })
    }

    /// A matrix from equal-length rows; an error when rows differ in length.
    pub fn from_rows<R: AsRef<[f32]>>(rows: &[R]) -> Result<Self, CoreError> {
        let cols = rows.first().map_or(0, |r| r.as_ref().len());
        let mut data = Vec::with_capacity(rows.len() * cols);
        for r in rows {
            let r = r.as_ref();
            if r.len() != cols {
                return Err(CoreError::ShapeMismatch {
                    what: "row length",
                    expected: cols,
                    found: r.len(),
                });
            }
            data.extend_from_slice(r);
        }
        Ok(Self {
            rows: rows.len(),
            cols,
            data,
        })
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of values, `rows · cols`.
    pub fn len(&self) -> usize {
        self.data.len()
    }

    /// Whether the matrix holds no values.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Row `i`, or `None` when out of range.
    pub fn row(&self, i: usize) -> Option<&[f32]> {
        self.view().row(i)
    }

    /// Iterates over the rows.
    pub fn iter_rows(&self) -> impl ExactSizeIterator<Item = &[f32]> {
        self.view().iter_rows()
    }

    /// The row-major values.
    pub fn as_slice(&self) -> &[f32] {
        &self.data
    }

    /// The row-major values, mutable.
    pub fn as_mut_slice(&mut self) -> &mut [f32] {
        &mut self.data
    }

    /// The row-major values, by value.
    pub fn into_vec(self) -> Vec<f32> {
        self.data
    }

    /// A borrowed view of the matrix, what the models' `*_view` entry
    /// points take.
    pub fn view(&self) -> MatrixRef<'_> {
        MatrixRef {
            rows: self.rows,
            cols: self.cols,
            data: &self.data,
        }
    }

    /// The rows at `indices`, in that order.
    pub fn select_rows(&self, indices: &[usize]) -> Result<Matrix, CoreError> {
        let mut data = Vec::with_capacity(indices.len() * self.cols);
        for &i in indices {
            let row = self.row(i).ok_or(CoreError::ShapeMismatch {
                what: "row index",
                expected: self.rows,
                found: i,
            })?;
            data.extend_from_slice(row);
        }
        Ok(Matrix {
            rows: indices.len(),
            cols: self.cols,
            data,
        })
    }

    /// The first non-finite value, as an error.
    pub fn check_finite(&self) -> Result<(), CoreError> {
        self.view().check_finite()
    }

    /// Largest absolute value (0 for an empty matrix).
    pub fn max_abs(&self) -> f32 {
        self.data.iter().fold(0.0f32, |m, v| m.max(v.abs()))
    }
}

/// A borrowed dense row-major `f32` matrix: someone else's buffer (a numpy
/// array, a memory map) read in place, with the shape checked once at
/// construction as [`Matrix`]'s is.
///
/// ```
/// use plan_core::MatrixRef;
/// let values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
/// let x = MatrixRef::new(3, 2, &values)?;
/// assert_eq!(x.row(1), Some(&[3.0, 4.0][..]));
/// assert!(MatrixRef::new(4, 2, &values).is_err());
/// # Ok::<(), plan_core::CoreError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatrixRef<'a> {
    rows: usize,
    cols: usize,
    data: &'a [f32],
}

impl<'a> MatrixRef<'a> {
    /// A view of row-major `data`; an error when `data.len() != rows·cols`.
    pub fn new(rows: usize, cols: usize, data: &'a [f32]) -> Result<Self, CoreError> {
        check_shape(rows, cols, data.len())?;
        Ok(Self { rows, cols, data })
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Row `i`, or `None` when out of range.
    pub fn row(&self, i: usize) -> Option<&'a [f32]> {
        (i < self.rows).then(|| &self.data[i * self.cols..(i + 1) * self.cols])
    }

    /// Iterates over the rows.
    pub fn iter_rows(&self) -> impl ExactSizeIterator<Item = &'a [f32]> + use<'a> {
        // `max(1)` keeps chunks_exact valid for a 0-column view (no rows then).
        self.data.chunks_exact(self.cols.max(1))
    }

    /// The row-major values.
    pub fn as_slice(&self) -> &'a [f32] {
        self.data
    }

    /// The first non-finite value, as an error.
    pub fn check_finite(&self) -> Result<(), CoreError> {
        check_finite_rows(self.data, self.cols, 0)
    }

    /// An owned copy.
    pub fn to_matrix(&self) -> Matrix {
        Matrix {
            rows: self.rows,
            cols: self.cols,
            data: self.data.to_vec(),
        }
    }
}

/// An error unless `len` values make a `rows × cols` matrix.
fn check_shape(rows: usize, cols: usize, len: usize) -> Result<(), CoreError> {
    let expected = checked_len(rows, cols)?;
    if len != expected {
        return Err(CoreError::ShapeMismatch {
            what: "matrix data",
            expected,
            found: len,
        });
    }
    Ok(())
}

/// `rows × cols`, or an error when it overflows.
fn checked_len(rows: usize, cols: usize) -> Result<usize, CoreError> {
    rows.checked_mul(cols).ok_or(CoreError::InvalidParameter {
        name: "shape",
        reason: format!("{rows} × {cols} overflows"),
    })
}

/// An error for the first NaN or infinity of row-major `values` whose first
/// row is row `first_row` of a larger matrix.
pub(crate) fn check_finite_rows(
    values: &[f32],
    cols: usize,
    first_row: usize,
) -> Result<(), CoreError> {
    // The vectorised check first; only bad values are searched for their
    // position.
    if plan_activations::all_finite(values) {
        return Ok(());
    }
    if let Some((i, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(CoreError::NonFinite {
            row: first_row + i / cols.max(1),
            col: i % cols.max(1),
            value,
        });
    }
    Ok(())
}
