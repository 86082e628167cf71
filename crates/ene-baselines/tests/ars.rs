//! ARS: its update as the paper states it, convergence on a smooth task,
//! determinism and errors.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_baselines::{Ars, ArsParams};
use ene_evolve::{ActivationGenes, Chromosomes, EvolveError, Search};
use plan_core::Matrix;

fn zeros(n: usize) -> Chromosomes {
    Chromosomes::new(
        vec![Matrix::zeros(1, n).unwrap()],
        ActivationGenes::PerLayer(vec![]),
    )
    .unwrap()
}

fn x(g: &Chromosomes) -> Vec<f64> {
    g.flat_weights().iter().map(|&w| f64::from(w)).collect()
}

#[test]
fn ask_gives_antithetic_pairs_around_theta() {
    let ars = Ars::new(zeros(5), ArsParams::builder().noise(0.1).build().unwrap()).unwrap();
    let asked = ars.ask();
    assert_eq!(asked.len(), 16);
    for pair in asked.chunks(2) {
        let (plus, minus) = (x(&pair[0]), x(&pair[1]));
        for (p, m) in plus.iter().zip(&minus) {
            assert!((p + m).abs() < 1e-6, "θ = 0: {p} and {m}");
        }
    }
}

#[test]
fn the_update_is_the_papers_over_the_top_b_directions() {
    let params = ArsParams::builder()
        .directions(4)
        .top(1)
        .step_size(0.5)
        .build()
        .unwrap();
    let mut ars = Ars::new(zeros(3), params).unwrap();
    let deltas: Vec<Vec<f64>> = ars
        .ask()
        .chunks(2)
        .map(|p| x(&p[0]).iter().map(|v| v / 0.03).collect())
        .collect();
    // Direction 2 has the best max(r+, r−): 5 against 1, σ_R = 2.
    let fitness = [0.0, 0.5, 1.0, 0.0, 5.0, 1.0, 0.2, 0.1];
    ars.tell(&fitness).unwrap();
    for (t, d) in ars.theta().iter().zip(&deltas[2]) {
        let expected = 0.5 / (1.0 * 2.0) * (5.0 - 1.0) * d;
        assert!(
            (t - expected).abs() < 1e-4 * expected.abs().max(1.0),
            "{t} vs {expected}"
        );
    }
}

#[test]
fn ars_climbs_a_smooth_task_and_equal_returns_do_not_move_it() {
    let target = [0.5, -0.25, 1.0, 0.0, -0.75, 0.3];
    let distance =
        |g: &Chromosomes| -> f64 { x(g).iter().zip(&target).map(|(a, b)| (a - b).powi(2)).sum() };
    let mut ars = Ars::new(
        zeros(6),
        ArsParams::builder().top(4).step_size(0.05).build().unwrap(),
    )
    .unwrap();
    for _ in 0..150 {
        let f: Vec<f64> = ars.ask().iter().map(|g| -distance(g)).collect();
        ars.tell(&f).unwrap();
    }
    assert!(distance(&ars.recommend().unwrap()) < 0.01);
    assert_eq!(ars.evaluations(), 150 * 16);
    let theta = ars.theta().to_vec();
    ars.tell(&[1.0; 16]).unwrap();
    assert_eq!(ars.theta(), &theta[..]);
}

#[test]
fn the_same_seed_gives_the_same_run_and_errors_are_typed() {
    let run = |seed| {
        let mut ars = Ars::new(zeros(4), ArsParams::builder().seed(seed).build().unwrap()).unwrap();
        for _ in 0..10 {
            let f: Vec<f64> = ars.ask().iter().map(|g| x(g).iter().sum()).collect();
            ars.tell(&f).unwrap();
        }
        ars.theta().to_vec()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
    let mut ars = Ars::new(zeros(4), ArsParams::default()).unwrap();
    assert!(matches!(
        ars.tell(&[0.0; 3]),
        Err(EvolveError::FitnessLength { .. })
    ));
    assert!(matches!(
        ars.tell(&[f64::INFINITY; 16]),
        Err(EvolveError::NonFiniteFitness { index: 0, .. })
    ));
    let empty = Chromosomes::new(
        vec![Matrix::zeros(0, 0).unwrap()],
        ActivationGenes::PerLayer(vec![]),
    )
    .unwrap();
    assert!(Ars::new(empty, ArsParams::default()).is_err());
    assert!(ArsParams::builder().noise(-1.0).build().is_err());
}
