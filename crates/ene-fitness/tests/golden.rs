//! Losses, accuracy and WALS against the reference's values
//! (`fixtures/golden/reference.json`). Tolerance: 1e−6 relative; the
//! reference computed in `f64` from probabilities we read back as `f32`.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use ene_fitness::{
    Scored, WalsWeights, accuracy, binary_crossentropy, categorical_crossentropy, wals,
};
use serde::Deserialize;

#[derive(Deserialize)]
struct Golden {
    fit: Fit,
    binary_crossentropy: Bce,
    wals: Vec<WalsCase>,
}

#[derive(Deserialize)]
struct Fit {
    classes: usize,
    labels: Vec<usize>,
    cases: Vec<FitCase>,
}

#[derive(Deserialize)]
struct FitCase {
    potentiation: Vec<String>,
    proba: Vec<f64>,
    accuracy: f64,
    categorical_crossentropy: f64,
    wals: f64,
}

#[derive(Deserialize)]
struct Bce {
    y_true: Vec<f64>,
    y_pred: Vec<f64>,
    cols: usize,
    value: f64,
}

#[derive(Deserialize)]
struct WalsCase {
    acc: f64,
    loss: f64,
    acc_impact: f64,
    loss_impact: f64,
    value: f64,
}

fn golden() -> Golden {
    plan_fixtures::golden_file("reference.json").unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 * b.abs().max(1.0)
}

fn to_f32(v: &[f64]) -> Vec<f32> {
    v.iter().map(|&x| x as f32).collect()
}

#[test]
fn accuracy_crossentropy_and_wals_match_the_reference() {
    let g = golden();
    assert!(!g.fit.cases.is_empty());
    for case in &g.fit.cases {
        let proba = to_f32(&case.proba);
        let scored = Scored::new(&g.fit.labels, &proba, g.fit.classes).unwrap();
        let acc = accuracy(&scored);
        let loss = categorical_crossentropy(&scored);
        let name = case.potentiation.join("+");
        assert!(
            close(acc, case.accuracy),
            "{name}: accuracy {acc} vs {}",
            case.accuracy
        );
        assert!(
            close(loss, case.categorical_crossentropy),
            "{name}: loss {loss} vs {}",
            case.categorical_crossentropy
        );
        let w = wals(acc, loss, WalsWeights::default());
        assert!(close(w, case.wals), "{name}: wals {w} vs {}", case.wals);
    }
}

#[test]
fn wals_matches_the_reference_on_edge_cases() {
    for c in golden().wals {
        let w = WalsWeights::new(c.acc_impact, c.loss_impact).unwrap();
        let got = wals(c.acc, c.loss, w);
        assert!(
            close(got, c.value),
            "wals({}, {}) = {got}, reference {}",
            c.acc,
            c.loss,
            c.value
        );
    }
}

#[test]
fn binary_crossentropy_matches_the_reference() {
    let b = golden().binary_crossentropy;
    let got = binary_crossentropy(&to_f32(&b.y_true), &to_f32(&b.y_pred), b.cols).unwrap();
    // Predictions were rounded to f32: allow their rounding through ln.
    assert!((got - b.value).abs() < 1e-6, "{got} vs {}", b.value);
}
