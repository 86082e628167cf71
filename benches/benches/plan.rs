//! PLAN fit and predict at 10³, 10⁴, 10⁵ and 10⁶ rows × 64 features × 10
//! classes, for the linear potentiation and for tanh+sigmoid+relu (the
//! workloads timed on the reference in the benchmarks issue), to show how
//! cost grows with the data.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use plan_activations::Potentiation;
use plan_benches::synthetic;
use plan_core::{Classifier, PlanModel};
use std::hint::black_box;

fn plan(c: &mut Criterion) {
    for rows in [1_000usize, 10_000, 100_000, 1_000_000] {
        let data = synthetic(rows, 64, 10);
        let mut group = c.benchmark_group(format!("plan_{rows}x64x10"));
        group.throughput(Throughput::Elements(rows as u64));
        group.sample_size(if rows >= 1_000_000 { 10 } else { 20 });
        for name in ["linear", "tanh+sigmoid+relu"] {
            let pot: Potentiation = name.parse().unwrap_or_else(|_| Potentiation::linear());
            // The reference's plan_fit does not scale; compare like with like.
            let params = PlanModel::params().potentiation(pot).standardize(false);
            group.bench_with_input(BenchmarkId::new("fit", name), &data, |b, d| {
                b.iter(|| params.fit(black_box(d)))
            });
            let Ok(model) = params.fit(&data) else {
                continue;
            };
            group.bench_with_input(BenchmarkId::new("predict", name), &data, |b, d| {
                b.iter(|| model.predict_proba(black_box(d.x())));
            });
        }
        group.finish();
    }
}

criterion_group!(benches, plan);
criterion_main!(benches);
