//! The control trainer: it solves CartPole with PLAN genomes, and a run is
//! the same for a seed on any number of threads.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_control::envs::{Acrobot, CartPole, Pendulum};
use ene_control::{
    Action, ActionSpace, ControlParams, Environment, PlanPolicy, evaluate, train_control,
};
use ene_evolve::{GenerationRecord, PlanGenome, Silent};
use rand::SeedableRng;

#[test]
fn plan_genomes_solve_cartpole() {
    let params = ControlParams {
        population: 20,
        generations: 30,
        episodes: 3,
        seed: 0,
        target_return: Some(500.0),
        ..Default::default()
    };
    let mut records: Vec<GenerationRecord> = Vec::new();
    let mut observer = |r: &GenerationRecord| records.push(r.clone());
    let result = train_control(&CartPole::new(), &params, &mut observer).unwrap();
    assert_eq!(result.best_return, 500.0);
    assert!(result.history.len() < 30, "stopped at the target");
    assert_eq!(records, result.history);
    // Solved: CartPole-v1's threshold is 475 over held-out episodes.
    let held_out: Vec<u64> = (1000..1010).collect();
    assert!(evaluate(&CartPole::new(), &result.best, &held_out) >= 475.0);
}

#[test]
fn a_run_is_the_same_on_one_and_two_threads() {
    let params = ControlParams {
        population: 10,
        generations: 5,
        episodes: 2,
        seed: 3,
        ..Default::default()
    };
    let run = || {
        let r = train_control(&Acrobot::new(), &params, &mut Silent).unwrap();
        (
            r.best,
            r.history.iter().map(|h| h.best_fitness).collect::<Vec<_>>(),
        )
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(run);
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(run);
    assert_eq!(one, two);
}

#[test]
fn policies_respect_the_action_space() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let genome = PlanGenome::random(1, 3, &mut rng);
    let space = Pendulum::new().action_space();
    let mut policy = PlanPolicy::new(&genome, space);
    for i in 0..50 {
        let obs = [(i as f32).cos(), (i as f32).sin(), i as f32 - 25.0];
        match policy.act(&obs) {
            Action::Continuous(a) => assert!(a.len() == 1 && (-2.0..=2.0).contains(&a[0])),
            Action::Discrete(_) => panic!("Pendulum is continuous"),
        }
    }
    let genome = PlanGenome::random(3, 6, &mut rng);
    let mut policy = PlanPolicy::new(&genome, ActionSpace::Discrete(3));
    assert!(matches!(policy.act(&[0.1; 6]), Action::Discrete(a) if a < 3));
}
