//! CMA-ES on the classic test functions, against what is known of it
//! (Hansen's tutorial; Hansen and Kern 2004 for Rastrigin): in 10-D at the
//! default λ = 10 the sphere reaches 1e−10 in about 1600 evaluations and
//! Rosenbrock in about 6500 (measured here: 1580–1670 and 6210–6980 over 5
//! seeds); Rastrigin is not solved at λ = 10 and is, in most runs, at
//! λ = 200 (measured: 4 of 6, each in about 30 000 evaluations); and the
//! interface's invariants.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_baselines::{BaselineError, CmaEs, CmaEsParams, CmaEsParamsBuilder};
use ene_evolve::{ActivationGenes, Chromosomes, EvolveError, Search};
use plan_core::Matrix;

fn start(x: &[f32]) -> Chromosomes {
    Chromosomes::new(
        vec![Matrix::new(1, x.len(), x.to_vec()).unwrap()],
        ActivationGenes::PerLayer(vec![]),
    )
    .unwrap()
}

fn x(g: &Chromosomes) -> Vec<f64> {
    g.flat_weights().iter().map(|&w| f64::from(w)).collect()
}

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum()
}

fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos())
            .sum::<f64>()
}

/// Minimises `f` until the best sample is below `target` or `budget`
/// evaluations are spent; returns (best f, evaluations).
fn minimise(
    f: fn(&[f64]) -> f64,
    x0: &[f32],
    params: CmaEsParamsBuilder,
    target: f64,
    budget: u64,
) -> (f64, u64) {
    let mut cma = CmaEs::new(start(x0), params.build().unwrap()).unwrap();
    let mut best = f64::MAX;
    while cma.evaluations() < budget {
        let values: Vec<f64> = cma.ask().iter().map(|g| f(&x(g))).collect();
        best = values.iter().copied().fold(best, f64::min);
        if best < target {
            return (best, cma.evaluations() + values.len() as u64);
        }
        let fitness: Vec<f64> = values.iter().map(|v| -v).collect();
        cma.tell(&fitness).unwrap();
    }
    (best, cma.evaluations())
}

#[test]
fn sphere_10d_is_solved_in_under_2500_evaluations() {
    for seed in 0..5 {
        let (best, evals) = minimise(
            sphere,
            &[1.0; 10],
            CmaEsParams::builder().seed(seed),
            1e-10,
            10_000,
        );
        // Default λ = 10: about 1700 evaluations (the tutorial's figure).
        assert!(
            best < 1e-10 && evals < 2500,
            "seed {seed}: {best} after {evals}"
        );
    }
}

#[test]
fn rosenbrock_10d_is_solved_in_under_10000_evaluations() {
    let mut solved = 0;
    for seed in 0..5 {
        let (best, evals) = minimise(
            rosenbrock,
            &[0.0; 10],
            CmaEsParams::builder().seed(seed),
            1e-10,
            20_000,
        );
        // About 6000 evaluations; a run may end in the local minimum near
        // (−1, 1, …), which CMA-ES is known to find in a few percent of runs.
        if best < 1e-10 && evals < 10_000 {
            solved += 1;
        }
    }
    assert!(solved >= 4, "{solved} of 5 solved");
}

#[test]
fn rastrigin_needs_a_large_population() {
    // From x = 3 in 10-D, σ₀ = 2: default λ = 10 ends in a local minimum
    // (f ≥ 1, one coordinate or more a whole period off); λ = 200 finds the
    // global minimum in most runs.
    for seed in 0..3 {
        let (best, _) = minimise(
            rastrigin,
            &[3.0; 10],
            CmaEsParams::builder().sigma(2.0).seed(seed),
            1e-8,
            20_000,
        );
        assert!(best > 0.99, "seed {seed}, λ = 10 reached {best}");
    }
    let solved = (0..4)
        .filter(|&seed| {
            let params = CmaEsParams::builder().sigma(2.0).population(200).seed(seed);
            minimise(rastrigin, &[3.0; 10], params, 1e-8, 50_000).0 < 1e-8
        })
        .count();
    assert!(solved >= 2, "λ = 200 solved {solved} of 4");
}

#[test]
fn the_same_seed_gives_the_same_run_and_another_seed_another() {
    let run = |seed| {
        let mut cma = CmaEs::new(
            start(&[0.5; 6]),
            CmaEsParams::builder().seed(seed).build().unwrap(),
        )
        .unwrap();
        for _ in 0..30 {
            let f: Vec<f64> = cma.ask().iter().map(|g| -rosenbrock(&x(g))).collect();
            cma.tell(&f).unwrap();
        }
        x(&cma.recommend().unwrap())
    };
    assert_eq!(run(1), run(1));
    assert_ne!(run(1), run(2));
}

#[test]
fn only_the_weights_are_searched() {
    let template = Chromosomes::new(
        vec![Matrix::zeros(2, 3).unwrap(), Matrix::zeros(1, 2).unwrap()],
        ActivationGenes::PerLayer(vec![plan_activations::Activation::Tanh]),
    )
    .unwrap();
    let cma = CmaEs::new(template.clone(), CmaEsParams::default()).unwrap();
    assert_eq!(cma.ask().len(), 4 + (3.0 * 8f64.ln()) as usize);
    for g in cma.ask() {
        assert_eq!(g.activations(), template.activations());
        assert!(template.shape_difference(g).is_none());
        assert_ne!(g.flat_weights(), template.flat_weights());
    }
}

#[test]
fn bad_fitness_and_parameters_are_typed_errors() {
    let mut cma = CmaEs::new(start(&[0.0; 3]), CmaEsParams::default()).unwrap();
    let n = cma.ask().len();
    assert!(matches!(
        cma.tell(&vec![0.0; n - 1]),
        Err(EvolveError::FitnessLength { .. })
    ));
    let mut nan = vec![0.0; n];
    nan[2] = f64::NAN;
    assert!(matches!(
        cma.tell(&nan),
        Err(EvolveError::NonFiniteFitness { index: 2, .. })
    ));
    // A failed tell changes nothing.
    assert_eq!(cma.generation(), 0);
    assert!(matches!(
        CmaEsParams::builder().population(1).build(),
        Err(BaselineError::InvalidParameter { .. })
    ));
    assert!(CmaEsParams::builder().sigma(f64::NAN).build().is_err());
}
