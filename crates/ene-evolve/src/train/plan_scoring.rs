//! Scoring PLAN genomes fast: each activation's transform of the data is
//! computed once and shared by every genome, and so is each activation's
//! class sum `Yᵀ·actₖ(X)`, from which any potentiation's cumulative fit
//! follows in O(k·C·F).

use ene_fitness::WalsWeights;
use plan_activations::Activation;
use plan_core::Dataset;
use rayon::prelude::*;

use crate::error::EvolveError;
use crate::genome::Genome;
use crate::plan_genome::PlanGenome;
use crate::train::run::{PopulationScorer, Score};

const POOL: usize = Activation::ALL.len();

/// How many times each pool activation occurs in a potentiation.
pub(crate) fn counts(activations: &[Activation]) -> [f32; POOL] {
    let mut c = [0.0f32; POOL];
    for a in activations {
        c[a.index()] += 1.0;
    }
    c
}

/// Every pool activation's transform of one data set, computed on first use
/// and then shared by every genome.
struct Transforms {
    x: Vec<f32>,
    n_features: usize,
    cache: Vec<Option<Vec<f32>>>,
}

impl Transforms {
    fn new(data: &Dataset) -> Self {
        Self {
            x: data.x().as_slice().to_vec(),
            n_features: data.n_features(),
            cache: vec![None; POOL],
        }
    }

    /// Computes (in parallel) the transforms of `needed` not yet known.
    fn ensure(&mut self, needed: &[bool; POOL]) -> Result<(), EvolveError> {
        let missing: Vec<Activation> = Activation::ALL
            .into_iter()
            .filter(|a| needed[a.index()] && self.cache[a.index()].is_none())
            .collect();
        let (x, f) = (&self.x, self.n_features);
        let computed: Vec<(Activation, Vec<f32>)> = missing
            .into_par_iter()
            .map(|a| {
                let mut out = vec![0.0f32; x.len()];
                a.apply(x, f, &mut out)
                    .map_err(plan_core::CoreError::from)?;
                Ok((a, out))
            })
            .collect::<Result<_, EvolveError>>()?;
        for (a, t) in computed {
            self.cache[a.index()] = Some(t);
        }
        Ok(())
    }

    /// The transform of pool activation `k`, once ensured.
    fn get(&self, k: usize) -> Option<&[f32]> {
        self.cache[k].as_deref()
    }
}

/// Per-activation class sums `Sₖ = Yᵀ·actₖ(X)` of the fit data.
pub(crate) struct ClassSums {
    targets: Vec<usize>,
    n_classes: usize,
    n_features: usize,
    /// The fit data's own transforms, or `None` when the fit data is the
    /// scoring data (no validation split) and the scorer's are used.
    own: Option<Transforms>,
    sums: Vec<Option<Vec<f32>>>,
}

impl ClassSums {
    /// Class sums of `fit`; `separate` when `fit` is not the scoring data.
    pub(crate) fn new(fit: &Dataset, separate: bool) -> Self {
        Self {
            targets: fit.targets().to_vec(),
            n_classes: fit.n_classes(),
            n_features: fit.n_features(),
            own: separate.then(|| Transforms::new(fit)),
            sums: vec![None; POOL],
        }
    }

    /// Computes the sums of every activation of `needed` not yet known;
    /// `shared` are the scoring data's transforms.
    fn ensure(
        &mut self,
        needed: &[bool; POOL],
        shared: &mut Transforms,
    ) -> Result<(), EvolveError> {
        let transforms = match &mut self.own {
            Some(own) => own,
            None => shared,
        };
        transforms.ensure(needed)?;
        let (c, f, targets) = (self.n_classes, self.n_features, &self.targets);
        let mut onehot = vec![0.0f32; targets.len() * c];
        for (row, &t) in onehot.chunks_exact_mut(c).zip(targets) {
            row[t] = 1.0;
        }
        for (k, &need) in needed.iter().enumerate() {
            if let (true, None, Some(a)) = (need, &self.sums[k], transforms.get(k)) {
                let mut s = vec![0.0f32; c * f];
                plan_core::gemm::matmul_tn(&mut s, &onehot, a, targets.len(), c, f);
                self.sums[k] = Some(s);
            }
        }
        Ok(())
    }

    /// `normalise(Σₖ countₖ · Sₖ)` into `w` (classes × features).
    fn refit(&self, counts: &[f32; POOL], w: &mut Vec<f32>) {
        w.clear();
        w.resize(self.n_classes * self.n_features, 0.0);
        for (k, &c) in counts.iter().enumerate() {
            if let (true, Some(s)) = (c > 0.0, &self.sums[k]) {
                w.iter_mut().zip(s).for_each(|(w, s)| *w += c * s);
            }
        }
        let m = w.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        if m > 0.0 {
            let inv = 1.0 / m;
            w.iter_mut().for_each(|v| *v *= inv);
        }
    }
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

/// Per-thread buffers, reused for every genome the thread scores.
#[derive(Default)]
struct Buffers {
    a: Vec<f32>,
    w: Vec<f32>,
    logits: Vec<f32>,
    targets: Vec<usize>,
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
    pub(crate) fn ensure_sums(&mut self, needed: &[bool; POOL]) -> Result<(), EvolveError> {
        self.sums.ensure(needed, &mut self.transforms)
    }

    /// The cumulative fit of a potentiation on the fit data.
    pub(crate) fn fit_weights(&self, activations: &[Activation], w: &mut Vec<f32>) {
        self.sums.refit(&counts(activations), w);
    }

    /// One genome's score on `rows` (all samples when `None`).
    fn score_one(
        &self,
        genome: &PlanGenome,
        rows: Option<&[usize]>,
        buf: &mut Buffers,
    ) -> Result<Score, EvolveError> {
        let (f, c) = (self.n_features, self.n_classes);
        let genes = genome.chromosomes().activations().as_slice();
        let counts = counts(genes);
        buf.targets.clear();
        match rows {
            Some(r) => buf.targets.extend(r.iter().map(|&i| self.targets[i])),
            None => buf.targets.extend_from_slice(&self.targets),
        }
        let n = buf.targets.len();
        let mut used = counts.iter().enumerate().filter(|(_, c)| **c > 0.0);
        let single = match (used.next(), used.next()) {
            (Some((k, 1.0)), None) => Some(k),
            _ => None,
        };
        // A(X) = Σₖ countₖ · actₖ(X), from the cache; a single activation on
        // all rows is its cached transform itself.
        let a: &[f32] = match (single.and_then(|k| self.transforms.get(k)), rows) {
            (Some(t), None) => t,
            _ => {
                buf.a.clear();
                buf.a.resize(n * f, 0.0);
                for (k, &cnt) in counts.iter().enumerate() {
                    let (true, Some(t)) = (cnt > 0.0, self.transforms.get(k)) else {
                        continue;
                    };
                    match rows {
                        Some(r) => {
                            for (dst, &i) in buf.a.chunks_exact_mut(f).zip(r) {
                                dst.iter_mut()
                                    .zip(&t[i * f..(i + 1) * f])
                                    .for_each(|(d, s)| *d += cnt * s);
                            }
                        }
                        None => buf.a.iter_mut().zip(t).for_each(|(d, s)| *d += cnt * s),
                    }
                }
                &buf.a
            }
        };
        let w: &[f32] = if self.refit {
            self.sums.refit(&counts, &mut buf.w);
            &buf.w
        } else {
            genome.weights().as_slice()
        };
        // Class-major logits, `W·Aᵀ`, as the loss wants them.
        buf.logits.resize(c * n, 0.0);
        plan_core::gemm::matmul_nt(&mut buf.logits, w, a, c, f, n);
        Ok(Score::from_logits(
            &buf.targets,
            &buf.logits,
            c,
            self.wals,
            self.length_penalty,
            genes.len(),
        ))
    }
}

impl PopulationScorer<PlanGenome> for PlanScorer {
    fn score(
        &mut self,
        population: &[PlanGenome],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, EvolveError> {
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
        let this = &*self;
        population
            .par_iter()
            .map_init(Buffers::default, |buf, g| this.score_one(g, rows, buf))
            .collect()
    }

    fn genome_len(&self, genome: &PlanGenome) -> usize {
        genome.chromosomes().activations().len()
    }
}
