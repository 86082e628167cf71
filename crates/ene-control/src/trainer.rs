//! Training control policies with the ENE evolver (ask/tell underneath).

use std::time::Instant;

use ene_evolve::{AskTell, EvolveError, EvolverParams, GenerationRecord, Observer, PlanGenome};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::env::Environment;
use crate::policy::PlanPolicy;

/// Parameters of a control run.
#[derive(Debug, Clone)]
pub struct ControlParams {
    /// Genomes per generation (even).
    pub population: usize,
    /// Generation limit.
    pub generations: usize,
    /// Episodes per genome per generation (the same seeds for every genome
    /// of a generation).
    pub episodes: usize,
    /// Seed of the run.
    pub seed: u64,
    /// Stop when the best genome's mean return reaches this.
    pub target_return: Option<f64>,
    /// Evolver parameters.
    pub evolver: EvolverParams,
}

impl Default for ControlParams {
    fn default() -> Self {
        Self {
            population: 50,
            generations: 100,
            episodes: 3,
            seed: 0,
            target_return: None,
            evolver: EvolverParams::default(),
        }
    }
}

/// The outcome of a control run.
#[derive(Debug, Clone)]
pub struct ControlResult {
    /// The genome of the best mean return seen.
    pub best: PlanGenome,
    /// Its mean return, on the episodes it was scored on.
    pub best_return: f64,
    /// One record per generation: fitness is the mean episode return
    /// (accuracy and loss do not apply to control and are 0).
    pub history: Vec<GenerationRecord>,
}

/// The return of one episode of `policy` from `seed`.
pub fn episode_return<E: Environment>(
    env: &mut E,
    policy: &mut PlanPolicy,
    seed: u64,
    obs: &mut [f32],
) -> f64 {
    env.reset(seed, obs);
    let mut total = 0.0;
    for _ in 0..env.max_steps() {
        let step = env.step(policy.act(obs), obs);
        total += step.reward;
        if step.terminated || step.truncated {
            break;
        }
    }
    total
}

/// The mean return of `genome` over episodes started from `seeds`.
pub fn evaluate<E: Environment + Clone>(env: &E, genome: &PlanGenome, seeds: &[u64]) -> f64 {
    let mut env = env.clone();
    let mut policy = PlanPolicy::new(genome, env.action_space());
    let mut obs = vec![0.0f32; env.observation_dim()];
    let total: f64 = seeds
        .iter()
        .map(|&s| episode_return(&mut env, &mut policy, s, &mut obs))
        .sum();
    total / seeds.len().max(1) as f64
}

/// Episode seeds of a generation, the same for every genome.
fn seeds(run: u64, generation: u64, episodes: usize) -> Vec<u64> {
    (0..episodes as u64)
        .map(|e| run.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (generation << 20) ^ e)
        .collect()
}

/// Evolves PLAN policies (one weight row per action output, one column per
/// observation value) for `env`. Rollouts of a generation run in parallel;
/// the run is the same for a seed on any number of threads.
pub fn train_control<E: Environment + Clone + Sync>(
    env: &E,
    params: &ControlParams,
    observer: &mut dyn Observer,
) -> Result<ControlResult, EvolveError> {
    let start = Instant::now();
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let (outputs, features) = (env.action_space().outputs(), env.observation_dim());
    let population: Vec<PlanGenome> = (0..params.population)
        .map(|_| PlanGenome::random(outputs, features, &mut rng))
        .collect();
    let mut search = AskTell::new(population, params.evolver.clone(), params.seed)?;
    let mut history = Vec::new();
    for generation in 0..params.generations {
        let s = seeds(params.seed, generation as u64, params.episodes);
        let returns: Vec<f64> = search
            .ask()
            .par_iter()
            .map(|g| evaluate(env, g, &s))
            .collect();
        let (best, best_i) =
            returns.iter().enumerate().fold(
                (f64::MIN, 0),
                |(b, bi), (i, &r)| if r > b { (r, i) } else { (b, bi) },
            );
        let record = GenerationRecord {
            generation,
            best_fitness: best,
            mean_fitness: returns.iter().sum::<f64>() / returns.len() as f64,
            accuracy: 0.0,
            loss: 0.0,
            potentiation_len: search.ask()[best_i].potentiation().len(),
            elapsed_seconds: start.elapsed().as_secs_f64(),
        };
        observer.on_generation(&record);
        history.push(record);
        search.tell(&returns)?;
        if params.target_return.is_some_and(|t| best >= t) {
            break;
        }
    }
    let (best, best_return) = search
        .best()
        .map(|(g, f)| (g.clone(), f))
        .ok_or(EvolveError::EmptyPopulation)?;
    Ok(ControlResult {
        best,
        best_return,
        history,
    })
}
