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

/// Cumulative step-size adaptation's constants in `n` dimensions for
/// parents of effective number `mu_eff` (Hansen's tutorial): the path's
/// rate `cs`, the damping `ds`, and `chi_n = E‖N(0, I)‖`. Weighted
/// recombination and ene-baselines' CMA-ES adapt their steps with them.
///
/// ```
/// use ene_evolve::StepSizeConstants;
/// let k = StepSizeConstants::new(10, 3.0);
/// assert!((k.cs - 5.0 / 18.0).abs() < 1e-15 && k.ds > 1.0);
/// assert!((k.chi_n - 10f64.sqrt()).abs() < 0.1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepSizeConstants {
    /// The evolution path's rate.
    pub cs: f64,
    /// The damping of the step's change.
    pub ds: f64,
    /// E‖N(0, I)‖ in `n` dimensions.
    pub chi_n: f64,
}

impl StepSizeConstants {
    /// The constants for `n` dimensions and `mu_eff`.
    pub fn new(n: usize, mu_eff: f64) -> Self {
        let nf = n as f64;
        let cs = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
        Self {
            cs,
            ds: 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs,
            chi_n: nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf)),
        }
    }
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
        for (m, x) in mean
            .iter_mut()
            .zip(population[g].chromosomes().iter_weights())
        {
            *m += w * f64::from(x);
        }
    }
    mean
}

/// Drops from `ranked` (positions, the best first) the worse child of
/// each mirrored pair (positions `2k` and `2k + 1`, both within
/// `children`) whose better child it also holds, keeping the order of
/// the rest.
///
/// ```
/// use ene_evolve::keep_better_siblings;
/// // Children 1..7: 1 is unpaired (0 is the kept best), then pairs
/// // (2, 3), (4, 5); 6's partner 7 is not a child.
/// let mut ranked = vec![5, 0, 3, 2, 4, 6, 7];
/// keep_better_siblings(&mut ranked, &(1..7));
/// assert_eq!(ranked, [5, 0, 3, 6, 7]);
/// ```
pub fn keep_better_siblings(ranked: &mut Vec<usize>, children: &Range<usize>) {
    let mut seen = std::collections::HashSet::new();
    ranked.retain(|&g| {
        let partner = g ^ 1;
        let paired = children.contains(&g) && children.contains(&partner);
        seen.insert(g);
        !(paired && seen.contains(&partner))
    });
}

/// Writes `mean + sigma·N(0, I)` into `child`'s weights (a negative
/// `sigma` gives the mirrored step of the same draws).
pub(crate) fn step_from<G: Genome>(child: &mut G, mean: &[f64], sigma: f64, rng: &mut impl Rng) {
    for (w, m) in child.chromosomes_mut().iter_weights_mut().zip(mean) {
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
/// constants, with `μ_eff` of the whole good half), never below `floor`.
/// Nothing changes before any child was made from a mean of these
/// genomes' size.
pub(crate) fn adapt<G: Genome>(
    step: &mut StepScale,
    population: &[G],
    ranked: &[usize],
    weights: &[f64],
    sigma: f64,
    children: Range<usize>,
    floor: f64,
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
    // selection Σ w_j·z_j / √Σ w_j² is N(0, I) whatever children were
    // kept, if their steps are independent. Both children of a mirrored
    // pair are not (their steps cancel, and the step shrinks at random
    // selection); pairwise selection keeps one (DEVIATIONS.md #20).
    let mut pulled = vec![0.0; n];
    let mut square = 0.0;
    for (&g, &w) in ranked.iter().zip(weights) {
        if !children.contains(&g) {
            continue;
        }
        square += w * w;
        let kept = population[g].chromosomes().iter_weights();
        for ((p, x), m) in pulled.iter_mut().zip(kept).zip(&step.mean) {
            *p += w * (f64::from(x) - m) / s;
        }
    }
    let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
    let StepSizeConstants { cs: c, ds, chi_n } = StepSizeConstants::new(n, mu_eff);
    let gain = if square > 0.0 {
        (c * (2.0 - c) / square).sqrt()
    } else {
        0.0
    };
    for (p, y) in step.path.iter_mut().zip(&pulled) {
        *p = (1.0 - c) * *p + gain * y;
    }
    let length = step.path.iter().map(|p| p * p).sum::<f64>().sqrt();
    step.rescale((c / ds * (length / chi_n - 1.0)).exp(), floor);
}
