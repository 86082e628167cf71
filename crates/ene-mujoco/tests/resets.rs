//! Start states: ours come from our generator, so they are compared with
//! gymnasium's in distribution: the mean and standard deviation of every
//! coordinate over 1000 resets (fixtures/golden/mujoco/, 1000 resets of
//! gymnasium 1.4.0) agree within sampling error.
#![cfg(feature = "mujoco")]
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{floats, golden, setup};
use ene_env::Environment;
use ene_mujoco::{CheetahVariant, HalfCheetah, Humanoid, Pusher};

fn compare<E: Environment>(mut env: E, name: &str) {
    let g = &golden(name)["reset_statistics"];
    let n = g["resets"].as_u64().unwrap() as usize;
    let (mean, std) = (floats(&g["mean"]), floats(&g["std"]));
    let mut obs = vec![0.0f32; env.observation_dim()];
    let states: Vec<Vec<f64>> = (0..n as u64)
        .map(|seed| {
            env.reset(seed, &mut obs).unwrap();
            env.state()
        })
        .collect();
    assert_eq!(states[0].len(), mean.len());
    for i in 0..mean.len() {
        let ours_mean = states.iter().map(|s| s[i]).sum::<f64>() / n as f64;
        let ours_std = (states
            .iter()
            .map(|s| (s[i] - ours_mean).powi(2))
            .sum::<f64>()
            / n as f64)
            .sqrt();
        if std[i] == 0.0 {
            // A coordinate gymnasium never moves (Pusher's goal).
            assert_eq!(
                (ours_mean, ours_std),
                (mean[i], 0.0),
                "{name} coordinate {i}"
            );
            continue;
        }
        // Two samples of n: the difference of means has a standard error of
        // σ·√(2/n), of standard deviations at most about σ·√(1/n) for these
        // light-tailed draws; five standard errors fail by chance about
        // once in two million coordinates.
        let se_mean = std[i] * (2.0 / n as f64).sqrt();
        assert!(
            (ours_mean - mean[i]).abs() < 5.0 * se_mean,
            "{name} coordinate {i}: mean {ours_mean} against gymnasium's {}",
            mean[i]
        );
        assert!(
            (ours_std - std[i]).abs() < 5.0 * std[i] / (n as f64).sqrt(),
            "{name} coordinate {i}: standard deviation {ours_std} against gymnasium's {}",
            std[i]
        );
    }
}

#[test]
fn half_cheetah_starts_like_gymnasium() {
    let Some(dir) = setup() else { return };
    compare(
        HalfCheetah::load(&dir, CheetahVariant::V5).unwrap(),
        "half_cheetah",
    );
}

#[test]
fn pusher_starts_like_gymnasium() {
    let Some(dir) = setup() else { return };
    compare(Pusher::load(&dir).unwrap(), "pusher");
}

#[test]
fn humanoid_starts_like_gymnasium() {
    let Some(dir) = setup() else { return };
    compare(Humanoid::load(&dir).unwrap(), "humanoid");
}
