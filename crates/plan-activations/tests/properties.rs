//! Invariants of activations and potentiation.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_activations::{
    Activation, ActivationError, Potentiation, argmax, softmax_class_major, softmax_rows,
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
    fn display_and_parse_round_trip(
        // Sine often enough that runs of it occur, which display collapses.
        acts in prop::collection::vec(prop_oneof![any_activation(), Just(Activation::Sine)], 1..20),
    ) {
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
fn argmax_takes_the_first_of_ties() {
    assert_eq!(argmax(&[0.2, 0.4, 0.4]), 1);
    assert_eq!(argmax(&[1.0]), 0);
    assert_eq!(argmax::<f32>(&[]), 0);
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

#[test]
fn repeated_genes_are_written_once_with_their_count_in_order() {
    let eighteen = Potentiation::new(vec![Activation::Sine; 18]).unwrap();
    assert_eq!(eighteen.to_string(), "sine×18");
    assert_eq!("sine×18".parse::<Potentiation>().unwrap(), eighteen);
    assert_eq!("sine*18".parse::<Potentiation>().unwrap(), eighteen);
    let mixed: Potentiation = "tanh+tanh+sine+tanh".parse().unwrap();
    assert_eq!(
        mixed.to_string(),
        "tanh×2+sine+tanh",
        "runs, not totals: the order stays"
    );
    assert_eq!(
        mixed.runs(),
        [
            (Activation::Tanh, 2),
            (Activation::Sine, 1),
            (Activation::Tanh, 1)
        ]
    );
    for bad in ["sine×0", "sine×", "sine×two", "sine×-1"] {
        assert!(
            matches!(
                bad.parse::<Potentiation>(),
                Err(ActivationError::BadRepeat { .. })
            ),
            "{bad}"
        );
    }
    assert!(matches!(
        "sien×2".parse::<Potentiation>(),
        Err(ActivationError::UnknownName { .. })
    ));
}
