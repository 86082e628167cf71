//! The strategies a comparison runs, each made as a boxed [`Search`] so
//! that every task drives them through one loop.

use ene_cli::SearchKind;
use ene_evolve::{
    AskTell, BlockScale, Deviations, EvolverParams, FitnessShaping, Genome, MIN_STEP_SCALE,
    RECOMBINE_MAX_ACTIVATIONS, RECOMBINE_MIN_STEP, RECOMBINE_SIGMA, Search, WeightMutation,
};

use crate::error::CompareError;

/// A strategy of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// ENE as this project ships it (`ene train`'s default): ranks,
    /// children of the good half's weighted mean moved by an adapted
    /// Gaussian step, in mirrored pairs, mutants of the good half.
    Ene,
    /// The paper's ENE, with our deviations (DEVIATIONS #7–#15).
    EnePaper,
    /// The paper's ENE with the reference's operator semantics
    /// (DEVIATIONS #7, #8, #10, #11, #15 all off).
    EneReference,
    /// The paper's ENE with one of our deviations off (an ablation).
    EneWithout(Deviation),
    /// The paper's ENE with crossover blocks scaled relative to the
    /// generation's best (`BlockScale::RelativeToBest`).
    EneRelative,
    /// The paper's ENE with fitness normalised by rank
    /// (`FitnessShaping::Ranks`).
    EneRanks,
    /// The paper's ENE with ranks, weights mutated by Gaussian
    /// perturbation (`WeightMutation::Perturb`, a fixed σ) and mutants
    /// made from the good half only: `Ene` without its recombined
    /// children.
    EnePerturb,
    /// `Ene` without mirrored pairs (DEVIATIONS #19): the default until
    /// the comparison chose them.
    EneUnmirrored,
    /// `Ene` with pairwise selection (DEVIATIONS #20): only the better
    /// child of a mirrored pair in the mean and the path.
    EnePairwise,
    /// `Ene` with the step's floor at 10⁻³ and potentiations unbounded
    /// (DEVIATIONS #21, #22 off): the default before them.
    EneUnbounded,
    /// CMA-ES from zero weights, σ₀ = 0.5, Hansen's default λ.
    Cmaes,
    /// ARS V1-t (V2-t on control, whose observations are normalised), from
    /// zero weights: N = 8 directions, the best b = 4, α = 0.02, ν = 0.03.
    Ars,
}

/// `ene-perturb`'s step (fixed) and probability of mutating a bad genome.
const PERTURB_SIGMA: f64 = 0.1;
const PERTURB_BAD_MUTATION: f64 = 0.0;

/// One of our departures from the reference's operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Deviation {
    /// #7: crossover blocks scaled by the parent's fitness.
    ScaledBlocks,
    /// #8: the block-size test of the paper.
    BoundedBlocks,
    /// #10: mutation of copies, not in place.
    MutateCopies,
    /// #11: every index can be drawn.
    UniformIndices,
    /// #15: cut points over the whole range.
    FullRangeCuts,
}

impl Deviation {
    /// Every deviation, in DEVIATIONS.md's order.
    pub const ALL: [Deviation; 5] = [
        Deviation::ScaledBlocks,
        Deviation::BoundedBlocks,
        Deviation::MutateCopies,
        Deviation::UniformIndices,
        Deviation::FullRangeCuts,
    ];

    /// DEVIATIONS.md's number and what switching it off means.
    fn id(self) -> (u32, &'static str) {
        match self {
            Deviation::ScaledBlocks => (7, "unscaled crossover blocks"),
            Deviation::BoundedBlocks => (8, "the reference's block-size test"),
            Deviation::MutateCopies => (10, "in-place mutation"),
            Deviation::UniformIndices => (11, "last index never drawn"),
            Deviation::FullRangeCuts => (15, "the reference's cut points"),
        }
    }
}

impl Strategy {
    /// The strategies every task runs.
    pub const MAIN: [Strategy; 5] = [
        Strategy::Ene,
        Strategy::EnePaper,
        Strategy::EneReference,
        Strategy::Cmaes,
        Strategy::Ars,
    ];

    /// The main strategies and, unless `quick`, the ablations.
    pub fn all(quick: bool) -> Vec<Strategy> {
        let mut v = Strategy::MAIN.to_vec();
        if !quick {
            v.extend(Deviation::ALL.map(Strategy::EneWithout));
            v.extend([
                Strategy::EneUnmirrored,
                Strategy::EnePairwise,
                Strategy::EneUnbounded,
                Strategy::EneRelative,
                Strategy::EneRanks,
                Strategy::EnePerturb,
            ]);
        }
        v
    }

    /// The id in report.json.
    pub fn id(self) -> String {
        match self {
            Strategy::Ene => "ene".into(),
            Strategy::EnePaper => "ene-paper".into(),
            Strategy::EneReference => "ene-reference".into(),
            Strategy::EneWithout(d) => format!("ene-without-{}", d.id().0),
            Strategy::EneRelative => "ene-relative".into(),
            Strategy::EneRanks => "ene-ranks".into(),
            Strategy::EnePerturb => "ene-perturb".into(),
            Strategy::EneUnmirrored => "ene-unmirrored".into(),
            Strategy::EnePairwise => "ene-pairwise".into(),
            Strategy::EneUnbounded => "ene-unbounded".into(),
            Strategy::Cmaes => "cmaes".into(),
            Strategy::Ars => "ars".into(),
        }
    }

    /// What it is, for the report.
    pub fn describe(self) -> String {
        match self {
            Strategy::Ene => format!(
                "ENE (our default): ranks, children of the good half's weighted mean in mirrored pairs and mutants of the good half, Gaussian steps from σ {RECOMBINE_SIGMA}, adapted down to {RECOMBINE_MIN_STEP} of it, at most {RECOMBINE_MAX_ACTIVATIONS} activations"
            ),
            Strategy::EnePaper => "the paper's ENE, with our deviations".into(),
            Strategy::EneReference => "the paper's ENE, the reference's operator semantics".into(),
            Strategy::EneWithout(d) => {
                format!("the paper's ENE without #{} ({})", d.id().0, d.id().1)
            }
            Strategy::EneRelative => "the paper's ENE, blocks scaled relative to the best".into(),
            Strategy::EneRanks => "the paper's ENE, fitness normalised by rank".into(),
            Strategy::EnePerturb => format!(
                "the paper's ENE, ranks, Gaussian weight steps (σ {PERTURB_SIGMA}), mutants of the good half"
            ),
            Strategy::EneUnmirrored => {
                "ENE's default without mirrored pairs (the default before them)".into()
            }
            Strategy::EnePairwise => {
                "ENE's default with pairwise selection: the better child of a mirrored pair in the mean"
                    .into()
            }
            Strategy::EneUnbounded => {
                "ENE's default with its step's floor at 0.001 and unbounded potentiations (the default before them)"
                    .into()
            }
            Strategy::Cmaes => "CMA-ES (σ₀ 0.5, default λ, from 0)".into(),
            Strategy::Ars => "ARS V1-t (N 8, b 4, α 0.02, ν 0.03, from 0)".into(),
        }
    }

    /// The `--strategy` of `ene train` that runs it (the
    /// ablations and the relative scale run on the classic tasks only).
    pub fn search_kind(self) -> Option<SearchKind> {
        match self {
            Strategy::Ene => Some(SearchKind::Ene),
            Strategy::EnePaper => Some(SearchKind::EnePaper),
            Strategy::EneReference => Some(SearchKind::EneReference),
            Strategy::Cmaes => Some(SearchKind::Cmaes),
            Strategy::Ars => Some(SearchKind::Ars),
            Strategy::EneWithout(_)
            | Strategy::EneRelative
            | Strategy::EneRanks
            | Strategy::EnePerturb
            | Strategy::EneUnmirrored
            | Strategy::EnePairwise
            | Strategy::EneUnbounded => None,
        }
    }

    /// The flags of `ene train` that run it (`None` for
    /// the ablations, which run on the in-process tasks only).
    pub fn train_flags(self) -> Option<Vec<String>> {
        // The default's preset with one of its switches flipped.
        let default_with: &[&str] = match self {
            Strategy::EneUnmirrored => &["--mirrored", "false"],
            Strategy::EnePairwise => &["--pairwise"],
            Strategy::EneUnbounded => &["--min-step", "0.001", "--max-activations", "0"],
            _ => &[],
        };
        if !default_with.is_empty() {
            let flags = ["--strategy", "ene"].iter().chain(default_with);
            return Some(flags.map(|f| (*f).to_owned()).collect());
        }
        if self == Strategy::EnePerturb {
            // evolver_params' settings, as the flags say them.
            let mut flags: Vec<String> = ["--strategy", "ene-paper", "--ranks", "--sigma"]
                .map(str::to_owned)
                .into();
            flags.push(PERTURB_SIGMA.to_string());
            flags.extend(["--fixed-sigma".into(), "--bad-mutation-prob".into()]);
            flags.push(PERTURB_BAD_MUTATION.to_string());
            return Some(flags);
        }
        let name = self.search_kind()?.name();
        Some(vec!["--strategy".to_owned(), name])
    }

    /// ENE's parameters (ENE searches activations too, from a random
    /// population); an error for a weight-vector strategy.
    pub(crate) fn evolver_params(self) -> Result<EvolverParams, CompareError> {
        let err = |e: &dyn std::fmt::Display| CompareError::run(self.id(), e);
        let deviations = match self {
            Strategy::Ene
            | Strategy::EnePaper
            | Strategy::EneRelative
            | Strategy::EneRanks
            | Strategy::EnePerturb
            | Strategy::EneUnmirrored
            | Strategy::EnePairwise
            | Strategy::EneUnbounded => Deviations::OURS,
            Strategy::EneReference => Deviations::REFERENCE,
            Strategy::EneWithout(d) => Deviations::OURS.without(d.id().0).map_err(|e| err(&e))?,
            Strategy::Cmaes | Strategy::Ars => return Err(err(&"not ENE")),
        };
        let mut b = EvolverParams::builder().deviations(deviations);
        match self {
            // ene-cli's `--strategy ene` is the same preset.
            Strategy::Ene => b = b.recombine(),
            Strategy::EneUnmirrored => b = b.recombine().mirrored_steps(false),
            Strategy::EnePairwise => b = b.recombine().pairwise_selection(true),
            Strategy::EneUnbounded => {
                b = b
                    .recombine()
                    .min_step_scale(MIN_STEP_SCALE)
                    .max_activations(None)
            }
            Strategy::EnePerturb => {
                b = b
                    .fitness_shaping(FitnessShaping::Ranks)
                    .weight_mutation(WeightMutation::Perturb {
                        sigma: PERTURB_SIGMA,
                        adaptive: false,
                    })
                    .bad_mutation_prob(PERTURB_BAD_MUTATION);
            }
            Strategy::EneRanks => b = b.fitness_shaping(FitnessShaping::Ranks),
            Strategy::EneRelative => b = b.block_scale(BlockScale::RelativeToBest),
            _ => {}
        }
        b.build().map_err(|e| err(&e))
    }

    /// The search: ENE over `population`, or CMA-ES / ARS from `start`.
    pub fn search<G: Genome + 'static>(
        self,
        population: Vec<G>,
        start: G,
        seed: u64,
    ) -> Result<Box<dyn Search<G>>, CompareError> {
        let err = |e: &dyn std::fmt::Display| CompareError::run(self.id(), e);
        // CMA-ES and ARS as `ene train` makes them.
        if let Some(kind) = self.search_kind()
            && let Some(search) = kind.weight_search(start, seed).map_err(|e| err(&e))?
        {
            return Ok(search);
        }
        let params = self.evolver_params()?;
        Ok(Box::new(
            AskTell::new(population, params, seed).map_err(|e| err(&e))?,
        ))
    }
}
