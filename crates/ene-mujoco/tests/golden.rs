//! Replays gymnasium 1.4.0 + MuJoCo 3.17.0 trajectories
//! (fixtures/golden/mujoco/, recorded by make_mujoco_golden.py): from the
//! start state gymnasium drew, the same float32 actions give bit-identical
//! observations, rewards within 1e−12 relative and the same termination,
//! for 200 steps.
#![cfg(feature = "mujoco")]
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::path::Path;

use common::{floats, golden, setup};
use ene_env::{Action, ActionSpace, Environment};
use ene_mujoco::{CheetahVariant, HalfCheetah, Humanoid, Pusher};

fn replay<E: Environment>(mut env: E, observation: impl Fn(&E) -> Vec<f64>, name: &str) {
    let g = golden(name);
    assert_eq!(
        env.observation_dim(),
        g["observation_dim"].as_u64().unwrap() as usize
    );
    assert_eq!(
        env.max_steps(),
        g["max_episode_steps"].as_u64().unwrap() as usize
    );
    let as_f32 =
        |v: &serde_json::Value| floats(v).into_iter().map(|x| x as f32).collect::<Vec<_>>();
    assert_eq!(
        env.action_space(),
        ActionSpace::Continuous {
            low: as_f32(&g["low"]),
            high: as_f32(&g["high"]),
        }
    );
    let mut state = floats(&g["start_qpos"]);
    state.extend(floats(&g["start_qvel"]));
    let mut obs = vec![0.0f32; env.observation_dim()];
    env.reset_to(&state, &mut obs).unwrap();
    assert_eq!(
        env.state(),
        state,
        "{name}: the start state is not the one given"
    );
    for (k, step) in g["steps"].as_array().unwrap().iter().enumerate() {
        let action = as_f32(&step["action"]);
        let out = env.step(Action::Continuous(&action), &mut obs).unwrap();
        let expected = floats(&step["obs"]);
        let ours = observation(&env);
        for (i, (a, b)) in ours.iter().zip(&expected).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "{name} step {k}: observation {i} is {a}, gymnasium's {b}"
            );
        }
        assert_eq!(ours.len(), expected.len());
        let reward = step["reward"].as_f64().unwrap();
        assert!(
            (out.reward - reward).abs() <= 1e-12 * reward.abs().max(1.0),
            "{name} step {k}: reward {} against gymnasium's {reward}",
            out.reward
        );
        assert_eq!(
            out.terminated,
            step["terminated"].as_bool().unwrap(),
            "{name} step {k}: terminated"
        );
        assert_eq!(
            out.truncated,
            k + 1 >= env.max_steps(),
            "{name} step {k}: truncated"
        );
        for (o, v) in obs.iter().zip(&ours) {
            assert_eq!(*o, *v as f32);
        }
    }
}

#[test]
fn half_cheetah_replays_gymnasium() {
    let Some(dir) = setup() else { return };
    let env = HalfCheetah::load(&dir, CheetahVariant::V5).unwrap();
    replay(env, |e| e.observation().to_vec(), "half_cheetah");
}

#[test]
fn the_papers_half_cheetah_replays_gymnasium_with_its_timestep() {
    let Some(dir) = setup() else { return };
    let env = HalfCheetah::load(&dir, CheetahVariant::Paper).unwrap();
    assert_eq!(env.name(), "HalfCheetah-paper");
    replay(env, |e| e.observation().to_vec(), "half_cheetah_paper");
}

#[test]
fn pusher_replays_gymnasium() {
    let Some(dir) = setup() else { return };
    replay(
        Pusher::load(&dir).unwrap(),
        |e| e.observation().to_vec(),
        "pusher",
    );
}

#[test]
fn humanoid_replays_gymnasium() {
    let Some(dir) = setup() else { return };
    replay(
        Humanoid::load(&dir).unwrap(),
        |e| e.observation().to_vec(),
        "humanoid",
    );
}

#[test]
fn a_missing_setup_is_one_clear_error() {
    let err = HalfCheetah::load(Path::new("/nonexistent"), CheetahVariant::V5).unwrap_err();
    let text = err.to_string();
    assert!(text.contains("half_cheetah.xml not found"), "{text}");
    assert!(text.contains("cargo xtask setup-mujoco"), "{text}");
}

#[test]
fn a_model_of_another_task_is_refused() {
    let Some(dir) = setup() else { return };
    let other = std::env::temp_dir().join(format!("ene-mujoco-wrong-{}", std::process::id()));
    std::fs::create_dir_all(other.join("assets")).unwrap();
    std::fs::copy(
        dir.join("assets/half_cheetah.xml"),
        other.join("assets/pusher_v5.xml"),
    )
    .unwrap();
    let err = Pusher::load(&other).unwrap_err();
    std::fs::remove_dir_all(&other).unwrap();
    let text = err.to_string();
    assert!(
        text.contains("is not the task's model: it has nq = 9, the task needs 11"),
        "{text}"
    );
}
