//! The MLP forward pass against a plain loop-by-loop reference, and its
//! shape checks.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_activations::Activation;
use plan_core::{Classes, Classifier, CoreError, Label, Matrix, MlpModel, StandardScaler};
use proptest::prelude::*;

/// `x · Wᵀ` then the activation, one sample at a time, in f64.
fn naive_forward(x: &[f32], layers: &[Matrix], acts: &[Activation]) -> Vec<f64> {
    let mut h: Vec<f64> = x.iter().map(|&v| f64::from(v)).collect();
    for (l, w) in layers.iter().enumerate() {
        let z: Vec<f64> = w
            .iter_rows()
            .map(|row| row.iter().zip(&h).map(|(&a, b)| f64::from(a) * b).sum())
            .collect();
        h = match acts.get(l) {
            Some(a) => {
                let z32: Vec<f32> = z.iter().map(|&v| v as f32).collect();
                let mut out = vec![0.0f32; z32.len()];
                a.apply(&z32, z32.len(), &mut out).unwrap();
                out.iter().map(|&v| f64::from(v)).collect()
            }
            None => z,
        };
    }
    h
}

fn classes(n: usize) -> Classes {
    Classes::new((0..n as i64).map(Label::Int).collect()).unwrap()
}

fn layer(rows: usize, cols: usize, seed: usize) -> Matrix {
    let data = (0..rows * cols)
        .map(|i| (((i + seed) * 2654435761) % 2001) as f32 / 1000.0 - 1.0)
        .collect();
    Matrix::new(rows, cols, data).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn forward_matches_the_naive_loops(
        f in 1usize..6, hidden in prop::collection::vec(1usize..7, 0..3), c in 2usize..4,
        acts in prop::collection::vec(prop::sample::select(Activation::ALL.to_vec()), 3),
        x in prop::collection::vec(-2.0f32..2.0, 30),
    ) {
        let mut sizes = vec![f];
        sizes.extend(&hidden);
        sizes.push(c);
        let layers: Vec<Matrix> = sizes.windows(2).enumerate().map(|(i, w)| layer(w[1], w[0], i)).collect();
        let acts = acts[..hidden.len()].to_vec();
        let mlp = MlpModel::new(layers.clone(), acts.clone(), None, classes(c)).unwrap();
        let n = x.len() / f;
        let xm = Matrix::new(n, f, x[..n * f].to_vec()).unwrap();
        let logits = mlp.logits(&xm).unwrap();
        for (row, got) in xm.iter_rows().zip(logits.iter_rows()) {
            let want = naive_forward(row, &layers, &acts);
            for (&g, w) in got.iter().zip(want) {
                prop_assert!((f64::from(g) - w).abs() <= 1e-3 * w.abs().max(1.0), "{g} vs {w}");
            }
        }
        let p = mlp.predict_proba(&xm).unwrap();
        for row in p.iter_rows() {
            prop_assert!((row.iter().sum::<f32>() - 1.0).abs() < 1e-5);
        }
    }
}

#[test]
fn the_scaler_is_applied_before_the_first_layer() {
    let x = Matrix::from_rows(&[[10.0, 0.0], [20.0, 2.0]]).unwrap();
    let scaler = StandardScaler::fit(&x).unwrap();
    let mlp = MlpModel::new(
        vec![layer(2, 2, 0)],
        vec![],
        Some(scaler.clone()),
        classes(2),
    )
    .unwrap();
    let plain = MlpModel::new(vec![layer(2, 2, 0)], vec![], None, classes(2)).unwrap();
    let mut scaled = x.clone();
    for r in scaled.as_mut_slice().chunks_mut(2) {
        scaler.transform_row(r);
    }
    assert_eq!(mlp.logits(&x).unwrap(), plain.logits(&scaled).unwrap());
}

#[test]
fn bad_shapes_are_typed_errors() {
    let c2 = classes(2);
    assert!(matches!(
        MlpModel::new(vec![], vec![], None, c2.clone()),
        Err(CoreError::Empty(_))
    ));
    assert!(matches!(
        MlpModel::new(vec![layer(3, 2, 0)], vec![], None, c2.clone()),
        Err(CoreError::ShapeMismatch {
            expected: 2,
            found: 3,
            ..
        })
    ));
    assert!(matches!(
        MlpModel::new(
            vec![layer(4, 2, 0), layer(2, 3, 0)],
            vec![Activation::Relu],
            None,
            c2.clone()
        ),
        Err(CoreError::ShapeMismatch {
            expected: 4,
            found: 3,
            ..
        })
    ));
    assert!(matches!(
        MlpModel::new(
            vec![layer(4, 2, 0), layer(2, 4, 0)],
            vec![],
            None,
            c2.clone()
        ),
        Err(CoreError::ShapeMismatch { .. })
    ));
    let mlp = MlpModel::new(vec![layer(2, 3, 0)], vec![], None, c2).unwrap();
    assert!(matches!(
        mlp.predict(&Matrix::zeros(1, 2).unwrap()),
        Err(CoreError::ShapeMismatch { .. })
    ));
    let nan = Matrix::new(1, 3, vec![0.0, f32::NAN, 0.0]).unwrap();
    assert!(matches!(
        mlp.predict(&nan),
        Err(CoreError::NonFinite { row: 0, col: 1, .. })
    ));
}
