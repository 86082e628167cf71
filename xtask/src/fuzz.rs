//! `cargo xtask fuzz --cases N`: the fuzz harnesses of
//! `crates/plan-io/tests/fuzz.rs` (model files, `.npy`, CSV) and of
//! `crates/ene-control/tests/policy_file.rs` (policy files) with `N` cases
//! per target, in release, timed. The test command runs them with fewer
//! cases; docs/MODEL_FILES.md records the longer runs.

use std::process::Command;
use std::time::Instant;

pub(crate) fn run(cases: u64) -> Result<(), String> {
    let start = Instant::now();
    println!("[fuzz] {cases} cases per target: model files, .npy, CSV, policy files");
    let harnesses: [&[&str]; 2] = [
        &["-p", "plan-io", "--test", "fuzz"],
        &["-p", "ene-control", "--test", "policy_file", "fuzzed"],
    ];
    let mut ok = true;
    for harness in harnesses {
        let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .args(["test", "--release", "--locked"])
            .args(harness)
            .env("PLAN_FUZZ_CASES", cases.to_string())
            .status()
            .map_err(|e| format!("cannot run cargo: {e}"))?;
        ok &= status.success();
    }
    let status_ok = ok;
    let seconds = start.elapsed().as_secs_f64();
    if !status_ok {
        return Err(format!(
            "the fuzz harness failed after {seconds:.0} s (the failing input is printed above)"
        ));
    }
    println!(
        "[fuzz] {cases} cases per target, no panic, hang or oversized allocation, in {seconds:.0} s"
    );
    Ok(())
}
