//! Invariants of a whole generation, determinism and parameter errors.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::Parts;

use ene_evolve::{
    AskTell, BlockScale, Chromosomes, Deviations, EvolveError, Evolver, EvolverParams,
    FitnessShaping, Genome, ParentPolicy, Strategy, WeightMutation,
};
use plan_core::Matrix;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn population(p: usize, rows: usize, cols: usize, seed: u64) -> Vec<Chromosomes> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..p).map(|_| common::plan(rows, cols, &mut rng)).collect()
}

fn fitness_of(pop: &[Chromosomes]) -> Vec<f64> {
    pop.iter()
        .map(|g| f64::from(g.weights().as_slice().iter().sum::<f32>()))
        .collect()
}

fn shape(g: &Chromosomes) -> (usize, usize) {
    (g.weights().rows(), g.weights().cols())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Relative block scaling is ALGORITHM.md's scaling whenever the best
    /// fitness is the largest |f| (here: every fitness ≥ 0), and acts when
    /// every fitness is negative (nf of the best below 0.5).
    #[test]
    fn relative_block_scale_acts_only_where_the_best_normalises_below_one(
        half in 8usize..12, seed in any::<u64>(),
    ) {
        let pop = population(half * 2, 4, 6, seed);
        let next = |fitness: &[f64], scale| {
            let params = EvolverParams::builder().block_scale(scale).build().unwrap();
            Evolver::new(params, seed).next_generation(&pop, fitness).unwrap()
        };
        let positive: Vec<f64> = (0..pop.len()).map(|i| 1.0 + i as f64).collect();
        prop_assert_eq!(
            next(&positive, BlockScale::Fitness),
            next(&positive, BlockScale::RelativeToBest)
        );
        // Returns of −100 … −100 − 10·P: the best normalises to about 0.1.
        let negative: Vec<f64> = positive.iter().map(|f| -100.0 - 10.0 * f).collect();
        let (spec, relative) = (next(&negative, BlockScale::Fitness), next(&negative, BlockScale::RelativeToBest));
        // Children (the first half, less the kept best) differ in what
        // they took (all alike only if each took its block from the best
        // itself, below 0.11^7 here); mutants come from their own streams
        // and are equal.
        prop_assert_ne!(&spec[1..half], &relative[1..half]);
        prop_assert_eq!(&spec[half..], &relative[half..]);
    }

    #[test]
    fn size_and_shapes_are_preserved_and_the_best_is_kept(
        half in 1usize..12, rows in 1usize..5, cols in 1usize..7, seed in any::<u64>(),
        explorer in any::<bool>(), strategy in prop::sample::select(vec![Strategy::NormalSelective, Strategy::LessSelective, Strategy::MoreSelective]),
    ) {
        let pop = population(half * 2, rows, cols, seed);
        let fit = fitness_of(&pop);
        let policy = if explorer { ParentPolicy::Explorer } else { ParentPolicy::Aggressive };
        let params = EvolverParams::builder().policy(policy).strategy(strategy).build().unwrap();
        let mut ev = Evolver::new(params, seed);
        let next = ev.next_generation(&pop, &fit).unwrap();
        prop_assert_eq!(next.len(), pop.len());
        prop_assert!(next.iter().all(|g| shape(g) == (rows, cols)));
        prop_assert!(next.iter().all(|g| !g.genes().is_empty()));
        // Best: the highest fitness, the last one on ties (ascending sort).
        let best = (0..pop.len()).max_by(|&a, &b| fit[a].total_cmp(&fit[b]).then(a.cmp(&b))).unwrap();
        prop_assert_eq!(&next[0], &pop[best]);
        prop_assert_eq!(ev.generation(), 1);
    }

    #[test]
    fn without_weight_evolution_no_weight_changes(half in 1usize..10, seed in any::<u64>()) {
        let pop = population(half * 2, 3, 4, seed);
        let fit = fitness_of(&pop);
        let params = EvolverParams::builder().weight_evolve(false).activation_mutate_prob(1.0).build().unwrap();
        let next = Evolver::new(params, seed).next_generation(&pop, &fit).unwrap();
        for g in &next {
            prop_assert!(pop.iter().any(|p| p.weights().as_slice().iter().map(|v| v.to_bits()).eq(g.weights().as_slice().iter().map(|v| v.to_bits()))));
        }
    }
}

#[test]
fn mutants_come_from_the_bad_half_at_the_configured_rate() {
    // No mutation and no crossover change: a mutant is an exact copy of its
    // source, whose half we can tell by its weights.
    let p_bad = 0.7;
    let params = EvolverParams::builder()
        .bad_mutation_prob(p_bad)
        .weight_mutate_prob(0.0)
        .activation_mutate_prob(0.0)
        .build()
        .unwrap();
    let pop: Vec<Chromosomes> = (0..40)
        .map(|i| {
            Chromosomes::potentiated(
                Matrix::new(1, 1, vec![i as f32]).unwrap(),
                &plan_activations::Potentiation::linear(),
            )
        })
        .collect();
    let fit: Vec<f64> = (0..40).map(f64::from).collect();
    let (mut bad, mut total) = (0usize, 0usize);
    for seed in 0..100 {
        let next = Evolver::new(params.clone(), seed)
            .next_generation(&pop, &fit)
            .unwrap();
        for g in &next[20..] {
            total += 1;
            if g.weights().as_slice()[0] < 20.0 {
                bad += 1;
            }
        }
    }
    let share = bad as f64 / total as f64;
    let sd = (p_bad * (1.0 - p_bad) / total as f64).sqrt();
    assert!(
        (share - p_bad).abs() <= 4.0 * sd,
        "share {share} vs {p_bad} (4σ = {})",
        4.0 * sd
    );
}

/// #10: with mutants as copies every child's weight is a weight of the
/// population it was made from; with the reference's in-place mutation,
/// later children take parents that earlier mutants changed, so some hold
/// weights that only the mutants have.
#[test]
fn in_place_mutation_shows_through_to_later_children() {
    let pop = population(40, 6, 6, 3);
    // Low fitness everywhere but one: many mutations per mutant.
    let mut fit = vec![0.0; 40];
    fit[7] = 1.0;
    let known: std::collections::HashSet<u32> = pop
        .iter()
        .flat_map(|g| g.weights().as_slice().iter().map(|w| w.to_bits()))
        .collect();
    let foreign_in_children = |deviations: Deviations| {
        let p = EvolverParams::builder()
            .deviations(deviations)
            .policy(ParentPolicy::Explorer)
            .bad_selection_prob(0.5)
            .build()
            .unwrap();
        let next = Evolver::new(p, 9).next_generation(&pop, &fit).unwrap();
        next[..20]
            .iter()
            .flat_map(|g| g.weights().as_slice().iter())
            .filter(|w| !known.contains(&w.to_bits()))
            .count()
    };
    assert_eq!(foreign_in_children(Deviations::OURS), 0);
    let in_place = Deviations {
        mutate_copies: false,
        ..Deviations::OURS
    };
    assert!(foreign_in_children(in_place) > 0);
}

#[test]
fn a_run_is_the_same_on_one_and_two_threads() {
    let adaptive = WeightMutation::Perturb {
        sigma: 0.1,
        adaptive: true,
    };
    for (deviations, mutation) in [
        (Deviations::OURS, WeightMutation::Redraw),
        (Deviations::REFERENCE, WeightMutation::Redraw),
        (Deviations::OURS, adaptive),
        (Deviations::REFERENCE, adaptive),
    ] {
        let params = EvolverParams::builder()
            .deviations(deviations)
            .weight_mutation(mutation)
            .fitness_shaping(FitnessShaping::Ranks)
            .build()
            .unwrap();
        same_on_one_and_two_threads(params);
    }
}

fn same_on_one_and_two_threads(params: EvolverParams) {
    let run = || {
        let mut pop = population(26, 10, 8, 5);
        let mut ev = Evolver::new(params.clone(), 11);
        for _ in 0..10 {
            let fit = fitness_of(&pop);
            pop = ev.next_generation(&pop, &fit).unwrap();
        }
        pop
    };
    let one = plan_fixtures::on_threads(1, run).unwrap();
    let two = plan_fixtures::on_threads(2, run).unwrap();
    assert_eq!(one, two);
    // And a different seed gives a different run.
    let mut ev = Evolver::new(params.clone(), 12);
    let pop = population(26, 10, 8, 5);
    assert_ne!(ev.next_generation(&pop, &fitness_of(&pop)).unwrap(), run());
}

#[test]
fn mlp_genomes_use_the_same_evolver() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let pop: Vec<Chromosomes> = (0..10).map(|_| common::mlp(&[3, 4, 2], &mut rng)).collect();
    let fit: Vec<f64> = pop
        .iter()
        .map(|g| f64::from(g.matrices()[1].as_slice()[0]))
        .collect();
    let next = Evolver::new(EvolverParams::default(), 1)
        .next_generation(&pop, &fit)
        .unwrap();
    assert_eq!(next.len(), 10);
    assert!(
        next.iter()
            .all(|g| g.genes().len() == 1 && g.matrices().len() == 2)
    );
}

#[test]
fn ask_tell_tracks_the_best() {
    let pop = population(10, 2, 2, 0);
    let mut search = AskTell::new(pop, EvolverParams::default(), 0).unwrap();
    let mut best_seen = f64::MIN;
    for _ in 0..5 {
        let fit = fitness_of(search.ask());
        best_seen = fit.iter().copied().fold(best_seen, f64::max);
        search.tell(&fit).unwrap();
    }
    let (g, f) = search.best().unwrap();
    assert_eq!(f, best_seen);
    assert_eq!(fitness_of(std::slice::from_ref(g))[0], f);
    assert_eq!(search.generation(), 5);
}

#[test]
fn bad_parameters_and_populations_are_typed_errors() {
    for (name, built) in [
        (
            "bad_selection_prob",
            EvolverParams::builder().bad_selection_prob(1.1).build(),
        ),
        (
            "bad_mutation_prob",
            EvolverParams::builder().bad_mutation_prob(-0.1).build(),
        ),
        (
            "fitness_bias",
            EvolverParams::builder().fitness_bias(f64::NAN).build(),
        ),
        (
            "activation_add_prob",
            EvolverParams::builder().activation_add_prob(2.0).build(),
        ),
    ] {
        match built {
            Err(EvolveError::Probability { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    assert!(matches!(
        EvolverParams::builder()
            .weight_mutate_threshold(0.0)
            .build(),
        Err(EvolveError::InvalidParameter { .. })
    ));
    let mut ev = Evolver::new(EvolverParams::default(), 0);
    let pop = population(4, 2, 2, 0);
    assert_eq!(
        ev.next_generation(&pop[..3], &[0.0; 3]),
        Err(EvolveError::OddPopulation(3))
    );
    assert_eq!(
        ev.next_generation::<Chromosomes>(&[], &[]),
        Err(EvolveError::EmptyPopulation)
    );
    assert!(matches!(
        ev.next_generation(&pop, &[0.0; 3]),
        Err(EvolveError::FitnessLength { .. })
    ));
    assert!(matches!(
        ev.next_generation(&pop, &[0.0, f64::INFINITY, 0.0, 0.0]),
        Err(EvolveError::NonFiniteFitness { index: 1, .. })
    ));
    let mut mixed = pop.clone();
    mixed[2] = population(1, 3, 2, 1).remove(0);
    assert!(matches!(
        ev.next_generation(&mixed, &[0.0; 4]),
        Err(EvolveError::ShapeMismatch { index: 2, .. })
    ));
    assert_eq!(ev.generation(), 0, "failed calls do not advance");
    assert!(
        pop[0]
            .chromosomes()
            .shape_difference(mixed[2].chromosomes())
            .is_some()
    );
}

/// The success rule: steps grow while more than a fifth of the mutants
/// beat their sources, shrink while fewer do, and stay put when the
/// weight mutation does not adapt.
#[test]
fn the_success_rule_follows_the_mutants_wins() {
    let params = |adaptive| {
        EvolverParams::builder()
            .weight_mutation(WeightMutation::Perturb {
                sigma: 0.1,
                adaptive,
            })
            .build()
            .unwrap()
    };
    // Mutants (the second half) told a fitness beyond every earlier one,
    // above or below.
    let run = |adaptive, mutants_win: bool| {
        let mut ev = Evolver::new(params(adaptive), 3);
        let mut pop = population(20, 3, 4, 1);
        for g in 0..5 {
            let mut fit = fitness_of(&pop);
            let beyond = 1e3 * f64::from(g + 1);
            for f in &mut fit[10..] {
                *f = if mutants_win { beyond } else { -beyond };
            }
            pop = ev.next_generation(&pop, &fit).unwrap();
        }
        ev.step_scale().scale
    };
    // Four updates (the first generation has no mutants to judge).
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
    assert!(close(run(true, true), (4.0f64 * 0.8).exp()));
    assert!(close(run(true, false), (-4.0f64 * 0.2).exp()));
    assert_eq!(run(false, true), 1.0);
    assert_eq!(run(false, false), 1.0);
}

/// A checkpoint of an adaptive run carries the rule's state: the resumed
/// run continues as the uninterrupted one, not from a fresh step.
#[test]
fn an_adaptive_run_resumes_exactly() {
    let params = EvolverParams::builder()
        .weight_mutation(WeightMutation::Perturb {
            sigma: 0.2,
            adaptive: true,
        })
        .build()
        .unwrap();
    let mut a = AskTell::new(population(12, 3, 5, 2), params.clone(), 4).unwrap();
    for _ in 0..4 {
        let f = fitness_of(a.ask());
        a.tell(&f).unwrap();
    }
    let state = a.state();
    assert_ne!(state.step.scale, 1.0);
    let mut b = AskTell::from_state(state.clone(), params.clone(), 4).unwrap();
    let mut fresh = state;
    fresh.step = Default::default();
    let mut c = AskTell::from_state(fresh, params, 4).unwrap();
    for _ in 0..3 {
        let f = fitness_of(a.ask());
        a.tell(&f).unwrap();
        b.tell(&f).unwrap();
        c.tell(&f).unwrap();
    }
    assert_eq!(a.ask(), b.ask());
    assert_ne!(a.ask(), c.ask());
}
