//! The strategies `compare-strategies` runs, each made as a boxed
//! [`Search`] so that every task drives them through one loop.

use ene_baselines::{Ars, ArsParams, CmaEs, CmaEsParams};
use ene_evolve::{AskTell, Deviations, EvolverParams, Genome, Search};

/// A strategy of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Strategy {
    /// ENE as this project ships it.
    Ene,
    /// ENE with the reference's operator semantics (DEVIATIONS #7, #8,
    /// #10, #11 all off).
    EneReference,
    /// ENE with one of our deviations off (an ablation).
    EneWithout(Deviation),
    /// CMA-ES from zero weights, σ₀ = 0.5, Hansen's default λ.
    Cmaes,
    /// ARS V1-t (V2-t on control, whose observations are normalised), from
    /// zero weights: N = 8 directions, the best b = 4, α = 0.02, ν = 0.03.
    Ars,
}

/// One of our departures from the reference's operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Deviation {
    ScaledBlocks,
    BoundedBlocks,
    MutateCopies,
    UniformIndices,
}

impl Deviation {
    pub(crate) const ALL: [Deviation; 4] = [
        Deviation::ScaledBlocks,
        Deviation::BoundedBlocks,
        Deviation::MutateCopies,
        Deviation::UniformIndices,
    ];

    /// DEVIATIONS.md's number and what switching it off means.
    fn id(self) -> (&'static str, &'static str) {
        match self {
            Deviation::ScaledBlocks => ("7", "unscaled crossover blocks"),
            Deviation::BoundedBlocks => ("8", "the reference's block-size test"),
            Deviation::MutateCopies => ("10", "in-place mutation"),
            Deviation::UniformIndices => ("11", "last index never drawn"),
        }
    }

    fn off(self) -> Deviations {
        let mut d = Deviations::OURS;
        match self {
            Deviation::ScaledBlocks => d.scaled_blocks = false,
            Deviation::BoundedBlocks => d.bounded_blocks = false,
            Deviation::MutateCopies => d.mutate_copies = false,
            Deviation::UniformIndices => d.uniform_indices = false,
        }
        d
    }
}

impl Strategy {
    /// The four strategies every task runs.
    pub(crate) const MAIN: [Strategy; 4] = [
        Strategy::Ene,
        Strategy::EneReference,
        Strategy::Cmaes,
        Strategy::Ars,
    ];

    /// The main strategies and, unless `quick`, the ablations.
    pub(crate) fn all(quick: bool) -> Vec<Strategy> {
        let mut v = Strategy::MAIN.to_vec();
        if !quick {
            v.extend(Deviation::ALL.map(Strategy::EneWithout));
        }
        v
    }

    /// The id in report.json.
    pub(crate) fn id(self) -> String {
        match self {
            Strategy::Ene => "ene".into(),
            Strategy::EneReference => "ene-reference".into(),
            Strategy::EneWithout(d) => format!("ene-without-{}", d.id().0),
            Strategy::Cmaes => "cmaes".into(),
            Strategy::Ars => "ars".into(),
        }
    }

    /// What it is, for the report.
    pub(crate) fn describe(self) -> String {
        match self {
            Strategy::Ene => "ENE (our defaults)".into(),
            Strategy::EneReference => "ENE, the reference's operator semantics".into(),
            Strategy::EneWithout(d) => format!("ENE without #{} ({})", d.id().0, d.id().1),
            Strategy::Cmaes => "CMA-ES (σ₀ 0.5, default λ, from 0)".into(),
            Strategy::Ars => "ARS V1-t (N 8, b 4, α 0.02, ν 0.03, from 0)".into(),
        }
    }

    /// Its `--search` in the native `train` examples (the ablations are
    /// not flags there).
    pub(crate) fn cli_name(self) -> Option<&'static str> {
        match self {
            Strategy::Ene => Some("ene"),
            Strategy::EneReference => Some("ene-reference"),
            Strategy::Cmaes => Some("cmaes"),
            Strategy::Ars => Some("ars"),
            Strategy::EneWithout(_) => None,
        }
    }

    /// Whether it is ENE (searches activations too, from a random
    /// population) rather than a weight-vector strategy (from `start`).
    fn evolver_params(self) -> Option<EvolverParams> {
        let deviations = match self {
            Strategy::Ene => Deviations::OURS,
            Strategy::EneReference => Deviations::REFERENCE,
            Strategy::EneWithout(d) => d.off(),
            Strategy::Cmaes | Strategy::Ars => return None,
        };
        EvolverParams::builder().deviations(deviations).build().ok()
    }

    /// The search: ENE over `population`, or CMA-ES / ARS from `start`.
    pub(crate) fn search<G: Genome + 'static>(
        self,
        population: Vec<G>,
        start: G,
        seed: u64,
    ) -> Result<Box<dyn Search<G>>, String> {
        let err = |e: &dyn std::fmt::Display| e.to_string();
        Ok(match self {
            Strategy::Cmaes => {
                Box::new(CmaEs::new(start, CmaEsParams::default().seed(seed)).map_err(|e| err(&e))?)
            }
            Strategy::Ars => Box::new(
                Ars::new(start, ArsParams::default().top(4).seed(seed)).map_err(|e| err(&e))?,
            ),
            ene => {
                let params = ene.evolver_params().ok_or("ENE's parameters")?;
                Box::new(AskTell::new(population, params, seed).map_err(|e| err(&e))?)
            }
        })
    }
}

/// `genome` with every weight 0 (the weight-vector strategies' start).
pub(crate) fn zeroed<G: Genome>(mut genome: G) -> Result<G, String> {
    let n = genome.chromosomes().n_weights();
    genome
        .chromosomes_mut()
        .set_flat_weights(&vec![0.0; n])
        .map_err(|e| e.to_string())?;
    Ok(genome)
}
