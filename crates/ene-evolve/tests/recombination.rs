//! Weighted recombination (DEVIATIONS.md #18): where children start, how
//! their steps adapt, and that a checkpoint carries the adaptation.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use ene_evolve::{
    AskTell, Chromosomes, Evolver, EvolverParams, FitnessShaping, Genome, Recombination,
    WeightMutation, recombination_weights,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn population(p: usize, rows: usize, cols: usize, seed: u64) -> Vec<Chromosomes> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..p).map(|_| common::plan(rows, cols, &mut rng)).collect()
}

fn weighted(sigma: f64) -> EvolverParams {
    EvolverParams::builder()
        .recombination(Recombination::Weighted { sigma })
        .build()
        .unwrap()
}

/// A fitness of the weights alone.
fn scored(pop: &[Chromosomes], f: impl Fn(&[f32]) -> f64) -> Vec<f64> {
    pop.iter()
        .map(|g| f(&g.chromosomes().flat_weights()))
        .collect()
}

fn slope(w: &[f32]) -> f64 {
    w.iter().map(|&x| f64::from(x)).sum()
}

fn bowl(w: &[f32]) -> f64 {
    -w.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>()
}

/// The genomes from the fittest down, and the good half's mean weighted
/// by rank (the fittest first).
fn ranked_mean(pop: &[Chromosomes], fit: &[f64]) -> (Vec<usize>, Vec<f64>) {
    let mut order: Vec<usize> = (0..pop.len()).collect();
    order.sort_by(|&a, &b| fit[b].total_cmp(&fit[a]));
    let half = pop.len() / 2;
    let weights = recombination_weights(half);
    let n = pop[0].chromosomes().flat_weights().len();
    let mean = (0..n)
        .map(|k| {
            order[..half]
                .iter()
                .zip(&weights)
                .map(|(&g, w)| w * f64::from(pop[g].chromosomes().flat_weights()[k]))
                .sum()
        })
        .collect();
    (order, mean)
}

/// With a vanishing step every child (positions 1 to half − 1; 0 keeps the
/// best) is the good half's mean, weighted by rank, the best first.
#[test]
fn children_start_from_the_good_halfs_weighted_mean() {
    let pop = population(12, 3, 4, 7);
    let fit = scored(&pop, slope);
    let (order, mean) = ranked_mean(&pop, &fit);
    let next = Evolver::new(weighted(1e-12), 3)
        .next_generation(&pop, &fit)
        .unwrap();
    assert_eq!(next[0], pop[order[0]]);
    for child in &next[1..6] {
        for (w, m) in child.chromosomes().flat_weights().iter().zip(&mean) {
            assert!((f64::from(*w) - m).abs() < 1e-6, "{w} vs {m}");
        }
    }
    // The paper's crossover makes no such mean.
    let paired = Evolver::new(EvolverParams::default(), 3)
        .next_generation(&pop, &fit)
        .unwrap();
    assert!(
        paired[1..6].iter().all(|c| c.chromosomes().flat_weights()
            != mean.iter().map(|&m| m as f32).collect::<Vec<_>>())
    );
}

/// The scale after `generations` on `f`, from a start of step `sigma`.
fn scale_after(f: fn(&[f32]) -> f64, sigma: f64, generations: usize, seed: u64) -> f64 {
    let mut pop = population(20, 2, 10, seed);
    let mut ev = Evolver::new(weighted(sigma), seed);
    for _ in 0..generations {
        let fit = scored(&pop, f);
        pop = ev.next_generation(&pop, &fit).unwrap();
    }
    ev.step_scale().scale
}

/// On a slope the kept children keep stepping one way, so their steps
/// grow; at the bottom of a bowl, from steps far too long, they cancel
/// out and shrink. Over seeds, not one chosen.
#[test]
fn steps_grow_on_a_slope_and_shrink_in_a_bowl() {
    for seed in 0..8 {
        let climbing = scale_after(slope, 0.01, 30, seed);
        assert!(climbing > 3.0, "seed {seed}: {climbing}");
        let settling = scale_after(bowl, 3.0, 30, seed);
        assert!(settling < 0.3, "seed {seed}: {settling}");
    }
}

/// Without weight evolution the switch leaves weights to the paper's
/// operators, and the scale never moves.
#[test]
fn without_weight_evolution_nothing_is_recombined() {
    let params = weighted(0.5)
        .to_builder()
        .weight_evolve(false)
        .build()
        .unwrap();
    let mut pop = population(10, 2, 3, 1);
    let mut ev = Evolver::new(params, 2);
    for _ in 0..5 {
        let fit = scored(&pop, slope);
        let next = ev.next_generation(&pop, &fit).unwrap();
        let before: Vec<_> = pop.iter().map(|g| g.chromosomes().flat_weights()).collect();
        for g in &next {
            assert!(before.contains(&g.chromosomes().flat_weights()));
        }
        pop = next;
    }
    assert_eq!(ev.step_scale().scale, 1.0);
    assert!(ev.step_scale().mean.is_empty());
}

/// A checkpoint carries the path and the mean: a resumed run continues as
/// the uninterrupted one, on one thread or two, and differs from one that
/// starts its adaptation afresh.
#[test]
fn a_recombining_run_resumes_exactly_on_any_thread_count() {
    let plain = EvolverParams::builder()
        .recombination(Recombination::Weighted { sigma: 0.3 })
        .weight_mutation(WeightMutation::Perturb {
            sigma: 0.1,
            adaptive: false,
        })
        .fitness_shaping(FitnessShaping::Ranks)
        .build()
        .unwrap();
    // The default's preset with pairwise selection (#20), which reads the
    // generation count a checkpoint restores.
    let pairwise = EvolverParams::builder()
        .recombine()
        .pairwise_selection(true)
        .build()
        .unwrap();
    for params in [plain, pairwise] {
        resumes_exactly(&params);
    }
}

fn resumes_exactly(params: &EvolverParams) {
    let run = |threads: usize| {
        plan_fixtures::on_threads(threads, || {
            let mut a = AskTell::new(population(16, 3, 5, 2), params.clone(), 4).unwrap();
            for _ in 0..4 {
                let f = scored(a.ask(), slope);
                a.tell(&f).unwrap();
            }
            let state = a.state();
            let mut b = AskTell::from_state(state.clone(), params.clone(), 4).unwrap();
            let mut fresh = state;
            fresh.step = Default::default();
            let mut c = AskTell::from_state(fresh, params.clone(), 4).unwrap();
            for _ in 0..3 {
                let f = scored(a.ask(), slope);
                a.tell(&f).unwrap();
                b.tell(&f).unwrap();
                c.tell(&f).unwrap();
            }
            assert_eq!(a.ask(), b.ask());
            assert_ne!(a.ask(), c.ask());
            assert_ne!(a.state().step.scale, 1.0);
            a.ask().to_vec()
        })
        .unwrap()
    };
    assert_eq!(run(1), run(2));
}

/// With weighted recombination and perturbed mutants the search answers
/// with the mean its next children are drawn around, in the best genome's
/// activations; with redrawn mutants, or without recombination, with the
/// best genome of the last generation told.
#[test]
fn recommend_is_the_mean_under_weighted_recombination() {
    use ene_evolve::Search;
    let pop = population(12, 3, 4, 11);
    let fit = scored(&pop, slope);
    let best = pop[plan_activations::argmax(&fit)].clone();
    let (_, mean) = ranked_mean(&pop, &fit);
    let perturbed = EvolverParams::builder()
        .recombination(Recombination::Weighted { sigma: 0.2 })
        .weight_mutation(WeightMutation::Perturb {
            sigma: 0.2,
            adaptive: false,
        })
        .build()
        .unwrap();
    let mut recombining = AskTell::new(pop.clone(), perturbed, 5).unwrap();
    recombining.tell(&fit).unwrap();
    let answer = recombining.recommend().unwrap();
    assert_eq!(
        answer.chromosomes().activations(),
        best.chromosomes().activations()
    );
    for (w, m) in answer.chromosomes().flat_weights().iter().zip(&mean) {
        assert!((f64::from(*w) - m).abs() < 1e-6, "{w} vs {m}");
    }
    for params in [weighted(0.2), EvolverParams::default()] {
        let mut search = AskTell::new(pop.clone(), params, 5).unwrap();
        search.tell(&fit).unwrap();
        assert_eq!(search.recommend().unwrap(), best);
    }
}

/// Mirrored steps (DEVIATIONS.md #19): the children come in pairs whose
/// steps from the mean are each other's negation, whatever the fitness;
/// without weighted recombination there is nothing to mirror, and the
/// parameters say so.
#[test]
fn mirrored_children_step_both_ways_from_the_mean() {
    let params = EvolverParams::builder()
        .recombination(Recombination::Weighted { sigma: 0.3 })
        .mirrored_steps(true)
        .save_best_genome(false)
        .build()
        .unwrap();
    for seed in 0..4 {
        let pop = population(12, 3, 4, seed);
        let fit = scored(&pop, bowl);
        let (_, mean) = ranked_mean(&pop, &fit);
        let next = Evolver::new(params.clone(), seed)
            .next_generation(&pop, &fit)
            .unwrap();
        let half = pop.len() / 2;
        for k in 0..half / 2 {
            let (a, b) = (
                next[2 * k].chromosomes().flat_weights(),
                next[2 * k + 1].chromosomes().flat_weights(),
            );
            assert_ne!(a, b);
            for ((x, y), m) in a.iter().zip(&b).zip(&mean) {
                let (dx, dy) = (f64::from(*x) - m, f64::from(*y) - m);
                assert!((dx + dy).abs() < 1e-5, "pair {k}: steps {dx} and {dy}");
            }
        }
    }
    let unmirrored = EvolverParams::builder().mirrored_steps(true).build();
    assert!(
        unmirrored
            .unwrap_err()
            .to_string()
            .contains("mirrored_steps")
    );
}

/// ln of the step's scale after 100 generations of the default's preset
/// (mirrored pairs) on 102 weights told fitness that ignores the genomes:
/// selection at random, where the step should neither grow nor shrink.
fn drift_under_random_selection(pairwise: bool, seed: u64) -> f64 {
    let params = EvolverParams::builder()
        .recombine()
        .pairwise_selection(pairwise)
        .build()
        .unwrap();
    scales_under_random_selection(params, seed)
        .last()
        .unwrap()
        .ln()
}

/// The step's scale after each of 100 generations of `params` on 102
/// weights told fitness that ignores the genomes.
fn scales_under_random_selection(params: EvolverParams, seed: u64) -> Vec<f64> {
    use rand::Rng;
    let mut pop = population(50, 6, 17, seed);
    let mut ev = Evolver::new(params, seed);
    let mut luck = ChaCha8Rng::seed_from_u64(seed + 1000);
    (0..100)
        .map(|_| {
            let fit: Vec<f64> = (0..pop.len()).map(|_| luck.random::<f64>()).collect();
            pop = ev.next_generation(&pop, &fit).unwrap();
            ev.step_scale().scale
        })
        .collect()
}

/// The mirrored pairs' shrinking step stops at `min_step_scale` and
/// never goes below it; every seed's step meets the floor (at random
/// selection it falls to about 0.19 in 100 generations).
#[test]
fn the_step_stops_at_its_floor() {
    let floor = 0.5;
    for seed in 0..4 {
        let params = EvolverParams::builder()
            .recombine()
            .min_step_scale(floor)
            .build()
            .unwrap();
        let scales = scales_under_random_selection(params, seed);
        assert!(
            scales.iter().all(|&s| s >= floor),
            "seed {seed}: {scales:?}"
        );
        assert!(scales.contains(&floor), "seed {seed} never met the floor");
    }
    for bad in [0.0, -0.1, 1.5, f64::NAN] {
        let e = EvolverParams::builder().min_step_scale(bad).build();
        assert!(
            e.unwrap_err().to_string().contains("min_step_scale"),
            "{bad}"
        );
    }
    let e = EvolverParams::builder().max_activations(Some(0)).build();
    assert!(e.unwrap_err().to_string().contains("max_activations"));
}

/// Both children of a mirrored pair in the mean cancel each other's step,
/// so the path, scaled as if the kept steps were independent, is shorter
/// than a random walk's and the step shrinks at random selection (by
/// about 1.6 % a generation here). Pairwise selection keeps one child a pair,
/// and the step only wanders. Mean over 8 seeds, not one chosen.
#[test]
fn pairwise_selection_leaves_the_step_alone_under_random_selection() {
    let mean = |pairwise| {
        (0..8)
            .map(|s| drift_under_random_selection(pairwise, s))
            .sum::<f64>()
            / 8.0
    };
    let (both, better) = (mean(false), mean(true));
    assert!(both < -1.0, "mirrored pairs alone: ln scale {both}");
    assert!(better.abs() < 0.5, "pairwise selection: ln scale {better}");
    let unpaired = EvolverParams::builder()
        .recombine()
        .mirrored_steps(false)
        .pairwise_selection(true)
        .build();
    assert!(
        unpaired
            .unwrap_err()
            .to_string()
            .contains("pairwise_selection")
    );
}
