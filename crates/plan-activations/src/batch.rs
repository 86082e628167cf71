//! Applying one activation to a row-major batch: the inner loops.

use multiversion::multiversion;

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
/// Shapes must have passed [`check`]. Compiled for each SIMD level and
/// chosen at run time: the formulas are the same, so are the bits.
#[multiversion(targets = "simd")]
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

    #[inline(always)]
    fn ranged<F: Fn(f32) -> f32, G: Fn(f32) -> f32>(self, fast: F, exact: G, limit: f32) {
        // The fast formula over everything, in one loop that vectorises,
        // with out-of-range elements left out; then libm on those (rare).
        let fits = |x: f32| x.abs() <= limit;
        if ADD {
            for (o, &x) in self.out.iter_mut().zip(self.input) {
                *o += if fits(x) { fast(x) } else { 0.0 };
            }
        } else {
            for (o, &x) in self.out.iter_mut().zip(self.input) {
                *o = if fits(x) { fast(x) } else { 0.0 };
            }
        }
        // Only chunks that hold such an element are visited: LLVM may
        // speculate the libm call for every element of a visited chunk.
        const CHUNK: usize = 256;
        for (out, input) in self.out.chunks_mut(CHUNK).zip(self.input.chunks(CHUNK)) {
            if input.iter().fold(false, |any, &x| any | !fits(x)) {
                for (o, &x) in out.iter_mut().zip(input) {
                    if !fits(x) {
                        *o += exact(x);
                    }
                }
            }
        }
    }

    #[inline(always)]
    fn sglu(self) {
        let rows = self.input.chunks_exact(self.n_features);
        for (row, out) in rows.zip(self.out.chunks_exact_mut(self.n_features)) {
            sglu_row::<ADD>(row, out);
        }
    }
}

/// `softmax(row)·row` for one sample, softmax shifted by the row's maximum.
#[inline(always)]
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
#[multiversion(targets = "simd")]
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

/// The softmax of every sample of class-major `values` (`values[c·n + i]`
/// is sample `i`'s score for class `c`, `n = values.len() / n_classes`),
/// in place, shifted by each sample's maximum. Every per-sample step is an
/// element-wise loop over samples, which vectorises where rows of a few
/// classes do not; the result has the bits of [`softmax_rows`] on the
/// transposed values.
///
/// ```
/// // Two samples, two classes: scores (1, 1) and (0, 0), class-major.
/// let mut z = [1.0f32, 0.0, 1.0, 0.0];
/// plan_activations::softmax_class_major(&mut z, 2);
/// assert_eq!(z, [0.5, 0.5, 0.5, 0.5]);
/// ```
#[multiversion(targets = "simd")]
pub fn softmax_class_major(values: &mut [f32], n_classes: usize) {
    const BLOCK: usize = 64;
    if n_classes == 0 {
        return;
    }
    let n = values.len() / n_classes;
    for start in (0..n).step_by(BLOCK) {
        let len = BLOCK.min(n - start);
        let span = |c: usize| c * n + start..c * n + start + len;
        let mut max = [f32::NEG_INFINITY; BLOCK];
        for c in 0..n_classes {
            for (m, &v) in max.iter_mut().zip(&values[span(c)]) {
                *m = m.max(v);
            }
        }
        let mut sum = [0.0f32; BLOCK];
        for c in 0..n_classes {
            for ((v, s), &m) in values[span(c)].iter_mut().zip(&mut sum).zip(&max) {
                *v = fastmath::exp(*v - m);
                *s += *v;
            }
        }
        sum.iter_mut().for_each(|s| *s = 1.0 / *s);
        for c in 0..n_classes {
            for (v, &inv) in values[span(c)].iter_mut().zip(&sum) {
                *v *= inv;
            }
        }
    }
}

/// Whether every value is finite (no NaN, no infinity), in the widest SIMD
/// the CPU has: a non-short-circuit AND over fixed chunks vectorises,
/// `Iterator::all` does not, and the first bad chunk ends the search.
///
/// ```
/// assert!(plan_activations::all_finite(&[0.0, -1e30, 7.0]));
/// assert!(!plan_activations::all_finite(&[0.0, f32::NAN]));
/// ```
#[multiversion(targets = "simd")]
pub fn all_finite(values: &[f32]) -> bool {
    values
        .chunks(1024)
        .all(|c| c.iter().fold(true, |ok, v| ok & v.is_finite()))
}

/// Index of the largest value of `row`, the first one on ties (as numpy's
/// `argmax`); 0 for an empty row. The one argmax of the workspace: class
/// scores (`f32`) and generations' fitness (`f64`) alike.
///
/// ```
/// assert_eq!(plan_activations::argmax(&[0.2f32, 0.7, 0.7]), 1);
/// assert_eq!(plan_activations::argmax(&[-3.0f64, -1.0, -1.0]), 1);
/// ```
pub fn argmax<T: PartialOrd>(row: &[T]) -> usize {
    (1..row.len()).fold(0, |best, i| if row[i] > row[best] { i } else { best })
}
