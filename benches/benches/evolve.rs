//! One ENE generation (crossover + mutation of the whole population) for
//! 10×64 PLAN genomes at P = 26, 100 and 1000, fitness given.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use ene_evolve::{Evolver, EvolverParams};
use ene_train::PlanGenome;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

fn generation(c: &mut Criterion) {
    let mut group = c.benchmark_group("evolver_generation_10x64");
    for p in [26usize, 100, 1000] {
        let mut rng = ChaCha8Rng::seed_from_u64(p as u64);
        let population: Vec<PlanGenome> = match (0..p)
            .map(|_| PlanGenome::random(10, 64, &mut rng))
            .collect()
        {
            Ok(population) => population,
            Err(e) => unreachable!("10 × 64 genomes are valid: {e}"),
        };
        let fitness: Vec<f64> = (0..p).map(|i| (i * 7919 % p) as f64 / p as f64).collect();
        let mut evolver = Evolver::new(EvolverParams::default(), 1);
        group.throughput(Throughput::Elements(p as u64));
        group.bench_with_input(BenchmarkId::from_parameter(p), &p, |b, _| {
            b.iter(|| evolver.next_generation(black_box(&population), black_box(&fitness)));
        });
    }
    group.finish();
}

criterion_group!(benches, generation);
criterion_main!(benches);
