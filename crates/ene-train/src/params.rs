//! The trainers' hyper-parameters: one builder for what every trainer
//! shares, with the PLAN-only and MLP-only options in their own types, so
//! that no option is silently ignored.
//!
//! [`TrainParams::plan`] and [`TrainParams::mlp`] start an unchecked
//! [`TrainParamsBuilder`] from the documented defaults; its `build()`
//! validates everything and returns the [`TrainParams`] that
//! [`train_plan`](crate::train_plan) and [`train_mlp`](crate::train_mlp)
//! take. The setters of the shared options exist for both; `mode` or
//! `potentiation` exist only on a PLAN builder, `hidden` only on an MLP one.

use ene_evolve::{EvolveError, EvolverParams};
use ene_fitness::WalsWeights;
use plan_activations::{Activation, Potentiation};
use serde::{Deserialize, Serialize};

use crate::error::TrainError;
use crate::plan_genome::PlanGenome;

/// How PLAN and ENE are combined (ALGORITHM.md §5).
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
    /// Every mode, in the order the docs present them.
    pub const ALL: [Mode; 4] = [
        Mode::Cumulative,
        Mode::Activations,
        Mode::Weights,
        Mode::WeightsFitStart,
    ];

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

impl std::fmt::Display for Mode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Mode {
    type Err = TrainError;
    fn from_str(s: &str) -> Result<Self, TrainError> {
        Mode::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| TrainError::InvalidParameter {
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

/// The options only PLAN training has (checked, inside a
/// [`TrainParams`]).
#[derive(Debug, Clone)]
pub struct PlanOptions {
    pub(crate) mode: Mode,
    pub(crate) potentiation: Potentiation,
    pub(crate) length_penalty: f64,
    pub(crate) start: Option<Vec<PlanGenome>>,
    start_genome: Option<PlanGenome>,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            mode: Mode::default(),
            potentiation: Potentiation::linear(),
            length_penalty: 0.0,
            start: None,
            start_genome: None,
        }
    }
}

impl PlanOptions {
    /// The mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The potentiation of the cumulative mode.
    pub fn potentiation(&self) -> &Potentiation {
        &self.potentiation
    }

    /// The fitness penalty per activation of a potentiation.
    pub fn length_penalty(&self) -> f64 {
        self.length_penalty
    }
}

/// The options only MLP training has (checked, inside a [`TrainParams`]):
/// the hidden layers.
#[derive(Debug, Clone, Default)]
pub struct MlpOptions {
    pub(crate) hidden: Vec<usize>,
    pub(crate) activations: Option<Vec<Activation>>,
}

impl MlpOptions {
    /// Units of each hidden layer, input side first.
    pub fn hidden(&self) -> &[usize] {
        &self.hidden
    }

    /// The starting activation of each hidden layer, when given (random
    /// pool activations otherwise).
    pub fn activations(&self) -> Option<&[Activation]> {
        self.activations.as_deref()
    }
}

/// Validated training parameters: the shared ones, and the PLAN-only
/// ([`PlanOptions`]) or MLP-only ([`MlpOptions`]) ones. Built by
/// [`TrainParams::plan`] or [`TrainParams::mlp`].
#[derive(Debug, Clone)]
pub struct TrainParams<K> {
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
    pub(crate) validation_fraction: Option<f64>,
    pub(crate) kind: K,
}

impl TrainParams<PlanOptions> {
    /// A builder for PLAN training with the defaults: mode
    /// weights-fit-start, population 26, 100 generations, the whole
    /// training set scored every generation, WALS 0.9/0.1, no targets, no
    /// early stop, seed 0, the evolver's defaults, standard scaling, no
    /// validation split, the linear potentiation (for the cumulative mode),
    /// no length penalty, generation 0 from the mode.
    ///
    /// ```
    /// use ene_train::{Mode, TrainParams};
    /// let params = TrainParams::plan().mode(Mode::Activations).generations(30).build()?;
    /// assert_eq!((params.mode(), params.population()), (Mode::Activations, 26));
    /// // A fit start needs one genome per pool activation.
    /// assert!(TrainParams::plan().population(10).build().is_err());
    /// # Ok::<(), ene_train::TrainError>(())
    /// ```
    pub fn plan() -> TrainParamsBuilder<PlanOptions> {
        TrainParamsBuilder::new(PlanOptions::default())
    }

    /// The mode.
    pub fn mode(&self) -> Mode {
        self.kind.mode
    }
}

impl TrainParams<MlpOptions> {
    /// A builder for MLP training with the shared defaults of
    /// [`TrainParams::plan`] and no hidden layer (set one with
    /// [`TrainParamsBuilder::hidden`]).
    ///
    /// ```
    /// use ene_train::TrainParams;
    /// use plan_activations::Activation;
    /// let params = TrainParams::mlp().hidden(vec![16]).hidden_activations(vec![Activation::Tanh]).build()?;
    /// assert_eq!(params.options().hidden(), [16]);
    /// // One activation per hidden layer.
    /// assert!(TrainParams::mlp().hidden(vec![16, 8]).hidden_activations(vec![Activation::Tanh]).build().is_err());
    /// # Ok::<(), ene_train::TrainError>(())
    /// ```
    pub fn mlp() -> TrainParamsBuilder<MlpOptions> {
        TrainParamsBuilder::new(MlpOptions::default())
    }
}

impl<K> TrainParams<K> {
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

    /// The PLAN-only or MLP-only options.
    pub fn options(&self) -> &K {
        &self.kind
    }

    /// The fraction of the scoring data drawn each generation (`None`: all).
    pub fn batch_fraction(&self) -> Option<f64> {
        self.batch_fraction
    }

    /// The WALS weights of accuracy and loss.
    pub fn wals(&self) -> WalsWeights {
        self.wals
    }

    /// The accuracy that stops a run, if any.
    pub fn target_accuracy(&self) -> Option<f64> {
        self.target_accuracy
    }

    /// The loss that stops a run, if any.
    pub fn target_loss(&self) -> Option<f64> {
        self.target_loss
    }

    /// Whether a run stops when the best accuracy stops improving.
    pub fn early_stop(&self) -> bool {
        self.early_stop
    }

    /// Whether a standard scaler is fitted and stored in the model.
    pub fn standardize(&self) -> bool {
        self.standardize
    }

    /// The held-out fraction fitness is scored on, if any.
    pub fn validation_fraction(&self) -> Option<f64> {
        self.validation_fraction
    }

    /// The evolver's parameters.
    pub fn evolver(&self) -> &EvolverParams {
        &self.evolver
    }
}

/// Unchecked training parameters; [`TrainParamsBuilder::build`] validates.
/// `K` is [`PlanOptions`] or [`MlpOptions`]: the setters that apply to
/// one kind of model only exist on its builder.
#[derive(Debug, Clone)]
pub struct TrainParamsBuilder<K> {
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
    validation_fraction: Option<f64>,
    kind: K,
}

impl<K> TrainParamsBuilder<K> {
    fn new(kind: K) -> Self {
        Self {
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
            validation_fraction: None,
            kind,
        }
    }

    plan_core::setters! {
        /// Genomes per generation: even, at least 2, and at least 26 with a fit
        /// start (default 26).
        population: usize => Some(population);

        /// Generation limit (default 100).
        generations: usize => generations;

        /// Score every generation on a stratified random fraction in (0, 1] of
        /// the scoring data, one draw per generation shared by all genomes.
        batch_fraction: f64 => Some(batch_fraction);
    }

    /// WALS weights of accuracy and loss (default 0.9 and 0.1).
    pub fn impacts(mut self, acc_impact: f64, loss_impact: f64) -> Self {
        self.acc_impact = acc_impact;
        self.loss_impact = loss_impact;
        self
    }

    plan_core::setters! {
        /// Stop when the best genome reaches this accuracy.
        target_accuracy: f64 => Some(target_accuracy);

        /// Stop when the best genome's loss is at most this.
        target_loss: f64 => Some(target_loss);

        /// Stop when the best accuracy did not improve between two generations.
        early_stop: bool => early_stop;

        /// Seed of every random draw (default 0).
        seed: u64 => seed;

        /// Evolver parameters (default: the paper's). In `activations` mode
        /// weight evolution is switched off whatever is given here.
        evolver: EvolverParams => evolver;

        /// Fit a standard scaler on the training data and store it in the model
        /// (default true).
        standardize: bool => standardize;

        /// Guard against overfitting: hold out this stratified fraction in
        /// (0, 1) of the training data and score fitness on it (the weights of
        /// `activations` mode are fitted on the rest). Off by default, as in the
        /// paper.
        validation_fraction: f64 => Some(validation_fraction);
    }

    /// Checks the shared options for a run whose population must be at
    /// least `min` (given `population` genomes to start from, if any).
    fn check<T>(
        self,
        kind: T,
        start: Option<usize>,
        min: usize,
    ) -> Result<TrainParams<T>, TrainError> {
        let invalid = |name, reason: String| -> Result<(), TrainError> {
            Err(TrainError::InvalidParameter { name, reason })
        };
        let wals = WalsWeights::new(self.acc_impact, self.loss_impact).map_err(|e| {
            TrainError::InvalidParameter {
                name: "impacts",
                reason: e.to_string(),
            }
        })?;
        let population = start.unwrap_or(self.population.unwrap_or(FIT_START_POPULATION));
        if population == 0 {
            return Err(EvolveError::EmptyPopulation.into());
        }
        if !population.is_multiple_of(2) {
            return Err(EvolveError::OddPopulation(population).into());
        }
        if population < min {
            invalid(
                "population",
                format!(
                    "a fit start needs one genome per pool activation: at least {min}, found {population}"
                ),
            )?;
        }
        let fraction = |name, v: Option<f64>, upper_open: bool| match v {
            Some(f) if !(f > 0.0 && (f < 1.0 || (!upper_open && f == 1.0))) => invalid(
                name,
                format!(
                    "must be in (0, 1{}, found {f}",
                    if upper_open { ")" } else { "]" }
                ),
            ),
            _ => Ok(()),
        };
        fraction("batch_fraction", self.batch_fraction, false)?;
        fraction("validation_fraction", self.validation_fraction, true)?;
        if let Some(a) = self.target_accuracy
            && !(0.0..=1.0).contains(&a)
        {
            invalid(
                "target_accuracy",
                format!("must be an accuracy in [0, 1], found {a}"),
            )?;
        }
        if let Some(l) = self.target_loss
            && !(l.is_finite() && l >= 0.0)
        {
            invalid(
                "target_loss",
                format!("must be finite and non-negative, found {l}"),
            )?;
        }
        Ok(TrainParams {
            population,
            generations: self.generations,
            batch_fraction: self.batch_fraction,
            wals,
            target_accuracy: self.target_accuracy,
            target_loss: self.target_loss,
            early_stop: self.early_stop,
            seed: self.seed,
            evolver: self.evolver,
            standardize: self.standardize,
            validation_fraction: self.validation_fraction,
            kind,
        })
    }
}

impl TrainParamsBuilder<PlanOptions> {
    plan_core::setters! {
        /// How PLAN and ENE are combined (default weights-fit-start).
        mode: Mode => kind.mode;

        /// The potentiation of the `cumulative` mode (default linear).
        potentiation: Potentiation => kind.potentiation;

        /// Guard against overfitting: subtract `penalty × potentiation length`
        /// from every genome's fitness, so long potentiations must earn their
        /// place (default 0, as in the paper).
        length_penalty: f64 => kind.length_penalty;

        /// Resume from a population (its size becomes the population size)
        /// instead of generation 0 of the mode. Genomes must fit the data's
        /// classes × features.
        start_population: Vec<PlanGenome> => Some(kind.start);

        /// Resume from one genome (a trained model's, say): generation 0 is
        /// `population` copies of it, which the evolver then varies. Like
        /// [`TrainParamsBuilder::start_population`], it replaces the mode's
        /// generation 0.
        start_genome: PlanGenome => Some(kind.start_genome);
    }

    /// Validates and returns the parameters.
    pub fn build(mut self) -> Result<TrainParams<PlanOptions>, TrainError> {
        let mut kind = std::mem::take(&mut self.kind);
        if let Some(g) = kind.start_genome.take() {
            if kind.start.is_some() {
                return Err(TrainError::InvalidParameter {
                    name: "start_genome",
                    reason: "give a start genome or a start population, not both".into(),
                });
            }
            let n = self.population.unwrap_or(FIT_START_POPULATION);
            kind.start = Some(vec![g; n]);
        }
        if self.generations == 0 && kind.mode != Mode::Cumulative {
            return Err(TrainError::InvalidParameter {
                name: "generations",
                reason: "must be at least 1".into(),
            });
        }
        if !(kind.length_penalty.is_finite() && kind.length_penalty >= 0.0) {
            return Err(TrainError::InvalidParameter {
                name: "length_penalty",
                reason: format!(
                    "must be finite and non-negative, found {}",
                    kind.length_penalty
                ),
            });
        }
        let min = if kind.mode.fit_start() && kind.start.is_none() {
            FIT_START_POPULATION
        } else {
            2
        };
        let start = kind.start.as_ref().map(Vec::len);
        let weight_evolve = kind.mode != Mode::Activations;
        let mut params = self.check(kind, start, min)?;
        if !weight_evolve {
            params.evolver = params.evolver.to_builder().weight_evolve(false).build()?;
        }
        Ok(params)
    }
}

impl TrainParamsBuilder<MlpOptions> {
    plan_core::setters! {
        /// Units of each hidden layer, input side first (default none: a
        /// single dense layer from features to classes).
        hidden: Vec<usize> => kind.hidden;

        /// The starting activation of each hidden layer (default: a random
        /// pool activation each); evolution may change them.
        hidden_activations: Vec<Activation> => Some(kind.activations);
    }

    /// Validates and returns the parameters.
    pub fn build(mut self) -> Result<TrainParams<MlpOptions>, TrainError> {
        let kind = std::mem::take(&mut self.kind);
        if let Some(at) = kind.hidden.iter().position(|&u| u == 0) {
            return Err(TrainError::InvalidParameter {
                name: "hidden",
                reason: format!("hidden layer {at} has no units"),
            });
        }
        if let Some(a) = &kind.activations
            && a.len() != kind.hidden.len()
        {
            return Err(TrainError::InvalidParameter {
                name: "hidden_activations",
                reason: format!(
                    "{} activations given for {} hidden layers",
                    a.len(),
                    kind.hidden.len()
                ),
            });
        }
        if self.generations == 0 {
            return Err(TrainError::InvalidParameter {
                name: "generations",
                reason: "must be at least 1".into(),
            });
        }
        self.check(kind, None, 2)
    }
}
