//! Known values, invariants and error cases of the metrics.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_fitness::{
    ConfusionMatrix, FitnessError, PROBA_CLIP, Scored, WalsWeights, accuracy, binary_crossentropy,
    categorical_crossentropy, wals,
};
use proptest::prelude::*;

#[test]
fn confusion_matrix_and_per_class_reports() {
    // true: 0 0 1 1 2 2 ; predicted: 0 1 1 1 0 2
    let targets = [0, 0, 1, 1, 2, 2];
    let onehot = |c: usize| -> [f32; 3] {
        let mut r = [0.0; 3];
        r[c] = 1.0;
        r
    };
    let proba: Vec<f32> = [0, 1, 1, 1, 0, 2].into_iter().flat_map(onehot).collect();
    let scored = Scored::new(&targets, &proba, 3).unwrap();
    let cm = ConfusionMatrix::from_scores(&scored);
    let rows: Vec<Vec<usize>> = cm.rows().map(<[usize]>::to_vec).collect();
    assert_eq!(rows, vec![vec![1, 1, 0], vec![0, 2, 0], vec![1, 0, 1]]);
    let r = cm.per_class();
    assert!((r[0].precision - 0.5).abs() < 1e-12 && (r[0].recall - 0.5).abs() < 1e-12);
    assert!((r[1].precision - 2.0 / 3.0).abs() < 1e-12 && (r[1].recall - 1.0).abs() < 1e-12);
    assert!((r[1].f1 - 0.8).abs() < 1e-12);
    assert!((r[2].precision - 1.0).abs() < 1e-12 && (r[2].recall - 0.5).abs() < 1e-12);
    assert_eq!(
        r.iter().map(|c| c.support).collect::<Vec<_>>(),
        vec![2, 2, 2]
    );
    assert!((accuracy(&scored) - 4.0 / 6.0).abs() < 1e-12);
}

#[test]
fn a_class_never_predicted_has_zero_precision_not_nan() {
    let targets = [0, 1];
    let proba = [1.0f32, 0.0, 1.0, 0.0];
    let r = ConfusionMatrix::from_scores(&Scored::new(&targets, &proba, 2).unwrap()).per_class();
    assert_eq!((r[1].precision, r[1].recall, r[1].f1), (0.0, 0.0, 0.0));
}

#[test]
fn a_confident_mistake_costs_the_clipped_loss() {
    let scored = Scored::new(&[1], &[1.0, 0.0], 2).unwrap();
    let loss = categorical_crossentropy(&scored);
    assert!((loss + PROBA_CLIP.ln()).abs() < 1e-9);
}

#[test]
fn bad_input_is_an_error() {
    assert_eq!(Scored::new(&[], &[], 2).unwrap_err(), FitnessError::Empty);
    assert!(matches!(
        Scored::new(&[0, 1], &[0.5; 3], 2),
        Err(FitnessError::ShapeMismatch {
            expected: 4,
            found: 3,
            ..
        })
    ));
    assert!(matches!(
        Scored::new(&[0, 2], &[0.5; 4], 2),
        Err(FitnessError::ClassOutOfRange {
            sample: 1,
            index: 2,
            n_classes: 2
        })
    ));
    assert!(matches!(
        Scored::new(&[0], &[f32::NAN, 0.5], 2),
        Err(FitnessError::NonFinite { position: 0, .. })
    ));
    assert!(matches!(
        WalsWeights::new(-0.1, 0.1),
        Err(FitnessError::BadImpact { .. })
    ));
    assert!(matches!(
        WalsWeights::new(0.9, f64::NAN),
        Err(FitnessError::BadImpact { .. })
    ));
    assert!(binary_crossentropy(&[1.0, 0.0], &[0.5], 1).is_err());
    assert!(binary_crossentropy(&[1.0, 0.0, 1.0], &[0.5; 3], 2).is_err());
    assert!(binary_crossentropy(&[], &[], 1).is_err());
}

proptest! {
    #[test]
    fn wals_rises_with_accuracy_and_falls_with_loss(
        acc in 0.0f64..1.0, loss in 1e-3f64..10.0, d in 1e-3f64..1.0,
    ) {
        let w = WalsWeights::default();
        prop_assert!(wals(acc + d, loss, w) > wals(acc, loss, w));
        prop_assert!(wals(acc, loss + d, w) < wals(acc, loss, w));
    }

    #[test]
    fn accuracy_is_a_share_and_loss_is_non_negative(
        rows in prop::collection::vec((0usize..3, prop::collection::vec(0.0f32..1.0, 3)), 1..30),
    ) {
        let targets: Vec<usize> = rows.iter().map(|r| r.0).collect();
        let proba: Vec<f32> = rows.iter().flat_map(|r| r.1.clone()).collect();
        let scored = Scored::new(&targets, &proba, 3).unwrap();
        let acc = accuracy(&scored);
        prop_assert!((0.0..=1.0).contains(&acc));
        prop_assert!(categorical_crossentropy(&scored) >= 0.0);
        let cm = ConfusionMatrix::from_scores(&scored);
        let total: usize = cm.rows().flatten().sum();
        prop_assert_eq!(total, targets.len());
        let diag: usize = (0..3).map(|c| cm.count(c, c).unwrap()).sum();
        prop_assert!((diag as f64 / targets.len() as f64 - acc).abs() < 1e-12);
    }
}

#[test]
fn confusion_counts_outside_the_classes_are_none_not_another_cell() {
    // Sample 0 is class 0 predicted 1; sample 1 is class 1 predicted 1.
    let scored = Scored::new(&[0, 1], &[0.2, 0.8, 0.1, 0.9], 2).unwrap();
    let cm = ConfusionMatrix::from_scores(&scored);
    assert_eq!(cm.count(0, 1), Some(1));
    // (0, 2) would have read cell (1, 0) of the row-major counts.
    assert_eq!(cm.count(0, 2), None);
    assert_eq!(cm.count(2, 0), None);
}
