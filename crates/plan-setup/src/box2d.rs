//! `setup-box2d`: cmake 3.31.6 from its wheel on the Python package
//! registry (hash-checked by pip) in a virtual environment under
//! `target/box2d/`, once: what building ene-box2d's `box2d` feature needs
//! besides a C++ compiler. `test-box2d` runs ene-box2d's tests with it.

use std::path::{Path, PathBuf};

use crate::native_crate::NativeCrate;

const VENV: &str = "target/box2d/venv";
const REQUIREMENTS: &str = "xtask/box2d-requirements.txt";

/// The cmake to build Box2D with, installing it first if needed.
pub fn ensure(python: &str) -> Result<PathBuf, String> {
    crate::venv::pinned_venv(python, VENV, &[REQUIREMENTS])?;
    std::path::absolute(Path::new(VENV).join("bin/cmake")).map_err(|e| e.to_string())
}

/// ene-box2d with Box2D, built by `cmake`.
pub fn native(cmake: &Path) -> NativeCrate {
    NativeCrate {
        package: "ene-box2d",
        feature: "box2d",
        env: vec![("CMAKE", cmake.to_path_buf())],
        hint: "; Box2D's build needs a C++ compiler and make (apt-get install g++ make)",
    }
}

/// `test-box2d`: cmake, then ene-box2d's tests with Box2D, told that
/// skipping is a failure.
pub fn test(python: &str) -> Result<(), String> {
    native(&ensure(python)?).test()
}

/// `cargo SUBCOMMAND ARGS…` with cmake provided, for building or linting
/// ene-box2d with its `box2d` feature by hand (`cargo xtask cargo-box2d
/// clippy -p ene-box2d --features box2d`).
pub fn cargo(python: &str, args: &[String]) -> Result<(), String> {
    let cmake = ensure(python)?;
    crate::process::succeed(
        native(&cmake).cargo_command().args(args),
        &format!("cargo {}", args.join(" ")),
    )
}
