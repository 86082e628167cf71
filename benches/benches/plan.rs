//! PLAN fit and predict on 100,000 × 64 samples with 10 classes, for the
//! linear potentiation and for tanh+sigmoid+relu (the workloads timed on
//! the reference in the benchmarks issue).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use plan_activations::Potentiation;
use plan_benches::synthetic;
use plan_core::{Classifier, PlanModel};
use std::hint::black_box;

fn plan(c: &mut Criterion) {
    let data = synthetic(100_000, 64, 10);
    let mut group = c.benchmark_group("plan_100000x64x10");
    group.throughput(Throughput::Elements(data.n_samples() as u64));
    group.sample_size(20);
    for name in ["linear", "tanh+sigmoid+relu"] {
        let pot: Potentiation = name.parse().unwrap_or_else(|_| Potentiation::linear());
        // The reference's plan_fit does not scale; compare like with like.
        let params = PlanModel::params().potentiation(pot).standardize(false);
        group.bench_function(format!("fit/{name}"), |b| {
            b.iter(|| params.fit(black_box(&data)))
        });
        let Ok(model) = params.fit(&data) else {
            continue;
        };
        group.bench_function(format!("predict/{name}"), |b| {
            b.iter(|| model.predict_proba(black_box(data.x())));
        });
    }
    group.finish();
}

criterion_group!(benches, plan);
criterion_main!(benches);
