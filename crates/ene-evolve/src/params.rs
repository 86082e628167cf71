//! The evolver's hyper-parameters: a builder with the paper's defaults,
//! validated when built.

use plan_activations::Activation;
use serde::{Deserialize, Serialize};

use crate::error::EvolveError;

/// How the first parent of each child is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum ParentPolicy {
    /// Always the best genome (the default).
    #[default]
    Aggressive,
    /// The i-th genome of the good half, for child i.
    Explorer,
}

/// Presets of the two selection probabilities (the paper's and the
/// reference's values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Strategy {
    /// bad_selection_prob 0.25, bad_mutation_prob 0.70.
    NormalSelective,
    /// bad_selection_prob 0.50, bad_mutation_prob 0.60.
    LessSelective,
    /// bad_selection_prob 0.10, bad_mutation_prob 0.85 (the default).
    #[default]
    MoreSelective,
}

impl Strategy {
    /// (bad_selection_prob, bad_mutation_prob).
    pub fn probabilities(self) -> (f64, f64) {
        match self {
            Strategy::NormalSelective => (0.25, 0.70),
            Strategy::LessSelective => (0.50, 0.60),
            Strategy::MoreSelective => (0.10, 0.85),
        }
    }
}

/// What the crossover block's cut points are scaled by, when they are
/// (with probability `fitness_bias`, and [`Deviations::scaled_blocks`] on).
///
/// `nf = (f + M) / 2M` puts every genome below 0.5 when every fitness is
/// negative (a control task's costs: Pusher, Pendulum), so
/// [`BlockScale::Fitness`] then shrinks even the best parent's blocks to
/// about a quarter of their area; [`BlockScale::RelativeToBest`] measures
/// a parent against the generation's best instead.
///
/// ```
/// use ene_evolve::{BlockScale, EvolverParams};
/// let p = EvolverParams::builder().block_scale(BlockScale::RelativeToBest).build()?;
/// assert_eq!(p.block_scale(), BlockScale::RelativeToBest);
/// assert_eq!(BlockScale::RelativeToBest.factor(0.2, 0.4), 0.5);
/// assert_eq!(BlockScale::Fitness.factor(0.2, 0.4), 0.2);
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum BlockScale {
    /// The undominant parent's normalised fitness `nf_u` (ALGORITHM.md §4; the
    /// default).
    #[default]
    Fitness,
    /// `nf_u / nf_best`, the best genome's normalised fitness of the
    /// generation: a parent as good as the best passes on a full-size
    /// block, the worst of a generation whose `M` is its `|f|` nothing.
    /// The same as `Fitness` whenever the best fitness is also the
    /// largest `|f|` (every fitness ≥ 0: accuracies, CartPole).
    RelativeToBest,
}

impl BlockScale {
    /// The factor for an undominant parent of normalised fitness `nf_u` in
    /// a generation whose best has `nf_best`, in [0, 1].
    pub fn factor(self, nf_u: f64, nf_best: f64) -> f64 {
        let f = match self {
            BlockScale::Fitness => nf_u,
            // nf_best is 0 only where every fitness is −M, which
            // normalises to 0.5 for all; guarded all the same.
            BlockScale::RelativeToBest if nf_best > 0.0 => nf_u / nf_best,
            BlockScale::RelativeToBest => 1.0,
        };
        f.clamp(0.0, 1.0)
    }
}

/// How a mutant's weights change (docs/DEVIATIONS.md #16).
///
/// The paper's mutation gives `⌊threshold / nf⌋` uniformly drawn
/// positions fresh U(−1, 1) values: a weak genome is nearly remade, the
/// best still loses about `threshold` weights outright. That moves far but
/// cannot refine a good genome. [`WeightMutation::Perturb`] adds Gaussian
/// noise to every weight instead, as the simple GA of Such et al. (2017)
/// and random search (Mania et al., 2018) do, keeping the paper's rule
/// that the fitter a genome, the smaller its change.
///
/// ```
/// use ene_evolve::{EvolverParams, WeightMutation};
/// let s = WeightMutation::Perturb { sigma: 0.05, adaptive: true };
/// let p = EvolverParams::builder().weight_mutation(s).build()?;
/// assert_eq!(p.weight_mutation(), s);
/// // The best genome moves half as far as the median one, the worst twice as far:
/// assert_eq!((s.sigma(1.0), s.sigma(0.5), s.sigma(0.0)), (0.025, 0.05, 0.1));
/// let zero = WeightMutation::Perturb { sigma: 0.0, adaptive: false };
/// assert!(EvolverParams::builder().weight_mutation(zero).build().is_err());
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum WeightMutation {
    /// The paper's: `⌊weight_mutate_threshold / nf⌋` positions redrawn
    /// from U(−1, 1) (the default).
    #[default]
    Redraw,
    /// Every weight moves by `σ_g·N(0, 1)`, with `σ_g = s · sigma · 2^(1 − 2·nf)`
    /// for a genome of normalised fitness `nf`: half the step for the
    /// best, the step at the middle, twice it for the worst. `s` is 1, or
    /// with `adaptive` the evolver's success rule: after each generation
    /// `s` grows when more than a fifth of the mutants beat the genome
    /// they were made from, and shrinks when fewer do (Rechenberg's 1/5
    /// rule), so steps are long while long steps pay and fine when only
    /// fine ones do.
    Perturb {
        /// The step of a genome of normalised fitness 0.5 (at `s` = 1).
        sigma: f64,
        /// Whether the success rule scales the steps over the run.
        adaptive: bool,
    },
}

impl WeightMutation {
    /// [`WeightMutation::Perturb`]'s step for a genome of normalised
    /// fitness `nf` at `s` = 1 (0 for [`WeightMutation::Redraw`], which
    /// has none).
    pub fn sigma(self, nf: f64) -> f64 {
        match self {
            WeightMutation::Redraw => 0.0,
            WeightMutation::Perturb { sigma, .. } => {
                sigma * (1.0 - 2.0 * nf.clamp(0.0, 1.0)).exp2()
            }
        }
    }
}

/// How the crossover half of a generation is made (docs/DEVIATIONS.md #18).
///
/// The paper's children each take a block of one parent's matrices into a
/// copy of another's: in a space of hundreds of weights that keeps most of
/// one genome and learns little from the rest of the population.
/// [`Recombination::Weighted`] gives every child the weighted mean of the
/// good half, the fitter a genome the larger its share, and moves it by a
/// Gaussian step whose length cumulative step-size adaptation sets (as
/// CMA-ES does for its mean): steps grow while the selected children keep
/// moving one way and shrink when they cancel out.
///
/// ```
/// use ene_evolve::{EvolverParams, Recombination, WeightMutation};
/// let r = Recombination::Weighted { sigma: 0.5 };
/// let p = EvolverParams::builder().recombination(r).build()?;
/// assert_eq!(p.recombination(), r);
/// // One rule sets the steps' length: the success rule cannot join it.
/// let ruled = WeightMutation::Perturb { sigma: 0.1, adaptive: true };
/// assert!(EvolverParams::builder().recombination(r).weight_mutation(ruled).build().is_err());
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum Recombination {
    /// The paper's eugenic crossover of two parents (the default).
    #[default]
    Pairs,
    /// Every child's weights are the good half's weighted mean
    /// ([`recombination_weights`](crate::recombination_weights) by rank)
    /// plus `s · sigma · N(0, I)`, `s` adapted over the run; its
    /// activations come from the paper's crossover. A
    /// [`WeightMutation::Perturb`] mutant's step is scaled by the same `s`.
    Weighted {
        /// The children's step at the start (`s` = 1).
        sigma: f64,
    },
}

/// How fitness values become the normalised fitness `nf` in [0, 1] that
/// scales every operator (docs/DEVIATIONS.md #17).
///
/// ```
/// use ene_evolve::FitnessShaping;
/// // The paper's `(f + M) / 2M` puts every genome of all-negative returns below 0.5;
/// assert_eq!(FitnessShaping::MaxAbs.normalize(&[-4.0, -2.0, -1.0])?, vec![0.0, 0.25, 0.375]);
/// // ranks spread them over [0, 1] whatever the shift and scale:
/// assert_eq!(FitnessShaping::Ranks.normalize(&[-4.0, -2.0, -1.0])?, vec![0.0, 0.5, 1.0]);
/// assert_eq!(FitnessShaping::Ranks.normalize(&[400.0, 200.0, 100.0])?, vec![1.0, 0.5, 0.0]);
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum FitnessShaping {
    /// The paper's `nf = (f + M) / 2M`, `M = max|f|` (the default).
    #[default]
    MaxAbs,
    /// A genome's rank over the population, scaled to [0, 1] (ties share
    /// their mean rank): invariant to shifting and scaling the fitness, so
    /// costs (all-negative returns) behave like rewards.
    Ranks,
}

impl FitnessShaping {
    /// The normalised fitness of `fitness` (non-empty, finite).
    pub fn normalize(self, fitness: &[f64]) -> Result<Vec<f64>, EvolveError> {
        match self {
            FitnessShaping::MaxAbs => crate::normalize::normalize_fitness(fitness),
            FitnessShaping::Ranks => crate::normalize::rank_fitness(fitness),
        }
    }
}

/// Where ENE's operators depart from the reference implementation's
/// (docs/DEVIATIONS.md #7, #8, #10, #11 and #15), each switchable, so that the
/// reference's semantics can be run and compared. `true` is our
/// behaviour; [`Deviations::REFERENCE`] is the reference's throughout.
/// (#9, the reference's endless loop on one-row matrices, is always fixed:
/// with `full_range_cuts` off a one-row matrix still takes its one row.)
///
/// ```
/// use ene_evolve::{Deviations, EvolverParams};
/// let reference = EvolverParams::builder().deviations(Deviations::REFERENCE).build()?;
/// assert!(!reference.deviations().scaled_blocks);
/// // One deviation switched off alone, as the ablations do:
/// let ablated = Deviations { mutate_copies: false, ..Deviations::OURS };
/// let p = EvolverParams::builder().deviations(ablated).build()?;
/// assert_eq!(p.deviations(), ablated);
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Deviations {
    /// #7: the crossover block's cut points are scaled by the undominant
    /// parent's fitness (with probability `fitness_bias`). The reference
    /// overwrites the scaled values before use, so there they never act.
    pub scaled_blocks: bool,
    /// #8: a block holds at most `⌊R·C/2⌋` elements. The reference's test
    /// is `(r1 − 2·r0 − 1) + (c1 − 2·c0 − 1) ≤ ⌊R·C/2⌋`, which lets nearly
    /// any block through.
    pub bounded_blocks: bool,
    /// #10: mutants are mutated copies. The reference mutates the chosen
    /// genome in place, so a later child of the same generation may take
    /// it, already mutated, as its second (or explorer first) parent.
    pub mutate_copies: bool,
    /// #11: random picks (second parent, activations of the pool and of a
    /// genome) are uniform over all `n`. The reference draws
    /// `⌊U(0, n−1)⌋`, so the last one is never picked.
    pub uniform_indices: bool,
    /// #15: a block's cut points reach every row and column: `r0`
    /// uniform over `0..R`, then `r1` uniform over `r0+1..=R`. The
    /// reference draws both from `0..R` independently until `r1 > r0`,
    /// so its blocks are uniform over those pairs, a little longer on
    /// average, and never hold the last row or column. (Files written
    /// before this switch read it as on.)
    #[serde(default = "on")]
    pub full_range_cuts: bool,
}

fn on() -> bool {
    true
}

impl Deviations {
    /// Ours: every deviation on (the default).
    pub const OURS: Deviations = Deviations {
        scaled_blocks: true,
        bounded_blocks: true,
        mutate_copies: true,
        uniform_indices: true,
        full_range_cuts: true,
    };

    /// The reference's semantics: every deviation off.
    pub const REFERENCE: Deviations = Deviations {
        scaled_blocks: false,
        bounded_blocks: false,
        mutate_copies: false,
        uniform_indices: false,
        full_range_cuts: false,
    };

    /// The numbers of the switchable deviations in docs/DEVIATIONS.md.
    pub const NUMBERS: [u32; 5] = [7, 8, 10, 11, 15];

    /// These deviations with the one numbered `number` (docs/DEVIATIONS.md)
    /// switched off: the reference's behaviour there, as before elsewhere.
    ///
    /// ```
    /// use ene_evolve::Deviations;
    /// let d = Deviations::OURS.without(15)?;
    /// assert!(!d.full_range_cuts && d.scaled_blocks);
    /// assert!(Deviations::OURS.without(9).is_err()); // #9 is always fixed
    /// // The reference's semantics with one of ours back on:
    /// assert!(Deviations::REFERENCE.switched(7, true)?.scaled_blocks);
    /// # Ok::<(), ene_evolve::EvolveError>(())
    /// ```
    pub fn without(self, number: u32) -> Result<Deviations, EvolveError> {
        self.switched(number, false)
    }

    /// These deviations with the one numbered `number` on (ours) or off
    /// (the reference's); an error for a number not in [`Self::NUMBERS`].
    pub fn switched(mut self, number: u32, on: bool) -> Result<Deviations, EvolveError> {
        let field = match number {
            7 => &mut self.scaled_blocks,
            8 => &mut self.bounded_blocks,
            10 => &mut self.mutate_copies,
            11 => &mut self.uniform_indices,
            15 => &mut self.full_range_cuts,
            _ => {
                return Err(EvolveError::InvalidParameter {
                    name: "deviation",
                    reason: format!(
                        "#{number} is not a switchable deviation; these are: {:?}",
                        Deviations::NUMBERS
                    ),
                });
            }
        };
        *field = on;
        Ok(self)
    }
}

impl Default for Deviations {
    fn default() -> Self {
        Deviations::OURS
    }
}

/// Validated evolver parameters. Build with [`EvolverParams::builder`];
/// every field has the reference's default.
///
/// ```
/// use ene_evolve::{EvolverParams, ParentPolicy, Strategy};
/// let p = EvolverParams::builder()
///     .strategy(Strategy::NormalSelective)
///     .bad_mutation_prob(0.5) // explicit values override the strategy's
///     .policy(ParentPolicy::Explorer)
///     .build()?;
/// assert_eq!((p.bad_selection_prob(), p.bad_mutation_prob()), (0.25, 0.5));
/// assert!(EvolverParams::builder().fitness_bias(1.5).build().is_err());
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvolverParams {
    pub(crate) policy: ParentPolicy,
    pub(crate) bad_selection_prob: f64,
    pub(crate) bad_mutation_prob: f64,
    pub(crate) fitness_bias: f64,
    pub(crate) weight_mutate_prob: f64,
    pub(crate) weight_mutate_threshold: f64,
    pub(crate) activation_mutate_prob: f64,
    pub(crate) activation_add_prob: f64,
    pub(crate) activation_delete_prob: f64,
    pub(crate) activation_change_prob: f64,
    pub(crate) activation_mutate_threshold: f64,
    pub(crate) activation_selection_add_prob: f64,
    pub(crate) activation_selection_change_prob: f64,
    pub(crate) activation_selection_threshold: f64,
    pub(crate) weight_evolve: bool,
    pub(crate) save_best_genome: bool,
    pub(crate) deviations: Deviations,
    pub(crate) block_scale: BlockScale,
    pub(crate) weight_mutation: WeightMutation,
    pub(crate) fitness_shaping: FitnessShaping,
    pub(crate) recombination: Recombination,
    pub(crate) mirrored_steps: bool,
    pub(crate) pairwise_selection: bool,
    pub(crate) min_step_scale: f64,
    pub(crate) max_activations: Option<usize>,
}

impl Default for EvolverParams {
    fn default() -> Self {
        let (bad_selection_prob, bad_mutation_prob) = Strategy::default().probabilities();
        Self {
            policy: ParentPolicy::Aggressive,
            bad_selection_prob,
            bad_mutation_prob,
            fitness_bias: 1.0,
            weight_mutate_prob: 1.0,
            weight_mutate_threshold: 16.0,
            activation_mutate_prob: 0.5,
            activation_add_prob: 0.5,
            activation_delete_prob: 0.5,
            activation_change_prob: 0.5,
            activation_mutate_threshold: 20.0,
            activation_selection_add_prob: 0.5,
            activation_selection_change_prob: 0.5,
            activation_selection_threshold: 20.0,
            weight_evolve: true,
            save_best_genome: true,
            deviations: Deviations::OURS,
            block_scale: BlockScale::Fitness,
            weight_mutation: WeightMutation::Redraw,
            fitness_shaping: FitnessShaping::MaxAbs,
            recombination: Recombination::Pairs,
            mirrored_steps: false,
            pairwise_selection: false,
            min_step_scale: MIN_STEP_SCALE,
            max_activations: None,
        }
    }
}

/// Each field here gets a getter on [`EvolverParams`] and a setter on
/// [`EvolverParamsBuilder`], documented once.
macro_rules! fields {
    ($($(#[$doc:meta])* $name:ident: $t:ty;)*) => {
        impl EvolverParams {
            $($(#[$doc])* pub fn $name(&self) -> $t { self.$name })*
        }
        impl EvolverParamsBuilder {
            plan_core::setters! { $($(#[$doc])* $name: $t => params.$name;)* }
        }
    };
}

fields! {
    /// Choice of the first parent (default aggressive).
    policy: ParentPolicy;
    /// Probability that the crossover block is scaled by the undominant
    /// parent's normalised fitness (default 1).
    fitness_bias: f64;
    /// Probability of mutating weights (default 1).
    weight_mutate_prob: f64;
    /// Weight mutations: `threshold / normalised fitness` elements
    /// (default 16, the reference's). Each draws a fresh value, so on a
    /// matrix of few weights the default remakes most of every mutant
    /// (16 draws over LunarLander's 16 weights); a threshold of a few
    /// draws there refines instead (docs/CONTROL.md measures 4).
    weight_mutate_threshold: f64;
    /// Probability of mutating activations (default 0.5).
    activation_mutate_prob: f64;
    /// Per mutation round: probability of appending an activation
    /// (default 0.5).
    activation_add_prob: f64;
    /// Per mutation round: probability of deleting an activation
    /// (default 0.5).
    activation_delete_prob: f64;
    /// Per mutation round: probability of changing an activation
    /// (default 0.5).
    activation_change_prob: f64;
    /// Activation mutation rounds: `len / (threshold / normalised fitness)`
    /// (default 20).
    activation_mutate_threshold: f64;
    /// Crossover: probability of appending undominant activations
    /// (default 0.5).
    activation_selection_add_prob: f64;
    /// Crossover: probability of overwriting with undominant activations
    /// (default 0.5).
    activation_selection_change_prob: f64;
    /// Crossover: activations taken: `len / (threshold / undominant
    /// fitness)` (default 20).
    activation_selection_threshold: f64;
    /// Whether weights evolve, else only activations do (default true).
    weight_evolve: bool;
    /// Whether the best genome is carried unchanged into position 0
    /// (default true).
    save_best_genome: bool;
    /// Which of our departures from the reference's operators are on
    /// (default all: [`Deviations::OURS`]).
    deviations: Deviations;
    /// What scales a crossover block (default [`BlockScale::Fitness`]).
    block_scale: BlockScale;
    /// How a mutant's weights change (default [`WeightMutation::Redraw`],
    /// the paper's).
    weight_mutation: WeightMutation;
    /// How fitness becomes normalised fitness (default
    /// [`FitnessShaping::MaxAbs`], the paper's).
    fitness_shaping: FitnessShaping;
    /// How the crossover half is made (default [`Recombination::Pairs`],
    /// the paper's).
    recombination: Recombination;
    /// With [`Recombination::Weighted`], whether its children come in
    /// mirrored pairs (docs/DEVIATIONS.md #19): child `2k + 1` takes
    /// child `2k`'s step negated, so each pair probes one direction both
    /// ways (default false). Needs weighted recombination.
    mirrored_steps: bool;
    /// With [`EvolverParams::mirrored_steps`], whether the mean and the
    /// step's evolution path take only the better child of a mirrored
    /// pair whose two children both made the good half
    /// (docs/DEVIATIONS.md #20; default false). Both siblings in the mean
    /// cancel each other's step, and the path, scaled as if the kept
    /// steps were independent, comes out shorter than a random walk's
    /// even under random selection, so the step shrinks whatever the
    /// fitness says. Needs mirrored steps.
    pairwise_selection: bool;
    /// The least the adapted step's factor may fall to, relative to its
    /// first value 1 (default [`MIN_STEP_SCALE`]; docs/DEVIATIONS.md
    /// #21). A floor near 1 keeps the steps near their first size; a low
    /// one lets a long run shrink them until the search stops moving.
    /// In (0, 1].
    min_step_scale: f64;
    /// The most activations a PLAN potentiation may grow to through
    /// crossover's and mutation's appends (default `None`: no bound, the
    /// paper's; docs/DEVIATIONS.md #22). Crossover appends a number of
    /// the donor's activations proportional to the child's length, so
    /// unbounded potentiations can grow geometrically over a long run,
    /// and with them the cost of every step. At least 1.
    max_activations: Option<usize>;
}

impl EvolverParams {
    /// Probability that the second parent comes from the bad half.
    pub fn bad_selection_prob(&self) -> f64 {
        self.bad_selection_prob
    }

    /// Probability that a mutant is a copy of a bad genome.
    pub fn bad_mutation_prob(&self) -> f64 {
        self.bad_mutation_prob
    }
}

impl EvolverParams {
    /// A builder starting from the defaults.
    pub fn builder() -> EvolverParamsBuilder {
        EvolverParamsBuilder::default()
    }

    /// A builder starting from these parameters, to change some of them.
    ///
    /// ```
    /// use ene_evolve::EvolverParams;
    /// let p = EvolverParams::builder().fitness_bias(0.5).build()?;
    /// let q = p.to_builder().weight_evolve(false).build()?;
    /// assert_eq!((q.fitness_bias(), q.weight_evolve()), (0.5, false));
    /// # Ok::<(), ene_evolve::EvolveError>(())
    /// ```
    pub fn to_builder(&self) -> EvolverParamsBuilder {
        EvolverParamsBuilder {
            params: self.clone(),
            strategy: Strategy::default(),
            bad_selection_prob: Some(self.bad_selection_prob),
            bad_mutation_prob: Some(self.bad_mutation_prob),
        }
    }
}

/// Unchecked evolver parameters, from the documented defaults;
/// [`EvolverParamsBuilder::build`] validates.
#[derive(Debug, Clone, Default)]
pub struct EvolverParamsBuilder {
    params: EvolverParams,
    strategy: Strategy,
    bad_selection_prob: Option<f64>,
    bad_mutation_prob: Option<f64>,
}

/// The first step of [`EvolverParamsBuilder::recombine`]'s children and
/// mutants: CMA-ES's σ₀. Chosen over 0.2 on LunarLander at 5 M steps (18
/// of 20 seeds at 200 against 14) with no in-process task significantly
/// different (docs/ENE.md).
pub const RECOMBINE_SIGMA: f64 = 0.5;

/// The default least factor of an adapted step
/// ([`EvolverParams::min_step_scale`]): low enough to be met only by a
/// stalled search.
pub const MIN_STEP_SCALE: f64 = 1e-3;

/// The least factor of the [`recombine`](EvolverParamsBuilder::recombine)
/// preset's adapted step (docs/DEVIATIONS.md #21): a tenth of its first
/// size, the step at which a long HalfCheetah run still climbed.
pub const RECOMBINE_MIN_STEP: f64 = 0.1;

/// The most activations a potentiation of the
/// [`recombine`](EvolverParamsBuilder::recombine) preset grows to
/// (docs/DEVIATIONS.md #22): the pool's size, room for every activation
/// once.
pub const RECOMBINE_MAX_ACTIVATIONS: usize = Activation::ALL.len();

impl EvolverParamsBuilder {
    plan_core::setters! {
        /// Sets both selection probabilities from a preset (default
        /// more-selective); explicit probabilities override it.
        strategy: Strategy => strategy;

        /// Probability that the second parent is a bad genome.
        bad_selection_prob: f64 => Some(bad_selection_prob);

        /// Probability that a mutant is a copy of a bad genome.
        bad_mutation_prob: f64 => Some(bad_mutation_prob);
    }

    /// ENE as `ene train` ships it (docs/ENE.md): fitness by rank
    /// (DEVIATIONS.md #17), every child the good half's rank-weighted mean
    /// moved by a Gaussian step of first size [`RECOMBINE_SIGMA`], adapted
    /// over the run (#18) but never below [`RECOMBINE_MIN_STEP`] of its
    /// first size (#21), the children in mirrored pairs (#19), mutants of
    /// the good half moved by Gaussian steps scaled alike (#16), and
    /// potentiations of at most [`RECOMBINE_MAX_ACTIVATIONS`] activations
    /// (#22); the rest of the paper's operators stay. Setters called
    /// after this one override its parts (the paper's crossover of
    /// parent pairs needs `mirrored_steps(false)` too: it has no step to
    /// mirror).
    ///
    /// ```
    /// use ene_evolve::{EvolverParams, FitnessShaping, Recombination, RECOMBINE_SIGMA};
    /// let p = EvolverParams::builder().recombine().build()?;
    /// assert_eq!(p.fitness_shaping(), FitnessShaping::Ranks);
    /// assert_eq!(p.recombination(), Recombination::Weighted { sigma: RECOMBINE_SIGMA });
    /// assert!(p.mirrored_steps());
    /// assert_eq!(p.bad_mutation_prob(), 0.0);
    /// assert_eq!((p.min_step_scale(), p.max_activations()), (0.1, Some(25)));
    /// # Ok::<(), ene_evolve::EvolveError>(())
    /// ```
    pub fn recombine(self) -> Self {
        self.fitness_shaping(FitnessShaping::Ranks)
            .weight_mutation(WeightMutation::Perturb {
                sigma: RECOMBINE_SIGMA,
                adaptive: false,
            })
            .bad_mutation_prob(0.0)
            .recombination(Recombination::Weighted {
                sigma: RECOMBINE_SIGMA,
            })
            .mirrored_steps(true)
            .min_step_scale(RECOMBINE_MIN_STEP)
            .max_activations(Some(RECOMBINE_MAX_ACTIVATIONS))
    }

    /// Validates and returns the parameters: every probability in [0, 1],
    /// every threshold finite and positive. Nothing is clamped.
    pub fn build(self) -> Result<EvolverParams, EvolveError> {
        let (sel, mutp) = self.strategy.probabilities();
        let mut p = self.params;
        p.bad_selection_prob = self.bad_selection_prob.unwrap_or(sel);
        p.bad_mutation_prob = self.bad_mutation_prob.unwrap_or(mutp);
        let probabilities = [
            ("bad_selection_prob", p.bad_selection_prob),
            ("bad_mutation_prob", p.bad_mutation_prob),
            ("fitness_bias", p.fitness_bias),
            ("weight_mutate_prob", p.weight_mutate_prob),
            ("activation_mutate_prob", p.activation_mutate_prob),
            ("activation_add_prob", p.activation_add_prob),
            ("activation_delete_prob", p.activation_delete_prob),
            ("activation_change_prob", p.activation_change_prob),
            (
                "activation_selection_add_prob",
                p.activation_selection_add_prob,
            ),
            (
                "activation_selection_change_prob",
                p.activation_selection_change_prob,
            ),
        ];
        for (name, value) in probabilities {
            if !(0.0..=1.0).contains(&value) {
                return Err(EvolveError::Probability { name, value });
            }
        }
        let thresholds = [
            ("weight_mutate_threshold", p.weight_mutate_threshold),
            ("activation_mutate_threshold", p.activation_mutate_threshold),
            (
                "activation_selection_threshold",
                p.activation_selection_threshold,
            ),
        ];
        for (name, value) in thresholds {
            if !(value.is_finite() && value > 0.0) {
                return Err(EvolveError::InvalidParameter {
                    name,
                    reason: format!("must be finite and positive, found {value}"),
                });
            }
        }
        if p.max_activations == Some(0) {
            return Err(EvolveError::InvalidParameter {
                name: "max_activations",
                reason: "a potentiation holds at least one activation; give 1 or more".into(),
            });
        }
        if !(p.min_step_scale > 0.0 && p.min_step_scale <= 1.0) {
            return Err(EvolveError::InvalidParameter {
                name: "min_step_scale",
                reason: format!("must be in (0, 1], found {}", p.min_step_scale),
            });
        }
        if let WeightMutation::Perturb { sigma, .. } = p.weight_mutation
            && !(sigma.is_finite() && sigma > 0.0)
        {
            return Err(EvolveError::InvalidParameter {
                name: "weight_mutation",
                reason: format!("Perturb's sigma must be finite and positive, found {sigma}"),
            });
        }
        if p.mirrored_steps && !matches!(p.recombination, Recombination::Weighted { .. }) {
            return Err(EvolveError::InvalidParameter {
                name: "mirrored_steps",
                reason: "mirrors the steps of weighted recombination's children; \
                         set Recombination::Weighted too"
                    .into(),
            });
        }
        if p.pairwise_selection && !p.mirrored_steps {
            return Err(EvolveError::InvalidParameter {
                name: "pairwise_selection",
                reason: "selects within the mirrored pairs of weighted recombination's \
                         children; set mirrored_steps too"
                    .into(),
            });
        }
        if let Recombination::Weighted { sigma } = p.recombination {
            if !(sigma.is_finite() && sigma > 0.0) {
                return Err(EvolveError::InvalidParameter {
                    name: "recombination",
                    reason: format!("Weighted's sigma must be finite and positive, found {sigma}"),
                });
            }
            if let WeightMutation::Perturb { adaptive: true, .. } = p.weight_mutation {
                return Err(EvolveError::InvalidParameter {
                    name: "weight_mutation",
                    reason: "weighted recombination adapts the steps itself; \
                             the success rule (adaptive Perturb) cannot also set them"
                        .into(),
                });
            }
        }
        Ok(p)
    }
}
