//! A compressed sparse row (CSR) matrix: text features, one-hot columns and
//! other data that is mostly zeros, held in O(non-zeros).

use crate::error::CoreError;
use crate::matrix::Matrix;

/// A checked CSR matrix of `f32`: row `i`'s non-zeros are
/// `indices[indptr[i]..indptr[i + 1]]` (strictly increasing columns) with
/// their `values`, every value finite. Entries not stored are 0.
///
/// ```
/// use plan_core::SparseMatrix;
/// // [[0, 2, 0], [1, 0, 3]]
/// let x = SparseMatrix::from_csr(2, 3, vec![0, 1, 3], vec![1, 0, 2], vec![2.0, 1.0, 3.0])?;
/// assert_eq!(x.nnz(), 3);
/// assert_eq!(x.row(1), Some((&[0u32, 2][..], &[1.0f32, 3.0][..])));
/// assert_eq!(x.to_dense()?.as_slice(), &[0.0, 2.0, 0.0, 1.0, 0.0, 3.0]);
/// # Ok::<(), plan_core::CoreError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SparseMatrix {
    rows: usize,
    cols: usize,
    indptr: Vec<usize>,
    indices: Vec<u32>,
    values: Vec<f32>,
}

impl SparseMatrix {
    /// A matrix of its CSR arrays, checked: `indptr` has `rows + 1`
    /// non-decreasing offsets from 0 to the number of values, each row's
    /// columns are strictly increasing and below `cols`, and every value is
    /// finite.
    pub fn from_csr(
        rows: usize,
        cols: usize,
        indptr: Vec<usize>,
        indices: Vec<u32>,
        values: Vec<f32>,
    ) -> Result<Self, CoreError> {
        if u32::try_from(cols).is_err() {
            return Err(CoreError::InvalidParameter {
                name: "columns",
                reason: format!("{cols} columns do not fit 32-bit column indices"),
            });
        }
        if indptr.len() != rows + 1 {
            return Err(CoreError::ShapeMismatch {
                what: "row offsets (one per row, plus one)",
                expected: rows + 1,
                found: indptr.len(),
            });
        }
        if indices.len() != values.len() {
            return Err(CoreError::ShapeMismatch {
                what: "column indices (one per value)",
                expected: values.len(),
                found: indices.len(),
            });
        }
        let offsets_ok = indptr[0] == 0
            && indptr.windows(2).all(|w| w[0] <= w[1])
            && indptr[rows] == values.len();
        if !offsets_ok {
            return Err(CoreError::InvalidParameter {
                name: "row offsets",
                reason: format!(
                    "they must rise from 0 to the number of values ({}) without falling",
                    values.len()
                ),
            });
        }
        for (row, w) in indptr.windows(2).enumerate() {
            let cols_of_row = &indices[w[0]..w[1]];
            if let Some(&last) = cols_of_row.last()
                && last as usize >= cols
            {
                return Err(CoreError::InvalidParameter {
                    name: "column indices",
                    reason: format!("row {row} has column {last}, but there are {cols} columns"),
                });
            }
            if cols_of_row.windows(2).any(|p| p[0] >= p[1]) {
                return Err(CoreError::InvalidParameter {
                    name: "column indices",
                    reason: format!("row {row}'s columns are not strictly increasing"),
                });
            }
            for (&col, &value) in cols_of_row.iter().zip(&values[w[0]..w[1]]) {
                if !value.is_finite() {
                    return Err(CoreError::NonFinite {
                        row,
                        col: col as usize,
                        value,
                    });
                }
            }
        }
        Ok(Self {
            rows,
            cols,
            indptr,
            indices,
            values,
        })
    }

    /// The non-zeros of a dense matrix.
    pub fn from_dense(x: &Matrix) -> Result<Self, CoreError> {
        let mut indptr = Vec::with_capacity(x.rows() + 1);
        indptr.push(0);
        let (mut indices, mut values) = (Vec::new(), Vec::new());
        for row in x.iter_rows() {
            for (j, &v) in row.iter().enumerate() {
                if v != 0.0 {
                    indices.push(j as u32);
                    values.push(v);
                }
            }
            indptr.push(values.len());
        }
        Self::from_csr(x.rows(), x.cols(), indptr, indices, values)
    }

    /// The dense copy, `rows × cols` values: for small matrices and tests;
    /// a corpus's documents × vocabulary would not fit in memory.
    pub fn to_dense(&self) -> Result<Matrix, CoreError> {
        let mut out = Matrix::zeros(self.rows, self.cols)?;
        let dense = out.as_mut_slice();
        for i in 0..self.rows {
            let (idx, vals) = self.row_unchecked(i);
            for (&j, &v) in idx.iter().zip(vals) {
                dense[i * self.cols + j as usize] = v;
            }
        }
        Ok(out)
    }

    /// Number of rows (samples).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns (features).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of stored values.
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// The row offsets, `rows + 1` of them.
    pub fn indptr(&self) -> &[usize] {
        &self.indptr
    }

    /// The column of every stored value.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// The stored values.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// Row `i`'s columns and values, `None` past the last row.
    pub fn row(&self, i: usize) -> Option<(&[u32], &[f32])> {
        (i < self.rows).then(|| self.row_unchecked(i))
    }

    pub(crate) fn row_unchecked(&self, i: usize) -> (&[u32], &[f32]) {
        let (a, b) = (self.indptr[i], self.indptr[i + 1]);
        (&self.indices[a..b], &self.values[a..b])
    }

    /// Every row's columns and values, in order.
    pub fn iter_rows(&self) -> impl ExactSizeIterator<Item = (&[u32], &[f32])> {
        (0..self.rows).map(|i| self.row_unchecked(i))
    }

    /// The rows at `indices`, in that order (repeats allowed).
    pub fn select_rows(&self, indices: &[usize]) -> Result<Self, CoreError> {
        let mut indptr = Vec::with_capacity(indices.len() + 1);
        indptr.push(0);
        let (mut cols, mut values) = (Vec::new(), Vec::new());
        for &i in indices {
            let (idx, vals) = self.row(i).ok_or(CoreError::ShapeMismatch {
                what: "row index (below the number of rows)",
                expected: self.rows,
                found: i,
            })?;
            cols.extend_from_slice(idx);
            values.extend_from_slice(vals);
            indptr.push(values.len());
        }
        Ok(Self {
            rows: indices.len(),
            cols: self.cols,
            indptr,
            indices: cols,
            values,
        })
    }

    /// The columns at `keep` (strictly increasing), renumbered from 0 in
    /// that order: what a feature selection keeps.
    pub fn select_columns(&self, keep: &[usize]) -> Result<Self, CoreError> {
        if keep.windows(2).any(|w| w[0] >= w[1]) {
            return Err(CoreError::InvalidParameter {
                name: "kept columns",
                reason: "they must be strictly increasing".into(),
            });
        }
        if let Some(&last) = keep.last()
            && last >= self.cols
        {
            return Err(CoreError::ShapeMismatch {
                what: "kept column (below the number of columns)",
                expected: self.cols,
                found: last,
            });
        }
        let mut new_index = vec![u32::MAX; self.cols];
        for (n, &j) in keep.iter().enumerate() {
            new_index[j] = n as u32;
        }
        let mut indptr = Vec::with_capacity(self.rows + 1);
        indptr.push(0);
        let (mut cols, mut values) = (Vec::new(), Vec::new());
        for (idx, vals) in self.iter_rows() {
            for (&j, &v) in idx.iter().zip(vals) {
                let n = new_index[j as usize];
                if n != u32::MAX {
                    cols.push(n);
                    values.push(v);
                }
            }
            indptr.push(values.len());
        }
        Ok(Self {
            rows: self.rows,
            cols: keep.len(),
            indptr,
            indices: cols,
            values,
        })
    }
}
