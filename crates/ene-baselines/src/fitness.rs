//! Checks of a told fitness vector, shared by the strategies.

use ene_evolve::EvolveError;

/// One finite value per asked genome.
pub(crate) fn check(fitness: &[f64], asked: usize) -> Result<(), EvolveError> {
    if fitness.len() != asked {
        return Err(EvolveError::FitnessLength {
            expected: asked,
            found: fitness.len(),
        });
    }
    if let Some((index, &value)) = fitness.iter().enumerate().find(|(_, f)| !f.is_finite()) {
        return Err(EvolveError::NonFiniteFitness { index, value });
    }
    Ok(())
}

/// Indices of `fitness`, best (highest) first, ties by position.
pub(crate) fn ranked(fitness: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..fitness.len()).collect();
    order.sort_by(|&a, &b| fitness[b].total_cmp(&fitness[a]).then(a.cmp(&b)));
    order
}

/// A genome like `template` with the weights `x`.
pub(crate) fn genome<G: ene_evolve::Genome>(template: &G, x: &[f64]) -> Result<G, EvolveError> {
    let mut g = template.clone();
    let flat: Vec<f32> = x.iter().map(|&v| v as f32).collect();
    g.chromosomes_mut().set_flat_weights(&flat)?;
    Ok(g)
}
