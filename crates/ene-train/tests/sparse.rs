//! ENE's activation search on sparse samples: digits (64 pixels, about
//! half of them 0) as a sparse matrix.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_train::{Mode, Silent, TrainParams, train_plan_sparse};
use plan_core::{PlanModel, SparseMatrix};

fn digits() -> (SparseMatrix, Vec<usize>, plan_core::Classes) {
    let data = plan_fixtures::Fixture::Digits.load().unwrap();
    let x = SparseMatrix::from_dense(data.x()).unwrap();
    (x, data.targets().to_vec(), data.classes().clone())
}

fn accuracy(model: &PlanModel, x: &SparseMatrix, targets: &[usize]) -> f64 {
    let predicted = model.predict_indices_sparse(x).unwrap();
    let hits = predicted
        .iter()
        .zip(targets)
        .filter(|(p, t)| p == t)
        .count();
    hits as f64 / targets.len() as f64
}

/// In every search mode the model returned is the best genome's: its
/// accuracy on the scoring samples (here the training samples) is the
/// best record's, and the search never ends below its first generation.
#[test]
fn every_search_returns_its_best_genome() {
    let (x, targets, classes) = digits();
    for mode in [Mode::Activations, Mode::Weights, Mode::WeightsFitStart] {
        let params = TrainParams::plan()
            .mode(mode)
            .population(26)
            .generations(6)
            .seed(3)
            .build()
            .unwrap();
        let trained =
            train_plan_sparse(&x, &targets, classes.clone(), &params, &mut Silent).unwrap();
        assert_eq!(trained.history.len(), 6);
        let best = trained
            .history
            .iter()
            .max_by(|a, b| a.best_fitness.total_cmp(&b.best_fitness))
            .unwrap();
        let ours = accuracy(&trained.model, &x, &targets);
        assert!(
            (ours - best.accuracy).abs() < 1e-12,
            "{}: {ours} vs {}",
            mode.name(),
            best.accuracy
        );
        assert_eq!(trained.model.potentiation().len(), best.potentiation_len);
        assert!(best.best_fitness >= trained.history[0].best_fitness);
    }
}

/// A fit start begins from each pool activation's cumulative fit: its
/// first generation is at least as good as the plain linear fit.
#[test]
fn a_fit_start_begins_at_the_plain_fits() {
    let (x, targets, classes) = digits();
    let params = TrainParams::plan()
        .mode(Mode::WeightsFitStart)
        .generations(1)
        .build()
        .unwrap();
    let trained = train_plan_sparse(&x, &targets, classes.clone(), &params, &mut Silent).unwrap();
    let plain = PlanModel::params()
        .fit_sparse(&x, &targets, classes)
        .unwrap();
    assert!(trained.history[0].accuracy >= accuracy(&plain, &x, &targets) - 1e-12);
}

/// With a validation fraction, genomes are fitted on the rest and scored
/// on it; on any thread count the run is the same.
#[test]
fn a_validated_search_is_the_same_on_any_thread_count() {
    let (x, targets, classes) = digits();
    for mode in [Mode::Activations, Mode::WeightsFitStart] {
        let params = TrainParams::plan()
            .mode(mode)
            .population(26)
            .generations(4)
            .validation_fraction(0.25)
            .batch_fraction(0.5)
            .seed(5)
            .build()
            .unwrap();
        let run = |threads: usize| {
            plan_fixtures::on_threads(threads, || {
                train_plan_sparse(&x, &targets, classes.clone(), &params, &mut Silent).unwrap()
            })
            .unwrap()
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(one.model, two.model, "{}", mode.name());
        assert_eq!(one.history.len(), two.history.len());
        for (a, b) in one.history.iter().zip(&two.history) {
            assert_eq!((a.best_fitness, a.accuracy), (b.best_fitness, b.accuracy));
        }
    }
}

/// The cumulative mode is plan-core's sparse fit.
#[test]
fn cumulative_is_the_plain_fit() {
    let (x, targets, classes) = digits();
    let params = TrainParams::plan().mode(Mode::Cumulative).build().unwrap();
    let trained = train_plan_sparse(&x, &targets, classes.clone(), &params, &mut Silent).unwrap();
    let plain = PlanModel::params()
        .fit_sparse(&x, &targets, classes)
        .unwrap();
    assert_eq!(trained.model, plain);
    let acc = accuracy(&plain, &x, &targets);
    assert!((trained.history[0].accuracy - acc).abs() < 1e-12);
}

/// Generation 0 of every search is the dense search's, to rounding (the
/// same genomes, scored by a sparse product instead of a dense one); the
/// activation search, whose weights are refitted each time, stays the same
/// run: the same potentiation and fitness generation by generation. (The
/// weight modes part once rounding flips a choice.)
#[test]
fn a_sparse_search_is_the_dense_search_of_the_same_values() {
    let (x, targets, classes) = digits();
    let data = plan_fixtures::Fixture::Digits.load().unwrap();
    for mode in [Mode::Activations, Mode::Weights, Mode::WeightsFitStart] {
        let params = TrainParams::plan()
            .mode(mode)
            .generations(4)
            .seed(2)
            .build()
            .unwrap();
        let sparse =
            train_plan_sparse(&x, &targets, classes.clone(), &params, &mut Silent).unwrap();
        let dense = ene_train::train_plan(&data, &params, &mut Silent).unwrap();
        let compared = if mode == Mode::Activations { 4 } else { 1 };
        for (a, b) in sparse.history.iter().zip(&dense.history).take(compared) {
            assert!(
                (a.best_fitness - b.best_fitness).abs() < 1e-6,
                "{}: {a:?} vs {b:?}",
                mode.name()
            );
        }
        if mode == Mode::Activations {
            assert_eq!(sparse.model.potentiation(), dense.model.potentiation());
        }
    }
}
