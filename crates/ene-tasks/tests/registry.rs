//! The registry: every task found by its id, and each one's environment
//! exactly when this build has its engine.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ene_env::{ActionSpace, Environment};
use ene_tasks::{Engine, TaskError, TaskId, WithEnv};

struct Spaces;
impl WithEnv for Spaces {
    type Output = (&'static str, usize, ActionSpace);
    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
        (env.name(), env.observation_dim(), env.action_space())
    }
}

#[test]
fn every_task_is_found_by_its_id_in_any_case_and_nothing_else_is() {
    for task in TaskId::ALL {
        assert_eq!(TaskId::from_env_name(task.name()), Some(task));
        assert_eq!(
            TaskId::from_env_name(&task.name().to_uppercase()),
            Some(task)
        );
    }
    for name in ["", "CartPole", "CartPole-v0", "HalfCheetah-v4", "cartpole"] {
        assert_eq!(TaskId::from_env_name(name), None, "{name}");
    }
}

#[test]
fn a_task_has_its_environment_exactly_when_its_engine_is_built_in() {
    for task in TaskId::ALL {
        match task.with_env(Spaces) {
            Ok((name, dim, _)) => {
                assert!(task.engine().built_in(), "{task:?}");
                assert_eq!(name, task.name());
                assert!(dim > 0);
            }
            Err(TaskError::EngineMissing { task: t, engine }) => {
                assert!(!task.engine().built_in(), "{task:?}");
                assert_eq!((t, engine), (task.name(), task.engine().name()));
            }
            // MuJoCo is built in but its setup is absent here.
            Err(TaskError::Mujoco(e)) => {
                assert_eq!(task.engine(), Engine::Mujoco);
                assert!(e.to_string().contains("setup-mujoco"), "{e}");
            }
        }
    }
    let (_, dim, actions) = TaskId::CartPole.with_env(Spaces).unwrap();
    assert_eq!((dim, actions), (4, ActionSpace::Discrete(2)));
}

#[cfg(feature = "clap")]
#[test]
fn the_command_line_takes_each_id_and_alias_in_any_case() {
    use clap::ValueEnum;
    for task in TaskId::ALL {
        for name in [task.name(), task.alias()] {
            for spelled in [name.to_owned(), name.to_uppercase()] {
                assert_eq!(TaskId::from_str(&spelled, true), Ok(task), "{spelled}");
            }
        }
        assert!(TaskId::from_str(&task.name().to_uppercase(), false).is_err());
    }
    let aliases: std::collections::HashSet<_> = TaskId::ALL.map(TaskId::alias).into();
    assert_eq!(aliases.len(), TaskId::ALL.len());
}
