//! bench-peers' workloads on our side: PLAN's fit and prediction at
//! 10³–10⁶ rows, ENE's generation at three population sizes, and two
//! training runs, each with the bytes and flops its floor counts.

use std::path::Path;

use ene_evolve::{Evolver, EvolverParams};
use ene_train::{Mode, PlanGenome, Silent, TrainParams, train_plan};
use plan_core::{Classifier, Dataset, PlanModel, train_test_split};
use rand::SeedableRng;

use crate::machine::{Machine, Stream, stream_rate};

/// A workload: its name (as the reference's `workloads.py` knows it), our
/// run, and the bytes read (from a working set of `working_set` bytes)
/// and written and the flops its floor counts.
pub struct Workload {
    /// Its name.
    pub name: String,
    /// One run of it.
    pub run: Box<dyn FnMut() -> Result<(), String>>,
    /// Bytes read.
    pub read_bytes: f64,
    /// The working set they are read from.
    pub working_set: f64,
    /// Bytes written.
    pub written_bytes: f64,
    /// Floating-point operations.
    pub flops: f64,
}

impl Workload {
    /// The least time `machine` can run it in: its streams at the rates of
    /// its working set, or its flops at the GEMM rate, whichever is
    /// longer; with the stream rates (bytes/s) it used.
    pub fn floor(&self, machine: &Machine) -> (f64, f64, Option<f64>) {
        let read = stream_rate(self.working_set, Stream::Read);
        let write =
            (self.written_bytes > 0.0).then(|| stream_rate(self.written_bytes, Stream::Write));
        let floor = (self.read_bytes / read + write.map_or(0.0, |r| self.written_bytes / r))
            .max(self.flops / (machine.gemm_gflop_per_s * 1e9));
        (floor, read, write)
    }
}

/// Every workload (`quick`: without the 10⁶-row ones), the heart split
/// read from `data_dir`.
pub fn workloads(quick: bool, data_dir: &Path) -> Result<Vec<Workload>, String> {
    let mut list = Vec::new();
    let sizes: &[usize] = if quick {
        &[1_000, 10_000, 100_000]
    } else {
        &[1_000, 10_000, 100_000, 1_000_000]
    };
    for &n in sizes {
        let data = crate::synthetic(n, 64, 10);
        let (f, c) = (64.0, 10.0);
        for (tag, pot) in [("linear", "linear"), ("tsr", "tanh+sigmoid+relu")] {
            let params = PlanModel::params()
                .potentiation(pot.parse().map_err(|e| format!("{e}"))?)
                .standardize(false)
                .build()
                .map_err(|e| e.to_string())?;
            let model = params.fit(&data).map_err(|e| e.to_string())?;
            let (d1, p1) = (data.clone(), params.clone());
            list.push(Workload {
                name: format!("fit-{tag}-{n}"),
                run: Box::new(move || p1.fit(&d1).map(|_| ()).map_err(|e| e.to_string())),
                read_bytes: n as f64 * f * 4.0,
                working_set: n as f64 * f * 4.0,
                written_bytes: 0.0,
                flops: 2.0 * n as f64 * f * c,
            });
            let d2 = data.clone();
            list.push(Workload {
                name: format!("predict-{tag}-{n}"),
                run: Box::new(move || {
                    model
                        .predict_proba(d2.x())
                        .map(|_| ())
                        .map_err(|e| e.to_string())
                }),
                read_bytes: n as f64 * f * 4.0,
                working_set: n as f64 * f * 4.0,
                written_bytes: n as f64 * c * 4.0,
                flops: 2.0 * n as f64 * f * c,
            });
        }
    }
    for p in [26usize, 100, 1000] {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(p as u64);
        let population: Vec<PlanGenome> = (0..p)
            .map(|_| PlanGenome::random(10, 64, &mut rng))
            .collect::<Result<_, _>>()
            .map_err(|e| e.to_string())?;
        let fitness: Vec<f64> = (0..p).map(|i| (i * 7919 % p) as f64 / p as f64).collect();
        let mut evolver = Evolver::new(EvolverParams::default(), 1);
        list.push(Workload {
            name: format!("evolver-{p}"),
            run: Box::new(move || {
                evolver
                    .next_generation(&population, &fitness)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            }),
            read_bytes: p as f64 * 640.0 * 4.0,
            working_set: p as f64 * 640.0 * 4.0,
            written_bytes: p as f64 * 640.0 * 4.0,
            flops: 0.0,
        });
    }
    let (heart, _) = plan_fixtures::HeartSplit::Test20
        .load_from(data_dir)
        .map_err(|e| e.to_string())?;
    list.push(training("learn-heart", heart, 100, 100)?);
    let digits = plan_fixtures::Fixture::Digits
        .load()
        .map_err(|e| e.to_string())?;
    let (train, _) = train_test_split(&digits, 0.2, 0, true).map_err(|e| e.to_string())?;
    list.push(training("learn-digits", train, 26, 20)?);
    Ok(list)
}

/// A weights-fit-start training run; its floor is one logits product per
/// genome per generation.
fn training(
    name: &str,
    data: Dataset,
    population: usize,
    generations: usize,
) -> Result<Workload, String> {
    let params = TrainParams::plan()
        .mode(Mode::WeightsFitStart)
        .population(population)
        .generations(generations)
        .build()
        .map_err(|e| e.to_string())?;
    let (n, f, c) = (
        data.n_samples() as f64,
        data.n_features() as f64,
        data.n_classes() as f64,
    );
    let work = (population * generations) as f64;
    Ok(Workload {
        name: name.into(),
        read_bytes: work * n * f * 4.0,
        working_set: n * f * 4.0,
        written_bytes: 0.0,
        flops: work * 2.0 * n * f * c,
        run: Box::new(move || {
            train_plan(&data, &params, &mut Silent)
                .map(|_| ())
                .map_err(|e| e.to_string())
        }),
    })
}
