//! Properties of episodes: clones continue exactly, a start state
//! restarts the same episode, a seed's terrain is its draws. (Truncation
//! after 1000 steps is checked by the golden hovering episode.)
#![cfg(feature = "box2d")]
#![allow(clippy::panic, clippy::unwrap_used)]

use ene_box2d::LunarLander;
use ene_box2d::NumpyRandom;
use ene_box2d::terrain::Terrain;
use ene_env::{Action, Environment};

fn random_action(rng: &mut NumpyRandom) -> [f32; 2] {
    [rng.uniform(-1.0, 1.0) as f32, rng.uniform(-1.0, 1.0) as f32]
}

#[test]
fn a_clone_mid_episode_continues_exactly() {
    let mut env = LunarLander::new();
    let mut obs = [0.0f32; 8];
    env.reset(3, &mut obs).unwrap();
    let mut rng = NumpyRandom::new(99);
    for _ in 0..40 {
        env.step(Action::Continuous(&random_action(&mut rng)), &mut obs)
            .unwrap();
    }
    let mut copy = env.clone();
    assert_eq!(copy.observation(), env.observation());
    let mut obs_copy = [0.0f32; 8];
    for _ in 0..40 {
        let a = random_action(&mut rng);
        let s = env.step(Action::Continuous(&a), &mut obs).unwrap();
        let c = copy.step(Action::Continuous(&a), &mut obs_copy).unwrap();
        assert_eq!(s, c);
        assert_eq!(obs, obs_copy);
    }
}

#[test]
fn the_start_state_restarts_the_episode() {
    let mut env = LunarLander::new();
    let mut first = [0.0f32; 8];
    env.reset(11, &mut first).unwrap();
    let state = env.state();
    assert_eq!(state.len(), 14);
    let mut again = [0.0f32; 8];
    let mut other = LunarLander::new();
    other.reset_to(&state, &mut again).unwrap();
    // Reset's own step fires no engine, so its noise does not matter.
    assert_eq!(first, again);
    assert_eq!(other.terrain(), env.terrain());
    // The terrain is the seed's draws.
    let mut rng = NumpyRandom::new(11);
    assert_eq!(env.terrain(), Terrain::draw(&mut rng));
}
