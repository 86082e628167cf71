//! Running a command: success required, or its JSON output read.

use std::process::Command;

/// Set in the environment of the tests this xtask runs: a test that
/// cannot run here (a missing library, model file or Python package)
/// fails instead of skipping. The one name every test suite reads.
pub(crate) const NO_SKIP: &str = "PLAN_ENE_NO_SKIP";

pub(crate) use plan_reproduce::native::succeed;

/// Runs `cmd` and reads what it prints as JSON; an error naming `what`
/// (with the command's stderr) unless it succeeds and prints a `T`.
pub(crate) fn json_output<T: serde::de::DeserializeOwned>(
    cmd: &mut Command,
    what: &str,
) -> Result<T, String> {
    let output = cmd.output().map_err(|e| format!("running {what}: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "{what} failed: {}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    serde_json::from_slice(&output.stdout).map_err(|e| format!("{what}'s output: {e}"))
}
