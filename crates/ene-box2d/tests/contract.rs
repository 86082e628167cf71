//! The environment contract on LunarLander: a buffer, action or state of
//! the wrong length is a typed error, not a truncated read or a zero
//! thrust.
#![cfg(feature = "box2d")]
#![allow(clippy::unwrap_used)]

use ene_box2d::LunarLander;
use ene_env::{Action, EnvError, Environment};

#[test]
fn wrong_buffers_actions_and_states_are_errors() {
    let mut env = LunarLander::new();
    let mut obs = [0.0f32; 8];
    assert!(matches!(
        env.reset(0, &mut obs[..7]),
        Err(EnvError::ObservationLength {
            expected: 8,
            found: 7,
            ..
        })
    ));
    env.reset(0, &mut obs).unwrap();
    let state = env.state();
    assert!(matches!(
        env.reset_to(&state[1..], &mut obs),
        Err(EnvError::StateLength { found, .. }) if found == state.len() - 1
    ));
    assert_eq!(
        env.step(Action::Continuous(&[0.5]), &mut obs),
        Err(EnvError::ActionLength {
            env: "LunarLanderContinuous-v3",
            expected: 2,
            found: 1
        })
    );
    assert!(matches!(
        env.step(Action::Discrete(2), &mut obs),
        Err(EnvError::ActionKind { .. })
    ));
    assert_eq!(env.state(), state);
    env.step(Action::Continuous(&[0.5, 0.0]), &mut obs).unwrap();
}
