//! `setup-box2d`: cmake 3.31.6 from its wheel on the Python package
//! registry (hash-checked by pip) in a virtual environment under
//! `target/box2d/`, once: what building ene-box2d's `box2d` feature needs
//! besides a C++ compiler. `test-box2d` runs ene-box2d's tests with it.

use std::path::{Path, PathBuf};
use std::process::Command;

const VENV: &str = "target/box2d/venv";
const REQUIREMENTS: &str = "xtask/box2d-requirements.txt";

/// The cmake to build Box2D with, installing it first if needed.
pub(crate) fn ensure(python: &str) -> Result<PathBuf, String> {
    let venv = Path::new(VENV);
    let cmake = std::path::absolute(venv.join("bin/cmake")).map_err(|e| e.to_string())?;
    let stamp = venv.join("READY");
    let wanted =
        std::fs::read_to_string(REQUIREMENTS).map_err(|e| format!("{REQUIREMENTS}: {e}"))?;
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s == wanted) && cmake.exists() {
        return Ok(cmake);
    }
    eprintln!("[setup-box2d] installing cmake into {VENV}");
    let run = |cmd: &mut Command, what: &str| -> Result<(), String> {
        let status = cmd.status().map_err(|e| format!("{what}: {e}"))?;
        if status.success() {
            Ok(())
        } else {
            Err(format!("{what} failed ({status})"))
        }
    };
    run(
        Command::new(python).args(["-m", "venv", VENV]),
        &format!("Box2D's build needs cmake, fetched with Python 3 and pip: `{python} -m venv`"),
    )?;
    run(
        Command::new(venv.join("bin/pip")).args([
            "install",
            "--quiet",
            "--only-binary=:all:",
            "--require-hashes",
            "-r",
            REQUIREMENTS,
        ]),
        "pip install cmake (is the Python package registry reachable?)",
    )?;
    std::fs::write(&stamp, wanted).map_err(|e| format!("writing {}: {e}", stamp.display()))?;
    eprintln!("[setup-box2d] cmake is {}", cmake.display());
    Ok(cmake)
}

/// `cargo SUBCOMMAND --locked --release -p ene-box2d --features box2d`,
/// building Box2D with `cmake`.
fn cargo_with_box2d(subcommand: &str, cmake: &Path) -> Command {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.args([subcommand, "--locked", "--release", "-p", "ene-box2d"])
        .args(["--features", "box2d"])
        .env("CMAKE", cmake);
    cmd
}

/// Builds ene-box2d's examples (`train_lunarlander`, `throughput_lunarlander`) with Box2D;
/// returns the folder they are in.
pub(crate) fn build_examples(cmake: &Path) -> Result<PathBuf, String> {
    eprintln!("[xtask] building ene-box2d's examples with Box2D");
    let status = cargo_with_box2d("build", cmake)
        .args(["--quiet", "--examples"])
        .status()
        .map_err(|e| e.to_string())?;
    if status.success() {
        Ok(PathBuf::from("target/release/examples"))
    } else {
        Err(format!(
            "building ene-box2d with Box2D failed ({status}); it needs a C++ compiler and make (apt-get install g++ make)"
        ))
    }
}

/// `test-box2d`: cmake, then ene-box2d's tests with Box2D, told that
/// skipping is a failure.
pub(crate) fn test(python: &str) -> Result<(), String> {
    let cmake = ensure(python)?;
    eprintln!("[test-box2d] cargo test -p ene-box2d --features box2d --release");
    let status = cargo_with_box2d("test", &cmake)
        .env("ENE_BOX2D_REQUIRED", "1")
        .status()
        .map_err(|e| e.to_string())?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("ene-box2d's tests failed ({status})"))
    }
}

/// `cargo SUBCOMMAND ARGS…` with cmake provided, for building or linting
/// ene-box2d with its `box2d` feature by hand (`cargo xtask cargo-box2d
/// clippy -p ene-box2d --features box2d`).
pub(crate) fn cargo(python: &str, args: &[String]) -> Result<(), String> {
    let cmake = ensure(python)?;
    let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args(args)
        .env("CMAKE", &cmake)
        .status()
        .map_err(|e| e.to_string())?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("cargo {} failed ({status})", args.join(" ")))
    }
}
