//! The training drivers: every mode against the plain fit, stop rules,
//! history, determinism and parameter errors.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_evolve::EvolveError;
use ene_train::{
    GenerationRecord, Mode, PlanGenome, Silent, StopReason, TrainError, TrainParams, train_mlp,
    train_plan,
};
use plan_activations::Activation;
use plan_core::{Classifier, Dataset, Matrix, train_test_split};
use plan_fixtures::Fixture;

fn test_accuracy(model: &impl Classifier, test: &Dataset) -> f64 {
    let p = model.predict_indices(test.x()).unwrap();
    p.iter().zip(test.targets()).filter(|(a, b)| a == b).count() as f64 / test.n_samples() as f64
}

/// Mean test accuracy of `mode` over `seeds` 80/20 splits.
fn mean_accuracy(data: &Dataset, mode: Mode, seeds: u64) -> f64 {
    let total: f64 = (0..seeds)
        .map(|seed| {
            let (train, test) = train_test_split(data, 0.2, seed, true).unwrap();
            let params = TrainParams::plan()
                .mode(mode)
                .generations(30)
                .seed(seed)
                .build()
                .unwrap();
            test_accuracy(
                &train_plan(&train, &params, &mut Silent).unwrap().model,
                &test,
            )
        })
        .sum();
    total / seeds as f64
}

#[test]
fn a_fit_start_is_never_worse_than_the_plain_fit_it_contains() {
    // Generation 0 of weights-fit-start holds the cumulative fit of every
    // pool activation, linear among them, on the same scaled data as the
    // plain fit; the best genome is kept. So its best training fitness is
    // at least the plain fit's, generation after generation (up to the
    // rounding of two loss routes: probabilities against logits).
    for fixture in [Fixture::Iris, Fixture::Wine, Fixture::BreastCancer] {
        let data = fixture.load().unwrap();
        let plain = TrainParams::plan().mode(Mode::Cumulative).build().unwrap();
        let plain = train_plan(&data, &plain, &mut Silent).unwrap().history[0].best_fitness;
        let evolved = TrainParams::plan().generations(10).build().unwrap();
        let history = train_plan(&data, &evolved, &mut Silent).unwrap().history;
        for r in &history {
            assert!(
                r.best_fitness >= plain - 1e-5,
                "{fixture:?} generation {}: {} < {plain}",
                r.generation,
                r.best_fitness
            );
        }
    }
}

#[test]
fn evolved_modes_hold_up_on_held_out_data() {
    // Test accuracy, mean of 10 seeds' 80/20 splits: no evolved mode falls
    // more than 0.03 below the plain fit (measured at 10 seeds: the largest
    // shortfall is weights on wine, about 0.005; a broken evolver falls to
    // chance, 0.33). A margin, not a strict order: 10 means of 30 or 36
    // test samples move by 0.01 from one seed set to the next.
    let seeds = 10;
    for fixture in [Fixture::Iris, Fixture::Wine] {
        let data = fixture.load().unwrap();
        let plain = mean_accuracy(&data, Mode::Cumulative, seeds);
        for mode in [Mode::Activations, Mode::Weights, Mode::WeightsFitStart] {
            let evolved = mean_accuracy(&data, mode, seeds);
            assert!(
                evolved >= plain - 0.03,
                "{fixture:?} {mode}: {evolved:.3} vs plain {plain:.3}"
            );
        }
    }
}

#[test]
fn history_has_one_record_per_generation_and_the_observer_sees_each() {
    let data = Fixture::Iris.load().unwrap();
    let params = TrainParams::plan()
        .mode(Mode::Weights)
        .generations(7)
        .seed(3)
        .build()
        .unwrap();
    let mut seen: Vec<GenerationRecord> = Vec::new();
    let mut observer = |r: &GenerationRecord| seen.push(r.clone());
    let trained = train_plan(&data, &params, &mut observer).unwrap();
    assert_eq!(trained.history.len(), 7);
    assert_eq!(trained.stop, StopReason::Generations);
    assert_eq!(seen, trained.history);
    for (i, r) in trained.history.iter().enumerate() {
        assert_eq!(r.generation, i);
        assert!(r.best_fitness >= r.mean_fitness);
        assert!((0.0..=1.0).contains(&r.accuracy) && r.loss >= 0.0 && r.potentiation_len >= 1);
    }
    assert!(
        trained
            .history
            .windows(2)
            .all(|w| w[0].elapsed_seconds <= w[1].elapsed_seconds)
    );
    // The best genome is kept, so on a fixed scoring set the best fitness
    // never falls.
    assert!(
        trained
            .history
            .windows(2)
            .all(|w| w[1].best_fitness >= w[0].best_fitness)
    );
}

#[test]
fn a_reached_target_stops_the_run() {
    let data = Fixture::Iris.load().unwrap();
    let params = TrainParams::plan()
        .target_accuracy(0.5)
        .seed(1)
        .build()
        .unwrap();
    let trained = train_plan(&data, &params, &mut Silent).unwrap();
    assert_eq!(trained.stop, StopReason::TargetAccuracy);
    assert_eq!(trained.history.len(), 1);
    assert!(trained.history[0].accuracy >= 0.5);
    let params = TrainParams::plan()
        .target_loss(10.0)
        .seed(1)
        .build()
        .unwrap();
    assert_eq!(
        train_plan(&data, &params, &mut Silent).unwrap().stop,
        StopReason::TargetLoss
    );
    let params = TrainParams::plan()
        .mode(Mode::Activations)
        .early_stop(true)
        .generations(50)
        .build()
        .unwrap();
    let trained = train_plan(&data, &params, &mut Silent).unwrap();
    assert_eq!(trained.stop, StopReason::NoImprovement);
    let h = &trained.history;
    assert!(h.len() < 50 && h[h.len() - 1].accuracy <= h[h.len() - 2].accuracy);
}

#[test]
fn the_same_seed_gives_the_same_model_on_any_thread_count() {
    let data = Fixture::Wine.load().unwrap();
    let run = |seed| {
        let params = TrainParams::plan()
            .generations(10)
            .batch_fraction(0.5)
            .seed(seed)
            .build()
            .unwrap();
        let t = train_plan(&data, &params, &mut Silent).unwrap();
        (
            t.model,
            t.history.iter().map(|r| r.best_fitness).collect::<Vec<_>>(),
        )
    };
    let one = plan_fixtures::on_threads(1, || run(4)).unwrap();
    let two = plan_fixtures::on_threads(2, || run(4)).unwrap();
    assert_eq!(one, two);
    assert_ne!(one.1, run(5).1, "another seed, another run");
}

#[test]
fn cumulative_mode_is_the_plain_fit() {
    let data = Fixture::Iris.load().unwrap();
    let pot = "tanh+linear".parse().unwrap();
    let params = TrainParams::plan()
        .mode(Mode::Cumulative)
        .potentiation(pot)
        .build()
        .unwrap();
    let trained = train_plan(&data, &params, &mut Silent).unwrap();
    let plain = plan_core::PlanModel::params()
        .potentiation("tanh+linear".parse().unwrap())
        .fit(&data)
        .unwrap();
    assert_eq!(trained.model, plain);
    assert_eq!(
        (trained.history.len(), trained.stop),
        (1, StopReason::CumulativeFit)
    );
}

#[test]
fn a_fit_start_tries_every_pool_activation() {
    // Generation 0 holds one genome per pool activation, each fitted with
    // its own potentiation: resuming from it for one generation must score
    // exactly as a fresh fit start.
    let data = Fixture::Iris.load().unwrap();
    let params = TrainParams::plan().generations(1).seed(2).build().unwrap();
    let fresh = train_plan(&data, &params, &mut Silent).unwrap();
    let scaler = plan_core::StandardScaler::fit(data.x()).unwrap();
    let scaled = Dataset::from_indices(
        scaler.transform(data.x()).unwrap(),
        data.targets().to_vec(),
        data.classes().clone(),
    )
    .unwrap();
    let mut start: Vec<PlanGenome> = Activation::ALL
        .iter()
        .map(|&a| {
            PlanGenome::fit_start(&scaled, &plan_activations::Potentiation::single(a)).unwrap()
        })
        .collect();
    start.push(start[0].clone());
    let distinct: std::collections::BTreeSet<String> =
        start.iter().map(|g| g.potentiation().to_string()).collect();
    assert_eq!(distinct.len(), 25);
    let resumed = TrainParams::plan()
        .generations(1)
        .start_population(start)
        .build()
        .unwrap();
    let resumed = train_plan(&data, &resumed, &mut Silent).unwrap();
    assert_eq!(
        resumed.history[0].best_fitness,
        fresh.history[0].best_fitness
    );
}

#[test]
fn training_resumes_from_a_start_genome() {
    let data = Fixture::Wine.load().unwrap();
    let first = TrainParams::plan().generations(10).seed(1).build().unwrap();
    let first = train_plan(&data, &first, &mut Silent).unwrap();
    let genome = PlanGenome::from_model(&first.model);
    // Resuming keeps the scaler semantics: the model's genome lives in the
    // scaled space, and the resumed run scales the same data the same way.
    let resumed = TrainParams::plan()
        .generations(5)
        .start_genome(genome.clone())
        .population(10)
        .build()
        .unwrap();
    assert_eq!(resumed.population(), 10);
    let resumed = train_plan(&data, &resumed, &mut Silent).unwrap();
    let best_before = first
        .history
        .iter()
        .map(|r| r.best_fitness)
        .fold(f64::MIN, f64::max);
    assert!(
        resumed.history[0].best_fitness >= best_before - 1e-9,
        "the start genome is scored as before"
    );
    assert!(
        TrainParams::plan()
            .start_genome(genome.clone())
            .start_population(vec![genome; 2])
            .build()
            .is_err()
    );
}

#[test]
fn guards_against_overfitting_shorten_potentiations() {
    let data = Fixture::Wine.load().unwrap();
    let lengths = |penalty: f64| -> usize {
        (0..3)
            .map(|seed| {
                let params = TrainParams::plan()
                    .mode(Mode::Activations)
                    .generations(30)
                    .length_penalty(penalty)
                    .validation_fraction(0.25)
                    .seed(seed)
                    .build()
                    .unwrap();
                train_plan(&data, &params, &mut Silent)
                    .unwrap()
                    .model
                    .potentiation()
                    .len()
            })
            .sum()
    };
    let (free, penalised) = (lengths(0.0), lengths(0.05));
    assert!(penalised <= free, "penalised {penalised} vs free {free}");
    assert_eq!(
        penalised, 3,
        "a strong penalty keeps one activation per run"
    );
}

#[test]
fn mlps_train_with_the_same_evolver() {
    let data = Fixture::Iris.load().unwrap();
    let (train, test) = train_test_split(&data, 0.2, 0, true).unwrap();
    let params = TrainParams::mlp()
        .hidden(vec![8])
        .hidden_activations(vec![Activation::Tanh])
        .generations(40)
        .seed(0)
        .build()
        .unwrap();
    let trained = train_mlp(&train, &params, &mut Silent).unwrap();
    assert_eq!(trained.history.len(), 40);
    assert_eq!(trained.model.layers().len(), 2);
    assert!(
        test_accuracy(&trained.model, &test) > 0.6,
        "well above chance (1/3)"
    );
}

#[test]
fn bad_parameters_are_typed_errors() {
    let b = TrainParams::plan;
    assert!(matches!(
        b().population(27).build(),
        Err(TrainError::Evolve(EvolveError::OddPopulation(27)))
    ));
    assert!(matches!(
        b().population(20).build(),
        Err(TrainError::InvalidParameter {
            name: "population",
            ..
        })
    ));
    assert!(b().mode(Mode::Weights).population(20).build().is_ok());
    assert!(matches!(
        b().generations(0).build(),
        Err(TrainError::InvalidParameter {
            name: "generations",
            ..
        })
    ));
    assert!(matches!(
        b().batch_fraction(0.0).build(),
        Err(TrainError::InvalidParameter {
            name: "batch_fraction",
            ..
        })
    ));
    assert!(b().batch_fraction(1.0).build().is_ok());
    assert!(matches!(
        b().validation_fraction(1.0).build(),
        Err(TrainError::InvalidParameter { .. })
    ));
    assert!(matches!(
        b().target_accuracy(1.5).build(),
        Err(TrainError::InvalidParameter {
            name: "target_accuracy",
            ..
        })
    ));
    assert!(matches!(
        b().target_loss(-1.0).build(),
        Err(TrainError::InvalidParameter { .. })
    ));
    assert!(matches!(
        b().length_penalty(f64::NAN).build(),
        Err(TrainError::InvalidParameter { .. })
    ));
    assert!(matches!(
        b().impacts(-1.0, 0.1).build(),
        Err(TrainError::InvalidParameter { .. })
    ));
    assert!("nope".parse::<Mode>().is_err());
    assert_eq!(
        "weights-fit-start".parse::<Mode>().unwrap(),
        Mode::WeightsFitStart
    );

    let data = Fixture::Iris.load().unwrap();
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(0);
    let wrong = vec![
        PlanGenome::random(2, 4, &mut rng).unwrap(),
        PlanGenome::random(2, 4, &mut rng).unwrap(),
    ];
    let params = b().start_population(wrong).build().unwrap();
    assert!(matches!(
        train_plan(&data, &params, &mut Silent),
        Err(TrainError::ShapeMismatch { index: 0, .. })
    ));
    let one_class = Dataset::new(Matrix::new(2, 1, vec![0.0, 1.0]).unwrap(), [1, 1]).unwrap();
    assert!(train_plan(&one_class, &b().build().unwrap(), &mut Silent).is_err());
    let mlp = TrainParams::mlp().hidden(vec![2]).build().unwrap();
    assert!(
        train_mlp(&one_class, &mlp, &mut Silent).is_err(),
        "both trainers refuse one class"
    );
    let m = TrainParams::mlp;
    assert!(matches!(
        m().hidden(vec![4, 0]).build(),
        Err(TrainError::InvalidParameter { name: "hidden", .. })
    ));
    assert!(matches!(
        m().hidden(vec![4]).hidden_activations(vec![]).build(),
        Err(TrainError::InvalidParameter {
            name: "hidden_activations",
            ..
        })
    ));
    assert!(m().population(4).build().is_ok(), "no fit start for an MLP");
}

/// The trainers score populations with their own kernel; outside them a
/// genome is scored by `score_plan_genome`. Both give the same fitness:
/// the best genome a run returns scores, on the data it was trained on,
/// the best fitness its history records.
#[test]
fn the_trainers_kernel_and_score_plan_genome_agree() {
    use ene_fitness::WalsWeights;
    use ene_train::score_plan_genome;
    for (fixture, mode) in [
        (Fixture::Iris, Mode::WeightsFitStart),
        (Fixture::Wine, Mode::Weights),
        (Fixture::Iris, Mode::Activations),
    ] {
        let data = fixture.load().unwrap();
        for seed in 0..2 {
            let params = TrainParams::plan()
                .mode(mode)
                .generations(8)
                .seed(seed)
                .build()
                .unwrap();
            let trained = train_plan(&data, &params, &mut Silent).unwrap();
            let genome = PlanGenome::from_model(&trained.model);
            let x = match trained.model.input().scaler() {
                Some(s) => s.transform(data.x()).unwrap(),
                None => data.x().clone(),
            };
            let score =
                score_plan_genome(&genome, x.view(), data.targets(), data.classes()).unwrap();
            let recorded = trained
                .history
                .iter()
                .map(|r| r.best_fitness)
                .fold(f64::MIN, f64::max);
            let fitness = score.fitness(WalsWeights::default());
            assert!(
                (fitness - recorded).abs() <= 1e-5 * recorded.abs().max(1.0),
                "{fixture:?} {mode:?} seed {seed}: {fitness} scored, {recorded} recorded"
            );
        }
    }
    // Shapes that do not fit are errors, not scores.
    let data = Fixture::Iris.load().unwrap();
    let genome = PlanGenome::new(Matrix::zeros(3, 2).unwrap(), &"linear".parse().unwrap());
    assert!(score_plan_genome(&genome, data.x().view(), data.targets(), data.classes()).is_err());
    let genome = PlanGenome::new(Matrix::zeros(3, 4).unwrap(), &"linear".parse().unwrap());
    assert!(
        score_plan_genome(
            &genome,
            data.x().view(),
            &data.targets()[1..],
            data.classes()
        )
        .is_err()
    );
}
