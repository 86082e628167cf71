//! `Evolver`: ENE's ask/tell over numpy, for PLAN, MLP and flat genomes.
//! The same seed gives the run of the Rust API: the starting population is
//! drawn as `ene_control::train_control` (and `train_control_mlp`) draw it,
//! and the search is `ene_evolve::AskTell`.

use ene_evolve::{
    ActivationGenes, AskTell, AskTellState, Chromosomes, EvolverParams, Genome, StepScale,
    random_weight,
};
use ene_train::{MlpGenome, PlanGenome};
use numpy::PyReadonlyArray1;
use plan_activations::Activation;
use plan_core::Matrix;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::error::{PlanError, to_py};
use crate::evolver_options::evolver_params;
use crate::population::{Genomes, Kind, Population};

/// ENE's search over genomes of one kind.
enum Search {
    Plan(AskTell<PlanGenome>),
    Mlp(AskTell<MlpGenome>),
    Flat(AskTell<Chromosomes>),
}

/// ENE, ask/tell: `ask()` the population, evaluate it, `tell(fitness)`.
#[pyclass(module = "plan_ene._plan_ene")]
pub(crate) struct Evolver {
    search: Search,
}

fn draw<G>(
    population: usize,
    seed: u64,
    mut genome: impl FnMut(&mut ChaCha8Rng) -> Result<G, String>,
) -> PyResult<Vec<G>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..population)
        .map(|_| genome(&mut rng).map_err(PlanError::new_err))
        .collect()
}

/// ENE from a starting population, as `wrap` holds its search.
fn started<G: Genome>(
    population: Vec<G>,
    evolver: Option<&Bound<'_, PyDict>>,
    seed: u64,
    wrap: fn(AskTell<G>) -> Search,
) -> PyResult<Evolver> {
    let search = AskTell::new(population, evolver_params(evolver)?, seed).map_err(to_py)?;
    Ok(Evolver {
        search: wrap(search),
    })
}

/// `Evolver.state()`: generation, population, best and its fitness, last best.
type Checkpoint = (
    u64,
    Population,
    Option<(Population, f64)>,
    Option<Population>,
    Step,
);

/// The steps' adaptation in a checkpoint: the factor, the success rule's
/// sources, weighted recombination's path and mean.
type Step = (f64, Vec<f64>, Vec<f64>, Vec<f64>);

fn checkpoint<G: Kind>(s: &AskTell<G>) -> Checkpoint {
    let st = s.state();
    let one = |g: G| Population {
        genomes: G::wrap(vec![g]),
    };
    (
        st.generation,
        Population {
            genomes: G::wrap(st.population),
        },
        st.best.map(|(g, f)| (one(g), f)),
        st.last_best.map(one),
        (st.step.scale, st.step.sources, st.step.path, st.step.mean),
    )
}

/// The first genome of a checkpoint's population of one, of kind `G`.
fn first<G: Kind>(p: Option<&Genomes>) -> PyResult<Option<G>> {
    p.map(|g| {
        G::of(g)
            .and_then(|v| v.first().cloned())
            .ok_or_else(|| PlanError::new_err("a checkpoint's best genome is of another kind"))
    })
    .transpose()
}

fn restored<G: Kind>(
    population: &[G],
    seed: u64,
    generation: u64,
    best: Option<(&Genomes, f64)>,
    last_best: Option<&Genomes>,
    step: Option<Step>,
    params: EvolverParams,
) -> PyResult<AskTell<G>> {
    let state = AskTellState {
        population: population.to_vec(),
        generation,
        best: first::<G>(best.map(|(g, _)| g))?.zip(best.map(|(_, f)| f)),
        last_best: first(last_best)?,
        step: step
            .map(|(scale, sources, path, mean)| StepScale {
                scale,
                sources,
                path,
                mean,
            })
            .unwrap_or_default(),
    };
    AskTell::from_state(state, params, seed).map_err(to_py)
}

#[pymethods]
impl Evolver {
    /// PLAN genomes of `outputs × inputs` weights from U(−1, 1) and one
    /// random pool activation each (as `train_control` draws them).
    #[staticmethod]
    #[pyo3(signature = (outputs, inputs, population, seed, evolver=None))]
    fn plan(
        outputs: usize,
        inputs: usize,
        population: usize,
        seed: u64,
        evolver: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let genomes = draw(population, seed, |rng| {
            PlanGenome::random(outputs, inputs, rng).map_err(|e| e.to_string())
        })?;
        started(genomes, evolver, seed, Search::Plan)
    }

    /// MLP genomes of layer `sizes` (inputs, hidden units…, outputs) from
    /// U(−1, 1), each hidden layer starting with `activation` (a random
    /// pool activation if `None`), as `train_control_mlp` draws them.
    #[staticmethod]
    #[pyo3(signature = (sizes, population, seed, activation=None, evolver=None))]
    fn mlp(
        sizes: Vec<usize>,
        population: usize,
        seed: u64,
        activation: Option<&str>,
        evolver: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let activation = activation
            .map(str::parse::<Activation>)
            .transpose()
            .map_err(to_py)?;
        let hidden = sizes.len().saturating_sub(2);
        let activations = activation.map(|a| vec![a; hidden]);
        let genomes = draw(population, seed, |rng| {
            MlpGenome::random(&sizes, activations.as_deref(), rng).map_err(|e| e.to_string())
        })?;
        started(genomes, evolver, seed, Search::Mlp)
    }

    /// Flat genomes: a vector of `dim` weights from U(−1, 1), no
    /// activations (evolution of the weights alone).
    #[staticmethod]
    #[pyo3(signature = (dim, population, seed, evolver=None))]
    fn flat(
        dim: usize,
        population: usize,
        seed: u64,
        evolver: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let genomes = draw(population, seed, |rng| {
            let w = Matrix::new(1, dim, (0..dim).map(|_| random_weight(rng)).collect())
                .map_err(|e| e.to_string())?;
            Chromosomes::new(vec![w], ActivationGenes::PerLayer(Vec::new()))
                .map_err(|e| e.to_string())
        })?;
        started(genomes, evolver, seed, Search::Flat)
    }

    /// The genomes to evaluate now.
    fn ask(&self) -> Population {
        let genomes = match &self.search {
            Search::Plan(s) => Genomes::Plan(s.ask().to_vec()),
            Search::Mlp(s) => Genomes::Mlp(s.ask().to_vec()),
            Search::Flat(s) => Genomes::Flat(s.ask().to_vec()),
        };
        Population { genomes }
    }

    /// Takes the fitness of `ask()`'s genomes, in that order (higher is
    /// better), and makes the next generation.
    fn tell(&mut self, py: Python<'_>, fitness: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let fitness = fitness.as_slice()?;
        let search = &mut self.search;
        py.detach(|| match search {
            Search::Plan(s) => s.tell(fitness),
            Search::Mlp(s) => s.tell(fitness),
            Search::Flat(s) => s.tell(fitness),
        })
        .map_err(to_py)
    }

    /// The best genome told so far (a population of one) and its fitness,
    /// or `None` before the first `tell`.
    #[getter]
    fn best(&self) -> Option<(Population, f64)> {
        let (genomes, f) = match &self.search {
            Search::Plan(s) => s.best().map(|(g, f)| (Genomes::Plan(vec![g.clone()]), f)),
            Search::Mlp(s) => s.best().map(|(g, f)| (Genomes::Mlp(vec![g.clone()]), f)),
            Search::Flat(s) => s.best().map(|(g, f)| (Genomes::Flat(vec![g.clone()]), f)),
        }?;
        Some((Population { genomes }, f))
    }

    /// What a checkpoint holds: `(generation, population, best, last_best,
    /// step)` (`best` as a population of one and its fitness; `last_best`
    /// the best of the last generation told; `step` the steps' factor,
    /// the fitness of the last mutants' sources, and weighted
    /// recombination's path and mean).
    fn state(&self) -> Checkpoint {
        match &self.search {
            Search::Plan(s) => checkpoint(s),
            Search::Mlp(s) => checkpoint(s),
            Search::Flat(s) => checkpoint(s),
        }
    }

    /// The evolver of a checkpoint (`state()`), with the seed and evolver
    /// parameters it ran with: it continues exactly as the one it was
    /// taken from.
    #[staticmethod]
    #[pyo3(signature = (population, seed, generation, best=None, last_best=None, evolver=None, step=None))]
    fn restore(
        population: &Population,
        seed: u64,
        generation: u64,
        best: Option<(PyRef<'_, Population>, f64)>,
        last_best: Option<PyRef<'_, Population>>,
        evolver: Option<&Bound<'_, PyDict>>,
        step: Option<Step>,
    ) -> PyResult<Self> {
        let params = evolver_params(evolver)?;
        let best = best.as_ref().map(|(p, f)| (&p.genomes, *f));
        let last = last_best.as_ref().map(|p| &p.genomes);
        let search = match &population.genomes {
            Genomes::Plan(g) => {
                Search::Plan(restored(g, seed, generation, best, last, step, params)?)
            }
            Genomes::Mlp(g) => {
                Search::Mlp(restored(g, seed, generation, best, last, step, params)?)
            }
            Genomes::Flat(g) => {
                Search::Flat(restored(g, seed, generation, best, last, step, params)?)
            }
        };
        Ok(Self { search })
    }

    /// Generations told so far.
    #[getter]
    fn generation(&self) -> u64 {
        match &self.search {
            Search::Plan(s) => s.generation(),
            Search::Mlp(s) => s.generation(),
            Search::Flat(s) => s.generation(),
        }
    }
}
