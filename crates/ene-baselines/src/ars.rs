//! Augmented Random Search (Mania, Guy and Recht, "Simple random search
//! provides a competitive approach to reinforcement learning", 2018):
//! basic random search on the weights with antithetic directions, the
//! update scaled by the standard deviation of the returns used (V1), and
//! only the best `b` of `N` directions used (V1-t). V2's normalisation of
//! states belongs to the policy: ene-control's observation normaliser is
//! it, with `normalize_observations` on.

use ene_evolve::{EvolveError, Genome, Search};

use crate::error::BaselineError;
use crate::fitness;
use crate::stream;

/// ARS parameters, checked: made by [`ArsParams::builder`] (or
/// [`Default`], the builder's defaults).
///
/// ```
/// use ene_baselines::ArsParams;
/// let p = ArsParams::builder().directions(16).top(4).build()?;
/// assert_eq!((p.directions_n(), p.top_b(), p.evaluations_per_generation()), (16, 4, 32));
/// assert!(ArsParams::builder().directions(4).top(5).build().is_err());
/// # Ok::<(), ene_baselines::BaselineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ArsParams {
    directions: usize,
    top: Option<usize>,
    step_size: f64,
    noise: f64,
    seed: u64,
}

impl Default for ArsParams {
    /// N = 8 directions, b = N (V1), step size α = 0.02, noise ν = 0.03
    /// (the paper's values for its smaller tasks), seed 0.
    fn default() -> Self {
        Self {
            directions: 8,
            top: None,
            step_size: 0.02,
            noise: 0.03,
            seed: 0,
        }
    }
}

/// The unchecked builder of [`ArsParams`], from its documented defaults;
/// [`ArsParamsBuilder::build`] checks every value.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ArsParamsBuilder(ArsParams);

impl ArsParamsBuilder {
    plan_core::setters! {
        /// Directions N per generation (2N evaluations), at least 1.
        directions: usize => 0.directions;

        /// Directions b kept, the best by `max(r₊, r₋)`: 1 ≤ b ≤ N (default N).
        top: usize => Some(0.top);

        /// Step size α (finite, positive).
        step_size: f64 => 0.step_size;

        /// Exploration noise ν (finite, positive).
        noise: f64 => 0.noise;

        /// Seed of the run.
        seed: u64 => 0.seed;
    }

    /// The checked parameters, or the first value out of its range.
    pub fn build(self) -> Result<ArsParams, BaselineError> {
        let p = self.0;
        let bad = |name, reason: String| Err(BaselineError::InvalidParameter { name, reason });
        if p.directions == 0 {
            return bad("directions", "at least one direction is needed".into());
        }
        if p.top.is_some_and(|b| b == 0 || b > p.directions) {
            return bad(
                "top",
                format!("must be in 1..={}, found {:?}", p.directions, p.top),
            );
        }
        for (name, v) in [("step_size", p.step_size), ("noise", p.noise)] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, format!("must be finite and positive, found {v}"));
            }
        }
        Ok(p)
    }
}

impl ArsParams {
    /// The builder, from the defaults.
    pub fn builder() -> ArsParamsBuilder {
        ArsParamsBuilder::default()
    }

    /// N.
    pub fn directions_n(&self) -> usize {
        self.directions
    }

    /// b.
    pub fn top_b(&self) -> usize {
        self.top.unwrap_or(self.directions)
    }

    /// 2N.
    pub fn evaluations_per_generation(&self) -> usize {
        2 * self.directions
    }
}

/// ARS over the flattened weights of genomes like a template, from the
/// template's weights (the paper starts linear policies at 0).
///
/// [`Search::ask`] gives `θ + ν·δ₁, θ − ν·δ₁, θ + ν·δ₂, …`; [`Search::tell`]
/// moves `θ += α / (b·σ_R) · Σ (r₊ − r₋)·δ` over the best b directions,
/// σ_R the standard deviation of their 2b returns.
///
/// ```
/// use ene_baselines::{Ars, ArsParams};
/// use ene_evolve::{ActivationGenes, Chromosomes, Search};
/// use plan_core::Matrix;
///
/// // Move 4 weights from 0 towards 1 (fitness −‖x − 1‖²).
/// let start = Chromosomes::new(vec![Matrix::zeros(2, 2)?], ActivationGenes::PerLayer(vec![]))?;
/// let mut ars = Ars::new(start, ArsParams::builder().step_size(0.05).build()?)?;
/// let distance = |g: &Chromosomes| -> f64 { g.flat_weights().iter().map(|&w| f64::from((w - 1.0).powi(2))).sum() };
/// for _ in 0..100 {
///     let f: Vec<f64> = ars.ask().iter().map(|g| -distance(g)).collect();
///     ars.tell(&f)?;
/// }
/// assert!(distance(&ars.recommend().ok_or("θ")?) < 0.05);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Ars<G> {
    template: G,
    params: ArsParams,
    theta: Vec<f64>,
    deltas: Vec<Vec<f64>>,
    population: Vec<G>,
    generation: u64,
    evaluations: u64,
}

impl<G: Genome> Ars<G> {
    /// A search from `start`'s weights; the first directions are drawn.
    pub fn new(start: G, params: ArsParams) -> Result<Self, BaselineError> {
        let theta: Vec<f64> = start
            .chromosomes()
            .flat_weights()
            .iter()
            .map(|&w| f64::from(w))
            .collect();
        if theta.is_empty() {
            return Err(BaselineError::NoWeights);
        }
        let mut s = Self {
            template: start,
            params,
            theta,
            deltas: Vec::new(),
            population: Vec::new(),
            generation: 0,
            evaluations: 0,
        };
        s.sample()?;
        Ok(s)
    }

    /// θ, the current weights.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    fn sample(&mut self) -> Result<(), EvolveError> {
        let n = self.theta.len();
        let nu = self.params.noise;
        self.deltas = (0..self.params.directions)
            .map(|i| stream::normals(self.params.seed, self.generation, i, n))
            .collect();
        let mut population = Vec::with_capacity(2 * self.deltas.len());
        for d in &self.deltas {
            for sign in [1.0, -1.0] {
                let x: Vec<f64> = self
                    .theta
                    .iter()
                    .zip(d)
                    .map(|(t, d)| t + sign * nu * d)
                    .collect();
                population.push(fitness::genome(&self.template, &x)?);
            }
        }
        self.population = population;
        Ok(())
    }
}

impl<G: Genome> Search<G> for Ars<G> {
    fn name(&self) -> String {
        "ars".into()
    }

    /// The length of its weight vector θ (ARS's steps are fixed).
    fn summary(&self) -> Vec<(&'static str, f64)> {
        vec![(
            "theta_norm",
            self.theta.iter().map(|t| t * t).sum::<f64>().sqrt(),
        )]
    }

    fn ask(&self) -> &[G] {
        &self.population
    }

    fn tell(&mut self, fitness: &[f64]) -> Result<(), EvolveError> {
        fitness::check(fitness, self.population.len())?;
        let pairs: Vec<(f64, f64)> = fitness.chunks_exact(2).map(|p| (p[0], p[1])).collect();
        let by_max: Vec<f64> = pairs.iter().map(|(a, b)| a.max(*b)).collect();
        let top: Vec<usize> = fitness::ranked(&by_max)
            .into_iter()
            .take(self.params.top_b())
            .collect();
        let used: Vec<f64> = top.iter().flat_map(|&k| [pairs[k].0, pairs[k].1]).collect();
        let mean = used.iter().sum::<f64>() / used.len() as f64;
        let sd = (used.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / used.len() as f64).sqrt();
        // Equal returns say nothing about the direction: no step.
        if sd > 0.0 {
            let scale = self.params.step_size / (top.len() as f64 * sd);
            for &k in &top {
                let diff = pairs[k].0 - pairs[k].1;
                for (t, d) in self.theta.iter_mut().zip(&self.deltas[k]) {
                    *t += scale * diff * d;
                }
            }
        }
        self.evaluations += self.population.len() as u64;
        self.generation += 1;
        self.sample()
    }

    fn recommend(&self) -> Option<G> {
        fitness::genome(&self.template, &self.theta).ok()
    }

    fn generation(&self) -> u64 {
        self.generation
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }
}
