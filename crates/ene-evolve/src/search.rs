//! One ask/tell interface for every search strategy, so that a caller
//! switches from ENE to another strategy with one line.

use crate::error::EvolveError;
use crate::genome::Genome;

/// A search over genomes `G` that the caller drives: [`Search::ask`] gives
/// the genomes to evaluate, [`Search::tell`] takes their fitness (higher is
/// better) and moves to the next generation, and [`Search::recommend`] is
/// the genome the search answers with so far.
///
/// ENE's [`AskTell`](crate::AskTell) implements it; the `ene-baselines`
/// crate adds CMA-ES and ARS over the flattened weights of a genome.
///
/// ```
/// use ene_evolve::{random_weight, ActivationGenes, AskTell, Chromosomes, EvolverParams, Search};
/// use plan_core::Matrix;
/// use rand::SeedableRng;
///
/// fn fitness(g: &Chromosomes) -> f64 {
///     -g.flat_weights().iter().map(|w| f64::from((w - 0.5).abs())).sum::<f64>()
/// }
/// /// Any strategy: maximise −‖w − 0.5‖₁ for `generations` generations.
/// fn drive(search: &mut dyn Search<Chromosomes>, generations: usize) -> Result<f64, ene_evolve::EvolveError> {
///     for _ in 0..generations {
///         let scores: Vec<f64> = search.ask().iter().map(fitness).collect();
///         search.tell(&scores)?;
///     }
///     Ok(search.recommend().map(|g| fitness(&g)).unwrap_or(f64::MIN))
/// }
///
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
/// let population = (0..20)
///     .map(|_| {
///         let w = Matrix::new(2, 3, (0..6).map(|_| random_weight(&mut rng)).collect())?;
///         Chromosomes::new(vec![w], ActivationGenes::PerLayer(vec![]))
///     })
///     .collect::<Result<Vec<_>, _>>()?;
/// let start = population.iter().map(fitness).fold(f64::MIN, f64::max);
/// let mut ene = AskTell::new(population, EvolverParams::default(), 1)?;
/// let end = drive(&mut ene, 40)?;
/// assert!(end > 0.75 * start, "{start} → {end}"); // a quarter closer
/// assert_eq!((ene.generation(), ene.evaluations()), (40, 800));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait Search<G: Genome>: Send {
    /// Short name, as reports print it (`ene`, `cmaes`, `ars`).
    fn name(&self) -> String;

    /// The genomes to evaluate now.
    fn ask(&self) -> &[G];

    /// Takes the fitness of [`Search::ask`]'s genomes, in that order, and
    /// makes the next generation. Non-finite fitness is an error.
    fn tell(&mut self, fitness: &[f64]) -> Result<(), EvolveError>;

    /// The genome the search answers with after the generations told: for
    /// a population search (ENE) the best genome of the last generation
    /// told; for a distribution search (CMA-ES, ARS) its mean, which it
    /// never evaluated itself. `None` before the first tell for ENE.
    fn recommend(&self) -> Option<G>;

    /// Generations told so far.
    fn generation(&self) -> u64;

    /// Genomes evaluated so far (the sizes of the generations told).
    fn evaluations(&self) -> u64;

    /// The strategy's state in a few named numbers (its step size, …),
    /// for a run's log; none by default.
    fn summary(&self) -> Vec<(&'static str, f64)> {
        Vec::new()
    }
}
