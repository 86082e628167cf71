//! Training runs from the flags: one run per seed, its log and its best
//! controller, with progress on stderr and, for a run directory,
//! checkpoints between generations from which a run resumes exactly.

use std::time::Instant;

use ene_control::{
    ControlParams, ControlResult, ControlRun, RunLog, SavedPolicy, TrainLog, mlp_population,
    plan_population,
};
use ene_env::Environment;
use ene_evolve::{AskTell, EvolveError, Genome, Search};
use ene_train::{MlpGenome, PlanGenome, Silent};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::checkpoint::{Checkpoint, Kept, SavedRun};
use crate::error::CliError;
use crate::progress::Progress;
use crate::run_dir::RunDir;
use crate::train_args::{PolicyKind, TrainArgs};
use ene_tasks::TaskDefaults;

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

/// A run directory kept as the runs go: a checkpoint every `every`
/// generations or `seconds` seconds, whichever comes first, and at the end
/// of each run; the directory's files are redrawn from it each time.
pub struct Keeping<'a> {
    dir: &'a RunDir,
    checkpoint: Checkpoint,
    every: usize,
    seconds: f64,
    last: Instant,
    drawn: Option<Instant>,
}

/// The curve is redrawn at most this often while a run goes (and always
/// at a run's end): drawing costs more than the rest of a checkpoint.
const REDRAW_SECONDS: f64 = 10.0;

impl<'a> Keeping<'a> {
    /// Keeps `dir`, continuing from `checkpoint`.
    pub fn new(dir: &'a RunDir, checkpoint: Checkpoint, every: usize, seconds: f64) -> Self {
        Self {
            dir,
            checkpoint,
            every,
            seconds,
            last: Instant::now(),
            drawn: None,
        }
    }

    /// The saved run of `seed`, if the checkpoint has one.
    fn saved(&self, seed: u64) -> Option<&SavedRun> {
        self.checkpoint.runs.iter().find(|r| r.seed == seed)
    }

    fn due(&self, generation: usize) -> bool {
        generation.is_multiple_of(self.every.max(1))
            || self.last.elapsed().as_secs_f64() >= self.seconds
    }

    /// Records `run` (replacing its seed's earlier record), saves the
    /// checkpoint and redraws the directory's files.
    fn keep<E: Environment>(
        &mut self,
        run: SavedRun,
        args: &TrainArgs,
        task: &str,
        env: &E,
    ) -> Result<(), CliError> {
        match self.checkpoint.runs.iter_mut().find(|r| r.seed == run.seed) {
            Some(r) => *r = run,
            None => self.checkpoint.runs.push(run),
        }
        self.checkpoint.save(&self.dir.checkpoint())?;
        let ended = self.checkpoint.runs.last().is_some_and(|r| r.finished);
        let stale = self
            .drawn
            .is_none_or(|d| d.elapsed().as_secs_f64() >= REDRAW_SECONDS);
        self.redraw(args, task, env, ended || stale)?;
        self.last = Instant::now();
        Ok(())
    }

    /// Rewrites the directory's files from the checkpoint (the curve too
    /// if `draw`): after every checkpoint, and when a command finds every
    /// run finished, so that a kill between a checkpoint and its files
    /// leaves nothing stale once the run is resumed.
    fn redraw<E: Environment>(
        &mut self,
        args: &TrainArgs,
        task: &str,
        env: &E,
        draw: bool,
    ) -> Result<(), CliError> {
        let runs = self
            .checkpoint
            .runs
            .iter()
            .map(|r| args.trained(r, &self.dir.checkpoint()))
            .collect::<Result<Vec<_>, _>>()?;
        let log = args.log(
            task,
            env.name(),
            runs.iter().map(|t| t.log.clone()).collect(),
        );
        self.dir
            .write(env, &args.strategy_name(), &runs, &log, draw)?;
        if draw {
            self.drawn = Some(Instant::now());
        }
        Ok(())
    }
}

impl TrainArgs {
    /// The test return of `result`'s best controller on the test seeds, if
    /// the flags ask for a test.
    fn test_return<E: Environment + Clone + Sync, G: Kept + Sync>(
        &self,
        env: &E,
        result: &ControlResult<G>,
    ) -> Result<Option<f64>, CliError> {
        if self.test == 0 {
            return Ok(None);
        }
        let seeds: Vec<u64> = self.test_seeds().collect();
        // One episode a task, summed in seed order: the same mean on any
        // number of threads.
        let returns = seeds
            .par_iter()
            .map(|&s| result.best.evaluate(env, &[s]))
            .collect::<Result<Vec<f64>, _>>()?;
        Ok(Some(returns.iter().sum::<f64>() / returns.len() as f64))
    }

    /// One run per seed of [`TrainArgs::run_seeds`] on `env`, the task's
    /// `defaults` where the flags are silent.
    pub fn train_all<E: Environment + Clone + Sync>(
        &self,
        env: &E,
        defaults: TaskDefaults,
        verbosity: Verbosity,
    ) -> Result<Vec<Trained>, CliError> {
        self.train_kept(env, defaults, verbosity, "", None)
    }

    /// [`TrainArgs::train_all`], keeping a run directory if `keeping`:
    /// the runs its checkpoint has finished are read back, an unfinished
    /// one resumes, and the others run. `task` names the task in the log.
    pub fn train_kept<E: Environment + Clone + Sync>(
        &self,
        env: &E,
        defaults: TaskDefaults,
        verbosity: Verbosity,
        task: &str,
        mut keeping: Option<&mut Keeping<'_>>,
    ) -> Result<Vec<Trained>, CliError> {
        let mut runs = Vec::new();
        for seed in self.run_seeds() {
            let saved = keeping.as_deref().and_then(|k| k.saved(seed)).cloned();
            let trained = match (&saved, keeping.as_deref()) {
                (Some(r), Some(k)) if r.finished => self.trained(r, &k.dir.checkpoint())?,
                _ => {
                    let params = self.params(seed, defaults)?;
                    let mut run = Run {
                        args: self,
                        env,
                        params: &params,
                        saved: saved.as_ref(),
                        keeping: keeping.as_deref_mut(),
                        task,
                        verbosity,
                    };
                    match self.policy {
                        PolicyKind::Plan => run.go::<PlanGenome>()?,
                        PolicyKind::Mlp => run.go::<MlpGenome>()?,
                    }
                }
            };
            runs.push(trained);
        }
        // A command that ran a run to its end redrew everything after its
        // last checkpoint; one that only read finished runs back has not.
        if let Some(k) = keeping.filter(|k| k.drawn.is_none()) {
            k.redraw(self, task, env, true)?;
        }
        Ok(runs)
    }

    /// A saved, finished run as [`Trained`] (of this command's policy kind).
    fn trained(&self, run: &SavedRun, path: &std::path::Path) -> Result<Trained, CliError> {
        match self.policy {
            PolicyKind::Plan => run.trained::<PlanGenome>(path),
            PolicyKind::Mlp => run.trained::<MlpGenome>(path),
        }
    }

    /// The fresh search of the run with `params`: ENE over a random
    /// population, or CMA-ES / ARS from zero weights (PLAN's potentiation
    /// fixed at linear; the MLP's hidden activations at tanh).
    fn search<E: Environment, G: StartGenome>(
        &self,
        env: &E,
        params: &ControlParams,
    ) -> Result<Box<dyn Search<G>>, CliError> {
        let start = G::zero(self, env, params)?;
        match self.search.weight_search(start, params.seed()) {
            Ok(Some(search)) => Ok(search),
            Ok(None) => {
                let population = G::population(self, env, params)?;
                let search = AskTell::new(population, params.evolver().clone(), params.seed())
                    .map_err(ene_control::ControlError::from)?;
                Ok(Box::new(search))
            }
            Err(e) => Err(CliError::Invalid {
                name: "--strategy",
                reason: e.to_string(),
            }),
        }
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
            generations: self.generation_budget(),
            episodes: self.episodes,
            held_out: self.held_out,
            test: self.test,
            target: self.target,
            runs,
        }
    }
}

/// A genome kind a run starts from.
trait StartGenome: Kept + Genome + Sync {
    /// ENE's first population.
    fn population<E: Environment>(
        args: &TrainArgs,
        env: &E,
        params: &ControlParams,
    ) -> Result<Vec<Self>, CliError>;
    /// CMA-ES's and ARS's start: zero weights.
    fn zero<E: Environment>(
        args: &TrainArgs,
        env: &E,
        params: &ControlParams,
    ) -> Result<Self, CliError>;
}

impl StartGenome for PlanGenome {
    fn population<E: Environment>(
        _: &TrainArgs,
        env: &E,
        params: &ControlParams,
    ) -> Result<Vec<Self>, CliError> {
        Ok(plan_population(env, params)?)
    }

    fn zero<E: Environment>(
        _: &TrainArgs,
        env: &E,
        params: &ControlParams,
    ) -> Result<Self, CliError> {
        let inputs = params.features().dim(env.observation_dim());
        let outputs = env.action_space().outputs();
        let zeros = Matrix::zeros(outputs, inputs).map_err(EvolveError::from);
        let zeros = zeros.map_err(ene_control::ControlError::from)?;
        Ok(PlanGenome::new(zeros, &Potentiation::linear()))
    }
}

impl StartGenome for MlpGenome {
    fn population<E: Environment>(
        args: &TrainArgs,
        env: &E,
        params: &ControlParams,
    ) -> Result<Vec<Self>, CliError> {
        Ok(mlp_population(
            env,
            &args.hidden,
            Some(Activation::Tanh),
            params,
        )?)
    }

    fn zero<E: Environment>(
        args: &TrainArgs,
        env: &E,
        params: &ControlParams,
    ) -> Result<Self, CliError> {
        let mut sizes = vec![params.features().dim(env.observation_dim())];
        sizes.extend(&args.hidden);
        sizes.push(env.action_space().outputs());
        let tanh = vec![Activation::Tanh; args.hidden.len()];
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let mut start = MlpGenome::random(&sizes, Some(&tanh), &mut rng)
            .map_err(ene_control::ControlError::from)?;
        start.chromosomes_mut().zero_weights();
        Ok(start)
    }
}

/// One run of a command: what it needs between its generations.
struct Run<'a, 'k, E> {
    args: &'a TrainArgs,
    env: &'a E,
    params: &'a ControlParams,
    saved: Option<&'a SavedRun>,
    keeping: Option<&'a mut Keeping<'k>>,
    task: &'a str,
    verbosity: Verbosity,
}

impl<E: Environment + Clone + Sync> Run<'_, '_, E> {
    /// Runs (or resumes) the run to its end.
    fn go<G: StartGenome>(&mut self) -> Result<Trained, CliError> {
        let (args, env, params) = (self.args, self.env, self.params);
        let seed = params.seed();
        let mut search = args.search::<E, G>(env, params)?;
        let progress = Progress::new(args, seed, self.verbosity);
        let mut run = match (self.saved, self.keeping.as_deref()) {
            (Some(saved), Some(k)) => {
                let state = saved.state::<G>(&k.dir.checkpoint())?;
                progress.resuming(&state);
                ControlRun::resume(env, params, search.as_mut(), state)?
            }
            _ => ControlRun::new(env, params, search.as_mut())?,
        };
        while run.step(&mut Silent)? {
            progress.update(run.state());
            if let Some(k) = self.keeping.as_deref_mut()
                && k.due(run.state().generation)
            {
                let saved = SavedRun::of(seed, run.state(), run.seconds(), None, env)?;
                k.keep(saved, args, self.task, env)?;
            }
        }
        let (state, seconds) = (run.state().clone(), run.seconds());
        let result = run.finish()?;
        let mut log = RunLog::new(seed, &result);
        log.test_return = args.test_return(env, &result)?;
        progress.finish(&log, args.test);
        if let Some(k) = self.keeping.as_deref_mut() {
            let saved = SavedRun::of(seed, &state, seconds, log.test_return, env)?;
            k.keep(saved, args, self.task, env)?;
        }
        Ok(Trained {
            log,
            best_return: result.best_return,
            policy: G::save(result.best),
        })
    }
}
