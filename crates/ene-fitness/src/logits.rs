//! Accuracy and cross-entropy straight from logits, the inner loop of ENE
//! training: every genome of every generation is scored here. The loss is
//! [`categorical_crossentropy`](crate::categorical_crossentropy), computed
//! without forming probabilities.
//!
//! The logits are class-major (all samples' scores for class 0, then for
//! class 1, …), the layout a product `W·Aᵀ` writes. Every per-sample
//! quantity (the maximum, the first argmax, the sum of exponentials) is
//! then an element-wise loop over contiguous samples, which vectorises;
//! row-major rows of ten or two classes do not.

use multiversion::multiversion;

use plan_activations::fastmath::{exp, ln_at_least_one};

use crate::error::FitnessError;
use crate::metrics::PROBA_CLIP;
use crate::scores::{check_finite, check_targets};

/// Samples per block: the block's per-sample arrays live on the stack.
const BLOCK: usize = 64;

/// Correct predictions and summed categorical cross-entropy of class-major
/// `logits` against class `targets`, straight from the logits.
///
/// `logits[c·n + i]` is sample `i`'s score for class `c`, with `n =
/// targets.len()` and `n_classes = logits.len() / n`. Each sample's loss
/// is `−ln softmax(z)ₜ = ln Σⱼ e^(zⱼ − m) − (zₜ − m)`, with `m` its
/// maximum, clipped as `−ln p` of `p` clipped to [`PROBA_CLIP`],
/// 1 − `PROBA_CLIP`] would be. A prediction is the sample's first maximum
/// (numpy's `argmax`).
///
/// An error names what cannot be scored: no samples or no classes
/// ([`FitnessError::Empty`]), logits that are not whole samples
/// ([`FitnessError::ShapeMismatch`]), a target out of range
/// ([`FitnessError::ClassOutOfRange`]) or a logit that is not finite
/// ([`FitnessError::NonFinite`]; ENE scores such a genome as the worst).
///
/// ```
/// // Two samples, two classes (class-major): the first sample scores
/// // (1, 0) and is right with p = e/(e + 1); the second scores (0, 0).
/// let z = [1.0f32, 0.0, /* class 1: */ 0.0, 0.0];
/// let (hits, loss) = ene_fitness::crossentropy_from_logits(&z, 2, &[0, 1])?;
/// assert_eq!(hits, 1);
/// let want = (1.0 + (-1.0f64).exp()).ln() + 2f64.ln();
/// assert!((loss - want).abs() < 1e-6);
/// # Ok::<(), ene_fitness::FitnessError>(())
/// ```
#[multiversion(targets = "simd")]
pub fn crossentropy_from_logits(
    logits: &[f32],
    n_classes: usize,
    targets: &[usize],
) -> Result<(usize, f64), FitnessError> {
    let n = targets.len();
    if n_classes == 0 || n == 0 {
        return Err(FitnessError::Empty);
    }
    if logits.len() != n * n_classes {
        return Err(FitnessError::ShapeMismatch {
            what: "logits",
            expected: n * n_classes,
            found: logits.len(),
        });
    }
    check_targets(targets, n_classes)?;
    check_finite("logits", logits)?;
    let lo = -(1.0f64 - PROBA_CLIP).ln();
    let hi = -PROBA_CLIP.ln();
    let (mut hits, mut loss) = (0usize, 0.0f64);
    let mut terms = [0.0f32; BLOCK];
    for (b, t) in targets.chunks(BLOCK).enumerate() {
        let block = Block {
            logits,
            n,
            start: b * BLOCK,
            targets: t,
        };
        let terms = &mut terms[..t.len()];
        hits += if n_classes == 2 {
            block.binary(terms)
        } else {
            block.general(n_classes, terms)
        };
        loss += terms
            .iter()
            .map(|&l| f64::from(l).clamp(lo, hi))
            .sum::<f64>();
    }
    Ok((hits, loss))
}

/// Up to [`BLOCK`] consecutive samples of class-major logits.
struct Block<'a> {
    logits: &'a [f32],
    n: usize,
    start: usize,
    targets: &'a [usize],
}

impl Block<'_> {
    /// The block's scores for class `c`.
    #[inline(always)]
    fn class(&self, c: usize) -> &[f32] {
        let from = c * self.n + self.start;
        &self.logits[from..from + self.targets.len()]
    }

    /// Any number of classes: writes each sample's unclipped loss to
    /// `terms` and returns the correct predictions.
    #[inline(always)]
    fn general(&self, n_classes: usize, terms: &mut [f32]) -> usize {
        let len = self.targets.len();
        let mut max = [0.0f32; BLOCK];
        let mut best = [0u32; BLOCK];
        let (max, best) = (&mut max[..len], &mut best[..len]);
        max.copy_from_slice(self.class(0));
        for c in 1..n_classes {
            for ((m, b), &v) in max.iter_mut().zip(best.iter_mut()).zip(self.class(c)) {
                // Strictly greater: the first maximum wins, as in `argmax`.
                // A mask, not a branch, so that the loop vectorises.
                let above = u32::from(v > *m).wrapping_neg();
                *b = (*b & !above) | (c as u32 & above);
                *m = m.max(v);
            }
        }
        let mut sums = [0.0f32; BLOCK];
        let sums = &mut sums[..len];
        for c in 0..n_classes {
            for ((s, &v), &m) in sums.iter_mut().zip(self.class(c)).zip(&*max) {
                *s += exp(v - m);
            }
        }
        // The targets' scores picked class by class with masks, not
        // gathered sample by sample, so that these loops vectorise too.
        let mut target = [0u32; BLOCK];
        let target = &mut target[..len];
        for (d, &t) in target.iter_mut().zip(self.targets) {
            *d = t as u32; // below `n_classes`, checked by the caller
        }
        let mut picked = [0.0f32; BLOCK];
        let picked = &mut picked[..len];
        for c in 0..n_classes {
            for ((p, &v), &t) in picked.iter_mut().zip(self.class(c)).zip(&*target) {
                let here = u32::from(t == c as u32).wrapping_neg();
                *p = f32::from_bits((p.to_bits() & !here) | (v.to_bits() & here));
            }
        }
        let hits = best
            .iter()
            .zip(&*target)
            .map(|(b, t)| u32::from(b == t))
            .sum::<u32>() as usize;
        // The target's margin below the maximum, kept in `max`.
        for (m, &p) in max.iter_mut().zip(&*picked) {
            *m = p - *m;
        }
        // Each sum is at least 1 (the maximum's own term): ln is safe.
        for ((l, &s), &margin) in terms.iter_mut().zip(&*sums).zip(&*max) {
            *l = ln_at_least_one(s) - margin;
        }
        hits
    }

    /// Two classes, with `d = z_other − z_target`: `−ln p = max(d, 0) +
    /// ln(1 + e^−|d|)`, and the prediction is right when `d < 0` (or `d =
    /// 0` and the target is class 0, the first maximum).
    #[inline(always)]
    fn binary(&self, terms: &mut [f32]) -> usize {
        let mut d = [0.0f32; BLOCK];
        let d = &mut d[..self.targets.len()];
        let mut hits = 0;
        for (((d, &z0), &z1), &t) in d
            .iter_mut()
            .zip(self.class(0))
            .zip(self.class(1))
            .zip(self.targets)
        {
            *d = if t == 0 { z1 - z0 } else { z0 - z1 };
            hits += usize::from(*d < 0.0 || (*d == 0.0 && t == 0));
        }
        for (l, &d) in terms.iter_mut().zip(&*d) {
            *l = d.max(0.0) + ln_at_least_one(1.0 + exp(-d.abs()));
        }
        hits
    }
}
