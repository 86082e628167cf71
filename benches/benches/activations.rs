//! Each pool activation alone, and a three-activation potentiation, over a
//! batch of 100,000 × 64 values (elements per second); and the training
//! loss, `crossentropy_from_logits`, on logits shaped as one genome's on
//! digits (1,438 samples × 10 classes) and heart disease (216 × 2), in
//! logits per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ene_fitness::crossentropy_from_logits;
use plan_activations::{Activation, Potentiation};
use plan_benches::synthetic;
use std::hint::black_box;

const ROWS: usize = 100_000;
const FEATURES: usize = 64;

fn activations(c: &mut Criterion) {
    let data = synthetic(ROWS, FEATURES, 2);
    let x = data.x().as_slice();
    let mut out = vec![0.0f32; x.len()];
    let mut group = c.benchmark_group("activation");
    group.throughput(Throughput::Elements(x.len() as u64));
    group.sample_size(20);
    for act in Activation::ALL {
        group.bench_function(act.name(), |b| {
            b.iter(|| act.apply(black_box(x), FEATURES, &mut out));
        });
    }
    let pot: Potentiation = "tanh+sigmoid+relu"
        .parse()
        .unwrap_or_else(|_| Potentiation::linear());
    group.bench_function("tanh+sigmoid+relu", |b| {
        b.iter(|| pot.transform(black_box(x), FEATURES, &mut out));
    });
    group.finish();
}

fn loss(c: &mut Criterion) {
    let mut group = c.benchmark_group("loss");
    for (name, samples, classes) in [("digits", 1438, 10), ("heart", 216, 2)] {
        let data = synthetic(samples, classes, classes);
        // Class-major logits, as `W·Aᵀ` writes them.
        let logits: Vec<f32> = (0..classes)
            .flat_map(|c| data.x().as_slice().iter().skip(c).step_by(classes).copied())
            .collect();
        group.throughput(Throughput::Elements(logits.len() as u64));
        group.bench_function(name, |b| {
            b.iter(|| crossentropy_from_logits(black_box(&logits), classes, data.targets()));
        });
    }
    group.finish();
}

criterion_group!(benches, activations, loss);
criterion_main!(benches);
