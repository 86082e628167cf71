//! PLAN and MLP genomes and the models they stand for.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_evolve::Genome;
use ene_train::{MlpGenome, PlanGenome};
use plan_activations::Potentiation;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

#[test]
fn genomes_round_trip_through_their_models() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let classes = plan_core::Classes::new(vec![0.into(), 1.into(), 2.into()]).unwrap();
    let g = PlanGenome::random(3, 5, &mut rng).unwrap();
    assert!(
        PlanGenome::random(usize::MAX, 2, &mut rng).is_err(),
        "an overflowing shape"
    );
    let model = g.to_model(None, classes.clone()).unwrap();
    assert_eq!(PlanGenome::from_model(&model), g);
    let m = MlpGenome::random(&[5, 4, 3], None, &mut rng).unwrap();
    let model = m.to_model(None, classes).unwrap();
    assert_eq!(MlpGenome::from_model(&model).unwrap(), m);
    assert!(MlpGenome::random(&[5], None, &mut rng).is_err());
    assert!(MlpGenome::random(&[5, 0, 3], None, &mut rng).is_err());
    assert!(MlpGenome::random(&[5, 4, 3], Some(&[]), &mut rng).is_err());
    assert_eq!(m.chromosomes().matrices().len(), 2);
}

#[test]
fn fit_start_is_the_cumulative_fit() {
    let data = plan_fixtures::Fixture::Iris.load().unwrap();
    let pot: Potentiation = "tanh+sin_plus".parse().unwrap();
    let g = PlanGenome::fit_start(&data, &pot).unwrap();
    let model = plan_core::PlanModel::params()
        .potentiation(pot.clone())
        .standardize(false)
        .fit(&data)
        .unwrap();
    assert_eq!(g.weights(), model.weights());
    assert_eq!(g.potentiation(), pot);
}
