//! Eugenic crossover: a two-point matrix block from the undominant parent,
//! sized by its fitness, and activations taken from it.

use std::ops::Range;

use plan_core::Matrix;
use rand::Rng;

use crate::error::EvolveError;
use crate::genome::{ActivationGenes, Genome};
use crate::params::EvolverParams;
use crate::random;
use crate::selection::first_parent_dominates;

/// Redraws of an oversized block before it is shrunk to fit.
const MAX_REDRAWS: usize = 32;

/// A half-open block of a matrix: `rows × cols`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Block {
    /// Rows `r0..r1`.
    pub rows: Range<usize>,
    /// Columns `c0..c1`.
    pub cols: Range<usize>,
}

impl Block {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.rows.len() * self.cols.len()
    }

    /// Whether the block holds nothing.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether element (r, c) lies in the block.
    pub fn contains(&self, r: usize, c: usize) -> bool {
        self.rows.contains(&r) && self.cols.contains(&c)
    }
}

/// Draws the block a `rows × cols` matrix takes from the undominant parent
/// whose block scale is `f_u` (its normalised fitness, or that relative to
/// the best: [`BlockScale`](crate::BlockScale)).
///
/// Cut points `r0 ∈ [0,R)`, `r1 ∈ (r0,R]` (and likewise columns); with
/// probability `fitness_bias` they are scaled by `f_u` (`⌊r0·f_u⌋`,
/// `⌈r1·f_u⌉`), so a weak parent passes on a small block and a parent of
/// fitness 0 nothing. The block never holds more than `⌊R·C/2⌋` elements:
/// an oversized draw is redrawn a few times, then shrunk. A 1×1 matrix
/// takes no block.
///
/// With [`Deviations::scaled_blocks`](crate::Deviations) off the cut points
/// are never scaled; with `bounded_blocks` off a draw is accepted by the
/// reference's test, `(r1 − 2·r0 − 1) + (c1 − 2·c0 − 1) ≤ ⌊R·C/2⌋`, and
/// after the redraws the block is empty; with `full_range_cuts` off both
/// cut points are drawn from `[0,R)` until `r1 > r0`, as the reference
/// does, so the last row and column stay out of every block (a side of
/// length 1 still gives its one row or column).
pub fn crossover_block(
    rng: &mut impl Rng,
    rows: usize,
    cols: usize,
    f_u: f64,
    params: &EvolverParams,
) -> Block {
    let max = rows * cols / 2;
    let empty = Block {
        rows: 0..0,
        cols: 0..0,
    };
    if max == 0 {
        return empty;
    }
    let f_u = f_u.clamp(0.0, 1.0);
    let d = params.deviations;
    let fits = |b: &Block| {
        if d.bounded_blocks {
            b.len() <= max
        } else {
            let side = |r: &Range<usize>| r.end as i64 - 2 * r.start as i64 - 1;
            side(&b.rows) + side(&b.cols) <= max as i64
        }
    };
    let full = d.full_range_cuts;
    let mut block = empty.clone();
    for _ in 0..MAX_REDRAWS {
        let scale = random::chance(rng, params.fitness_bias) && d.scaled_blocks;
        let r = cut(rng, rows, full, scale.then_some(f_u));
        let c = cut(rng, cols, full, scale.then_some(f_u));
        block = Block { rows: r, cols: c };
        if fits(&block) {
            return block;
        }
    }
    if !d.bounded_blocks {
        return empty;
    }
    // Still too large after the redraws: shrink rows, then columns.
    while block.len() > max && block.rows.len() > 1 {
        block.rows.end -= 1;
    }
    while block.len() > max {
        block.cols.end -= 1;
    }
    block
}

/// Cut points `lo ∈ [0,n)`, `hi ∈ (lo,n]` (`full`), or both from `[0,n)`
/// until `hi > lo` (the reference's; `0..1` when `n` is 1), scaled by
/// `f_u` when given.
fn cut(rng: &mut impl Rng, n: usize, full: bool, f_u: Option<f64>) -> Range<usize> {
    let (lo, hi) = if full || n == 1 {
        let lo = random::index(rng, n);
        (lo, lo + 1 + random::index(rng, n - lo))
    } else {
        // Accepts with probability (n − 1) / 2n ≥ 1/4.
        loop {
            let (lo, hi) = (random::index(rng, n), random::index(rng, n));
            if hi > lo {
                break (lo, hi);
            }
        }
    };
    match f_u {
        Some(f) => {
            let lo = (lo as f64 * f).floor() as usize;
            let hi = ((hi as f64 * f).ceil() as usize).min(n);
            lo..hi.max(lo)
        }
        None => lo..hi,
    }
}

/// `dominant` with `block` copied from `undominant`; an error when the two
/// differ in shape or the block does not lie inside them.
pub fn tpm_crossover(
    dominant: &Matrix,
    undominant: &Matrix,
    block: &Block,
) -> Result<Matrix, EvolveError> {
    let (rows, cols) = (dominant.rows(), dominant.cols());
    if (undominant.rows(), undominant.cols()) != (rows, cols) {
        return Err(EvolveError::ShapeMismatch {
            index: 1,
            what: format!(
                "the undominant matrix is {}×{}, the dominant {rows}×{cols}",
                undominant.rows(),
                undominant.cols()
            ),
        });
    }
    let inside = |r: &std::ops::Range<usize>, n: usize| r.start <= r.end && r.end <= n;
    if !inside(&block.rows, rows) || !inside(&block.cols, cols) {
        return Err(EvolveError::InvalidParameter {
            name: "block",
            reason: format!(
                "rows {:?} × columns {:?} are not inside a {rows}×{cols} matrix",
                block.rows, block.cols
            ),
        });
    }
    let mut child = dominant.clone();
    let src = undominant.as_slice();
    let dst = child.as_mut_slice();
    for r in block.rows.clone() {
        let span = r * cols + block.cols.start..r * cols + block.cols.end;
        dst[span.clone()].copy_from_slice(&src[span]);
    }
    Ok(child)
}

/// Two parents and the normalised fitness crossover weighs them by, named
/// (three adjacent numbers in a call would be too easy to swap).
#[derive(Debug, Clone, Copy)]
pub struct Parents<'a, G> {
    /// The first parent.
    pub first: &'a G,
    /// The second parent.
    pub second: &'a G,
    /// The first parent's normalised fitness.
    pub nf_first: f64,
    /// The second parent's.
    pub nf_second: f64,
    /// The generation's best genome's (what
    /// [`BlockScale::RelativeToBest`](crate::BlockScale) measures against;
    /// 1 outside a generation).
    pub nf_best: f64,
}

/// Eugenic crossover of two parents of the same shape (an error
/// otherwise).
///
/// The dominant parent (the first with probability `1 − bad_selection_prob`)
/// gives the child its chromosomes; every weight matrix then takes a block
/// from the undominant parent ([`crossover_block`]), unless `weight_evolve`
/// is off; and activations of the undominant parent are appended (with
/// probability `activation_selection_add_prob`, where genes may grow) or
/// written over random positions (`activation_selection_change_prob`),
/// `max(1, ⌈len / (threshold / f_u)⌉)` of them.
pub fn crossover<G: Genome>(
    parents: Parents<'_, G>,
    params: &EvolverParams,
    rng: &mut impl Rng,
) -> Result<G, EvolveError> {
    let Parents {
        first,
        second,
        nf_first,
        nf_second,
        nf_best,
    } = parents;
    if let Some(what) = first.chromosomes().shape_difference(second.chromosomes()) {
        return Err(EvolveError::ShapeMismatch { index: 1, what });
    }
    let (dominant, undominant, f_u) = if first_parent_dominates(rng, params.bad_selection_prob) {
        (first, second, nf_second)
    } else {
        (second, first, nf_first)
    };
    let mut child = dominant.clone();
    let und = undominant.chromosomes();
    if params.weight_evolve {
        let scale = params.block_scale.factor(f_u, nf_best);
        let chromosomes = child.chromosomes_mut();
        for (m, u) in chromosomes.matrices_mut().iter_mut().zip(und.matrices()) {
            let block = crossover_block(rng, m.rows(), m.cols(), scale, params);
            *m = tpm_crossover(m, u, &block)?;
        }
    }
    take_activations(
        child.chromosomes_mut().activations_mut(),
        und.activations(),
        f_u,
        params,
        rng,
    );
    Ok(child)
}

fn take_activations(
    genes: &mut ActivationGenes,
    from: &ActivationGenes,
    f_u: f64,
    params: &EvolverParams,
    rng: &mut impl Rng,
) {
    let donor = from.as_slice();
    if donor.is_empty() || genes.is_empty() {
        return;
    }
    let k = ((genes.len() as f64 / (params.activation_selection_threshold / f_u)).ceil() as usize)
        .max(1);
    let uniform = params.deviations.uniform_indices;
    if genes.can_grow() && random::chance(rng, params.activation_selection_add_prob) {
        for _ in 0..k {
            if !genes.has_room(params.max_activations) {
                break;
            }
            genes.push(donor[random::pick(rng, donor.len(), uniform)]);
        }
    }
    if random::chance(rng, params.activation_selection_change_prob) {
        for _ in 0..k {
            let at = random::pick(rng, genes.len(), uniform);
            genes.as_mut_slice()[at] = donor[random::pick(rng, donor.len(), uniform)];
        }
    }
}
