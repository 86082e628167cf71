//! Trains a PLAN policy for CartPole-v1 with ENE and prints each
//! generation's best return.
//!
//!     cargo run --release -p ene-control --example cartpole

use ene_control::envs::CartPole;
use ene_control::{ControlParams, evaluate, train_control};
use ene_evolve::GenerationRecord;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let params = ControlParams {
        population: 20,
        generations: 50,
        episodes: 3,
        seed: 0,
        target_return: Some(500.0),
        ..ControlParams::default()
    };
    let mut show = |r: &GenerationRecord| {
        println!(
            "generation {:>3}  best return {:>6.1}  mean {:>6.1}  ({:.3} s)",
            r.generation, r.best_fitness, r.mean_fitness, r.elapsed_seconds
        );
    };
    let result = train_control(&CartPole::new(), &params, &mut show)?;
    let held_out: Vec<u64> = (1000..1010).collect();
    println!(
        "policy: potentiation {}, mean return on 10 held-out episodes {:.1} (solved at 475)",
        result.best.potentiation(),
        evaluate(&CartPole::new(), &result.best, &held_out)
    );
    Ok(())
}
