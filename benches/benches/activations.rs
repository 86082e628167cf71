//! Each pool activation alone, and a three-activation potentiation, over a
//! batch of 100,000 × 64 values (elements per second).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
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

criterion_group!(benches, activations);
criterion_main!(benches);
