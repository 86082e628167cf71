//! PLAN's products on sparse samples, `Yᵀ · A(X)` and `A(X) · Wᵀ`, in
//! O(non-zeros) without a dense copy of `X`.
//!
//! An element-wise potentiation after the scaler maps every entry that is
//! not stored to a constant of its column, the *background*
//! `c_j = A((0 − m_j) / s_j)` (`A(0)` without a scaler). So a sample's
//! transformed row is `c + δ`, where `δ` is non-zero only at its stored
//! columns (`δ_j = A(scale(x_j)) − c_j`), and
//!
//! - a class's sum is `n_k · c + Σ δ` (with per-sample normalisation by
//!   `1/m_i`: `(Σ 1/m_i) · c + Σ δ/m_i`);
//! - a score is `c · W_kᵀ + δ · W_kᵀ`, a per-class bias plus a sparse dot.
//!
//! The scaler's centring, which would densify a TF-IDF matrix, becomes the
//! background, and nothing of size samples × features is ever built.
//!
//! Both sums are taken in f64, `δ` too: where `A(x_j)` is far smaller than
//! `c_j` (a saturating activation, a tiny value in a column of larger
//! background), `c + δ` in f32 would keep little of it, and per-sample
//! normalisation by its `1/m_i` would magnify what was lost.

use rayon::prelude::*;

use crate::error::CoreError;
use crate::input::InputTransform;
use crate::matrix::Matrix;
use crate::products::Output;
use crate::sparse::SparseMatrix;

/// Samples per parallel block of [`scores`].
const BLOCK_ROWS: usize = 256;

/// An [`InputTransform`] prepared for the sparse samples of `n_features`
/// columns.
struct SparseInput<'a> {
    transform: &'a InputTransform,
    /// What every entry not stored becomes, per column.
    background: Vec<f32>,
    /// Columns by decreasing `|background|`, for the max-abs of per-sample
    /// normalisation over the columns a sample does not store (empty
    /// without normalisation).
    by_magnitude: Vec<u32>,
}

impl<'a> SparseInput<'a> {
    fn new(transform: &'a InputTransform, n_features: usize) -> Result<Self, CoreError> {
        if let Some(a) = transform
            .potentiation()
            .activations()
            .iter()
            .find(|a| !a.is_elementwise())
        {
            return Err(CoreError::InvalidParameter {
                name: "potentiation",
                reason: format!(
                    "`{a}` mixes a sample's features, so on sparse data it would need every \
                     sample densified; use element-wise activations, or densify small data \
                     with SparseMatrix::to_dense"
                ),
            });
        }
        transform.check_features(n_features)?;
        let zeros: Vec<f32> = match transform.scaler() {
            Some(s) => s.mean().iter().zip(s.std()).map(|(m, d)| -m / d).collect(),
            None => vec![0.0; n_features],
        };
        let mut background = vec![0.0; n_features];
        transform
            .potentiation()
            .transform(&zeros, 1, &mut background)?;
        if let Some((j, &value)) = background.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(CoreError::NonFinite {
                row: 0,
                col: j,
                value,
            });
        }
        let mut by_magnitude = Vec::new();
        if transform.auto_normalize() {
            by_magnitude = (0..n_features as u32).collect();
            by_magnitude.sort_by(|&a, &b| {
                background[b as usize]
                    .abs()
                    .total_cmp(&background[a as usize].abs())
            });
        }
        Ok(Self {
            transform,
            background,
            by_magnitude,
        })
    }

    /// Whether every background value is 0 (no scaler and `A(0) = 0`).
    /// `δ_j` of a stored value whose transform is `a`, in f64.
    fn delta(&self, j: u32, a: f32) -> f64 {
        f64::from(a) - f64::from(self.background[j as usize])
    }

    fn background_is_zero(&self) -> bool {
        self.background.iter().all(|&c| c == 0.0)
    }

    /// Writes one sample's transformed values `c_j + δ_j` at its stored
    /// columns `idx` (values `vals`) into `values` and returns its scale:
    /// `1 / max|c + δ|` with per-sample normalisation (1 when that is 0),
    /// else 1. `scaled` is scratch.
    fn row(
        &self,
        idx: &[u32],
        vals: &[f32],
        scaled: &mut Vec<f32>,
        values: &mut Vec<f32>,
    ) -> Result<f32, CoreError> {
        scaled.clear();
        match self.transform.scaler() {
            Some(s) => {
                let (mean, std) = (s.mean(), s.std());
                scaled.extend(
                    idx.iter()
                        .zip(vals)
                        .map(|(&j, &v)| (v - mean[j as usize]) / std[j as usize]),
                );
            }
            None => scaled.extend_from_slice(vals),
        }
        values.resize(scaled.len(), 0.0);
        self.transform.potentiation().transform(scaled, 1, values)?;
        let mut scale = 1.0;
        if self.transform.auto_normalize() {
            let stored = values.iter().fold(0.0f32, |m, v| m.max(v.abs()));
            // The largest background among the columns this sample does not
            // store: the first of `by_magnitude` not among its (sorted) columns.
            let unstored = self
                .by_magnitude
                .iter()
                .find(|j| idx.binary_search(j).is_err())
                .map_or(0.0, |&j| self.background[j as usize].abs());
            let m = stored.max(unstored);
            if m > 0.0 {
                scale = 1.0 / m;
            }
        }
        Ok(scale)
    }
}

/// `sums += Yᵀ · A(X)` (`sums` is `n_classes × n_features`) for one-hot `Y`
/// given by `targets` (checked by the caller), in O(non-zeros + classes ×
/// features). Sequential, so the same on any number of threads: the work
/// is a pass over the stored values.
pub(crate) fn add_class_sums(
    sums: &mut [f32],
    transform: &InputTransform,
    x: &SparseMatrix,
    targets: &[usize],
    n_classes: usize,
) -> Result<(), CoreError> {
    let input = SparseInput::new(transform, x.cols())?;
    let f = x.cols();
    let mut class_weight = vec![0.0f64; n_classes];
    let mut acc = vec![0.0f64; sums.len()];
    let (mut scaled, mut values) = (Vec::new(), Vec::new());
    for ((idx, vals), &k) in x.iter_rows().zip(targets) {
        let r = f64::from(input.row(idx, vals, &mut scaled, &mut values)?);
        class_weight[k] += r;
        let dst = &mut acc[k * f..(k + 1) * f];
        for (&j, &a) in idx.iter().zip(&values) {
            dst[j as usize] += r * input.delta(j, a);
        }
    }
    if !input.background_is_zero() {
        for (row, &w) in acc.chunks_exact_mut(f).zip(&class_weight) {
            for (s, &c) in row.iter_mut().zip(&input.background) {
                *s += f64::from(c) * w;
            }
        }
    }
    for (s, a) in sums.iter_mut().zip(acc) {
        *s += a as f32;
    }
    Ok(())
}

/// `A(X) · Wᵀ` (or its row softmax) as a `n_samples × n_classes` matrix, in
/// O(non-zeros × classes + features × classes). Samples are independent,
/// so blocks of them run in parallel with a result independent of the
/// number of threads.
pub(crate) fn scores(
    transform: &InputTransform,
    x: &SparseMatrix,
    weights: &Matrix,
    output: Output,
) -> Result<Matrix, CoreError> {
    let input = SparseInput::new(transform, x.cols())?;
    let (c, f) = (weights.rows(), weights.cols());
    let w = weights.as_slice();
    // Feature-major weights, so a stored value meets its column's class
    // weights in one contiguous row.
    let mut by_feature = vec![0.0f32; f * c];
    for k in 0..c {
        for j in 0..f {
            by_feature[j * c + k] = w[k * f + j];
        }
    }
    let bias: Vec<f64> = w
        .chunks_exact(f)
        .map(|row| {
            row.iter()
                .zip(&input.background)
                .map(|(&wk, &b)| f64::from(wk) * f64::from(b))
                .sum::<f64>()
        })
        .collect();
    let mut out = Matrix::zeros(x.rows(), c)?;
    out.as_mut_slice()
        .par_chunks_mut(BLOCK_ROWS * c.max(1))
        .enumerate()
        .try_for_each_init(
            || (Vec::new(), Vec::new(), Vec::new()),
            |(scaled, values, sum), (b, block)| {
                for (r, o) in block.chunks_exact_mut(c).enumerate() {
                    let (idx, vals) = x.row_unchecked(b * BLOCK_ROWS + r);
                    let scale = f64::from(input.row(idx, vals, scaled, values)?);
                    sum.clone_from(&bias);
                    for (&j, &a) in idx.iter().zip(values.iter()) {
                        let d = input.delta(j, a);
                        let wj = &by_feature[j as usize * c..(j as usize + 1) * c];
                        for (sk, &wk) in sum.iter_mut().zip(wj) {
                            *sk += d * f64::from(wk);
                        }
                    }
                    for (ok, &sk) in o.iter_mut().zip(sum.iter()) {
                        *ok = (sk * scale) as f32;
                    }
                }
                if output == Output::Probabilities {
                    plan_activations::softmax_rows(block, c);
                }
                Ok::<(), CoreError>(())
            },
        )?;
    Ok(out)
}
