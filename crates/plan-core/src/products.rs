//! The PLAN model's products, `Yᵀ · A(X)` and `A(X) · Wᵀ`, block by block.

use rayon::prelude::*;

use crate::error::CoreError;
use crate::gemm;
use crate::input::InputTransform;
use crate::matrix::{Matrix, MatrixRef, check_finite_rows};

/// `sums += Yᵀ · A(X)` (`sums` is `n_classes × n_features`), for one-hot
/// `Y` given by `targets`.
///
/// With `check_finite`, each block is checked for NaN/inf first, while it
/// is in cache (for samples that no [`Dataset`](crate::Dataset) checked).
/// Blocks of samples ([`InputTransform::block_rows`] each) are transformed
/// and multiplied in parallel; their partial sums are added to `sums` one
/// after another in block order, so the result is the same on any number of
/// threads, and adding a file chunk by chunk (chunks of whole blocks) gives
/// the bits of adding it at once.
pub(crate) fn add_class_sums(
    sums: &mut [f32],
    transform: &InputTransform,
    x: MatrixRef<'_>,
    targets: &[usize],
    n_classes: usize,
    check_finite: bool,
) -> Result<(), CoreError> {
    let f = x.cols();
    let block = InputTransform::block_rows(f);
    let identity = transform.is_identity();
    let partials: Vec<Vec<f32>> = x
        .as_slice()
        .par_chunks(block * f)
        .zip(targets.par_chunks(block))
        .enumerate()
        .map_init(
            || (Vec::new(), Vec::new()),
            |(scratch, buf), (k, (raw, t))| {
                if check_finite && !identity {
                    check_finite_rows(raw, f, k * block)?;
                }
                let a = transform.apply_block(raw, f, scratch, buf)?;
                let mut part = vec![0.0f32; n_classes * f];
                gemm::onehot_tn_unchecked(&mut part, t, a, f);
                // Untransformed, a NaN or infinity among the samples makes
                // its class's sum NaN or infinite, so finite sums prove
                // finite samples, checked on the block's small sums instead
                // of its samples (this fit is bound by memory: a second
                // look at every value costs a third of it). Only then are
                // the samples searched, for the error's position (finite
                // samples whose sum overflows pass, as they do unchecked).
                if check_finite && identity && !plan_activations::all_finite(&part) {
                    check_finite_rows(raw, f, k * block)?;
                }
                Ok(part)
            },
        )
        .collect::<Result<_, CoreError>>()?;
    for part in partials {
        for (s, p) in sums.iter_mut().zip(part) {
            *s += p;
        }
    }
    Ok(())
}

/// What [`scores`] returns per sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Output {
    /// `A(x) · Wᵀ`.
    Logits,
    /// The softmax of the logits.
    Probabilities,
}

/// `A(X) · Wᵀ` (or its row softmax) as a `n_samples × n_classes` matrix.
pub(crate) fn scores(
    transform: &InputTransform,
    x: MatrixRef<'_>,
    weights: &Matrix,
    output: Output,
) -> Result<Matrix, CoreError> {
    let f = x.cols();
    let c = weights.rows();
    let w = weights.as_slice();
    map_row_blocks(
        x,
        c,
        InputTransform::block_rows(f),
        || (Vec::new(), Vec::new(), Vec::new()),
        |(scratch, buf, by_class), raw, o| {
            let a = transform.apply_block(raw, f, scratch, buf)?;
            let rows = raw.len() / f;
            match output {
                Output::Logits => gemm::matmul_nt_unchecked(o, a, w, rows, f, c),
                Output::Probabilities => {
                    // Class-major for the softmax, whose per-sample loops
                    // then vectorise; transposed into `o` afterwards.
                    by_class.resize(c * rows, 0.0);
                    gemm::matmul_nt_unchecked(by_class, w, a, c, f, rows);
                    plan_activations::softmax_class_major(by_class, c);
                    gemm::transpose_unchecked(o, by_class, c, rows);
                }
            }
            Ok(())
        },
    )
}

/// Runs `block` on every block of `block_rows` samples of `x`, in parallel,
/// writing `out_cols` values per sample into the returned matrix. Rows are
/// independent, so the result does not depend on the number of threads.
/// Each block is checked for NaN/inf first, while it is in cache; `init`
/// makes the per-thread scratch state, reused across that thread's blocks.
pub(crate) fn map_row_blocks<S>(
    x: MatrixRef<'_>,
    out_cols: usize,
    block_rows: usize,
    init: impl Fn() -> S + Send + Sync,
    block: impl Fn(&mut S, &[f32], &mut [f32]) -> Result<(), CoreError> + Send + Sync,
) -> Result<Matrix, CoreError> {
    let f = x.cols();
    let mut out = Matrix::zeros(x.rows(), out_cols)?;
    out.as_mut_slice()
        .par_chunks_mut(block_rows * out_cols.max(1))
        .zip(x.as_slice().par_chunks(block_rows * f.max(1)))
        .enumerate()
        .try_for_each_init(init, |state, (k, (o, raw))| {
            check_finite_rows(raw, f, k * block_rows)?;
            block(state, raw, o)
        })?;
    Ok(out)
}
