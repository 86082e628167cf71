//! Shared by the Box2D tests: skipping (with the reason printed) where the
//! crate was built without Box2D, unless `ENE_BOX2D_REQUIRED` says that
//! is a failure (`cargo xtask test-box2d` sets it), and the golden files.
#![allow(clippy::panic, dead_code)]

use std::path::PathBuf;

/// Skips with `reason`, or fails if skipping is not allowed.
pub fn skip(reason: &str) {
    assert!(
        std::env::var_os("ENE_BOX2D_REQUIRED").is_none(),
        "ENE_BOX2D_REQUIRED is set but the Box2D tests cannot run: {reason}"
    );
    eprintln!("skipped: {reason}");
}

/// A golden file of fixtures/golden/lunarlander/.
pub fn golden(name: &str) -> serde_json::Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/golden/lunarlander")
        .join(format!("{name}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A JSON array of numbers as f64.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

/// The golden files' linear controller: `clip(M · obs + b, −1, 1)` in
/// float32, as numpy computes it.
pub struct Controller {
    m: Vec<f32>,
    b: Vec<f32>,
}

impl Controller {
    /// The controller of a golden file.
    pub fn from_golden(g: &serde_json::Value) -> Self {
        let f32s = |v: &serde_json::Value| floats(v).into_iter().map(|x| x as f32).collect();
        Self {
            m: f32s(&g["controller"]),
            b: f32s(&g["bias"]),
        }
    }

    /// The action for `obs`.
    pub fn act(&self, obs: &[f32]) -> [f32; 2] {
        std::array::from_fn(|i| {
            let row = &self.m[i * 8..(i + 1) * 8];
            let dot: f32 = row.iter().zip(obs).map(|(m, o)| m * o).sum();
            (dot + self.b[i]).clamp(-1.0, 1.0)
        })
    }
}
