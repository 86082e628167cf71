//! A control run stopped after any generation and continued from its
//! state, with a fresh search made as the first was, is the run that was
//! never stopped: for ENE, CMA-ES and ARS, normalised observations
//! included. And a state that does not fit is an error.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_baselines::{Ars, ArsParams, CmaEs, CmaEsParams};
use ene_classic::{Acrobot, CartPole, MountainCarContinuous};
use ene_control::{ControlParams, ControlResult, ControlRun, train_search};
use ene_env::Environment;
use ene_evolve::{AskTell, Search};
use ene_train::{PlanGenome, Silent};
use plan_activations::Potentiation;
use rand::SeedableRng;

fn params(generations: usize) -> ControlParams {
    ControlParams::builder()
        .population(12)
        .generations(generations)
        .episodes(2)
        .seed(5)
        .normalize_observations(true)
        .held_out(1000..1003)
        .build()
        .unwrap()
}

/// The searches a run can use, each made fresh from `seed`.
fn searches(env: &impl Environment, seed: u64) -> Vec<Box<dyn Search<PlanGenome>>> {
    let (outputs, inputs) = (env.action_space().outputs(), env.observation_dim());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let population = (0..12)
        .map(|_| PlanGenome::random(outputs, inputs, &mut rng))
        .collect::<Result<Vec<_>, _>>()
        .unwrap();
    let zero = PlanGenome::new(
        plan_core::Matrix::zeros(outputs, inputs).unwrap(),
        &Potentiation::linear(),
    );
    vec![
        Box::new(AskTell::new(population, params(1).evolver().clone(), seed).unwrap()),
        Box::new(
            CmaEs::new(
                zero.clone(),
                CmaEsParams::builder().seed(seed).build().unwrap(),
            )
            .unwrap(),
        ),
        Box::new(
            Ars::new(
                zero,
                ArsParams::builder().top(4).seed(seed).build().unwrap(),
            )
            .unwrap(),
        ),
    ]
}

/// The records of a result, its seconds left out.
fn records(r: &ControlResult<PlanGenome>) -> impl PartialEq + std::fmt::Debug {
    let history: Vec<_> = r
        .history
        .iter()
        .map(|h| {
            (
                h.generation,
                h.best_fitness,
                h.mean_fitness,
                h.potentiation_len,
            )
        })
        .collect();
    (
        r.best.clone(),
        r.best_return,
        history,
        r.held_out_returns.clone(),
        r.env_steps.clone(),
        r.solved_at,
        r.summaries.clone(),
    )
}

fn stopped_and_resumed<E: Environment + Clone + Sync>(env: &E) {
    let p = params(8);
    for kind in 0..3 {
        let mut whole = searches(env, 3).remove(kind);
        let whole = train_search(env, &p, whole.as_mut(), &mut Silent).unwrap();
        for stop in [1, 4, 7] {
            let mut first = searches(env, 3).remove(kind);
            let mut run = ControlRun::new(env, &p, first.as_mut()).unwrap();
            for _ in 0..stop {
                assert!(run.step(&mut Silent).unwrap());
            }
            let state = run.state().clone();
            let mut fresh = searches(env, 3).remove(kind);
            let mut run = ControlRun::resume(env, &p, fresh.as_mut(), state).unwrap();
            while run.step(&mut Silent).unwrap() {}
            let resumed = run.finish().unwrap();
            assert_eq!(
                records(&resumed),
                records(&whole),
                "{} stopped after {stop}",
                env.name()
            );
        }
    }
}

#[test]
fn a_run_resumed_after_any_generation_is_the_uninterrupted_run() {
    stopped_and_resumed(&CartPole::new());
    stopped_and_resumed(&Acrobot::new());
    stopped_and_resumed(&MountainCarContinuous::new());
}

#[test]
fn a_state_that_does_not_fit_is_an_error() {
    let (env, p) = (CartPole::new(), params(8));
    let mut first = searches(&env, 3).remove(0);
    let mut run = ControlRun::new(&env, &p, first.as_mut()).unwrap();
    run.step(&mut Silent).unwrap();
    let state = run.state().clone();
    let resume = |state| {
        let mut fresh = searches(&env, 3).remove(0);
        ControlRun::resume(&env, &p, fresh.as_mut(), state)
            .err()
            .map(|e| e.to_string())
    };
    assert_eq!(resume(state.clone()), None);
    let mut short = state.clone();
    short.told.clear();
    assert!(
        resume(short)
            .unwrap()
            .contains("do not all have 1 generations")
    );
    let mut other = state.clone();
    other.stats = ene_control::ObsStats::new(3);
    assert!(resume(other).unwrap().contains("observation values"));
    let mut negative = state.clone();
    negative.seconds_before = -1.0;
    assert!(resume(negative).unwrap().contains("seconds before"));
    // A search that has run already cannot take the state.
    let mut used = searches(&env, 3).remove(0);
    used.tell(&[1.0; 12]).unwrap();
    let err = ControlRun::resume(&env, &p, used.as_mut(), state)
        .err()
        .unwrap();
    assert!(err.to_string().contains("fresh"), "{err}");
}
