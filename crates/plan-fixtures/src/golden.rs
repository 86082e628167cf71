//! The golden JSON files of `fixtures/golden/` (values recorded from the
//! real peers: gymnasium, the reference), read for the tests that replay
//! them.

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

use crate::error::FixtureError;

/// Where `fixtures/golden/{dir}/{name}.json` lives.
pub fn golden_path(dir: &str, name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/golden")
        .join(dir)
        .join(format!("{name}.json"))
}

/// `fixtures/golden/{dir}/{name}.json`, parsed; floats are read exactly
/// (golden values are compared bit for bit).
pub fn golden_json(dir: &str, name: &str) -> Result<serde_json::Value, FixtureError> {
    read(golden_path(dir, name))
}

/// `fixtures/golden/{file}` (`reference.json`, `control.json`, …) parsed
/// into the test's own type: the one reader of the golden files, floats
/// read exactly.
pub fn golden_file<T: DeserializeOwned>(file: &str) -> Result<T, FixtureError> {
    read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/golden")
            .join(file),
    )
}

fn read<T: DeserializeOwned>(path: PathBuf) -> Result<T, FixtureError> {
    let text = std::fs::read_to_string(&path).map_err(|source| FixtureError::Io {
        path: path.clone(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|e| FixtureError::Parse {
        path,
        line: e.line() as u64,
        message: e.to_string(),
    })
}

/// A JSON array of numbers as f64, or `None` if `v` is anything else.
pub fn json_floats(v: &serde_json::Value) -> Option<Vec<f64>> {
    v.as_array()?
        .iter()
        .map(serde_json::Value::as_f64)
        .collect()
}

#[cfg(test)]
#[allow(clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_golden_file_and_says_which_one_is_missing() {
        let g = golden_json("lunarlander", "returns").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(json_floats(&g["returns"]).map(|r| r.len()), Some(200));
        assert_eq!(json_floats(&g["seeds"][0]), None);
        let err = golden_json("lunarlander", "absent")
            .err()
            .map(|e| e.to_string());
        assert!(err.is_some_and(|e| e.contains("absent.json")));
    }
}
