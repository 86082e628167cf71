//! Shared by the MuJoCo tests: where the setup is, and skipping (with the
//! reason printed) where it is absent, unless `PLAN_ENE_NO_SKIP` says
//! that absence is a failure (`cargo xtask test-mujoco` sets it).
#![allow(clippy::panic, dead_code)]

use std::path::PathBuf;

/// The setup directory, or `None` (after saying why) if the tests cannot
/// run here.
pub fn setup() -> Option<PathBuf> {
    let dir = ene_mujoco::setup_dir();
    match ene_mujoco::library_present(&dir) {
        Ok(()) => Some(dir),
        Err(e) => skip(&e.to_string()),
    }
}

/// Skips with `reason`, or fails if skipping is not allowed.
pub fn skip<T>(reason: &str) -> Option<T> {
    assert!(
        std::env::var_os("PLAN_ENE_NO_SKIP").is_none(),
        "PLAN_ENE_NO_SKIP is set but the MuJoCo tests cannot run: {reason}"
    );
    eprintln!("skipped: {reason}");
    None
}

/// A golden file of fixtures/golden/mujoco/.
pub fn golden(name: &str) -> serde_json::Value {
    plan_fixtures::golden_json("mujoco", name).unwrap_or_else(|e| panic!("{e}"))
}

/// A JSON array of numbers as f64.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    plan_fixtures::json_floats(v).unwrap_or_else(|| panic!("not an array of numbers: {v}"))
}
