//! The panel layout, and the logits product on it that ENE training runs
//! for every genome of every generation.
//!
//! A panel holds [`PANEL`] consecutive samples feature by feature: value
//! `(i, j)` of a `rows × f` matrix sits at
//! `(i / PANEL)·PANEL·f + j·PANEL + i % PANEL`, and the last panel is padded
//! with zeros. It is the layout a product kernel reads its samples in, so
//! data kept in it (ENE's transform cache) is multiplied without first
//! being packed: faer packs a row-major `A` on every call, which was 13–16 %
//! of a training run. Element-wise work (the activations, weighted sums of
//! transforms) is unchanged by the layout.
//!
//! The unit tests below check the layout, and each logit against a plain
//! chain of fused multiply-adds.

use multiversion::multiversion;
use plan_core::{CoreError, gemm};

/// Samples per panel: two vectors of sixteen `f32` (AVX-512), or four of
/// eight (AVX2).
pub(crate) const PANEL: usize = 32;

/// Classes a kernel tile computes at once: each class holds a panel's 32
/// accumulators (2 AVX-512 registers), so 5 classes use 10 of them.
const MAX_TILE: usize = 5;

/// Values a paneled `rows × f` matrix occupies (padding included).
pub(crate) fn len(rows: usize, f: usize) -> usize {
    rows.div_ceil(PANEL) * PANEL * f
}

/// Where value `(i, j)` of a paneled matrix of `f` features sits.
#[inline]
pub(crate) fn index(i: usize, j: usize, f: usize) -> usize {
    (i / PANEL) * PANEL * f + j * PANEL + i % PANEL
}

/// Writes row-major `src` (`f` values a row) into `dst` in panel layout,
/// padding with zeros.
pub(crate) fn to_panels(src: &[f32], f: usize, dst: &mut Vec<f32>) {
    let rows = src.len().checked_div(f).unwrap_or(0);
    dst.clear();
    dst.resize(len(rows, f), 0.0);
    // Panel by panel: the writes are contiguous, the reads within a panel's
    // 32 rows.
    for (panel, block) in dst
        .chunks_exact_mut(PANEL * f.max(1))
        .zip(src.chunks(PANEL * f.max(1)))
    {
        for (l, row) in block.chunks_exact(f).enumerate() {
            for (j, &v) in row.iter().enumerate() {
                panel[j * PANEL + l] = v;
            }
        }
    }
}

/// `dst = Yᵀ · A` for the one-hot `Y` of `targets` and `a` a paneled
/// matrix of `f` features (its first `targets.len()` samples): each
/// sample's values added to the row of its class in `dst` (classes × `f`),
/// in sample order, so the bits are those of
/// [`gemm::onehot_tn`] on the row-major matrix.
///
/// Panics only if a target is not a row of `dst`, which callers inside
/// this workspace check beforehand.
pub(crate) fn onehot_tn_panels(
    dst: &mut [f32],
    targets: &[usize],
    a: &[f32],
    f: usize,
) -> Result<(), CoreError> {
    dst.fill(0.0);
    // Each panel back to rows first, so that a sample's row is added to its
    // class's with contiguous (vectorised) loads; adding straight from the
    // panel's columns scattered dependent stores and was 3× slower.
    let mut rows = vec![0.0f32; PANEL * f];
    for (panel, t) in a.chunks_exact(PANEL * f.max(1)).zip(targets.chunks(PANEL)) {
        for (j, column) in panel.chunks_exact(PANEL).enumerate() {
            for (l, &v) in column.iter().enumerate() {
                rows[l * f + j] = v;
            }
        }
        gemm::onehot_tn_add(dst, t, &rows, f)?;
    }
    Ok(())
}

/// `dst = W · Aᵀ`, class-major (`dst[c·m + i]` is sample `i`'s logit for
/// class `c`), for `wt` the weights transposed (`f × c`, a feature's `c`
/// weights together; see [`gemm::transpose`]) and
/// `a` the first `m` samples of a paneled matrix of `f` features.
///
/// Each logit is `Σⱼ w[c][j]·a[i][j]` as a chain of fused multiply-adds in
/// feature order, starting from 0: the same bits on every CPU (tested
/// against that chain written plainly). Compiled for each SIMD level; where
/// the CPU has no FMA instruction `mul_add` is computed in software (the
/// same bits, slowly).
///
/// Panics only if the slices are shorter than the stated shapes, which
/// callers inside this workspace check beforehand.
#[multiversion(targets = "simd")]
pub(crate) fn logits_class_major(
    dst: &mut [f32],
    wt: &[f32],
    a: &[f32],
    m: usize,
    f: usize,
    c: usize,
) {
    if f == 0 {
        dst[..c * m].fill(0.0);
        return;
    }
    let mut tile = [0.0f32; MAX_TILE * PANEL];
    for (p, panel) in a
        .chunks_exact(PANEL * f)
        .take(m.div_ceil(PANEL))
        .enumerate()
    {
        let (i0, len) = (p * PANEL, PANEL.min(m - p * PANEL));
        let mut c0 = 0;
        while c0 < c {
            let classes = Classes { wt, c, c0 };
            let n = match c - c0 {
                1 => panel_tile::<1>(&mut tile, classes, panel),
                2 => panel_tile::<2>(&mut tile, classes, panel),
                3 => panel_tile::<3>(&mut tile, classes, panel),
                4 => panel_tile::<4>(&mut tile, classes, panel),
                _ => panel_tile::<MAX_TILE>(&mut tile, classes, panel),
            };
            for (k, t) in tile.chunks_exact(PANEL).take(n).enumerate() {
                let row = (c0 + k) * m + i0;
                dst[row..row + len].copy_from_slice(&t[..len]);
            }
            c0 += n;
        }
    }
}

/// The classes `c0..` of transposed weights `wt` (`c` a feature).
#[derive(Clone, Copy)]
struct Classes<'a> {
    wt: &'a [f32],
    c: usize,
    c0: usize,
}

/// The logits of one panel for `T` classes into `tile` (class-major,
/// [`PANEL`] values a class); returns `T`. A feature's panel values are
/// loaded once and used for every class, and its `T` weights are adjacent,
/// so each is broadcast straight from memory.
#[inline(always)]
fn panel_tile<const T: usize>(tile: &mut [f32], w: Classes<'_>, panel: &[f32]) -> usize {
    let mut acc = [[0.0f32; PANEL]; T];
    for (column, wj) in panel.chunks_exact(PANEL).zip(w.wt.chunks_exact(w.c)) {
        for (sums, &wk) in acc.iter_mut().zip(&wj[w.c0..w.c0 + T]) {
            for (s, &x) in sums.iter_mut().zip(column) {
                *s = wk.mul_add(x, *s);
            }
        }
    }
    for (t, sums) in tile.chunks_exact_mut(PANEL).zip(&acc) {
        t.copy_from_slice(sums);
    }
    T
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic values in [-1, 1).
    fn values(n: usize, seed: u64) -> Vec<f32> {
        let mut s = seed | 1;
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s % 20_000) as f32 / 10_000.0 - 1.0
            })
            .collect()
    }

    /// The logits as the kernel defines them: per class and sample, a
    /// chain of fused multiply-adds in feature order from 0.
    fn fma_chain(w: &[f32], a: &[f32], m: usize, f: usize, c: usize) -> Vec<f32> {
        (0..c)
            .flat_map(|k| {
                (0..m).map(move |i| {
                    (0..f).fold(0.0f32, |acc, j| w[k * f + j].mul_add(a[i * f + j], acc))
                })
            })
            .collect()
    }

    #[test]
    fn logits_are_the_fma_chain_and_close_to_the_exact_product() {
        for (m, f, c) in [
            (1, 1, 1),
            (31, 3, 2),
            (33, 13, 2),
            (216, 13, 2),
            (100, 64, 10),
            (70, 7, 11),
        ] {
            let (a, w) = (values(m * f, 3), values(c * f, 5));
            let mut p = Vec::new();
            to_panels(&a, f, &mut p);
            let mut wt = vec![0.0; c * f];
            gemm::transpose(&mut wt, &w, c, f).unwrap();
            let mut got = vec![f32::NAN; c * m];
            logits_class_major(&mut got, &wt, &p, m, f, c);
            assert_eq!(got, fma_chain(&w, &a, m, f, c), "m={m} f={f} c={c}");
            for k in 0..c {
                for i in 0..m {
                    let exact: f64 = (0..f)
                        .map(|j| f64::from(w[k * f + j]) * f64::from(a[i * f + j]))
                        .sum();
                    let tol = 1e-6 * (f as f64).max(1.0);
                    assert!((f64::from(got[k * m + i]) - exact).abs() <= tol);
                }
            }
        }
    }

    #[test]
    fn panels_put_each_value_at_its_index_and_pad_with_zeros() {
        let (rows, f) = (37, 3);
        let x = values(rows * f, 9);
        let mut p = vec![7.0; 5];
        to_panels(&x, f, &mut p);
        assert_eq!(p.len(), 2 * PANEL * f);
        for i in 0..rows {
            for j in 0..f {
                assert_eq!(p[index(i, j, f)], x[i * f + j]);
            }
        }
        let padding = (rows..2 * PANEL).flat_map(|i| (0..f).map(move |j| index(i, j, f)));
        assert!(padding.map(|k| p[k]).all(|v| v == 0.0));
    }

    #[test]
    fn class_sums_have_the_bits_of_the_row_major_ones() {
        let (rows, f, c) = (75, 6, 3);
        let x = values(rows * f, 11);
        let targets: Vec<usize> = (0..rows).map(|i| (i * 7) % c).collect();
        let mut p = Vec::new();
        to_panels(&x, f, &mut p);
        let (mut got, mut want) = (vec![1.0f32; c * f], vec![0.0f32; c * f]);
        onehot_tn_panels(&mut got, &targets, &p, f).unwrap();
        gemm::onehot_tn(&mut want, &targets, &x, f).unwrap();
        assert_eq!(got, want);
    }

    #[test]
    fn no_features_give_zero_logits() {
        let mut z = vec![1.0f32; 6];
        logits_class_major(&mut z, &[], &[], 3, 0, 2);
        assert_eq!(z, [0.0; 6]);
        let mut p = vec![1.0];
        to_panels(&[], 0, &mut p);
        assert!(p.is_empty());
    }
}
