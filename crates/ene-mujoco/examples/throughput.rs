//! How fast the native tasks run, for `cargo xtask bench-peers`: steps per
//! second of one environment per thread (a fixed action, episodes reset as
//! they end), and the seconds of one ENE generation on HalfCheetah-v5
//! (PLAN genomes, population 50, one episode each, all threads).
//!
//! ```sh
//! cargo run --release -p ene-mujoco --features mujoco --example throughput -- steps HalfCheetah-v5 2 1
//! cargo run --release -p ene-mujoco --features mujoco --example throughput -- generation 3
//! ```
//! Prints one JSON number.

use std::time::Instant;

use ene_control::{Action, ControlParams, Environment, train_control};
use ene_mujoco::{HalfCheetah, Humanoid, Pusher};
use rayon::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["steps", env, seconds, threads] => {
            let (seconds, threads): (f64, usize) = (seconds.parse()?, threads.parse()?);
            let rate = match *env {
                "HalfCheetah-v5" => steps(HalfCheetah::new()?, seconds, threads)?,
                "Pusher-v5" => steps(Pusher::new()?, seconds, threads)?,
                "Humanoid-v5" => steps(Humanoid::new()?, seconds, threads)?,
                other => return Err(format!("no task {other}").into()),
            };
            println!("{rate}");
        }
        ["generation", generations] => {
            let generations: usize = generations.parse()?;
            let params = ControlParams::builder()
                .population(50)
                .episodes(1)
                .generations(generations)
                .build()?;
            let env = HalfCheetah::new()?;
            let start = Instant::now();
            train_control(&env, &params, &mut ene_train::Silent)?;
            println!("{}", start.elapsed().as_secs_f64() / generations as f64);
        }
        _ => return Err("usage: throughput steps ENV SECONDS THREADS | generation N".into()),
    }
    Ok(())
}

/// Steps per second over `threads` copies of `env` stepping for `seconds`.
fn steps<E: Environment + Clone + Sync>(
    env: E,
    seconds: f64,
    threads: usize,
) -> Result<f64, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let start = Instant::now();
    let total: u64 = pool.install(|| {
        (0..threads)
            .into_par_iter()
            .map(|t| {
                let mut env = env.clone();
                let mut obs = vec![0.0f32; env.observation_dim()];
                let action = vec![0.3f32; env.action_space().outputs()];
                env.reset(t as u64, &mut obs);
                let mut n = 0u64;
                while start.elapsed().as_secs_f64() < seconds {
                    for _ in 0..100 {
                        let step = env.step(Action::Continuous(&action), &mut obs);
                        n += 1;
                        if step.terminated || step.truncated {
                            env.reset(n, &mut obs);
                        }
                    }
                }
                n
            })
            .sum()
    });
    Ok(total as f64 / start.elapsed().as_secs_f64())
}
