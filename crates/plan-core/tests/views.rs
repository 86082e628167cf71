//! Fitting, updating and predicting on borrowed samples (`MatrixRef`, what
//! the Python binding reads numpy's buffers as) is the owned API exactly,
//! and checks the values the owned path checks when a `Dataset` is made.

#![allow(clippy::unwrap_used)]

use plan_core::{Classes, Classifier, CoreError, Dataset, Label, Matrix, MatrixRef, PlanModel};

fn data(rows: usize) -> (Vec<f32>, Vec<usize>) {
    let x = (0..rows * 3)
        .map(|i| ((i * 37 % 101) as f32 / 17.0).sin() * 4.0)
        .collect();
    let t = (0..rows).map(|i| (i * 7 + i / 3) % 3).collect();
    (x, t)
}

fn classes() -> Classes {
    Classes::new(vec![Label::Int(0), Label::Int(1), Label::Int(2)]).unwrap()
}

#[test]
fn a_view_fits_updates_and_predicts_as_a_data_set_does() {
    let (x, t) = data(5000);
    let params = PlanModel::params()
        .potentiation("linear+tanh".parse().unwrap())
        .build()
        .unwrap();
    let owned = Dataset::from_indices(
        Matrix::new(5000, 3, x.clone()).unwrap(),
        t.clone(),
        classes(),
    )
    .unwrap();
    let a = params.fit(&owned).unwrap();
    let view = MatrixRef::new(5000, 3, &x).unwrap();
    let b = params.fit_view(view, &t, classes()).unwrap();
    assert_eq!(a, b);
    assert_eq!(
        a.predict_proba(owned.x()).unwrap(),
        b.predict_proba_view(view).unwrap()
    );
    assert_eq!(a.logits(owned.x()).unwrap(), b.logits_view(view).unwrap());

    let (mut c, mut d) = (a.clone(), b.clone());
    c.update(&owned).unwrap();
    d.update_view(view, &t).unwrap();
    assert_eq!(c, d);
    assert_ne!(c, a);
}

#[test]
fn every_non_finite_value_of_a_view_is_found_with_its_position() {
    // The untransformed fit checks its blocks' sums, the others the
    // samples: both must find NaN, +inf, -inf, and +inf beside -inf.
    for potentiation in ["linear", "tanh", "linear+sigmoid"] {
        let params = PlanModel::params()
            .potentiation(potentiation.parse().unwrap())
            .standardize(false)
            .build()
            .unwrap();
        for bad in [
            [f32::NAN, 0.0],
            [f32::INFINITY, 0.0],
            [f32::NEG_INFINITY, 0.0],
            [f32::INFINITY, f32::NEG_INFINITY],
        ] {
            let (mut x, t) = data(2000);
            x[1234 * 3 + 2] = bad[0];
            x[1237 * 3 + 2] = if bad[1] == 0.0 {
                x[1237 * 3 + 2]
            } else {
                bad[1]
            };
            let view = MatrixRef::new(2000, 3, &x).unwrap();
            let found = params.fit_view(view, &t, classes());
            assert!(
                matches!(
                    found,
                    Err(CoreError::NonFinite {
                        row: 1234,
                        col: 2,
                        ..
                    })
                ),
                "{potentiation} {bad:?}: {found:?}"
            );
        }
    }
}

#[test]
fn a_view_s_bad_values_and_shapes_are_errors_that_leave_the_model_alone() {
    let (mut x, t) = data(3000);
    x[2500 * 3 + 1] = f32::NAN;
    let params = PlanModel::params().standardize(false).build().unwrap();
    let view = MatrixRef::new(3000, 3, &x).unwrap();
    assert!(matches!(
        params.fit_view(view, &t, classes()),
        Err(CoreError::NonFinite {
            row: 2500,
            col: 1,
            ..
        })
    ));
    let (clean, _) = data(3000);
    let mut model = params
        .fit_view(MatrixRef::new(3000, 3, &clean).unwrap(), &t, classes())
        .unwrap();
    let before = model.clone();
    assert!(matches!(
        model.update_view(view, &t),
        Err(CoreError::NonFinite {
            row: 2500,
            col: 1,
            ..
        })
    ));
    assert_eq!(model, before);
    assert!(
        model
            .update_view(MatrixRef::new(3000, 3, &clean).unwrap(), &t[1..])
            .is_err()
    );
    let bad_index: Vec<usize> = t.iter().map(|&c| c + 1).collect();
    assert!(
        model
            .update_view(MatrixRef::new(3000, 3, &clean).unwrap(), &bad_index)
            .is_err()
    );
    assert_eq!(model, before);
    assert!(MatrixRef::new(3000, 4, &clean).is_err());
    assert!(matches!(
        params.fit_view(
            MatrixRef::new(3000, 3, &clean).unwrap(),
            &vec![1; 3000],
            classes()
        ),
        Err(CoreError::SingleClass(Label::Int(1)))
    ));
}
