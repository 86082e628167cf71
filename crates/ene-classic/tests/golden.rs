//! Every environment against gymnasium 1.0.0's own trajectories
//! (`fixtures/golden/control.json`, from `make_control_golden.py`): from
//! the recorded start state, the recorded actions must give the recorded
//! observations, rewards and termination/truncation flags.
//!
//! Tolerance: observations and rewards within 1e−5·max(1, |value|), room
//! for float32 rounding over hundreds of chaotic steps (Acrobot: 500 RK4
//! steps); flags must match exactly.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_env::{Action, Environment};
use serde::Deserialize;

#[derive(Deserialize)]
struct Golden {
    episodes: Vec<Episode>,
}

#[derive(Deserialize)]
struct Episode {
    task: String,
    seed: u64,
    start: Vec<f64>,
    steps: Vec<Record>,
}

#[derive(Deserialize)]
struct Record {
    action: serde_json::Value,
    obs: Vec<f64>,
    reward: f64,
    terminated: bool,
    truncated: bool,
}

fn env(task: &str) -> Box<dyn Environment> {
    match task {
        "CartPole-v1" => Box::new(CartPole::new()),
        "Acrobot-v1" => Box::new(Acrobot::new()),
        "MountainCarContinuous-v0" => Box::new(MountainCarContinuous::new()),
        "Pendulum-v1" => Box::new(Pendulum::new()),
        other => panic!("unknown task {other}"),
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-5 * b.abs().max(1.0)
}

#[test]
fn every_environment_replays_gymnasium() {
    let golden: Golden = plan_fixtures::golden_file("control.json").unwrap();
    assert_eq!(golden.episodes.len(), 12);
    for ep in &golden.episodes {
        let mut e = env(&ep.task);
        let mut obs = vec![0.0f32; e.observation_dim()];
        e.reset_to(&ep.start, &mut obs).unwrap();
        for (i, r) in ep.steps.iter().enumerate() {
            let continuous: Vec<f32>;
            let action = match &r.action {
                serde_json::Value::Number(n) => Action::Discrete(n.as_u64().unwrap() as usize),
                v => {
                    continuous = serde_json::from_value::<Vec<f32>>(v.clone()).unwrap();
                    Action::Continuous(&continuous)
                }
            };
            let step = e.step(action, &mut obs).unwrap();
            let at = format!("{} seed {} step {i}", ep.task, ep.seed);
            for (o, want) in obs.iter().zip(&r.obs) {
                assert!(
                    close(f64::from(*o), *want),
                    "{at}: obs {obs:?} vs {:?}",
                    r.obs
                );
            }
            assert!(
                close(step.reward, r.reward),
                "{at}: reward {} vs {}",
                step.reward,
                r.reward
            );
            assert_eq!(
                (step.terminated, step.truncated),
                (r.terminated, r.truncated),
                "{at}: flags"
            );
        }
        assert!(ep.steps.len() <= e.max_steps());
    }
}

#[test]
fn reset_draws_start_states_from_gymnasiums_ranges() {
    for seed in 0..50 {
        let mut obs = [0.0f32; 4];
        CartPole::new().reset(seed, &mut obs).unwrap();
        assert!(obs.iter().all(|v| v.abs() <= 0.05));
        let mut obs = [0.0f32; 3];
        Pendulum::new().reset(seed, &mut obs).unwrap();
        assert!((obs[0] * obs[0] + obs[1] * obs[1] - 1.0).abs() < 1e-5 && obs[2].abs() <= 1.0);
        let mut obs = [0.0f32; 2];
        MountainCarContinuous::new().reset(seed, &mut obs).unwrap();
        assert!((-0.6..=-0.4).contains(&obs[0]) && obs[1] == 0.0);
        let mut obs = [0.0f32; 6];
        Acrobot::new().reset(seed, &mut obs).unwrap();
        assert!(obs[4].abs() <= 0.1 && obs[5].abs() <= 0.1);
    }
    // reset_to(state()) starts the same episode again.
    for mut e in [
        "CartPole-v1",
        "Acrobot-v1",
        "MountainCarContinuous-v0",
        "Pendulum-v1",
    ]
    .map(env)
    {
        let (mut a, mut b) = (
            vec![0.0f32; e.observation_dim()],
            vec![0.0f32; e.observation_dim()],
        );
        e.reset(11, &mut a).unwrap();
        let start = e.state();
        e.reset(12, &mut b).unwrap();
        assert_ne!(a, b);
        e.reset_to(&start, &mut b).unwrap();
        assert_eq!((a, start.clone()), (b, e.state()), "{}", e.name());
    }
    let (mut a, mut b) = ([0.0f32; 4], [0.0f32; 4]);
    CartPole::new().reset(7, &mut a).unwrap();
    CartPole::new().reset(7, &mut b).unwrap();
    assert_eq!(a, b, "same seed, same start");
}
