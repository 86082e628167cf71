//! The `ene` binary with the native engines (MuJoCo, Box2D): what every
//! native row, comparison and cross-check runs. It is built once a process
//! with every engine whose setup succeeds here, so that a later step never
//! runs a binary rebuilt with fewer engines; a row whose engine could not
//! be set up is skipped with the reason.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::native_crate::NativeCrate;

pub use ene_tasks::Engine;

/// The engines `ene` is built with where they can be set up.
const NATIVE: [Engine; 2] = [Engine::Mujoco, Engine::Box2d];

/// A native engine's setup: what building `ene` with it needs, or why it
/// cannot be had here.
fn setup(engine: Engine, python: &str) -> Result<NativeCrate, String> {
    match engine {
        Engine::Mujoco => crate::mujoco::ensure(python).map(|d| crate::mujoco::native(&d)),
        Engine::Box2d => crate::box2d::ensure(python).map(|c| crate::box2d::native(&c)),
        Engine::Classic => Err("classic control is always built in".into()),
    }
}

/// The built binary and, per engine, whether it has it.
pub struct EneBinary {
    path: Result<PathBuf, String>,
    engines: Vec<(Engine, Result<(), String>)>,
}

impl EneBinary {
    /// Sets up every engine it can with `python`, then builds `ene` with
    /// them (without one whose build fails, saying why).
    pub fn build(python: &str) -> EneBinary {
        let mut engines: Vec<(Engine, Result<NativeCrate, String>)> =
            NATIVE.iter().map(|&e| (e, setup(e, python))).collect();
        loop {
            let with: Vec<&NativeCrate> = engines
                .iter()
                .filter_map(|(_, r)| r.as_ref().ok())
                .collect();
            match build_with(&with) {
                Ok(path) => {
                    let engines = engines
                        .into_iter()
                        .map(|(e, r)| (e, r.map(|_| ())))
                        .collect();
                    return EneBinary {
                        path: Ok(path),
                        engines,
                    };
                }
                // Drop the last engine that built with it (Box2D's C++
                // build is the one that fails without a compiler).
                Err(why) => match engines.iter_mut().rev().find(|(_, r)| r.is_ok()) {
                    Some((_, r)) => {
                        let hint = r.as_ref().map(|c| c.hint).unwrap_or_default();
                        *r = Err(format!("{why}{hint}"));
                    }
                    None => {
                        return EneBinary {
                            path: Err(why),
                            engines: engines
                                .into_iter()
                                .map(|(e, r)| (e, r.map(|_| ())))
                                .collect(),
                        };
                    }
                },
            }
        }
    }

    /// The binary, if it has `engine`; else why not.
    pub fn with(&self, engine: Engine) -> Result<&Path, String> {
        let path = self.path.as_ref().map_err(Clone::clone)?;
        match self.engines.iter().find(|(e, _)| *e == engine) {
            Some((_, Err(why))) => Err(why.clone()),
            Some((_, Ok(()))) | None => Ok(path),
        }
    }

    /// A command running the binary with `engine`.
    pub fn command(&self, engine: Engine) -> Result<Command, String> {
        self.with(engine).map(Command::new)
    }
}

/// `cargo build --release -p ene-cli` with the features and environment of
/// `crates`.
fn build_with(crates: &[&NativeCrate]) -> Result<PathBuf, String> {
    let features: Vec<&str> = crates.iter().map(|c| c.feature).collect();
    eprintln!(
        "[xtask] building `ene` with {}",
        if features.is_empty() {
            "no native engine".to_owned()
        } else {
            features.join(", ")
        }
    );
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    for c in crates {
        cmd.envs(c.env.iter().map(|(k, v)| (k, v)));
    }
    cmd.args(["build", "--quiet", "--locked", "--release", "-p", "ene-cli"]);
    if !features.is_empty() {
        cmd.args(["--features", &features.join(",")]);
    }
    crate::process::succeed(&mut cmd, "building `ene`")?;
    Ok(PathBuf::from("target/release/ene"))
}

/// `install-ene`: every engine's setup, then `cargo install` of `ene` with
/// them into cargo's bin folder (the binary finds MuJoCo's library and
/// model files in this checkout's target/mujoco/).
pub fn install(python: &str) -> Result<(), String> {
    let mut features = Vec::new();
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    for engine in NATIVE {
        match setup(engine, python) {
            Ok(c) => {
                cmd.envs(c.env.iter().map(|(k, v)| (k, v)));
                features.push(c.feature);
            }
            Err(why) => eprintln!("[install-ene] without {engine:?}: {why}"),
        }
    }
    cmd.args(["install", "--locked", "--path", "crates/ene-cli"]);
    if !features.is_empty() {
        cmd.args(["--features", &features.join(",")]);
    }
    crate::process::succeed(&mut cmd, "cargo install of `ene`")
}
