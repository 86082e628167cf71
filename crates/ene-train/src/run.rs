//! The generation loop shared by every trainer: draw the batch, score the
//! population in parallel, record, check the stop rules, evolve.

use std::time::Instant;

use ene_evolve::{EvolveError, Evolver, Genome};
use ene_fitness::{GenerationRecord, WalsWeights, wals};
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

use crate::error::TrainError;
use crate::history::{Observer, StopReason};
use crate::memo::ScoreMemo;
use crate::params::TrainParams;

/// A genome's score on the scoring data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Score {
    /// WALS, less the length penalty.
    pub(crate) fitness: f64,
    pub(crate) accuracy: f64,
    pub(crate) loss: f64,
}

impl Score {
    /// The score of class-major `logits` (classes × samples) against
    /// `targets`: WALS less `length_penalty × len`, with accuracy and
    /// cross-entropy computed straight from the logits (no probabilities
    /// formed).
    pub(crate) fn from_logits(
        targets: &[usize],
        logits: &[f32],
        n_classes: usize,
        weights: WalsWeights,
        length_penalty: f64,
        len: usize,
    ) -> Score {
        let totals = ene_fitness::crossentropy_from_logits(logits, n_classes, targets).ok();
        Score::from_totals(totals, targets.len(), weights, length_penalty, len)
    }

    /// The score of correct predictions and summed loss over `n` samples;
    /// `None` (logits that overflowed) scores as the worst possible genome.
    pub(crate) fn from_totals(
        totals: Option<(usize, f64)>,
        n: usize,
        weights: WalsWeights,
        length_penalty: f64,
        len: usize,
    ) -> Score {
        let Some((hits, total)) = totals.filter(|_| n > 0) else {
            return Score {
                fitness: 0.0,
                accuracy: 0.0,
                loss: f64::MAX,
            };
        };
        let n = n as f64;
        let (accuracy, loss) = (hits as f64 / n, total / n);
        Score {
            fitness: wals(accuracy, loss, weights) - length_penalty * len as f64,
            accuracy,
            loss,
        }
    }
}

/// Scores a whole population on the rows given (all rows when `None`).
pub(crate) trait PopulationScorer<G> {
    fn score(
        &mut self,
        population: &[&G],
        rows: Option<&[usize]>,
    ) -> Result<Vec<Score>, TrainError>;
    /// The length reported in the history (potentiation or hidden layers).
    fn genome_len(&self, genome: &G) -> usize;
}

/// The outcome of [`run`]: the best genome seen and its score.
pub(crate) struct RunResult<G> {
    pub(crate) best: G,
    pub(crate) history: Vec<GenerationRecord>,
    pub(crate) stop: StopReason,
}

/// Runs the generations of `params` from `population`, scoring with
/// `scorer` on the samples whose classes are `targets`.
///
/// The loop runs on a thread of rayon's pool. Each generation has two
/// parallel sections (scoring, then the evolver); started from outside the
/// pool, each waited for a sleeping worker to wake and then woke the
/// caller, tens of µs a section on this machine. From inside, a section
/// starts at once on the calling worker while the other joins when it
/// wakes. It also absorbs the pause of the score memo's bookkeeping, which
/// had made heart-disease training 10–15 % slower (criterion).
pub(crate) fn run<G: Genome, K: Sync>(
    population: Vec<G>,
    targets: &[usize],
    params: &TrainParams<K>,
    scorer: &mut (impl PopulationScorer<G> + Send),
    observer: &mut dyn Observer,
) -> Result<RunResult<G>, TrainError> {
    rayon::scope(|_| generations(population, targets, params, scorer, observer))
}

/// [`run`]'s loop, on whichever thread calls it.
fn generations<G: Genome, K>(
    mut population: Vec<G>,
    targets: &[usize],
    params: &TrainParams<K>,
    scorer: &mut impl PopulationScorer<G>,
    observer: &mut dyn Observer,
) -> Result<RunResult<G>, TrainError> {
    let start = Instant::now();
    let mut evolver = Evolver::new(params.evolver.clone(), params.seed);
    let mut history = Vec::with_capacity(params.generations);
    let mut best: Option<(G, f64)> = None;
    let mut stop = StopReason::Generations;
    let mut memo = ScoreMemo::new();
    for generation in 0..params.generations {
        let rows = params
            .batch_fraction
            .map(|f| stratified_batch(targets, f, params.seed, generation as u64));
        let scores = memo.score(scorer, &population, rows.as_deref())?;
        let fitness: Vec<f64> = scores.iter().map(|s| s.fitness).collect();
        // Best of the generation: highest fitness, the first on ties.
        if fitness.is_empty() {
            return Err(EvolveError::EmptyPopulation.into());
        }
        let top = plan_activations::argmax(&fitness);
        let record = GenerationRecord {
            generation,
            best_fitness: scores[top].fitness,
            mean_fitness: fitness.iter().sum::<f64>() / fitness.len() as f64,
            accuracy: scores[top].accuracy,
            loss: scores[top].loss,
            potentiation_len: scorer.genome_len(&population[top]),
            elapsed_seconds: start.elapsed().as_secs_f64(),
        };
        if best.as_ref().is_none_or(|(_, f)| record.best_fitness > *f) {
            best = Some((population[top].clone(), record.best_fitness));
        }
        observer.on_generation(&record);
        let previous_accuracy = history.last().map(|r: &GenerationRecord| r.accuracy);
        history.push(record);
        let record = &history[history.len() - 1];
        if params.target_accuracy.is_some_and(|t| record.accuracy >= t) {
            stop = StopReason::TargetAccuracy;
            break;
        }
        if params.target_loss.is_some_and(|t| record.loss <= t) {
            stop = StopReason::TargetLoss;
            break;
        }
        if params.early_stop && previous_accuracy.is_some_and(|p| record.accuracy <= p) {
            stop = StopReason::NoImprovement;
            break;
        }
        if generation + 1 < params.generations {
            let next = evolver.next_generation(&population, &fitness)?;
            let last = std::mem::replace(&mut population, next);
            memo.keep(last, scores);
        }
    }
    let (best, _) = best.ok_or(EvolveError::EmptyPopulation)?;
    Ok(RunResult {
        best,
        history,
        stop,
    })
}

/// A stratified random fraction of the samples: `⌈n_c · fraction⌉` of each
/// class `c`, drawn by (seed, generation), in sample order.
pub(crate) fn stratified_batch(
    targets: &[usize],
    fraction: f64,
    seed: u64,
    generation: u64,
) -> Vec<usize> {
    let n_classes = targets.iter().max().map_or(0, |m| m + 1);
    let mut by_class = vec![Vec::new(); n_classes];
    for (i, &t) in targets.iter().enumerate() {
        by_class[t].push(i);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ generation.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut rows = Vec::new();
    for mut group in by_class {
        group.shuffle(&mut rng);
        let take = ((group.len() as f64 * fraction).ceil() as usize).min(group.len());
        rows.extend_from_slice(&group[..take]);
    }
    rows.sort_unstable();
    rows
}
