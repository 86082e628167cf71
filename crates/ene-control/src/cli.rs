//! The command line shared by the native-task `train` examples
//! (ene-mujoco's, ene-box2d's): the budget, the policy and the evolver's
//! settings as flags, turned into [`ControlParams`], and a run of them
//! with progress on stderr. Behind the `cli` feature (it needs clap).

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use clap::ValueEnum;
use ene_baselines::{Ars, ArsParams, BaselineError, CmaEs, CmaEsParams};
use ene_evolve::{
    BlockScale, Deviations, EvolveError, EvolverParams, FitnessShaping, Genome, Recombination,
    Search, Strategy, WeightMutation,
};
use ene_train::{GenerationRecord, MlpGenome, PlanGenome};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use rayon::prelude::*;

use crate::action_map::ActionMap;
use crate::controller::Controller;
use crate::error::ControlError;
use crate::policy::PolicyGenome;
use crate::run_log::{RunLog, TrainLog};
use crate::trainer::{
    ControlParams, ControlResult, train_control, train_control_mlp, train_search,
};
use ene_env::{Action, Environment};

/// Held-out seeds start here, far from the training seeds.
pub const HELD_OUT_START: u64 = 1_000_000;

/// Test seeds start here, far from the training and held-out seeds.
pub const TEST_START: u64 = 2_000_000;

/// The policy a run evolves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PolicyKind {
    /// PLAN: no hidden layer.
    Plan,
    /// An MLP with `--hidden` tanh units per hidden layer.
    Mlp,
}

/// How outputs become actions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MapKind {
    /// `tanh`, scaled to the bounds.
    Tanh,
    /// The reference's division by the largest magnitude.
    MaxAbs,
}

/// The evolver's selection preset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Selection {
    /// `normal_selective`.
    #[value(name = "normal-selective")]
    Normal,
    /// `less_selective`.
    #[value(name = "less-selective")]
    Less,
    /// `more_selective`.
    #[value(name = "more-selective")]
    More,
}

/// The search strategy of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SearchKind {
    /// ENE, our operators.
    Ene,
    /// ENE with the reference's operator semantics (docs/DEVIATIONS.md
    /// #7, #8, #10, #11 and #15 off).
    EneReference,
    /// CMA-ES from zero weights (σ₀ 0.5, Hansen's default λ); PLAN's
    /// potentiation fixed at linear.
    Cmaes,
    /// ARS V1-t (V2-t with normalised observations) from zero weights:
    /// 8 directions, the best 4, α 0.02, ν 0.03; PLAN's potentiation fixed
    /// at linear.
    Ars,
}

impl SearchKind {
    /// The weight-vector search of this kind from `start` (its weights; its
    /// activations stay), with the settings the comparisons use: CMA-ES at
    /// its defaults, ARS with the best 4 of 8 directions. `None` for the
    /// ENE kinds, which evolve a population instead.
    pub fn weight_search<G: Genome + 'static>(
        self,
        start: G,
        seed: u64,
    ) -> Result<Option<Box<dyn Search<G>>>, BaselineError> {
        Ok(match self {
            SearchKind::Ene | SearchKind::EneReference => None,
            SearchKind::Cmaes => Some(Box::new(CmaEs::new(
                start,
                CmaEsParams::builder().seed(seed).build()?,
            )?)),
            SearchKind::Ars => Some(Box::new(Ars::new(
                start,
                ArsParams::builder().top(4).seed(seed).build()?,
            )?)),
        })
    }
}

/// A task's defaults where the flags say nothing.
#[derive(Debug, Clone, Copy)]
pub struct TaskDefaults {
    /// The action map.
    pub action_map: ActionMap,
    /// Whether observations are normalised.
    pub normalize: bool,
    /// The probability of appending an activation (mutation and
    /// crossover).
    pub activation_add_prob: f64,
}

impl Default for TaskDefaults {
    fn default() -> Self {
        Self {
            action_map: ActionMap::Tanh,
            normalize: true,
            activation_add_prob: 0.5,
        }
    }
}

/// The flags of a `train` example.
#[derive(Debug, Clone, clap::Args)]
pub struct TrainArgs {
    /// The policy.
    #[arg(long, value_enum, default_value = "plan")]
    pub policy: PolicyKind,
    /// Hidden units per layer of the MLP policy.
    #[arg(long, value_delimiter = ',', default_value = "16")]
    pub hidden: Vec<usize>,
    /// Runs, with seeds `first_seed`, `first_seed + 1`, …
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// The first seed.
    #[arg(long, default_value_t = 0)]
    pub first_seed: u64,
    /// Genomes per generation.
    #[arg(long, default_value_t = 50)]
    pub population: usize,
    /// The generation budget.
    #[arg(long, default_value_t = 100)]
    pub generations: usize,
    /// Episodes per genome per generation (the same seeds for all).
    #[arg(long, default_value_t = 1)]
    pub episodes: usize,
    /// Held-out episodes on which each generation's best is judged.
    #[arg(long, default_value_t = 10)]
    pub held_out: u64,
    /// Fresh episodes on which each run's best controller is tested at
    /// the end. The held-out episodes chose it, so its held-out return
    /// is somewhat optimistic; the test is not (0: no test).
    #[arg(long, default_value_t = 0)]
    pub test: u64,
    /// Stop a run when its held-out return reaches this.
    #[arg(long)]
    pub target: Option<f64>,
    /// Stop a run after the generation that ends past this many seconds.
    #[arg(long)]
    pub seconds: Option<f64>,
    /// Stop a run after the generation whose rollouts bring its
    /// environment steps to this many (an equal budget for comparisons).
    #[arg(long)]
    pub steps: Option<u64>,
    /// The search strategy (the evolver's flags apply to ENE only).
    #[arg(long, value_enum, default_value = "ene")]
    pub search: SearchKind,
    /// How outputs become actions (default: the task's).
    #[arg(long, value_enum)]
    pub action_map: Option<MapKind>,
    /// Normalise observations with running statistics (default: the
    /// task's).
    #[arg(long)]
    pub normalize: Option<bool>,
    /// The evolver's selection preset.
    #[arg(long, value_enum, default_value = "more-selective")]
    pub strategy: Selection,
    /// Switches these of our deviations off (docs/DEVIATIONS.md numbers,
    /// comma-separated: 7, 8, 10, 11, 15), for ablations; `--search
    /// ene-reference` switches them all off.
    #[arg(long, value_delimiter = ',')]
    pub without: Vec<u32>,
    /// Switches these of our deviations on, after `--without`: with
    /// `--search ene-reference`, the reference's semantics plus these.
    #[arg(long, value_delimiter = ',')]
    pub with: Vec<u32>,
    /// Scale crossover blocks by a parent's fitness relative to the
    /// generation's best (`BlockScale::RelativeToBest`) instead of by its
    /// normalised fitness, which is below 0.5 for every genome when every
    /// return is negative.
    #[arg(long)]
    pub relative_blocks: bool,
    /// The evolver's weight mutations: threshold / normalised fitness
    /// elements per mutant (16 is the reference's; a few suit a matrix of
    /// few weights, such as LunarLander's 2×8).
    #[arg(long, default_value_t = 16.0)]
    pub weight_mutate_threshold: f64,
    /// Mutate weights by Gaussian perturbation of this step (σ at the
    /// middle normalised fitness; `WeightMutation::Perturb`) instead of
    /// the paper's uniform redraws.
    #[arg(long)]
    pub sigma: Option<f64>,
    /// The probability that a mutant is a copy of a bad genome (default:
    /// the selection preset's).
    #[arg(long)]
    pub bad_mutation_prob: Option<f64>,
    /// With `--sigma`: a fixed step instead of the success rule's.
    #[arg(long)]
    pub fixed_sigma: bool,
    /// Make every child the good half's mean weighted by rank, moved by a
    /// Gaussian step starting at this σ and adapted over the run
    /// (`Recombination::Weighted`), instead of the paper's crossover of
    /// two parents; with `--sigma`, mutants' steps are scaled alike
    /// (give `--fixed-sigma`).
    #[arg(long)]
    pub recombine: Option<f64>,
    /// Normalise fitness by rank (`FitnessShaping::Ranks`) instead of the
    /// paper's `(f + M) / 2M`.
    #[arg(long)]
    pub ranks: bool,
    /// The evolver's probability of mutating activations.
    #[arg(long, default_value_t = 0.5)]
    pub activation_mutate_prob: f64,
    /// The evolver's probabilities of appending an activation, in
    /// mutation and in crossover (default: the task's).
    #[arg(long)]
    pub activation_add_prob: Option<f64>,
    /// Where the runs' curves go, as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// A run's log and its best controller.
#[derive(Debug, Clone)]
pub enum Trained {
    /// A PLAN run.
    Plan(RunLog, Controller<PlanGenome>),
    /// An MLP run.
    Mlp(RunLog, Controller<MlpGenome>),
}

impl Trained {
    /// The run's log.
    pub fn log(&self) -> &RunLog {
        match self {
            Trained::Plan(log, _) | Trained::Mlp(log, _) => log,
        }
    }
}

impl TrainArgs {
    /// The seeds of the runs.
    pub fn run_seeds(&self) -> Range<u64> {
        self.first_seed..self.first_seed + self.seeds
    }

    /// The held-out episode seeds.
    pub fn held_out_seeds(&self) -> Range<u64> {
        HELD_OUT_START..HELD_OUT_START + self.held_out
    }

    /// The test episode seeds.
    pub fn test_seeds(&self) -> Range<u64> {
        TEST_START..TEST_START + self.test
    }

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

    /// The evolver's deviations: the search's, less those of `--without`,
    /// plus those of `--with`.
    fn deviations(&self) -> Result<Deviations, EvolveError> {
        let base = if self.search == SearchKind::EneReference {
            Deviations::REFERENCE
        } else {
            Deviations::OURS
        };
        let switches = self.without.iter().map(|&n| (n, false));
        let mut switches = switches.chain(self.with.iter().map(|&n| (n, true)));
        switches.try_fold(base, |d, (n, on)| d.switched(n, on))
    }

    /// The parameters of the run of `seed`, the task's `defaults` where
    /// the flags are silent.
    pub fn params(&self, seed: u64, defaults: TaskDefaults) -> Result<ControlParams, ControlError> {
        let mut builder = ControlParams::builder()
            .population(self.population)
            .generations(self.generations)
            .episodes(self.episodes)
            .seed(seed)
            .held_out(self.held_out_seeds());
        if let Some(t) = self.target {
            builder = builder.target_return(t);
        }
        if let Some(s) = self.seconds {
            builder = builder.time_limit(Duration::from_secs_f64(s));
        }
        if let Some(n) = self.steps {
            builder = builder.env_step_budget(n);
        }
        let map = match self.action_map {
            Some(MapKind::MaxAbs) => ActionMap::MaxAbs,
            Some(MapKind::Tanh) => ActionMap::Tanh,
            None => defaults.action_map,
        };
        let strategy = match self.strategy {
            Selection::Normal => Strategy::NormalSelective,
            Selection::Less => Strategy::LessSelective,
            Selection::More => Strategy::MoreSelective,
        };
        let add = self
            .activation_add_prob
            .unwrap_or(defaults.activation_add_prob);
        let mut evolver = EvolverParams::builder().strategy(strategy);
        if let Some(p) = self.bad_mutation_prob {
            evolver = evolver.bad_mutation_prob(p);
        }
        let evolver = evolver
            .weight_mutate_threshold(self.weight_mutate_threshold)
            .activation_mutate_prob(self.activation_mutate_prob)
            .activation_add_prob(add)
            .activation_selection_add_prob(add)
            .deviations(self.deviations()?)
            .block_scale(if self.relative_blocks {
                BlockScale::RelativeToBest
            } else {
                BlockScale::Fitness
            })
            .weight_mutation(match self.sigma {
                Some(sigma) => WeightMutation::Perturb {
                    sigma,
                    adaptive: !self.fixed_sigma,
                },
                None => WeightMutation::Redraw,
            })
            .fitness_shaping(if self.ranks {
                FitnessShaping::Ranks
            } else {
                FitnessShaping::MaxAbs
            })
            .recombination(match self.recombine {
                Some(sigma) => Recombination::Weighted { sigma },
                None => Recombination::Pairs,
            })
            .build()?;
        builder
            .action_map(map)
            .normalize_observations(self.normalize.unwrap_or(defaults.normalize))
            .evolver(evolver)
            .build()
    }

    /// Trains on `env` with `params`, printing each generation's best
    /// training return to stderr, and the run's summary at the end.
    pub fn train<E: Environment + Clone + Sync>(
        &self,
        env: &E,
        params: &ControlParams,
    ) -> Result<Trained, ControlError> {
        let start = Instant::now();
        let mut progress = |r: &GenerationRecord| {
            eprintln!(
                "  generation {:>3}: best training return {:>9.1} ({:.0} s)",
                r.generation,
                r.best_fitness,
                start.elapsed().as_secs_f64()
            );
        };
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
                Trained::Plan(self.run_log(env, seed, &r)?, r.best)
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
                Trained::Mlp(self.run_log(env, seed, &r)?, r.best)
            }
        };
        let log = trained.log();
        eprintln!(
            "seed {seed}: best held-out return {:.1} in {:.0} s{}{}",
            log.best_held_out,
            log.seconds,
            log.solved_generation
                .map(|g| format!(", target reached at generation {g}"))
                .unwrap_or_default(),
            log.test_return
                .map(|t| format!("; its test return {t:.1} on {} fresh episodes", self.test))
                .unwrap_or_default()
        );
        Ok(trained)
    }

    /// A run of CMA-ES or ARS from `start` (its weights; its activations
    /// stay).
    fn train_weights<E: Environment + Clone + Sync, G: PolicyGenome + 'static>(
        &self,
        env: &E,
        params: &ControlParams,
        start: G,
        progress: &mut dyn ene_train::Observer,
    ) -> Result<ControlResult<G>, ControlError> {
        let invalid = |reason: String| ControlError::InvalidParameter {
            name: "search",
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
    ) -> Result<Vec<Trained>, ControlError> {
        self.run_seeds()
            .map(|seed| self.train(env, &self.params(seed, defaults)?))
            .collect()
    }

    /// The log of `runs` of `task` (the example's name for it) on `env`.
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

/// Seconds per generation of `generations` generations of PLAN genomes on
/// `env` with `params`, all threads: the throughput examples' measure of
/// a generation.
pub fn seconds_per_generation<E: Environment + Clone + Sync>(
    env: &E,
    params: &ControlParams,
) -> Result<f64, ControlError> {
    let start = Instant::now();
    train_control(env, params, &mut ene_train::Silent)?;
    Ok(start.elapsed().as_secs_f64() / params.generations().max(1) as f64)
}

/// Writes `value` as JSON to `path` atomically (plan-io's atomic write).
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> std::io::Result<()> {
    let bytes = serde_json::to_vec_pretty(value).map_err(std::io::Error::other)?;
    plan_io::write_atomic(path, &bytes)
}

/// Steps per second of `threads` copies of `env`, each stepping for
/// `seconds` with the action `policy` writes for each observation
/// (episodes reset as they end): the throughput examples' measure.
pub fn steps_per_second<E: Environment + Clone + Sync>(
    env: &E,
    seconds: f64,
    threads: usize,
    policy: impl Fn(&[f32], &mut [f32]) + Sync,
) -> Result<f64, ControlError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| ControlError::InvalidParameter {
            name: "threads",
            reason: e.to_string(),
        })?;
    let start = Instant::now();
    let total = pool.install(|| {
        (0..threads)
            .into_par_iter()
            .map(|t| {
                let mut env = env.clone();
                let mut obs = vec![0.0f32; env.observation_dim()];
                let mut action = vec![0.0f32; env.action_space().outputs()];
                env.reset(t as u64, &mut obs)?;
                let mut n = 0u64;
                while start.elapsed().as_secs_f64() < seconds {
                    for _ in 0..100 {
                        policy(&obs, &mut action);
                        let step = env.step(Action::Continuous(&action), &mut obs)?;
                        n += 1;
                        if step.terminated || step.truncated {
                            env.reset(n, &mut obs)?;
                        }
                    }
                }
                Ok::<u64, ControlError>(n)
            })
            .try_reduce(|| 0, |a, b| Ok(a + b))
    })?;
    Ok(total as f64 / start.elapsed().as_secs_f64())
}

#[cfg(test)]
mod tests {
    use clap::Parser;

    use super::*;
    use ene_classic::CartPole;

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        train: TrainArgs,
    }

    fn args(extra: &[&str]) -> TrainArgs {
        let base = "train --population 10 --generations 3 --held-out 3".split(' ');
        Flags::parse_from(base.chain(extra.iter().copied())).train
    }

    #[test]
    fn the_test_return_is_the_best_controllers_mean_on_fresh_seeds() {
        let env = CartPole::new();
        let args = args(&["--test", "4"]);
        let trained = args.train_all(&env, TaskDefaults::default()).unwrap();
        let Trained::Plan(log, best) = &trained[0] else {
            panic!("a PLAN run")
        };
        let seeds: Vec<u64> = args.test_seeds().collect();
        assert_eq!(seeds, (TEST_START..TEST_START + 4).collect::<Vec<_>>());
        assert!(seeds.iter().all(|s| !args.held_out_seeds().contains(s)));
        let each: f64 = seeds
            .iter()
            .map(|&s| best.evaluate(&env, &[s]).unwrap())
            .sum();
        assert_eq!(log.test_return, Some(each / 4.0));
        assert_eq!(args.log("cartpole", env.name(), vec![log.clone()]).test, 4);
    }

    #[test]
    fn without_a_test_the_log_has_no_test_return_and_reads_as_before() {
        let env = CartPole::new();
        let trained = args(&[]).train_all(&env, TaskDefaults::default()).unwrap();
        let log = trained[0].log();
        assert_eq!(log.test_return, None);
        let json = serde_json::to_string(log).unwrap();
        assert!(!json.contains("test_return"), "{json}");
        // A log written before the field existed still reads.
        let read: RunLog = serde_json::from_str(&json).unwrap();
        assert_eq!(&read, log);
    }

    #[test]
    fn without_switches_off_the_numbered_deviations_of_the_search() {
        let deviations = |extra: &[&str]| {
            let p = args(extra).params(0, TaskDefaults::default())?;
            Ok::<_, ControlError>(p.evolver().deviations())
        };
        assert_eq!(deviations(&[]).unwrap(), Deviations::OURS);
        let ablated = Deviations {
            scaled_blocks: false,
            full_range_cuts: false,
            ..Deviations::OURS
        };
        assert_eq!(deviations(&["--without", "7,15"]).unwrap(), ablated);
        let reference = deviations(&["--search", "ene-reference"]).unwrap();
        assert_eq!(reference, Deviations::REFERENCE);
        let plus_10 = deviations(&["--search", "ene-reference", "--with", "10"]).unwrap();
        let expected = Deviations {
            mutate_copies: true,
            ..Deviations::REFERENCE
        };
        assert_eq!(plus_10, expected);
        let err = deviations(&["--without", "9"]).unwrap_err().to_string();
        assert!(err.contains("#9 is not a switchable deviation"), "{err}");
    }
}
