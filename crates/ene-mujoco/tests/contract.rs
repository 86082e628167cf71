//! The environment contract on the MuJoCo tasks: a buffer, action or state
//! that does not fit the model is a typed error before MuJoCo sees it.
#![cfg(feature = "mujoco")]
#![allow(clippy::unwrap_used)]

mod common;

use ene_env::{Action, EnvError, Environment};
use ene_mujoco::{HalfCheetah, Humanoid, Pusher};

fn check(mut env: impl Environment) {
    let name = env.name();
    let dim = env.observation_dim();
    let actions = env.action_space().outputs();
    let mut obs = vec![0.0f32; dim];
    assert_eq!(
        env.reset(0, &mut obs[..dim - 1]),
        Err(EnvError::ObservationLength {
            env: name,
            expected: dim,
            found: dim - 1
        })
    );
    env.reset(0, &mut obs).unwrap();
    let state = env.state();
    assert!(matches!(
        env.reset_to(&state[1..], &mut obs),
        Err(EnvError::StateLength { .. })
    ));
    let short = vec![0.1f32; actions - 1];
    assert_eq!(
        env.step(Action::Continuous(&short), &mut obs),
        Err(EnvError::ActionLength {
            env: name,
            expected: actions,
            found: actions - 1
        })
    );
    assert!(matches!(
        env.step(Action::Discrete(0), &mut obs),
        Err(EnvError::ActionKind { .. })
    ));
    // Nothing of the above moved the episode.
    assert_eq!(env.state(), state, "{name}");
    env.step(Action::Continuous(&vec![0.1; actions]), &mut obs)
        .unwrap();
}

#[test]
fn wrong_buffers_actions_and_states_are_errors() {
    if common::setup().is_none() {
        return;
    }
    check(HalfCheetah::new().unwrap());
    check(Pusher::new().unwrap());
    check(Humanoid::new().unwrap());
}
