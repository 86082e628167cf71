//! The control trainer on LunarLander: rollouts run in parallel over
//! copies of one task, a run is the same for a seed on one thread and on
//! two, and ENE improves a PLAN policy.
#![cfg(feature = "box2d")]
#![allow(clippy::unwrap_used)]

use ene_box2d::LunarLander;
use ene_control::{ControlParams, train_control};
use ene_train::Silent;

#[test]
fn a_run_is_the_same_on_one_and_two_threads() {
    let params = ControlParams::builder()
        .population(8)
        .generations(3)
        .episodes(2)
        .seed(5)
        .normalize_observations(true)
        .held_out(vec![9, 10])
        .build()
        .unwrap();
    let on = |threads| {
        plan_fixtures::on_threads(threads, || {
            let r = train_control(&LunarLander::new(), &params, &mut Silent).unwrap();
            let fitness: Vec<f64> = r.history.iter().map(|h| h.best_fitness).collect();
            (r.best, fitness, r.held_out_returns, r.env_steps)
        })
        .unwrap()
    };
    let (one, two) = (on(1), on(2));
    assert_eq!(one, two);
    assert!(one.3.windows(2).all(|w| w[1] > w[0]));
}

#[test]
fn ene_improves_a_plan_policy() {
    let params = ControlParams::builder()
        .population(100)
        .generations(15)
        .episodes(5)
        .normalize_observations(false)
        .held_out(1000..1010)
        .build()
        .unwrap();
    let r = train_control(&LunarLander::new(), &params, &mut Silent).unwrap();
    let (first, best) = (r.held_out_returns[0], r.best_held_out().unwrap());
    assert!(
        best > first + 50.0,
        "held-out returns {:?}",
        r.held_out_returns
    );
}
