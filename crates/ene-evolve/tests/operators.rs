//! Invariants of the eugenic operators (ALGORITHM.md §4), one property each.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::Parts;

use ene_evolve::{
    ActivationGenes, Chromosomes, Deviations, EvolverParams, FitnessShaping, MutationRate, Parents,
    WeightMutation, crossover, crossover_block, mutate, mutate_activations, mutate_weights,
    normalize_fitness, perturb_weights, rank_fitness, tpm_crossover, weight_mutations,
};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A matrix whose every element is distinct and tagged by `tag`.
fn tagged(rows: usize, cols: usize, tag: f32) -> Matrix {
    Matrix::new(
        rows,
        cols,
        (0..rows * cols).map(|i| tag + i as f32 * 1e-3).collect(),
    )
    .unwrap()
}

/// Default parameters with this fitness bias.
fn with_bias(bias: f64) -> EvolverParams {
    EvolverParams::builder().fitness_bias(bias).build().unwrap()
}

/// Whether the marked cells form one (possibly empty) rectangle of at most
/// ⌊R·C/2⌋ cells.
fn is_small_block(marked: &[bool], rows: usize, cols: usize) -> bool {
    let cells: Vec<(usize, usize)> = (0..rows * cols)
        .filter(|&i| marked[i])
        .map(|i| (i / cols, i % cols))
        .collect();
    let Some(&(r0, c0)) = cells.first() else {
        return true;
    };
    let r1 = cells.iter().map(|c| c.0).max().unwrap_or(r0);
    let c_min = cells.iter().map(|c| c.1).min().unwrap_or(c0);
    let c1 = cells.iter().map(|c| c.1).max().unwrap_or(c0);
    let area = (r1 - r0 + 1) * (c1 - c_min + 1);
    area == cells.len() && area <= rows * cols / 2
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn crossover_block_lies_inside_and_holds_at_most_half(
        rows in 1usize..12, cols in 1usize..12, f_u in 0.0f64..=1.0, bias in 0.0f64..=1.0, seed in any::<u64>(),
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let b = crossover_block(&mut rng, rows, cols, f_u, &with_bias(bias));
        prop_assert!(b.rows.start <= b.rows.end && b.rows.end <= rows);
        prop_assert!(b.cols.start <= b.cols.end && b.cols.end <= cols);
        prop_assert!(b.len() <= rows * cols / 2, "{b:?} in {rows}×{cols}");
        let dom = tagged(rows, cols, 1.0);
        let und = tagged(rows, cols, -1.0);
        let child = tpm_crossover(&dom, &und, &b).unwrap();
        for r in 0..rows {
            for c in 0..cols {
                let (got, d, u) = (child.row(r).unwrap()[c], dom.row(r).unwrap()[c], und.row(r).unwrap()[c]);
                if b.contains(r, c) { prop_assert_eq!(got, u) } else { prop_assert_eq!(got, d) }
            }
        }
    }

    #[test]
    fn an_undominant_parent_of_fitness_zero_passes_on_nothing(
        rows in 1usize..12, cols in 1usize..12, seed in any::<u64>(),
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        prop_assert!(crossover_block(&mut rng, rows, cols, 0.0, &with_bias(1.0)).is_empty());
    }

    #[test]
    fn genome_crossover_takes_every_weight_from_a_parent(
        rows in 1usize..8, cols in 1usize..8, nf1 in 0.0f64..=1.0, nf2 in 0.0f64..=1.0, seed in any::<u64>(),
    ) {
        let a = Chromosomes::potentiated(tagged(rows, cols, 1.0), &Potentiation::linear());
        let b = Chromosomes::potentiated(tagged(rows, cols, -1.0), &"tanh+relu".parse().unwrap());
        let child = crossover(Parents { first: &a, second: &b, nf_first: nf1, nf_second: nf2, nf_best: 1.0 }, &EvolverParams::default(), &mut ChaCha8Rng::seed_from_u64(seed)).unwrap();
        let (w, wa, wb) = (child.weights().as_slice(), a.weights().as_slice(), b.weights().as_slice());
        prop_assert!(w.iter().zip(wa).zip(wb).all(|((x, y), z)| x == y || x == z));
        // One parent's weights form a single rectangle of at most half the
        // matrix: the block of the undominant parent.
        let from_b: Vec<bool> = w.iter().zip(wb).map(|(x, z)| x == z).collect();
        let from_a: Vec<bool> = from_b.iter().map(|b| !b).collect();
        prop_assert!(is_small_block(&from_b, rows, cols) || is_small_block(&from_a, rows, cols));
        prop_assert!(!child.genes().is_empty());
    }

    #[test]
    fn weight_mutation_changes_at_most_n_elements_within_bounds(
        rows in 1usize..10, cols in 1usize..10, nf in 0.0f64..=1.0, threshold in 1.0f64..40.0, seed in any::<u64>(),
    ) {
        let before = tagged(rows, cols, 5.0); // outside [−1, 1], so changes are visible
        let mut m = before.clone();
        let n = mutate_weights(&mut m, MutationRate { nf, threshold }, &mut ChaCha8Rng::seed_from_u64(seed));
        prop_assert_eq!(n, weight_mutations(MutationRate { nf, threshold }, rows * cols));
        prop_assert_eq!(n, ((threshold / (nf + f64::EPSILON)).floor() as usize).min(rows * cols));
        let changed: Vec<f32> = m.as_slice().iter().zip(before.as_slice()).filter(|(a, b)| a != b).map(|(a, _)| *a).collect();
        prop_assert!(changed.len() <= n);
        prop_assert!(changed.iter().all(|v| (-1.0..=1.0).contains(v)));
    }

    #[test]
    fn no_operator_grows_a_potentiation_past_its_bound(
        cap in 1usize..12,
        first in prop::collection::vec(prop::sample::select(Activation::ALL.to_vec()), 1..12),
        second in prop::collection::vec(prop::sample::select(Activation::ALL.to_vec()), 1..12),
        nf in 0.0f64..=1.0, seed in any::<u64>(),
    ) {
        // Appends always, deletes never: without the bound both operators
        // only grow a potentiation.
        let p = EvolverParams::builder()
            .activation_add_prob(1.0).activation_delete_prob(0.0)
            .activation_selection_add_prob(1.0).activation_selection_threshold(1.0)
            .max_activations(Some(cap)).build().unwrap();
        let (la, lb) = (first.len(), second.len());
        let a = Chromosomes::new(vec![tagged(2, 3, 1.0)], ActivationGenes::Potentiation(first)).unwrap();
        let b = Chromosomes::new(vec![tagged(2, 3, -1.0)], ActivationGenes::Potentiation(second)).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let child = crossover(Parents { first: &a, second: &b, nf_first: nf, nf_second: nf, nf_best: 1.0 }, &p, &mut rng).unwrap();
        // A parent already past the bound is not cut, only not grown.
        prop_assert!(child.genes().len() <= cap.max(la).max(lb));
        let mut genes = ActivationGenes::Potentiation(child.genes().to_vec());
        let before = genes.len();
        mutate_activations(&mut genes, nf, &p, &mut rng);
        prop_assert!(genes.len() <= cap.max(before));
        if before < cap {
            prop_assert!(genes.len() > before, "appends always, so below the bound it grows");
        }
    }

    #[test]
    fn activation_mutation_never_empties_a_potentiation(
        start in prop::collection::vec(prop::sample::select(Activation::ALL.to_vec()), 1..4),
        nf in 0.0f64..=1.0, seed in any::<u64>(),
    ) {
        let p = EvolverParams::builder().activation_delete_prob(1.0).activation_add_prob(0.0).build().unwrap();
        let mut genes = ActivationGenes::Potentiation(start);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for _ in 0..50 {
            mutate_activations(&mut genes, nf, &p, &mut rng);
            prop_assert!(!genes.is_empty());
        }
        prop_assert_eq!(genes.len(), 1);
    }

    #[test]
    fn mlp_activation_counts_never_change(nf in 0.0f64..=1.0, seed in any::<u64>(), nf2 in 0.0f64..=1.0) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let a = common::mlp(&[4, 5, 3, 2], &mut rng);
        let b = common::mlp(&[4, 5, 3, 2], &mut rng);
        let p = EvolverParams::builder()
            .activation_mutate_prob(1.0).activation_add_prob(1.0).activation_delete_prob(1.0)
            .activation_selection_add_prob(1.0).build().unwrap();
        let m = mutate(&a, nf, &p, &mut rng);
        let c = crossover(Parents { first: &a, second: &b, nf_first: nf, nf_second: nf2, nf_best: 1.0 }, &p, &mut rng).unwrap();
        prop_assert_eq!(m.genes().len(), 2);
        prop_assert_eq!(c.genes().len(), 2);
        for (g, orig) in [(&m, &a), (&c, &a)] {
            let shapes: Vec<_> = g.matrices().iter().map(|l| (l.rows(), l.cols())).collect();
            let want: Vec<_> = orig.matrices().iter().map(|l| (l.rows(), l.cols())).collect();
            prop_assert_eq!(shapes, want);
        }
    }

    #[test]
    fn normalised_fitness_keeps_order_in_the_unit_interval(f in prop::collection::vec(-100.0f64..100.0, 1..30)) {
        let nf = normalize_fitness(&f).unwrap();
        prop_assert!(nf.iter().all(|v| (0.0..=1.0).contains(v)));
        for i in 0..f.len() {
            for j in 0..f.len() {
                if f[i] < f[j] { prop_assert!(nf[i] <= nf[j]); }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn ranks_keep_order_span_the_unit_interval_and_ignore_shift_and_scale(
        f in prop::collection::vec(-100.0f64..100.0, 2..30), shift in -1e3f64..1e3, scale in 0.01f64..100.0,
    ) {
        let nf = rank_fitness(&f).unwrap();
        let moved: Vec<f64> = f.iter().map(|v| v * scale + shift).collect();
        prop_assert_eq!(&rank_fitness(&moved).unwrap(), &nf);
        for i in 0..f.len() {
            for j in 0..f.len() {
                if f[i] < f[j] { prop_assert!(nf[i] < nf[j]); }
                if f[i] == f[j] { prop_assert_eq!(nf[i], nf[j]); }
            }
        }
        // Distinct values: the worst 0, the best 1, the mean rank one half.
        let mut distinct = f.clone();
        distinct.sort_by(f64::total_cmp);
        distinct.dedup();
        if distinct.len() == f.len() {
            prop_assert_eq!(nf.iter().copied().fold(f64::MAX, f64::min), 0.0);
            prop_assert_eq!(nf.iter().copied().fold(f64::MIN, f64::max), 1.0);
        }
        let mean = nf.iter().sum::<f64>() / nf.len() as f64;
        prop_assert!((mean - 0.5).abs() < 1e-12);
    }

    #[test]
    fn perturbation_moves_every_weight_by_about_sigma(
        rows in 1usize..10, cols in 1usize..10, sigma in 0.001f64..1.0, seed in any::<u64>(),
    ) {
        let before = tagged(rows, cols, 0.0);
        let mut m = before.clone();
        perturb_weights(&mut m, sigma, &mut ChaCha8Rng::seed_from_u64(seed));
        let steps: Vec<f64> = m.as_slice().iter().zip(before.as_slice()).map(|(a, b)| f64::from(a - b)).collect();
        prop_assert!(steps.iter().all(|d| *d != 0.0));
        // |N(0, 1)| < 6 everywhere but with probability ~2e−9 a draw.
        prop_assert!(steps.iter().all(|d| d.abs() < 6.0 * sigma));
    }

    #[test]
    fn a_fitter_genome_is_perturbed_less(sigma in 0.001f64..1.0, nf in 0.0f64..1.0, more in 0.0f64..1.0) {
        let s = WeightMutation::Perturb { sigma, adaptive: false };
        let fitter = nf + more * (1.0 - nf);
        prop_assert!(s.sigma(fitter) <= s.sigma(nf));
        prop_assert!(s.sigma(1.0) > 0.0 && s.sigma(0.0) <= 4.0 * s.sigma(1.0));
    }
}

/// The perturbed mutant's weight steps over many weights: mean about 0,
/// spread about σ of its normalised fitness.
#[test]
fn perturbed_mutants_step_by_sigma_of_their_fitness() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let g = common::plan(20, 50, &mut rng);
    let mutation = WeightMutation::Perturb {
        sigma: 0.1,
        adaptive: false,
    };
    let p = EvolverParams::builder()
        .weight_mutation(mutation)
        .activation_mutate_prob(0.0)
        .build()
        .unwrap();
    for nf in [0.0, 0.5, 1.0] {
        let m = mutate(&g, nf, &p, &mut rng);
        let steps: Vec<f64> = m
            .weights()
            .as_slice()
            .iter()
            .zip(g.weights().as_slice())
            .map(|(a, b)| f64::from(a - b))
            .collect();
        let n = steps.len() as f64;
        let mean = steps.iter().sum::<f64>() / n;
        let sd = (steps.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let want = mutation.sigma(nf);
        // 1000 draws: the mean within 4 standard errors, the spread within 10 %.
        assert!(mean.abs() < 4.0 * want / n.sqrt(), "nf {nf}: mean {mean}");
        assert!((sd / want - 1.0).abs() < 0.1, "nf {nf}: sd {sd}, σ {want}");
    }
}

#[test]
fn shapings_agree_on_order_and_ranks_ignore_the_sign_of_costs() {
    let costs = [-40.0, -55.0, -48.0, -90.0];
    let paper = FitnessShaping::MaxAbs.normalize(&costs).unwrap();
    let ranks = FitnessShaping::Ranks.normalize(&costs).unwrap();
    assert!(paper.iter().all(|&v| v < 0.5), "{paper:?}");
    assert_eq!(ranks, vec![1.0, 1.0 / 3.0, 2.0 / 3.0, 0.0]);
    assert!(rank_fitness(&[]).is_err());
    assert!(rank_fitness(&[1.0, f64::INFINITY]).is_err());
    assert_eq!(rank_fitness(&[2.0; 3]).unwrap(), vec![0.5; 3]);
}

#[test]
fn mutation_leaves_the_parent_alone() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let g = common::plan(3, 4, &mut rng);
    let copy = g.clone();
    let p = EvolverParams::builder()
        .activation_mutate_prob(1.0)
        .build()
        .unwrap();
    let m = mutate(&g, 0.0, &p, &mut rng);
    assert_eq!(g, copy);
    assert_ne!(m.weights(), g.weights());
}

#[test]
fn one_by_one_matrices_take_no_block_and_thin_ones_work() {
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    assert!(crossover_block(&mut rng, 1, 1, 1.0, &with_bias(0.0)).is_empty());
    for _ in 0..1000 {
        let b = crossover_block(&mut rng, 1, 9, 1.0, &with_bias(0.0));
        assert!(b.len() <= 4 && b.rows == (0..1));
        let b = crossover_block(&mut rng, 9, 1, 1.0, &with_bias(0.0));
        assert!(b.len() <= 4 && b.cols == (0..1));
    }
    // A one-output policy (1 × F), the reference's endless loop.
    let a = common::plan(1, 6, &mut rng);
    let b = common::plan(1, 6, &mut rng);
    let c = crossover(
        Parents {
            first: &a,
            second: &b,
            nf_first: 1.0,
            nf_second: 1.0,
            nf_best: 1.0,
        },
        &EvolverParams::default(),
        &mut rng,
    )
    .unwrap();
    assert_eq!((c.weights().rows(), c.weights().cols()), (1, 6));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// #7 off: the reference's blocks ignore the undominant fitness, so a
    /// parent of fitness 0 still passes on genes; #8 off: its size test
    /// lets blocks of more than half the genes through.
    #[test]
    fn reference_blocks_ignore_fitness_and_may_exceed_half(
        rows in 2usize..6, cols in 2usize..6, seed in any::<u64>(),
    ) {
        let unscaled = EvolverParams::builder()
            .deviations(Deviations { scaled_blocks: false, ..Deviations::OURS })
            .build()
            .unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let taken = (0..64)
            .map(|_| crossover_block(&mut rng, rows, cols, 0.0, &unscaled))
            .filter(|b| !b.is_empty())
            .count();
        prop_assert!(taken > 0, "fitness 0, yet unscaled blocks are never empty");
        // Our full-range cut points, so that small shapes can exceed half
        // (the reference's own cuts never hold the last row or column: #15).
        let reference = EvolverParams::builder()
            .deviations(Deviations { full_range_cuts: true, ..Deviations::REFERENCE })
            .build()
            .unwrap();
        let max = rows * cols / 2;
        let mut largest = 0;
        // On these shapes at least 1.7 % of draws exceed half: 1000 draws
        // without one would happen with probability below e^−17.
        for _ in 0..1000 {
            let b = crossover_block(&mut rng, rows, cols, 0.3, &reference);
            prop_assert!(b.rows.end <= rows && b.cols.end <= cols);
            let side = |r: &std::ops::Range<usize>| r.end as i64 - 2 * r.start as i64 - 1;
            prop_assert!(b.is_empty() || side(&b.rows) + side(&b.cols) <= max as i64);
            largest = largest.max(b.len());
        }
        prop_assert!(largest > max, "the reference's test never let more than half through");
    }

    /// #15 off: the reference's cut points, both from `[0,n)` until
    /// `r1 > r0`: no block holds the last row or column, every other one
    /// is reached, and a side of length 1 still gives its one row. Ours
    /// reaches the last row and column.
    #[test]
    fn reference_cuts_never_reach_the_last_row_or_column(
        rows in 1usize..7, cols in 1usize..7, seed in any::<u64>(),
    ) {
        let params = |full_range_cuts| {
            EvolverParams::builder()
                .fitness_bias(0.0)
                .deviations(Deviations { full_range_cuts, ..Deviations::OURS })
                .build()
                .unwrap()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (mut seen_rows, mut seen_cols) = (vec![false; rows], vec![false; cols]);
        // 2000 draws: a row of probability ≥ 1/36 is missed with
        // probability below e^−50 (one-row and one-column sides excepted:
        // they are always whole, and a 1×1 matrix takes no block).
        for _ in 0..2000 {
            let b = crossover_block(&mut rng, rows, cols, 1.0, &params(false));
            for r in b.rows.clone() { seen_rows[r] = true; }
            for c in b.cols.clone() { seen_cols[c] = true; }
            if rows == 1 && !b.is_empty() { prop_assert_eq!(b.rows.clone(), 0..1); }
        }
        let reached = |seen: &[bool]| seen.iter().filter(|&&s| s).count();
        let expected = |n: usize| if n == 1 { 1 } else { n - 1 };
        if rows * cols > 1 {
            prop_assert_eq!(reached(&seen_rows), expected(rows));
            prop_assert_eq!(reached(&seen_cols), expected(cols));
        }
        if rows >= 2 && cols >= 2 {
            let full = (0..2000)
                .map(|_| crossover_block(&mut rng, rows, cols, 1.0, &params(true)))
                .any(|b| b.rows.end == rows || b.cols.end == cols);
            prop_assert!(full, "our cut points never reached the last row or column");
        }
    }

    /// #11 off: a pick never draws the last of `n` (here: the last
    /// activation of the pool is never added by mutation).
    #[test]
    fn reference_picks_never_draw_the_last(seed in any::<u64>()) {
        let p = EvolverParams::builder()
            .deviations(Deviations { uniform_indices: false, ..Deviations::OURS })
            .activation_add_prob(1.0)
            .activation_delete_prob(0.0)
            .activation_change_prob(0.0)
            .build()
            .unwrap();
        let last = *Activation::ALL.last().unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut genes = ActivationGenes::Potentiation(vec![Activation::Linear]);
        for _ in 0..200 {
            mutate_activations(&mut genes, 0.0, &p, &mut rng);
        }
        prop_assert!(genes.len() > 200);
        prop_assert!(!genes.as_slice().contains(&last));
    }
}

#[test]
fn equal_fitness_normalises_to_one_half() {
    assert_eq!(normalize_fitness(&[0.7; 4]).unwrap(), vec![0.5; 4]);
    assert_eq!(normalize_fitness(&[0.0; 2]).unwrap(), vec![0.5; 2]);
    assert!(normalize_fitness(&[]).is_err());
    assert!(normalize_fitness(&[1.0, f64::NAN]).is_err());
}

#[test]
fn operators_refuse_parents_of_other_shapes_instead_of_panicking() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let (a, b) = (common::plan(2, 3, &mut rng), common::plan(3, 2, &mut rng));
    let p = EvolverParams::default();
    assert!(matches!(
        crossover(
            Parents {
                first: &a,
                second: &b,
                nf_first: 0.5,
                nf_second: 0.5,
                nf_best: 1.0
            },
            &p,
            &mut rng
        ),
        Err(ene_evolve::EvolveError::ShapeMismatch { .. })
    ));
    let m = common::mlp(&[3, 4, 2], &mut rng);
    assert!(
        crossover(
            Parents {
                first: &a,
                second: &m,
                nf_first: 0.5,
                nf_second: 0.5,
                nf_best: 1.0
            },
            &p,
            &mut rng
        )
        .is_err()
    );
    let (w23, w32) = (a.weights().clone(), b.weights().clone());
    let inside = crossover_block(&mut rng, 2, 3, 1.0, &with_bias(1.0));
    assert!(tpm_crossover(&w23, &w32, &inside).is_err(), "other shapes");
    let outside = ene_evolve::Block {
        rows: 0..5,
        cols: 0..1,
    };
    assert!(
        tpm_crossover(&w23, &w23, &outside).is_err(),
        "a block outside"
    );
}
