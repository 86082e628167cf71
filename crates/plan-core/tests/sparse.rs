//! Sparse samples: the CSR type's checks, and PLAN on sparse data equal to
//! PLAN on the same values densified, for every element-wise potentiation,
//! with and without the scaler and per-sample normalisation.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_activations::{Activation, Potentiation};
use plan_core::{Classes, CoreError, Label, Matrix, PlanModel, SparseMatrix, StandardScaler};
use proptest::prelude::*;

/// A mostly-zero matrix of 4..30 samples, 1..8 features, with the class of
/// each sample (2..4 classes, every one present).
fn sparse_data() -> impl Strategy<Value = (Matrix, Vec<usize>, usize)> {
    (1usize..8, 2usize..4, 4usize..30).prop_flat_map(|(f, c, n)| {
        let n = n.max(c);
        (
            prop::collection::vec(prop_oneof![3 => Just(0.0f32), 1 => -3.0f32..3.0], n * f),
            prop::collection::vec(0..c, n - c),
        )
            .prop_map(move |(x, mut targets)| {
                targets.extend(0..c);
                (Matrix::new(n, f, x).unwrap(), targets, c)
            })
    })
}

fn elementwise_potentiation() -> impl Strategy<Value = Potentiation> {
    let elementwise: Vec<Activation> = Activation::ALL
        .into_iter()
        .filter(|a| a.is_elementwise())
        .collect();
    prop::collection::vec(prop::sample::select(elementwise), 1..4)
        .prop_map(|a| Potentiation::new(a).unwrap())
}

fn classes(c: usize) -> Classes {
    Classes::new((0..c as i64).map(Label::Int).collect()).unwrap()
}

/// Equal up to `tol` relative to the larger of the values and 1.
fn close(a: &[f32], b: &[f32], tol: f32) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= tol * x.abs().max(y.abs()).max(1.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn sparse_fit_and_scores_equal_the_dense_ones(
        (x, targets, c) in sparse_data(),
        pot in elementwise_potentiation(),
        standardize in any::<bool>(),
        auto_normalize in any::<bool>(),
    ) {
        let params = PlanModel::params()
            .potentiation(pot)
            .standardize(standardize)
            .auto_normalize(auto_normalize)
            .build()
            .unwrap();
        let sparse = SparseMatrix::from_dense(&x).unwrap();
        let dense = params.fit_view(x.view(), &targets, classes(c)).unwrap();
        let fitted = params.fit_sparse(&sparse, &targets, classes(c)).unwrap();
        prop_assert!(close(
            fitted.raw_weights().unwrap().as_slice(),
            dense.raw_weights().unwrap().as_slice(),
            1e-4,
        ));
        prop_assert_eq!(fitted.input().scaler(), dense.input().scaler());
        // The same model scores the same on either layout.
        let logits = dense.logits(&x).unwrap();
        prop_assert!(close(dense.logits_sparse(&sparse).unwrap().as_slice(), logits.as_slice(), 1e-4));
        let proba = dense.predict_proba_view(x.view()).unwrap();
        prop_assert!(close(
            dense.predict_proba_sparse(&sparse).unwrap().as_slice(),
            proba.as_slice(),
            1e-4,
        ));
    }

    #[test]
    fn sparse_update_equals_one_fit(
        (x, targets, c) in sparse_data(),
        pot in elementwise_potentiation(),
    ) {
        let params = PlanModel::params().potentiation(pot).build().unwrap();
        let sparse = SparseMatrix::from_dense(&x).unwrap();
        let whole = params.fit_sparse(&sparse, &targets, classes(c)).unwrap();
        // Update an empty model with the whole fit's scaler, in two halves.
        let mut model =
            PlanModel::empty(whole.input().clone(), classes(c), x.cols()).unwrap();
        let half = x.rows() / 2;
        let (a, b): (Vec<usize>, Vec<usize>) = ((0..half).collect(), (half..x.rows()).collect());
        model.update_sparse(&sparse.select_rows(&a).unwrap(), &targets[..half]).unwrap();
        model.update_sparse(&sparse.select_rows(&b).unwrap(), &targets[half..]).unwrap();
        prop_assert!(close(
            model.raw_weights().unwrap().as_slice(),
            whole.raw_weights().unwrap().as_slice(),
            1e-4,
        ));
    }

    #[test]
    fn sparse_scaler_equals_the_dense_one((x, _, _) in sparse_data()) {
        let dense = StandardScaler::fit(&x).unwrap();
        let sparse = StandardScaler::fit_sparse(&SparseMatrix::from_dense(&x).unwrap()).unwrap();
        prop_assert!(close(sparse.mean(), dense.mean(), 1e-6));
        prop_assert!(close(sparse.std(), dense.std(), 1e-6));
    }

    #[test]
    fn dense_round_trip((x, _, _) in sparse_data()) {
        let sparse = SparseMatrix::from_dense(&x).unwrap();
        prop_assert_eq!(sparse.nnz(), x.as_slice().iter().filter(|&&v| v != 0.0).count());
        prop_assert_eq!(sparse.to_dense().unwrap(), x);
    }
}

#[test]
fn csr_arrays_are_checked() {
    let bad = |indptr: Vec<usize>, indices: Vec<u32>, values: Vec<f32>| {
        SparseMatrix::from_csr(2, 3, indptr, indices, values).unwrap_err()
    };
    // Offsets of the wrong count, not from 0, falling, or not ending at the values.
    assert!(matches!(
        bad(vec![0, 1], vec![0], vec![1.0]),
        CoreError::ShapeMismatch { .. }
    ));
    assert!(matches!(
        bad(vec![1, 1, 1], vec![0], vec![1.0]),
        CoreError::InvalidParameter { .. }
    ));
    assert!(matches!(
        bad(vec![0, 2, 1], vec![0, 1], vec![1.0, 1.0]),
        CoreError::InvalidParameter { .. }
    ));
    // A column out of range, repeated, or out of order.
    assert!(matches!(
        bad(vec![0, 1, 1], vec![3], vec![1.0]),
        CoreError::InvalidParameter { .. }
    ));
    assert!(matches!(
        bad(vec![0, 2, 2], vec![1, 1], vec![1.0, 2.0]),
        CoreError::InvalidParameter { .. }
    ));
    assert!(matches!(
        bad(vec![0, 2, 2], vec![2, 0], vec![1.0, 2.0]),
        CoreError::InvalidParameter { .. }
    ));
    // Values and indices of other lengths, a NaN.
    assert!(matches!(
        bad(vec![0, 1, 1], vec![0, 1], vec![1.0]),
        CoreError::ShapeMismatch { .. }
    ));
    assert_eq!(
        bad(vec![0, 0, 1], vec![2], vec![f32::NAN]).to_string(),
        "non-finite value NaN at row 1, column 2"
    );
}

#[test]
fn a_potentiation_mixing_features_is_refused_on_sparse_data() {
    let x = SparseMatrix::from_csr(2, 2, vec![0, 1, 2], vec![0, 1], vec![1.0, 1.0]).unwrap();
    let err = PlanModel::params()
        .potentiation(Potentiation::single(Activation::Sglu))
        .build()
        .unwrap()
        .fit_sparse(&x, &[0, 1], classes(2))
        .unwrap_err();
    assert!(err.to_string().contains("element-wise"), "{err}");
}

#[test]
fn sparse_fits_check_labels_and_shapes() {
    let x = SparseMatrix::from_csr(2, 2, vec![0, 1, 2], vec![0, 1], vec![1.0, 1.0]).unwrap();
    let params = PlanModel::params().build().unwrap();
    assert!(matches!(
        params.fit_sparse(&x, &[0], classes(2)),
        Err(CoreError::ShapeMismatch { .. })
    ));
    assert!(matches!(
        params.fit_sparse(&x, &[0, 0], classes(2)),
        Err(CoreError::SingleClass(_))
    ));
    let model = params.fit_sparse(&x, &[0, 1], classes(2)).unwrap();
    let wider = SparseMatrix::from_csr(1, 3, vec![0, 1], vec![2], vec![1.0]).unwrap();
    assert!(matches!(
        model.logits_sparse(&wider),
        Err(CoreError::ShapeMismatch { .. })
    ));
}

#[test]
fn selecting_columns_renumbers_them() {
    // [[1, 0, 2], [0, 3, 4]] → columns 0 and 2: [[1, 2], [0, 4]].
    let x = SparseMatrix::from_csr(
        2,
        3,
        vec![0, 2, 4],
        vec![0, 2, 1, 2],
        vec![1.0, 2.0, 3.0, 4.0],
    )
    .unwrap();
    let kept = x.select_columns(&[0, 2]).unwrap();
    assert_eq!(kept.to_dense().unwrap().as_slice(), &[1.0, 2.0, 0.0, 4.0]);
    assert!(x.select_columns(&[2, 0]).is_err());
    assert!(x.select_columns(&[3]).is_err());
}

#[test]
fn stratified_folds_share_each_class_and_check_their_count() {
    let targets = [0, 1, 1, 0, 0, 1, 1, 0, 2, 2];
    let folds = plan_core::stratified_folds(&targets, 2).unwrap();
    for class in 0..3 {
        let of = |f: usize| {
            targets
                .iter()
                .zip(&folds)
                .filter(|&(&t, &g)| t == class && g == f)
                .count()
        };
        assert!(of(0).abs_diff(of(1)) <= 1, "class {class}");
    }
    let sizes = [0, 1].map(|f| folds.iter().filter(|&&g| g == f).count());
    assert_eq!(sizes, [5, 5]);
    assert!(plan_core::stratified_folds(&targets, 1).is_err());
    assert!(plan_core::stratified_folds(&targets, 11).is_err());
}
