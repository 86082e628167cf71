//! The evolver: one call makes the next generation (ALGORITHM.md §4), and an
//! ask/tell loop for callers who own the evaluation.

use rayon::prelude::*;

use crate::crossover::{Parents, crossover};
use crate::error::EvolveError;
use crate::genome::Genome;
use crate::mutation::mutate;
use crate::params::{EvolverParams, ParentPolicy, Recombination, WeightMutation};
use crate::random::{self, Purpose};
use crate::recombination;
use crate::search::Search;
use crate::selection::select_second_parent;

/// Makes generation after generation from a population and its fitness.
///
/// Every child and mutant draws from its own random stream, keyed by
/// (seed, generation, index), and they are made in parallel: a run is the
/// same, bit for bit, on any number of threads.
#[derive(Debug, Clone)]
pub struct Evolver {
    params: EvolverParams,
    seed: u64,
    generation: u64,
    step: StepScale,
}

/// The state of whatever adapts the steps over a run: the success rule
/// ([`WeightMutation::Perturb`] with `adaptive`) or the step-size
/// adaptation of [`Recombination::Weighted`]. Part of a checkpoint
/// ([`AskTellState`]).
#[derive(Debug, Clone, PartialEq)]
pub struct StepScale {
    /// The factor on the steps, 1 at the start.
    pub scale: f64,
    /// The success rule: the fitness of each last-made mutant's source,
    /// in mutant order (empty before the first generation is made).
    pub sources: Vec<f64>,
    /// Weighted recombination: the evolution path of the children's
    /// selected steps (empty before the first adaptation).
    pub path: Vec<f64>,
    /// Weighted recombination: the mean the last children were made
    /// from (empty before the first generation is made).
    pub mean: Vec<f64>,
}

impl Default for StepScale {
    fn default() -> Self {
        Self {
            scale: 1.0,
            sources: Vec::new(),
            path: Vec::new(),
            mean: Vec::new(),
        }
    }
}

/// The success rate the rule keeps the steps at (Rechenberg's fifth).
const TARGET_SUCCESS: f64 = 0.2;
/// How far the factor may grow from 1, so that a run of noise or of ties
/// cannot blow its steps up; how far it may fall is a parameter
/// ([`EvolverParams::min_step_scale`]).
const MAX_SCALE: f64 = 1e2;

impl StepScale {
    /// The factor after a generation whose mutants (`mutant_fitness`, in
    /// mutant order) were made from genomes of `self.sources`' fitness:
    /// `× e^(rate − 1/5)`, within [`StepScale::rescale`]'s range.
    /// Unchanged when the counts differ (the first generation, a
    /// population of other size).
    fn update(&mut self, mutant_fitness: &[f64], floor: f64) {
        if self.sources.len() != mutant_fitness.len() || mutant_fitness.is_empty() {
            return;
        }
        let wins = mutant_fitness
            .iter()
            .zip(&self.sources)
            .filter(|(m, s)| m > s)
            .count();
        let rate = wins as f64 / mutant_fitness.len() as f64;
        self.rescale((rate - TARGET_SUCCESS).exp(), floor);
    }

    /// Multiplies the factor by `by`, kept between `floor` and
    /// [`MAX_SCALE`].
    pub(crate) fn rescale(&mut self, by: f64, floor: f64) {
        self.scale = (self.scale * by).clamp(floor, MAX_SCALE);
    }
}

impl Evolver {
    /// An evolver with validated parameters and a seed.
    pub fn new(params: EvolverParams, seed: u64) -> Self {
        Self {
            params,
            seed,
            generation: 0,
            step: StepScale::default(),
        }
    }

    /// The success rule's state (the factor stays 1 unless the weight
    /// mutation is an adaptive perturbation).
    pub fn step_scale(&self) -> &StepScale {
        &self.step
    }

    /// The parameters.
    pub fn params(&self) -> &EvolverParams {
        &self.params
    }

    /// Generations made so far.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The next population, of the same size: children of eugenic crossover
    /// (first half) and mutated copies (second half); with
    /// `save_best_genome`, the best genome unchanged in position 0.
    pub fn next_generation<G: Genome>(
        &mut self,
        population: &[G],
        fitness: &[f64],
    ) -> Result<Vec<G>, EvolveError> {
        check_population(population, fitness)?;
        let nf = self.params.fitness_shaping.normalize(fitness)?;
        // Ascending by fitness, ties by position: the first half is bad.
        let mut order: Vec<usize> = (0..population.len()).collect();
        order.sort_by(|&a, &b| fitness[a].total_cmp(&fitness[b]).then(a.cmp(&b)));
        let half = population.len() / 2;
        let (bad, good) = order.split_at(half);
        let best = good[half - 1];
        let adaptive = matches!(
            self.params.weight_mutation,
            WeightMutation::Perturb { adaptive: true, .. }
        );
        if adaptive {
            self.step
                .update(&fitness[half..2 * half], self.params.min_step_scale);
        }
        // Weighted recombination: the step adapts to the children the good
        // half kept, then the next children's mean is the good half's.
        let recombine = match self.params.recombination {
            Recombination::Weighted { sigma } if self.params.weight_evolve => Some(sigma),
            _ => None,
        };
        if let Some(sigma) = recombine {
            let mut ranked: Vec<usize> = good.iter().rev().copied().collect();
            // Position 0 holds the kept best, not a child, when it is saved.
            let children = usize::from(self.params.save_best_genome)..half;
            // Pairwise selection: the worse sibling of a pair that both
            // made the good half leaves the mean and the path. The first
            // population was not made in pairs.
            if self.params.pairwise_selection && self.generation > 0 {
                recombination::keep_better_siblings(&mut ranked, &children);
            }
            let weights = recombination::recombination_weights(ranked.len());
            recombination::adapt(
                &mut self.step,
                population,
                &ranked,
                &weights,
                sigma,
                children,
                self.params.min_step_scale,
            );
            self.step.mean = recombination::weighted_mean(population, &ranked, &weights);
        }
        let (mean, child_sigma) = (&self.step.mean, recombine.map(|s| s * self.step.scale));
        let (seed, generation) = (self.seed, self.generation);
        let mirrored = self.params.mirrored_steps;
        // Child `i` of weighted recombination: the paper's crossover gives
        // its activations, the mean and a step its weights. Mirrored, the
        // step of pair `i / 2` comes from a stream of its own, negated for
        // the odd child.
        let recombined = |child: Result<G, EvolveError>, i: usize, rng: &mut _| {
            child.map(|mut c| {
                match child_sigma {
                    Some(sigma) if mirrored => {
                        let mut pair = random::stream(seed, generation, i / 2, Purpose::Mirror);
                        let sign = if i.is_multiple_of(2) { 1.0 } else { -1.0 };
                        recombination::step_from(&mut c, mean, sign * sigma, &mut pair);
                    }
                    Some(sigma) => recombination::step_from(&mut c, mean, sigma, rng),
                    None => {}
                }
                c
            })
        };
        // The steps of this generation: the rule's factor on the sigma.
        let scaled;
        let p = match self.params.weight_mutation {
            WeightMutation::Perturb { sigma, adaptive } if self.step.scale != 1.0 => {
                let mut q = self.params.clone();
                q.weight_mutation = WeightMutation::Perturb {
                    sigma: sigma * self.step.scale,
                    adaptive,
                };
                scaled = q;
                &scaled
            }
            _ => &self.params,
        };

        let uniform = p.deviations.uniform_indices;
        // Child i's parents (positions in the population) and the stream
        // its crossover goes on drawing from.
        let parents = |i: usize| {
            let mut rng = random::stream(seed, generation, i, Purpose::Child);
            let first = match p.policy {
                ParentPolicy::Aggressive => best,
                ParentPolicy::Explorer => good[i],
            };
            let second = select_second_parent(&mut rng, good, bad, p.bad_selection_prob, uniform);
            (rng, first, second)
        };
        // Mutant i's source (a position in the population) and the stream
        // its mutation goes on drawing from.
        let mutant_source = |i: usize| {
            let mut rng = random::stream(seed, generation, i, Purpose::Mutant);
            let source = if random::chance(&mut rng, p.bad_mutation_prob) {
                bad[i]
            } else {
                good[i]
            };
            (rng, source)
        };
        let mutant = |i: usize| {
            let (mut rng, source) = mutant_source(i);
            (source, mutate(&population[source], nf[source], p, &mut rng))
        };
        let mut next: Vec<G> = if p.deviations.mutate_copies {
            // Children, then mutants, in one parallel section: each waking
            // of the thread pool costs about as much as making a small
            // genome. (The population's shapes were checked: no child
            // fails.)
            (0..2 * half)
                .into_par_iter()
                .map(|j| {
                    if j < half {
                        let (mut rng, a, b) = parents(j);
                        let (pa, pb) = (&population[a], &population[b]);
                        let child = crossover(
                            Parents {
                                first: pa,
                                second: pb,
                                nf_first: nf[a],
                                nf_second: nf[b],
                                nf_best: nf[best],
                            },
                            p,
                            &mut rng,
                        );
                        recombined(child, j, &mut rng)
                    } else {
                        Ok(mutant(j - half).1)
                    }
                })
                .collect::<Result<_, EvolveError>>()?
        } else {
            // The reference makes child i, then mutant i, in place, for i
            // in order: child i sees the genomes mutants 0..i changed. Each
            // genome is the source of at most one mutant (bad[i] or
            // good[i]), so the mutants can be made first, in parallel.
            let mutants: Vec<(usize, G)> = (0..half).into_par_iter().map(mutant).collect();
            let mut mutated_by = vec![usize::MAX; population.len()];
            for (k, (source, _)) in mutants.iter().enumerate() {
                mutated_by[*source] = k;
            }
            let seen = |g: usize, i: usize| match mutated_by[g] {
                k if k < i => &mutants[k].1,
                _ => &population[g],
            };
            let children: Vec<G> = (0..half)
                .into_par_iter()
                .map(|i| {
                    let (mut rng, a, b) = parents(i);
                    // The aggressive first parent is the reference's copy
                    // of the best, taken before any mutation.
                    let pa = match p.policy {
                        ParentPolicy::Aggressive => &population[a],
                        ParentPolicy::Explorer => seen(a, i),
                    };
                    let child = crossover(
                        Parents {
                            first: pa,
                            second: seen(b, i),
                            nf_first: nf[a],
                            nf_second: nf[b],
                            nf_best: nf[best],
                        },
                        p,
                        &mut rng,
                    );
                    recombined(child, i, &mut rng)
                })
                .collect::<Result<_, EvolveError>>()?;
            children
                .into_iter()
                .chain(mutants.into_iter().map(|(_, m)| m))
                .collect()
        };
        if p.save_best_genome {
            next[0] = population[best].clone();
        }
        if adaptive {
            // Only the first draw of each mutant's stream picks its
            // source: redrawing it here is cheap, and keeps the bookkeeping
            // off runs that do not adapt.
            let sources = (0..half).map(|i| fitness[mutant_source(i).1]).collect();
            self.step.sources = sources;
        }
        self.generation += 1;
        Ok(next)
    }
}

/// Checks a population and its fitness: non-empty, even, one finite value
/// per genome, every genome of genome 0's shape.
pub fn check_population<G: Genome>(population: &[G], fitness: &[f64]) -> Result<(), EvolveError> {
    let first = population.first().ok_or(EvolveError::EmptyPopulation)?;
    if !population.len().is_multiple_of(2) {
        return Err(EvolveError::OddPopulation(population.len()));
    }
    if fitness.len() != population.len() {
        return Err(EvolveError::FitnessLength {
            expected: population.len(),
            found: fitness.len(),
        });
    }
    if let Some((index, &value)) = fitness.iter().enumerate().find(|(_, f)| !f.is_finite()) {
        return Err(EvolveError::NonFiniteFitness { index, value });
    }
    for (index, g) in population.iter().enumerate().skip(1) {
        if let Some(what) = first.chromosomes().shape_difference(g.chromosomes()) {
            return Err(EvolveError::ShapeMismatch { index, what });
        }
    }
    Ok(())
}

/// Scores every genome with `fitness`, in parallel; the result is in
/// population order whatever the number of threads.
pub fn evaluate_parallel<G: Genome>(
    population: &[G],
    fitness: impl Fn(&G) -> f64 + Sync,
) -> Vec<f64> {
    population.par_iter().map(&fitness).collect()
}

/// Ask/tell for callers who own the evaluation loop (control tasks,
/// custom metrics): [`AskTell::ask`] gives the genomes to evaluate,
/// [`AskTell::tell`] takes their fitness and moves to the next generation.
///
/// ```
/// use ene_evolve::{random_weight, ActivationGenes, AskTell, Chromosomes, EvolverParams};
/// use plan_core::Matrix;
/// use rand::SeedableRng;
///
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let population = (0..8)
///     .map(|_| {
///         let w = Matrix::new(2, 3, (0..6).map(|_| random_weight(&mut rng)).collect())?;
///         Chromosomes::new(vec![w], ActivationGenes::PerLayer(vec![]))
///     })
///     .collect::<Result<Vec<_>, _>>()?;
/// // Fitness: how close the weights' sum is to 1.
/// let fitness = |g: &Chromosomes| -(g.matrices()[0].as_slice().iter().sum::<f32>() as f64 - 1.0).abs();
/// let mut search = AskTell::new(population, EvolverParams::default(), 7)?;
/// let mut told = Vec::new();
/// for _ in 0..5 {
///     let scores: Vec<f64> = search.ask().iter().map(fitness).collect();
///     told.extend_from_slice(&scores);
///     search.tell(&scores)?;
/// }
/// assert_eq!(search.generation(), 5);
/// // The best genome is the best ever told, and its fitness is its own.
/// let (best, best_fitness) = search.best().ok_or("told at least once")?;
/// assert_eq!(best_fitness, told.iter().copied().fold(f64::MIN, f64::max));
/// assert_eq!(fitness(best), best_fitness);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct AskTell<G: Genome> {
    evolver: Evolver,
    population: Vec<G>,
    best: Option<(G, f64)>,
    last_best: Option<G>,
}

impl<G: Genome> AskTell<G> {
    /// A search from a starting population (checked: non-empty, even, one
    /// shape).
    pub fn new(population: Vec<G>, params: EvolverParams, seed: u64) -> Result<Self, EvolveError> {
        let zeros = vec![0.0; population.len()];
        check_population(&population, &zeros)?;
        Ok(Self {
            evolver: Evolver::new(params, seed),
            population,
            best: None,
            last_best: None,
        })
    }

    /// The genomes to evaluate now.
    pub fn ask(&self) -> &[G] {
        &self.population
    }

    /// Takes the fitness of [`AskTell::ask`]'s genomes (in that order) and
    /// makes the next generation.
    pub fn tell(&mut self, fitness: &[f64]) -> Result<(), EvolveError> {
        check_population(&self.population, fitness)?;
        let next = self.evolver.next_generation(&self.population, fitness)?;
        // The first of the best, as the trainers pick it.
        let first_best = (!fitness.is_empty()).then(|| plan_activations::argmax(fitness));
        if let Some((i, f)) = first_best.map(|i| (i, fitness[i])) {
            if self.best.as_ref().is_none_or(|(_, b)| f > *b) {
                self.best = Some((self.population[i].clone(), f));
            }
            self.last_best = Some(self.population[i].clone());
        }
        self.population = next;
        Ok(())
    }

    /// Everything the search's next generations depend on besides its
    /// parameters and seed: what a checkpoint stores.
    pub fn state(&self) -> AskTellState<G> {
        AskTellState {
            population: self.population.clone(),
            generation: self.evolver.generation,
            best: self.best.clone(),
            last_best: self.last_best.clone(),
            step: self.evolver.step.clone(),
        }
    }

    /// The search of a checkpoint: with the parameters and seed it ran
    /// with, it continues exactly as the search it was taken from would
    /// have (the random streams are keyed by seed, generation and index).
    ///
    /// ```
    /// use ene_evolve::{ActivationGenes, AskTell, Chromosomes, EvolverParams};
    /// use plan_core::Matrix;
    /// let genome = |v: f32| Chromosomes::new(vec![Matrix::new(1, 2, vec![v, -v])?], ActivationGenes::PerLayer(vec![]));
    /// let population = (0..4).map(|i| genome(i as f32)).collect::<Result<Vec<_>, _>>()?;
    /// let fitness = |g: &Chromosomes| -f64::from(g.matrices()[0].as_slice()[0] - 0.5).abs();
    /// let mut a = AskTell::new(population, EvolverParams::default(), 9)?;
    /// let scores: Vec<f64> = a.ask().iter().map(fitness).collect();
    /// a.tell(&scores)?;
    /// let mut b = AskTell::from_state(a.state(), EvolverParams::default(), 9)?;
    /// for _ in 0..3 {
    ///     let scores: Vec<f64> = a.ask().iter().map(fitness).collect();
    ///     a.tell(&scores)?;
    ///     b.tell(&scores)?;
    /// }
    /// assert_eq!(a.ask(), b.ask());
    /// assert_eq!(a.generation(), 4);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_state(
        state: AskTellState<G>,
        params: EvolverParams,
        seed: u64,
    ) -> Result<Self, EvolveError> {
        let mut search = Self::new(state.population, params, seed)?;
        search.evolver.generation = state.generation;
        search.evolver.step = state.step;
        search.best = state.best;
        search.last_best = state.last_best;
        Ok(search)
    }

    /// The best genome told so far and its fitness.
    pub fn best(&self) -> Option<(&G, f64)> {
        self.best.as_ref().map(|(g, f)| (g, *f))
    }

    /// Generations told so far.
    pub fn generation(&self) -> u64 {
        self.evolver.generation()
    }

    /// Genomes told so far (ENE's population size never changes).
    pub fn evaluations(&self) -> u64 {
        self.generation() * self.population.len() as u64
    }
}

/// An [`AskTell`]'s state ([`AskTell::state`], [`AskTell::from_state`]).
#[derive(Debug, Clone, PartialEq)]
pub struct AskTellState<G> {
    /// The genomes to evaluate next.
    pub population: Vec<G>,
    /// Generations told so far.
    pub generation: u64,
    /// The best genome told so far and its fitness.
    pub best: Option<(G, f64)>,
    /// The best genome of the last generation told (what `recommend` gives).
    pub last_best: Option<G>,
    /// The success rule's state (its default where the weight mutation
    /// does not adapt).
    pub step: StepScale,
}

impl<G: Genome> Search<G> for AskTell<G> {
    fn name(&self) -> String {
        "ene".into()
    }

    /// The factor on its Gaussian steps (`step`), when it adapts them
    /// (weighted recombination, or the success rule).
    fn summary(&self) -> Vec<(&'static str, f64)> {
        let params = &self.evolver.params;
        let adapts = matches!(params.recombination, Recombination::Weighted { .. })
            || matches!(
                params.weight_mutation,
                WeightMutation::Perturb { adaptive: true, .. }
            );
        if adapts {
            vec![("step", self.evolver.step.scale)]
        } else {
            Vec::new()
        }
    }

    fn ask(&self) -> &[G] {
        AskTell::ask(self)
    }

    fn tell(&mut self, fitness: &[f64]) -> Result<(), EvolveError> {
        AskTell::tell(self, fitness)
    }

    /// The best genome of the last generation told; with weighted
    /// recombination and perturbed mutants, that genome's activations with
    /// the mean its children are drawn around (the good half's weighted
    /// mean), as CMA-ES and ARS answer with their means: a mean of many
    /// genomes is less flattered by noisy fitness than the luckiest of
    /// them. Not with redrawn mutants: a redraw jumps, so the good half
    /// can straddle two basins, and their mean lies in neither.
    fn recommend(&self) -> Option<G> {
        let mut answer = self.last_best.clone()?;
        let params = &self.evolver.params;
        let recombining = matches!(params.recombination, Recombination::Weighted { .. })
            && matches!(params.weight_mutation, WeightMutation::Perturb { .. })
            && params.weight_evolve;
        let mean = &self.evolver.step.mean;
        if recombining && mean.len() == answer.chromosomes().iter_weights().count() {
            for (w, &m) in answer.chromosomes_mut().iter_weights_mut().zip(mean) {
                *w = m as f32;
            }
        }
        Some(answer)
    }

    fn generation(&self) -> u64 {
        AskTell::generation(self)
    }

    fn evaluations(&self) -> u64 {
        AskTell::evaluations(self)
    }
}
