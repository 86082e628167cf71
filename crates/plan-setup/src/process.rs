//! Running a command: success required, or what it prints read.

use std::process::Command;

/// Set in the environment of the tests the xtask runs: a test that
/// cannot run here (a missing library, model file or Python package)
/// fails instead of skipping. The one name every test suite reads.
pub const NO_SKIP: &str = "PLAN_ENE_NO_SKIP";

/// Runs `cmd`; an error naming `what` (and the exit status) unless it
/// succeeds.
pub fn succeed(cmd: &mut Command, what: &str) -> Result<(), String> {
    let status = cmd.status().map_err(|e| format!("{what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

/// Runs `cmd` and returns what it prints; an error naming `what` (with
/// the command's stderr) unless it succeeds.
pub fn stdout_of(cmd: &mut Command, what: &str) -> Result<Vec<u8>, String> {
    let output = cmd.output().map_err(|e| format!("running {what}: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "{what} failed: {}",
            String::from_utf8_lossy(&output.stderr).trim()
        ));
    }
    Ok(output.stdout)
}

/// Runs `cmd` and reads what it prints as JSON; an error naming `what`
/// (with the command's stderr) unless it succeeds and prints a `T`.
pub fn json_output<T: serde::de::DeserializeOwned>(
    cmd: &mut Command,
    what: &str,
) -> Result<T, String> {
    let stdout = stdout_of(cmd, what)?;
    serde_json::from_slice(&stdout).map_err(|e| format!("{what}'s output: {e}"))
}
