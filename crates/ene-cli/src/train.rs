//! Training runs from the flags: one run per seed, its log and its best
//! controller, with progress on stderr.

use ene_control::{
    ControlError, ControlParams, ControlResult, PolicyGenome, RunLog, SavedPolicy, TrainLog,
    train_control, train_control_mlp, train_search,
};
use ene_env::Environment;
use ene_evolve::{EvolveError, Genome};
use ene_train::{MlpGenome, Observer, PlanGenome};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::progress::Progress;
use crate::task::TaskDefaults;
use crate::train_args::{PolicyKind, SearchKind, TrainArgs};

/// A run's log and its best controller.
#[derive(Debug, Clone)]
pub struct Trained {
    /// The run's log.
    pub log: RunLog,
    /// Its best controller (chosen on the held-out episodes, if any).
    pub policy: SavedPolicy,
    /// The best controller's training return.
    pub best_return: f64,
}

/// The run of the best held-out return (the first of equals); `None` for
/// no runs.
pub fn best_run(runs: &[Trained]) -> Option<&Trained> {
    runs.iter().reduce(|a, b| {
        if b.log.best_held_out > a.log.best_held_out {
            b
        } else {
            a
        }
    })
}

/// How much a run reports on stderr.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verbosity {
    /// Nothing.
    Quiet,
    /// A progress bar on a terminal, one line a generation elsewhere, and
    /// each run's summary.
    Progress,
}

impl TrainArgs {
    /// The run's log of `result`, with its best controller's test return
    /// if the flags ask for a test.
    fn run_log<E: Environment + Clone + Sync, G: PolicyGenome + Sync>(
        &self,
        env: &E,
        seed: u64,
        result: &ControlResult<G>,
    ) -> Result<RunLog, ControlError> {
        let mut log = RunLog::new(seed, result);
        if self.test > 0 {
            let seeds: Vec<u64> = self.test_seeds().collect();
            // One episode a task, summed in seed order: the same mean on
            // any number of threads.
            let returns = seeds
                .par_iter()
                .map(|&s| result.best.evaluate(env, &[s]))
                .collect::<Result<Vec<f64>, _>>()?;
            log.test_return = Some(returns.iter().sum::<f64>() / returns.len() as f64);
        }
        Ok(log)
    }

    /// Trains on `env` with `params`, reporting as `verbosity` says.
    pub fn train<E: Environment + Clone + Sync>(
        &self,
        env: &E,
        params: &ControlParams,
        verbosity: Verbosity,
    ) -> Result<Trained, ControlError> {
        let mut progress = Progress::new(self, params.seed(), verbosity);
        let seed = params.seed();
        let inputs = params.features().dim(env.observation_dim());
        let outputs = env.action_space().outputs();
        let ene = matches!(self.search, SearchKind::Ene | SearchKind::EneReference);
        let trained = match self.policy {
            PolicyKind::Plan => {
                let r = if ene {
                    train_control(env, params, &mut progress)?
                } else {
                    let start = PlanGenome::new(
                        Matrix::zeros(outputs, inputs).map_err(EvolveError::from)?,
                        &Potentiation::linear(),
                    );
                    self.train_weights(env, params, start, &mut progress)?
                };
                Trained {
                    log: self.run_log(env, seed, &r)?,
                    best_return: r.best_return,
                    policy: SavedPolicy::Plan(r.best),
                }
            }
            PolicyKind::Mlp => {
                let r = if ene {
                    train_control_mlp(
                        env,
                        &self.hidden,
                        Some(Activation::Tanh),
                        params,
                        &mut progress,
                    )?
                } else {
                    let mut sizes = vec![inputs];
                    sizes.extend(&self.hidden);
                    sizes.push(outputs);
                    let tanh = vec![Activation::Tanh; self.hidden.len()];
                    let mut rng = ChaCha8Rng::seed_from_u64(0);
                    let mut start = MlpGenome::random(&sizes, Some(&tanh), &mut rng)?;
                    start.chromosomes_mut().zero_weights();
                    self.train_weights(env, params, start, &mut progress)?
                };
                Trained {
                    log: self.run_log(env, seed, &r)?,
                    best_return: r.best_return,
                    policy: SavedPolicy::Mlp(r.best),
                }
            }
        };
        progress.finish(&trained.log, self.test);
        Ok(trained)
    }

    /// A run of CMA-ES or ARS from `start` (its weights; its activations
    /// stay).
    fn train_weights<E: Environment + Clone + Sync, G: PolicyGenome + 'static>(
        &self,
        env: &E,
        params: &ControlParams,
        start: G,
        progress: &mut dyn Observer,
    ) -> Result<ControlResult<G>, ControlError> {
        let invalid = |reason: String| ControlError::InvalidParameter {
            name: "strategy",
            reason,
        };
        let mut search = self
            .search
            .weight_search(start, params.seed())
            .map_err(|e| invalid(e.to_string()))?
            .ok_or_else(|| invalid("ENE evolves a population, not a weight vector".into()))?;
        train_search(env, params, search.as_mut(), progress)
    }

    /// One run per seed of [`TrainArgs::run_seeds`] on `env`, the task's
    /// `defaults` where the flags are silent.
    pub fn train_all<E: Environment + Clone + Sync>(
        &self,
        env: &E,
        defaults: TaskDefaults,
        verbosity: Verbosity,
    ) -> Result<Vec<Trained>, ControlError> {
        self.run_seeds()
            .map(|seed| self.train(env, &self.params(seed, defaults)?, verbosity))
            .collect()
    }

    /// The log of `runs` of `task` (its name on the command line) on `env`.
    pub fn log(&self, task: &str, env: &str, runs: Vec<RunLog>) -> TrainLog {
        TrainLog {
            task: task.into(),
            env: env.into(),
            policy: match self.policy {
                PolicyKind::Plan => "plan".into(),
                PolicyKind::Mlp => "mlp".into(),
            },
            hidden: self.hidden.clone(),
            population: self.population,
            generations: self.generations,
            episodes: self.episodes,
            held_out: self.held_out,
            test: self.test,
            target: self.target,
            runs,
        }
    }
}
