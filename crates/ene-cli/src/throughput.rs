//! How fast a task runs, for `ene bench` (and `cargo xtask bench-peers`):
//! steps per second of one environment per thread under a fixed policy,
//! and the seconds of one ENE generation.

use std::time::Instant;

use ene_control::{ControlError, ControlParams, train_control};
use ene_env::{Action, Environment};
use rayon::prelude::*;

/// The fixed policy a throughput measurement acts with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BenchPolicy {
    /// 0.3 on every action value (LunarLander: the main engine at 65 %,
    /// no side engine, so the lander stays in flight).
    Fixed,
    /// LunarLander's golden-file linear controller
    /// (fixtures/golden/lunarlander/): its episodes land and rest.
    Landing,
}

impl BenchPolicy {
    /// Writes the policy's action for `obs`.
    pub fn act(self, obs: &[f32], action: &mut [f32]) {
        match self {
            BenchPolicy::Fixed => action.fill(0.3),
            BenchPolicy::Landing => {
                for ((a, row), b) in action.iter_mut().zip(&LANDING).zip(LANDING_BIAS) {
                    let dot: f32 = row.iter().zip(obs).map(|(m, o)| m * o).sum();
                    *a = (dot + b).clamp(-1.0, 1.0);
                }
            }
        }
    }
}

/// `clip(M · obs + b, −1, 1)` of the golden LunarLander files.
const LANDING: [[f32; 8]; 2] = [
    [0.0, -10.0, 0.0, -10.0, 0.0, 0.0, 0.0, 0.0],
    [-5.0, 0.0, -10.0, 0.0, 10.0, 20.0, 0.0, 0.0],
];
const LANDING_BIAS: [f32; 2] = [-1.5, 0.0];

/// Seconds per generation of `params.generations()` generations of PLAN
/// genomes on `env` with `params`, all threads.
pub fn seconds_per_generation<E: Environment + Clone + Sync>(
    env: &E,
    params: &ControlParams,
) -> Result<f64, ControlError> {
    let start = Instant::now();
    train_control(env, params, &mut ene_train::Silent)?;
    Ok(start.elapsed().as_secs_f64() / params.generations().max(1) as f64)
}

/// Steps per second of `threads` copies of `env`, each stepping for
/// `seconds` with `policy`'s actions (episodes reset as they end).
pub fn steps_per_second<E: Environment + Clone + Sync>(
    env: &E,
    seconds: f64,
    threads: usize,
    policy: BenchPolicy,
) -> Result<f64, ControlError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| ControlError::InvalidParameter {
            name: "threads",
            reason: e.to_string(),
        })?;
    let start = Instant::now();
    let total = pool.install(|| {
        (0..threads)
            .into_par_iter()
            .map(|t| {
                let mut env = env.clone();
                let mut obs = vec![0.0f32; env.observation_dim()];
                let mut action = vec![0.0f32; env.action_space().outputs()];
                env.reset(t as u64, &mut obs)?;
                let mut n = 0u64;
                while start.elapsed().as_secs_f64() < seconds {
                    for _ in 0..100 {
                        policy.act(&obs, &mut action);
                        let step = env.step(Action::Continuous(&action), &mut obs)?;
                        n += 1;
                        if step.terminated || step.truncated {
                            env.reset(n, &mut obs)?;
                        }
                    }
                }
                Ok::<u64, ControlError>(n)
            })
            .try_reduce(|| 0, |a, b| Ok(a + b))
    })?;
    Ok(total as f64 / start.elapsed().as_secs_f64())
}
