//! Invariants of activations and potentiation.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_activations::{
    Activation, ActivationError, Potentiation, crossentropy_from_logits, softmax_class_major,
    softmax_rows,
};
use proptest::prelude::*;

fn any_activation() -> impl Strategy<Value = Activation> {
    prop::sample::select(Activation::ALL.to_vec())
}

/// A batch of `rows × features` values.
fn batch() -> impl Strategy<Value = (usize, Vec<f32>)> {
    (1usize..6, 1usize..12).prop_flat_map(|(features, rows)| {
        (
            Just(features),
            prop::collection::vec(-30.0f32..30.0, features * rows),
        )
    })
}

proptest! {
    #[test]
    fn potentiation_is_the_sum_of_its_activations(
        acts in prop::collection::vec(any_activation(), 1..6),
        (features, x) in batch(),
    ) {
        let pot = Potentiation::new(acts.clone()).unwrap();
        let mut got = vec![0.0; x.len()];
        pot.transform(&x, features, &mut got).unwrap();
        let mut want = vec![0.0f32; x.len()];
        let mut single = vec![0.0f32; x.len()];
        for act in &acts {
            act.apply(&x, features, &mut single).unwrap();
            for (w, s) in want.iter_mut().zip(&single) {
                *w += s;
            }
        }
        for (g, w) in got.iter().zip(&want) {
            prop_assert!((g - w).abs() <= 1e-4 * w.abs().max(1.0), "{g} vs {w}");
        }
    }

    #[test]
    fn a_sample_does_not_depend_on_the_rest_of_the_batch(
        acts in prop::collection::vec(any_activation(), 1..5),
        (features, x) in batch(),
    ) {
        let pot = Potentiation::new(acts).unwrap();
        let mut all = vec![0.0; x.len()];
        pot.transform(&x, features, &mut all).unwrap();
        for (row, out) in x.chunks(features).zip(all.chunks(features)) {
            let mut alone = vec![0.0; features];
            pot.transform(row, features, &mut alone).unwrap();
            prop_assert_eq!(&alone[..], out);
        }
    }

    #[test]
    fn crossentropy_from_logits_equals_the_softmax_route(
        classes in 1usize..6,
        rows in 1usize..150,
        seed in any::<u64>(),
        scale in 0.1f32..40.0,
    ) {
        // Deterministic pseudo-random logits and targets from the seed.
        let mut state = seed | 1;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let logits: Vec<f32> = (0..rows * classes)
            .map(|_| ((next() % 20_001) as f32 / 10_000.0 - 1.0) * scale)
            .collect();
        let targets: Vec<usize> = (0..rows).map(|_| (next() % classes as u64) as usize).collect();
        let mut proba = logits.clone();
        softmax_rows(&mut proba, classes);
        let (mut hits, mut loss) = (0usize, 0.0f64);
        for (p, &t) in proba.chunks(classes).zip(&targets) {
            let first_max = (0..classes).fold(0, |b, i| if p[i] > p[b] { i } else { b });
            hits += usize::from(first_max == t);
            loss -= f64::from(p[t]).clamp(1e-7, 1.0 - 1e-7).ln();
        }
        // The same logits, class-major.
        let by_class: Vec<f32> = (0..classes)
            .flat_map(|c| logits.chunks(classes).map(move |row| row[c]))
            .collect();
        let (h, l) = crossentropy_from_logits(&by_class, classes, &targets).unwrap();
        // Equal logits may round to unequal probabilities and back: allow
        // a tie or two to go the other way.
        prop_assert!(h.abs_diff(hits) <= 2, "hits {h} vs {hits}");
        prop_assert!((l - loss).abs() <= 1e-5 * loss.max(1.0), "loss {l} vs {loss}");
    }

    #[test]
    fn class_major_softmax_has_the_bits_of_the_row_softmax(
        classes in 1usize..12,
        z in prop::collection::vec(-80.0f32..80.0, 1..400),
    ) {
        let rows = z.len() / classes;
        let z = &z[..rows * classes];
        let mut by_row = z.to_vec();
        softmax_rows(&mut by_row, classes);
        let mut by_class: Vec<f32> = (0..classes)
            .flat_map(|c| z.chunks(classes).map(move |row| row[c]))
            .collect();
        softmax_class_major(&mut by_class, classes);
        for (i, row) in by_row.chunks(classes).enumerate() {
            for (c, &p) in row.iter().enumerate() {
                prop_assert_eq!(p.to_bits(), by_class[c * rows + i].to_bits());
            }
        }
    }

    #[test]
    fn display_and_parse_round_trip(acts in prop::collection::vec(any_activation(), 1..8)) {
        let pot = Potentiation::new(acts).unwrap();
        let parsed: Potentiation = pot.to_string().parse().unwrap();
        prop_assert_eq!(&parsed, &pot);
        let json = serde_json::to_string(&pot).unwrap();
        let back: Potentiation = serde_json::from_str(&json).unwrap();
        prop_assert_eq!(back, pot);
    }
}

#[test]
fn names_round_trip_and_are_the_references() {
    assert_eq!(Activation::ALL.len(), 25);
    for act in Activation::ALL {
        assert_eq!(act.name().parse::<Activation>().unwrap(), act);
        assert_eq!(act.to_string(), act.name());
        let json = serde_json::to_string(&act).unwrap();
        assert_eq!(json, format!("\"{}\"", act.name()));
        assert_eq!(serde_json::from_str::<Activation>(&json).unwrap(), act);
    }
    let mut names: Vec<_> = Activation::ALL.iter().map(|a| a.name()).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), 25, "names are unique");
}

#[test]
fn unknown_names_are_errors_that_list_the_pool() {
    let err = "swish".parse::<Activation>().unwrap_err();
    match &err {
        ActivationError::UnknownName { name, valid } => {
            assert_eq!(name, "swish");
            for act in Activation::ALL {
                assert!(valid.contains(act.name()));
            }
        }
        other => panic!("wrong error {other:?}"),
    }
    assert!(serde_json::from_str::<Activation>("\"spiral\"").is_err());
    assert!("tanh+nope".parse::<Potentiation>().is_err());
}

#[test]
fn empty_potentiations_are_refused() {
    assert_eq!(
        Potentiation::new([]),
        Err(ActivationError::EmptyPotentiation)
    );
    assert_eq!(
        "".parse::<Potentiation>(),
        Err(ActivationError::EmptyPotentiation)
    );
    assert!(serde_json::from_str::<Potentiation>("[]").is_err());
    let mut pot = Potentiation::linear();
    assert_eq!(pot.remove(0), None, "the last activation stays");
    pot.push(Activation::Tanh);
    assert_eq!(pot.remove(0), Some(Activation::Linear));
    assert_eq!(pot.activations(), &[Activation::Tanh]);
}

#[test]
fn crossentropy_from_logits_refuses_what_it_cannot_score() {
    let z = [1.0f32, f32::NAN];
    assert_eq!(crossentropy_from_logits(&z, 2, &[0]), None);
    let z = [1.0f32, 0.0];
    assert_eq!(
        crossentropy_from_logits(&z, 2, &[2]),
        None,
        "target out of range"
    );
    assert_eq!(
        crossentropy_from_logits(&z, 3, &[0]),
        None,
        "not whole samples"
    );
    assert_eq!(crossentropy_from_logits(&z, 0, &[]), None);
    assert_eq!(crossentropy_from_logits(&[], 2, &[]), None, "no samples");
    // A certain, right prediction costs the clip's floor, a certain wrong
    // one its ceiling. Both samples score (100, −100), class-major.
    let z = [100.0f32, 100.0, -100.0, -100.0];
    let (hits, loss) = crossentropy_from_logits(&z, 2, &[0, 1]).unwrap();
    assert_eq!(hits, 1);
    assert!((loss - (-(1.0f64 - 1e-7).ln() - (1e-7f64).ln())).abs() < 1e-9);
}

#[test]
fn bad_shapes_are_errors() {
    let pot = Potentiation::linear();
    let mut out = [0.0; 5];
    assert_eq!(
        pot.transform(&[1.0; 5], 2, &mut out),
        Err(ActivationError::RaggedBatch {
            len: 5,
            n_features: 2
        })
    );
    assert_eq!(
        pot.transform(&[1.0; 5], 0, &mut out),
        Err(ActivationError::RaggedBatch {
            len: 5,
            n_features: 0
        })
    );
    let mut short = [0.0; 4];
    assert_eq!(
        pot.transform(&[1.0; 6], 2, &mut short),
        Err(ActivationError::OutputLength {
            input: 6,
            output: 4
        })
    );
}

#[test]
fn large_batches_cross_block_boundaries_correctly() {
    // More than one 4096-value block, with rows that do not divide it.
    let features = 7;
    let x: Vec<f32> = (0..features * 1000)
        .map(|i| (i as f32 * 0.37).sin() * 3.0)
        .collect();
    let pot: Potentiation = "tanh+sglu+relu".parse().unwrap();
    let mut got = vec![0.0; x.len()];
    pot.transform(&x, features, &mut got).unwrap();
    for (row, out) in x.chunks(features).zip(got.chunks(features)).step_by(97) {
        let mut alone = vec![0.0; features];
        pot.transform(row, features, &mut alone).unwrap();
        assert_eq!(&alone[..], out);
    }
}
