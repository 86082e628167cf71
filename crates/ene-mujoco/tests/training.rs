//! The control trainer on MuJoCo tasks: rollouts run in parallel over
//! copies that share one model, and a run is the same for a seed on one
//! thread and on two; ENE improves a PLAN policy on Pusher.
#![cfg(feature = "mujoco")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::setup;
use ene_control::{ActionMap, ControlParams, train_control};
use ene_mujoco::{CheetahVariant, HalfCheetah, Pusher};
use ene_train::Silent;

#[test]
fn a_run_is_the_same_on_one_and_two_threads() {
    let Some(dir) = setup() else { return };
    let env = HalfCheetah::load(&dir, CheetahVariant::V5).unwrap();
    let params = ControlParams::builder()
        .population(6)
        .generations(2)
        .episodes(1)
        .seed(5)
        .normalize_observations(true)
        .action_map(ActionMap::MaxAbs)
        .held_out(vec![9])
        .build()
        .unwrap();
    let on = |threads| {
        plan_fixtures::on_threads(threads, || {
            let r = train_control(&env, &params, &mut Silent).unwrap();
            let fitness: Vec<f64> = r.history.iter().map(|h| h.best_fitness).collect();
            (r.best, fitness, r.held_out_returns, r.env_steps)
        })
        .unwrap()
    };
    let (one, two) = (on(1), on(2));
    assert_eq!(one, two);
    // HalfCheetah never terminates: 6 genomes × 1000 steps a generation.
    assert_eq!(one.3, vec![6000, 12000]);
}

#[test]
fn ene_improves_a_plan_policy_on_pusher() {
    let Some(dir) = setup() else { return };
    let params = ControlParams::builder()
        .population(20)
        .generations(15)
        .episodes(2)
        .normalize_observations(true)
        .held_out(1000..1005)
        .build()
        .unwrap();
    let r = train_control(&Pusher::load(&dir).unwrap(), &params, &mut Silent).unwrap();
    let (first, best) = (r.held_out_returns[0], r.best_held_out().unwrap());
    assert!(
        best > first + 5.0,
        "held-out returns {:?}",
        r.held_out_returns
    );
}
