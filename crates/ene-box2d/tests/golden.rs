//! Replays gymnasium's episodes (fixtures/golden/lunarlander/episodes.json,
//! recorded by make_lunarlander_golden.py): the same seed must give the
//! same terrain and first observation, the recorded actions the same
//! observations and rewards to 1e−6 until the first contact with the
//! ground (where gymnasium's patched Box2D 2.3.0 and wrapped2d's 2.3.1
//! may part by about 1e−7 and then drift), and the same outcome with a
//! return within 1 % to the end.
#![cfg(feature = "box2d")]
#![allow(clippy::panic, clippy::unwrap_used)]

mod common;

use ene_box2d::LunarLander;
use ene_env::{Action, Environment};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[derive(Debug, PartialEq)]
enum Outcome {
    Landed,
    Crashed,
    Truncated,
}

fn outcome(reward: f64, terminated: bool) -> Outcome {
    match (terminated, reward) {
        (false, _) => Outcome::Truncated,
        (true, 100.0) => Outcome::Landed,
        _ => Outcome::Crashed,
    }
}

#[test]
fn episodes_replay_gymnasiums() {
    let g = common::golden("episodes");
    let episodes = g["episodes"].as_array().unwrap();
    assert!(episodes.len() >= 10);
    for e in episodes {
        let seed = e["seed"].as_u64().unwrap();
        let what = format!("seed {seed} ({})", e["source"]);
        let mut env = LunarLander::new();
        let mut obs = [0.0f32; 8];
        env.reset(seed, &mut obs).unwrap();

        let terrain = env.terrain();
        assert_eq!(terrain.pad_y, e["pad_y"].as_f64().unwrap(), "{what}: pad");
        let heights = common::floats(&e["terrain_y"]);
        for (i, (ours, theirs)) in terrain.y.iter().zip(&heights).enumerate() {
            assert_eq!(*ours as f32, *theirs as f32, "{what}: terrain point {i}");
        }
        let first = common::floats(&e["first_obs"]);
        for (i, (o, t)) in obs.iter().zip(&first).enumerate() {
            assert_eq!(f64::from(*o), *t, "{what}: first observation [{i}]");
        }

        let steps = e["steps"].as_array().unwrap();
        let (mut ours_total, mut theirs_total) = (0.0, 0.0);
        let mut touched = false;
        let mut last = None;
        for (k, s) in steps.iter().enumerate() {
            let action: Vec<f32> = common::floats(&s["action"])
                .iter()
                .map(|&a| a as f32)
                .collect();
            let step = env.step(Action::Continuous(&action), &mut obs).unwrap();
            let reward = s["reward"].as_f64().unwrap();
            let theirs = common::floats(&s["obs"]);
            ours_total += step.reward;
            theirs_total += reward;
            // The first contact: a leg's flag or the body's game over.
            touched |= theirs[6] != 0.0 || theirs[7] != 0.0 || s["game_over"].as_bool().unwrap();
            if !touched {
                for (i, (o, t)) in obs.iter().zip(&theirs).enumerate() {
                    assert!(
                        close(f64::from(*o), *t, 1e-6),
                        "{what}: step {k} observation [{i}]: ours {o}, gymnasium's {t}"
                    );
                }
                assert!(
                    close(step.reward, reward, 1e-6),
                    "{what}: step {k} reward: ours {}, gymnasium's {reward}",
                    step.reward
                );
            }
            let done = s["terminated"].as_bool().unwrap() || s["truncated"].as_bool().unwrap();
            if done || step.terminated || step.truncated {
                last = Some((k, step, reward, s["terminated"].as_bool().unwrap()));
                break;
            }
        }
        let (k, step, reward, terminated) = last.unwrap();
        assert_eq!(
            k + 1,
            steps.len(),
            "{what}: the episode ended at step {k}, gymnasium's at {}",
            steps.len() - 1
        );
        assert_eq!(
            outcome(step.reward, step.terminated),
            outcome(reward, terminated),
            "{what}: outcome"
        );
        assert!(
            close(ours_total, theirs_total, 0.01),
            "{what}: return {ours_total}, gymnasium's {theirs_total}"
        );
    }
}
