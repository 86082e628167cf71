//! Shared by the Box2D tests: skipping (with the reason printed) where the
//! crate was built without Box2D, unless `PLAN_ENE_NO_SKIP` says that
//! is a failure (`cargo xtask test-box2d` sets it), and the golden files.
#![allow(clippy::panic, dead_code)]

/// Skips with `reason`, or fails if skipping is not allowed.
pub fn skip(reason: &str) {
    assert!(
        std::env::var_os("PLAN_ENE_NO_SKIP").is_none(),
        "PLAN_ENE_NO_SKIP is set but the Box2D tests cannot run: {reason}"
    );
    eprintln!("skipped: {reason}");
}

/// A golden file of fixtures/golden/lunarlander/.
pub fn golden(name: &str) -> serde_json::Value {
    plan_fixtures::golden_json("lunarlander", name).unwrap_or_else(|e| panic!("{e}"))
}

/// A JSON array of numbers as f64.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    plan_fixtures::json_floats(v).unwrap_or_else(|| panic!("not an array of numbers: {v}"))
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
