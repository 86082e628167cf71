//! CMA-ES, as Hansen's tutorial states it ("The CMA Evolution Strategy: A
//! Tutorial", 2016, Appendix A and Table 1): weighted recombination of the
//! best μ of λ samples, cumulative step-size adaptation, and the rank-one
//! and rank-μ updates of the covariance matrix, which is decomposed (faer's
//! symmetric eigensolver) lazily, every `λ / ((c1 + cμ)·n·10)` generations.

use ene_evolve::{EvolveError, Genome, Search, StepSizeConstants};
use faer::{Mat, Side};

use crate::error::BaselineError;
use crate::fitness;
use crate::stream;

/// CMA-ES parameters, checked: made by [`CmaEsParams::builder`] (or
/// [`Default`], the builder's defaults).
///
/// ```
/// use ene_baselines::CmaEsParams;
/// let p = CmaEsParams::builder().sigma(0.3).population(20).seed(4).build()?;
/// assert_eq!(p.population_for(100), 20);
/// // Without a population, Hansen's default 4 + ⌊3 ln n⌋.
/// assert_eq!(CmaEsParams::builder().build()?.population_for(100), 17);
/// assert!(CmaEsParams::builder().sigma(0.0).build().is_err());
/// # Ok::<(), ene_baselines::BaselineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CmaEsParams {
    sigma: f64,
    population: Option<usize>,
    seed: u64,
}

impl Default for CmaEsParams {
    /// σ₀ = 0.5 (a quarter of the U(−1, 1) range ENE draws weights from),
    /// λ = 4 + ⌊3 ln n⌋, seed 0.
    fn default() -> Self {
        Self {
            sigma: 0.5,
            population: None,
            seed: 0,
        }
    }
}

/// The unchecked builder of [`CmaEsParams`], from its documented defaults;
/// [`CmaEsParamsBuilder::build`] checks every value.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CmaEsParamsBuilder(CmaEsParams);

impl CmaEsParamsBuilder {
    plan_core::setters! {
        /// The initial step size σ₀ (finite, positive).
        sigma: f64 => 0.sigma;

        /// Samples per generation λ (at least 2); default `4 + ⌊3 ln n⌋`.
        population: usize => Some(0.population);

        /// Seed of the run.
        seed: u64 => 0.seed;
    }

    /// The checked parameters, or the first value out of its range.
    pub fn build(self) -> Result<CmaEsParams, BaselineError> {
        let p = self.0;
        if !(p.sigma.is_finite() && p.sigma > 0.0) {
            return Err(BaselineError::InvalidParameter {
                name: "sigma",
                reason: format!("must be finite and positive, found {}", p.sigma),
            });
        }
        if p.population.is_some_and(|l| l < 2) {
            return Err(BaselineError::InvalidParameter {
                name: "population",
                reason: "CMA-ES needs at least 2 samples a generation".into(),
            });
        }
        Ok(p)
    }
}

impl CmaEsParams {
    /// The builder, from the defaults.
    pub fn builder() -> CmaEsParamsBuilder {
        CmaEsParamsBuilder::default()
    }

    /// λ for a search of `n` weights.
    pub fn population_for(&self, n: usize) -> usize {
        self.population
            .unwrap_or_else(|| 4 + (3.0 * (n.max(1) as f64).ln()).floor() as usize)
    }
}

/// The strategy's constants for dimension `n` and λ (Hansen's Table 1).
#[derive(Debug, Clone)]
struct Constants {
    weights: Vec<f64>,
    mueff: f64,
    cs: f64,
    ds: f64,
    cc: f64,
    c1: f64,
    cmu: f64,
    chi_n: f64,
}

impl Constants {
    fn new(n: usize, lambda: usize) -> Self {
        let nf = n as f64;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let StepSizeConstants { cs, ds, chi_n } = StepSizeConstants::new(n, mueff);
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let c1 = 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0).powi(2) + mueff));
        Self {
            weights,
            mueff,
            cs,
            ds,
            cc,
            c1,
            cmu,
            chi_n,
        }
    }
}

/// CMA-ES over the flattened weights of genomes like a template (its
/// activation genes stay as they are: for PLAN, a fixed potentiation).
///
/// ```
/// use ene_baselines::{CmaEs, CmaEsParams};
/// use ene_evolve::{ActivationGenes, Chromosomes, Search};
/// use plan_core::Matrix;
///
/// // Minimise the sphere ‖x‖² in 5 dimensions from x = 1 (fitness −‖x‖²).
/// let start = Chromosomes::new(vec![Matrix::new(1, 5, vec![1.0; 5])?], ActivationGenes::PerLayer(vec![]))?;
/// let mut cma = CmaEs::new(start, CmaEsParams::builder().build()?)?;
/// let sphere = |g: &Chromosomes| -> f64 { g.flat_weights().iter().map(|&w| f64::from(w * w)).sum() };
/// for _ in 0..150 {
///     let f: Vec<f64> = cma.ask().iter().map(|g| -sphere(g)).collect();
///     cma.tell(&f)?;
/// }
/// assert!(sphere(&cma.recommend().ok_or("a mean")?) < 1e-8);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct CmaEs<G> {
    template: G,
    params: CmaEsParams,
    k: Constants,
    lambda: usize,
    mean: Vec<f64>,
    sigma: f64,
    c: Mat<f64>,
    b: Mat<f64>,
    d: Vec<f64>,
    pc: Vec<f64>,
    ps: Vec<f64>,
    decomposed_at: u64,
    samples: Vec<Vec<f64>>,
    population: Vec<G>,
    generation: u64,
    evaluations: u64,
}

impl<G: Genome> CmaEs<G> {
    /// A search starting at `start`'s weights (the mean), with C = I and
    /// σ = σ₀; the first generation is sampled.
    pub fn new(start: G, params: CmaEsParams) -> Result<Self, BaselineError> {
        let mean: Vec<f64> = start
            .chromosomes()
            .flat_weights()
            .iter()
            .map(|&w| f64::from(w))
            .collect();
        let n = mean.len();
        if n == 0 {
            return Err(BaselineError::NoWeights);
        }
        let lambda = params.population_for(n);
        let mut s = Self {
            template: start,
            k: Constants::new(n, lambda),
            lambda,
            sigma: params.sigma,
            params,
            mean,
            c: Mat::identity(n, n),
            b: Mat::identity(n, n),
            d: vec![1.0; n],
            pc: vec![0.0; n],
            ps: vec![0.0; n],
            decomposed_at: 0,
            samples: Vec::new(),
            population: Vec::new(),
            generation: 0,
            evaluations: 0,
        };
        s.sample()?;
        Ok(s)
    }

    /// The current step size σ.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The current mean.
    pub fn mean(&self) -> &[f64] {
        &self.mean
    }

    /// λ samples `y = B·D·z`, z ~ N(0, I), and their genomes `m + σ·y`.
    fn sample(&mut self) -> Result<(), EvolveError> {
        let n = self.mean.len();
        self.samples = (0..self.lambda)
            .map(|i| {
                let z = stream::normals(self.params.seed, self.generation, i, n);
                let dz: Vec<f64> = z.iter().zip(&self.d).map(|(z, d)| z * d).collect();
                (0..n)
                    .map(|r| (0..n).map(|j| self.b[(r, j)] * dz[j]).sum())
                    .collect()
            })
            .collect();
        self.population = self
            .samples
            .iter()
            .map(|y| {
                let x: Vec<f64> = self
                    .mean
                    .iter()
                    .zip(y)
                    .map(|(m, y)| m + self.sigma * y)
                    .collect();
                fitness::genome(&self.template, &x)
            })
            .collect::<Result<_, _>>()?;
        Ok(())
    }

    /// `C^{-1/2}·v = B·D⁻¹·Bᵀ·v`.
    fn inv_sqrt_c(&self, v: &[f64]) -> Vec<f64> {
        let n = v.len();
        let bt_v: Vec<f64> = (0..n)
            .map(|j| (0..n).map(|r| self.b[(r, j)] * v[r]).sum::<f64>() / self.d[j])
            .collect();
        (0..n)
            .map(|r| (0..n).map(|j| self.b[(r, j)] * bt_v[j]).sum())
            .collect()
    }

    /// B and D from C, made symmetric first; eigenvalues below 1e−20
    /// (rounding) are raised to it.
    fn decompose(&mut self) -> Result<(), EvolveError> {
        let n = self.mean.len();
        let sym = Mat::from_fn(n, n, |i, j| 0.5 * (self.c[(i, j)] + self.c[(j, i)]));
        let evd =
            sym.self_adjoint_eigen(Side::Lower)
                .map_err(|e| EvolveError::InvalidParameter {
                    name: "covariance",
                    reason: format!("eigendecomposition failed: {e:?}"),
                })?;
        self.b = evd.U().to_owned();
        let s = evd.S().column_vector();
        self.d = (0..n).map(|i| s[i].max(1e-20).sqrt()).collect();
        self.c = sym;
        self.decomposed_at = self.generation;
        Ok(())
    }
}

impl<G: Genome> Search<G> for CmaEs<G> {
    fn name(&self) -> String {
        "cmaes".into()
    }

    /// Its step size σ.
    fn summary(&self) -> Vec<(&'static str, f64)> {
        vec![("sigma", self.sigma)]
    }

    fn ask(&self) -> &[G] {
        &self.population
    }

    fn tell(&mut self, fitness: &[f64]) -> Result<(), EvolveError> {
        fitness::check(fitness, self.lambda)?;
        let n = self.mean.len();
        let k = self.k.clone();
        let best: Vec<usize> = fitness::ranked(fitness)
            .into_iter()
            .take(k.weights.len())
            .collect();
        // y_w = Σ wᵢ·yᵢ = (m' − m)/σ.
        let mut yw = vec![0.0; n];
        for (w, &i) in k.weights.iter().zip(&best) {
            for (a, y) in yw.iter_mut().zip(&self.samples[i]) {
                *a += w * y;
            }
        }
        for (m, y) in self.mean.iter_mut().zip(&yw) {
            *m += self.sigma * y;
        }
        let cy = self.inv_sqrt_c(&yw);
        let a = (k.cs * (2.0 - k.cs) * k.mueff).sqrt();
        for (p, c) in self.ps.iter_mut().zip(&cy) {
            *p = (1.0 - k.cs) * *p + a * c;
        }
        let ps_norm = self.ps.iter().map(|p| p * p).sum::<f64>().sqrt();
        let g = (self.generation + 1) as f64;
        let hsig = ps_norm / (1.0 - (1.0 - k.cs).powf(2.0 * g)).sqrt() / k.chi_n
            < 1.4 + 2.0 / (n as f64 + 1.0);
        let hs = if hsig { 1.0 } else { 0.0 };
        let a = hs * (k.cc * (2.0 - k.cc) * k.mueff).sqrt();
        for (p, y) in self.pc.iter_mut().zip(&yw) {
            *p = (1.0 - k.cc) * *p + a * y;
        }
        // C ← (1 − c1 − cμ)·C + c1·(pc·pcᵀ + (1 − hσ)·cc(2 − cc)·C) + cμ·Σ wᵢ·yᵢ·yᵢᵀ
        let keep = 1.0 - k.c1 - k.cmu + k.c1 * (1.0 - hs) * k.cc * (2.0 - k.cc);
        for j in 0..n {
            for i in 0..n {
                let mut rank_mu = 0.0;
                for (w, &s) in k.weights.iter().zip(&best) {
                    let y = &self.samples[s];
                    rank_mu += w * y[i] * y[j];
                }
                self.c[(i, j)] =
                    keep * self.c[(i, j)] + k.c1 * self.pc[i] * self.pc[j] + k.cmu * rank_mu;
            }
        }
        self.sigma *= ((k.cs / k.ds) * (ps_norm / k.chi_n - 1.0)).exp();
        self.evaluations += self.lambda as u64;
        self.generation += 1;
        let every = self.lambda as f64 / ((k.c1 + k.cmu) * n as f64 * 10.0);
        if (self.generation - self.decomposed_at) as f64 >= every {
            self.decompose()?;
        }
        self.sample()
    }

    fn recommend(&self) -> Option<G> {
        fitness::genome(&self.template, &self.mean).ok()
    }

    fn generation(&self) -> u64 {
        self.generation
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }
}
