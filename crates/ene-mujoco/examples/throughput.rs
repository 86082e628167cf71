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

use ene_control::ControlParams;
use ene_control::cli::{seconds_per_generation, steps_per_second};
use ene_mujoco::{HalfCheetah, Humanoid, Pusher};

/// The fixed action: 0.3 on every actuator.
fn fixed(_: &[f32], action: &mut [f32]) {
    action.fill(0.3);
}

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
                "HalfCheetah-v5" => {
                    steps_per_second(&HalfCheetah::new()?, seconds, threads, fixed)?
                }
                "Pusher-v5" => steps_per_second(&Pusher::new()?, seconds, threads, fixed)?,
                "Humanoid-v5" => steps_per_second(&Humanoid::new()?, seconds, threads, fixed)?,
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
            println!("{}", seconds_per_generation(&HalfCheetah::new()?, &params)?);
        }
        _ => return Err("usage: throughput steps ENV SECONDS THREADS | generation N".into()),
    }
    Ok(())
}
