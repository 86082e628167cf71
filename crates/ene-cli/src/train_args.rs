//! The flags of `ene train`: the budget, the policy, the search and the
//! evolver's settings, turned into [`ControlParams`].

use std::ops::Range;
use std::path::PathBuf;
use std::time::Duration;

use clap::ValueEnum;
use ene_baselines::{Ars, ArsParams, BaselineError, CmaEs, CmaEsParams};
use ene_control::{ControlError, ControlParams};
use ene_evolve::{
    BlockScale, Deviations, EvolveError, EvolverParams, FitnessShaping, Genome, Recombination,
    Search, Strategy, WeightMutation,
};
use serde::{Deserialize, Serialize};

use ene_tasks::TaskDefaults;

/// Held-out seeds start here, far from the training seeds.
pub const HELD_OUT_START: u64 = 1_000_000;

/// Test seeds start here, far from the training and held-out seeds.
pub const TEST_START: u64 = 2_000_000;

/// The generation budget of a run that no other budget bounds.
pub const DEFAULT_GENERATIONS: usize = 100;

/// The seeds of `n` held-out episodes.
pub fn held_out_range(n: u64) -> Range<u64> {
    HELD_OUT_START..HELD_OUT_START + n
}

/// The policy a run evolves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
pub enum PolicyKind {
    /// PLAN: no hidden layer.
    Plan,
    /// An MLP with `--hidden` tanh units per hidden layer.
    Mlp,
}

/// How outputs become actions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
pub enum MapKind {
    /// `tanh`, scaled to the bounds.
    Tanh,
    /// The reference's division by the largest magnitude.
    MaxAbs,
}

/// The evolver's selection preset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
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
///
/// A run directory's `command.json` names it; the names of earlier
/// builds (`Ene` for the paper's operators, `EneRecombine` for today's
/// default) still read as what they meant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
pub enum SearchKind {
    /// ENE as this project ships it (docs/ENE.md): fitness by rank,
    /// children of the good half's weighted mean in mirrored pairs,
    /// mutants of the good half, Gaussian steps adapted over the run down
    /// to a floor, potentiations of bounded length (DEVIATIONS.md #16–#19,
    /// #21, #22; `EvolverParams::builder().recombine()`);
    /// the evolver's flags override its parts. `ene-recombine` is its
    /// name from before it became the default.
    #[value(name = "ene", alias = "ene-recombine")]
    #[serde(rename = "ene", alias = "EneRecombine")]
    Ene,
    /// The paper's ENE: crossover of two parents, uniform redraws,
    /// fitness normalised by `(f + M) / 2M`, with our deviations
    /// (DEVIATIONS.md #7–#15).
    #[value(name = "ene-paper")]
    #[serde(rename = "ene-paper", alias = "Ene")]
    EnePaper,
    /// The paper's ENE with the reference's operator semantics
    /// (DEVIATIONS.md #7, #8, #10, #11 and #15 off).
    #[value(name = "ene-reference")]
    #[serde(rename = "ene-reference", alias = "EneReference")]
    EneReference,
    /// CMA-ES from zero weights (σ₀ 0.5, Hansen's default λ); PLAN's
    /// potentiation fixed at linear.
    #[serde(rename = "cmaes", alias = "Cmaes")]
    Cmaes,
    /// ARS V1-t (V2-t with normalised observations) from zero weights:
    /// 8 directions, the best 4, α 0.02, ν 0.03; PLAN's potentiation fixed
    /// at linear.
    #[serde(rename = "ars", alias = "Ars")]
    Ars,
}

impl SearchKind {
    /// Its name, as `--strategy` spells it.
    pub fn name(self) -> String {
        self.to_possible_value()
            .map_or_else(String::new, |v| v.get_name().to_owned())
    }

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
            SearchKind::Ene | SearchKind::EnePaper | SearchKind::EneReference => None,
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

/// What a `command.json` without `mirrored` (or `pairwise`) ran: the
/// builds that wrote it had no mirrored steps (or pairwise selection).
fn off_in_older_builds() -> Option<bool> {
    Some(false)
}

/// What a `command.json` without `min_step` ran: the builds that wrote
/// it let the adapted step fall to 10⁻³ of its first size.
fn floor_of_older_builds() -> Option<f64> {
    Some(1e-3)
}

/// What a `command.json` without `max_activations` ran: the builds that
/// wrote it let potentiations grow without bound (0).
fn unbounded_in_older_builds() -> Option<usize> {
    Some(0)
}

/// The flags of `ene train`.
#[derive(Debug, Clone, clap::Args, Serialize, Deserialize)]
pub struct TrainArgs {
    /// The policy.
    #[arg(long, value_enum, default_value = "plan")]
    pub policy: PolicyKind,
    /// Hidden units per layer of the MLP policy.
    #[arg(long, value_delimiter = ',', default_value = "16")]
    pub hidden: Vec<usize>,
    /// Runs, with seeds `--seed`, `--seed` + 1, …
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
    /// The (first) run's seed.
    #[arg(long = "seed", alias = "first-seed", default_value_t = 0)]
    pub first_seed: u64,
    /// Genomes per generation.
    #[arg(long, default_value_t = 50)]
    pub population: usize,
    /// The generation budget (default: 100, or none when `--steps`,
    /// `--seconds` or `--minutes` bound the run).
    #[arg(long)]
    pub generations: Option<usize>,
    /// Episodes per genome per generation (the same seeds for all): more
    /// make each return less a matter of luck (the paper's HalfCheetah
    /// runs take 1).
    #[arg(long, default_value_t = 3)]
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
    /// Stop a run after the generation that ends past this many seconds
    /// (wall-clock: a busier machine gets fewer generations; `--steps` and
    /// `--generations` give the same run anywhere).
    #[arg(long)]
    pub seconds: Option<f64>,
    /// `--seconds`, in minutes.
    #[arg(long, conflicts_with = "seconds")]
    pub minutes: Option<f64>,
    /// Stop a run after the generation whose rollouts bring its
    /// environment steps to this many (an equal budget for comparisons).
    #[arg(long)]
    pub steps: Option<u64>,
    /// The search strategy (the evolver's flags apply to the ENE kinds
    /// only).
    #[arg(long = "strategy", value_enum, default_value = "ene")]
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
    pub selection: Selection,
    /// Switches these of our deviations off (docs/DEVIATIONS.md numbers,
    /// comma-separated: 7, 8, 10, 11, 15), for ablations; `--strategy
    /// ene-reference` switches them all off.
    #[arg(long, value_delimiter = ',')]
    pub without: Vec<u32>,
    /// Switches these of our deviations on, after `--without`: with
    /// `--strategy ene-reference`, the reference's semantics plus these.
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
    /// Weighted recombination's children in mirrored pairs: child 2k + 1
    /// takes child 2k's step negated (docs/DEVIATIONS.md #19; default:
    /// on for `--strategy ene`, whose preset it is part of, and off
    /// otherwise; on needs `--recombine` or `--strategy ene`). A run
    /// directory written before they were the default reads as it ran:
    /// off.
    #[arg(long, num_args = 0..=1, default_missing_value = "true")]
    #[serde(default = "off_in_older_builds")]
    pub mirrored: Option<bool>,
    /// With mirrored pairs, the mean and the step's path take only the
    /// better child of a pair whose two children both made the good half
    /// (docs/DEVIATIONS.md #20; default off). A run directory written
    /// before the switch reads as it ran: off.
    #[arg(long, num_args = 0..=1, default_missing_value = "true")]
    #[serde(default = "off_in_older_builds")]
    pub pairwise: Option<bool>,
    /// The least the adapted step may fall to, as a fraction of its first
    /// size (docs/DEVIATIONS.md #21; default 0.1 for `--strategy ene`,
    /// 0.001 otherwise). A run directory written before the flag reads
    /// as it ran: 0.001.
    #[arg(long)]
    #[serde(default = "floor_of_older_builds")]
    pub min_step: Option<f64>,
    /// The most activations a PLAN policy's potentiation may grow to
    /// (docs/DEVIATIONS.md #22; 0: no bound, the paper's; default 25 for
    /// `--strategy ene`, 0 otherwise). A run directory written before the
    /// flag reads as it ran: 0.
    #[arg(long)]
    #[serde(default = "unbounded_in_older_builds")]
    pub max_activations: Option<usize>,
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

impl TrainArgs {
    /// The seeds of the runs.
    pub fn run_seeds(&self) -> Range<u64> {
        self.first_seed..self.first_seed + self.seeds
    }

    /// The held-out episode seeds.
    pub fn held_out_seeds(&self) -> Range<u64> {
        held_out_range(self.held_out)
    }

    /// The generations a run may take: `--generations`, else 100 unless
    /// another budget bounds the run (`None`: no generation budget).
    pub fn generation_budget(&self) -> Option<usize> {
        match self.generations {
            Some(n) => Some(n),
            None if self.steps.is_some() || self.time_budget().is_some() => None,
            None => Some(DEFAULT_GENERATIONS),
        }
    }

    /// `--seconds` or `--minutes`, in seconds.
    pub fn time_budget(&self) -> Option<f64> {
        self.seconds.or(self.minutes.map(|m| m * 60.0))
    }

    /// The strategy's name, as `--strategy` spells it.
    pub fn strategy_name(&self) -> String {
        self.search.name()
    }

    /// The test episode seeds.
    pub fn test_seeds(&self) -> Range<u64> {
        TEST_START..TEST_START + self.test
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
            .generations(self.generation_budget().unwrap_or(usize::MAX))
            .episodes(self.episodes)
            .seed(seed)
            .held_out(self.held_out_seeds());
        if let Some(t) = self.target {
            builder = builder.target_return(t);
        }
        if let Some(s) = self.time_budget() {
            let limit =
                Duration::try_from_secs_f64(s).map_err(|e| ControlError::InvalidParameter {
                    name: "seconds",
                    reason: format!("{s}: {e}"),
                })?;
            builder = builder.time_limit(limit);
        }
        if let Some(n) = self.steps {
            builder = builder.env_step_budget(n);
        }
        let map = self.action_map.map_or(defaults.action_map, MapKind::map);
        let strategy = match self.selection {
            Selection::Normal => Strategy::NormalSelective,
            Selection::Less => Strategy::LessSelective,
            Selection::More => Strategy::MoreSelective,
        };
        let add = self
            .activation_add_prob
            .unwrap_or(defaults.activation_add_prob);
        // Our default's settings where the flags are silent; the paper's
        // otherwise.
        let candidate = self.search == SearchKind::Ene;
        let mut evolver = EvolverParams::builder().strategy(strategy);
        if candidate {
            evolver = evolver.recombine();
        }
        if let Some(p) = self.bad_mutation_prob {
            evolver = evolver.bad_mutation_prob(p);
        }
        evolver = evolver
            .weight_mutate_threshold(self.weight_mutate_threshold)
            .activation_mutate_prob(self.activation_mutate_prob)
            .activation_add_prob(add)
            .activation_selection_add_prob(add)
            .deviations(self.deviations()?)
            .block_scale(if self.relative_blocks {
                BlockScale::RelativeToBest
            } else {
                BlockScale::Fitness
            });
        match (self.sigma, candidate) {
            (Some(sigma), _) => {
                evolver = evolver.weight_mutation(WeightMutation::Perturb {
                    sigma,
                    adaptive: !self.fixed_sigma,
                });
            }
            (None, false) => evolver = evolver.weight_mutation(WeightMutation::Redraw),
            (None, true) => {}
        }
        if self.ranks {
            evolver = evolver.fitness_shaping(FitnessShaping::Ranks);
        } else if !candidate {
            evolver = evolver.fitness_shaping(FitnessShaping::MaxAbs);
        }
        match (self.recombine, candidate) {
            (Some(sigma), _) => {
                evolver = evolver.recombination(Recombination::Weighted { sigma });
            }
            (None, false) => evolver = evolver.recombination(Recombination::Pairs),
            (None, true) => {}
        }
        if let Some(mirrored) = self.mirrored {
            evolver = evolver.mirrored_steps(mirrored);
        }
        if let Some(pairwise) = self.pairwise {
            evolver = evolver.pairwise_selection(pairwise);
        }
        if let Some(floor) = self.min_step {
            evolver = evolver.min_step_scale(floor);
        }
        if let Some(cap) = self.max_activations {
            evolver = evolver.max_activations((cap > 0).then_some(cap));
        }
        let evolver = evolver.build()?;
        builder
            .action_map(map)
            .normalize_observations(self.normalize.unwrap_or(defaults.normalize))
            .evolver(evolver)
            .build()
    }
}
