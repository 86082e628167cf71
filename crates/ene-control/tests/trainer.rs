//! The control trainer: it solves CartPole with PLAN genomes, MLP genomes
//! learn Pendulum, a run is the same for a seed on any number of
//! threads, and bad parameters are typed errors.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_control::{
    ControlError, ControlParams, Controller, ObsFeatures, train_control, train_control_mlp,
    train_population, train_search,
};
use ene_env::{Action, ActionSpace, Environment};
use ene_evolve::EvolveError;
use ene_fitness::GenerationRecord;
use ene_train::{MlpGenome, PlanGenome, Silent};
use plan_activations::Activation;
use rand::SeedableRng;

fn held_out() -> Vec<u64> {
    (1000..1010).collect()
}

#[test]
fn plan_genomes_solve_cartpole() {
    let params = ControlParams::builder()
        .population(20)
        .generations(30)
        .episodes(3)
        .seed(0)
        .target_return(475.0)
        .held_out(held_out())
        .build()
        .unwrap();
    let mut records: Vec<GenerationRecord> = Vec::new();
    let mut observer = |r: &GenerationRecord| records.push(r.clone());
    let result = train_control(&CartPole::new(), &params, &mut observer).unwrap();
    let solved = result.solved_at.expect("solved within 30 generations");
    assert_eq!(result.history.len(), solved + 1, "stopped at the target");
    assert_eq!(records, result.history);
    assert_eq!(result.held_out_returns.len(), result.history.len());
    // CartPole-v1's threshold: 475 over held-out episodes.
    assert!(result.best.evaluate(&CartPole::new(), &held_out()).unwrap() >= 475.0);
    assert!(result.best.normalizer.is_none());
}

#[test]
fn mlp_genomes_with_normalised_observations_learn_pendulum() {
    // A property of every run, not a seed known to solve: over the first
    // three seeds, 30 generations of 30 genomes improve the held-out return
    // by more than 250 (measured over seeds 0–9: by 321 to 953, from about
    // −1100). How often a run solves Pendulum (−200) is reproduce-paper's
    // to report, at a larger budget.
    let env = Pendulum::new();
    for seed in 0..3 {
        let params = ControlParams::builder()
            .population(30)
            .generations(30)
            .episodes(3)
            .seed(seed)
            .held_out(held_out())
            .normalize_observations(true)
            .build()
            .unwrap();
        let result =
            train_control_mlp(&env, &[16], Some(Activation::Tanh), &params, &mut Silent).unwrap();
        let first = result.held_out_returns[0];
        let best = result
            .held_out_returns
            .iter()
            .copied()
            .fold(f64::MIN, f64::max);
        assert!(best > first + 250.0, "seed {seed}: {first} to {best}");
        // The controller carries the normaliser it was scored with:
        // evaluating it again gives the held-out return that judged it.
        assert!(result.best.normalizer.is_some());
        assert_eq!(
            result.best.evaluate(&env, &held_out()).unwrap(),
            best,
            "seed {seed}"
        );
    }
}

#[test]
fn quadratic_features_widen_the_policy_and_travel_with_the_controller() {
    let params = ControlParams::builder()
        .population(20)
        .generations(30)
        .seed(1)
        .target_return(475.0)
        .held_out(held_out())
        .features(ObsFeatures::Quadratic)
        .build()
        .unwrap();
    let result = train_control(&CartPole::new(), &params, &mut Silent).unwrap();
    // 4 values and their 10 products.
    assert_eq!(result.best.genome.weights().cols(), 14);
    assert_eq!(result.best.features, ObsFeatures::Quadratic);
    assert!(result.solved_at.is_some());
    assert!(result.best.evaluate(&CartPole::new(), &held_out()).unwrap() >= 475.0);
    // The same genome read as raw observations is a different policy.
    let raw = Controller {
        features: ObsFeatures::Raw,
        ..result.best.clone()
    };
    // Read as raw observations, the genome does not fit: 4 values where
    // it reads 14 is an error, not a policy acting on zeros.
    assert!(matches!(
        raw.evaluate(&CartPole::new(), &held_out()),
        Err(ControlError::ObservationLength { .. })
    ));
}

#[test]
fn a_run_is_the_same_on_one_and_two_threads() {
    let params = ControlParams::builder()
        .population(10)
        .generations(5)
        .episodes(2)
        .seed(3)
        .normalize_observations(true)
        .held_out(vec![7, 8])
        .build()
        .unwrap();
    let run = || {
        let r = train_control(&Acrobot::new(), &params, &mut Silent).unwrap();
        let m = train_control_mlp(
            &MountainCarContinuous::new(),
            &[4],
            None,
            &params,
            &mut Silent,
        )
        .unwrap();
        let fitness = |h: &[GenerationRecord]| h.iter().map(|h| h.best_fitness).collect::<Vec<_>>();
        (
            r.best,
            fitness(&r.history),
            m.best,
            fitness(&m.history),
            m.held_out_returns,
        )
    };
    let on = |threads| plan_fixtures::on_threads(threads, run).unwrap();
    assert_eq!(on(1), on(2));
}

#[test]
fn policies_respect_the_action_space() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let pendulum = Pendulum::new();
    let plan = Controller::new(PlanGenome::random(1, 3, &mut rng).unwrap());
    let mlp = Controller::new(MlpGenome::random(&[3, 5, 1], None, &mut rng).unwrap());
    let (mut a, mut b) = (plan.actor(&pendulum), mlp.actor(&pendulum));
    for i in 0..50 {
        let obs = [(i as f32).cos(), (i as f32).sin(), i as f32 - 25.0];
        for action in [a.act(&obs).unwrap(), b.act(&obs).unwrap()] {
            match action {
                Action::Continuous(u) => assert!(u.len() == 1 && (-2.0..=2.0).contains(&u[0])),
                Action::Discrete(_) => panic!("Pendulum is continuous"),
            }
        }
    }
    let cartpole = CartPole::new();
    assert_eq!(cartpole.action_space(), ActionSpace::Discrete(2));
    let mlp = Controller::new(MlpGenome::random(&[4, 3, 2], None, &mut rng).unwrap());
    let mut actor = mlp.actor(&cartpole);
    assert!(matches!(actor.act(&[0.1; 4]), Ok(Action::Discrete(a)) if a < 2));
    // An observation of another task is an error, not a policy on zeros.
    assert_eq!(
        actor.act(&[0.1; 3]).unwrap_err(),
        ControlError::ObservationLength {
            expected: 4,
            found: 3
        }
    );
}

#[test]
fn bad_parameters_are_typed_errors() {
    let env = CartPole::new();
    let base = || ControlParams::builder().population(4).generations(2);
    let invalid = |r: Result<ControlParams, ControlError>, name: &str| match r {
        Err(ControlError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
        other => panic!("expected an invalid {name}, got {other:?}"),
    };
    invalid(base().episodes(0).build(), "episodes");
    invalid(base().generations(0).build(), "generations");
    invalid(base().target_return(f64::NAN).build(), "target_return");
    assert!(matches!(
        base().population(5).build(),
        Err(ControlError::Evolve(EvolveError::OddPopulation(5)))
    ));
    assert!(matches!(
        base().population(0).build(),
        Err(ControlError::Evolve(EvolveError::EmptyPopulation))
    ));
    let base = base().build().unwrap();
    // A Pendulum-shaped genome for CartPole.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let wrong: Vec<PlanGenome> = (0..4)
        .map(|_| PlanGenome::random(1, 3, &mut rng).unwrap())
        .collect();
    let err = train_population(&env, &base, wrong, &mut Silent).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the policy has 3 inputs, but CartPole-v1 needs 4"
    );
}

#[test]
fn env_steps_count_every_scoring_rollout() {
    // Pendulum never terminates early: 200 steps an episode.
    let params = ControlParams::builder()
        .population(4)
        .generations(3)
        .episodes(2)
        .held_out(held_out())
        .build()
        .unwrap();
    let result = train_control(&Pendulum::new(), &params, &mut Silent).unwrap();
    assert_eq!(result.env_steps, vec![1600, 3200, 4800]);
    // CartPole's episodes end when the pole falls: fewer steps, counted.
    let result = train_control(&CartPole::new(), &params, &mut Silent).unwrap();
    let per_generation: Vec<u64> = std::iter::once(result.env_steps[0])
        .chain(result.env_steps.windows(2).map(|w| w[1] - w[0]))
        .collect();
    assert!(
        per_generation.iter().all(|&n| (8..=4000).contains(&n)),
        "{per_generation:?}"
    );
    assert!(
        per_generation.iter().any(|&n| n < 4000),
        "{per_generation:?}"
    );
}

#[test]
fn a_time_limit_stops_the_run_after_the_generation_that_passes_it() {
    let params = ControlParams::builder()
        .population(4)
        .generations(1000)
        .time_limit(std::time::Duration::ZERO)
        .build()
        .unwrap();
    let result = train_control(&Pendulum::new(), &params, &mut Silent).unwrap();
    assert_eq!(result.history.len(), 1);
}

/// Another strategy through the same trainer: CMA-ES and ARS on PLAN
/// genomes of a fixed (linear) potentiation solve CartPole, and the
/// environment-step budget stops a run after the generation that spends it.
#[test]
fn other_strategies_train_through_the_same_loop_within_a_step_budget() {
    use ene_baselines::{Ars, ArsParams, CmaEs, CmaEsParams};
    let env = CartPole::new();
    let start = PlanGenome::new(
        plan_core::Matrix::zeros(2, 4).unwrap(),
        &plan_activations::Potentiation::linear(),
    );
    let params = ControlParams::builder()
        .generations(60)
        .target_return(475.0)
        .held_out(held_out())
        .build()
        .unwrap();
    let mut cma = CmaEs::new(
        start.clone(),
        CmaEsParams::builder().seed(1).build().unwrap(),
    )
    .unwrap();
    let result = train_search(&env, &params, &mut cma, &mut Silent).unwrap();
    assert!(
        result.solved_at.is_some(),
        "CMA-ES: {:?}",
        result.held_out_returns
    );
    let mut ars = Ars::new(start.clone(), ArsParams::builder().seed(1).build().unwrap()).unwrap();
    let result = train_search(&env, &params, &mut ars, &mut Silent).unwrap();
    assert!(
        result.solved_at.is_some(),
        "ARS: {:?}",
        result.held_out_returns
    );

    let budget = ControlParams::builder()
        .generations(1000)
        .env_step_budget(5_000)
        .build()
        .unwrap();
    let mut ars = Ars::new(start, ArsParams::default()).unwrap();
    let result = train_search(&env, &budget, &mut ars, &mut Silent).unwrap();
    let steps = &result.env_steps;
    assert!(steps[steps.len() - 1] >= 5_000);
    assert!(
        steps.len() < 2 || steps[steps.len() - 2] < 5_000,
        "ran past the budget"
    );
}
