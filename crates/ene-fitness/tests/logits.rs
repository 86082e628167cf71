//! The training loss straight from class-major logits: the same numbers as
//! the softmax route, and a typed error for what it cannot score.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_fitness::{FitnessError, Scored, accuracy_and_crossentropy, crossentropy_from_logits};
use plan_activations::softmax_rows;
use proptest::prelude::*;

proptest! {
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
}

#[test]
fn crossentropy_from_logits_refuses_what_it_cannot_score() {
    let z = [1.0f32, f32::NAN];
    assert!(matches!(
        crossentropy_from_logits(&z, 2, &[0]),
        Err(FitnessError::NonFinite {
            what: "logits",
            position: 1,
            ..
        })
    ));
    let z = [1.0f32, 0.0];
    assert_eq!(
        crossentropy_from_logits(&z, 2, &[2]),
        Err(FitnessError::ClassOutOfRange {
            sample: 0,
            index: 2,
            n_classes: 2
        }),
        "target out of range"
    );
    assert_eq!(
        crossentropy_from_logits(&z, 3, &[0]),
        Err(FitnessError::ShapeMismatch {
            what: "logits",
            expected: 3,
            found: 2
        }),
        "not whole samples"
    );
    assert_eq!(
        crossentropy_from_logits(&z, 0, &[]),
        Err(FitnessError::Empty)
    );
    assert_eq!(
        crossentropy_from_logits(&[], 2, &[]),
        Err(FitnessError::Empty),
        "no samples"
    );
    // A certain, right prediction costs the clip's floor, a certain wrong
    // one its ceiling. Both samples score (100, −100), class-major.
    let z = [100.0f32, 100.0, -100.0, -100.0];
    let (hits, loss) = crossentropy_from_logits(&z, 2, &[0, 1]).unwrap();
    assert_eq!(hits, 1);
    assert!((loss - (-(1.0f64 - 1e-7).ln() - (1e-7f64).ln())).abs() < 1e-9);
}

#[test]
fn the_logits_loss_is_the_probability_loss() {
    // Three samples, three classes, row-major logits.
    let logits = [2.0f32, 0.5, -1.0, 0.0, 0.0, 3.0, -2.0, 1.0, 0.5];
    let targets = [0usize, 2, 0];
    let mut proba = logits;
    softmax_rows(&mut proba, 3);
    let (acc, loss) = accuracy_and_crossentropy(&Scored::new(&targets, &proba, 3).unwrap());
    let by_class: Vec<f32> = (0..3)
        .flat_map(|c| logits.chunks(3).map(move |r| r[c]))
        .collect();
    let (hits, total) = crossentropy_from_logits(&by_class, 3, &targets).unwrap();
    assert_eq!(hits as f64 / 3.0, acc);
    assert!(
        (total / 3.0 - loss).abs() < 1e-6,
        "{} vs {loss}",
        total / 3.0
    );
}
