//! Fitness normalisation to [0, 1].

use crate::error::EvolveError;

/// `nf = (f + M) / (2M)` with `M = max|f|`, so the fitness values map into
/// [0, 1] keeping their order. When all values are equal (or `M` is 0),
/// every `nf` is 0.5: the reference draws random numbers there, which
/// would make a run depend on luck where the data gives no information.
///
/// ```
/// let nf = ene_evolve::normalize_fitness(&[-2.0, 0.0, 2.0])?;
/// assert_eq!(nf, vec![0.0, 0.5, 1.0]);
/// assert_eq!(ene_evolve::normalize_fitness(&[3.0, 3.0])?, vec![0.5, 0.5]);
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
pub fn normalize_fitness(fitness: &[f64]) -> Result<Vec<f64>, EvolveError> {
    if fitness.is_empty() {
        return Err(EvolveError::EmptyPopulation);
    }
    if let Some((index, &value)) = fitness.iter().enumerate().find(|(_, f)| !f.is_finite()) {
        return Err(EvolveError::NonFiniteFitness { index, value });
    }
    let m = fitness.iter().fold(0.0f64, |m, f| m.max(f.abs()));
    let all_equal = fitness.iter().all(|&f| f == fitness[0]);
    if m == 0.0 || all_equal {
        return Ok(vec![0.5; fitness.len()]);
    }
    Ok(fitness.iter().map(|f| (f + m) / (2.0 * m)).collect())
}
