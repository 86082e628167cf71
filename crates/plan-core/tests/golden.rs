//! `plan_fit` weights, logits and probabilities against the reference
//! (`fixtures/golden/reference.json`), for every single activation but sglu
//! and a few mixed potentiations, on a 24×5 random set with 3 classes.
//!
//! Tolerance: weights (normalised to max-abs 1) and probabilities within
//! 1e−5 absolute; logits within 1e−5 · max(1, |reference|). The reference
//! ran in `f64`, we run in `f32`.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use plan_core::{Classifier, Dataset, InputTransform, Matrix, PlanModel};
use serde::Deserialize;

#[derive(Deserialize)]
struct Golden {
    fit: Fit,
}

#[derive(Deserialize)]
struct Fit {
    n: usize,
    features: usize,
    classes: usize,
    x: Vec<f64>,
    labels: Vec<i64>,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    potentiation: Vec<String>,
    weights: Vec<f64>,
    logits: Vec<f64>,
    proba: Vec<f64>,
}

fn golden() -> Fit {
    let g: Golden = plan_fixtures::golden_file("reference.json").unwrap();
    g.fit
}

fn assert_close(what: &str, got: &[f32], want: &[f64], rel: bool) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (&g, &w)) in got.iter().zip(want).enumerate() {
        let scale = if rel { w.abs().max(1.0) } else { 1.0 };
        assert!(
            (f64::from(g) - w).abs() <= 1e-5 * scale,
            "{what}[{i}]: {g} vs reference {w}"
        );
    }
}

#[test]
fn plan_fit_and_evaluate_match_the_reference() {
    let fit = golden();
    let x = Matrix::new(
        fit.n,
        fit.features,
        fit.x.iter().map(|&v| v as f32).collect(),
    )
    .unwrap();
    let data = Dataset::new(x.clone(), fit.labels.clone()).unwrap();
    assert_eq!(data.n_classes(), fit.classes);
    assert!(fit.cases.len() >= 25);
    for case in &fit.cases {
        let name = case.potentiation.join("+");
        let pot = name.parse().unwrap();
        // The reference's plan_fit does not scale; neither do we here.
        let model = PlanModel::params()
            .potentiation(pot)
            .standardize(false)
            .fit(&data)
            .unwrap();
        assert_close(
            &format!("{name} weights"),
            model.weights().as_slice(),
            &case.weights,
            false,
        );
        let logits = model.logits(&x).unwrap();
        assert_close(
            &format!("{name} logits"),
            logits.as_slice(),
            &case.logits,
            true,
        );
        let proba = model.predict_proba(&x).unwrap();
        assert_close(
            &format!("{name} proba"),
            proba.as_slice(),
            &case.proba,
            false,
        );
        // A model built from the reference's matrix predicts the same.
        let imported = PlanModel::from_weights(
            Matrix::new(
                fit.classes,
                fit.features,
                case.weights.iter().map(|&v| v as f32).collect(),
            )
            .unwrap(),
            InputTransform::new(model.potentiation().clone(), None, false),
            data.classes().clone(),
        )
        .unwrap();
        assert_close(
            &format!("{name} imported logits"),
            imported.logits(&x).unwrap().as_slice(),
            &case.logits,
            true,
        );
    }
}
