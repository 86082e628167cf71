//! The training driver's hyper-parameters: a validated builder.

use ene_fitness::WalsWeights;
use plan_activations::{Activation, Potentiation};
use serde::{Deserialize, Serialize};

use crate::error::EvolveError;
use crate::params::EvolverParams;
use crate::plan_genome::PlanGenome;

/// How PLAN and ENE are combined (SPEC §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Mode {
    /// The plain cumulative fit with the given potentiation; no evolution.
    Cumulative,
    /// ENE evolves the potentiation; the weights are the cumulative fit of
    /// each genome's potentiation, refitted every generation.
    Activations,
    /// ENE evolves weights (random start) and potentiation.
    Weights,
    /// ENE evolves weights and potentiation, generation 0 being the
    /// cumulative fit of every pool activation (the reference's default).
    #[default]
    WeightsFitStart,
}

impl Mode {
    /// The mode's name as the CLI and reports spell it.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Cumulative => "cumulative",
            Mode::Activations => "activations",
            Mode::Weights => "weights",
            Mode::WeightsFitStart => "weights-fit-start",
        }
    }

    /// Whether generation 0 is one cumulative fit per pool activation.
    pub(crate) fn fit_start(self) -> bool {
        matches!(self, Mode::Activations | Mode::WeightsFitStart)
    }
}

impl std::str::FromStr for Mode {
    type Err = EvolveError;
    fn from_str(s: &str) -> Result<Self, EvolveError> {
        [
            Mode::Cumulative,
            Mode::Activations,
            Mode::Weights,
            Mode::WeightsFitStart,
        ]
        .into_iter()
        .find(|m| m.name() == s)
        .ok_or_else(|| EvolveError::InvalidParameter {
            name: "mode",
            reason: format!(
                "unknown mode `{s}`; valid: cumulative, activations, weights, weights-fit-start"
            ),
        })
    }
}

/// Smallest population of a fit start: one genome per pool activation,
/// rounded up to even.
pub const FIT_START_POPULATION: usize = Activation::ALL.len().next_multiple_of(2);

/// Validated training parameters. Build with [`TrainParams::builder`].
#[derive(Debug, Clone)]
pub struct TrainParams {
    pub(crate) mode: Mode,
    pub(crate) population: usize,
    pub(crate) generations: usize,
    pub(crate) batch_fraction: Option<f64>,
    pub(crate) wals: WalsWeights,
    pub(crate) target_accuracy: Option<f64>,
    pub(crate) target_loss: Option<f64>,
    pub(crate) early_stop: bool,
    pub(crate) seed: u64,
    pub(crate) evolver: EvolverParams,
    pub(crate) standardize: bool,
    pub(crate) potentiation: Potentiation,
    pub(crate) validation_fraction: Option<f64>,
    pub(crate) length_penalty: f64,
    pub(crate) start: Option<Vec<PlanGenome>>,
}

impl TrainParams {
    /// A builder with the defaults: mode weights-fit-start, population 26,
    /// 100 generations, the whole training set scored every generation,
    /// WALS 0.9/0.1, no targets, no early stop, seed 0, the evolver's
    /// defaults, standard scaling, no validation split, no length penalty.
    pub fn builder() -> TrainParamsBuilder {
        TrainParamsBuilder::default()
    }

    /// The mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Genomes per generation.
    pub fn population(&self) -> usize {
        self.population
    }

    /// Generation limit.
    pub fn generations(&self) -> usize {
        self.generations
    }

    /// The seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }
}

/// Builder of [`TrainParams`]; [`TrainParamsBuilder::build`] validates.
#[derive(Debug, Clone)]
pub struct TrainParamsBuilder {
    mode: Mode,
    population: Option<usize>,
    generations: usize,
    batch_fraction: Option<f64>,
    acc_impact: f64,
    loss_impact: f64,
    target_accuracy: Option<f64>,
    target_loss: Option<f64>,
    early_stop: bool,
    seed: u64,
    evolver: EvolverParams,
    standardize: bool,
    potentiation: Potentiation,
    validation_fraction: Option<f64>,
    length_penalty: f64,
    start: Option<Vec<PlanGenome>>,
    start_genome: Option<PlanGenome>,
}

impl Default for TrainParamsBuilder {
    fn default() -> Self {
        Self {
            mode: Mode::default(),
            population: None,
            generations: 100,
            batch_fraction: None,
            acc_impact: 0.9,
            loss_impact: 0.1,
            target_accuracy: None,
            target_loss: None,
            early_stop: false,
            seed: 0,
            evolver: EvolverParams::default(),
            standardize: true,
            potentiation: Potentiation::linear(),
            validation_fraction: None,
            length_penalty: 0.0,
            start: None,
            start_genome: None,
        }
    }
}

impl TrainParamsBuilder {
    /// How PLAN and ENE are combined (default weights-fit-start).
    pub fn mode(mut self, mode: Mode) -> Self {
        self.mode = mode;
        self
    }

    /// Genomes per generation: even, at least 2, and at least 26 with a fit
    /// start (default 26).
    pub fn population(mut self, n: usize) -> Self {
        self.population = Some(n);
        self
    }

    /// Generation limit (default 100).
    pub fn generations(mut self, n: usize) -> Self {
        self.generations = n;
        self
    }

    /// Score every generation on a stratified random fraction in (0, 1] of
    /// the scoring data, one draw per generation shared by all genomes.
    pub fn batch_fraction(mut self, fraction: f64) -> Self {
        self.batch_fraction = Some(fraction);
        self
    }

    /// WALS weights of accuracy and loss (default 0.9 and 0.1).
    pub fn impacts(mut self, acc_impact: f64, loss_impact: f64) -> Self {
        self.acc_impact = acc_impact;
        self.loss_impact = loss_impact;
        self
    }

    /// Stop when the best genome reaches this accuracy.
    pub fn target_accuracy(mut self, acc: f64) -> Self {
        self.target_accuracy = Some(acc);
        self
    }

    /// Stop when the best genome's loss is at most this.
    pub fn target_loss(mut self, loss: f64) -> Self {
        self.target_loss = Some(loss);
        self
    }

    /// Stop when the best accuracy did not improve between two generations.
    pub fn early_stop(mut self, on: bool) -> Self {
        self.early_stop = on;
        self
    }

    /// Seed of every random draw (default 0).
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Evolver parameters (default: the paper's). In `activations` mode
    /// weight evolution is switched off whatever is given here.
    pub fn evolver(mut self, params: EvolverParams) -> Self {
        self.evolver = params;
        self
    }

    /// Fit a standard scaler on the training data and store it in the model
    /// (default true).
    pub fn standardize(mut self, on: bool) -> Self {
        self.standardize = on;
        self
    }

    /// The potentiation of the `cumulative` mode (default linear).
    pub fn potentiation(mut self, potentiation: Potentiation) -> Self {
        self.potentiation = potentiation;
        self
    }

    /// Guard against overfitting: hold out this stratified fraction in
    /// (0, 1) of the training data and score fitness on it (the weights of
    /// `activations` mode are fitted on the rest). Off by default, as in the
    /// paper.
    pub fn validation_fraction(mut self, fraction: f64) -> Self {
        self.validation_fraction = Some(fraction);
        self
    }

    /// Guard against overfitting: subtract `penalty × potentiation length`
    /// from every genome's fitness, so long potentiations must earn their
    /// place (default 0).
    pub fn length_penalty(mut self, penalty: f64) -> Self {
        self.length_penalty = penalty;
        self
    }

    /// Resume from a population (its size becomes the population size)
    /// instead of generation 0 of the mode. Genomes must fit the data's
    /// classes × features.
    pub fn start_population(mut self, population: Vec<PlanGenome>) -> Self {
        self.start = Some(population);
        self
    }

    /// Resume from one genome (a trained model's, say): generation 0 is
    /// `population` copies of it, which the evolver then varies. Like
    /// [`TrainParamsBuilder::start_population`], it replaces the mode's
    /// generation 0.
    pub fn start_genome(mut self, genome: PlanGenome) -> Self {
        self.start_genome = Some(genome);
        self
    }

    /// Validates and returns the parameters.
    pub fn build(mut self) -> Result<TrainParams, EvolveError> {
        if let Some(g) = self.start_genome.take() {
            if self.start.is_some() {
                return Err(EvolveError::InvalidParameter {
                    name: "start_genome",
                    reason: "give a start genome or a start population, not both".into(),
                });
            }
            let n = self.population.unwrap_or(FIT_START_POPULATION);
            self.start = Some(vec![g; n]);
        }
        let wals = WalsWeights::new(self.acc_impact, self.loss_impact).map_err(|e| {
            EvolveError::InvalidParameter {
                name: "impacts",
                reason: e.to_string(),
            }
        })?;
        let min = if self.mode.fit_start() && self.start.is_none() {
            FIT_START_POPULATION
        } else {
            2
        };
        let population = match &self.start {
            Some(p) => p.len(),
            None => self.population.unwrap_or(FIT_START_POPULATION),
        };
        if population == 0 {
            return Err(EvolveError::EmptyPopulation);
        }
        if !population.is_multiple_of(2) {
            return Err(EvolveError::OddPopulation(population));
        }
        if population < min {
            return Err(EvolveError::InvalidParameter {
                name: "population",
                reason: format!(
                    "a fit start needs one genome per pool activation: at least {min}, found {population}"
                ),
            });
        }
        if self.generations == 0 && self.mode != Mode::Cumulative {
            return Err(EvolveError::InvalidParameter {
                name: "generations",
                reason: "must be at least 1".into(),
            });
        }
        let fraction = |name, v: Option<f64>, upper_open: bool| match v {
            Some(f) if !(f > 0.0 && (f < 1.0 || (!upper_open && f == 1.0))) => {
                Err(EvolveError::InvalidParameter {
                    name,
                    reason: format!(
                        "must be in (0, 1{}, found {f}",
                        if upper_open { ")" } else { "]" }
                    ),
                })
            }
            _ => Ok(()),
        };
        fraction("batch_fraction", self.batch_fraction, false)?;
        fraction("validation_fraction", self.validation_fraction, true)?;
        if let Some(a) = self.target_accuracy
            && !(0.0..=1.0).contains(&a)
        {
            return Err(EvolveError::Probability {
                name: "target_accuracy",
                value: a,
            });
        }
        if let Some(l) = self.target_loss
            && !(l.is_finite() && l >= 0.0)
        {
            return Err(EvolveError::InvalidParameter {
                name: "target_loss",
                reason: format!("must be finite and non-negative, found {l}"),
            });
        }
        if !(self.length_penalty.is_finite() && self.length_penalty >= 0.0) {
            return Err(EvolveError::InvalidParameter {
                name: "length_penalty",
                reason: format!(
                    "must be finite and non-negative, found {}",
                    self.length_penalty
                ),
            });
        }
        let mut evolver = self.evolver;
        if self.mode == Mode::Activations {
            evolver.weight_evolve = false;
        }
        Ok(TrainParams {
            mode: self.mode,
            population,
            generations: self.generations,
            batch_fraction: self.batch_fraction,
            wals,
            target_accuracy: self.target_accuracy,
            target_loss: self.target_loss,
            early_stop: self.early_stop,
            seed: self.seed,
            evolver,
            standardize: self.standardize,
            potentiation: self.potentiation,
            validation_fraction: self.validation_fraction,
            length_penalty: self.length_penalty,
            start: self.start,
        })
    }
}
