//! The environment contract, checked on every classic task: a buffer,
//! action or start state that does not fit is a typed error, and the
//! environment is left as it was (the next valid step is the one that
//! would have come).
#![allow(clippy::unwrap_used)]

use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_env::{Action, ActionSpace, EnvError, Environment};

fn tasks() -> Vec<Box<dyn Environment>> {
    vec![
        Box::new(CartPole::new()),
        Box::new(Acrobot::new()),
        Box::new(MountainCarContinuous::new()),
        Box::new(Pendulum::new()),
    ]
}

/// A valid action of `space`, and actions that must be refused.
fn actions(space: &ActionSpace) -> (Action<'static>, Vec<Action<'static>>) {
    match space {
        ActionSpace::Discrete(n) => (
            Action::Discrete(n - 1),
            vec![
                Action::Discrete(*n),
                Action::Discrete(7),
                Action::Continuous(&[0.5]),
            ],
        ),
        ActionSpace::Continuous { .. } => (
            Action::Continuous(&[0.5]),
            vec![
                Action::Discrete(0),
                Action::Continuous(&[]),
                Action::Continuous(&[0.5, 0.5]),
            ],
        ),
    }
}

#[test]
fn wrong_buffers_actions_and_states_are_errors_that_change_nothing() {
    for mut env in tasks() {
        let dim = env.observation_dim();
        let name = env.name();
        let (good, bad) = actions(&env.action_space());
        for len in [0, dim - 1, dim + 1] {
            let mut obs = vec![0.0f32; len];
            assert_eq!(
                env.reset(3, &mut obs),
                Err(EnvError::ObservationLength {
                    env: name,
                    expected: dim,
                    found: len
                })
            );
        }
        let mut obs = vec![0.0f32; dim];
        env.reset(3, &mut obs).unwrap();
        let state = env.state();
        for len in [0, state.len() - 1, state.len() + 1] {
            assert!(
                matches!(env.reset_to(&vec![0.1; len], &mut obs), Err(EnvError::StateLength { found, .. }) if found == len),
                "{name}: a state of {len} values"
            );
        }
        for action in bad {
            let err = env.step(action, &mut obs).unwrap_err();
            assert!(
                matches!(
                    err,
                    EnvError::ActionKind { .. }
                        | EnvError::DiscreteAction { .. }
                        | EnvError::ActionLength { .. }
                ),
                "{name}: {action:?} gave {err}"
            );
            assert!(err.to_string().contains(name), "{err}");
        }
        assert!(env.step(good, &mut vec![0.0; dim + 1]).is_err());
        // Nothing above moved the episode: it goes on as from the start.
        let mut reference = tasks().into_iter().find(|e| e.name() == name).unwrap();
        let mut expected = vec![0.0f32; dim];
        reference.reset(3, &mut expected).unwrap();
        assert_eq!(env.state(), state, "{name}");
        let (a, b) = (
            env.step(good, &mut obs).unwrap(),
            reference.step(good, &mut expected).unwrap(),
        );
        assert_eq!((a, &obs), (b, &expected), "{name}");
    }
}
