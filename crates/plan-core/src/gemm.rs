//! The products PLAN needs, on row-major slices: the dense ones through
//! faer, and the one-hot `Yᵀ·A` of the cumulative rule as row additions.
//!
//! Every faer call of the workspace goes through here, for one reason
//! beyond shapes: faer's AVX-512 kernels return with the upper halves of the
//! vector registers dirty. Until something clears them, every legacy-SSE
//! instruction that follows (our baseline-compiled activation loops,
//! softmax, the loss, libm's `ln`) pays an AVX→SSE transition penalty. We
//! measured ENE training on heart disease 3.7× slower because of it
//! (224 ms → 60 ms per run once cleared). So each product ends with
//! `vzeroupper`, the instruction made for this.

use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use multiversion::multiversion;

use crate::error::CoreError;

/// An error unless `len` is `expected` (or, with `at_least`, no less).
fn check_len(
    what: &'static str,
    len: usize,
    expected: Option<usize>,
    at_least: bool,
) -> Result<(), CoreError> {
    let expected = expected.ok_or(CoreError::InvalidParameter {
        name: what,
        reason: "the shape's size overflows".into(),
    })?;
    if len == expected || (at_least && len > expected) {
        Ok(())
    } else {
        Err(CoreError::ShapeMismatch {
            what,
            expected,
            found: len,
        })
    }
}

/// `dst = lhs · rhsᵀ`: `lhs` is m×k, `rhs` is n×k (both row-major, so
/// both are read by rows) and `dst` is m×n. For logits, `rhs` is the weight
/// matrix (classes × features). An error when a slice has not its shape's
/// length.
pub fn matmul_nt(
    dst: &mut [f32],
    lhs: &[f32],
    rhs: &[f32],
    m: usize,
    k: usize,
    n: usize,
) -> Result<(), CoreError> {
    check_len("matmul_nt dst (m × n)", dst.len(), m.checked_mul(n), false)?;
    check_len("matmul_nt lhs (m × k)", lhs.len(), m.checked_mul(k), false)?;
    check_len("matmul_nt rhs (n × k)", rhs.len(), n.checked_mul(k), false)?;
    matmul_nt_unchecked(dst, lhs, rhs, m, k, n);
    Ok(())
}

/// [`matmul_nt`] for callers of this crate that have checked the shapes.
pub(crate) fn matmul_nt_unchecked(
    dst: &mut [f32],
    lhs: &[f32],
    rhs: &[f32],
    m: usize,
    k: usize,
    n: usize,
) {
    matmul(
        MatMut::from_row_major_slice_mut(dst, m, n),
        Accum::Replace,
        MatRef::from_row_major_slice(lhs, m, k),
        MatRef::from_row_major_slice(rhs, n, k).transpose(),
        1.0f32,
        Par::Seq,
    );
    clear_upper_simd_state();
}

/// `dst = Yᵀ · a` for the one-hot `Y` of `targets`: each sample's row of
/// `a` (row-major, `f` values a row) added to the row of its class in
/// `dst` (classes × `f`). The cumulative rule's product, without forming
/// `Y`: a tenth of the flops of a dense product for ten classes, and no
/// faer call per block. Rows are added in sample order.
///
/// An error when `f` is 0, `dst` is not whole rows of `f`, a target is not
/// a row of `dst`, or `a` holds fewer than one row per target.
pub fn onehot_tn(dst: &mut [f32], targets: &[usize], a: &[f32], f: usize) -> Result<(), CoreError> {
    dst.fill(0.0);
    onehot_tn_add(dst, targets, a, f)
}

/// `dst += Yᵀ · a`: each row of `a` (row-major, `f` values a row) added to
/// the row of its class in `dst`, in row order; [`onehot_tn`] without the
/// zeroing, for sums gathered piece by piece. The same errors.
pub fn onehot_tn_add(
    dst: &mut [f32],
    targets: &[usize],
    a: &[f32],
    f: usize,
) -> Result<(), CoreError> {
    if f == 0 || !dst.len().is_multiple_of(f) {
        return Err(CoreError::InvalidParameter {
            name: "onehot_tn dst",
            reason: format!("{} values are not whole rows of {f} features", dst.len()),
        });
    }
    let classes = dst.len() / f;
    if let Some(&t) = targets.iter().find(|&&t| t >= classes) {
        return Err(CoreError::InvalidParameter {
            name: "onehot_tn targets",
            reason: format!("class {t} is not a row of dst, which has {classes}"),
        });
    }
    check_len(
        "onehot_tn a (a row per target)",
        a.len(),
        targets.len().checked_mul(f),
        true,
    )?;
    onehot_tn_add_unchecked(dst, targets, a, f);
    Ok(())
}

/// [`onehot_tn`] for callers of this crate that have checked the shapes.
pub(crate) fn onehot_tn_unchecked(dst: &mut [f32], targets: &[usize], a: &[f32], f: usize) {
    dst.fill(0.0);
    onehot_tn_add_unchecked(dst, targets, a, f);
}

#[multiversion(targets = "simd")]
fn onehot_tn_add_unchecked(dst: &mut [f32], targets: &[usize], a: &[f32], f: usize) {
    for (row, &t) in a.chunks_exact(f).zip(targets) {
        dst[t * f..(t + 1) * f]
            .iter_mut()
            .zip(row)
            .for_each(|(d, v)| *d += v);
    }
}

/// `dst = srcᵀ`: `src` row-major `rows × cols` into `dst` row-major
/// `cols × rows`, in the widest SIMD the CPU has: writes are contiguous,
/// reads strided (callers pass blocks that sit in L1 cache). An error when
/// a slice is shorter than `rows × cols`.
pub fn transpose(dst: &mut [f32], src: &[f32], rows: usize, cols: usize) -> Result<(), CoreError> {
    let len = rows.checked_mul(cols);
    check_len("transpose dst", dst.len(), len, true)?;
    check_len("transpose src", src.len(), len, true)?;
    transpose_unchecked(dst, src, rows, cols);
    Ok(())
}

/// [`transpose`] for callers of this crate that have checked the shapes.
#[multiversion(targets = "simd")]
pub(crate) fn transpose_unchecked(dst: &mut [f32], src: &[f32], rows: usize, cols: usize) {
    for (j, out) in dst.chunks_exact_mut(rows.max(1)).take(cols).enumerate() {
        for (i, v) in out.iter_mut().enumerate() {
            *v = src[i * cols + j];
        }
    }
}

/// Clears the upper halves of the vector registers where the CPU has AVX.
#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
fn clear_upper_simd_state() {
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: `vzeroupper` needs AVX, which was just detected; it only
        // zeroes bits 128 and up of the vector registers, which no live
        // value of this (baseline-compiled) function uses.
        unsafe { std::arch::x86_64::_mm256_zeroupper() }
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn clear_upper_simd_state() {}
