//! Every pool activation against the reference implementation's values
//! (`fixtures/golden/reference.json`, written by `make_golden.py`).
//!
//! Tolerance: |ours − reference| ≤ 2e−6 · max(1, |reference|). Ours runs in
//! `f32`; the reference values are its formulas evaluated in `f64` on the
//! same `f32` inputs, so the bound is a few `f32` ulp.

// Test helpers may unwrap: a failure is the test failing.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::BTreeMap;

use plan_activations::{Activation, Potentiation};
use serde::Deserialize;

#[derive(Deserialize)]
struct Golden {
    grid: Vec<f64>,
    activations: BTreeMap<String, Vec<f64>>,
}

fn golden() -> Golden {
    plan_fixtures::golden_file("reference.json").expect("the committed golden file parses")
}

const TOLERANCE: f64 = 2e-6;

#[test]
fn every_elementwise_activation_matches_the_reference() {
    let g = golden();
    let grid: Vec<f32> = g.grid.iter().map(|&v| v as f32).collect();
    // All but sglu are in the file, and nothing else is.
    let expected_names: Vec<&str> = Activation::ALL
        .iter()
        .filter(|a| a.is_elementwise())
        .map(|a| a.name())
        .collect();
    let mut file_names: Vec<&str> = g.activations.keys().map(String::as_str).collect();
    let mut sorted_expected = expected_names.clone();
    sorted_expected.sort_unstable();
    file_names.sort_unstable();
    assert_eq!(file_names, sorted_expected);

    for (name, want) in &g.activations {
        let act: Activation = name.parse().unwrap();
        let mut got = vec![0.0f32; grid.len()];
        // Through the batch path (one feature per sample) ...
        act.apply(&grid, 1, &mut got).unwrap();
        for ((&x, &o), &w) in grid.iter().zip(&got).zip(want) {
            let err = (f64::from(o) - w).abs();
            assert!(
                err <= TOLERANCE * w.abs().max(1.0),
                "{name}({x}) = {o}, reference {w}, error {err:e}"
            );
            // ... and the scalar path agree bit for bit.
            assert_eq!(act.scalar(x).unwrap().to_bits(), o.to_bits(), "{name}({x})");
        }
    }
}

#[test]
fn sglu_is_the_per_sample_formula() {
    // ALGORITHM.md §1: softmax over one sample's features, times the sample.
    let x = [0.5f32, -1.0, 2.0, 0.0, 3.0, 3.0, -4.0, 1.0];
    let mut got = [0.0f32; 8];
    Potentiation::single(Activation::Sglu)
        .transform(&x, 4, &mut got)
        .unwrap();
    for (row, out) in x.chunks(4).zip(got.chunks(4)) {
        let max = row
            .iter()
            .fold(f64::NEG_INFINITY, |m, &v| m.max(f64::from(v)));
        let sum: f64 = row.iter().map(|&v| (f64::from(v) - max).exp()).sum();
        for (&v, &o) in row.iter().zip(out) {
            let want = (f64::from(v) - max).exp() / sum * f64::from(v);
            assert!((f64::from(o) - want).abs() <= TOLERANCE * want.abs().max(1.0));
        }
    }
}

#[test]
fn batch_and_scalar_paths_agree_far_outside_the_grid() {
    // Past the fast trigonometric range (|x| > 4096) the batch path falls
    // back to libm; both paths must still give the same bits, and the
    // same NaN-ness.
    let xs = [
        -f32::MAX,
        -1e30,
        -5000.0,
        -4096.5,
        -4096.0,
        -1365.4,
        -1e-30,
        0.0,
        1365.4,
        4095.0,
        4097.0,
        1e6,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
    ];
    for act in Activation::ALL.into_iter().filter(|a| a.is_elementwise()) {
        let mut batch = vec![0.0f32; xs.len()];
        act.apply(&xs, 1, &mut batch).unwrap();
        for (&x, &b) in xs.iter().zip(&batch) {
            let s = act.scalar(x).unwrap();
            assert!(
                s.to_bits() == b.to_bits() || (s.is_nan() && b.is_nan()),
                "{act}({x}): batch {b}, scalar {s}"
            );
        }
    }
    // Beyond the fast range, the value is libm's own.
    let mut out = [0.0f32; 2];
    Activation::Sine
        .apply(&[1e6, -5000.0], 1, &mut out)
        .unwrap();
    assert_eq!(out, [1e6f32.sin(), (-5000f32).sin()]);
}
