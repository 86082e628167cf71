//! A crate whose feature links a native library (MuJoCo, Box2D): what its
//! build needs, and its tests run with it.

use std::path::PathBuf;
use std::process::Command;

use crate::process::succeed;

/// A crate whose feature links a native library the xtask cannot link:
/// how to build its examples and run its tests with it.
pub struct NativeCrate {
    /// The crate.
    pub package: &'static str,
    /// Its feature that links the library.
    pub feature: &'static str,
    /// What the build and the tests need (library paths, tools).
    pub env: Vec<(&'static str, PathBuf)>,
    /// What a failed build most likely lacks.
    pub hint: &'static str,
}

impl NativeCrate {
    /// `cargo` with what the crate's build needs in its environment.
    pub fn cargo_command(&self) -> Command {
        let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
        cmd.envs(self.env.iter().map(|(k, v)| (k, v)));
        cmd
    }

    /// `cargo SUBCOMMAND --locked --release -p PACKAGE --features FEATURE`.
    fn cargo(&self, subcommand: &str) -> Command {
        let mut cmd = self.cargo_command();
        cmd.args([subcommand, "--locked", "--release", "-p", self.package])
            .args(["--features", self.feature]);
        cmd
    }

    /// Runs the crate's tests with `required` set, which makes a test
    /// that would skip fail instead.
    pub fn test(&self) -> Result<(), String> {
        eprintln!(
            "[xtask] cargo test -p {} --features {} --release",
            self.package, self.feature
        );
        succeed(
            self.cargo("test").env(crate::process::NO_SKIP, "1"),
            &format!("{}'s tests", self.package),
        )
    }
}
