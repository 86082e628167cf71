//! The standard scaler, fitted on training data and stored in the model.

use crate::error::CoreError;
use crate::matrix::{Matrix, MatrixRef};
use crate::sparse::SparseMatrix;

/// Per-feature mean and population standard deviation of the training data;
/// a feature with standard deviation 0 is divided by 1.
///
/// ```
/// use plan_core::{Matrix, StandardScaler};
/// let x = Matrix::from_rows(&[[1.0, 5.0], [3.0, 5.0]])?;
/// let s = StandardScaler::fit(&x)?;
/// let mut row = [3.0, 5.0];
/// s.transform_row(&mut row);
/// assert_eq!(row, [1.0, 0.0]);
/// s.inverse_transform_row(&mut row);
/// assert_eq!(row, [3.0, 5.0]);
/// # Ok::<(), plan_core::CoreError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct StandardScaler {
    mean: Vec<f32>,
    std: Vec<f32>,
}

impl StandardScaler {
    /// Fits on the rows of `x` (accumulating in `f64`).
    pub fn fit(x: &Matrix) -> Result<Self, CoreError> {
        Self::fit_view(x.view())
    }

    /// [`StandardScaler::fit`] on a borrowed matrix.
    pub fn fit_view(x: MatrixRef<'_>) -> Result<Self, CoreError> {
        if x.rows() == 0 || x.cols() == 0 {
            return Err(CoreError::Empty("no samples to fit a scaler on"));
        }
        x.check_finite()?;
        let n = x.rows() as f64;
        let mut sum = vec![0.0f64; x.cols()];
        for row in x.iter_rows() {
            for (s, &v) in sum.iter_mut().zip(row) {
                *s += f64::from(v);
            }
        }
        let mean: Vec<f64> = sum.iter().map(|s| s / n).collect();
        let mut sq = vec![0.0f64; x.cols()];
        for row in x.iter_rows() {
            for ((s, &v), m) in sq.iter_mut().zip(row).zip(&mean) {
                let d = f64::from(v) - m;
                *s += d * d;
            }
        }
        Ok(Self::from_moments(&mean, &sq, n))
    }

    /// [`StandardScaler::fit`] on the non-zeros of a sparse matrix, in
    /// O(non-zeros): the entries not stored count as zeros. The scaler
    /// itself is dense (one mean and deviation per column), and a model
    /// applies it to sparse samples without densifying them (see
    /// [`PlanParams::fit_sparse`](crate::PlanParams::fit_sparse)).
    pub fn fit_sparse(x: &SparseMatrix) -> Result<Self, CoreError> {
        if x.rows() == 0 || x.cols() == 0 {
            return Err(CoreError::Empty("no samples to fit a scaler on"));
        }
        let n = x.rows() as f64;
        let mut sum = vec![0.0f64; x.cols()];
        let mut stored = vec![0usize; x.cols()];
        for (&j, &v) in x.indices().iter().zip(x.values()) {
            sum[j as usize] += f64::from(v);
            stored[j as usize] += 1;
        }
        let mean: Vec<f64> = sum.iter().map(|s| s / n).collect();
        // The zeros' share of the squared deviations, m² for each of them.
        let mut sq: Vec<f64> = mean
            .iter()
            .zip(&stored)
            .map(|(m, &k)| (n - k as f64) * m * m)
            .collect();
        for (&j, &v) in x.indices().iter().zip(x.values()) {
            let d = f64::from(v) - mean[j as usize];
            sq[j as usize] += d * d;
        }
        Ok(Self::from_moments(&mean, &sq, n))
    }

    /// The scaler of per-feature means and sums of squared deviations over
    /// `n` samples; a deviation of 0 becomes 1.
    fn from_moments(mean: &[f64], sq: &[f64], n: f64) -> Self {
        let std = sq
            .iter()
            .map(|s| {
                let sd = (s / n).sqrt() as f32;
                if sd > 0.0 && sd.is_finite() { sd } else { 1.0 }
            })
            .collect();
        Self {
            mean: mean.iter().map(|&m| m as f32).collect(),
            std,
        }
    }

    /// A scaler of known per-feature means and standard deviations (e.g. from
    /// a streaming pass over a file); every value finite, every deviation
    /// positive.
    pub fn from_parts(mean: Vec<f32>, std: Vec<f32>) -> Result<Self, CoreError> {
        if mean.len() != std.len() {
            return Err(CoreError::ShapeMismatch {
                what: "scaler deviations (one per mean)",
                expected: mean.len(),
                found: std.len(),
            });
        }
        if mean.is_empty() {
            return Err(CoreError::Empty("a scaler needs at least one feature"));
        }
        let bad =
            mean.iter().any(|m| !m.is_finite()) || std.iter().any(|s| !(s.is_finite() && *s > 0.0));
        if bad {
            return Err(CoreError::InvalidParameter {
                name: "scaler",
                reason: "means must be finite and deviations finite and positive".into(),
            });
        }
        Ok(Self { mean, std })
    }

    /// Number of features.
    pub fn n_features(&self) -> usize {
        self.mean.len()
    }

    /// Per-feature means.
    pub fn mean(&self) -> &[f32] {
        &self.mean
    }

    /// Per-feature standard deviations (1 where the data had none).
    pub fn std(&self) -> &[f32] {
        &self.std
    }

    /// Scales one row in place: `(x − mean) / std`.
    pub fn transform_row(&self, row: &mut [f32]) {
        for ((v, m), s) in row.iter_mut().zip(&self.mean).zip(&self.std) {
            *v = (*v - m) / s;
        }
    }

    /// Maps one scaled row back to the data's units: `x·std + mean`.
    pub fn inverse_transform_row(&self, row: &mut [f32]) {
        for ((v, m), s) in row.iter_mut().zip(&self.mean).zip(&self.std) {
            *v = *v * s + m;
        }
    }

    /// A scaled copy of `x` (one row per sample); an error when `x` has
    /// another number of features.
    pub fn transform(&self, x: &Matrix) -> Result<Matrix, CoreError> {
        if x.cols() != self.n_features() {
            return Err(CoreError::ShapeMismatch {
                what: "features per sample",
                expected: self.n_features(),
                found: x.cols(),
            });
        }
        let mut out = x.clone();
        self.transform_batch(out.as_mut_slice());
        Ok(out)
    }

    /// Scales a row-major batch in place (`n_features` values per row).
    pub(crate) fn transform_batch(&self, batch: &mut [f32]) {
        for row in batch.chunks_exact_mut(self.n_features()) {
            self.transform_row(row);
        }
    }
}
