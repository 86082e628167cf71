//! What the tests of the `ene` binary share: running it, and a fresh
//! folder for what it writes.

use std::path::PathBuf;
use std::process::{Command, Output};

/// `ene ARGS…`, run to its end.
pub fn ene(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ene"))
        .args(args)
        .output()
        .expect("ene runs")
}

/// A folder named for `name` and this process in the temporary folder,
/// removed if a failed earlier run left it.
pub fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ene-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}
