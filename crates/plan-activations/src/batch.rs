//! Applying one activation to a row-major batch: the inner loops.

use crate::activation::{Activation, Kernel};
use crate::error::ActivationError;
use crate::fastmath;

/// Checks that `input` is whole rows of `n_features` and `out` matches it.
pub(crate) fn check(input: &[f32], n_features: usize, out: &[f32]) -> Result<(), ActivationError> {
    if n_features == 0 || !input.len().is_multiple_of(n_features) {
        return Err(ActivationError::RaggedBatch {
            len: input.len(),
            n_features,
        });
    }
    if input.len() != out.len() {
        return Err(ActivationError::OutputLength {
            input: input.len(),
            output: out.len(),
        });
    }
    Ok(())
}

/// [`check`], then [`apply_unchecked`].
pub(crate) fn apply_checked<const ADD: bool>(
    act: Activation,
    input: &[f32],
    n_features: usize,
    out: &mut [f32],
) -> Result<(), ActivationError> {
    check(input, n_features, out)?;
    apply_unchecked::<ADD>(act, input, n_features, out);
    Ok(())
}

/// Writes (`ADD = false`) or adds (`ADD = true`) `act(input)` into `out`.
/// Shapes must have passed [`check`].
pub(crate) fn apply_unchecked<const ADD: bool>(
    act: Activation,
    input: &[f32],
    n_features: usize,
    out: &mut [f32],
) {
    act.dispatch(Slices::<ADD> {
        input,
        n_features,
        out,
    });
}

struct Slices<'a, const ADD: bool> {
    input: &'a [f32],
    n_features: usize,
    out: &'a mut [f32],
}

impl<const ADD: bool> Kernel for Slices<'_, ADD> {
    type Output = ();

    #[inline(always)]
    fn elementwise<F: Fn(f32) -> f32>(self, f: F) {
        // One branch-free loop per formula: the compiler vectorises those
        // whose formula is branch-free and call-free.
        if ADD {
            for (o, &x) in self.out.iter_mut().zip(self.input) {
                *o += f(x);
            }
        } else {
            for (o, &x) in self.out.iter_mut().zip(self.input) {
                *o = f(x);
            }
        }
    }

    fn sglu(self) {
        let rows = self.input.chunks_exact(self.n_features);
        for (row, out) in rows.zip(self.out.chunks_exact_mut(self.n_features)) {
            sglu_row::<ADD>(row, out);
        }
    }
}

/// `softmax(row)·row` for one sample, softmax shifted by the row's maximum.
fn sglu_row<const ADD: bool>(row: &[f32], out: &mut [f32]) {
    let max = row.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let sum: f32 = row.iter().map(|&x| fastmath::exp(x - max)).sum();
    let inv = 1.0 / sum;
    for (o, &x) in out.iter_mut().zip(row) {
        let v = fastmath::exp(x - max) * inv * x;
        if ADD { *o += v } else { *o = v }
    }
}

/// Replaces every row of `values` (row-major, `row_len` values per row) by
/// its softmax, shifted by the row's maximum so no value overflows.
///
/// The exponentials run over the whole buffer in one branch-free loop, which
/// vectorises even when rows are short (a handful of classes).
///
/// ```
/// let mut rows = [1.0f32, 1.0, 0.0, 0.0];
/// plan_activations::softmax_rows(&mut rows, 2);
/// assert_eq!(rows, [0.5, 0.5, 0.5, 0.5]);
/// ```
pub fn softmax_rows(values: &mut [f32], row_len: usize) {
    if row_len == 0 {
        return;
    }
    for row in values.chunks_mut(row_len) {
        let max = row.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        row.iter_mut().for_each(|v| *v -= max);
    }
    values.iter_mut().for_each(|v| *v = fastmath::exp(*v));
    for row in values.chunks_mut(row_len) {
        let inv = 1.0 / row.iter().sum::<f32>();
        row.iter_mut().for_each(|v| *v *= inv);
    }
}

/// Index of the largest value of `row`, the first one on ties (as numpy's
/// `argmax`); 0 for an empty row.
///
/// ```
/// assert_eq!(plan_activations::argmax(&[0.2, 0.7, 0.7]), 1);
/// ```
pub fn argmax(row: &[f32]) -> usize {
    (1..row.len()).fold(0, |best, i| if row[i] > row[best] { i } else { best })
}

/// Correct predictions and summed categorical cross-entropy of row-major
/// `logits` (rows of `row_len` class scores) against class `targets`,
/// straight from the logits: `−ln softmax(z)ₜ = ln Σⱼ e^(zⱼ − m) − (zₜ − m)`
/// with `m` the row's maximum, each term clipped as `−ln p` of `p` clipped
/// to [1e−7, 1 − 1e−7] would be. A prediction is the row's first maximum.
///
/// No probabilities are formed: `logits` is overwritten with scratch
/// values. `None` if there are no rows, a logit is not finite or a target
/// is out of range.
///
/// ```
/// // Two samples, two classes: the first is right with p = e/(e + 1).
/// let mut z = [1.0f32, 0.0, 0.0, 0.0];
/// let (hits, loss) = plan_activations::crossentropy_from_logits(&mut z, 2, &[0, 1]).unwrap();
/// assert_eq!(hits, 1);
/// let want = (1.0 + (-1.0f64).exp()).ln() + 2f64.ln();
/// assert!((loss - want).abs() < 1e-6);
/// ```
pub fn crossentropy_from_logits(
    logits: &mut [f32],
    row_len: usize,
    targets: &[usize],
) -> Option<(usize, f64)> {
    // Rows per chunk: the chunk's sums and target terms live on the stack,
    // so the `exp` and `ln` loops run over contiguous arrays and vectorise.
    const ROWS: usize = 64;
    let lo = -(1.0f64 - 1e-7).ln();
    let hi = -(1e-7f64).ln();
    if row_len == 0
        || targets.is_empty()
        || logits.len() != targets.len() * row_len
        || !logits.iter().all(|v| v.is_finite())
        || targets.iter().any(|&t| t >= row_len)
    {
        return None;
    }
    if row_len == 2 {
        return Some(binary_crossentropy_from_logits(logits, targets, lo, hi));
    }
    let (mut hits, mut loss) = (0usize, 0.0f64);
    for (chunk, t) in logits.chunks_mut(ROWS * row_len).zip(targets.chunks(ROWS)) {
        let mut target_term = [0.0f32; ROWS];
        let mut sums = [1.0f32; ROWS];
        for ((row, &t), tt) in chunk.chunks_exact_mut(row_len).zip(t).zip(&mut target_term) {
            let best = argmax(row);
            hits += usize::from(best == t);
            let max = row[best];
            *tt = row[t] - max;
            row.iter_mut().for_each(|v| *v -= max);
        }
        chunk.iter_mut().for_each(|v| *v = fastmath::exp(*v));
        for (row, s) in chunk.chunks_exact(row_len).zip(&mut sums) {
            *s = row.iter().sum();
        }
        // Each sum is at least 1 (the maximum's own term): ln is safe.
        sums.iter_mut().for_each(|s| *s = fastmath::ln(*s));
        loss += sums
            .iter()
            .zip(&target_term)
            .take(t.len())
            .map(|(&l, &tt)| f64::from(l - tt).clamp(lo, hi))
            .sum::<f64>();
    }
    Some((hits, loss))
}

/// [`crossentropy_from_logits`] for two classes, without per-row loops:
/// with `d = z_other − z_target`, `−ln p = max(d, 0) + ln(1 + e^−|d|)`, and
/// the prediction is right when `d < 0` (or `d = 0` and the target is class
/// 0, the first maximum).
fn binary_crossentropy_from_logits(
    logits: &[f32],
    targets: &[usize],
    lo: f64,
    hi: f64,
) -> (usize, f64) {
    const ROWS: usize = 64;
    let (mut hits, mut loss) = (0usize, 0.0f64);
    for (z, t) in logits.chunks(2 * ROWS).zip(targets.chunks(ROWS)) {
        let mut d = [0.0f32; ROWS];
        for ((d, z), &t) in d.iter_mut().zip(z.chunks_exact(2)).zip(t) {
            *d = if t == 0 { z[1] - z[0] } else { z[0] - z[1] };
            hits += usize::from(*d < 0.0 || (*d == 0.0 && t == 0));
        }
        let mut l = [0.0f32; ROWS];
        for (l, &d) in l.iter_mut().zip(&d) {
            *l = d.max(0.0) + fastmath::ln(1.0 + fastmath::exp(-d.abs()));
        }
        loss += l
            .iter()
            .take(t.len())
            .map(|&l| f64::from(l).clamp(lo, hi))
            .sum::<f64>();
    }
    (hits, loss)
}
