//! Training control policies with the ENE evolver (ask/tell underneath).

use std::time::{Duration, Instant};

use ene_evolve::{AskTell, EvolveError, EvolverParams, Search};
use ene_fitness::GenerationRecord;
use ene_train::{MlpGenome, Observer, PlanGenome};
use plan_activations::Activation;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::action_map::ActionMap;
use crate::controller::{Controller, mean_return};
use crate::error::ControlError;
use crate::features::ObsFeatures;
use crate::normalize::ObsStats;
use crate::policy::{Actor, PolicyGenome};
use ene_env::Environment;

/// Validated parameters of a control run. Build with
/// [`ControlParams::builder`].
#[derive(Debug, Clone)]
pub struct ControlParams {
    population: usize,
    generations: usize,
    episodes: usize,
    seed: u64,
    target_return: Option<f64>,
    time_limit: Option<Duration>,
    env_step_budget: Option<u64>,
    held_out: Vec<u64>,
    normalize_observations: bool,
    features: ObsFeatures,
    action_map: ActionMap,
    evolver: EvolverParams,
}

impl ControlParams {
    /// A builder with the defaults: population 50, 100 generations, 3
    /// episodes per genome, seed 0, no target return, no held-out seeds,
    /// raw observations (not normalised), `tanh` actions, the evolver's
    /// defaults.
    ///
    /// ```
    /// use ene_control::ControlParams;
    /// let p = ControlParams::builder().population(20).held_out(1000..1010).build()?;
    /// assert_eq!((p.population(), p.held_out().len()), (20, 10));
    /// assert!(ControlParams::builder().episodes(0).build().is_err());
    /// # Ok::<(), ene_control::ControlError>(())
    /// ```
    pub fn builder() -> ControlParamsBuilder {
        ControlParamsBuilder::default()
    }

    /// Genomes per generation.
    pub fn population(&self) -> usize {
        self.population
    }

    /// Generation limit.
    pub fn generations(&self) -> usize {
        self.generations
    }

    /// Episodes per genome per generation.
    pub fn episodes(&self) -> usize {
        self.episodes
    }

    /// Seed of the run.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The return that stops the run, if any.
    pub fn target_return(&self) -> Option<f64> {
        self.target_return
    }

    /// The wall-clock limit of the run, if any.
    pub fn time_limit(&self) -> Option<Duration> {
        self.time_limit
    }

    /// The environment steps after which the run stops, if any.
    pub fn env_step_budget(&self) -> Option<u64> {
        self.env_step_budget
    }

    /// Episode seeds of the held-out evaluation (empty: none).
    pub fn held_out(&self) -> &[u64] {
        &self.held_out
    }

    /// Whether observations are normalised with running statistics.
    pub fn normalize_observations(&self) -> bool {
        self.normalize_observations
    }

    /// What the policies read.
    pub fn features(&self) -> ObsFeatures {
        self.features
    }

    /// How outputs become continuous actions.
    pub fn action_map(&self) -> ActionMap {
        self.action_map
    }

    /// The evolver's parameters.
    pub fn evolver(&self) -> &EvolverParams {
        &self.evolver
    }
}

/// Unchecked parameters of a control run, from the documented defaults of
/// [`ControlParams::builder`]; [`ControlParamsBuilder::build`] validates.
#[derive(Debug, Clone)]
pub struct ControlParamsBuilder {
    params: ControlParams,
}

impl Default for ControlParamsBuilder {
    fn default() -> Self {
        Self {
            params: ControlParams {
                population: 50,
                generations: 100,
                episodes: 3,
                seed: 0,
                target_return: None,
                time_limit: None,
                env_step_budget: None,
                held_out: Vec::new(),
                normalize_observations: false,
                features: ObsFeatures::Raw,
                action_map: ActionMap::Tanh,
                evolver: EvolverParams::default(),
            },
        }
    }
}

impl ControlParamsBuilder {
    plan_core::setters! {
        /// Genomes per generation: even, at least 2 (default 50).
        population: usize => params.population;

        /// Generation limit, at least 1 (default 100).
        generations: usize => params.generations;

        /// Episodes per genome per generation, at least 1 (default 3): the
        /// same seeds for every genome of a generation, new seeds each
        /// generation.
        episodes: usize => params.episodes;

        /// Seed of the run (default 0).
        seed: u64 => params.seed;

        /// Stop when this (finite) return is reached: by the generation's best
        /// genome on the held-out seeds if there are any, else by its training
        /// return.
        target_return: f64 => Some(params.target_return);

        /// Stop after the first generation that ends past this wall-clock time
        /// (default none). A run so cut depends on the machine's speed, not
        /// only on its seed: what it did up to then is the same on any number
        /// of threads, how far it got is not.
        time_limit: Duration => Some(params.time_limit);

        /// Stop after the first generation whose rollouts bring the run's
        /// environment steps to the budget or more (default none): the budget of
        /// equal-cost comparisons between strategies.
        env_step_budget: u64 => Some(params.env_step_budget);
    }

    /// Episode seeds on which each generation's best genome is evaluated
    /// (its held-out return), never used for training (default none).
    pub fn held_out(mut self, seeds: impl IntoIterator<Item = u64>) -> Self {
        self.params.held_out = seeds.into_iter().collect();
        self
    }

    plan_core::setters! {
        /// Normalise observations with running statistics, frozen within a
        /// generation (default off).
        normalize_observations: bool => params.normalize_observations;

        /// What the policies read: the observation, or it and its pairwise
        /// products (which PLAN needs for Pendulum-v1's swing-up). Default raw.
        features: ObsFeatures => params.features;

        /// How outputs become continuous actions (default `tanh` scaled to the
        /// bounds; `ActionMap::MaxAbs` is the reference's).
        action_map: ActionMap => params.action_map;

        /// Evolver parameters (default: the paper's).
        evolver: EvolverParams => params.evolver;
    }

    /// Validates and returns the parameters.
    pub fn build(self) -> Result<ControlParams, ControlError> {
        let p = self.params;
        let invalid = |name, reason: &str| {
            Err(ControlError::InvalidParameter {
                name,
                reason: reason.to_string(),
            })
        };
        if p.episodes == 0 {
            return invalid("episodes", "at least one episode per genome is needed");
        }
        if p.generations == 0 {
            return invalid("generations", "at least one generation is needed");
        }
        if p.target_return.is_some_and(|t| !t.is_finite()) {
            return invalid("target_return", "must be finite");
        }
        if p.population == 0 {
            return Err(EvolveError::EmptyPopulation.into());
        }
        if !p.population.is_multiple_of(2) {
            return Err(EvolveError::OddPopulation(p.population).into());
        }
        Ok(p)
    }
}

/// The outcome of a control run.
#[derive(Debug, Clone)]
pub struct ControlResult<G> {
    /// The best controller: by held-out return if there were held-out
    /// seeds, else by training return.
    pub best: Controller<G>,
    /// The best training return of the generation the best controller
    /// comes from (with ENE, the best controller's own mean return on the
    /// episodes it was trained on; a distribution search's mean was not
    /// itself played).
    pub best_return: f64,
    /// One record per generation: fitness is the mean episode return
    /// (accuracy and loss do not apply to control and are 0).
    pub history: Vec<GenerationRecord>,
    /// Per generation, the held-out return of its best genome (empty
    /// without held-out seeds).
    pub held_out_returns: Vec<f64>,
    /// The first generation that reached the target return.
    pub solved_at: Option<usize>,
    /// Per generation, the environment steps the search has taken so far
    /// (the rollouts that scored genomes; the held-out evaluations, which
    /// only judge, are not counted).
    pub env_steps: Vec<u64>,
    /// Per generation, the search's state in a few named numbers
    /// ([`Search::summary`]: ENE's step factor, CMA-ES's σ, …).
    pub summaries: Vec<Vec<(String, f64)>>,
}

impl<G> ControlResult<G> {
    /// The best held-out return of any generation (`None` without
    /// held-out seeds): the best controller's, when there were some.
    pub fn best_held_out(&self) -> Option<f64> {
        self.held_out_returns.iter().copied().reduce(f64::max)
    }
}

/// Episode seeds of a generation of run `run`, the same for every genome:
/// what the trainers play, so that a caller who owns the loop (the Python
/// package's ask/tell with [`rollout`]) plays the same episodes.
///
/// ```
/// let s = ene_control::episode_seeds(7, 3, 2);
/// assert_eq!(s.len(), 2);
/// assert_ne!(s, ene_control::episode_seeds(7, 4, 2));
/// ```
pub fn episode_seeds(run: u64, generation: u64, episodes: usize) -> Vec<u64> {
    (0..episodes as u64)
        .map(|e| run.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (generation << 20) ^ e)
        .collect()
}

/// The mean return of each genome of `population` (reading raw
/// observations, `tanh` actions: [`Controller::new`]'s defaults) over the
/// episodes of `env` started from `seeds`, the genomes in parallel; the
/// same on any number of threads. An error when a genome's shape does not
/// fit the task.
///
/// ```
/// use ene_classic::CartPole;
/// use ene_train::PlanGenome;
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
/// let genomes = (0..4).map(|_| PlanGenome::random(2, 4, &mut rng)).collect::<Result<Vec<_>, _>>()?;
/// let returns = ene_control::rollout(&CartPole::new(), &genomes, &ene_control::episode_seeds(0, 0, 3))?;
/// assert!(returns.iter().all(|&r| (1.0..=500.0).contains(&r)));
/// assert!(ene_control::rollout(&CartPole::new(), &[PlanGenome::random(2, 3, &mut rng)?], &[0]).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn rollout<E, G>(env: &E, population: &[G], seeds: &[u64]) -> Result<Vec<f64>, ControlError>
where
    E: Environment + Clone + Sync,
    G: PolicyGenome,
{
    check_shapes(env, ObsFeatures::Raw, population)?;
    population
        .par_iter()
        .map(|g| Controller::new(g.clone()).evaluate(env, seeds))
        .collect()
}

/// Checks that the genomes read `features` of `env`'s observations and
/// output its actions.
fn check_shapes<E: Environment, G: PolicyGenome>(
    env: &E,
    features: ObsFeatures,
    population: &[G],
) -> Result<(), ControlError> {
    if let Some(g) = population.first() {
        let shapes = [
            ("inputs", features.dim(env.observation_dim()), g.inputs()),
            ("outputs", env.action_space().outputs(), g.outputs()),
        ];
        for (what, expected, found) in shapes {
            if expected != found {
                return Err(ControlError::ShapeMismatch {
                    what,
                    task: env.name(),
                    expected,
                    found,
                });
            }
        }
    }
    Ok(())
}

/// Evolves `population` for `env` with ENE: the general entry point, for
/// any [`PolicyGenome`]. Rollouts of a generation run in parallel; the run
/// is the same for a seed on any number of threads.
pub fn train_population<E, G>(
    env: &E,
    params: &ControlParams,
    population: Vec<G>,
    observer: &mut dyn Observer,
) -> Result<ControlResult<G>, ControlError>
where
    E: Environment + Clone + Sync,
    G: PolicyGenome,
{
    // train_search checks the genomes' shapes against the task.
    let mut search = AskTell::new(population, params.evolver.clone(), params.seed)?;
    train_search(env, params, &mut search, observer)
}

/// Trains policies for `env` with any [`Search`] strategy (ENE's
/// [`AskTell`], or `ene-baselines`' CMA-ES and ARS): each generation the
/// search's genomes play the generation's episodes, their mean returns are
/// told, and the search's [`Search::recommend`]ation is the generation's
/// controller, judged on the held-out seeds. `params`' population and
/// evolver settings are the caller's business here (the search has its
/// own); its generations, episodes, seed, stops, observations and actions
/// apply.
pub fn train_search<E, G, S>(
    env: &E,
    params: &ControlParams,
    search: &mut S,
    observer: &mut dyn Observer,
) -> Result<ControlResult<G>, ControlError>
where
    E: Environment + Clone + Sync,
    G: PolicyGenome,
    S: Search<G> + ?Sized,
{
    let mut run = ControlRun::new(env, params, search)?;
    while run.step(observer)? {}
    run.finish()
}

/// Everything a control run has done so far: with its parameters and a
/// fresh search made as the first was, enough to continue it exactly
/// ([`ControlRun::resume`]). A caller that checkpoints saves this.
#[derive(Debug, Clone, PartialEq)]
pub struct RunState<G> {
    /// Generations run.
    pub generation: usize,
    /// What the scoring rollouts observed (the normaliser's statistics).
    pub stats: ObsStats,
    /// The best controller so far, the training return of its generation
    /// and the return it was judged by (held-out, or training without
    /// held-out seeds).
    pub best: Option<(Controller<G>, f64, f64)>,
    /// One record per generation.
    pub history: Vec<GenerationRecord>,
    /// Per generation, the held-out return of its answer.
    pub held_out_returns: Vec<f64>,
    /// Per generation, the environment steps spent so far.
    pub env_steps: Vec<u64>,
    /// The generation that reached the target return.
    pub solved_at: Option<usize>,
    /// The fitness told each generation, in order: told again to a fresh
    /// search, they rebuild its state without a rollout.
    pub told: Vec<Vec<f64>>,
    /// Per generation, the search's state after it was told
    /// ([`Search::summary`]).
    pub summaries: Vec<Vec<(String, f64)>>,
    /// Whether a stop was met.
    pub finished: bool,
    /// Seconds spent before the current process took the run over.
    pub seconds_before: f64,
}

/// A control run one generation at a time: [`train_search`] is
/// `while run.step(observer)? {}`; a caller that checkpoints owns that
/// loop, saves [`ControlRun::state`] between steps and continues from it
/// with [`ControlRun::resume`], which gives the run that was never
/// interrupted.
pub struct ControlRun<'a, E, G, S: ?Sized> {
    env: &'a E,
    params: &'a ControlParams,
    search: &'a mut S,
    state: RunState<G>,
    start: Instant,
}

impl<'a, E, G, S> ControlRun<'a, E, G, S>
where
    E: Environment + Clone + Sync,
    G: PolicyGenome,
    S: Search<G> + ?Sized,
{
    /// A run of `search` on `env` from its first generation: an error when
    /// the search's genomes do not fit the task.
    pub fn new(
        env: &'a E,
        params: &'a ControlParams,
        search: &'a mut S,
    ) -> Result<Self, ControlError> {
        let state = RunState {
            generation: 0,
            stats: ObsStats::new(env.observation_dim()),
            best: None,
            history: Vec::new(),
            held_out_returns: Vec::new(),
            env_steps: Vec::new(),
            solved_at: None,
            told: Vec::new(),
            summaries: Vec::new(),
            finished: false,
            seconds_before: 0.0,
        };
        Self::resume(env, params, search, state)
    }

    /// The run continued from `state`: `search` must be a fresh search made
    /// as the run's was (the same strategy, settings and seed); the fitness
    /// `state` told is told to it again. An error when the state does not
    /// fit the task or the search.
    pub fn resume(
        env: &'a E,
        params: &'a ControlParams,
        search: &'a mut S,
        state: RunState<G>,
    ) -> Result<Self, ControlError> {
        check_shapes(env, params.features, search.ask())?;
        let invalid = |reason: String| ControlError::InvalidParameter {
            name: "run state",
            reason,
        };
        if search.generation() != 0 {
            return Err(invalid(
                "the search has run already: resume with a fresh one".into(),
            ));
        }
        if !(state.seconds_before.is_finite() && state.seconds_before >= 0.0) {
            return Err(invalid(format!("{} seconds before", state.seconds_before)));
        }
        if state.stats.dim() != Some(env.observation_dim()) {
            return Err(invalid(format!(
                "its statistics are not of {}'s {} observation values",
                env.name(),
                env.observation_dim()
            )));
        }
        let n = state.generation;
        let lengths = [
            state.told.len(),
            state.history.len(),
            state.env_steps.len(),
            state.summaries.len(),
        ];
        let judged = params.held_out.is_empty() || state.held_out_returns.len() == n;
        if lengths.iter().any(|&l| l != n) || !judged {
            return Err(invalid(format!(
                "its records do not all have {n} generations"
            )));
        }
        for fitness in &state.told {
            search.tell(fitness)?;
        }
        Ok(Self {
            env,
            params,
            search,
            state,
            start: Instant::now(),
        })
    }

    /// What the run has done so far.
    pub fn state(&self) -> &RunState<G> {
        &self.state
    }

    /// Seconds since the run started, across processes.
    pub fn seconds(&self) -> f64 {
        self.state.seconds_before + self.start.elapsed().as_secs_f64()
    }

    /// Runs one generation, told to `observer`; `false` once a stop
    /// (generations, target, time, steps) has been met.
    pub fn step(&mut self, observer: &mut dyn Observer) -> Result<bool, ControlError> {
        if self.state.finished || self.state.generation >= self.params.generations {
            self.state.finished = true;
            return Ok(false);
        }
        let (env, params) = (self.env, self.params);
        let generation = self.state.generation;
        let dim = env.observation_dim();
        let normalizer = (params.normalize_observations && generation > 0)
            .then(|| self.state.stats.normalizer());
        let s = episode_seeds(params.seed, generation as u64, params.episodes);
        let scored = self
            .search
            .ask()
            .par_iter()
            .map(|g| {
                let mut actor = Actor::new(
                    g.policy(),
                    env.action_space(),
                    normalizer.clone(),
                    params.features,
                )
                .with_action_map(params.action_map);
                let mut seen = params.normalize_observations.then(|| ObsStats::new(dim));
                Ok((mean_return(env, &mut actor, &s, seen.as_mut())?, seen))
            })
            .collect::<Result<Vec<((f64, u64), Option<ObsStats>)>, ControlError>>()?;
        let returns: Vec<f64> = scored.iter().map(|((r, _), _)| *r).collect();
        let steps_so_far = self.state.env_steps.last().copied().unwrap_or(0)
            + scored.iter().map(|((_, n), _)| n).sum::<u64>();
        let best_i = plan_activations::argmax(&returns);
        self.search.tell(&returns)?;
        let summary = self.search.summary();
        let genome = self
            .search
            .recommend()
            .ok_or(EvolveError::EmptyPopulation)?;
        let candidate = Controller {
            genome,
            normalizer,
            features: params.features,
            action_map: params.action_map,
        };
        let held_out =
            (!params.held_out.is_empty()).then(|| candidate.evaluate(env, &params.held_out));
        let held_out = held_out.transpose()?;
        let record = GenerationRecord {
            generation,
            best_fitness: returns[best_i],
            mean_fitness: returns.iter().sum::<f64>() / returns.len() as f64,
            accuracy: 0.0,
            loss: 0.0,
            potentiation_len: candidate.genome.chromosomes().activations().len(),
            elapsed_seconds: self.seconds(),
        };
        observer.on_generation(&record);
        let seconds = self.seconds();
        let state = &mut self.state;
        state.history.push(record);
        state.env_steps.push(steps_so_far);
        state.generation += 1;
        let judged = held_out.unwrap_or(returns[best_i]);
        state.held_out_returns.extend(held_out);
        if state.best.as_ref().is_none_or(|(_, _, b)| judged > *b) {
            state.best = Some((candidate, returns[best_i], judged));
        }
        state.told.push(returns);
        state.summaries.push(
            summary
                .into_iter()
                .map(|(k, v)| (k.to_owned(), v))
                .collect(),
        );
        if params.target_return.is_some_and(|t| judged >= t) {
            state.solved_at = Some(generation);
            state.finished = true;
        } else if params
            .time_limit
            .is_some_and(|t| seconds >= t.as_secs_f64())
            || params.env_step_budget.is_some_and(|b| steps_so_far >= b)
        {
            state.finished = true;
        } else {
            if params.normalize_observations {
                // In genome order, whatever thread ran each rollout.
                scored
                    .iter()
                    .filter_map(|(_, s)| s.as_ref())
                    .for_each(|s| state.stats.merge(s));
            }
            state.finished = state.generation >= params.generations;
        }
        Ok(!state.finished)
    }

    /// The run's result: its best controller and its records.
    pub fn finish(self) -> Result<ControlResult<G>, ControlError> {
        self.state.into_result()
    }
}

impl<G> RunState<G> {
    /// The result of the run so far: its best controller and its records;
    /// an error before its first generation.
    pub fn into_result(self) -> Result<ControlResult<G>, ControlError> {
        let (best, best_return, _) = self.best.ok_or(EvolveError::EmptyPopulation)?;
        Ok(ControlResult {
            best,
            best_return,
            history: self.history,
            held_out_returns: self.held_out_returns,
            solved_at: self.solved_at,
            env_steps: self.env_steps,
            summaries: self.summaries,
        })
    }
}

/// Evolves PLAN policies (one weight row per action output, one column per
/// input: observation value, or product with `ObsFeatures::Quadratic`)
/// for `env`, from a random population.
pub fn train_control<E: Environment + Clone + Sync>(
    env: &E,
    params: &ControlParams,
    observer: &mut dyn Observer,
) -> Result<ControlResult<PlanGenome>, ControlError> {
    train_population(env, params, plan_population(env, params)?, observer)
}

/// [`train_control`]'s first population: random PLAN genomes for `env`,
/// drawn from the run's seed.
pub fn plan_population<E: Environment>(
    env: &E,
    params: &ControlParams,
) -> Result<Vec<PlanGenome>, ControlError> {
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let outputs = env.action_space().outputs();
    let inputs = params.features.dim(env.observation_dim());
    let population = (0..params.population)
        .map(|_| PlanGenome::random(outputs, inputs, &mut rng))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(population)
}

/// Evolves MLP policies with `hidden` units per hidden layer for `env`,
/// from random U(−1, 1) weights; each hidden layer starts with
/// `activation` (a random pool activation if `None`), which mutation may
/// change.
pub fn train_control_mlp<E: Environment + Clone + Sync>(
    env: &E,
    hidden: &[usize],
    activation: Option<Activation>,
    params: &ControlParams,
    observer: &mut dyn Observer,
) -> Result<ControlResult<MlpGenome>, ControlError> {
    let population = mlp_population(env, hidden, activation, params)?;
    train_population(env, params, population, observer)
}

/// [`train_control_mlp`]'s first population: random MLP genomes for
/// `env`, drawn from the run's seed.
pub fn mlp_population<E: Environment>(
    env: &E,
    hidden: &[usize],
    activation: Option<Activation>,
    params: &ControlParams,
) -> Result<Vec<MlpGenome>, ControlError> {
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let mut sizes = vec![params.features.dim(env.observation_dim())];
    sizes.extend(hidden);
    sizes.push(env.action_space().outputs());
    let activations = activation.map(|a| vec![a; hidden.len()]);
    let population = (0..params.population)
        .map(|_| MlpGenome::random(&sizes, activations.as_deref(), &mut rng))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(population)
}
