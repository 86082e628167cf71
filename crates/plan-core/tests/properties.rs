//! Invariants of the PLAN model and the data preparation (ALGORITHM.md §2).

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_activations::{Activation, Potentiation};
use plan_core::{
    Classifier, CoreError, Dataset, Label, Matrix, PlanModel, StandardScaler, balance,
    train_test_split,
};
use proptest::prelude::*;

/// A data set of 4..40 samples, 1..6 features, 2..4 classes (every class
/// present), values in a moderate range.
fn dataset() -> impl Strategy<Value = Dataset> {
    (1usize..6, 2usize..4, 4usize..40).prop_flat_map(|(f, c, n)| {
        let n = n.max(c);
        (
            prop::collection::vec(-5.0f32..5.0, n * f),
            prop::collection::vec(0..c, n - c),
        )
            .prop_map(move |(x, mut labels)| {
                labels.extend(0..c);
                let labels: Vec<i64> = labels.into_iter().map(|l| l as i64).collect();
                Dataset::new(Matrix::new(n, f, x).unwrap(), labels).unwrap()
            })
    })
}

fn potentiation() -> impl Strategy<Value = Potentiation> {
    prop::collection::vec(prop::sample::select(Activation::ALL.to_vec()), 1..4)
        .prop_map(|a| Potentiation::new(a).unwrap())
}

fn close(a: &[f32], b: &[f32], tol: f32) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= tol * x.abs().max(1.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn fit_is_invariant_to_sample_order(data in dataset(), pot in potentiation(), seed in any::<u64>()) {
        let params = PlanModel::params().potentiation(pot);
        let a = params.fit(&data).unwrap();
        let mut order: Vec<usize> = (0..data.n_samples()).collect();
        use rand::{SeedableRng, seq::SliceRandom};
        order.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
        let b = params.fit(&data.subset(&order).unwrap()).unwrap();
        prop_assert!(close(a.weights().as_slice(), b.weights().as_slice(), 1e-4));
    }

    #[test]
    fn update_is_exact(data in dataset(), pot in potentiation(), cut in 0.1f64..0.9) {
        let n = data.n_samples();
        let k = ((n as f64 * cut) as usize).clamp(1, n - 1);
        let first: Vec<usize> = (0..k).collect();
        let rest: Vec<usize> = (k..n).collect();
        // Without scaling, fit(A) + update(B) must equal fit(A ∪ B).
        let params = PlanModel::params().potentiation(pot).standardize(false);
        let all = params.fit(&data).unwrap();
        let part_a = data.subset(&first).unwrap();
        prop_assume!(part_a.class_counts().iter().filter(|&&c| c > 0).count() >= 2);
        let mut model = params.fit(&part_a).unwrap();
        model.update(&data.subset(&rest).unwrap()).unwrap();
        prop_assert!(close(
            model.raw_weights().unwrap().as_slice(),
            all.raw_weights().unwrap().as_slice(),
            1e-4
        ));
        prop_assert!(close(model.weights().as_slice(), all.weights().as_slice(), 1e-4));
    }

    #[test]
    fn reverse_of_one_hot_is_the_class_row(data in dataset(), pot in potentiation()) {
        let model = PlanModel::params().potentiation(pot).standardize(false).fit(&data).unwrap();
        for (c, label) in model.classes().labels().iter().enumerate() {
            let row = model.weights().row(c).unwrap();
            prop_assert_eq!(model.reverse_class(label).unwrap(), row.to_vec());
        }
    }

    #[test]
    fn a_prediction_does_not_depend_on_the_rest_of_the_batch(data in dataset(), pot in potentiation()) {
        let model = PlanModel::params().potentiation(pot).fit(&data).unwrap();
        let all = model.predict_proba(data.x()).unwrap();
        for (i, row) in data.x().iter_rows().enumerate() {
            let one = model.predict_proba(&Matrix::new(1, row.len(), row.to_vec()).unwrap()).unwrap();
            // Equal up to rounding: faer picks another kernel for one row,
            // which may reorder the sums of the product (about 1 ulp).
            prop_assert!(close(one.as_slice(), all.row(i).unwrap(), 1e-6), "{:?} vs {:?}", one.as_slice(), all.row(i));
        }
    }

    #[test]
    fn probabilities_are_distributions(data in dataset(), pot in potentiation()) {
        let model = PlanModel::params().potentiation(pot).fit(&data).unwrap();
        let p = model.predict_proba(data.x()).unwrap();
        for row in p.iter_rows() {
            let s: f32 = row.iter().sum();
            prop_assert!((s - 1.0).abs() < 1e-5);
            prop_assert!(row.iter().all(|&v| (0.0..=1.0).contains(&v)));
        }
        prop_assert!(model.weights().max_abs() <= 1.0 + 1e-6);
    }

    #[test]
    fn scaler_round_trips(data in dataset()) {
        let s = StandardScaler::fit(data.x()).unwrap();
        for row in data.x().iter_rows() {
            let mut r = row.to_vec();
            s.transform_row(&mut r);
            s.inverse_transform_row(&mut r);
            prop_assert!(close(&r, row, 1e-4));
        }
    }

    #[test]
    fn split_partitions_the_samples(data in dataset(), frac in 0.05f64..0.95, seed in any::<u64>(), strat in any::<bool>()) {
        let (train, test) = train_test_split(&data, frac, seed, strat).unwrap();
        prop_assert_eq!(train.n_samples() + test.n_samples(), data.n_samples());
        prop_assert!(train.n_samples() > 0 && test.n_samples() > 0);
        let mut counts = train.class_counts();
        for (c, t) in counts.iter_mut().zip(test.class_counts()) {
            *c += t;
        }
        prop_assert_eq!(counts, data.class_counts());
        // Same seed, same split.
        let (train2, _) = train_test_split(&data, frac, seed, strat).unwrap();
        prop_assert_eq!(train, train2);
    }

    #[test]
    fn balance_equalises_class_counts(data in dataset(), seed in any::<u64>()) {
        let b = balance(&data, seed).unwrap();
        let counts = b.class_counts();
        let smallest = *data.class_counts().iter().min().unwrap();
        prop_assert!(counts.iter().all(|&c| c == smallest));
    }
}

#[test]
fn split_is_stratified() {
    let x = Matrix::new(100, 1, (0..100).map(|v| v as f32).collect()).unwrap();
    let labels: Vec<i64> = (0..100).map(|i| i64::from(i % 10 == 0)).collect();
    let data = Dataset::new(x, labels).unwrap();
    let (train, test) = train_test_split(&data, 0.2, 1, true).unwrap();
    assert_eq!(test.class_counts(), vec![18, 2]);
    assert_eq!(train.class_counts(), vec![72, 8]);
}

#[test]
fn labels_are_kept_as_given() {
    let x = Matrix::from_rows(&[[0.0, 1.0], [1.0, 0.0], [0.0, 0.9]]).unwrap();
    let data = Dataset::new(x.clone(), ["yes", "no", "yes"]).unwrap();
    let model = PlanModel::params().fit(&data).unwrap();
    assert_eq!(
        model.classes().labels(),
        &[Label::from("no"), Label::from("yes")]
    );
    assert_eq!(
        model.predict(&x).unwrap(),
        vec![Label::from("yes"), "no".into(), "yes".into()]
    );
    assert_eq!(Label::parse(" 3 "), Label::Int(3));
    assert_eq!(Label::parse("3.5"), Label::Text("3.5".into()));
}

#[test]
fn bad_input_is_a_typed_error() {
    let x = Matrix::from_rows(&[[0.0, 1.0], [1.0, 0.0]]).unwrap();
    assert!(matches!(
        Matrix::new(2, 2, vec![0.0; 3]),
        Err(CoreError::ShapeMismatch { .. })
    ));
    assert!(matches!(
        Matrix::from_rows(&[vec![1.0], vec![1.0, 2.0]]),
        Err(CoreError::ShapeMismatch { .. })
    ));
    assert!(matches!(
        Dataset::new(x.clone(), [0, 1, 1]),
        Err(CoreError::ShapeMismatch { .. })
    ));
    assert!(matches!(
        Dataset::new(Matrix::zeros(0, 2).unwrap(), Vec::<i64>::new()),
        Err(CoreError::Empty(_))
    ));
    assert!(matches!(
        Dataset::new(Matrix::zeros(2, 0).unwrap(), [0, 1]),
        Err(CoreError::Empty(_))
    ));
    let nan = Matrix::from_rows(&[[0.0, f32::NAN], [1.0, 0.0]]).unwrap();
    assert!(matches!(
        Dataset::new(nan.clone(), [0, 1]),
        Err(CoreError::NonFinite { row: 0, col: 1, .. })
    ));
    let inf = Matrix::from_rows(&[[0.0, 1.0], [f32::INFINITY, 0.0]]).unwrap();
    assert!(matches!(
        Dataset::new(inf, [0, 1]),
        Err(CoreError::NonFinite { row: 1, col: 0, .. })
    ));
    let one_class = Dataset::new(x.clone(), [4, 4]).unwrap();
    assert_eq!(
        PlanModel::params().fit(&one_class).unwrap_err(),
        CoreError::SingleClass(Label::Int(4))
    );

    let model = PlanModel::params()
        .fit(&Dataset::new(x.clone(), [0, 1]).unwrap())
        .unwrap();
    assert!(matches!(
        model.predict(&Matrix::zeros(1, 3).unwrap()),
        Err(CoreError::ShapeMismatch {
            expected: 2,
            found: 3,
            ..
        })
    ));
    assert!(matches!(
        model.predict(&nan),
        Err(CoreError::NonFinite { .. })
    ));
    assert!(matches!(
        model.reverse_predict(&[1.0]),
        Err(CoreError::ShapeMismatch { .. })
    ));
    assert_eq!(
        model.reverse_class(&Label::Int(9)).unwrap_err(),
        CoreError::UnknownClass(Label::Int(9))
    );
    let mut m = model.clone();
    let other = Dataset::new(x.clone(), [0, 7]).unwrap();
    assert_eq!(
        m.update(&other).unwrap_err(),
        CoreError::UnknownClass(Label::Int(7))
    );
    let data = Dataset::new(x, [0, 1]).unwrap();
    assert!(matches!(
        train_test_split(&data, 1.0, 0, false),
        Err(CoreError::InvalidParameter { .. })
    ));
    assert!(matches!(
        train_test_split(&data, f64::NAN, 0, false),
        Err(CoreError::InvalidParameter { .. })
    ));
    assert!("tanh+nope".parse::<Potentiation>().is_err());
}

#[test]
fn weights_are_zero_when_every_sum_is_zero() {
    let x = Matrix::from_rows(&[[0.0, 0.0], [0.0, 0.0]]).unwrap();
    let data = Dataset::new(x.clone(), [0, 1]).unwrap();
    let model = PlanModel::params().standardize(false).fit(&data).unwrap();
    assert!(model.weights().as_slice().iter().all(|&w| w == 0.0));
    let p = model.predict_proba(&x).unwrap();
    assert!(p.as_slice().iter().all(|&v| (v - 0.5).abs() < 1e-7));
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let n = 5000;
    let f = 13;
    let x: Vec<f32> = (0..n * f)
        .map(|i| ((i * 7919) % 1000) as f32 / 100.0 - 5.0)
        .collect();
    let labels: Vec<i64> = (0..n).map(|i| (i % 3) as i64).collect();
    let data = Dataset::new(Matrix::new(n, f, x).unwrap(), labels).unwrap();
    let fit = || {
        let m = PlanModel::params()
            .potentiation("tanh+sglu".parse().unwrap())
            .fit(&data)
            .unwrap();
        let p = m.predict_proba(data.x()).unwrap();
        (m, p)
    };
    let one = plan_fixtures::on_threads(1, fit).unwrap();
    let two = plan_fixtures::on_threads(2, fit).unwrap();
    assert_eq!(one, two);
}

#[test]
fn kernels_and_shapes_refuse_what_does_not_fit_instead_of_panicking() {
    use plan_core::gemm;
    // Short slices.
    let mut dst = [0.0f32; 4];
    assert!(gemm::matmul_nt(&mut dst, &[1.0; 3], &[1.0; 4], 2, 2, 2).is_err());
    assert!(gemm::matmul_nt(&mut dst, &[1.0; 4], &[1.0; 4], 2, 2, 2).is_ok());
    assert_eq!(dst, [2.0; 4]);
    assert!(gemm::transpose(&mut dst, &[1.0; 3], 2, 2).is_err());
    assert!(gemm::transpose(&mut [0.0; 3], &[1.0; 4], 2, 2).is_err());
    // A target that is not a row of dst, rows of no features, too few rows.
    let mut sums = [0.0f32; 4];
    assert!(gemm::onehot_tn(&mut sums, &[0, 2], &[1.0; 4], 2).is_err());
    assert!(gemm::onehot_tn(&mut sums, &[0], &[1.0; 2], 0).is_err());
    assert!(gemm::onehot_tn(&mut sums, &[0, 1], &[1.0; 3], 2).is_err());
    gemm::onehot_tn(&mut sums, &[1, 1], &[1.0, 2.0, 3.0, 4.0], 2).unwrap();
    assert_eq!(sums, [0.0, 0.0, 4.0, 6.0]);
    // A shape whose size overflows, which used to wrap in a release build.
    assert!(Matrix::zeros(usize::MAX, 2).is_err());
    assert!(gemm::transpose(&mut [], &[], usize::MAX, 2).is_err());
}

#[test]
fn an_update_by_whole_blocks_gives_the_bits_of_one_fit() {
    use plan_core::InputTransform;
    // 64 features: blocks of 256 rows; 3 blocks, then 300 more rows.
    let (f, first, rest) = (64usize, 3 * InputTransform::block_rows(64), 300usize);
    let n = first + rest;
    let x: Vec<f32> = (0..n * f)
        .map(|i| ((i * 7919) % 1000) as f32 / 250.0 - 2.0)
        .collect();
    let labels: Vec<i64> = (0..n as i64).map(|i| i % 3).collect();
    let all = Dataset::new(Matrix::new(n, f, x).unwrap(), labels).unwrap();
    let params = PlanModel::params()
        .potentiation("tanh+linear".parse().unwrap())
        .standardize(false);
    let whole = params.fit(&all).unwrap();
    let head: Vec<usize> = (0..first).collect();
    let tail: Vec<usize> = (first..n).collect();
    let mut parts = params.fit(&all.subset(&head).unwrap()).unwrap();
    parts.update(&all.subset(&tail).unwrap()).unwrap();
    assert_eq!(parts.raw_weights(), whole.raw_weights());
    assert_eq!(parts.weights(), whole.weights());
}
