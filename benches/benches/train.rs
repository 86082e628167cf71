//! Whole training runs, the workloads of the paper's speed claims:
//! heart disease (216×13, 2 classes, pop 100, 100 generations,
//! weights-fit-start) and digits (1438×64, 10 classes, pop 26, 20
//! generations).
//!
//! Heart disease is the reference's exact 20 % split, shipped in
//! `fixtures/datasets/heart-splits/`.

use criterion::{Criterion, criterion_group, criterion_main};
use ene_train::{Mode, Silent, TrainParams, train_plan};
use plan_benches::synthetic;
use plan_core::{Dataset, train_test_split};
use plan_fixtures::{Fixture, HeartSplit};
use std::hint::black_box;

fn heart() -> Dataset {
    match HeartSplit::Test20.load() {
        Ok((train, _)) => train,
        Err(e) => {
            eprintln!("heart data unreadable ({e}); timing a synthetic 216×13 set instead");
            synthetic(216, 13, 2)
        }
    }
}

fn train(c: &mut Criterion) {
    let mut group = c.benchmark_group("train");
    group.sample_size(10);
    let heart = heart();
    let params = TrainParams::plan()
        .mode(Mode::WeightsFitStart)
        .population(100)
        .generations(100)
        .build();
    if let Ok(params) = params {
        group.bench_function("heart_216x13_pop100_gen100", |b| {
            b.iter(|| train_plan(black_box(&heart), &params, &mut Silent));
        });
    }
    let digits = Fixture::Digits
        .load()
        .map_err(|e| e.to_string())
        .and_then(|d| train_test_split(&d, 0.2, 0, true).map_err(|e| e.to_string()))
        .inspect_err(|e| eprintln!("digits not available ({e}); skipping the digits run"))
        .ok();
    let params = TrainParams::plan().population(26).generations(20).build();
    if let (Some((train, _)), Ok(params)) = (digits, params) {
        group.bench_function("digits_1438x64_pop26_gen20", |b| {
            b.iter(|| train_plan(black_box(&train), &params, &mut Silent));
        });
    }
    group.finish();
}

criterion_group!(benches, train);
criterion_main!(benches);
