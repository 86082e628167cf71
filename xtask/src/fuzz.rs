//! `cargo xtask fuzz --cases N`: the fuzz harness of
//! `crates/plan-io/tests/fuzz.rs` (model files, `.npy`, CSV) with `N`
//! cases per target, in release, timed. The test command runs it with
//! 10,000 cases; docs/MODEL_FILES.md records the longer runs.

use std::process::Command;
use std::time::Instant;

pub(crate) fn run(cases: u64) -> Result<(), String> {
    let start = Instant::now();
    println!("[fuzz] {cases} cases per target: model files, .npy, CSV");
    let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args([
            "test",
            "--release",
            "--locked",
            "-p",
            "plan-io",
            "--test",
            "fuzz",
        ])
        .env("PLAN_FUZZ_CASES", cases.to_string())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let seconds = start.elapsed().as_secs_f64();
    if !status.success() {
        return Err(format!(
            "the fuzz harness failed after {seconds:.0} s (the failing input is printed above)"
        ));
    }
    println!(
        "[fuzz] {cases} cases per target, no panic, hang or oversized allocation, in {seconds:.0} s"
    );
    Ok(())
}
