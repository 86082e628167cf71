//! What every test of the `plan` binary runs it with.

use std::path::Path;
use std::process::{Command, Output};

/// Runs `plan` with `args` in `dir`.
pub fn plan(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_plan"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// The output of a run that must have succeeded.
pub fn stdout(o: &Output) -> String {
    assert!(
        o.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}
