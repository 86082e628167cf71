//! How fast LunarLanderContinuous-v3 runs, for `cargo xtask bench-peers`:
//! steps per second of one environment per thread (`steps`: a fixed
//! action that keeps the lander in flight; `landing`: a fixed linear
//! controller whose episodes land and rest; episodes reset as they end),
//! and the seconds of one ENE generation
//! (PLAN genomes, population 300, one episode each, raw observations and
//! max-abs actions as in the reference's scripts, all threads).
//!
//! ```sh
//! cargo run --release -p ene-box2d --features box2d --example throughput_lunarlander -- steps 3 1
//! cargo run --release -p ene-box2d --features box2d --example throughput_lunarlander -- generation 5
//! ```
//! Prints one JSON number.

use ene_box2d::LunarLander;
use ene_control::cli::{seconds_per_generation, steps_per_second};
use ene_control::{ActionMap, ControlParams};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [kind @ ("steps" | "landing"), seconds, threads] => {
            let policy = if *kind == "steps" {
                in_flight
            } else {
                controller
            };
            let env = LunarLander::new();
            let rate = steps_per_second(&env, seconds.parse()?, threads.parse()?, policy)?;
            println!("{rate}");
        }
        ["generation", generations] => {
            let generations: usize = generations.parse()?;
            let params = ControlParams::builder()
                .population(300)
                .episodes(1)
                .generations(generations)
                .normalize_observations(false)
                .action_map(ActionMap::MaxAbs)
                .build()?;
            println!("{}", seconds_per_generation(&LunarLander::new(), &params)?);
        }
        _ => {
            return Err(
                "usage: throughput steps SECONDS THREADS | landing SECONDS THREADS | generation N"
                    .into(),
            );
        }
    }
    Ok(())
}

/// The golden files' linear controller (fixtures/golden/lunarlander/):
/// `clip(M · obs + b, −1, 1)`.
const CONTROLLER: [[f32; 8]; 2] = [
    [0.0, -10.0, 0.0, -10.0, 0.0, 0.0, 0.0, 0.0],
    [-5.0, 0.0, -10.0, 0.0, 10.0, 20.0, 0.0, 0.0],
];
const BIAS: [f32; 2] = [-1.5, 0.0];

/// The fixed action of `steps`: the main engine at 65 %, no side engine.
fn in_flight(_: &[f32], action: &mut [f32]) {
    action.fill(0.3);
}

/// The controller's action for `obs`.
fn controller(obs: &[f32], action: &mut [f32]) {
    for ((a, row), b) in action.iter_mut().zip(&CONTROLLER).zip(BIAS) {
        let dot: f32 = row.iter().zip(obs).map(|(m, o)| m * o).sum();
        *a = (dot + b).clamp(-1.0, 1.0);
    }
}
