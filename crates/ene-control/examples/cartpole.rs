//! Trains a PLAN policy for CartPole-v1 with ENE, printing each
//! generation's best return, until its best genome solves the task (475
//! over 10 held-out episodes).
//!
//!     cargo run --release -p ene-control --example cartpole

use ene_classic::CartPole;
use ene_control::{ControlParams, train_control};
use ene_fitness::GenerationRecord;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let params = ControlParams::builder()
        .population(20)
        .generations(50)
        .episodes(3)
        .seed(0)
        .target_return(475.0)
        .held_out(1000..1010)
        .build()?;
    let mut show = |r: &GenerationRecord| {
        println!(
            "generation {:>3}  best return {:>6.1}  mean {:>6.1}  ({:.3} s)",
            r.generation, r.best_fitness, r.mean_fitness, r.elapsed_seconds
        );
    };
    let result = train_control(&CartPole::new(), &params, &mut show)?;
    match result.solved_at {
        Some(g) => println!(
            "solved at generation {g}: potentiation {}, mean return {:.1} on 10 held-out episodes",
            result.best.genome.potentiation(),
            result.best.evaluate(&CartPole::new(), params.held_out())?
        ),
        None => println!("not solved in {} generations", params.generations()),
    }
    Ok(())
}
