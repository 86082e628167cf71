//! Weighted recombination (docs/DEVIATIONS.md #18): every child starts
//! from the good half's weighted mean, and cumulative step-size adaptation
//! sets the length of the step that moves it.

use std::ops::Range;

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::evolver::StepScale;
use crate::genome::Genome;

/// The share of each genome of the good half in the children's mean, by
/// rank (the best first): `ln(μ + ½) − ln(r)`, normalised to sum 1, as
/// CMA-ES weighs its parents. Positive and decreasing: the fitter a
/// genome, the larger its share.
///
/// ```
/// use ene_evolve::recombination_weights;
/// let w = recombination_weights(4);
/// assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
/// assert!(w.windows(2).all(|p| p[0] > p[1] && p[1] > 0.0));
/// assert!(recombination_weights(0).is_empty());
/// ```
pub fn recombination_weights(mu: usize) -> Vec<f64> {
    let top = (mu as f64 + 0.5).ln();
    let raw: Vec<f64> = (1..=mu).map(|r| top - (r as f64).ln()).collect();
    let sum: f64 = raw.iter().sum();
    raw.into_iter().map(|w| w / sum).collect()
}

/// The weighted mean of `ranked` genomes' weights (positions in
/// `population`, the best first), in [`crate::Chromosomes::flat_weights`]'
/// order.
pub(crate) fn weighted_mean<G: Genome>(
    population: &[G],
    ranked: &[usize],
    weights: &[f64],
) -> Vec<f64> {
    let n = population[ranked[0]].chromosomes().n_weights();
    let mut mean = vec![0.0; n];
    for (&g, &w) in ranked.iter().zip(weights) {
        for (m, x) in mean.iter_mut().zip(flat(&population[g])) {
            *m += w * f64::from(x);
        }
    }
    mean
}

/// A genome's weights, matrix after matrix.
fn flat<G: Genome>(g: &G) -> impl Iterator<Item = f32> + '_ {
    g.chromosomes()
        .matrices()
        .iter()
        .flat_map(|m| m.as_slice().iter().copied())
}

/// Writes `mean + sigma·N(0, I)` into `child`'s weights.
pub(crate) fn step_from<G: Genome>(child: &mut G, mean: &[f64], sigma: f64, rng: &mut impl Rng) {
    let weights = child
        .chromosomes_mut()
        .matrices_mut()
        .iter_mut()
        .flat_map(|m| m.as_mut_slice().iter_mut());
    for (w, m) in weights.zip(mean) {
        let z: f64 = StandardNormal.sample(rng);
        *w = (m + sigma * z) as f32;
    }
}

/// Cumulative step-size adaptation over the children of the last
/// generation (positions `children`, made from `step.mean` with the step
/// `sigma · step.scale`): the children among the good half (`ranked`, the
/// best first, of `weights`) are the ones selection kept, and their
/// weighted standardised steps are added to an evolution path. A path
/// longer than a random walk's means the steps keep going one way, so the
/// scale grows; a shorter one, that they cancel, so it shrinks (Hansen's
/// constants, with `μ_eff` of the whole good half). Nothing changes
/// before any child was made from a mean of these genomes' size.
pub(crate) fn adapt<G: Genome>(
    step: &mut StepScale,
    population: &[G],
    ranked: &[usize],
    weights: &[f64],
    sigma: f64,
    children: Range<usize>,
) {
    let n = step.mean.len();
    if n == 0 || n != population[ranked[0]].chromosomes().n_weights() {
        return;
    }
    if step.path.len() != n {
        step.path = vec![0.0; n];
    }
    let s = sigma * step.scale;
    // Σ w_j·z_j over the kept children, and Σ w_j²: under random
    // selection Σ w_j·z_j / √Σ w_j² is N(0, I), whatever children were kept.
    let mut pulled = vec![0.0; n];
    let mut square = 0.0;
    for (&g, &w) in ranked.iter().zip(weights) {
        if !children.contains(&g) {
            continue;
        }
        square += w * w;
        for ((p, x), m) in pulled.iter_mut().zip(flat(&population[g])).zip(&step.mean) {
            *p += w * (f64::from(x) - m) / s;
        }
    }
    let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
    let nf = n as f64;
    let c = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
    let damping = 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + c;
    let gain = if square > 0.0 {
        (c * (2.0 - c) / square).sqrt()
    } else {
        0.0
    };
    for (p, y) in step.path.iter_mut().zip(&pulled) {
        *p = (1.0 - c) * *p + gain * y;
    }
    let length = step.path.iter().map(|p| p * p).sum::<f64>().sqrt();
    // E‖N(0, I)‖ in n dimensions.
    let expected = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
    step.rescale((c / damping * (length / expected - 1.0)).exp());
}
