//! Scoring PLAN genomes fast: each activation's transform of the data is
//! computed once and shared by every genome ([`Transforms`]), and so is
//! each activation's class sum ([`ClassSums`]).
//!
//! A generation is scored block of samples by block of samples: every
//! genome is scored on one block while that block of the transforms is in
//! cache, instead of every genome reading all transforms from memory. A
//! genome's logits on a block are class-major, `W·Aᵀ`, the layout the loss
//! vectorises over.

use std::ops::Range;

use ene_evolve::Genome;
use ene_fitness::WalsWeights;
use multiversion::multiversion;
use plan_activations::Activation;
use plan_core::Dataset;
use rayon::prelude::*;

use crate::class_sums::ClassSums;
use crate::error::TrainError;
use crate::panels;
use crate::plan_genome::PlanGenome;
use crate::run::{PopulationScorer, Score};
use crate::transforms::{POOL, Transforms};

/// How many times each pool activation occurs in a potentiation.
pub(crate) fn counts(activations: &[Activation]) -> [f32; POOL] {
    let mut c = [0.0f32; POOL];
    for a in activations {
        c[a.index()] += 1.0;
    }
    c
}

/// Bytes of transforms one block of samples may span: all genomes are
/// scored on a block while it stays in the (per-core) L2 cache.
const BLOCK_BYTES: usize = 1 << 20;

/// Samples per block for `n` samples of `f` features and `k` transforms in
/// use: all of them when they fit, else a multiple of 64 (the loss's own
/// chunk, and two panels).
fn block_rows(n: usize, f: usize, k: usize) -> usize {
    let fit = BLOCK_BYTES / (4 * f.max(1) * k.max(1));
    if fit >= n { n } else { (fit / 64).max(1) * 64 }
}

/// Scores PLAN genomes on the scoring data.
pub(crate) struct PlanScorer {
    targets: Vec<usize>,
    n_features: usize,
    n_classes: usize,
    transforms: Transforms,
    sums: ClassSums,
    /// Whether weights are each genome's cumulative fit (`activations`).
    refit: bool,
    wals: WalsWeights,
    length_penalty: f64,
}

impl PlanScorer {
    /// A scorer on `score`; with `refit`, weights are the cumulative fit of
    /// each genome's potentiation on the data of `sums`.
    pub(crate) fn new(
        score: &Dataset,
        sums: ClassSums,
        refit: bool,
        wals: WalsWeights,
        length_penalty: f64,
    ) -> Self {
        Self {
            targets: score.targets().to_vec(),
            n_features: score.n_features(),
            n_classes: score.n_classes(),
            transforms: Transforms::new(score),
            sums,
            refit,
            wals,
            length_penalty,
        }
    }

    /// Makes the class sums of `needed` available to [`PlanScorer::fit_weights`].
    pub(crate) fn ensure_sums(&mut self, needed: &[bool; POOL]) -> Result<(), TrainError> {
        self.sums.ensure(needed, &mut self.transforms)
    }

    /// The cumulative fit of a potentiation on the fit data.
    pub(crate) fn fit_weights(&self, activations: &[Activation], w: &mut Vec<f32>) {
        self.sums.refit(&counts(activations), w);
    }
}

/// Per-thread buffers, reused for every block the thread scores.
#[derive(Default)]
struct Buffers {
    /// The block's potentiated samples, when more than one transform.
    a: Vec<f32>,
    logits: Vec<f32>,
}

/// One genome on one block of samples.
struct BlockTask<'a> {
    table: &'a [Option<Vec<f32>>],
    counts: &'a [f32; POOL],
    /// The genome's weights, transposed (features × classes).
    weights: &'a [f32],
    targets: &'a [usize],
    rows: Range<usize>,
}

impl BlockTask<'_> {
    /// Correct predictions and summed loss; `None` if the logits
    /// overflowed (shapes and targets are right by construction).
    fn run(&self, f: usize, c: usize, buf: &mut Buffers) -> Option<(usize, f64)> {
        // The block's panels (blocks start on a panel: see `block_rows`).
        let span = panels::index(self.rows.start, 0, f)..panels::len(self.rows.end, f);
        let a = potentiated(self.table, self.counts, span, &mut buf.a);
        // Class-major logits, `W·Aᵀ`, as the loss wants them.
        let m = self.rows.len();
        buf.logits.resize(c * m, 0.0);
        panels::logits_class_major(&mut buf.logits, self.weights, a, m, f, c);
        ene_fitness::crossentropy_from_logits(&buf.logits, c, &self.targets[self.rows.clone()]).ok()
    }
}

/// `A = Σₖ countₖ · actₖ(X)` over `span` of the transforms in `table`; a
/// single activation is its transform itself, with no copy.
fn potentiated<'a>(
    table: &'a [Option<Vec<f32>>],
    counts: &[f32; POOL],
    span: Range<usize>,
    out: &'a mut Vec<f32>,
) -> &'a [f32] {
    let mut terms: [(f32, &[f32]); POOL] = [(0.0, &[]); POOL];
    let mut used = 0;
    for (&c, t) in counts.iter().zip(table) {
        if let (true, Some(t)) = (c > 0.0, t) {
            terms[used] = (c, &t[span.clone()]);
            used += 1;
        }
    }
    match &terms[..used] {
        [(c, t)] if *c == 1.0 => t,
        terms => {
            // Every element is written: a resize, not a zeroing.
            out.resize(span.len(), 0.0);
            weighted_sum(out, terms);
            out
        }
    }
}

/// `out = Σ c·t` over `terms` (none: zeros), in the widest SIMD the CPU
/// has, chunk by chunk: a chunk of `out` stays in L1 cache while every
/// term is added to it, where a pass per term over the whole block did
/// not. Each element is summed in term order, as a pass per term would.
#[multiversion(targets = "simd")]
fn weighted_sum(out: &mut [f32], terms: &[(f32, &[f32])]) {
    const CHUNK: usize = 256;
    let Some(((c0, t0), rest)) = terms.split_first() else {
        out.fill(0.0);
        return;
    };
    for (k, dst) in out.chunks_mut(CHUNK).enumerate() {
        let span = k * CHUNK..k * CHUNK + dst.len();
        dst.iter_mut()
            .zip(&t0[span.clone()])
            .for_each(|(d, s)| *d = c0 * s);
        for (c, t) in rest {
            dst.iter_mut()
                .zip(&t[span.clone()])
                .for_each(|(d, s)| *d += c * s);
        }
    }
}

impl PopulationScorer<PlanGenome> for PlanScorer {
    fn score(
        &mut self,
        population: &[&PlanGenome],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, TrainError> {
        let mut needed = [false; POOL];
        for g in population {
            for a in g.chromosomes().activations().as_slice() {
                needed[a.index()] = true;
            }
        }
        self.transforms.ensure(&needed)?;
        if self.refit {
            self.ensure_sums(&needed)?;
        }
        let (f, c) = (self.n_features, self.n_classes);
        // A batch is gathered once per generation, not once per genome.
        let batch = rows.map(|r| {
            let targets: Vec<usize> = r.iter().map(|&i| self.targets[i]).collect();
            (self.transforms.select_rows(r, &needed), targets)
        });
        let (table, targets): (&[Option<Vec<f32>>], &[usize]) = match &batch {
            Some((table, targets)) => (table, targets),
            None => (self.transforms.table(), &self.targets),
        };
        let counts: Vec<[f32; POOL]> = population
            .iter()
            .map(|g| counts(g.chromosomes().activations().as_slice()))
            .collect();
        // All genomes' weights (refitted, in `Activations` mode) transposed,
        // as the panel product takes them.
        let mut weights = vec![0.0f32; population.len() * c * f];
        let mut refit = Vec::new();
        for (g, wt) in weights.chunks_exact_mut((c * f).max(1)).enumerate() {
            let w = match self.refit {
                true => {
                    self.sums.refit(&counts[g], &mut refit);
                    &refit[..]
                }
                false => population[g].weights().as_slice(),
            };
            plan_core::gemm::transpose(wt, w, c, f)?;
        }
        let (n, p) = (targets.len(), population.len());
        let block = block_rows(n, f, needed.iter().filter(|&&k| k).count());
        let blocks = n.div_ceil(block);
        // Genome-fastest order: a thread's run of tasks shares one block.
        let parts: Vec<Option<(usize, f64)>> = (0..blocks * p)
            .into_par_iter()
            .map_init(Buffers::default, |buf, task| {
                let (b, g) = (task / p, task % p);
                BlockTask {
                    table,
                    counts: &counts[g],
                    weights: &weights[g * c * f..(g + 1) * c * f],
                    targets,
                    rows: b * block..((b + 1) * block).min(n),
                }
                .run(f, c, buf)
            })
            .collect();
        Ok(population
            .iter()
            .enumerate()
            .map(|(g, genome)| {
                // Blocks summed in order: the same result on any thread count.
                let totals = (0..blocks).try_fold((0, 0.0), |(hits, loss), b| {
                    parts[b * p + g].map(|(h, l)| (hits + h, loss + l))
                });
                Score::from_totals(
                    totals,
                    n,
                    self.wals,
                    self.length_penalty,
                    self.genome_len(genome),
                )
            })
            .collect())
    }

    fn genome_len(&self, genome: &PlanGenome) -> usize {
        genome.chromosomes().activations().len()
    }
}
