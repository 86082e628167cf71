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
    check(fitness)?;
    let m = fitness.iter().fold(0.0f64, |m, f| m.max(f.abs()));
    let all_equal = fitness.iter().all(|&f| f == fitness[0]);
    if m == 0.0 || all_equal {
        return Ok(vec![0.5; fitness.len()]);
    }
    Ok(fitness.iter().map(|f| (f + m) / (2.0 * m)).collect())
}

/// `nf = rank / (n − 1)`: the worst genome 0, the best 1, ties sharing
/// their mean rank, so that only the order of the fitness values counts.
/// A population of one, or of equal values, is 0.5 throughout.
///
/// ```
/// let nf = ene_evolve::rank_fitness(&[10.0, -3.0, 10.0, 7.0])?;
/// assert_eq!(nf, vec![5.0 / 6.0, 0.0, 5.0 / 6.0, 1.0 / 3.0]);
/// assert_eq!(ene_evolve::rank_fitness(&[3.0])?, vec![0.5]);
/// # Ok::<(), ene_evolve::EvolveError>(())
/// ```
pub fn rank_fitness(fitness: &[f64]) -> Result<Vec<f64>, EvolveError> {
    check(fitness)?;
    let n = fitness.len();
    if n == 1 {
        return Ok(vec![0.5]);
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| fitness[a].total_cmp(&fitness[b]));
    let mut nf = vec![0.0; n];
    let mut start = 0;
    // Each run of equal values shares its mean rank.
    for run in order.chunk_by(|&a, &b| fitness[a] == fitness[b]) {
        let rank = (2 * start + run.len() - 1) as f64 / 2.0;
        for &i in run {
            nf[i] = rank / (n - 1) as f64;
        }
        start += run.len();
    }
    Ok(nf)
}

/// Fitness values to normalise: at least one, every one finite.
fn check(fitness: &[f64]) -> Result<(), EvolveError> {
    if fitness.is_empty() {
        return Err(EvolveError::EmptyPopulation);
    }
    if let Some((index, &value)) = fitness.iter().enumerate().find(|(_, f)| !f.is_finite()) {
        return Err(EvolveError::NonFiniteFitness { index, value });
    }
    Ok(())
}
