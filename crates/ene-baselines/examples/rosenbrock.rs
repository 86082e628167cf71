//! Three strategies behind one ask/tell, at an equal budget: ENE, CMA-ES
//! and ARS minimising the 5-D Rosenbrock function from x = 0.
//!
//! ```sh
//! cargo run --release -p ene-baselines --example rosenbrock
//! ```

use ene_baselines::{Ars, ArsParams, CmaEs, CmaEsParams};
use ene_evolve::{ActivationGenes, AskTell, Chromosomes, EvolverParams, Search, random_weight};
use plan_core::Matrix;
use rand::SeedableRng;

fn rosenbrock(g: &Chromosomes) -> f64 {
    let x: Vec<f64> = g.flat_weights().iter().map(|&w| f64::from(w)).collect();
    x.windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    const BUDGET: u64 = 20_000;
    let genome = |w: Vec<f32>| {
        Chromosomes::new(
            vec![Matrix::new(1, 5, w)?],
            ActivationGenes::PerLayer(vec![]),
        )
    };
    let start = genome(vec![0.0; 5])?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let population = (0..50)
        .map(|_| genome((0..5).map(|_| random_weight(&mut rng)).collect()))
        .collect::<Result<Vec<_>, _>>()?;
    let strategies: Vec<Box<dyn Search<Chromosomes>>> = vec![
        Box::new(AskTell::new(population, EvolverParams::default(), 0)?),
        Box::new(CmaEs::new(start.clone(), CmaEsParams::builder().build()?)?),
        Box::new(Ars::new(start, ArsParams::builder().top(4).build()?)?),
    ];
    println!("5-D Rosenbrock from x = 0, {BUDGET} evaluations each:");
    for mut search in strategies {
        while search.evaluations() < BUDGET {
            let fitness: Vec<f64> = search.ask().iter().map(|g| -rosenbrock(g)).collect();
            search.tell(&fitness)?;
        }
        let answer = search.recommend().ok_or("told at least once")?;
        println!(
            "  {:>6}: f = {:.3e} after {} generations",
            search.name(),
            rosenbrock(&answer),
            search.generation()
        );
    }
    Ok(())
}
