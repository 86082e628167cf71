//! Where the setup put MuJoCo's library and gymnasium's model files.

use std::path::{Path, PathBuf};

use crate::error::MujocoError;

/// The variable that overrides the setup directory.
pub const DIR_VARIABLE: &str = "ENE_MUJOCO_DIR";

/// The setup directory: `$ENE_MUJOCO_DIR` if set, else the `target/mujoco`
/// of this workspace, where `cargo xtask setup-mujoco` unpacks
/// `lib/libmujoco.so` and `assets/*.xml`.
pub fn setup_dir() -> PathBuf {
    match std::env::var_os(DIR_VARIABLE) {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/mujoco"),
    }
}

/// The path of gymnasium's model file `name` in `dir`'s `assets/`, if it
/// is there.
pub fn model_file(dir: &Path, name: &str) -> Result<PathBuf, MujocoError> {
    let path = dir.join("assets").join(name);
    if path.is_file() {
        Ok(path)
    } else {
        Err(MujocoError::Missing { path })
    }
}

/// Whether the setup directory holds MuJoCo's library: what the tests ask
/// before running (and say why they skip).
pub fn library_present(dir: &Path) -> Result<(), MujocoError> {
    let path = dir.join("lib").join("libmujoco.so");
    if path.is_file() {
        Ok(())
    } else {
        Err(MujocoError::Missing { path })
    }
}
