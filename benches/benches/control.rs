//! Environment steps per second with a PLAN policy acting, for each native
//! environment: one thread, and one environment per thread on all threads.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_control::Controller;
use ene_env::Environment;
use ene_train::PlanGenome;
use rand::SeedableRng;
use rayon::prelude::*;
use std::hint::black_box;

const STEPS: usize = 10_000;

/// `STEPS` steps of `env` driven by a random PLAN policy (episodes restart
/// as they end).
fn steps<E: Environment>(mut env: E, seed: u64) -> f64 {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let genome = match PlanGenome::random(
        env.action_space().outputs(),
        env.observation_dim(),
        &mut rng,
    ) {
        Ok(genome) => genome,
        Err(e) => unreachable!("a task's policy shape is valid: {e}"),
    };
    let mut actor = Controller::new(genome).actor(&env);
    let mut obs = vec![0.0f32; env.observation_dim()];
    let played = (|| {
        env.reset(seed, &mut obs)?;
        let mut total = 0.0;
        for i in 0..STEPS {
            let s = env.step(actor.act(&obs)?, &mut obs)?;
            total += s.reward;
            if s.terminated || s.truncated {
                env.reset(seed + i as u64, &mut obs)?;
            }
        }
        Ok::<f64, ene_control::ControlError>(total)
    })();
    match played {
        Ok(total) => total,
        Err(e) => unreachable!("a policy of the task's shape fits it: {e}"),
    }
}

fn control(c: &mut Criterion) {
    let mut group = c.benchmark_group("env_steps");
    let threads = rayon::current_num_threads();
    macro_rules! bench {
        ($name:literal, $env:expr) => {
            group.throughput(Throughput::Elements(STEPS as u64));
            group.bench_function(concat!($name, "/1-thread"), |b| {
                b.iter(|| steps(black_box($env), 1))
            });
            group.throughput(Throughput::Elements((STEPS * threads) as u64));
            group.bench_function(concat!($name, "/all-threads"), |b| {
                b.iter(|| {
                    (0..threads as u64)
                        .into_par_iter()
                        .map(|s| steps($env, s))
                        .sum::<f64>()
                })
            });
        };
    }
    bench!("CartPole-v1", CartPole::new());
    bench!("Acrobot-v1", Acrobot::new());
    bench!("MountainCarContinuous-v0", MountainCarContinuous::new());
    bench!("Pendulum-v1", Pendulum::new());
    group.finish();
}

criterion_group!(benches, control);
criterion_main!(benches);
